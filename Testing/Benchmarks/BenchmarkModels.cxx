#include "BenchmarkModels.h"

#include "Primitives.h"

#include <Eigen/Geometry>

#include <cmath>
#include <string>

namespace mesh2fab
{
namespace benchmark
{

namespace
{
Part toPart(const std::string& name, const TriangleMesh& mesh)
{
  Part part;
  part.name = name;
  part.vertices = mesh.vertices;
  part.faces = mesh.faces;
  return part;
}
} // namespace

Model makeArmchair(int segments, int levels)
{
  const int boxLevels =
    levels + std::max(0, static_cast<int>(std::lround(std::log(segments / 3.0) / std::log(4.0))));
  Model model;
  auto box = [&](const std::string& name, const Eigen::Vector3d& size, const Eigen::Vector3d& c)
  {
    model.parts.push_back(toPart(name,
      transformed(subdivided(makeBox(size), boxLevels), Eigen::Affine3d(Eigen::Translation3d(c)))));
  };
  auto rod = [&](const std::string& name,
               const Eigen::Vector3d& from,
               const Eigen::Vector3d& to,
               double radius)
  {
    const Eigen::Vector3d axis = to - from;
    Eigen::Affine3d pose = Eigen::Affine3d::Identity();
    pose.translation() = from;
    pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis.normalized())
                      .toRotationMatrix();
    model.parts.push_back(toPart(
      name, transformed(subdivided(makeCylinder(radius, axis.norm(), segments), levels), pose)));
  };
  box("seat", { 0.44, 0.42, 0.025 }, { 0.0, 0.0, 0.4375 });
  int k = 0;
  for (double x : { -0.19, 0.19 })
  {
    for (double y : { -0.18, 0.18 })
    {
      rod("leg" + std::to_string(k++), { x, y, 0.0 }, { x, y, 0.425 }, 0.018);
    }
  }
  for (double y : { -0.18, 0.18 })
  {
    box("apron_x" + std::to_string(y > 0), { 0.344, 0.02, 0.07 }, { 0.0, y, 0.39 });
    rod("stretcher_x" + std::to_string(y > 0), { -0.172, y, 0.15 }, { 0.172, y, 0.15 }, 0.01);
  }
  for (double x : { -0.19, 0.19 })
  {
    box("apron_y" + std::to_string(x > 0), { 0.02, 0.324, 0.07 }, { x, 0.0, 0.39 });
    rod("stretcher_y" + std::to_string(x > 0), { x, -0.162, 0.15 }, { x, 0.162, 0.15 }, 0.01);
    rod("back_post" + std::to_string(x > 0), { x, 0.18, 0.45 }, { x, 0.18, 0.9 }, 0.018);
    rod("arm_post" + std::to_string(x > 0), { x, -0.12, 0.45 }, { x, -0.12, 0.65 }, 0.012);
    box("arm_rest" + std::to_string(x > 0), { 0.04, 0.322, 0.02 }, { x, 0.001, 0.66 });
  }
  box("top_rail", { 0.344, 0.02, 0.06 }, { 0.0, 0.18, 0.87 });
  box("bottom_rail", { 0.344, 0.02, 0.04 }, { 0.0, 0.18, 0.5 });
  for (int s = 0; s < 6; ++s)
  {
    box("slat" + std::to_string(s), { 0.03, 0.012, 0.32 }, { -0.15 + 0.06 * s, 0.18, 0.68 });
  }
  return model;
}

} // namespace benchmark
} // namespace mesh2fab
