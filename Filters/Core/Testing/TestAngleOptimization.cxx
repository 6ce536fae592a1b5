// Angle optimization (section 4.4) on models built for the test.
#include "AngleOptimization.h"
#include "BenchmarkModels.h"
#include "JointForming.h"
#include "PartAnalysis.h"
#include "TestShapes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>

namespace mesh2fab
{
namespace
{

constexpr double degree = M_PI / 180.0;

// Histograms of 5-degree bins: wood feasible only near 0 and near 90 degrees,
// metal feasible everywhere.
TrainedDatabase histograms()
{
  TrainedDatabase database;
  database.angleBinWidth = 5.0;
  database.angleHistograms[0].assign(18, 0.02);
  database.angleHistograms[0][0] = 0.4;
  database.angleHistograms[0][17] = 1.0;
  database.angleHistograms[1].assign(18, 0.6);
  database.angleHistograms[1][17] = 1.0;
  return database;
}

Part box(const std::string& name,
  const Eigen::Vector3d& size,
  const Eigen::Vector3d& center,
  const Eigen::Matrix3d& rotation = Eigen::Matrix3d::Identity())
{
  Eigen::Affine3d transform = Eigen::Affine3d::Identity();
  transform.translate(center);
  transform.rotate(rotation);
  return testing::makePart(name, transformed(makeBox(size), transform));
}

int partNamed(const Model& model, const std::string& name)
{
  for (int p = 0; p < model.numberOfParts(); ++p)
  {
    if (model.parts[static_cast<std::size_t>(p)].name == name)
    {
      return p;
    }
  }
  return -1;
}

const Contact* contactBetween(const Model& model, int a, int b)
{
  for (const Contact& contact : model.contacts)
  {
    if ((contact.parts[0] == a && contact.parts[1] == b) ||
      (contact.parts[0] == b && contact.parts[1] == a))
    {
      return &contact;
    }
  }
  return nullptr;
}

// The model with every part of wood, z up, analysed.
Model woodenAndAnalysed(Model model)
{
  for (Part& part : model.parts)
  {
    part.material = Material::Wood;
  }
  model.up = Eigen::Vector3d::UnitZ();
  Warnings warnings;
  EXPECT_TRUE(analyzeModel(model, PartAnalysisOptions(), warnings).ok());
  return model;
}

// The leaning chair of the benchmarks, analysed, every part of `material`.
Model makeLeaningChair(double postAngle, Material material)
{
  Model model;
  benchmark::addLeaningChair(model, postAngle);
  for (Part& part : model.parts)
  {
    part.material = material;
  }
  model.up = Eigen::Vector3d::UnitZ();
  Warnings warnings;
  EXPECT_TRUE(analyzeModel(model, PartAnalysisOptions(), warnings).ok());
  return model;
}

// Distinct contact points of each part (the ground counting as one), after the
// model's own contacts.
std::vector<int> contactPointCounts(const Model& model, double spacing)
{
  std::vector<std::vector<Eigen::Vector3d>> points(model.parts.size());
  for (const Contact& contact : model.contacts)
  {
    for (int p : contact.parts)
    {
      points[static_cast<std::size_t>(p)].push_back(contact.point);
    }
  }
  double ground = std::numeric_limits<double>::infinity();
  for (const Part& part : model.parts)
  {
    ground = std::min(ground, part.vertices.col(2).minCoeff());
  }
  std::vector<int> counts;
  for (std::size_t p = 0; p < model.parts.size(); ++p)
  {
    const Part& part = model.parts[p];
    Eigen::Index lowest = 0;
    if (part.vertices.col(2).minCoeff(&lowest) <= ground + 0.005)
    {
      points[p].push_back(part.vertices.row(lowest).transpose());
    }
    std::vector<Eigen::Vector3d> kept;
    for (const auto& x : points[p])
    {
      bool near = false;
      for (const auto& y : kept)
      {
        near = near || (x - y).norm() <= spacing;
      }
      if (!near)
      {
        kept.push_back(x);
      }
    }
    counts.push_back(static_cast<int>(kept.size()));
  }
  return counts;
}

TEST(AngleOptimization, TargetIsTheNearestFeasibleBin)
{
  const TrainedDatabase database = histograms();
  EXPECT_DOUBLE_EQ(targetAngle(database, Material::Wood, 70.0, 0.2), 90.0);
  EXPECT_DOUBLE_EQ(targetAngle(database, Material::Wood, 20.0, 0.2), 0.0);
  EXPECT_DOUBLE_EQ(targetAngle(database, Material::Wood, 88.0, 0.2), 88.0); // feasible
  EXPECT_DOUBLE_EQ(targetAngle(database, Material::Metal, 40.0, 0.2), 40.0);
  EXPECT_TRUE(std::isnan(targetAngle(database, Material::Wood, notApplicable, 0.2)));
  EXPECT_DOUBLE_EQ(targetAngle(database, Material::Unknown, 40.0, 0.2), 40.0);
  // An inner feasible bin is represented by its centre.
  TrainedDatabase inner = database;
  inner.angleHistograms[0][9] = 0.5; // 45-50 degrees
  EXPECT_DOUBLE_EQ(targetAngle(inner, Material::Wood, 60.0, 0.2), 47.5);
}

TEST(AngleOptimization, TheRangeAskedForIsTheFeasibleRunJustInsideItsEdges)
{
  TrainedDatabase database = histograms(); // wood: 0-5 and 85-90 alone
  // The first or last bin alone holds exact parallels and right angles.
  EXPECT_EQ(feasibleRange(database, Material::Wood, 70.0, 0.2, 2.0), (std::array<double, 2>{ { 90.0, 90.0 } }));
  EXPECT_EQ(feasibleRange(database, Material::Wood, 20.0, 0.2, 2.0), (std::array<double, 2>{ { 0.0, 0.0 } }));
  // A feasible angle's range reaches it.
  EXPECT_EQ(feasibleRange(database, Material::Wood, 88.0, 0.2, 2.0), (std::array<double, 2>{ { 88.0, 90.0 } }));
  // Metal is feasible at every angle; a mixed contact is not judged.
  EXPECT_EQ(feasibleRange(database, Material::Metal, 40.0, 0.2, 2.0), (std::array<double, 2>{ { 0.0, 90.0 } }));
  EXPECT_EQ(feasibleRange(database, Material::Unknown, 40.0, 0.2, 2.0), (std::array<double, 2>{ { 40.0, 40.0 } }));
  // Splays of 75 to 90 degrees: a run of three bins, asked for 2 degrees
  // inside its inner edge (the paper's target is the nearest bin's centre).
  for (int b = 15; b < 18; ++b)
  {
    database.angleHistograms[0][static_cast<std::size_t>(b)] = 0.5;
  }
  EXPECT_EQ(feasibleRange(database, Material::Wood, 64.8, 0.2, 2.0), (std::array<double, 2>{ { 77.0, 90.0 } }));
  EXPECT_DOUBLE_EQ(targetAngle(database, Material::Wood, 64.8, 0.2), 77.5);
  EXPECT_EQ(feasibleRange(database, Material::Wood, 80.0, 0.2, 2.0), (std::array<double, 2>{ { 77.0, 90.0 } }));
  EXPECT_EQ(feasibleRange(database, Material::Wood, 75.5, 0.2, 2.0), (std::array<double, 2>{ { 75.5, 90.0 } }));
  // A run narrower than the margins: its centre.
  database.angleHistograms[0][9] = 0.5; // 45-50
  EXPECT_EQ(feasibleRange(database, Material::Wood, 52.0, 0.2, 3.0), (std::array<double, 2>{ { 47.5, 47.5 } }));
}

// Where wood is built at splays of 75 to 90 degrees, back posts leaning at
// 70 degrees are raised just into the feasible range, keeping most of their
// rake (77 degrees: the range asked for begins 2 degrees inside its edge);
// the paper's targets raise them to the nearest bin's centre, 77.5.
TEST(AngleOptimization, LeaningPostsAreRaisedJustIntoTheFeasibleRange)
{
  TrainedDatabase database = histograms();
  for (int b = 15; b < 18; ++b)
  {
    database.angleHistograms[0][static_cast<std::size_t>(b)] = 0.5;
  }
  for (const bool paper : { false, true })
  {
    Model model = makeLeaningChair(70.0, Material::Wood);
    const int leftPost = partNamed(model, "left_post");
    const int leftRail = partNamed(model, "left_rail");
    AngleOptimizationOptions options;
    options.paperTargets = paper;
    options.feasibleGainOnly = !paper;
    AngleOptimizationReport report;
    Warnings warnings;
    ASSERT_TRUE(optimizeAngles(model, database, options, report, warnings).ok());
    EXPECT_EQ(report.infeasibleBefore, 2);
    EXPECT_EQ(report.infeasibleAfter, 0) << paper;
    const Contact* after = contactBetween(model, leftPost, leftRail);
    ASSERT_NE(after, nullptr);
    EXPECT_NEAR(after->angle, paper ? 77.5 : 77.0, 0.2) << paper;
  }
}

// The leaning chair with posts at 70 degrees through the stage, where wood
// is built with parallel contacts only: the paper's choice or ours, the legs
// kept where they stand or free to turn.
struct ParallelOnlyRun
{
  Model before, model;
  AngleOptimizationReport report;
  Warnings warnings;
  bool ok = false;
};

ParallelOnlyRun runParallelOnly(bool paper, bool fixGrounded)
{
  TrainedDatabase database = histograms();
  database.angleHistograms[0][17] = 0.0; // wood: parallel contacts only
  ParallelOnlyRun run;
  run.model = makeLeaningChair(70.0, Material::Wood);
  run.before = run.model;
  AngleOptimizationOptions options;
  options.feasibleGainOnly = !paper;
  options.fixGrounded = fixGrounded;
  run.ok = optimizeAngles(run.model, database, options, run.report, run.warnings).ok();
  return run;
}

void expectUnchanged(const Model& model, const Model& before)
{
  ASSERT_EQ(model.parts.size(), before.parts.size());
  for (std::size_t p = 0; p < model.parts.size(); ++p)
  {
    EXPECT_TRUE(model.parts[p].vertices.isApprox(before.parts[p].vertices)) << model.parts[p].name;
  }
}

// With its legs kept, no move of the posts makes a contact feasible: the
// stage's best solution only brings angles nearer, and would change the
// design for nothing. By default it is undone and the chair kept as it was;
// the paper's choice applies it.
TEST(AngleOptimization, AMoveThatMakesNoContactFeasibleIsUndone)
{
  for (const bool paper : { false, true })
  {
    const ParallelOnlyRun run = runParallelOnly(paper, true);
    ASSERT_TRUE(run.ok);
    const AngleOptimizationReport& report = run.report;
    EXPECT_EQ(report.revertedNoGain, !paper);
    EXPECT_FALSE(report.revertedDetached);
    // Asked again further inside (retryMargin), the contacts stay infeasible
    // just as well: the first answer stands.
    EXPECT_TRUE(report.retried);
    EXPECT_FALSE(report.retryKept);
    if (paper)
    {
      EXPECT_FALSE(report.movedParts.empty());
      EXPECT_GE(report.infeasibleAfter, report.infeasibleBefore);
    }
    else
    {
      EXPECT_TRUE(report.movedParts.empty());
      EXPECT_EQ(report.infeasibleAfter, report.infeasibleBefore);
      EXPECT_TRUE(run.model.brokenContacts.empty());
      expectUnchanged(run.model, run.before);
    }
  }
}

// With the legs free to turn as well, the solve has no answer that holds
// together: it carries the legs away from the rails. Such an answer is
// undone whatever the options, with a warning that names the part, and the
// model is as it was.
TEST(AngleOptimization, AnAnswerThatLeavesAPartTouchingNothingIsUndone)
{
  for (const bool paper : { false, true })
  {
    const ParallelOnlyRun run = runParallelOnly(paper, false);
    ASSERT_TRUE(run.ok);
    const AngleOptimizationReport& report = run.report;
    EXPECT_TRUE(report.revertedDetached) << paper;
    EXPECT_FALSE(report.revertedNoGain) << paper;
    EXPECT_TRUE(report.movedParts.empty()) << paper;
    EXPECT_EQ(report.infeasibleAfter, report.infeasibleBefore) << paper;
    const bool warned = std::any_of(run.warnings.begin(), run.warnings.end(), [](const std::string& w) {
      return w.find("its answer was undone, as it") != std::string::npos &&
        w.find("'leg_") != std::string::npos;
    });
    EXPECT_TRUE(warned) << paper;
    expectUnchanged(run.model, run.before);
  }
}

Model makeFrameWithDiagonal();

// A trestle: a rail across the tops of two legs, and on it a slat laid at
// 30 degrees across it, near the rail's end; beside it a second slat whose
// middle crosses the first's, face on face, at 50 degrees.
Model makeTrestleWithSlats()
{
  Model model;
  model.parts.push_back(box("left", { 0.04, 0.04, 0.45 }, { -0.3, 0.0, 0.225 }));
  model.parts.push_back(box("right", { 0.04, 0.04, 0.45 }, { 0.3, 0.0, 0.225 }));
  model.parts.push_back(box("rail", { 0.64, 0.04, 0.04 }, { 0.0, 0.0, 0.469 }));
  const auto about = [](double angle)
  { return Eigen::AngleAxisd(angle * degree, Eigen::Vector3d::UnitZ()).toRotationMatrix(); };
  model.parts.push_back(box("slat", { 0.4, 0.06, 0.02 }, { 0.28, 0.0, 0.4979 }, about(30.0)));
  model.parts.push_back(box("cross", { 0.3, 0.05, 0.02 }, { 0.28, 0.0, 0.5178 }, about(-20.0)));
  return woodenAndAnalysed(std::move(model));
}

// A lap (two bars face on face: a slat on a rail, an X brace's bars) holds at
// any angle: it is feasible and nothing moves for it. A rail on a leg's top,
// a brace whose end meets a frame's corner in the frame's plane, are no
// laps. With judgeLaps (the paper), the laps' angles are judged.
TEST(AngleOptimization, ALapHoldsAtAnyAngle)
{
  Model model = makeTrestleWithSlats();
  const int rail = partNamed(model, "rail"), slat = partNamed(model, "slat"),
            cross = partNamed(model, "cross");
  for (const auto& [a, b, lap] : std::vector<std::tuple<const char*, const char*, bool>>{
         { "rail", "slat", true }, { "slat", "cross", true }, { "left", "rail", false },
         { "right", "rail", false } })
  {
    const Contact* contact = contactBetween(model, partNamed(model, a), partNamed(model, b));
    ASSERT_NE(contact, nullptr) << a << " " << b;
    EXPECT_EQ(isLapContact(model, *contact), lap) << a << " " << b;
  }
  EXPECT_NEAR(contactBetween(model, rail, slat)->angle, 30.0, 1.0);
  EXPECT_NEAR(contactBetween(model, slat, cross)->angle, 50.0, 1.0);
  for (const Model& other : { makeFrameWithDiagonal(), makeLeaningChair(70.0, Material::Wood) })
  {
    for (const Contact& contact : other.contacts)
    {
      EXPECT_FALSE(isLapContact(other, contact))
        << other.parts[static_cast<std::size_t>(contact.parts[0])].name << " "
        << other.parts[static_cast<std::size_t>(contact.parts[1])].name;
    }
  }
  for (const bool judge : { false, true })
  {
    Model m = model;
    AngleOptimizationOptions options;
    options.judgeLaps = judge;
    AngleOptimizationReport report;
    Warnings warnings;
    ASSERT_TRUE(optimizeAngles(m, histograms(), options, report, warnings).ok());
    EXPECT_EQ(report.infeasibleBefore, judge ? 2 : 0);
    if (!judge)
    {
      EXPECT_TRUE(report.movedParts.empty());
      EXPECT_EQ(report.infeasibleAfter, 0);
      for (const Contact& contact : m.contacts)
      {
        EXPECT_GE(contact.feasibility, 0.2);
      }
    }
  }
}

// A wooden back leg drawn as two members (a chair's leg and back post, split
// where the post rakes back by `kink` degrees; `twist` turns the post about its
// own axis; `lap` sets it beside the leg's top, along it by that length,
// instead of on its end), a front leg and a seat rail between them, every
// part of wood.
Model makeKinkedLeg(double kink, double twist = 0.0, double lap = 0.0)
{
  Model model;
  const double t = 0.04; // square section
  model.parts.push_back(box("leg.1", { t, t, 0.45 }, { 0.0, 0.0, 0.225 }));
  const Eigen::Matrix3d rake = Eigen::AngleAxisd(-kink * degree, Eigen::Vector3d::UnitY()).toRotationMatrix() *
    Eigen::AngleAxisd(twist * degree, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  // The post stands on the leg's top, entering it by 2 mm.
  const Eigen::Vector3d foot = lap > 0.0 ? Eigen::Vector3d(-t + 0.001, 0.0, 0.45 - lap) : Eigen::Vector3d(0.0, 0.0, 0.448);
  model.parts.push_back(box("leg.2", { t, t, 0.25 }, foot + rake * Eigen::Vector3d(0.0, 0.0, 0.125), rake));
  model.parts.push_back(box("front", { t, t, 0.45 }, { 0.4, 0.0, 0.225 }));
  model.parts.push_back(box("rail", { 0.4 - t + 0.004, 0.02, 0.04 }, { 0.2, 0.0, 0.2 }));
  return woodenAndAnalysed(std::move(model));
}

// A back leg that rakes back 10 degrees, which wood is not joined at, is sawn
// from one board to the outline of both its members, as thick as they are;
// the rail meets the leg as before, and nothing else changes. A kink of 30
// degrees (short grain across it), one twisted out of the board's plane, a
// post lapped along the leg's side instead of standing on its end, or the
// paper's stage (sawnKinkAngle 0) leave the members apart.
TEST(AngleOptimization, AGentlyKinkedWoodenLegIsSawnFromOneBoard)
{
  const TrainedDatabase database = histograms();
  Model model = makeKinkedLeg(10.0);
  ASSERT_EQ(model.parts.size(), 4u);
  const Contact* kink = contactBetween(model, 0, 1);
  ASSERT_NE(kink, nullptr);
  EXPECT_NEAR(kink->angle, 10.0, 0.5);
  const Model given = model;
  AngleOptimizationOptions options;
  AngleOptimizationReport report;
  Warnings warnings;
  ASSERT_TRUE(optimizeAngles(model, database, options, report, warnings).ok());
  EXPECT_EQ(report.infeasibleBefore, 1);
  EXPECT_EQ(report.infeasibleAfter, 0);
  EXPECT_EQ(report.sawnContacts, 1);
  ASSERT_EQ(model.parts.size(), 3u);
  EXPECT_EQ(report.partMap, (std::vector<int>{ 0, 0, 1, 2 }));
  EXPECT_EQ(report.sawnParts, (std::vector<int>{ 0 }));
  const Part& leg = model.parts[0];
  EXPECT_EQ(leg.name, "leg"); // all of the part's members: its name
  EXPECT_EQ(leg.material, Material::Wood);
  EXPECT_EQ(model.parts[1].name, "front");
  EXPECT_EQ(model.parts[2].name, "rail");
  EXPECT_TRUE(model.parts[1].vertices.isApprox(given.parts[2].vertices));
  EXPECT_TRUE(model.parts[2].vertices.isApprox(given.parts[3].vertices));
  std::string reason;
  EXPECT_TRUE(isSolid(leg, reason)) << reason;
  // As thick as the members (40 mm), as tall as both, and holding them:
  // their volume, less the 2 mm they overlapped, and a little more where
  // the elbow is filled and the outline holds them (to 1.4 mm).
  EXPECT_NEAR(leg.box.extent[2], 0.04, 1e-3);
  EXPECT_NEAR(leg.box.extent[0], 0.45 - 0.002 + 0.25 * std::cos(10.0 * degree) + 0.02 * std::sin(10.0 * degree), 0.005);
  const double members = 0.04 * 0.04 * (0.45 + 0.25);
  EXPECT_GE(solidVolume(leg), 0.99 * members);
  EXPECT_LE(solidVolume(leg), 1.08 * members);
  for (int m : { 0, 1 })
  {
    const Eigen::MatrixX3d local =
      (given.parts[static_cast<std::size_t>(m)].vertices.rowwise() - leg.box.center.transpose()) * leg.box.axes;
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_LE(local.col(k).cwiseAbs().maxCoeff(), 0.5 * leg.box.extent[k] + 1e-3) << m << " " << k;
    }
  }
  const Contact* rail = contactBetween(model, 0, 2);
  ASSERT_NE(rail, nullptr);
  EXPECT_NEAR(rail->angle, 90.0, 5.0);
  EXPECT_TRUE(model.brokenContacts.empty());
  EXPECT_TRUE(report.movedParts.empty());
  EXPECT_NE(std::find_if(warnings.begin(), warnings.end(),
              [](const std::string& w) { return w.find("sawn as one part, 'leg'") != std::string::npos; }),
    warnings.end());

  for (const auto& [angle, twist, lap, off] : { std::tuple{ 30.0, 0.0, 0.0, false },
         std::tuple{ 10.0, 45.0, 0.0, false }, std::tuple{ 10.0, 0.0, 0.15, false }, std::tuple{ 10.0, 0.0, 0.0, true } })
  {
    Model apart = makeKinkedLeg(angle, twist, lap);
    if (lap > 0.0)
    {
      const Contact* lapped = contactBetween(apart, 0, 1);
      ASSERT_NE(lapped, nullptr);
      EXPECT_NEAR(lapped->angle, 10.0, 0.5);
    }
    AngleOptimizationOptions paper;
    paper.sawnKinkAngle = off ? 0.0 : paper.sawnKinkAngle;
    ASSERT_TRUE(optimizeAngles(apart, database, paper, report, warnings).ok());
    EXPECT_EQ(report.sawnContacts, 0) << angle << " " << twist << " " << lap;
    EXPECT_EQ(apart.parts.size(), 4u) << angle << " " << twist << " " << lap;
    EXPECT_EQ(report.partMap, (std::vector<int>{ 0, 1, 2, 3 }));
  }
}

TEST(AngleOptimization, UpDirectionIsDetectedFromTheFeet)
{
  Model table = testing::makeFiveBoxTable();
  EXPECT_TRUE(detectUpDirection(table).isApprox(Eigen::Vector3d::UnitZ()));
  // The same table with y up (the IKEA models' convention).
  const Eigen::Matrix3d zToY =
    Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  for (Part& part : table.parts)
  {
    part.vertices = (part.vertices * zToY.transpose()).eval();
  }
  EXPECT_TRUE(detectUpDirection(table).isApprox(Eigen::Vector3d::UnitY()))
    << detectUpDirection(table).transpose();
  // Upside down.
  for (Part& part : table.parts)
  {
    part.vertices.col(1) *= -1.0;
  }
  EXPECT_TRUE(detectUpDirection(table).isApprox(-Eigen::Vector3d::UnitY()));
}

TEST(AngleOptimization, LeaningWoodenBackPostsAreStoodUpright)
{
  Model model = makeLeaningChair(70.0, Material::Wood);
  const int leftPost = partNamed(model, "left_post");
  const int leftRail = partNamed(model, "left_rail");
  const int rightPost = partNamed(model, "right_post");
  const int rightRail = partNamed(model, "right_rail");
  const int topRail = partNamed(model, "top_rail");
  const Contact* before = contactBetween(model, leftPost, leftRail);
  ASSERT_NE(before, nullptr);
  EXPECT_NEAR(before->angle, 70.0, 1.0);
  ASSERT_NE(contactBetween(model, leftPost, topRail), nullptr);
  const std::vector<int> countsBefore = contactPointCounts(model, 0.05);

  const TrainedDatabase database = histograms();
  AngleOptimizationOptions options;
  AngleOptimizationReport report;
  Warnings warnings;
  ASSERT_TRUE(optimizeAngles(model, database, options, report, warnings).ok());
  EXPECT_TRUE(model.anglesOptimized);
  EXPECT_EQ(report.infeasibleBefore, 2);
  EXPECT_EQ(report.contactClasses, 1); // the two posts share one assignment
  EXPECT_FALSE(report.truncated);
  ASSERT_EQ(report.relaxations.size(), 2u);
  EXPECT_EQ(report.relaxations[0], AngleRelaxation::Slide);
  EXPECT_EQ(report.relaxations[1], AngleRelaxation::Slide);
  EXPECT_EQ(report.movedParts, (std::vector<int>{ leftPost, rightPost }));
  EXPECT_LT(report.objective, 1e-3);
  EXPECT_GT(report.objectiveBefore, 2 * std::pow(15 * degree, 2));

  // Every wood-wood contact is within 3 degrees of a feasible angle.
  for (const Contact& contact : model.contacts)
  {
    if (std::isnan(contact.angle))
    {
      continue;
    }
    const double target = targetAngle(database, Material::Wood, contact.angle, 0.2);
    EXPECT_LE(std::abs(contact.angle - target), 3.0)
      << model.parts[static_cast<std::size_t>(contact.parts[0])].name << " - "
      << model.parts[static_cast<std::size_t>(contact.parts[1])].name;
  }
  // The posts still stand on the rails and hold the top rail, now upright.
  for (auto [post, rail] : { std::pair{ leftPost, leftRail }, std::pair{ rightPost, rightRail } })
  {
    const Contact* after = contactBetween(model, post, rail);
    ASSERT_NE(after, nullptr);
    EXPECT_NEAR(after->angle, 90.0, 3.0);
    EXPECT_NEAR(after->angleBefore, 70.0, 1.0);
    EXPECT_GE(after->feasibility, 0.2);
    EXPECT_NE(contactBetween(model, post, topRail), nullptr);
    const Eigen::Vector3d axis = model.parts[static_cast<std::size_t>(post)].box.axes.col(0);
    EXPECT_GT(std::abs(axis.z()), std::cos(3 * degree));
  }
  // No part hangs.
  const std::vector<int> counts = contactPointCounts(model, 0.05);
  for (std::size_t p = 0; p < counts.size(); ++p)
  {
    EXPECT_GE(counts[p], std::min(2, countsBefore[p])) << model.parts[p].name;
  }
  EXPECT_TRUE(model.brokenContacts.empty());
  EXPECT_EQ(report.infeasibleAfter, 0);
}

// After reform, unrelated parts are often congruent (one database part fitted
// to both). A post congruent with a rail that has no angle problem still
// moves when its like parts with a problem outnumber the fine ones; with the
// paper's rule (any fine partner keeps a part still) the posts stay leaning.
TEST(AngleOptimization, AFineCongruentPartDoesNotHoldPartsThatAllNeedToMove)
{
  for (bool paper : { false, true })
  {
    Model model = makeLeaningChair(70.0, Material::Wood);
    const int leftPost = partNamed(model, "left_post");
    const int rightPost = partNamed(model, "right_post");
    const int topRail = partNamed(model, "top_rail");
    ASSERT_GE(topRail, 0);
    model.repetitions.push_back({ { std::min(leftPost, topRail), std::max(leftPost, topRail) } });
    model.repetitions.push_back(
      { { std::min(leftPost, rightPost), std::max(leftPost, rightPost) } });
    AngleOptimizationOptions options;
    options.paperSymmetry = paper;
    AngleOptimizationReport report;
    Warnings warnings;
    ASSERT_TRUE(optimizeAngles(model, histograms(), options, report, warnings).ok());
    EXPECT_EQ(report.infeasibleBefore, 2);
    if (paper)
    {
      EXPECT_EQ(report.infeasibleAfter, 2); // still leaning
    }
    else
    {
      EXPECT_EQ(report.infeasibleAfter, 0);
      EXPECT_EQ(report.movedParts, (std::vector<int>{ leftPost, rightPost }));
    }
  }
}

TEST(AngleOptimization, FreeMetalAnglesStayWhereTheyWere)
{
  Model model = makeLeaningChair(70.0, Material::Metal);
  const Model before = model;
  AngleOptimizationReport report;
  Warnings warnings;
  ASSERT_TRUE(
    optimizeAngles(model, histograms(), AngleOptimizationOptions(), report, warnings).ok());
  EXPECT_EQ(report.infeasibleBefore, 0);
  EXPECT_TRUE(report.movedParts.empty());
  ASSERT_EQ(model.contacts.size(), before.contacts.size());
  for (std::size_t c = 0; c < model.contacts.size(); ++c)
  {
    EXPECT_EQ(model.contacts[c].parts, before.contacts[c].parts);
    EXPECT_TRUE(model.contacts[c].point.isApprox(before.contacts[c].point));
    EXPECT_FALSE(model.contacts[c].isNew);
    EXPECT_GE(model.contacts[c].feasibility, 0.2);
  }
  for (std::size_t p = 0; p < model.parts.size(); ++p)
  {
    EXPECT_EQ(model.parts[p].vertices, before.parts[p].vertices);
  }
}

// fig:angle_illust (a): a wooden bar across a frame, touching all four sides
// at angles near 40 and 50 degrees; it cannot be orthogonal to all four.
Model makeFrameWithDiagonal()
{
  Model model;
  const double width = 1.0, height = 0.8, bar = 0.05;
  model.parts.push_back(
    box("bottom", Eigen::Vector3d(width, bar, bar), Eigen::Vector3d(0, 0, 0.5 * bar)));
  model.parts.push_back(
    box("top", Eigen::Vector3d(width, bar, bar), Eigen::Vector3d(0, 0, height - 0.5 * bar)));
  for (int sx : { -1, 1 })
  {
    model.parts.push_back(box(sx < 0 ? "left" : "right",
      Eigen::Vector3d(bar, bar, height - 2 * bar),
      Eigen::Vector3d(sx * (0.5 * width - 0.5 * bar), 0, 0.5 * height)));
  }
  // The diagonal runs between the inner corners, its ends cut square.
  const Eigen::Vector3d from(-0.5 * width + bar, 0, bar);
  const Eigen::Vector3d to(0.5 * width - bar, 0, height - bar);
  const Eigen::Vector3d d = (to - from).normalized();
  const double thickness = 0.03;
  const double length = (to - from).norm() - 2.0 * thickness;
  const Eigen::Matrix3d rotation =
    Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), d).toRotationMatrix();
  model.parts.push_back(
    box("diagonal", Eigen::Vector3d(length, thickness, thickness), 0.5 * (from + to), rotation));
  for (Part& part : model.parts)
  {
    part.material = Material::Wood;
  }
  model.up = Eigen::Vector3d::UnitZ();
  PartAnalysisOptions analysis;
  analysis.contactDistanceFraction = 0.03;
  Warnings warnings;
  EXPECT_TRUE(analyzeModel(model, analysis, warnings).ok());
  return model;
}

TEST(AngleOptimization, BarAcrossAFrameEndsInOneOfTheTwoFeasibleConfigurations)
{
  Model model = makeFrameWithDiagonal();
  const int diagonal = partNamed(model, "diagonal");
  int touching = 0;
  for (const Contact& contact : model.contacts)
  {
    touching += (contact.parts[0] == diagonal || contact.parts[1] == diagonal) ? 1 : 0;
  }
  ASSERT_EQ(touching, 4);

  AngleOptimizationOptions options;
  options.analysis.contactDistanceFraction = 0.03;
  AngleOptimizationReport report;
  Warnings warnings;
  ASSERT_TRUE(optimizeAngles(model, histograms(), options, report, warnings).ok());
  EXPECT_EQ(report.infeasibleBefore, 4);
  EXPECT_EQ(report.contactClasses, 2); // with the sides, with the top and bottom
  EXPECT_EQ(report.movedParts, std::vector<int>{ diagonal });
  // Horizontal between the sides, or vertical between top and bottom.
  const Eigen::Vector3d axis = model.parts[static_cast<std::size_t>(diagonal)].box.axes.col(0);
  const bool horizontal = std::abs(axis.z()) < std::sin(3 * degree);
  const bool vertical = std::abs(axis.z()) > std::cos(3 * degree);
  EXPECT_TRUE(horizontal || vertical) << axis.transpose();
  const std::vector<std::string> keep = horizontal ? std::vector<std::string>{ "left", "right" }
                                                   : std::vector<std::string>{ "top", "bottom" };
  const std::vector<std::string> broken = horizontal ? std::vector<std::string>{ "top", "bottom" }
                                                     : std::vector<std::string>{ "left", "right" };
  for (const auto& name : keep)
  {
    const Contact* contact = contactBetween(model, diagonal, partNamed(model, name));
    ASSERT_NE(contact, nullptr) << name;
    EXPECT_NEAR(contact->angle, 90.0, 3.0);
  }
  for (const auto& name : broken)
  {
    EXPECT_EQ(contactBetween(model, diagonal, partNamed(model, name)), nullptr) << name;
  }
  EXPECT_EQ(model.brokenContacts.size(), 2u);
  EXPECT_EQ(report.brokenContacts, 2);
}

// A wooden stool whose four legs splay outwards by `splay` degrees to the left
// and right, under a square top; two rails, front and back, join the left and
// right legs halfway down, meeting them in the middle of their span.
Model makeSplayedStool(double splay)
{
  Model model;
  const double height = 0.5, top = 0.03, leg = 0.04, rail = 0.03, railHeight = 0.2;
  const double s = std::tan(splay * degree);
  const double legHeight = height - top;
  const double length = legHeight / std::cos(splay * degree);
  model.parts.push_back(box("top",
    Eigen::Vector3d(0.56, 0.56, top),
    Eigen::Vector3d(0, 0, height - 0.5 * top)));
  for (int sx : { -1, 1 })
  {
    for (int sy : { -1, 1 })
    {
      // The axis from the foot to the top, the top's centre at x = 0.2 sx.
      const Eigen::Vector3d axis = Eigen::Vector3d(-sx * s, 0, 1).normalized();
      const Eigen::Vector3d topCentre(0.2 * sx, 0.2 * sy, legHeight);
      const Eigen::Matrix3d rotation =
        Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
      // Set on the ground: the lowest corner of its foot at z = 0.
      Eigen::Vector3d centre = topCentre - 0.5 * length * axis;
      centre.z() += 0.5 * leg * std::sin(splay * degree) - (centre - 0.5 * length * axis).z();
      const std::string name = std::string(sx < 0 ? "left" : "right") + (sy < 0 ? "_front" : "_back");
      model.parts.push_back(box(name, Eigen::Vector3d(leg, leg, length), centre, rotation));
    }
  }
  for (int sy : { -1, 1 })
  {
    // Between the legs' inner faces at the rail's height.
    const double axisX = 0.2 + (legHeight - railHeight) * s;
    const double inner = axisX - 0.5 * leg / std::cos(splay * degree);
    model.parts.push_back(box(sy < 0 ? "front_rail" : "back_rail",
      Eigen::Vector3d(2.0 * inner, rail, rail),
      Eigen::Vector3d(0, 0.2 * sy, railHeight)));
  }
  return woodenAndAnalysed(std::move(model));
}

TEST(AngleOptimization, SplayedWoodenLegsTurnUprightOnTheirFeet)
{
  Model model = makeSplayedStool(10.0);
  const int frontRail = partNamed(model, "front_rail");
  const int backRail = partNamed(model, "back_rail");
  const int top = partNamed(model, "top");
  std::vector<int> legs;
  for (const char* name : { "left_front", "left_back", "right_front", "right_back" })
  {
    legs.push_back(partNamed(model, name));
    ASSERT_GE(legs.back(), 0);
    ASSERT_NE(contactBetween(model, legs.back(), top), nullptr) << name;
  }
  for (int leg : legs)
  {
    const int rail = model.parts[static_cast<std::size_t>(leg)].box.center.y() < 0 ? frontRail : backRail;
    const Contact* contact = contactBetween(model, leg, rail);
    ASSERT_NE(contact, nullptr);
    EXPECT_NEAR(contact->angle, 80.0, 1.0);
  }
  const std::vector<int> countsBefore = contactPointCounts(model, 0.05);

  // The paper's movers: the legs are met by the rails mid-span and stand on
  // the ground, so they stay; the rails cannot be square to both splayed legs.
  {
    Model paper = model;
    AngleOptimizationOptions options;
    options.fixGrounded = true;
    options.turnMidSpan = false;
    AngleOptimizationReport report;
    Warnings warnings;
    ASSERT_TRUE(optimizeAngles(paper, histograms(), options, report, warnings).ok());
    EXPECT_EQ(report.infeasibleBefore, 4);
    EXPECT_GE(report.infeasibleAfter, 2);
    for (int leg : legs)
    {
      EXPECT_EQ(std::count(report.movedParts.begin(), report.movedParts.end(), leg), 0);
    }
  }

  AngleOptimizationReport report;
  Warnings warnings;
  ASSERT_TRUE(
    optimizeAngles(model, histograms(), AngleOptimizationOptions(), report, warnings).ok());
  EXPECT_EQ(report.infeasibleBefore, 4);
  EXPECT_EQ(report.infeasibleAfter, 0);
  ASSERT_EQ(report.relaxations.size(), 4u);
  for (AngleRelaxation relaxation : report.relaxations)
  {
    EXPECT_EQ(relaxation, AngleRelaxation::Turn);
  }
  // The legs turn; the rails, whose ends rest on them, follow without turning.
  for (int leg : legs)
  {
    EXPECT_EQ(std::count(report.movedParts.begin(), report.movedParts.end(), leg), 1);
  }
  EXPECT_EQ(std::count(report.movedParts.begin(), report.movedParts.end(), top), 0);
  for (int rail : { frontRail, backRail })
  {
    EXPECT_GT(std::abs(model.parts[static_cast<std::size_t>(rail)].box.axes.col(0).x()),
      std::cos(0.5 * degree));
  }
  double ground = std::numeric_limits<double>::infinity();
  for (const Part& part : model.parts)
  {
    ground = std::min(ground, part.vertices.col(2).minCoeff());
  }
  EXPECT_NEAR(ground, 0.0, 1e-9);
  for (int leg : legs)
  {
    const Part& part = model.parts[static_cast<std::size_t>(leg)];
    // Upright, on its foot, under the top and still held by its rail.
    EXPECT_GT(std::abs(part.box.axes.col(0).z()), std::cos(2 * degree)) << part.name;
    EXPECT_NEAR(part.vertices.col(2).minCoeff(), 0.0, 1e-9) << part.name;
    EXPECT_NE(contactBetween(model, leg, top), nullptr) << part.name;
    const int rail = part.box.center.y() < 0 ? frontRail : backRail;
    const Contact* contact = contactBetween(model, leg, rail);
    ASSERT_NE(contact, nullptr) << part.name;
    EXPECT_NEAR(contact->angle, 90.0, 2.0);
    EXPECT_NEAR(contact->angleBefore, 80.0, 1.0);
  }
  // No part hangs.
  const std::vector<int> counts = contactPointCounts(model, 0.05);
  for (std::size_t p = 0; p < counts.size(); ++p)
  {
    EXPECT_GE(counts[p], std::min(2, countsBefore[p])) << model.parts[p].name;
  }
  EXPECT_TRUE(model.brokenContacts.empty());
}

TEST(AngleOptimization, TheEnumerationBoundIsReportedAndALocalSearchGoesOnPastIt)
{
  Model model = makeFrameWithDiagonal();
  AngleOptimizationOptions options;
  options.analysis.contactDistanceFraction = 0.03;
  options.maxAssignments = 2;
  AngleOptimizationReport report;
  Warnings warnings;
  ASSERT_TRUE(optimizeAngles(model, histograms(), options, report, warnings).ok());
  EXPECT_TRUE(report.truncated);
  EXPECT_EQ(report.assignmentsSolved, 2);
  // With the sides: slide or rotate the bar or a side, or release (5); with the
  // top and bottom: slide or rotate the bar or the other part, or release (5:
  // the bottom, held by the ground at both ends, may move over it).
  EXPECT_EQ(report.assignmentsTotal, 25.0);
  EXPECT_FALSE(warnings.empty());

  // The paper's movers: the bottom stands on the ground and stays (3).
  options.fixGrounded = true;
  options.turnMidSpan = false;
  Model paper = makeFrameWithDiagonal();
  ASSERT_TRUE(optimizeAngles(paper, histograms(), options, report, warnings).ok());
  EXPECT_EQ(report.assignmentsTotal, 15.0);

  // 25 assignments and a bound of 10: the search is local, a sweep of the
  // eight single changes from the model as it is, then changes from the best
  // of it while the bound allows; it still ends in a feasible frame.
  Model local = makeFrameWithDiagonal();
  const int diagonal = partNamed(local, "diagonal");
  AngleOptimizationOptions bounded;
  bounded.analysis.contactDistanceFraction = 0.03;
  bounded.maxAssignments = 10;
  ASSERT_TRUE(optimizeAngles(local, histograms(), bounded, report, warnings).ok());
  EXPECT_TRUE(report.truncated);
  EXPECT_EQ(report.assignmentsTotal, 25.0);
  EXPECT_LE(report.assignmentsSolved, 10);
  EXPECT_EQ(report.infeasibleBefore, 4);
  EXPECT_EQ(report.infeasibleAfter, 0);
  EXPECT_EQ(report.movedParts, std::vector<int>{ diagonal });
  const Eigen::Vector3d axis = local.parts[static_cast<std::size_t>(diagonal)].box.axes.col(0);
  EXPECT_TRUE(std::abs(axis.z()) < std::sin(3 * degree) || std::abs(axis.z()) > std::cos(3 * degree))
    << axis.transpose();
}

TEST(AngleOptimization, BadInputIsRefused)
{
  Model model = makeLeaningChair(70.0, Material::Wood);
  AngleOptimizationReport report;
  Warnings warnings;
  TrainedDatabase empty;
  EXPECT_FALSE(optimizeAngles(model, empty, AngleOptimizationOptions(), report, warnings).ok());
  Model unanalysed;
  unanalysed.parts.push_back(model.parts[0]);
  EXPECT_FALSE(
    optimizeAngles(unanalysed, histograms(), AngleOptimizationOptions(), report, warnings).ok());
  AngleOptimizationOptions options;
  options.feasibilityThreshold = 2.0;
  EXPECT_FALSE(optimizeAngles(model, histograms(), options, report, warnings).ok());
  // Aborting leaves the model as it was.
  const Model before = model;
  const Status status = optimizeAngles(model,
    histograms(),
    AngleOptimizationOptions(),
    report,
    warnings,
    [](double) { return false; });
  EXPECT_TRUE(status.wasAborted());
  const auto post = static_cast<std::size_t>(partNamed(model, "left_post"));
  EXPECT_EQ(model.parts[post].vertices, before.parts[post].vertices);
}

} // namespace
} // namespace mesh2fab
