// Joint forming: tenons and mortises cut into a table built for the test.
#include "JointForming.h"
#include "PartAnalysis.h"
#include "TestShapes.h"

#include <gtest/gtest.h>

namespace mesh2fab
{
namespace
{

// The five-box table with a mortise-and-tenon joint from each leg (tenon) into
// the top (mortise).
Model tenonedTable()
{
  Model table = testing::makeFiveBoxTable();
  for (Part& part : table.parts)
  {
    part.material = Material::Wood;
  }
  Warnings warnings;
  EXPECT_TRUE(analyzeModel(table, PartAnalysisOptions(), warnings).ok());
  for (Contact& contact : table.contacts)
  {
    contact.jointType = "mortise_and_tenon";
    contact.tenonPart = std::min(contact.parts[0], contact.parts[1]);
    contact.mortisePart = 4;
  }
  table.jointsInferred = true;
  return table;
}

TEST(JointForming, TenonsAndMortisesAreCutWithoutInterference)
{
  Model table = tenonedTable();
  const Model before = table;
  JointFormingOptions options; // 0.2 mm clearance, metres
  JointFormingReport report;
  Warnings warnings;
  ASSERT_TRUE(formJoints(table, options, report, warnings).ok());
  EXPECT_EQ(report.formed, 4);
  EXPECT_TRUE(report.skippedContacts.empty());
  EXPECT_EQ(report.formedParts, (std::vector<int>{ 0, 1, 2, 3, 4 }));
  // Tenon 2/3 of the top's 0.03 deep, 2/3 and 1/3 of the leg's 0.05 sides.
  const double depth = 0.02, width = 0.05 * 2.0 / 3.0, thickness = 0.05 / 3.0;
  const double c = 0.0002;
  const double tenon = depth * width * thickness;
  const double hole = (depth + c) * (width + 2 * c) * (thickness + 2 * c);
  for (int leg = 0; leg < 4; ++leg)
  {
    const Part& formed = table.parts[static_cast<std::size_t>(leg)];
    std::string reason;
    EXPECT_TRUE(isSolid(formed, reason)) << reason;
    EXPECT_NEAR(
      solidVolume(formed), solidVolume(before.parts[static_cast<std::size_t>(leg)]) + tenon, 1e-12);
    // The tenon stands above the leg's top, inside the tabletop.
    EXPECT_NEAR(formed.vertices.col(2).maxCoeff(), 0.7 + depth, 1e-9);
    EXPECT_LT(intersectionVolume(formed, table.parts[4]), 1e-12);
  }
  std::string reason;
  EXPECT_TRUE(isSolid(table.parts[4], reason)) << reason;
  EXPECT_NEAR(solidVolume(table.parts[4]), solidVolume(before.parts[4]) - 4 * hole, 1e-12);
  // The analysis of the design stays: the joints still list their parts.
  EXPECT_EQ(table.contacts.size(), before.contacts.size());
}

TEST(JointForming, OpenPartsAreLeftUnformedWithAReason)
{
  Model table = tenonedTable();
  // Drop two triangles of leg 0: it is open.
  Part& leg = table.parts[0];
  leg.faces.conservativeResize(leg.faces.rows() - 2, 3);
  JointFormingReport report;
  Warnings warnings;
  ASSERT_TRUE(formJoints(table, JointFormingOptions(), report, warnings).ok());
  EXPECT_EQ(report.formed, 3);
  ASSERT_EQ(report.skippedReasons.size(), 1u);
  EXPECT_NE(report.skippedReasons[0].find("'leg0' is not closed"), std::string::npos)
    << report.skippedReasons[0];
  EXPECT_EQ(warnings.size(), 1u);
}

TEST(JointForming, OtherJointTypesAreNotCut)
{
  Model table = tenonedTable();
  for (Contact& contact : table.contacts)
  {
    contact.jointType = "screw";
    contact.tenonPart = contact.mortisePart = -1;
  }
  const Model before = table;
  JointFormingReport report;
  Warnings warnings;
  ASSERT_TRUE(formJoints(table, JointFormingOptions(), report, warnings).ok());
  EXPECT_EQ(report.formed, 0);
  EXPECT_EQ(report.otherTypes, 4);
  EXPECT_EQ(table.parts[4].vertices, before.parts[4].vertices);
  JointFormingOptions bad;
  bad.clearanceMm = -1.0;
  EXPECT_FALSE(formJoints(table, bad, report, warnings).ok());
}

} // namespace
} // namespace mesh2fab
