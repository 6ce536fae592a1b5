#include "BenchmarkModels.h"

#include "Furniture.h"
#include "PartAnalysis.h"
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

std::vector<Model> defaultDatabaseModels(int scale, std::size_t limit)
{
  std::vector<Model> models;
  for (const auto& entry : defaultDatabaseRecipe(2014, scale))
  {
    if (limit > 0 && models.size() >= limit)
    {
      break;
    }
    FurnitureOptions options;
    options.category = entry.category;
    options.style = entry.style;
    options.seed = entry.seed;
    Model model;
    Warnings warnings;
    generateFurniture(options, model);
    analyzeModel(model, PartAnalysisOptions(), warnings);
    models.push_back(std::move(model));
  }
  return models;
}

Model makeArmchair(int segments, int levels, double armLean)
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
    // Leaning back about its foot, still reaching up to the arm rest.
    const double lean = armLean * M_PI / 180.0;
    rod("arm_post" + std::to_string(x > 0),
      { x, -0.12, 0.45 },
      { x, -0.12 + 0.2 * std::tan(lean), 0.65 },
      0.012);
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

void addLeaningChair(Model& model, double postAngle, double postLength, double offset)
{
  auto box = [&](const std::string& name,
               const Eigen::Vector3d& size,
               const Eigen::Vector3d& centre,
               const Eigen::Matrix3d& rotation = Eigen::Matrix3d::Identity())
  {
    Eigen::Affine3d pose = Eigen::Affine3d::Identity();
    pose.translate(centre + Eigen::Vector3d(offset, 0.0, 0.0));
    pose.rotate(rotation);
    model.parts.push_back(toPart(name, transformed(makeBox(size), pose)));
  };
  const double legHeight = 0.45;
  const double rail = 0.04;
  for (int sx : { -1, 1 })
  {
    for (int sy : { -1, 1 })
    {
      box("leg_" + std::to_string((sx > 0) * 2 + (sy > 0)),
        { 0.04, 0.04, legHeight },
        { sx * 0.2, sy * 0.2, 0.5 * legHeight });
    }
  }
  const double railZ = legHeight + 0.5 * rail;
  box("left_rail", { rail, 0.44, rail }, { -0.2, 0.0, railZ });
  box("right_rail", { rail, 0.44, rail }, { 0.2, 0.0, railZ });
  box("front_rail", { 0.36, rail, rail }, { 0.0, -0.2, railZ });
  box("back_rail", { 0.36, rail, rail }, { 0.0, 0.2, railZ });
  box("seat", { 0.32, 0.32, 0.02 }, { 0.0, 0.0, legHeight + rail + 0.01 });
  const double lean = (90.0 - postAngle) * M_PI / 180.0;
  const double side = 0.03;
  const Eigen::Matrix3d rotation =
    Eigen::AngleAxisd(-lean, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Vector3d direction = rotation * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d bottom(0.0, 0.0, legHeight + rail + 0.5 * side * std::sin(lean));
  const Eigen::Vector3d top = bottom + postLength * direction;
  for (int sx : { -1, 1 })
  {
    box(sx < 0 ? "left_post" : "right_post",
      { side, side, postLength },
      bottom + 0.5 * postLength * direction + Eigen::Vector3d(sx * 0.2, 0.0, 0.0),
      rotation);
  }
  box("top_rail", { 0.4 - side, 0.03, 0.05 }, { 0.0, top.y(), top.z() - 0.04 });
}

} // namespace benchmark
} // namespace mesh2fab
