#include "TestShapes.h"

#include "PartAnalysis.h"

#include <gtest/gtest.h>

#include <random>

namespace mesh2fab
{
namespace testing
{

Part makePart(const std::string& name, const TriangleMesh& mesh)
{
  Part part;
  part.name = name;
  part.vertices = mesh.vertices;
  part.faces = mesh.faces;
  return part;
}

Part boxPart(const std::string& name,
  const Eigen::Vector3d& lo,
  const Eigen::Vector3d& hi,
  Material material)
{
  Eigen::Affine3d pose = Eigen::Affine3d::Identity();
  pose.translation() = 0.5 * (lo + hi);
  Part part = makePart(name, transformed(makeBox(hi - lo), pose));
  part.material = material;
  return part;
}

// Two parts analysed, their one contact tagged `type`.
Model joined(Part a, Part b, const std::string& type)
{
  Model model;
  model.parts = { std::move(a), std::move(b) };
  Warnings warnings;
  EXPECT_TRUE(analyzeModel(model, PartAnalysisOptions(), warnings).ok());
  EXPECT_EQ(model.contacts.size(), 1u);
  for (Contact& contact : model.contacts)
  {
    contact.jointType = type;
  }
  model.jointsInferred = true;
  return model;
}


Eigen::Matrix3d randomRotation(unsigned seed)
{
  std::mt19937 generator(seed);
  std::normal_distribution<double> normal;
  Eigen::Quaterniond q(normal(generator), normal(generator), normal(generator), normal(generator));
  return q.normalized().toRotationMatrix();
}

Model makeFiveBoxTable()
{
  Model model;
  const double legSide = 0.05;
  const double height = 0.7;
  const double inset = 0.05;
  const Eigen::Vector3d topSize(1.0, 0.6, 0.03);
  int index = 0;
  for (int sx : { -1, 1 })
  {
    for (int sy : { -1, 1 })
    {
      const Eigen::Vector3d center(sx * (0.5 * topSize.x() - inset - 0.5 * legSide),
        sy * (0.5 * topSize.y() - inset - 0.5 * legSide),
        0.5 * height);
      const TriangleMesh leg = transformed(makeBox(Eigen::Vector3d(legSide, legSide, height)),
        Eigen::Affine3d(Eigen::Translation3d(center)));
      model.parts.push_back(makePart("leg" + std::to_string(index++), leg));
    }
  }
  const TriangleMesh top = transformed(
    makeBox(topSize), Eigen::Affine3d(Eigen::Translation3d(0.0, 0.0, height + 0.5 * topSize.z())));
  model.parts.push_back(makePart("top", top));
  return model;
}

std::vector<Model> generatedModels(std::uint64_t firstSeed,
  int perKind,
  const std::vector<FurnitureCategory>& categories,
  const std::vector<FurnitureStyle>& styles)
{
  std::vector<Model> models;
  std::uint64_t seed = firstSeed;
  for (auto category : categories)
  {
    for (auto style : styles)
    {
      for (int i = 0; i < perKind; ++i)
      {
        FurnitureOptions options;
        options.category = category;
        options.style = style;
        options.seed = seed++;
        Model model;
        EXPECT_TRUE(generateFurniture(options, model).ok());
        Warnings warnings;
        EXPECT_TRUE(analyzeModel(model, PartAnalysisOptions(), warnings).ok());
        models.push_back(std::move(model));
      }
    }
  }
  return models;
}

} // namespace testing
} // namespace mesh2fab
