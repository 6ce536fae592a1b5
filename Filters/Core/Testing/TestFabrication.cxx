// The fabrication specification: cut list and joint list of a known table.
#include "Fabrication.h"
#include "PartAnalysis.h"
#include "TestShapes.h"

#include <gtest/gtest.h>

namespace mesh2fab
{
namespace
{

Model analysedTable()
{
  Model table = testing::makeFiveBoxTable();
  for (int p = 0; p < 4; ++p)
  {
    table.parts[static_cast<std::size_t>(p)].material = Material::Wood;
  }
  table.parts[4].material = Material::Wood;
  Warnings warnings;
  EXPECT_TRUE(analyzeModel(table, PartAnalysisOptions(), warnings).ok());
  return table;
}

TEST(Fabrication, CutListCountsTheFourLegsAsOneRowOfFour)
{
  const Model table = analysedTable();
  const std::vector<CutListRow> rows = cutList(table);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].parts, (std::vector<int>{ 0, 1, 2, 3 }));
  EXPECT_EQ(rows[0].names, "leg0, leg1, leg2, leg3");
  EXPECT_EQ(rows[0].material, Material::Wood);
  EXPECT_EQ(rows[0].shapeClass, ShapeClass::Linear);
  EXPECT_NEAR(rows[0].length, 0.7, 1e-9);
  EXPECT_NEAR(rows[0].width, 0.05, 1e-9);
  EXPECT_NEAR(rows[0].height, 0.05, 1e-9);
  EXPECT_EQ(rows[1].parts, std::vector<int>{ 4 });
  EXPECT_EQ(rows[1].shapeClass, ShapeClass::Planar);
  EXPECT_NEAR(rows[1].length, 1.0, 1e-9);
  EXPECT_NEAR(rows[1].width, 0.6, 1e-9);
  EXPECT_NEAR(rows[1].height, 0.03, 1e-9);
  EXPECT_NEAR(rows[1].stockThickness, 0.03, 0.002);
}

TEST(Fabrication, ALegOfAnotherMaterialIsItsOwnRow)
{
  Model table = analysedTable();
  table.parts[2].material = Material::Metal;
  const std::vector<CutListRow> rows = cutList(table);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].parts, (std::vector<int>{ 0, 1, 3 }));
  EXPECT_EQ(rows[1].parts, std::vector<int>{ 2 });
  EXPECT_EQ(rows[1].material, Material::Metal);
}

TEST(Fabrication, TenonsAreSizedByTheRuleOfThirds)
{
  Model table = analysedTable();
  ASSERT_EQ(table.contacts.size(), 4u);
  for (Contact& contact : table.contacts)
  {
    contact.jointType = "mortise_and_tenon";
    contact.tenonPart = std::min(contact.parts[0], contact.parts[1]); // the leg
    contact.mortisePart = 4;                                          // the top
    contact.jointConfidence = 0.8;
  }
  table.jointsInferred = true;
  FabricationOptions options;
  ASSERT_TRUE(validFabricationOptions(options));
  const std::vector<JointListRow> rows = jointList(table, options);
  ASSERT_EQ(rows.size(), 4u);
  for (const JointListRow& row : rows)
  {
    EXPECT_EQ(row.type, "mortise_and_tenon");
    EXPECT_EQ(row.mortise, 4);
    EXPECT_NEAR(row.tenonThickness, 0.05 / 3.0, 1e-9);
    EXPECT_NEAR(row.tenonWidth, 0.05 * 2.0 / 3.0, 1e-9);
    EXPECT_NEAR(row.tenonLength, 0.03 * 2.0 / 3.0, 1e-9); // into the top, along the leg
    EXPECT_DOUBLE_EQ(row.confidence, 0.8);
  }
  // A screw has no tenon.
  table.contacts[0].jointType = "screw";
  table.contacts[0].tenonPart = table.contacts[0].mortisePart = -1;
  EXPECT_EQ(jointList(table, options)[0].tenonLength, 0.0);
  options.tenonDepthFraction = 0.0;
  EXPECT_FALSE(validFabricationOptions(options));
}

TEST(Fabrication, ATenonLeavesOnlyFromAnEndThatMeetsTheMortisePart)
{
  // The table's legs meet the top at their heads: a tenon fits. The same
  // contact moved to the middle of a leg's span (two members side by side)
  // has no end to take a tenon from: none is offered.
  Model table = analysedTable();
  Contact& contact = table.contacts[0];
  contact.jointType = "mortise_and_tenon";
  contact.tenonPart = std::min(contact.parts[0], contact.parts[1]);
  contact.mortisePart = 4;
  const FabricationOptions options;
  EXPECT_TRUE(tenonInMortise(table, contact, options));
  contact.point = table.parts[static_cast<std::size_t>(contact.tenonPart)].box.center;
  EXPECT_FALSE(tenonInMortise(table, contact, options));
}

} // namespace
} // namespace mesh2fab

// Parts written as OBJ and STL files come back as they were.
#include "ObjParts.h"

#include <cstdio>
#include <filesystem>

namespace mesh2fab
{
namespace
{

TEST(Fabrication, PartsWrittenAsObjReadBackTheSame)
{
  const Model table = testing::makeFiveBoxTable();
  const std::string file =
    (std::filesystem::temp_directory_path() / "mesh2fab-test-parts.obj").string();
  ASSERT_TRUE(writeObjParts(file, table.parts).ok());
  std::vector<Part> parts;
  Warnings warnings;
  ASSERT_TRUE(readObjParts(file, parts, warnings).ok());
  ASSERT_EQ(parts.size(), table.parts.size());
  for (std::size_t p = 0; p < parts.size(); ++p)
  {
    EXPECT_EQ(parts[p].name, table.parts[p].name);
    // The reader numbers vertices by first use: compare the triangles' corners.
    ASSERT_EQ(parts[p].faces.rows(), table.parts[p].faces.rows());
    for (Eigen::Index f = 0; f < parts[p].faces.rows(); ++f)
    {
      for (int k = 0; k < 3; ++k)
      {
        EXPECT_TRUE(parts[p]
                      .vertices.row(parts[p].faces(f, k))
                      .isApprox(table.parts[p].vertices.row(table.parts[p].faces(f, k)), 1e-8));
      }
    }
  }
  std::remove(file.c_str());
  EXPECT_FALSE(writeObjParts("/nonexistent-folder/x.obj", table.parts).ok());
}

TEST(Fabrication, StlHasOneFacetPerTriangle)
{
  const Model table = testing::makeFiveBoxTable();
  const std::string file =
    (std::filesystem::temp_directory_path() / "mesh2fab-test-part.stl").string();
  ASSERT_TRUE(writeStlPart(file, table.parts[4]).ok());
  EXPECT_EQ(std::filesystem::file_size(file), 84u + 50u * table.parts[4].faces.rows());
  std::remove(file.c_str());
  EXPECT_EQ(fileSafeName("back post/left 1"), "back_post_left_1");
  EXPECT_EQ(fileSafeName(""), "part");
  EXPECT_EQ(fileSafeName(std::string(300, 'x')).size(), maximumPartNameLength);
}

TEST(Fabrication, PartNamesAreMadePrintableBoundedAndUnique)
{
  std::vector<Part> parts(6);
  parts[0].name = "leg";
  parts[1].name = "leg";
  parts[2].name = "leg_2"; // taken by the renaming of parts[1]: becomes leg_2_2
  parts[3].name = "seat\x1b[2J\t";
  parts[4].name = "";
  // 99 bytes then a two-byte character: cut before it, not through it.
  parts[5].name = std::string(99, 'a') + "\xc3\xa9" + "tail";
  Warnings warnings;
  cleanPartNames(parts, warnings);
  EXPECT_EQ(parts[0].name, "leg");
  EXPECT_EQ(parts[1].name, "leg_2");
  EXPECT_EQ(parts[2].name, "leg_2_2");
  EXPECT_EQ(parts[3].name, "seat_[2J_");
  EXPECT_EQ(parts[4].name, "part_4");
  EXPECT_EQ(parts[5].name, std::string(99, 'a'));
  EXPECT_EQ(warnings.size(), 3u);
  // Clean names stay as they are, with no warning.
  warnings.clear();
  const std::vector<Part> before = parts;
  cleanPartNames(parts, warnings);
  for (std::size_t p = 0; p < parts.size(); ++p)
  {
    EXPECT_EQ(parts[p].name, before[p].name);
  }
  EXPECT_TRUE(warnings.empty());
}

} // namespace
} // namespace mesh2fab
