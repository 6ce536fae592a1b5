// Material suggestion on generated models left out of the database.
#include "Furniture.h"
#include "MaterialSuggestion.h"
#include "PartAnalysis.h"
#include "TestShapes.h"
#include "Training.h"

#include <gtest/gtest.h>

#include <cstdlib>

namespace mesh2fab
{
namespace
{

std::vector<Model> generated(std::uint64_t firstSeed, int perKind)
{
  return testing::generatedModels(firstSeed, perKind);
}

const TrainedDatabase& database()
{
  static TrainedDatabase trained = []
  {
    TrainedDatabase t;
    Warnings warnings;
    EXPECT_TRUE(trainDatabase(generated(1000, 4), TrainingOptions(), t, warnings).ok());
    return t;
  }();
  return trained;
}

TEST(MaterialSuggestion, RecoversTaggedMaterialsOfUnseenModels)
{
  const std::vector<Model> queries = generated(5000, 2);
  int right = 0, total = 0;
  for (const Model& original : queries)
  {
    Model model = original;
    for (auto& part : model.parts)
    {
      part.material = Material::Unknown;
    }
    Warnings warnings;
    ASSERT_TRUE(
      suggestMaterials(model, database(), {}, MaterialSuggestionOptions(), warnings).ok());
    for (std::size_t p = 0; p < model.parts.size(); ++p)
    {
      right += model.parts[p].material == original.parts[p].material;
      if (std::getenv("MESH2FAB_DEBUG") && model.parts[p].material != original.parts[p].material)
      {
        std::cout << "wrong: " << original.category << " " << original.parts[p].name << " "
                  << materialName(original.parts[p].material) << " conf "
                  << model.parts[p].materialConfidence << " thick " << original.parts[p].thickness
                  << "\n";
      }
      ++total;
      EXPECT_GE(model.parts[p].materialConfidence, 0.5);
      EXPECT_LE(model.parts[p].materialConfidence, 1.0);
    }
    // Congruent parts always share a material.
    for (const auto& r : model.repetitions)
    {
      EXPECT_EQ(model.parts[static_cast<std::size_t>(r[0])].material,
        model.parts[static_cast<std::size_t>(r[1])].material);
    }
  }
  const double accuracy = static_cast<double>(right) / total;
  std::cout << "material suggestion accuracy on " << total << " unseen parts: " << accuracy << "\n";
  // With the paper's parameters, sheet metal (lockers, flat-bar slats) is the
  // usual miss: its boxes match wooden panels and sigma_t = 0.02 of the model's
  // size hardly tells 1 mm sheet from an 18 mm board.
  EXPECT_GT(accuracy, 0.8);
}

TEST(MaterialSuggestion, FixedPartsKeepTheirMaterialAndActAsEvidence)
{
  Model model = generated(7000, 1)[3]; // a metal chair
  std::vector<Material> fixed(model.parts.size(), Material::Unknown);
  fixed[0] = Material::Wood;
  Warnings warnings;
  ASSERT_TRUE(
    suggestMaterials(model, database(), fixed, MaterialSuggestionOptions(), warnings).ok());
  EXPECT_EQ(model.parts[0].material, Material::Wood);
  for (const auto& r : model.repetitions)
  {
    if (r[0] == 0 || r[1] == 0)
    {
      EXPECT_EQ(
        model.parts[static_cast<std::size_t>(r[0] == 0 ? r[1] : r[0])].material, Material::Wood);
    }
  }
  // Congruent parts fixed to different materials: a warning, both kept.
  Model table = testing::makeFiveBoxTable();
  ASSERT_TRUE(analyzeModel(table, PartAnalysisOptions(), warnings).ok());
  std::vector<Material> contradiction(5, Material::Unknown);
  contradiction[0] = Material::Wood;
  contradiction[1] = Material::Metal;
  warnings.clear();
  ASSERT_TRUE(
    suggestMaterials(table, database(), contradiction, MaterialSuggestionOptions(), warnings).ok());
  EXPECT_EQ(table.parts[0].material, Material::Wood);
  EXPECT_EQ(table.parts[1].material, Material::Metal);
  EXPECT_FALSE(warnings.empty());
}

TEST(MaterialSuggestion, BadInput)
{
  Warnings warnings;
  Model raw = testing::makeFiveBoxTable();
  EXPECT_FALSE(suggestMaterials(raw, database(), {}, MaterialSuggestionOptions(), warnings).ok());
  Model table = testing::makeFiveBoxTable();
  ASSERT_TRUE(analyzeModel(table, PartAnalysisOptions(), warnings).ok());
  EXPECT_FALSE(
    suggestMaterials(table, TrainedDatabase(), {}, MaterialSuggestionOptions(), warnings).ok());
  EXPECT_FALSE(
    suggestMaterials(table, database(), { Material::Wood }, MaterialSuggestionOptions(), warnings)
      .ok());
  // A database with one material only: a warning, and that material everywhere.
  std::vector<Model> wood;
  for (auto& m : generated(9000, 1))
  {
    if (std::all_of(m.parts.begin(),
          m.parts.end(),
          [](const Part& p) { return p.material == Material::Wood; }))
    {
      wood.push_back(m);
    }
  }
  TrainedDatabase woodOnly;
  ASSERT_TRUE(trainDatabase(wood, TrainingOptions(), woodOnly, warnings).ok());
  warnings.clear();
  ASSERT_TRUE(suggestMaterials(table, woodOnly, {}, MaterialSuggestionOptions(), warnings).ok());
  EXPECT_FALSE(warnings.empty());
  for (const auto& part : table.parts)
  {
    EXPECT_EQ(part.material, Material::Wood);
  }
}

} // namespace
} // namespace mesh2fab
