// Joint forming: tenons and mortises cut into a table built for the test.
#include "JointForming.h"
#include "PartAnalysis.h"
#include "Primitives.h"
#include "TestShapes.h"

#include <gtest/gtest.h>

namespace mesh2fab
{
namespace
{
using testing::boxPart;
using testing::joined;
} // namespace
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
  const Model before = table;
  JointFormingReport report;
  Warnings warnings;
  JointFormingOptions alone;
  alone.alternatives = false;
  ASSERT_TRUE(formJoints(table, alone, report, warnings).ok());
  EXPECT_EQ(report.formed, 3);
  ASSERT_EQ(report.skippedReasons.size(), 1u);
  EXPECT_NE(report.skippedReasons[0].find("'leg0' is not closed"), std::string::npos)
    << report.skippedReasons[0];
  EXPECT_EQ(warnings.size(), 1u);
  ASSERT_EQ(report.status.size(), 4u);
  EXPECT_EQ(report.status[static_cast<std::size_t>(report.skippedContacts[0])], "not formed");

  // With the joiner's alternatives (the default), the open leg can take no
  // tenon and no dowel holes: it is screwed, and the note says why.
  table = before;
  ASSERT_TRUE(formJoints(table, JointFormingOptions(), report, warnings).ok());
  EXPECT_EQ(report.formed, 3);
  EXPECT_TRUE(report.skippedContacts.empty());
  int screwed = 0;
  for (std::size_t c = 0; c < table.contacts.size(); ++c)
  {
    if (table.contacts[c].jointType == "screw")
    {
      ++screwed;
      EXPECT_EQ(report.status[c], "marked");
      EXPECT_NE(report.notes[c].find("mortise_and_tenon: part 'leg0' is not closed"),
        std::string::npos)
        << report.notes[c];
      EXPECT_NE(report.notes[c].find("made as screw instead"), std::string::npos);
    }
    else
    {
      EXPECT_EQ(table.contacts[c].jointType, "mortise_and_tenon");
      EXPECT_EQ(report.status[c], "cut");
    }
  }
  EXPECT_EQ(screwed, 1);
  EXPECT_EQ(table.parts[0].vertices, before.parts[0].vertices);
}

TEST(JointForming, FastenersAreMarkedNotCut)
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
  EXPECT_EQ(report.otherTypes, 0);
  EXPECT_EQ(report.formedByType["screw"], 4);
  EXPECT_EQ(table.parts[4].vertices, before.parts[4].vertices);
  // Per screw its axis, through the top's 30 mm from above the contact point
  // and 90 mm down into the leg, and its ring where it enters: radius 1/6 of the top's 0.03.
  ASSERT_EQ(report.markers.size(), 8u);
  for (std::size_t m = 0; m < 8; m += 2)
  {
    const JointMarker& axis = report.markers[m];
    const JointMarker& ring = report.markers[m + 1];
    EXPECT_EQ(axis.type, "screw");
    ASSERT_EQ(axis.points.size(), 2u);
    EXPECT_FALSE(axis.closed);
    const double z = table.contacts[static_cast<std::size_t>(axis.contact)].point.z();
    EXPECT_NEAR(z, 0.7, 0.005);
    EXPECT_NEAR(axis.points[0].z(), z + 0.03, 1e-9);
    EXPECT_NEAR(axis.points[1].z(), z - 0.09, 1e-9);
    EXPECT_NEAR((axis.points[0] - axis.points[1]).normalized().z(), 1.0, 1e-9);
    EXPECT_TRUE(ring.closed);
    EXPECT_EQ(ring.contact, axis.contact);
    for (const Eigen::Vector3d& p : ring.points)
    {
      EXPECT_NEAR((p - axis.points[0]).norm(), 0.005, 1e-9);
    }
  }
  for (Contact& contact : table.contacts)
  {
    contact.jointType = "hinge";
  }
  ASSERT_TRUE(formJoints(table, JointFormingOptions(), report, warnings).ok());
  EXPECT_EQ(report.otherTypes, 4);
  EXPECT_TRUE(report.markers.empty());
  JointFormingOptions bad;
  bad.clearanceMm = -1.0;
  EXPECT_FALSE(formJoints(table, bad, report, warnings).ok());
}

// Two parts analysed and given one screwed contact at `point` (for parts
// whose surfaces do not meet: one inside the other).
Model givenContact(Part a, Part b, const Eigen::Vector3d& point)
{
  Model model;
  model.parts = { std::move(a), std::move(b) };
  Warnings warnings;
  EXPECT_TRUE(analyzeModel(model, PartAnalysisOptions(), warnings).ok());
  model.contacts.resize(1);
  model.contacts[0].parts = { { 0, 1 } };
  model.contacts[0].point = point;
  model.contacts[0].jointType = "screw";
  model.jointsInferred = true;
  return model;
}

// Joint forming without part refinement (the parts keep their sizes).
bool formUnrefined(Model& model, JointFormingReport& report, Warnings& warnings)
{
  JointFormingOptions options;
  options.refine = false;
  return formJoints(model, options, report, warnings).ok();
}

void expectSolidsApart(const Model& model)
{
  for (std::size_t p = 0; p < model.parts.size(); ++p)
  {
    std::string reason;
    EXPECT_TRUE(isSolid(model.parts[p], reason)) << model.parts[p].name << ": " << reason;
    for (std::size_t q = p + 1; q < model.parts.size(); ++q)
    {
      EXPECT_LT(intersectionVolume(model.parts[p], model.parts[q]), 1e-12)
        << model.parts[p].name << " and " << model.parts[q].name;
    }
  }
}

TEST(JointForming, DowelsAreDrilledIntoBothPartsAndAdded)
{
  // An apron 300 x 80 x 20 mm butting into a 40 mm leg: stock dowels of 6 mm
  // (nearest a third of 20 mm), two across the 80 mm width, three diameters
  // into the apron and up to three into the leg.
  Model model = joined(boxPart("leg", { 0.0, 0.0, 0.0 }, { 0.04, 0.04, 0.5 }),
    boxPart("apron", { 0.04, 0.01, 0.38 }, { 0.34, 0.03, 0.46 }),
    "dowel");
  const Model before = model;
  JointFormingReport report;
  Warnings warnings;
  ASSERT_TRUE(formJoints(model, JointFormingOptions(), report, warnings).ok());
  EXPECT_EQ(report.formed, 1);
  EXPECT_EQ(report.formedParts, (std::vector<int>{ 0, 1 }));
  ASSERT_EQ(report.addedParts, (std::vector<int>{ 2, 3 }));
  ASSERT_EQ(model.parts.size(), 4u);
  const double d = 0.006;
  const double length = std::min(2.0 / 3.0 * 0.04, 3.0 * d) + 3.0 * d;
  for (int p : { 2, 3 })
  {
    const Part& dowel = model.parts[static_cast<std::size_t>(p)];
    EXPECT_EQ(dowel.material, Material::Wood);
    EXPECT_NEAR(dowel.box.extent[0], length, 1e-12);
    EXPECT_NEAR(dowel.box.extent[1], d, 1e-12);
    EXPECT_NEAR(std::abs(dowel.box.axes.col(0).x()), 1.0, 1e-12);
    // Across the apron's width (z) at a quarter from each edge.
    EXPECT_NEAR(dowel.box.center.z(), p == 2 ? 0.40 : 0.44, 1e-9);
  }
  EXPECT_EQ(model.repetitions.size(), 1u); // the two dowels are congruent
  expectSolidsApart(model);
  // The holes are the dowels grown by the clearance: the two parts lost more
  // than the dowels' volume.
  const double dowels = solidVolume(model.parts[2]) + solidVolume(model.parts[3]);
  const double lost = solidVolume(before.parts[0]) + solidVolume(before.parts[1]) -
    solidVolume(model.parts[0]) - solidVolume(model.parts[1]);
  EXPECT_GT(lost, dowels);
  EXPECT_LT(lost, 1.2 * dowels);
  const std::vector<CutListRow> rows = cutList(model);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[2].parts.size(), 2u);
}

// Forms the one fastener of a model of two parts and gives its axis.
void formFastener(Model& model, JointMarker& axis)
{
  JointFormingReport report;
  Warnings warnings;
  ASSERT_TRUE(formJoints(model, JointFormingOptions(), report, warnings).ok());
  ASSERT_EQ(report.markers.size(), 2u); // the axis and the ring
  axis = report.markers[0];
  ASSERT_EQ(axis.points.size(), 2u);
}

TEST(JointForming, AFastenerNearALegsFootCrossesTheLegNotItsLength)
{
  // A 40 mm steel leg 700 mm tall and a stretcher bolted to its side at its
  // foot, set 4 mm into it (as a reformed model leaves them): the contact is
  // nearer the leg's end face than its side in the leg's own proportions, but
  // the bolt goes across the leg, through its 40 mm and into the stretcher,
  // its axis horizontal.
  for (const char* type : { "bolt", "screw", "rivet" })
  {
    Model model = joined(boxPart("leg", { 0.0, 0.0, 0.0 }, { 0.04, 0.04, 0.7 }, Material::Metal),
      boxPart("stretcher", { 0.036, 0.01, 0.0 }, { 0.44, 0.03, 0.02 }, Material::Metal),
      type);
    JointMarker axis;
    ASSERT_NO_FATAL_FAILURE(formFastener(model, axis)) << type;
    const Eigen::Vector3d direction = (axis.points[1] - axis.points[0]).normalized();
    EXPECT_NEAR(direction.x(), 1.0, 1e-9) << type;
    // A bolt or a screw enters on the leg's far side; a rivet, 30 mm long
    // at most, is sunk into the leg. Each stays within the model's height.
    const double length = (axis.points[1] - axis.points[0]).norm();
    if (std::string(type) == "rivet")
    {
      EXPECT_NEAR(length, 0.03, 1e-9);
      EXPECT_GT(axis.points[1].x(), 0.04 + 1e-3);
    }
    else
    {
      EXPECT_NEAR(axis.points[0].x(), 0.0, 4e-3) << type;
      // Through the leg and into the stretcher by three times the leg's 40
      // mm, the screw within its 120 mm.
      EXPECT_NEAR(length, std::string(type) == "screw" ? 0.12 : 0.16, 4e-3) << type;
    }
    for (const Eigen::Vector3d& p : axis.points)
    {
      EXPECT_NEAR(p.z(), 0.01, 0.005) << type;
    }
  }
}

TEST(JointForming, AFastenerIsNoLongerThanOneCanBuy)
{
  // A 40 mm post under a 150 mm block, screwed: the screw is the longest
  // stock one, 120 mm, sunk into the block and biting 30 mm into the post,
  // not 450 mm down it (three times the block).
  Model model = joined(boxPart("block", { -0.1, -0.1, 0.7 }, { 0.1, 0.1, 0.85 }, Material::Wood),
    boxPart("post", { -0.02, -0.02, 0.0 }, { 0.02, 0.02, 0.7 }, Material::Wood),
    "screw");
  JointMarker axis;
  ASSERT_NO_FATAL_FAILURE(formFastener(model, axis));
  const double low = std::min(axis.points[0].z(), axis.points[1].z());
  const double high = std::max(axis.points[0].z(), axis.points[1].z());
  EXPECT_NEAR(high - low, 0.12, 1e-9);
  // (at the contact point, which the samples find within 3 mm)
  EXPECT_NEAR(low, 0.67, 3e-3);
  EXPECT_NEAR(axis.points[0].x(), 0.0, 3e-3);
}

TEST(JointForming, AFastenerAxisStaysInsideItsParts)
{
  // A post bolted on top of a hollow steel tube (100 mm across, 5 mm wall),
  // set 2 mm into its wall: the tube's box is 100 mm deep along the bolt, but
  // the bolt goes through the wall only, not across the hollow and out of the
  // tube's far side.
  Part tube = testing::makePart("tube",
    transformed(makeTube(0.05, 0.045, 0.6, 32),
      Eigen::Translation3d(0.0, 0.0, 0.05) * Eigen::AngleAxisd(0.5 * M_PI, Eigen::Vector3d::UnitY())));
  tube.material = Material::Metal;
  Model model = joined(std::move(tube), boxPart("post", { 0.285, -0.015, 0.098 }, { 0.315, 0.015, 0.398 }, Material::Metal), "bolt");
  JointMarker axis;
  ASSERT_NO_FATAL_FAILURE(formFastener(model, axis));
  const Eigen::Vector3d direction = (axis.points[1] - axis.points[0]).normalized();
  EXPECT_GT(std::abs(direction.z()), 0.98); // (across a facet of the 32-sided tube)
  const double low = std::min(axis.points[0].z(), axis.points[1].z());
  const double high = std::max(axis.points[0].z(), axis.points[1].z());
  EXPECT_GT(low, 0.088);  // within the top wall (0.095 to 0.1), a step of the clip below it
  EXPECT_LT(low, 0.099);
  EXPECT_GT(high, 0.15);  // into the post
  EXPECT_LT(high, 0.399);
}

TEST(JointForming, ALegWeldedUnderASheetIsWeldedRoundItsTop)
{
  // A 30 mm tube leg under the corner of a 2 mm steel seat sheet: the sheet
  // is the smaller part by volume, but the seam runs round the leg's top, not
  // along a section of the sheet.
  Model model = joined(boxPart("seat", { 0.0, 0.0, 0.45 }, { 0.4, 0.4, 0.452 }, Material::Metal),
    boxPart("leg", { 0.0, 0.0, 0.0 }, { 0.03, 0.03, 0.45 }, Material::Metal),
    "weld");
  JointFormingReport report;
  Warnings warnings;
  ASSERT_TRUE(formJoints(model, JointFormingOptions(), report, warnings).ok());
  ASSERT_EQ(report.markers.size(), 1u);
  const JointMarker& seam = report.markers[0];
  ASSERT_GE(seam.points.size(), 4u);
  Eigen::Vector3d lo = seam.points[0], hi = seam.points[0];
  for (const Eigen::Vector3d& p : seam.points)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  // Within the leg's 30 x 30 mm, just under the sheet.
  EXPECT_LT((hi - lo).head<2>().maxCoeff(), 0.031);
  EXPECT_GT((hi - lo).head<2>().maxCoeff(), 0.02);
  EXPECT_GT(lo.z(), 0.44);
  EXPECT_LT(hi.z(), 0.452);
}

TEST(JointForming, APairTaggedNoneIsJoinedUnlessOtherJointsHoldIt)
{
  // A leg under a top, and an apron joined to both: the leg and the top may
  // only touch. Without the apron's joints nothing holds the top to the leg,
  // and the pair gets a screw (wood), a bolt (wood and metal) or a weld
  // (metal).
  auto build = [](Material legMaterial, bool apron)
  {
    Model model;
    model.parts = { boxPart("leg", { 0.0, 0.0, 0.0 }, { 0.05, 0.05, 0.7 }, legMaterial),
      boxPart("top", { 0.0, 0.0, 0.7 }, { 0.6, 0.4, 0.72 }) };
    if (apron)
    {
      model.parts.push_back(boxPart("apron", { 0.05, 0.0, 0.6 }, { 0.55, 0.02, 0.7 }));
    }
    Warnings warnings;
    EXPECT_TRUE(analyzeModel(model, PartAnalysisOptions(), warnings).ok());
    EXPECT_EQ(model.contacts.size(), apron ? 3u : 1u);
    for (Contact& contact : model.contacts)
    {
      const bool legAndTop = (contact.parts[0] == 0 && contact.parts[1] == 1) ||
        (contact.parts[0] == 1 && contact.parts[1] == 0);
      contact.jointType = legAndTop ? "none" : "screw";
      contact.tenonPart = contact.mortisePart = -1;
    }
    model.jointsInferred = true;
    return model;
  };
  auto legAndTop = [](const Model& model)
  {
    for (std::size_t c = 0; c < model.contacts.size(); ++c)
    {
      const auto& p = model.contacts[c].parts;
      if (std::min(p[0], p[1]) == 0 && std::max(p[0], p[1]) == 1)
      {
        return c;
      }
    }
    return model.contacts.size();
  };
  {
    Model model = build(Material::Wood, true);
    JointFormingReport report;
    Warnings warnings;
    ASSERT_TRUE(formJoints(model, JointFormingOptions(), report, warnings).ok());
    const std::size_t c = legAndTop(model);
    ASSERT_LT(c, model.contacts.size());
    EXPECT_EQ(report.status[c], "rests");
    EXPECT_EQ(model.contacts[c].jointType, "none");
    EXPECT_NE(report.notes[c].find("joints elsewhere"), std::string::npos) << report.notes[c];
  }
  for (const auto& [material, expected] : { std::make_pair(Material::Wood, "screw"),
         std::make_pair(Material::Metal, "bolt") })
  {
    Model model = build(material, false);
    JointFormingReport report;
    Warnings warnings;
    ASSERT_TRUE(formJoints(model, JointFormingOptions(), report, warnings).ok());
    ASSERT_EQ(model.contacts.size(), 1u);
    EXPECT_EQ(model.contacts[0].jointType, expected);
    EXPECT_EQ(report.status[0], "marked");
    EXPECT_NE(report.notes[0].find("instead of none"), std::string::npos) << report.notes[0];
    EXPECT_EQ(report.formedByType[expected], 1);
    ASSERT_FALSE(warnings.empty());
    EXPECT_NE(warnings.back().find("inferred as none"), std::string::npos) << warnings.back();
  }
}

TEST(JointForming, DowelsCrossASideToFaceContact)
{
  // A 40 x 40 mm rail lying along the edge of an 18 mm board: the dowels go
  // down through the contact face, two along the rail's 400 mm.
  Model model = joined(boxPart("board", { 0.0, 0.0, 0.0 }, { 0.4, 0.3, 0.018 }),
    boxPart("rail", { 0.0, 0.0, 0.018 }, { 0.4, 0.04, 0.058 }),
    "dowel");
  JointFormingReport report;
  Warnings warnings;
  ASSERT_TRUE(formJoints(model, JointFormingOptions(), report, warnings).ok());
  ASSERT_EQ(report.formed, 1) << (warnings.empty() ? "" : warnings.back());
  ASSERT_EQ(report.addedParts.size(), 2u);
  for (int p : report.addedParts)
  {
    const Part& dowel = model.parts[static_cast<std::size_t>(p)];
    EXPECT_NEAR(std::abs(dowel.box.axes.col(0).z()), 1.0, 1e-12);
    EXPECT_NEAR(dowel.box.extent[1], 0.014, 1e-12); // stock 14 mm, nearest 40/3
    EXPECT_NEAR(dowel.box.center.y(), 0.02, 1e-9);  // under the rail's middle
    // It crosses the contact face at z = 0.018.
    EXPECT_LT(dowel.vertices.col(2).minCoeff(), 0.018 - 1e-3);
    EXPECT_GT(dowel.vertices.col(2).maxCoeff(), 0.018 + 1e-3);
  }
  EXPECT_NEAR(model.parts[2].box.center.x(), 0.1, 1e-9);
  EXPECT_NEAR(model.parts[3].box.center.x(), 0.3, 1e-9);
  expectSolidsApart(model);

  // Boards that meet at an edge only share no face for dowels, nor does a
  // tenon on one stand in the other.
  for (const char* type : { "dowel", "mortise_and_tenon" })
  {
    Model corner = joined(boxPart("a", { 0.0, 0.0, 0.0 }, { 0.3, 0.2, 0.018 }),
      boxPart("b", { 0.3, 0.2, 0.0 }, { 0.6, 0.4, 0.018 }),
      type);
    corner.contacts[0].tenonPart = 0;
    corner.contacts[0].mortisePart = 1;
    const Model before = corner;
    JointFormingOptions alone;
    alone.alternatives = false;
    ASSERT_TRUE(formJoints(corner, alone, report, warnings).ok());
    EXPECT_EQ(report.formed, 0) << type;
    EXPECT_TRUE(report.addedParts.empty());
    ASSERT_EQ(report.skippedReasons.size(), 1u) << type;
    EXPECT_NE(report.skippedReasons[0].find(type[0] == 'd' ? "share no face" : "does not meet"),
      std::string::npos)
      << report.skippedReasons[0];
    EXPECT_EQ(corner.parts[1].vertices, before.parts[1].vertices);
  }
}

TEST(JointForming, DovetailsAtACornerGoThrough)
{
  // A top 18 mm thick between two sides, flush with their tops: at each end
  // six tails (300 mm / 3 thicknesses) through the side.
  Model model;
  model.parts = { boxPart("left", { 0.0, 0.0, 0.0 }, { 0.018, 0.3, 0.5 }),
    boxPart("top", { 0.018, 0.0, 0.482 }, { 0.418, 0.3, 0.5 }),
    boxPart("right", { 0.418, 0.0, 0.0 }, { 0.436, 0.3, 0.5 }) };
  Warnings warnings;
  ASSERT_TRUE(analyzeModel(model, PartAnalysisOptions(), warnings).ok());
  ASSERT_EQ(model.contacts.size(), 2u);
  for (Contact& contact : model.contacts)
  {
    contact.jointType = "dovetail";
    contact.tenonPart = 1;
    contact.mortisePart = contact.parts[0] == 1 ? contact.parts[1] : contact.parts[0];
  }
  const Model before = model;
  JointFormingReport report;
  ASSERT_TRUE(formJoints(model, JointFormingOptions(), report, warnings).ok());
  EXPECT_EQ(report.formed, 2) << (warnings.empty() ? "" : warnings.back());
  expectSolidsApart(model);
  // The tails reach through each side: the top now spans the whole width.
  EXPECT_NEAR(model.parts[1].vertices.col(0).minCoeff(), 0.0, 1e-9);
  EXPECT_NEAR(model.parts[1].vertices.col(0).maxCoeff(), 0.436, 1e-9);
  const double gained = solidVolume(model.parts[1]) - solidVolume(before.parts[1]);
  const double lost = solidVolume(before.parts[0]) - solidVolume(model.parts[0]);
  // Tails 1/4 to 1/4 + 2 x 0.018 / 6 of the 50 mm pitch wide, 18 x 18 mm.
  const double tails = 6 * 0.018 * 0.018 * (0.025 + 0.018 / 6.0);
  EXPECT_NEAR(gained, 2 * tails, 1e-9);
  EXPECT_GT(lost, tails);
  EXPECT_LT(lost, 1.1 * tails);
}

TEST(JointForming, DovetailsAwayFromACornerSlide)
{
  // A shelf into the middle of a side: one flared tongue across its width.
  Model model = joined(boxPart("side", { 0.0, 0.0, 0.0 }, { 0.018, 0.3, 0.5 }),
    boxPart("shelf", { 0.018, 0.0, 0.2 }, { 0.418, 0.3, 0.218 }),
    "dovetail");
  model.contacts[0].tenonPart = 1;
  model.contacts[0].mortisePart = 0;
  const Model before = model;
  JointFormingReport report;
  Warnings warnings;
  ASSERT_TRUE(formJoints(model, JointFormingOptions(), report, warnings).ok());
  EXPECT_EQ(report.formed, 1);
  expectSolidsApart(model);
  // 2/3 of the side's 18 mm deep, from 6 mm thick at the shoulder, flaring 1:6.
  const double d = 0.012, h0 = 0.003;
  const double tongue = 0.3 * d * (2 * h0 + d / 6.0);
  EXPECT_NEAR(solidVolume(model.parts[1]) - solidVolume(before.parts[1]), tongue, 1e-10);
  EXPECT_NEAR(model.parts[1].vertices.col(0).minCoeff(), 0.018 - d, 1e-9);
}

TEST(JointForming, HalfLapsInterlockCrossingParts)
{
  // Two 40 mm stretchers crossing in one plane.
  Model model = joined(boxPart("along_x", { -0.3, -0.02, 0.0 }, { 0.3, 0.02, 0.04 }),
    boxPart("along_y", { -0.02, -0.3, 0.0 }, { 0.02, 0.3, 0.04 }),
    "half_lap");
  const Model before = model;
  JointFormingReport report;
  Warnings warnings;
  ASSERT_TRUE(formJoints(model, JointFormingOptions(), report, warnings).ok());
  EXPECT_EQ(report.formed, 1) << (warnings.empty() ? "" : warnings.back());
  expectSolidsApart(model);
  // Each lost half the 40 mm cube where they cross (and a clearance sliver).
  const double half = 0.5 * 0.04 * 0.04 * 0.04;
  for (int p : { 0, 1 })
  {
    const double lost = solidVolume(before.parts[static_cast<std::size_t>(p)]) -
      solidVolume(model.parts[static_cast<std::size_t>(p)]);
    EXPECT_GT(lost, half);
    EXPECT_LT(lost, 1.05 * half);
  }
  // Parts that do not overlap cannot be half-lapped.
  Model stacked = joined(boxPart("low", { -0.3, -0.02, 0.0 }, { 0.3, 0.02, 0.04 }),
    boxPart("high", { -0.02, -0.3, 0.04 }, { 0.02, 0.3, 0.08 }),
    "half_lap");
  JointFormingOptions alone;
  alone.alternatives = false;
  ASSERT_TRUE(formJoints(stacked, alone, report, warnings).ok());
  EXPECT_EQ(report.formed, 0);
  ASSERT_EQ(report.skippedReasons.size(), 1u);
  EXPECT_NE(report.skippedReasons[0].find("do not overlap"), std::string::npos);
}

TEST(JointForming, WeldsAreMarkedByTheirSeam)
{
  // A rod of radius 10 mm standing on a plate 10 mm thick.
  Part rod = testing::makePart("rod",
    transformed(makeCylinder(0.01, 0.3), Eigen::Affine3d(Eigen::Translation3d(0.1, 0.1, 0.01))));
  rod.material = Material::Metal;
  Model model = joined(boxPart("plate", { 0.0, 0.0, 0.0 }, { 0.2, 0.2, 0.01 }, Material::Metal),
    std::move(rod),
    "weld");
  const Model before = model;
  JointFormingReport report;
  Warnings warnings;
  ASSERT_TRUE(formJoints(model, JointFormingOptions(), report, warnings).ok());
  EXPECT_EQ(report.formed, 0);
  EXPECT_EQ(report.formedByType["weld"], 1);
  ASSERT_EQ(report.markers.size(), 1u);
  const JointMarker& seam = report.markers[0];
  EXPECT_TRUE(seam.closed);
  EXPECT_GE(seam.points.size(), 32u); // round the rod's 32 sides
  // Just above the plate (a tenth of the rod's thickness), on the rod's wall.
  const double z = model.contacts[0].point.z() + 0.1 * model.parts[1].box.extent[2];
  EXPECT_GT(z, 0.01);
  EXPECT_LT(z, 0.0126);
  for (const Eigen::Vector3d& p : seam.points)
  {
    EXPECT_NEAR(p.z(), z, 1e-9);
    const double r = std::hypot(p.x() - 0.1, p.y() - 0.1);
    EXPECT_LE(r, 0.01 + 1e-9);
    EXPECT_GE(r, 0.01 * std::cos(M_PI / 32.0) - 1e-9);
  }
  EXPECT_EQ(model.parts[1].vertices, before.parts[1].vertices);
}

TEST(JointForming, PartsThatEnterEachOtherAreTrimmedToButt)
{
  // A leg 40 x 40 mm reaching 20 mm into a top 20 mm thick (its top at 720):
  // screwed, the leg is trimmed to the top's underside.
  Model model = joined(boxPart("top", { -0.2, -0.2, 0.70 }, { 0.2, 0.2, 0.72 }),
    boxPart("leg", { -0.02, -0.02, 0.0 }, { 0.02, 0.02, 0.72 }),
    "screw");
  const Model before = model;
  JointFormingReport report;
  Warnings warnings;
  ASSERT_TRUE(formJoints(model, JointFormingOptions(), report, warnings).ok());
  ASSERT_EQ(report.trimmedParts, std::vector<int>{ 1 });
  EXPECT_NEAR(report.trimmedVolume, 0.04 * 0.04 * 0.02, 1e-12);
  EXPECT_NEAR(model.parts[1].vertices.col(2).maxCoeff(), 0.70, 1e-12);
  EXPECT_NEAR(model.parts[1].box.extent[0], 0.70, 1e-12);
  EXPECT_EQ(model.parts[0].vertices, before.parts[0].vertices);
  EXPECT_EQ(report.status[0], "marked");
  EXPECT_NE(report.notes[0].find("'leg' trimmed to butt against 'top'"), std::string::npos)
    << report.notes[0];
  expectSolidsApart(model);

  // Off, the overlap stays.
  Model kept = before;
  JointFormingOptions untrimmed;
  untrimmed.trimOverlaps = false;
  ASSERT_TRUE(formJoints(kept, untrimmed, report, warnings).ok());
  EXPECT_TRUE(report.trimmedParts.empty());
  EXPECT_NEAR(intersectionVolume(kept.parts[0], kept.parts[1]), 0.04 * 0.04 * 0.02, 1e-12);

  // A leg through a shelf: trimming the leg would cut it in two, so the
  // shelf is holed round it instead.
  Model through = joined(boxPart("shelf", { -0.2, -0.2, 0.30 }, { 0.2, 0.2, 0.32 }),
    boxPart("leg", { -0.02, -0.02, 0.0 }, { 0.02, 0.02, 0.72 }),
    "screw");
  const Model throughBefore = through;
  ASSERT_TRUE(formJoints(through, JointFormingOptions(), report, warnings).ok());
  ASSERT_EQ(report.trimmedParts, std::vector<int>{ 0 });
  EXPECT_EQ(through.parts[1].vertices, throughBefore.parts[1].vertices);
  EXPECT_NEAR(solidVolume(throughBefore.parts[0]) - solidVolume(through.parts[0]),
    0.04 * 0.04 * 0.02,
    1e-12);
  expectSolidsApart(through);

  // A block wholly inside another cannot be trimmed to butt: without
  // housings it is said. (Their surfaces do not meet, so the contact is given.)
  Model inside = givenContact(boxPart("big", { 0.0, 0.0, 0.0 }, { 0.3, 0.3, 0.3 }),
    boxPart("small", { 0.1, 0.1, 0.1 }, { 0.2, 0.2, 0.2 }),
    Eigen::Vector3d(0.15, 0.15, 0.15));
  const Model insideBefore = inside;
  warnings.clear();
  JointFormingOptions unhoused;
  unhoused.housings = false;
  ASSERT_TRUE(formJoints(inside, unhoused, report, warnings).ok());
  EXPECT_TRUE(report.trimmedParts.empty());
  EXPECT_EQ(report.overlappingContacts, std::vector<int>{ 0 });
  EXPECT_EQ(inside.parts[0].vertices, insideBefore.parts[0].vertices);
  EXPECT_EQ(inside.parts[1].vertices, insideBefore.parts[1].vertices);
  ASSERT_FALSE(warnings.empty());
  EXPECT_NE(warnings[0].find("overlap by 100% of the smaller"), std::string::npos) << warnings[0];

  // With housings (the default) the big block is pocketed from its top down
  // to the small one's underside, to the small one's outline grown by the
  // clearance and the outline's tolerance (0.2 mm each): 100.8 mm square,
  // 200.2 mm deep.
  Model housed = insideBefore;
  ASSERT_TRUE(formJoints(housed, JointFormingOptions(), report, warnings).ok());
  EXPECT_EQ(report.trimmedParts, std::vector<int>{ 0 });
  EXPECT_TRUE(report.overlappingContacts.empty());
  EXPECT_NE(report.notes[0].find("'big' pocketed to house 'small'"), std::string::npos) << report.notes[0];
  EXPECT_EQ(housed.parts[1].vertices, insideBefore.parts[1].vertices);
  EXPECT_NEAR(solidVolume(insideBefore.parts[0]) - solidVolume(housed.parts[0]), 0.1008 * 0.1008 * 0.2002, 2e-6);
  EXPECT_NEAR(housed.parts[0].vertices.col(2).maxCoeff(), 0.3, 1e-12);
  expectSolidsApart(housed);

  // A glass 6 mm thick lying in a tray's thickness, nearer its top: the
  // tray is pocketed from the top (4 mm above the glass, 10 below it).
  Model tray = givenContact(boxPart("tray", { 0.0, 0.0, 0.0 }, { 0.6, 0.4, 0.03 }),
    boxPart("glass", { 0.1, 0.1, 0.02 }, { 0.5, 0.3, 0.026 }),
    Eigen::Vector3d(0.3, 0.2, 0.026));
  const Model trayBefore = tray;
  ASSERT_TRUE(formJoints(tray, JointFormingOptions(), report, warnings).ok());
  EXPECT_EQ(report.trimmedParts, std::vector<int>{ 0 });
  const double lost = solidVolume(trayBefore.parts[0]) - solidVolume(tray.parts[0]);
  EXPECT_GT(lost, 0.4 * 0.2 * 0.01);
  EXPECT_LT(lost, 0.404 * 0.204 * 0.0102); // grown by 1 mm, the cells of its trace aside
  EXPECT_NEAR(tray.parts[0].vertices.col(2).minCoeff(), 0.0, 1e-12);
  expectSolidsApart(tray);

  // A sheet seat 4 mm thick laid through a rail 28 mm deep (its underside
  // 18 mm up the rail): trimming either would cut it in two, and the rail
  // holds too little of the seat to house it. The seat is moved up out of
  // the rail, by 10 mm (to within the search's step), to rest on it.
  Model sunk = givenContact(boxPart("seat", { -0.2, -0.2, 0.018 }, { 0.2, 0.2, 0.022 }),
    boxPart("rail", { -0.2, -0.01, 0.0 }, { 0.2, 0.01, 0.028 }),
    Eigen::Vector3d(0.0, 0.0, 0.02));
  sunk.up = Eigen::Vector3d::UnitZ();
  const Model sunkBefore = sunk;
  warnings.clear();
  JointFormingOptions moving;
  moving.refine = false;
  ASSERT_TRUE(formJoints(sunk, moving, report, warnings).ok());
  EXPECT_TRUE(report.overlappingContacts.empty());
  ASSERT_EQ(report.movedParts, std::vector<int>{ 0 });
  ASSERT_EQ(report.movedDistances.size(), 1u);
  EXPECT_GE(report.movedDistances[0], 0.010);
  EXPECT_LE(report.movedDistances[0], 0.0105);
  EXPECT_NEAR(sunk.parts[0].vertices.col(2).minCoeff() - 0.018, report.movedDistances[0], 1e-12);
  EXPECT_EQ(sunk.parts[1].vertices, sunkBefore.parts[1].vertices);
  EXPECT_NE(report.notes[0].find("'seat' moved 10 mm out of 'rail' to rest against it"), std::string::npos)
    << report.notes[0];
  expectSolidsApart(sunk);

  // Off (no move may exceed a thousandth of the model), the overlap is said.
  Model unmoved = sunkBefore;
  JointFormingOptions still = moving;
  still.maxMoveFraction = 0.001;
  ASSERT_TRUE(formJoints(unmoved, still, report, warnings).ok());
  EXPECT_TRUE(report.movedParts.empty());
  EXPECT_EQ(report.overlappingContacts, std::vector<int>{ 0 });
}

// Two boards of one thickness laid edge to edge, one 47 mm over the other
// and turned a ten-millionth of a radian about its length (two boards placed
// one by one, whose faces are coplanar but for rounding): trimmed, the
// slivers between their faces would cross once rounded to doubles; the trim
// clears them, and the boards butt.
// A stool whose four legs reach 20 mm into its top and whose four rails
// reach 10 mm into the legs, all screwed: the legs are trimmed to the top's
// underside and the rails to the legs' faces, the same parts whether each
// trim's first cut is made ahead on a second thread (most are: a leg's trim
// reads the top, which no trim before it changes) or every cut in turn.
TEST(JointForming, TrimsMadeAheadGiveThePartsOfTrimsMadeInTurn)
{
  Model stool;
  stool.parts.push_back(boxPart("top", { -0.2, -0.2, 0.45 }, { 0.2, 0.2, 0.47 }));
  const double a = 0.15, w = 0.02;
  for (int sx : { -1, 1 })
  {
    for (int sy : { -1, 1 })
    {
      stool.parts.push_back(boxPart("leg", { sx * a - w, sy * a - w, 0.0 }, { sx * a + w, sy * a + w, 0.47 }));
    }
  }
  // Rails along x at y = +-a and along y at x = +-a, 10 mm into the legs.
  for (int s : { -1, 1 })
  {
    stool.parts.push_back(boxPart("rail", { -a + w - 0.01, s * a - 0.01, 0.2 }, { a - w + 0.01, s * a + 0.01, 0.25 }));
    stool.parts.push_back(boxPart("rail", { s * a - 0.01, -a + w - 0.01, 0.3 }, { s * a + 0.01, a - w + 0.01, 0.35 }));
  }
  for (std::size_t p = 0; p < stool.parts.size(); ++p)
  {
    stool.parts[p].name += std::to_string(p);
  }
  Warnings warnings;
  ASSERT_TRUE(analyzeModel(stool, PartAnalysisOptions(), warnings).ok());
  ASSERT_EQ(stool.contacts.size(), 12u); // four legs to the top, two rails to each leg
  for (Contact& contact : stool.contacts)
  {
    contact.jointType = "screw";
  }
  stool.jointsInferred = true;
  Model ahead = stool, inTurn = stool;
  JointFormingOptions options, oneByOne;
  oneByOne.cutAhead = false;
  JointFormingReport aheadReport, inTurnReport;
  ASSERT_TRUE(formJoints(ahead, options, aheadReport, warnings).ok());
  ASSERT_TRUE(formJoints(inTurn, oneByOne, inTurnReport, warnings).ok());
  EXPECT_GT(aheadReport.cutsAhead, 0);
  EXPECT_EQ(inTurnReport.cutsAhead, 0);
  std::vector<int> trimmed = inTurnReport.trimmedParts;
  std::sort(trimmed.begin(), trimmed.end());
  EXPECT_EQ(trimmed, (std::vector<int>{ 1, 2, 3, 4, 5, 5, 6, 6, 7, 7, 8, 8 }));
  EXPECT_EQ(aheadReport.trimmedParts, inTurnReport.trimmedParts);
  EXPECT_EQ(aheadReport.trimmedContacts, inTurnReport.trimmedContacts);
  EXPECT_EQ(aheadReport.notes, inTurnReport.notes);
  ASSERT_EQ(ahead.parts.size(), inTurn.parts.size());
  for (std::size_t p = 0; p < ahead.parts.size(); ++p)
  {
    EXPECT_TRUE(ahead.parts[p].vertices == inTurn.parts[p].vertices) << ahead.parts[p].name;
    EXPECT_TRUE(ahead.parts[p].faces == inTurn.parts[p].faces) << ahead.parts[p].name;
  }
  // Each leg lost its 20 mm in the top and each rail its 10 mm ends.
  for (int leg = 1; leg <= 4; ++leg)
  {
    EXPECT_NEAR(ahead.parts[static_cast<std::size_t>(leg)].vertices.col(2).maxCoeff(), 0.45, 1e-12);
  }
  EXPECT_NEAR(aheadReport.trimmedVolume, 4 * 0.04 * 0.04 * 0.02 + 8 * 0.01 * 0.02 * 0.05, 1e-9);
  expectSolidsApart(ahead);
}

TEST(JointForming, BoardsEdgeToEdgeWhoseFacesAlmostMeetAreTrimmedToButt)
{
  Part wide = boxPart("wide", { -0.72, -0.176, 0.203 }, { 0.72, 0.33, 0.225 });
  Part flap = boxPart("flap", { -0.72, -0.33, 0.203 }, { 0.72, -0.129, 0.225 });
  const Eigen::Affine3d turn = Eigen::Translation3d(0.0, -0.2, 0.214) *
    Eigen::AngleAxisd(1e-7, Eigen::Vector3d::UnitX()) * Eigen::Translation3d(0.0, 0.2, -0.214);
  flap.vertices = (flap.vertices * turn.linear().transpose()).rowwise() + turn.translation().transpose();
  Model model = givenContact(std::move(wide), std::move(flap), Eigen::Vector3d(0.0, -0.176, 0.214));
  JointFormingReport report;
  Warnings warnings;
  ASSERT_TRUE(formUnrefined(model, report, warnings));
  EXPECT_TRUE(report.overlappingContacts.empty());
  ASSERT_EQ(report.trimmedParts.size(), 1u);
  EXPECT_NEAR(report.trimmedVolume, 1.44 * 0.047 * 0.022, 1e-6);
  EXPECT_NE(report.notes[0].find("trimmed to butt against"), std::string::npos) << report.notes[0];
  expectSolidsApart(model);
}

// A part drawn as two closed boxes that enter each other (a boss on a
// shell) is united into one solid of their union's volume; a solid is left
// as it is; a part with an open piece is refused with the reason.
TEST(JointForming, PiecesThatEnterEachOtherAreUnited)
{
  const Part a = boxPart("a", { 0.0, 0.0, 0.0 }, { 0.4, 0.3, 0.02 });
  const Part b = boxPart("b", { 0.1, 0.1, -0.03 }, { 0.15, 0.15, 0.01 });
  Part two = testing::makePart("two", merged({ a.vertices, a.faces }, { b.vertices, b.faces }));
  std::string reason;
  ASSERT_FALSE(isSolid(two, reason));
  ASSERT_TRUE(unitePieces(two, reason)) << reason;
  EXPECT_TRUE(isSolid(two, reason)) << reason;
  EXPECT_NEAR(solidVolume(two), 0.4 * 0.3 * 0.02 + 0.05 * 0.05 * 0.03, 1e-12);

  Part one = a;
  ASSERT_TRUE(unitePieces(one, reason));
  EXPECT_EQ(one.vertices, a.vertices);

  Part withOpen = testing::makePart(
    "open", merged({ a.vertices, a.faces }, { b.vertices, Eigen::MatrixX3i(b.faces.topRows(b.faces.rows() - 1)) }));
  const Part before = withOpen;
  EXPECT_FALSE(unitePieces(withOpen, reason));
  EXPECT_NE(reason.find("no solid"), std::string::npos) << reason;
  EXPECT_EQ(withOpen.vertices, before.vertices);
}

TEST(JointForming, IntersectionVolumesOfManyPairs)
{
  Model model;
  model.parts = { boxPart("a", { 0.0, 0.0, 0.0 }, { 0.2, 0.2, 0.2 }),
    boxPart("b", { 0.1, 0.0, 0.0 }, { 0.3, 0.2, 0.2 }),
    boxPart("c", { 0.5, 0.0, 0.0 }, { 0.6, 0.1, 0.1 }) };
  const std::vector<double> volumes = intersectionVolumes(model.parts, { { 0, 1 }, { 1, 2 }, { 0, 0 } });
  ASSERT_EQ(volumes.size(), 3u);
  EXPECT_NEAR(volumes[0], 0.1 * 0.2 * 0.2, 1e-12);
  EXPECT_EQ(volumes[1], 0.0);
  EXPECT_EQ(volumes[2], 0.0);
  // Asked to stop, it returns nothing.
  EXPECT_TRUE(intersectionVolumes(model.parts, { { 0, 1 } }, [](double) { return false; }).empty());
}

TEST(JointForming, IntersectionVolumesAreTheSameOnEveryNumberOfThreads)
{
  // Twelve boxes in a row, 0.2 long, each 0.15 on from the one before: each
  // overlaps the next by 0.05 x 0.1 x 0.1 and no other; and a box with a face
  // missing, no solid, which overlaps nothing. Every pair, on 1, 2 and every
  // core, with and without the quick test first.
  std::vector<Part> parts;
  for (int k = 0; k < 12; ++k)
  {
    parts.push_back(boxPart("b" + std::to_string(k), { 0.15 * k, 0.0, 0.0 }, { 0.15 * k + 0.2, 0.1, 0.1 }));
  }
  Part open = boxPart("open", { 0.0, 0.0, 0.0 }, { 0.2, 0.1, 0.1 });
  open.faces.conservativeResize(open.faces.rows() - 1, 3);
  parts.push_back(open);
  std::vector<std::array<int, 2>> pairs;
  for (int a = 0; a < 13; ++a)
  {
    for (int b = a + 1; b < 13; ++b)
    {
      pairs.push_back({ { a, b } });
    }
  }
  for (const bool probeFirst : { false, true })
  {
    const std::vector<double> one = intersectionVolumes(parts, pairs, ProgressCallback(), probeFirst, 1);
    ASSERT_EQ(one.size(), pairs.size());
    for (std::size_t k = 0; k < pairs.size(); ++k)
    {
      const bool next = pairs[k][1] == pairs[k][0] + 1 && pairs[k][1] < 12;
      EXPECT_NEAR(one[k], next ? 0.05 * 0.1 * 0.1 : 0.0, 1e-12) << pairs[k][0] << " " << pairs[k][1];
    }
    // The same figures (a double read from a lazy exact number may differ
    // in its last bit with the order its exact value was first needed in).
    for (const int threads : { 2, 0 })
    {
      const std::vector<double> many = intersectionVolumes(parts, pairs, ProgressCallback(), probeFirst, threads);
      ASSERT_EQ(many.size(), one.size());
      for (std::size_t k = 0; k < one.size(); ++k)
      {
        EXPECT_NEAR(many[k], one[k], 1e-15) << pairs[k][0] << " " << pairs[k][1];
      }
    }
  }
}

TEST(JointForming, TenonsMeetingInALegAreShortened)
{
  // A leg 40 x 40 x 500 mm and two aprons 20 mm thick, 120 wide, meeting it
  // from x and from y at the same height: their tenons (26.7 mm into the leg)
  // would cross; the second is cut back to half (13.3 mm) and they stay apart.
  Model model;
  model.parts = { boxPart("leg", { 0.0, 0.0, 0.0 }, { 0.04, 0.04, 0.5 }),
    boxPart("apron_x", { 0.04, 0.01, 0.35 }, { 0.34, 0.03, 0.47 }),
    boxPart("apron_y", { 0.01, 0.04, 0.35 }, { 0.03, 0.34, 0.47 }) };
  Warnings warnings;
  ASSERT_TRUE(analyzeModel(model, PartAnalysisOptions(), warnings).ok());
  ASSERT_EQ(model.contacts.size(), 2u);
  for (Contact& contact : model.contacts)
  {
    contact.jointType = "mortise_and_tenon";
    contact.tenonPart = std::max(contact.parts[0], contact.parts[1]);
    contact.mortisePart = 0;
  }
  model.jointsInferred = true;
  const Model before = model;
  JointFormingReport report;
  ASSERT_TRUE(formUnrefined(model, report, warnings));
  EXPECT_EQ(report.formed, 2);
  EXPECT_EQ(report.status, (std::vector<std::string>{ "cut", "cut" }));
  expectSolidsApart(model);
  // Each apron grew by its tenon: the first full, the second half as long.
  const double full = (2.0 / 3.0) * 0.04 * (2.0 / 3.0) * 0.12 * (0.02 / 3.0);
  const int first = model.contacts[0].tenonPart, second = model.contacts[1].tenonPart;
  EXPECT_NEAR(solidVolume(model.parts[static_cast<std::size_t>(first)]) -
      solidVolume(before.parts[static_cast<std::size_t>(first)]),
    full,
    1e-9);
  EXPECT_NEAR(solidVolume(model.parts[static_cast<std::size_t>(second)]) -
      solidVolume(before.parts[static_cast<std::size_t>(second)]),
    0.5 * full,
    1e-9);
}

// An L-shaped prism: the polygon (x, z) of six corners, the fourth-from-last
// (index 4) its inner corner, extruded from y0 to y1.
Part lPart(const std::string& name, const std::vector<Eigen::Vector2d>& corners, double y0, double y1)
{
  TriangleMesh mesh;
  mesh.vertices.resize(12, 3);
  for (int k = 0; k < 6; ++k)
  {
    mesh.vertices.row(k) = Eigen::RowVector3d(corners[static_cast<std::size_t>(k)].x(), y0, corners[static_cast<std::size_t>(k)].y());
    mesh.vertices.row(6 + k) = Eigen::RowVector3d(corners[static_cast<std::size_t>(k)].x(), y1, corners[static_cast<std::size_t>(k)].y());
  }
  std::vector<Eigen::Vector3i> faces;
  for (const auto& [a, b] : { std::pair{ 5, 0 }, { 0, 1 }, { 1, 2 }, { 2, 3 } })
  {
    faces.emplace_back(4, a, b);         // the cap at y0 (a fan from the inner corner)
    faces.emplace_back(10, 6 + b, 6 + a); // the cap at y1
  }
  for (int k = 0; k < 6; ++k)
  {
    const int l = (k + 1) % 6;
    faces.emplace_back(k, 6 + k, 6 + l);
    faces.emplace_back(k, 6 + l, l);
  }
  mesh.faces.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    mesh.faces.row(static_cast<Eigen::Index>(f)) = faces[f].transpose();
  }
  Part part = testing::makePart(name, mesh);
  if (solidVolume(part) < 0.0)
  {
    part.faces.col(1).swap(part.faces.col(2));
  }
  part.material = Material::Wood;
  return part;
}

TEST(JointForming, ATenonDoesNotPassThroughItsMortisePartIntoAThird)
{
  // A post 80 mm deep (its box) but 20 mm thick above 300 mm, where a block
  // 60 mm deep fills the notch behind it; an apron 120 x 20 mm meets the
  // post's face there. Its tenon, two thirds of the post's 80 mm depth
  // (53 mm), would pass through the post into the block: it is cut back to
  // 35% (18.7 mm), inside the post.
  Model model;
  model.parts = { lPart("post",
                    { { 0.0, 0.0 }, { 0.08, 0.0 }, { 0.08, 0.5 }, { 0.06, 0.5 }, { 0.06, 0.3 },
                      { 0.0, 0.3 } },
                    0.0,
                    0.04),
    boxPart("block", { 0.0, 0.0, 0.3 }, { 0.06, 0.04, 0.5 }),
    boxPart("apron", { 0.08, 0.01, 0.35 }, { 0.38, 0.03, 0.47 }) };
  ASSERT_GT(solidVolume(model.parts[0]), 0.0);
  Warnings warnings;
  ASSERT_TRUE(analyzeModel(model, PartAnalysisOptions(), warnings).ok());
  ASSERT_EQ(model.contacts.size(), 2u); // post-block, post-apron
  for (Contact& contact : model.contacts)
  {
    const bool apron = contact.parts[0] == 2 || contact.parts[1] == 2;
    contact.jointType = apron ? "mortise_and_tenon" : "screw";
    contact.tenonPart = apron ? 2 : -1;
    contact.mortisePart = apron ? 0 : -1;
  }
  model.jointsInferred = true;
  const Model before = model;
  JointFormingReport report;
  ASSERT_TRUE(formUnrefined(model, report, warnings));
  EXPECT_EQ(report.formed, 1);
  expectSolidsApart(model);
  const double tenon = 0.35 * (2.0 / 3.0) * 0.08 * (2.0 / 3.0) * 0.12 * (0.02 / 3.0);
  EXPECT_NEAR(solidVolume(model.parts[2]) - solidVolume(before.parts[2]), tenon, 1e-9);
  EXPECT_NEAR(model.parts[2].vertices.col(0).minCoeff(), 0.08 - 0.35 * (2.0 / 3.0) * 0.08, 1e-9);
}

} // namespace
} // namespace mesh2fab
