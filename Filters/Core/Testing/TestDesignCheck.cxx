// The design check on a table built for the test: the same model passes
// every check, and each way of breaking it (a part moved into another, one
// moved away, one scaled up, one sunk below the floor, a board too thin for
// any stock, a part with a hole) fails the right check with the right figure.
// The stock table, unit detection and the split of parts into members.
#include "DesignCheck.h"
#include "Geometry.h"
#include "Members.h"
#include "OrientedBoxFit.h"
#include "PartAnalysis.h"
#include "Primitives.h"
#include "Reform.h"
#include "Stock.h"
#include "TestShapes.h"

#include <gtest/gtest.h>

namespace mesh2fab
{
namespace
{

Model analysedTable()
{
  Model model = testing::makeFiveBoxTable();
  for (auto& part : model.parts)
  {
    part.material = Material::Wood;
  }
  model.up = Eigen::Vector3d::UnitZ();
  Warnings warnings;
  EXPECT_TRUE(analyzeModel(model, PartAnalysisOptions(), warnings).ok());
  return model;
}

DesignCheckResult check(const Model& input, Model output)
{
  Warnings warnings;
  EXPECT_TRUE(analyzeModel(output, PartAnalysisOptions(), warnings).ok());
  DesignCheckResult result;
  EXPECT_TRUE(checkDesign(input, output, DesignCheckOptions(), result, warnings).ok());
  // One warning per failed check.
  const int failed = !result.shapeKept + !result.boxKept + !result.floorKept + !result.noFloating +
    !result.noInterference + !result.closed + !result.inStock;
  int checkWarnings = 0;
  for (const auto& w : warnings)
  {
    checkWarnings += w.rfind("design check:", 0) == 0 ? 1 : 0;
  }
  EXPECT_EQ(checkWarnings, failed);
  return result;
}

void move(Part& part, const Eigen::Vector3d& by)
{
  part.vertices.rowwise() += by.transpose();
}

TEST(DesignCheck, TheSameModelPassesEveryCheck)
{
  const Model table = analysedTable();
  ASSERT_EQ(table.contacts.size(), 4u);
  const DesignCheckResult r = check(table, table);
  EXPECT_LT(r.hd95, 1e-9);
  EXPECT_NEAR(r.boxRatio[0], 1.0, 1e-12);
  EXPECT_NEAR(r.boxRatio[1], 1.0, 1e-12);
  EXPECT_NEAR(r.boxRatio[2], 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.floorDepth, 0.0);
  EXPECT_TRUE(r.floating.empty());
  EXPECT_EQ(r.floatingInput, 0);
  ASSERT_EQ(r.interference.size(), 4u);
  EXPECT_LT(r.maxInterference, 1e-9); // legs stand on the top's underside, face to face
  EXPECT_TRUE(r.open.empty());
  EXPECT_TRUE(r.offStock.empty());
  EXPECT_DOUBLE_EQ(r.millimetresPerUnit, 1000.0); // a 1.2 m table is in metres
  // Sections in millimetres, with the stock forms that admit them.
  EXPECT_NEAR(r.sections[0][0], 50.0, 1e-6);
  EXPECT_NEAR(r.sections[0][1], 50.0, 1e-6);
  EXPECT_EQ(r.stockForms[0], "post");
  EXPECT_NEAR(r.sections[4][0], 30.0, 1e-6);
  EXPECT_EQ(r.stockForms[4], "board");
  EXPECT_TRUE(r.passed());
}

TEST(DesignCheck, ALegPushedIntoTheTopInterferes)
{
  const Model table = analysedTable();
  Model broken = table;
  move(broken.parts[0], Eigen::Vector3d(0.0, 0.0, 0.02)); // 20 mm into the 30 mm top
  const DesignCheckResult r = check(table, broken);
  EXPECT_FALSE(r.noInterference);
  // 0.05 x 0.05 x 0.02 of a 0.05 x 0.05 x 0.7 leg.
  EXPECT_NEAR(r.maxInterference, 0.02 / 0.7, 1e-6);
  EXPECT_TRUE(r.closed);
  EXPECT_TRUE(r.noFloating);
  // Nothing goes below the floor, but the table no longer stands on that leg.
  EXPECT_DOUBLE_EQ(r.floorDepth, 0.0);
  EXPECT_FALSE(r.floorKept);
  EXPECT_EQ(r.liftedFeet, std::vector<int>{ 0 });
  EXPECT_NEAR(r.feetLift, 0.02 / 0.73, 1e-9);
  EXPECT_FALSE(r.passed());
}

// A bench of two side panels on their long edges under a seat, meshed
// finely in the input and as bare boxes in the output: each panel stands
// on one long foot in the middle of its edge, where the box has no corner,
// and the output still stands on it (its surface is there, not its vertices).
TEST(DesignCheck, APanelMeshedCoarselyStillStandsOnItsFoot)
{
  auto bench = [](int levels) {
    Model model;
    for (double x : { 0.0, 0.98 })
    {
      Part side = testing::boxPart(x == 0.0 ? "left" : "right", Eigen::Vector3d(x, 0.0, 0.0),
        Eigen::Vector3d(x + 0.02, 0.8, 0.42));
      TriangleMesh mesh{ side.vertices, side.faces };
      mesh = subdivided(mesh, levels);
      side.vertices = mesh.vertices;
      side.faces = mesh.faces;
      model.parts.push_back(side);
    }
    model.parts.push_back(
      testing::boxPart("seat", Eigen::Vector3d(0.0, 0.0, 0.42), Eigen::Vector3d(1.0, 0.8, 0.45)));
    model.up = Eigen::Vector3d::UnitZ();
    Warnings warnings;
    EXPECT_TRUE(analyzeModel(model, PartAnalysisOptions(), warnings).ok());
    return model;
  };
  const Model fine = bench(4), coarse = bench(0);
  ASSERT_EQ(coarse.parts[0].vertices.rows(), 8);
  const DesignCheckResult r = check(fine, coarse);
  EXPECT_TRUE(r.liftedFeet.empty());
  EXPECT_DOUBLE_EQ(r.feetLift, 0.0);
  EXPECT_TRUE(r.floorKept);
  // Raised 10 mm, the left panel no longer stands: by that much over the height.
  Model raised = coarse;
  move(raised.parts[0], Eigen::Vector3d(0.0, 0.0, 0.01));
  raised.parts[0].vertices.col(2).array() = raised.parts[0].vertices.col(2).array().min(0.42);
  const DesignCheckResult lifted = check(fine, raised);
  EXPECT_EQ(lifted.liftedFeet, std::vector<int>{ 0 });
  EXPECT_NEAR(lifted.feetLift, 0.01 / 0.45, 1e-9);
}

TEST(DesignCheck, ALegMovedAwayFloats)
{
  const Model table = analysedTable();
  Model broken = table;
  move(broken.parts[2], Eigen::Vector3d(0.8, 0.0, 0.0));
  const DesignCheckResult r = check(table, broken);
  EXPECT_FALSE(r.noFloating);
  ASSERT_EQ(r.floating.size(), 1u);
  EXPECT_EQ(r.floating[0], 2);
  EXPECT_FALSE(r.boxKept);
  EXPECT_NEAR(r.boxRatio[0], 1.75, 1e-9); // x from [-0.5, 0.5] to [-0.5, 1.25]
  EXPECT_TRUE(r.noInterference);
}

TEST(DesignCheck, ADowelInATopWithoutContactsIsHeld)
{
  // A small pin 0.2 mm under the table top, with no contact listed (as joint
  // forming adds dowels): held by the top, not floating, whatever the order
  // of the parts; 2 m away it floats.
  Model table = analysedTable();
  Part pin = testing::makePart("pin", makeBox(Eigen::Vector3d(0.006, 0.006, 0.03)));
  const double topBottom = table.parts[4].vertices.col(2).minCoeff();
  move(pin, Eigen::Vector3d(0.1, 0.1, topBottom - 0.0152));
  table.parts.push_back(pin);
  EXPECT_TRUE(floatingParts(table).empty());
  std::swap(table.parts.front(), table.parts.back());
  for (Contact& contact : table.contacts)
  {
    for (int& p : contact.parts)
    {
      p = p == 0 ? 5 : (p == 5 ? 0 : p);
    }
  }
  EXPECT_TRUE(floatingParts(table).empty());
  move(table.parts[0], Eigen::Vector3d(2.0, 0.0, 0.0));
  EXPECT_EQ(floatingParts(table), std::vector<int>{ 0 });
}

TEST(DesignCheck, DowelsCrossingInALegCollide)
{
  // Two pins added without contacts (as joint forming adds dowels) under the
  // top: apart, they pass; crossing each other, the collision check fails
  // with their shared volume (a 6 mm cube of 6 x 6 x 30 pins crossing at
  // right angles: 6^3 of 6 x 6 x 30).
  const Model table = analysedTable();
  const double z = table.parts[4].vertices.col(2).minCoeff() - 0.01;
  auto pins = [&](double offset)
  {
    Model output = table;
    Part a = testing::makePart("pin_a", makeBox(Eigen::Vector3d(0.03, 0.006, 0.006)));
    Part b = testing::makePart("pin_b", makeBox(Eigen::Vector3d(0.006, 0.03, 0.006)));
    move(a, Eigen::Vector3d(0.0, 0.0, z));
    move(b, Eigen::Vector3d(offset, 0.0, z));
    for (Part* pin : { &a, &b })
    {
      pin->material = Material::Wood;
      pin->box = fitOrientedBox(pin->vertices);
      output.parts.push_back(*pin);
    }
    DesignCheckResult result;
    Warnings warnings;
    EXPECT_TRUE(checkDesign(table, output, DesignCheckOptions(), result, warnings).ok());
    return result;
  };
  const DesignCheckResult apart = pins(0.05);
  EXPECT_TRUE(apart.noCollision);
  EXPECT_TRUE(apart.collisions.empty());
  const DesignCheckResult crossing = pins(0.0);
  EXPECT_FALSE(crossing.noCollision);
  EXPECT_FALSE(crossing.passed());
  ASSERT_EQ(crossing.collisions.size(), 1u);
  EXPECT_EQ(crossing.collisions[0].parts, (std::array<int, 2>{ { 5, 6 } }));
  EXPECT_NEAR(crossing.collisions[0].volume, 0.006 * 0.006 * 0.006, 1e-12);
  EXPECT_NEAR(crossing.collisions[0].ratio, 0.2, 1e-9);
  EXPECT_TRUE(crossing.noInterference); // they are not a contact of the design
}

TEST(DesignCheck, AScaledUpTopLosesTheShape)
{
  const Model table = analysedTable();
  Model broken = table;
  Part& top = broken.parts[4];
  const Eigen::RowVector3d c = top.vertices.colwise().mean();
  top.vertices = ((top.vertices.rowwise() - c) * 1.5).rowwise() + c;
  const DesignCheckResult r = check(table, broken);
  EXPECT_FALSE(r.boxKept);
  EXPECT_NEAR(r.boxRatio[0], 1.5, 1e-9);
  EXPECT_NEAR(r.boxRatio[1], 1.5, 1e-9);
  EXPECT_FALSE(r.shapeKept);
  EXPECT_GT(r.hd95, 0.05);
  EXPECT_TRUE(r.floorKept);
}

TEST(DesignCheck, ALegThroughTheFloor)
{
  const Model table = analysedTable();
  Model broken = table;
  Part& leg = broken.parts[1];
  // Stretch the leg 73 mm down from its top end (10% of the 0.73 m height).
  for (Eigen::Index v = 0; v < leg.vertices.rows(); ++v)
  {
    if (leg.vertices(v, 2) < 0.35)
    {
      leg.vertices(v, 2) -= 0.073;
    }
  }
  const DesignCheckResult r = check(table, broken);
  EXPECT_FALSE(r.floorKept);
  EXPECT_NEAR(r.floorDepth, 0.1, 1e-9);
  EXPECT_NEAR(r.up.z(), 1.0, 1e-12);
  // It stands on that leg now: the other three are 73 mm off the floor.
  EXPECT_EQ(r.liftedFeet, (std::vector<int>{ 0, 2, 3 }));
  EXPECT_NEAR(r.feetLift, 0.073 / 0.73, 1e-9);
}

TEST(DesignCheck, AThinBoardAndAnOpenPart)
{
  const Model table = analysedTable();
  Model broken = table;
  // A 2 mm top: no wooden board is that thin.
  Part& top = broken.parts[4];
  const double z0 = top.vertices.col(2).minCoeff();
  for (Eigen::Index v = 0; v < top.vertices.rows(); ++v)
  {
    top.vertices(v, 2) = z0 + (top.vertices(v, 2) - z0) * (0.002 / 0.03);
  }
  // A leg with a face missing.
  Part& leg = broken.parts[3];
  leg.faces.conservativeResize(leg.faces.rows() - 1, 3);
  const DesignCheckResult r = check(table, broken);
  EXPECT_FALSE(r.inStock);
  ASSERT_EQ(r.offStock.size(), 1u);
  EXPECT_EQ(r.offStock[0], 4);
  EXPECT_NEAR(r.sections[4][0], 2.0, 1e-6);
  EXPECT_FALSE(r.closed);
  ASSERT_EQ(r.open.size(), 1u);
  EXPECT_EQ(r.open[0], 3);
  // The same thin top in steel is sheet.
  broken.parts[4].material = Material::Metal;
  const DesignCheckResult metal = check(table, broken);
  EXPECT_TRUE(metal.inStock);
  EXPECT_EQ(metal.stockForms[4], "sheet");
}

TEST(DesignCheck, BadInput)
{
  const Model table = analysedTable();
  DesignCheckResult r;
  Warnings warnings;
  EXPECT_FALSE(checkDesign(Model(), table, DesignCheckOptions(), r, warnings).ok());
  EXPECT_FALSE(checkDesign(table, Model(), DesignCheckOptions(), r, warnings).ok());
  Model unanalysed = testing::makeFiveBoxTable();
  EXPECT_FALSE(checkDesign(table, unanalysed, DesignCheckOptions(), r, warnings).ok());
  DesignCheckOptions negative;
  negative.hd95Limit = -1.0;
  EXPECT_FALSE(checkDesign(table, table, negative, r, warnings).ok());
}

TEST(Stock, TheProjectTableAndBadTables)
{
  const StockTable& table = defaultStockTable();
  ASSERT_GE(table.forms.size(), 6u);
  EXPECT_NE(table.formFor(Material::Wood, 18.0, 400.0), nullptr);   // a shelf
  EXPECT_NE(table.formFor(Material::Wood, 36.0, 36.0), nullptr);    // a leg
  EXPECT_EQ(table.formFor(Material::Wood, 1.0, 400.0), nullptr);    // foil
  EXPECT_NE(table.formFor(Material::Metal, 1.2, 400.0), nullptr);   // sheet
  EXPECT_NE(table.formFor(Material::Metal, 20.0, 20.0), nullptr);   // tube
  // A 20 mm steel slab is plate, which a solid part may be made of but no
  // board reformed to metal is given: its nearest section for reform is sheet.
  ASSERT_NE(table.formFor(Material::Metal, 20.0, 400.0), nullptr);
  EXPECT_EQ(table.formFor(Material::Metal, 20.0, 400.0)->name, "plate");
  EXPECT_EQ(table.formFor(Material::Metal, 20.0, 400.0, true), nullptr);
  double t = 0.0, w = 0.0;
  table.nearest(Material::Metal, 20.0, 400.0, t, w);
  ASSERT_NE(table.formFor(Material::Metal, t, w, true), nullptr);
  EXPECT_NE(table.formFor(Material::Metal, t, w, true)->name, "plate");
  EXPECT_LE(w, 6.0 * t * (1.0 + 1e-9)); // a hollow section comes at 6 to 1 at most
  EXPECT_EQ(table.formFor(Material::Metal, 20.0, 200.0, true), nullptr); // 10 to 1: no hollow section
  EXPECT_NE(table.formFor(Material::Metal, 20.0, 20.0, true), nullptr);  // a round or square tube
  EXPECT_EQ(table.formFor(Material::Metal, 5.0, 300.0)->name, "sheet");  // not a tube of 5 by 300
  table.nearest(Material::Metal, 20.0, 400.0, t, w, nullptr, true);
  EXPECT_DOUBLE_EQ(t, 20.0); // plate, for a solid part
  // A wooden block of 230 mm square (a moulded leg made solid) is glued up;
  // one of 400 mm is beyond every form and is moved to 300 mm.
  ASSERT_NE(table.formFor(Material::Wood, 230.0, 230.0), nullptr);
  EXPECT_EQ(table.formFor(Material::Wood, 230.0, 230.0)->name, "glued laminated block");
  EXPECT_EQ(table.formFor(Material::Wood, 400.0, 400.0), nullptr);
  table.nearest(Material::Wood, 400.0, 400.0, t, w, nullptr, true);
  EXPECT_DOUBLE_EQ(t, 300.0);
  EXPECT_DOUBLE_EQ(w, 400.0);
  table.nearest(Material::Wood, 36.0, 36.0, t, w);
  EXPECT_DOUBLE_EQ(t, 36.0);
  EXPECT_DOUBLE_EQ(w, 36.0);
  StockTable parsed;
  EXPECT_FALSE(parseStockTable("{", "x.json", parsed).ok());
  EXPECT_FALSE(parseStockTable("{\"materials\": {\"gold\": []}}", "x.json", parsed).ok());
  EXPECT_FALSE(parseStockTable(
    "{\"materials\": {\"wood\": [{\"form\": \"b\", \"thickness\": [5, 1], \"width\": [1, 2]}],"
    " \"metal\": [{\"form\": \"s\", \"thickness\": [1, 2], \"width\": [1, 2]}]}}",
    "x.json",
    parsed)
                 .ok());
  const Status noMetal = parseStockTable(
    "{\"materials\": {\"wood\": [{\"form\": \"b\", \"thickness\": [1, 5], \"width\": [1, 2]}]}}",
    "x.json",
    parsed);
  EXPECT_FALSE(noMetal.ok());
  EXPECT_NE(noMetal.message().find("x.json"), std::string::npos);
  EXPECT_FALSE(parseStockTable(
    "{\"materials\": {\"wood\": [{\"form\": \"b\", \"thickness\": [1, 5], \"width\": [1, 2], \"reform\": 1}],"
    " \"metal\": [{\"form\": \"s\", \"thickness\": [1, 2], \"width\": [1, 2]}]}}",
    "x.json",
    parsed)
                 .ok());
  EXPECT_FALSE(readStockTable("/nonexistent/stock.json", parsed).ok());
}

TEST(Stock, ATubeBentInSpaceIsMeasuredByItsDiameterHollowOrSolid)
{
  // A 25 mm steel tube bent in space (along x, up z, then back along y), as
  // a rod and hollow with a 1.5 mm wall: 25 mm either way, though a hollow
  // tube votes its wall.
  const std::vector<Eigen::Vector3d> line = filletPolyline(
    { { 0.0, 0.0, 0.0 }, { 0.5, 0.0, 0.0 }, { 0.5, 0.0, 0.4 }, { 0.5, 0.35, 0.4 } }, 0.06, 6);
  for (double inner : { 0.0, 0.011 })
  {
    Model model;
    model.parts.push_back(testing::makePart("tube", sweptTube(line, 0.0125, inner, 24)));
    model.parts.push_back(testing::makePart("foot", makeBox({ 0.1, 0.1, 0.02 })));
    model.parts[0].material = model.parts[1].material = Material::Metal;
    Warnings warnings;
    ASSERT_TRUE(analyzeModel(model, PartAnalysisOptions(), warnings).ok());
    const Part& tube = model.parts[0];
    ASSERT_EQ(tube.shapeClass, ShapeClass::Curvilinear);
    ASSERT_GT(tube.box.extent[2], 0.25 * tube.box.extent[1]); // bent in space
    if (inner > 0.0)
    {
      EXPECT_NEAR(tube.thickness, 0.0015, 0.0003); // the vote: the wall
    }
    double t = 0.0, w = 0.0;
    partSection(tube, 1000.0, t, w);
    EXPECT_NEAR(t, 25.0, 1.5) << "inner radius " << inner;
    EXPECT_EQ(t, w);
    EXPECT_NE(defaultStockTable().formFor(Material::Metal, t, w), nullptr);
  }
}

TEST(Stock, Units)
{
  EXPECT_DOUBLE_EQ(detectMillimetresPerUnit(1.3), 1000.0);   // a chair in metres
  EXPECT_DOUBLE_EQ(detectMillimetresPerUnit(130.0), 10.0);   // in centimetres
  EXPECT_DOUBLE_EQ(detectMillimetresPerUnit(1300.0), 1.0);   // in millimetres
  double mm = -1.0;
  EXPECT_TRUE(parseUnits("in", mm));
  EXPECT_DOUBLE_EQ(mm, 25.4);
  EXPECT_TRUE(parseUnits("auto", mm));
  EXPECT_DOUBLE_EQ(mm, 0.0);
  EXPECT_FALSE(parseUnits("furlong", mm));
}

// For each of `sources` (meshes merged in this order into `part`), the
// member holding most of its area, and the share of its area that member has.
std::vector<std::pair<int, double>> memberOfEachSource(const Part& part,
  const std::vector<std::vector<int>>& members,
  const std::vector<int>& facesPerSource)
{
  std::vector<std::pair<int, double>> result;
  int first = 0;
  for (int count : facesPerSource)
  {
    std::vector<double> area(members.size(), 0.0);
    double total = 0.0;
    for (std::size_t m = 0; m < members.size(); ++m)
    {
      for (int f : members[m])
      {
        const double a = f >= first && f < first + count ? triangleArea(part.vertices, part.faces, f) : 0.0;
        area[m] += a;
        total += a;
      }
    }
    const auto best = std::max_element(area.begin(), area.end());
    result.emplace_back(static_cast<int>(best - area.begin()), total > 0.0 ? *best / total : 0.0);
    first += count;
  }
  return result;
}

TEST(Members, SlantedAndRoundFramesSplitAtTheirSkeleton)
{
  // An A-frame trestle in the x-z plane: two legs splayed 12 degrees and a
  // cross bar whose ends enter them by 10 mm, 40 by 25 mm sections.
  auto leg = [](double sign)
  {
    const Eigen::Affine3d pose = Eigen::Translation3d(sign * 0.18, 0.0, 0.35) *
      Eigen::AngleAxisd(sign * 12.0 * 3.14159265358979 / 180.0, Eigen::Vector3d::UnitY());
    return transformed(subdivided(makeBox(Eigen::Vector3d(0.04, 0.025, 0.72)), 3), pose);
  };
  const TriangleMesh bar = transformed(subdivided(makeBox(Eigen::Vector3d(0.32, 0.025, 0.04)), 3),
    Eigen::Affine3d(Eigen::Translation3d(0.0, 0.0, 0.3)));
  const TriangleMesh left = leg(-1.0), right = leg(1.0);
  const Part trestle = testing::makePart("trestle", merged(merged(left, right), bar));
  const auto members = skeletonFrameMembers(trestle);
  ASSERT_EQ(members.size(), 3u);
  const auto trestleOwners = memberOfEachSource(trestle, members,
    { static_cast<int>(left.faces.rows()), static_cast<int>(right.faces.rows()), static_cast<int>(bar.faces.rows()) });
  EXPECT_NE(trestleOwners[0].first, trestleOwners[1].first);
  EXPECT_NE(trestleOwners[0].first, trestleOwners[2].first);
  EXPECT_NE(trestleOwners[1].first, trestleOwners[2].first);
  for (const auto& owner : trestleOwners)
  {
    EXPECT_GT(owner.second, 0.8); // the bar loses its ends inside the legs
  }
  // A side frame of two legs with an X brace between them: the crossing
  // diagonals are two members, each whole.
  const double brace = std::atan2(0.5, 0.4);
  std::vector<TriangleMesh> xFrame;
  for (double sign : { -1.0, 1.0 })
  {
    xFrame.push_back(transformed(subdivided(makeBox(Eigen::Vector3d(0.04, 0.025, 0.7)), 3),
      Eigen::Affine3d(Eigen::Translation3d(sign * 0.2, 0.0, 0.35))));
    xFrame.push_back(transformed(subdivided(makeBox(Eigen::Vector3d(0.64, 0.025, 0.03)), 3),
      Eigen::Translation3d(0.0, 0.0, 0.35) * Eigen::AngleAxisd(sign * brace, Eigen::Vector3d::UnitY())));
  }
  const Part crossed = testing::makePart("crossed", merged(merged(xFrame[0], xFrame[1]), merged(xFrame[2], xFrame[3])));
  const auto crossedMembers = skeletonFrameMembers(crossed);
  ASSERT_EQ(crossedMembers.size(), 4u);
  std::vector<int> xCounts;
  for (const auto& mesh : xFrame)
  {
    xCounts.push_back(static_cast<int>(mesh.faces.rows()));
  }
  const auto xOwners = memberOfEachSource(crossed, crossedMembers, xCounts);
  for (std::size_t a = 0; a < xOwners.size(); ++a)
  {
    EXPECT_GT(xOwners[a].second, 0.75) << a;
    for (std::size_t b = a + 1; b < xOwners.size(); ++b)
    {
      EXPECT_NE(xOwners[a].first, xOwners[b].first);
    }
  }
  // A chair's side frame of turned members: a back leg raked 8 degrees, a
  // front leg and a rail between them, 36 mm round.
  const TriangleMesh back = transformed(makeCylinder(0.018, 0.9, 24),
    Eigen::Translation3d(-0.2, 0.0, 0.0) * Eigen::AngleAxisd(-8.0 * 3.14159265358979 / 180.0, Eigen::Vector3d::UnitY()));
  const TriangleMesh front = transformed(makeCylinder(0.018, 0.45, 24), Eigen::Affine3d(Eigen::Translation3d(0.2, 0.0, 0.0)));
  const TriangleMesh rail = transformed(makeCylinder(0.015, 0.4, 24),
    Eigen::Translation3d(-0.2, 0.0, 0.25) * Eigen::AngleAxisd(3.14159265358979 / 2.0, Eigen::Vector3d::UnitY()));
  const auto side = skeletonFrameMembers(testing::makePart("side", merged(merged(subdivided(back, 2), subdivided(front, 2)), subdivided(rail, 2))));
  EXPECT_EQ(side.size(), 3u);
  // A U of bent tube, one connected mesh: cut at its two bends.
  const auto line = filletPolyline({ Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(0.0, 0.0, 0.7),
                                     Eigen::Vector3d(0.5, 0.0, 0.7), Eigen::Vector3d(0.5, 0.0, 0.0) },
    0.05, 8);
  EXPECT_EQ(partMembers(testing::makePart("u", sweptTube(line, 0.012, 0.0, 16))).size(), 3u);
  // A closed rectangle of four rails, each with a tab on its inner side
  // (a bracket for the glass it carries): its skeleton is one loop that
  // starts at a tab, not at a corner, and is cut at its four corners into
  // the four rails, each with its own tab.
  std::vector<TriangleMesh> rails;
  auto railBox = [](const Eigen::Vector3d& centre, const Eigen::Vector3d& size)
  { return transformed(subdivided(makeBox(size), 3), Eigen::Affine3d(Eigen::Translation3d(centre))); };
  rails.push_back(railBox({ 0.0, -0.28, 0.0 }, { 1.0, 0.04, 0.03 }));
  rails.push_back(railBox({ 0.0, 0.28, 0.0 }, { 1.0, 0.04, 0.03 }));
  rails.push_back(railBox({ -0.48, 0.0, 0.0 }, { 0.04, 0.52, 0.03 }));
  rails.push_back(railBox({ 0.48, 0.0, 0.0 }, { 0.04, 0.52, 0.03 }));
  const std::vector<TriangleMesh> tabs{ railBox({ 0.25, -0.25, 0.0 }, { 0.03, 0.02, 0.03 }),
    railBox({ -0.25, 0.25, 0.0 }, { 0.03, 0.02, 0.03 }), railBox({ -0.45, 0.1, 0.0 }, { 0.02, 0.03, 0.03 }),
    railBox({ 0.45, -0.1, 0.0 }, { 0.02, 0.03, 0.03 }) };
  TriangleMesh ring = rails[0];
  std::vector<int> ringCounts{ static_cast<int>(rails[0].faces.rows()) };
  for (std::size_t k = 1; k < rails.size(); ++k)
  {
    ring = merged(ring, rails[k]);
    ringCounts.push_back(static_cast<int>(rails[k].faces.rows()));
  }
  for (const TriangleMesh& tab : tabs)
  {
    ring = merged(ring, tab);
    ringCounts.push_back(static_cast<int>(tab.faces.rows()));
  }
  const Part rectangle = testing::makePart("rectangle", ring);
  const auto ringMembers = skeletonFrameMembers(rectangle);
  ASSERT_EQ(ringMembers.size(), 4u);
  const auto ringOwners = memberOfEachSource(rectangle, ringMembers, ringCounts);
  for (std::size_t a = 0; a < 4; ++a)
  {
    EXPECT_GT(ringOwners[a].second, 0.9) << "rail " << a;
    EXPECT_EQ(ringOwners[4 + a].first, ringOwners[a].first) << "the tab of rail " << a;
    for (std::size_t b = a + 1; b < 4; ++b)
    {
      EXPECT_NE(ringOwners[a].first, ringOwners[b].first) << a << " " << b;
    }
  }
  // A board and a single slanted bar are not frames.
  EXPECT_TRUE(skeletonFrameMembers(testing::makePart("board", subdivided(makeBox(Eigen::Vector3d(0.6, 0.4, 0.02)), 2))).empty());
  EXPECT_TRUE(skeletonFrameMembers(testing::makePart("slanted", left)).empty());
}

// The meshes merged into one part and split by solidFrameMembers: one
// member each, holding at least 80% of its area.
void expectOneMemberEach(const std::vector<TriangleMesh>& sources)
{
  TriangleMesh all = sources[0];
  std::vector<int> counts{ static_cast<int>(sources[0].faces.rows()) };
  for (std::size_t k = 1; k < sources.size(); ++k)
  {
    all = merged(all, sources[k]);
    counts.push_back(static_cast<int>(sources[k].faces.rows()));
  }
  const Part part = testing::makePart("frame", all);
  const auto members = solidFrameMembers(part);
  ASSERT_EQ(members.size(), sources.size());
  const auto owners = memberOfEachSource(part, members, counts);
  for (std::size_t a = 0; a < owners.size(); ++a)
  {
    EXPECT_GT(owners[a].second, 0.8) << a;
    for (std::size_t b = a + 1; b < owners.size(); ++b)
    {
      EXPECT_NE(owners[a].first, owners[b].first) << a << " " << b;
    }
  }
}

TEST(Members, SolidFramesSplitAtTheChordsOfTheirSolid)
{
  // A table base in one mesh: four 40 mm legs 700 mm tall and four aprons
  // 80 by 20 mm flush with their tops, each apron's ends inside the legs.
  std::vector<TriangleMesh> base;
  for (double sx : { -1.0, 1.0 })
  {
    for (double sy : { -1.0, 1.0 })
    {
      base.push_back(transformed(subdivided(makeBox(Eigen::Vector3d(0.04, 0.04, 0.7)), 3),
        Eigen::Affine3d(Eigen::Translation3d(sx * 0.4, sy * 0.25, 0.35))));
    }
  }
  for (double s : { -1.0, 1.0 })
  {
    base.push_back(transformed(subdivided(makeBox(Eigen::Vector3d(0.8, 0.02, 0.08)), 3),
      Eigen::Affine3d(Eigen::Translation3d(0.0, s * 0.25, 0.66))));
    base.push_back(transformed(subdivided(makeBox(Eigen::Vector3d(0.02, 0.5, 0.08)), 3),
      Eigen::Affine3d(Eigen::Translation3d(s * 0.4, 0.0, 0.66))));
  }
  expectOneMemberEach(base);
  // A stool: a 400 by 400 by 30 mm seat on four legs splayed 8 degrees both ways.
  std::vector<TriangleMesh> stool{ transformed(subdivided(makeBox(Eigen::Vector3d(0.4, 0.4, 0.03)), 3),
    Eigen::Affine3d(Eigen::Translation3d(0.0, 0.0, 0.465))) };
  const double splay = 8.0 * 3.14159265358979 / 180.0;
  for (double sx : { -1.0, 1.0 })
  {
    for (double sy : { -1.0, 1.0 })
    {
      stool.push_back(transformed(subdivided(makeBox(Eigen::Vector3d(0.035, 0.035, 0.47)), 3),
        Eigen::Translation3d(sx * 0.17, sy * 0.17, 0.235) * Eigen::AngleAxisd(sy * splay, Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(-sx * splay, Eigen::Vector3d::UnitY())));
    }
  }
  expectOneMemberEach(stool);
  // A cushion (a solid block), a flat frame and a single leg are no solid frames.
  EXPECT_TRUE(solidFrameMembers(testing::makePart("cushion", subdivided(makeBox(Eigen::Vector3d(0.5, 0.5, 0.25)), 3))).empty());
  EXPECT_TRUE(solidFrameMembers(testing::makePart("leg", base[0])).empty());
  EXPECT_TRUE(solidFrameMembers(testing::makePart("two legs", merged(base[0], base[1]))).empty()); // flat
  // A plank 1.1 m by 120 by 39 mm whose last 200 mm are bent 15 degrees
  // across its thickness (a bent plywood leg): the bend, read as a plate, is
  // in the plank's plane, not across it, so the plank is one piece.
  const TriangleMesh straight = subdivided(makeBox(Eigen::Vector3d(1.1, 0.12, 0.039)), 3);
  const TriangleMesh bent = transformed(subdivided(makeBox(Eigen::Vector3d(0.2, 0.12, 0.039)), 3),
    Eigen::Translation3d(0.55, 0.0, 0.0) * Eigen::AngleAxisd(15.0 * 3.14159265358979 / 180.0, Eigen::Vector3d::UnitY()) *
      Eigen::Translation3d(0.08, 0.0, 0.0));
  EXPECT_TRUE(solidFrameMembers(testing::makePart("bent plank", merged(straight, bent))).empty());
}

// Every vertex against every face's plane, faces turned outward from the
// area-weighted centre: the definition convexSolid answers.
bool convexByEveryVertex(const Part& part, double tolerance)
{
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double area = 0.0;
  for (Eigen::Index f = 0; f < part.faces.rows(); ++f)
  {
    const Eigen::Vector3d a = part.vertices.row(part.faces(f, 0)).transpose();
    const double w = (part.vertices.row(part.faces(f, 1)).transpose() - a)
                       .cross(part.vertices.row(part.faces(f, 2)).transpose() - a)
                       .norm();
    centre += w * (a + part.vertices.row(part.faces(f, 1)).transpose() + part.vertices.row(part.faces(f, 2)).transpose()) / 3.0;
    area += w;
  }
  centre /= area;
  for (Eigen::Index f = 0; f < part.faces.rows(); ++f)
  {
    const Eigen::Vector3d a = part.vertices.row(part.faces(f, 0)).transpose();
    const Eigen::Vector3d cross = (part.vertices.row(part.faces(f, 1)).transpose() - a)
                                    .cross(part.vertices.row(part.faces(f, 2)).transpose() - a);
    if (!(cross.norm() > 0.0))
    {
      continue;
    }
    Eigen::Vector3d n = cross / cross.norm();
    if (n.dot(centre - a) > 0.0)
    {
      n = -n;
    }
    for (Eigen::Index v = 0; v < part.vertices.rows(); ++v)
    {
      if (n.dot(part.vertices.row(v).transpose() - a) > tolerance)
      {
        return false;
      }
    }
  }
  return true;
}

TEST(Members, ConvexSolidsAreToldAsATestOfEveryVertexTellsThem)
{
  const double tolerance = 1e-6;
  // A block of 12,288 faces far from the origin, a turned leg of 1,000
  // sides: convex. A tube with its bore and two blocks in an L: not.
  const Part block = testing::makePart("block",
    transformed(subdivided(makeBox(Eigen::Vector3d(0.04, 0.05, 0.7)), 5),
      Eigen::Affine3d(Eigen::Translation3d(1000.0, -2000.0, 500.0))));
  ASSERT_GT(block.faces.rows(), 12000);
  const Part leg = testing::makePart("leg", makeCylinder(0.02, 0.45, 1000));
  const Part tube = testing::makePart("tube", makeTube(0.012, 0.01, 0.4, 64));
  const Part corner = testing::makePart("corner",
    merged(subdivided(makeBox(Eigen::Vector3d(0.5, 0.04, 0.04)), 3),
      transformed(subdivided(makeBox(Eigen::Vector3d(0.04, 0.04, 0.5)), 3),
        Eigen::Affine3d(Eigen::Translation3d(0.23, 0.0, 0.23)))));
  for (const Part* part : { &block, &leg, &tube, &corner })
  {
    EXPECT_EQ(convexSolid(*part, tolerance), convexByEveryVertex(*part, tolerance)) << part->name;
  }
  EXPECT_TRUE(convexSolid(block, tolerance));
  EXPECT_TRUE(convexSolid(leg, tolerance));
  EXPECT_FALSE(convexSolid(tube, tolerance));
  EXPECT_FALSE(convexSolid(corner, tolerance));
  // A block whose top has its middle vertex lifted by a micrometre: a bump,
  // a micrometre above the top's other faces and a few above the planes of
  // its own faces extended; convex to a tolerance of 100 micrometres, not
  // to one of a tenth.
  const Part top = testing::makePart("top", subdivided(makeBox(Eigen::Vector3d(0.4, 0.3, 0.2)), 2));
  Eigen::Index middle = -1;
  for (Eigen::Index v = 0; v < top.vertices.rows(); ++v)
  {
    if (std::abs(top.vertices(v, 2) - 0.1) < 1e-12 && top.vertices.row(v).head<2>().norm() < 1e-12)
    {
      middle = v;
    }
  }
  ASSERT_GE(middle, 0);
  Part lifted = top;
  lifted.vertices(middle, 2) += 1e-6;
  EXPECT_TRUE(convexSolid(top, 1e-7));
  EXPECT_TRUE(convexSolid(lifted, 1e-4));
  EXPECT_FALSE(convexSolid(lifted, 1e-7));
  for (const double within : { 1e-7, 1e-6, 3e-6, 1e-4 })
  {
    EXPECT_EQ(convexSolid(lifted, within), convexByEveryVertex(lifted, within)) << within;
  }
}

TEST(Members, PiecesOfOnePart)
{
  // Two legs in one mesh are two members.
  const TriangleMesh a = transformed(
    makeBox(Eigen::Vector3d(0.04, 0.04, 0.5)), Eigen::Affine3d(Eigen::Translation3d(0.0, 0.0, 0.0)));
  const TriangleMesh b = transformed(
    makeBox(Eigen::Vector3d(0.04, 0.04, 0.5)), Eigen::Affine3d(Eigen::Translation3d(0.4, 0.0, 0.0)));
  EXPECT_EQ(partMembers(testing::makePart("frame", merged(a, b))).size(), 2u);
  // A leg with a screw head beside it is one member.
  const TriangleMesh screw = transformed(
    makeBox(Eigen::Vector3d(0.01, 0.01, 0.01)), Eigen::Affine3d(Eigen::Translation3d(0.03, 0.0, 0.0)));
  EXPECT_EQ(partMembers(testing::makePart("leg", merged(a, screw))).size(), 1u);
  // A shell inside another (a hollow box drawn as two surfaces) is one member.
  const TriangleMesh inner = makeBox(Eigen::Vector3d(0.036, 0.036, 0.49));
  EXPECT_EQ(partMembers(testing::makePart("hollow", merged(a, inner))).size(), 1u);
  // Splitting names the members and keeps the material.
  Model model;
  model.parts.push_back(testing::makePart("frame", merged(a, b)));
  model.parts[0].material = Material::Wood;
  model.parts.push_back(testing::makePart("leg", a));
  std::vector<int> origin;
  EXPECT_EQ(splitMembers(model, origin), 1);
  ASSERT_EQ(model.parts.size(), 3u);
  EXPECT_EQ(model.parts[0].name, "frame.1");
  EXPECT_EQ(model.parts[1].name, "frame.2");
  EXPECT_EQ(model.parts[1].material, Material::Wood);
  // (its long faces bisected, so that each face lies in one member)
  EXPECT_GE(model.parts[1].faces.rows(), 12);
  const AlignedBox second = boundingBox(model.parts[1].vertices);
  EXPECT_NEAR((second.max - second.min - Eigen::Vector3d(0.04, 0.04, 0.5)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(second.min.x(), 0.38, 1e-12);
  EXPECT_EQ(origin, (std::vector<int>{ 0, 0, 1 }));
}

TEST(Members, ACongruentPartTakesTheMembersOfItsTwin)
{
  // An L of a post (40 x 40 x 600 mm) and a foot (300 x 40 x 40 mm) in one
  // mesh, split into its two bars; its twins: the L turned a quarter about
  // the vertical and moved aside, and its mirror image, turned and moved.
  const TriangleMesh post = transformed(subdivided(makeBox(Eigen::Vector3d(0.04, 0.04, 0.6)), 2),
    Eigen::Affine3d(Eigen::Translation3d(0.0, 0.0, 0.3)));
  const TriangleMesh foot = transformed(subdivided(makeBox(Eigen::Vector3d(0.3, 0.04, 0.04)), 2),
    Eigen::Affine3d(Eigen::Translation3d(0.17, 0.0, 0.02)));
  const Eigen::Affine3d turned(Eigen::Translation3d(1.0, 0.5, 0.0) *
    Eigen::AngleAxisd(3.14159265358979 / 2.0, Eigen::Vector3d::UnitZ()));
  const Eigen::Affine3d mirrored = Eigen::Translation3d(-1.0, 0.8, 0.0) *
    Eigen::AngleAxisd(3.14159265358979 / 2.0, Eigen::Vector3d::UnitZ()) * Eigen::Scaling(-1.0, 1.0, 1.0);
  TriangleMesh image = transformed(merged(post, foot), mirrored);
  image.faces.col(1).swap(image.faces.col(2)); // a mirror turns the faces inside out
  Model model;
  model.parts = { testing::makePart("left", merged(post, foot)),
    testing::makePart("turned", transformed(merged(post, foot), turned)), testing::makePart("image", image) };
  Warnings warnings;
  ASSERT_TRUE(analyzeModel(model, PartAnalysisOptions(), warnings));
  ASSERT_EQ(model.repetitions.size(), 3u); // one class of three, the image too
  const std::vector<Part> bars{ testing::makePart("left.1", post), testing::makePart("left.2", foot) };
  for (int twin : { 1, 2 })
  {
    const Part& part = model.parts[static_cast<std::size_t>(twin)];
    const std::vector<Part> members = transferredMembers(model.parts[0], bars, part, model.scale);
    ASSERT_EQ(members.size(), 2u) << part.name;
    EXPECT_EQ(members[0].name, part.name + ".1");
    EXPECT_EQ(members[1].name, part.name + ".2");
    // Member k is the twin of bar k: its box is the bar's, moved as the part was.
    for (std::size_t k = 0; k < 2; ++k)
    {
      const AlignedBox expected = boundingBox(transformed(k == 0 ? post : foot, twin == 1 ? turned : mirrored).vertices);
      const AlignedBox got = boundingBox(members[k].vertices);
      EXPECT_NEAR((got.min - expected.min).norm(), 0.0, 1e-9) << part.name << " " << k;
      EXPECT_NEAR((got.max - expected.max).norm(), 0.0, 1e-9) << part.name << " " << k;
    }
    // Every face of the twin is in one of them.
    EXPECT_GE(members[0].faces.rows() + members[1].faces.rows(), part.faces.rows());
  }
  // A part of one member gives its twin whole; a part of another shape, nothing.
  EXPECT_EQ(transferredMembers(model.parts[0], { model.parts[0] }, model.parts[1], model.scale).size(), 1u);
  Model other;
  other.parts = { testing::makePart("left", merged(post, foot)),
    testing::makePart("bar", transformed(post, Eigen::Affine3d(Eigen::Translation3d(1.0, 0.0, 0.0)))) };
  ASSERT_TRUE(analyzeModel(other, PartAnalysisOptions(), warnings));
  EXPECT_TRUE(transferredMembers(other.parts[0], bars, other.parts[1], other.scale).empty());
}

TEST(Members, AStraySheetOfNoThicknessIsNoMember)
{
  // A leg whose mesh also holds a square of no thickness half a metre away
  // (a label, a stray face): told, the split leaves the sheet out and keeps
  // the leg whole under its own name; not told, the sheet is a member.
  const TriangleMesh leg = makeBox(Eigen::Vector3d(0.04, 0.04, 0.5));
  TriangleMesh sheet;
  sheet.vertices.resize(4, 3);
  sheet.vertices << 0.5, 0.0, 0.0, 0.55, 0.0, 0.0, 0.55, 0.05, 0.0, 0.5, 0.05, 0.0;
  sheet.faces.resize(4, 3);
  sheet.faces << 0, 1, 2, 0, 2, 3, 0, 2, 1, 0, 3, 2; // both sides: closed, of no volume
  for (bool told : { true, false })
  {
    Model model;
    model.parts.push_back(testing::makePart("leg", merged(leg, sheet)));
    std::vector<int> origin;
    Warnings warnings;
    EXPECT_EQ(splitMembers(model, origin, told ? &warnings : nullptr), 1);
    if (told)
    {
      ASSERT_EQ(model.parts.size(), 1u);
      EXPECT_EQ(model.parts[0].name, "leg");
      const AlignedBox box = boundingBox(model.parts[0].vertices);
      EXPECT_NEAR((box.max - box.min - Eigen::Vector3d(0.04, 0.04, 0.5)).norm(), 0.0, 1e-12);
      ASSERT_EQ(warnings.size(), 1u);
      EXPECT_NE(warnings[0].find("part 'leg': a flat piece of no thickness (4 faces)"), std::string::npos)
        << warnings[0];
    }
    else
    {
      ASSERT_EQ(model.parts.size(), 2u);
      EXPECT_EQ(model.parts[1].name, "leg.2");
    }
  }
}

} // namespace
} // namespace mesh2fab
