// Part refinement: a tenon joint whose parts cannot hold it made to, by the
// closest dimensions (CGAL's quadratic programming).
#include "Geometry.h"
#include "JointForming.h"
#include "PartAnalysis.h"
#include "PartRefinement.h"
#include "Primitives.h"
#include "TestShapes.h"

#include <Eigen/Geometry>

#include <gtest/gtest.h>

namespace mesh2fab
{
namespace
{

Part boxPart(const std::string& name, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi)
{
  Eigen::Affine3d pose = Eigen::Affine3d::Identity();
  pose.translation() = 0.5 * (lo + hi);
  Part part = testing::makePart(name, transformed(makeBox(hi - lo), pose));
  part.material = Material::Wood;
  return part;
}

// Analyses the model again and tags its contacts as the apron's (part 1)
// tenon into the leg (part 0).
void reanalyseAsApronIntoLeg(Model& model)
{
  Warnings warnings;
  EXPECT_TRUE(analyzeModel(model, PartAnalysisOptions(), warnings).ok());
  for (Contact& contact : model.contacts)
  {
    contact.jointType = "mortise_and_tenon";
    contact.tenonPart = 1;
    contact.mortisePart = 0;
  }
  model.jointsInferred = true;
}

// A leg 40 x 40 x 500 mm and an apron 300 long and 120 wide butting into it
// with a tenon, the apron `thickness` thick and centred on the leg.
Model legAndApron(double thickness)
{
  Model model;
  model.parts.push_back(boxPart("leg", { 0.0, 0.0, 0.0 }, { 0.04, 0.04, 0.5 }));
  model.parts.push_back(boxPart(
    "apron", { 0.04, 0.02 - 0.5 * thickness, 0.36 }, { 0.34, 0.02 + 0.5 * thickness, 0.48 }));
  Warnings warnings;
  EXPECT_TRUE(analyzeModel(model, PartAnalysisOptions(), warnings).ok());
  EXPECT_EQ(model.contacts.size(), 1u);
  for (Contact& contact : model.contacts)
  {
    contact.jointType = "mortise_and_tenon";
    contact.tenonPart = 1;
    contact.mortisePart = 0;
  }
  model.jointsInferred = true;
  return model;
}

TEST(PartRefinement, JointsThatFitAreLeftAsTheyAre)
{
  Model model = legAndApron(0.02);
  const Model before = model;
  ASSERT_TRUE(jointFits(model, model.contacts[0], PartRefinementOptions()));
  PartRefinementReport report;
  Warnings warnings;
  ASSERT_TRUE(refineParts(model, PartRefinementOptions(), report, warnings).ok());
  EXPECT_EQ(report.joints, 1);
  EXPECT_EQ(report.violatedBefore, 0);
  EXPECT_TRUE(report.refinedParts.empty());
  for (std::size_t p = 0; p < model.parts.size(); ++p)
  {
    EXPECT_EQ(model.parts[p].vertices, before.parts[p].vertices);
  }
}

TEST(PartRefinement, AThickTenonPartAndAThinMortisePartMeetHalfWay)
{
  // The apron is 100 mm thick: its 33 mm tenon cannot stand in the 40 mm leg
  // with walls of 10% of the leg's depth (4 mm) on both sides.
  Model model = legAndApron(0.1);
  const PartRefinementOptions options;
  ASSERT_FALSE(jointFits(model, model.contacts[0], options));
  const Model before = model;
  PartRefinementReport report;
  Warnings warnings;
  ASSERT_TRUE(refineParts(model, options, report, warnings).ok());
  EXPECT_TRUE(report.feasible);
  EXPECT_EQ(report.violatedBefore, 1);
  EXPECT_TRUE(jointFits(model, model.contacts[0], options));
  // The closest sides make the constraint tight: t/6 = L/2 - 4 mm for the
  // apron's thickness t and the leg's side L across it (y); the leg's side
  // along the tenon (x) is kept.
  const Part& leg = model.parts[0];
  const Part& apron = model.parts[1];
  const AlignedBox legBounds = boundingBox(leg.vertices);
  const double legAcross = legBounds.max.y() - legBounds.min.y();
  EXPECT_NEAR(legBounds.max.x() - legBounds.min.x(), 0.04, 1e-9);
  EXPECT_LT(apron.box.extent[2], 0.1 - 1e-4);
  EXPECT_GT(legAcross, 0.04 + 1e-4);
  EXPECT_NEAR(apron.box.extent[2] / 6.0, 0.5 * legAcross - 0.004, 1e-9);
  // Each scaled about its centre: the mesh's bounding box is the new box.
  for (int p : { 0, 1 })
  {
    const Part& part = model.parts[static_cast<std::size_t>(p)];
    const AlignedBox bounds = boundingBox(part.vertices);
    const Eigen::Vector3d sides = bounds.max - bounds.min;
    Eigen::Vector3d sorted = sides;
    std::sort(sorted.data(), sorted.data() + 3, std::greater<double>());
    EXPECT_TRUE(sorted.isApprox(part.box.extent, 1e-9)) << sorted.transpose();
    EXPECT_TRUE((0.5 * (bounds.max + bounds.min))
                  .isApprox(before.parts[static_cast<std::size_t>(p)].box.center, 1e-9));
    EXPECT_NEAR(part.area, surfaceArea(part.vertices, part.faces), 1e-12);
  }
  // The lengths do not change: nothing asks them to.
  EXPECT_NEAR(leg.box.extent[0], 0.5, 1e-9);
  EXPECT_NEAR(apron.box.extent[0], 0.3, 1e-9);
  ASSERT_EQ(report.refinedParts, (std::vector<int>{ 0, 1 }));

  // Joint forming refines before it cuts: the tenon then lies in the leg.
  Model formed = before;
  JointFormingReport forming;
  ASSERT_TRUE(formJoints(formed, JointFormingOptions(), forming, warnings).ok());
  EXPECT_EQ(forming.formed, 1);
  EXPECT_EQ(forming.refinement.refinedParts, (std::vector<int>{ 0, 1 }));
  std::string reason;
  EXPECT_TRUE(isSolid(formed.parts[0], reason)) << reason;
  EXPECT_TRUE(isSolid(formed.parts[1], reason)) << reason;
  EXPECT_LT(intersectionVolume(formed.parts[0], formed.parts[1]), 1e-12);
}

TEST(PartRefinement, ATenonThatWouldComeOutOfTheFarSideShortensItsPart)
{
  // The apron reaches 30 mm into the 40 mm leg: its tenon (2/3 of 40 mm)
  // would come out of the far side.
  Model model = legAndApron(0.02);
  for (Eigen::Index v = 0; v < model.parts[1].vertices.rows(); ++v)
  {
    if (model.parts[1].vertices(v, 0) < 0.05)
    {
      model.parts[1].vertices(v, 0) = 0.01;
    }
  }
  reanalyseAsApronIntoLeg(model);
  Warnings warnings;
  ASSERT_FALSE(model.contacts.empty());
  ASSERT_FALSE(jointFits(model, model.contacts[0], PartRefinementOptions()));
  PartRefinementReport report;
  ASSERT_TRUE(refineParts(model, PartRefinementOptions(), report, warnings).ok());
  EXPECT_TRUE(jointFits(model, model.contacts[0], PartRefinementOptions()));
  EXPECT_LT(model.parts[1].box.extent[0], 0.33 - 1e-4);
}

TEST(PartRefinement, ImpossibleJointsLeaveTheModelWithAWarning)
{
  Model model = legAndApron(0.1);
  const Model before = model;
  PartRefinementOptions options;
  options.minimumScale = 0.99; // no room to move
  options.maximumScale = 1.01;
  PartRefinementReport report;
  Warnings warnings;
  ASSERT_TRUE(refineParts(model, options, report, warnings).ok());
  EXPECT_FALSE(report.feasible);
  EXPECT_EQ(report.unfitted, (std::vector<int>{ 0 }));
  EXPECT_TRUE(report.refinedParts.empty());
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("0 ('apron' into 'leg')"), std::string::npos) << warnings[0];
  EXPECT_EQ(model.parts[1].vertices, before.parts[1].vertices);
  options.wallFraction = 0.5; // out of range
  EXPECT_FALSE(refineParts(model, options, report, warnings).ok());
}

TEST(PartRefinement, JointsThatCannotFitWithTheOthersAreLeftOut)
{
  // Two aprons into one leg: each keeps the leg's depth along it, so the
  // leg cannot grow across either; the thin apron's tenon fits, the 120 mm
  // one's would need it 96 mm thick (it may shrink to 90%): it is left out,
  // alone named.
  Model model;
  model.parts.push_back(boxPart("leg", { 0.0, 0.0, 0.0 }, { 0.04, 0.04, 0.5 }));
  model.parts.push_back(boxPart("thick", { 0.04, -0.04, 0.35 }, { 0.34, 0.08, 0.49 }));
  model.parts.push_back(boxPart("thin", { 0.01, 0.04, 0.36 }, { 0.03, 0.34, 0.48 }));
  Warnings warnings;
  ASSERT_TRUE(analyzeModel(model, PartAnalysisOptions(), warnings).ok());
  for (Contact& contact : model.contacts)
  {
    if (contact.parts[0] == 0 || contact.parts[1] == 0)
    {
      contact.jointType = "mortise_and_tenon";
      contact.tenonPart = contact.parts[0] == 0 ? contact.parts[1] : contact.parts[0];
      contact.mortisePart = 0;
    }
  }
  PartRefinementOptions options;
  options.minimumScale = 0.9;
  PartRefinementReport report;
  warnings.clear();
  ASSERT_TRUE(refineParts(model, options, report, warnings).ok());
  EXPECT_FALSE(report.feasible);
  ASSERT_EQ(report.unfitted.size(), 1u);
  const Contact& left = model.contacts[static_cast<std::size_t>(report.unfitted[0])];
  EXPECT_EQ(left.tenonPart, 1);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("'thick' into 'leg'"), std::string::npos) << warnings[0];
}

TEST(PartRefinement, CongruentPartsStayCongruent)
{
  // The legs reach 20 mm into the 30 mm top.
  Model table = testing::makeFiveBoxTable();
  for (Part& part : table.parts)
  {
    part.material = Material::Wood;
  }
  for (int leg = 0; leg < 4; ++leg)
  {
    Part& part = table.parts[static_cast<std::size_t>(leg)];
    for (Eigen::Index v = 0; v < part.vertices.rows(); ++v)
    {
      if (part.vertices(v, 2) > 0.69)
      {
        part.vertices(v, 2) = 0.72;
      }
    }
  }
  Warnings warnings;
  ASSERT_TRUE(analyzeModel(table, PartAnalysisOptions(), warnings).ok());
  ASSERT_FALSE(table.repetitions.empty());
  for (Contact& contact : table.contacts)
  {
    contact.jointType = "mortise_and_tenon";
    contact.tenonPart = std::min(contact.parts[0], contact.parts[1]);
    contact.mortisePart = 4;
  }
  // Tenons 2/3 of the top's depth and walls of 20% of it: the tenons would
  // end 10 mm above the top's upper face less the wall, so the legs shorten
  // (the top keeps its thickness, the depth of the mortises), all alike, and
  // their ends stay in the top.
  PartRefinementOptions options;
  options.wallFraction = 0.2;
  PartRefinementReport report;
  ASSERT_TRUE(refineParts(table, options, report, warnings).ok());
  ASSERT_TRUE(report.feasible);
  for (const Contact& contact : table.contacts)
  {
    EXPECT_TRUE(jointFits(table, contact, options));
  }
  EXPECT_EQ(report.refinedParts, (std::vector<int>{ 0, 1, 2, 3 }));
  EXPECT_LT(table.parts[0].box.extent[0], 0.72 - 1e-3);
  for (int leg = 0; leg < 4; ++leg)
  {
    const Part& part = table.parts[static_cast<std::size_t>(leg)];
    EXPECT_TRUE(part.box.extent.isApprox(table.parts[0].box.extent, 1e-9));
    EXPECT_GE(part.vertices.col(2).maxCoeff(), 0.7 - 1e-9); // still in the top
  }
}

TEST(PartRefinement, ARakedLegThatGrowsStaysOnTheFloor)
{
  // The thick apron and thin leg of AThickTenonPartAndAThinMortisePartMeetHalfWay,
  // raked 10 degrees about x (z up): the leg grows across y about its
  // centre, which takes its lower corner below the floor; it is set back on
  // the floor (without keepFloor, the paper's refinement, it is not).
  Model model = legAndApron(0.1);
  const Eigen::Affine3d rake(Eigen::AngleAxisd(10.0 * 3.14159265358979 / 180.0, Eigen::Vector3d::UnitX()));
  for (Part& part : model.parts)
  {
    part.vertices = (part.vertices * rake.linear().transpose()).eval();
  }
  reanalyseAsApronIntoLeg(model);
  Warnings warnings;
  model.up = Eigen::Vector3d::UnitZ();
  const double floor = model.parts[0].vertices.col(2).minCoeff();
  ASSERT_LT(floor, model.parts[1].vertices.col(2).minCoeff());
  const Model before = model;
  PartRefinementReport report;
  ASSERT_TRUE(refineParts(model, PartRefinementOptions(), report, warnings).ok());
  ASSERT_FALSE(report.refinedParts.empty());
  EXPECT_NEAR(model.parts[0].vertices.col(2).minCoeff(), floor, 1e-12);
  const AlignedBox leg = boundingBox(model.parts[0].vertices);
  EXPECT_GT(leg.max.y() - leg.min.y(), boundingBox(before.parts[0].vertices).max.y() - boundingBox(before.parts[0].vertices).min.y() + 1e-4);
  Model paper = before;
  PartRefinementOptions centred;
  centred.keepFloor = false;
  ASSERT_TRUE(refineParts(paper, centred, report, warnings).ok());
  EXPECT_LT(paper.parts[0].vertices.col(2).minCoeff(), floor - 5e-5);
}

} // namespace
} // namespace mesh2fab
