// Reform: the contact solve against a dense reference, and wood to metal and
// metal to wood on generated models left out of the database.
#include "DesignCheck.h"
#include "JointForming.h"
#include "OrientedBoxFit.h"
#include "PartAnalysis.h"
#include "Geometry.h"
#include "Reform.h"
#include "Stock.h"
#include "TestShapes.h"
#include "Training.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <random>
#include <set>

namespace mesh2fab
{
namespace
{

TEST(ContactSolve, MatchesADenseLeastSquaresReference)
{
  const int parts = 6;
  const std::vector<std::array<int, 2>> contacts{
    { { 0, 1 } }, { { 1, 2 } }, { { 2, 3 } }, { { 3, 0 } }, { { 2, 4 } }, { { 4, 5 } }, { { 1, 5 } }
  };
  std::mt19937 random(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<std::array<Eigen::Vector3d, 2>> feet;
  for (std::size_t c = 0; c < contacts.size(); ++c)
  {
    feet.push_back({ { Eigen::Vector3d(u(random), u(random), u(random)),
      Eigen::Vector3d(u(random), u(random), u(random)) } });
  }
  Eigen::MatrixX3d t;
  ASSERT_TRUE(solveContactTranslations(parts, contacts, feet, { 0 }, t).ok());
  // Dense reference: unknowns t_1..t_5 per coordinate, rows (t_i - t_j) = p_j - p_i.
  for (int axis = 0; axis < 3; ++axis)
  {
    Eigen::MatrixXd a =
      Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(contacts.size()), parts - 1);
    Eigen::VectorXd b(static_cast<Eigen::Index>(contacts.size()));
    for (std::size_t c = 0; c < contacts.size(); ++c)
    {
      const int i = contacts[c][0], j = contacts[c][1];
      if (i > 0)
      {
        a(static_cast<Eigen::Index>(c), i - 1) += 1.0;
      }
      if (j > 0)
      {
        a(static_cast<Eigen::Index>(c), j - 1) -= 1.0;
      }
      b[static_cast<Eigen::Index>(c)] = feet[c][1][axis] - feet[c][0][axis];
    }
    const Eigen::VectorXd reference = a.colPivHouseholderQr().solve(b);
    EXPECT_DOUBLE_EQ(t(0, axis), 0.0);
    for (int p = 1; p < parts; ++p)
    {
      EXPECT_NEAR(t(p, axis), reference[p - 1], 1e-10);
    }
  }
  // A group of touching parts without a fixed part cannot be solved.
  EXPECT_FALSE(solveContactTranslations(parts, { { { 1, 2 } } }, { feet[0] }, { 0 }, t).ok());
}

TEST(ContactSolve, AConsistentSystemClosesEveryGap)
{
  // Feet that a set of translations can join exactly: the solve finds them.
  const std::vector<std::array<int, 2>> contacts{ { { 0, 1 } }, { { 1, 2 } }, { { 0, 2 } } };
  const Eigen::Vector3d shift1(0.1, 0.0, 0.0), shift2(0.0, -0.2, 0.05);
  std::vector<std::array<Eigen::Vector3d, 2>> feet{
    { { Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, 0) - shift1 } },
    { { Eigen::Vector3d(1, 0, 0) - shift1, Eigen::Vector3d(1, 0, 0) - shift2 } },
    { { Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 1, 0) - shift2 } }
  };
  Eigen::MatrixX3d t;
  ASSERT_TRUE(solveContactTranslations(3, contacts, feet, { 0 }, t).ok());
  EXPECT_LT((t.row(1).transpose() - shift1).norm(), 1e-12);
  EXPECT_LT((t.row(2).transpose() - shift2).norm(), 1e-12);
}

TEST(ContactSolve, ABarStretchesToReachBothWalls)
{
  // Two fixed walls 2 apart and a bar of length 1.8 between them: the bar
  // stretches by about 0.2 / 1.8 (a little less, for the penalty) and stays centred.
  const double half = 0.9, wall = 1.0;
  const std::vector<std::array<int, 2>> contacts{ { { 0, 1 } }, { { 1, 2 } } };
  const std::vector<std::array<Eigen::Vector3d, 2>> feet{
    { { Eigen::Vector3d(-wall, 0, 0), Eigen::Vector3d(-half, 0, 0) } },
    { { Eigen::Vector3d(half, 0, 0), Eigen::Vector3d(wall, 0, 0) } }
  };
  const std::vector<Eigen::Vector3d> centers{
    Eigen::Vector3d(-wall, 0, 0), Eigen::Vector3d::Zero(), Eigen::Vector3d(wall, 0, 0)
  };
  const std::vector<Eigen::Vector3d> axes{
    Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()
  };
  Eigen::MatrixX3d t;
  Eigen::VectorXd s;
  ASSERT_TRUE(solveContactMotions(
    3, contacts, feet, { 0, 2 }, centers, axes, { 1.0, 2 * half, 1.0 }, 0.001, t, s)
                .ok());
  EXPECT_NEAR(s[1], (wall - half) / half, 0.01);
  EXPECT_LT(t.row(1).norm(), 1e-9);
  EXPECT_DOUBLE_EQ(t.row(0).norm(), 0.0);
}

TEST(ContactSolve, PartsMeetAlongTheNormalAndSlideAcrossIt)
{
  // A bar whose end is 0.5 short of a fixed wall (contact normal x) and 1
  // above where it met it, resting on a fixed block (normal z, met exactly).
  // Across their normals the contacts weigh a tenth: the bar closes the gap
  // to the wall almost whole and stays on the block, t = (0.5, 0, 0.01) /
  // 1.01; without normals both contacts pull alike, t = (0.25, 0, 0.5).
  const std::vector<std::array<int, 2>> contacts{ { { 0, 1 } }, { { 1, 2 } } };
  const std::vector<std::array<Eigen::Vector3d, 2>> feet{
    { { Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(-0.5, 0, -1) } },
    { { Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 0, 0) } }
  };
  const std::vector<Eigen::Vector3d> centers{ Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0),
    Eigen::Vector3d(1, 0, -1) };
  const std::vector<Eigen::Vector3d> axes{ Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX(),
    Eigen::Vector3d::UnitY() };
  const std::vector<Eigen::Vector3d> normals{ Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitZ() };
  Eigen::MatrixX3d t;
  Eigen::VectorXd s;
  ASSERT_TRUE(solveContactMotions(
    3, contacts, feet, { 0, 2 }, centers, axes, { 1.0, 1.0, 1.0 }, 1e8, t, s, {}, Eigen::Vector3d::Zero(), normals, 1.0, 0.1)
                .ok());
  EXPECT_NEAR(t(1, 0), 0.5 / 1.01, 1e-6);
  EXPECT_NEAR(t(1, 1), 0.0, 1e-9);
  EXPECT_NEAR(t(1, 2), 0.01 / 1.01, 1e-6);
  EXPECT_NEAR(s[1], 0.0, 1e-6);
  ASSERT_TRUE(solveContactMotions(3, contacts, feet, { 0, 2 }, centers, axes, { 1.0, 1.0, 1.0 }, 1e8, t, s).ok());
  EXPECT_NEAR(t(1, 0), 0.25, 1e-6);
  EXPECT_NEAR(t(1, 2), 0.5, 1e-6);
}

TEST(ContactSolve, ALegsFootKeepsWhereItStood)
{
  // A leg standing at the origin, pulled 0.1 along x at its top by a fixed
  // wall: free, it moves the whole 0.1; with its foot anchored where it
  // stood (weight 1, as a contact's), half of it, t_x = 0.05, exactly.
  const std::vector<std::array<int, 2>> contacts{ { { 0, 1 } } };
  const std::vector<std::array<Eigen::Vector3d, 2>> feet{
    { { Eigen::Vector3d(0.1, 0, 0.8), Eigen::Vector3d(0, 0, 0.8) } }
  };
  const std::vector<Eigen::Vector3d> centers{ Eigen::Vector3d(0.2, 0, 0.8), Eigen::Vector3d(0, 0, 0.4) };
  const std::vector<Eigen::Vector3d> axes{ Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ() };
  FloorFoot foot;
  foot.part = 1;
  foot.foot = Eigen::Vector3d::Zero();
  foot.height = 0.0;
  Eigen::MatrixX3d t;
  Eigen::VectorXd s;
  ASSERT_TRUE(solveContactMotions(2, contacts, feet, { 0 }, centers, axes, { 1.0, 0.8 }, 1e8, t, s, { foot },
    Eigen::Vector3d::UnitZ())
                .ok());
  EXPECT_NEAR(t(1, 0), 0.1, 1e-6);
  foot.at = Eigen::Vector3d::Zero();
  foot.stand = Eigen::Vector3d::Zero();
  foot.anchor = 1.0;
  ASSERT_TRUE(solveContactMotions(2, contacts, feet, { 0 }, centers, axes, { 1.0, 0.8 }, 1e8, t, s, { foot },
    Eigen::Vector3d::UnitZ())
                .ok());
  EXPECT_NEAR(t(1, 0), 0.05, 1e-6);
  EXPECT_NEAR(t(1, 1), 0.0, 1e-9);
  EXPECT_NEAR(t(1, 2), 0.0, 1e-6);
}

// A leg 40 mm square and 0.5 long raked `degrees` from upright about y,
// its lower end's middle at the origin, and its axis.
TriangleMesh rakedLeg(double degrees, Eigen::Vector3d& axis, int subdivisions = 0)
{
  const double angle = degrees * 3.14159265358979 / 180.0;
  axis = Eigen::Vector3d(std::sin(angle), 0.0, std::cos(angle));
  Eigen::Affine3d pose = Eigen::Affine3d::Identity();
  pose.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY()).toRotationMatrix();
  pose.translation() = axis * 0.25;
  const TriangleMesh box = makeBox(Eigen::Vector3d(0.04, 0.04, 0.5));
  return transformed(subdivisions > 0 ? subdivided(box, subdivisions) : box, pose);
}

TEST(ContactSolve, NothingIsLeftBelowTheFloor)
{
  // A bar 0.5 long raked 30 degrees from upright, its lower end 0.02 below
  // the floor (z = 0): its vertices below are slid up along it onto the
  // floor, the upper end untouched. A bar lying across, 0.01 below, is lifted.
  const double angle = 30.0 * 3.14159265358979 / 180.0;
  const Eigen::Vector3d up(0.0, 0.0, 1.0);
  Eigen::Vector3d axis;
  TriangleMesh leg = rakedLeg(30.0, axis);
  leg.vertices.rowwise() -= Eigen::RowVector3d(0.0, 0.0, 0.02);
  const Eigen::VectorXd before = leg.vertices * up;
  const double below = levelOnFloor(leg.vertices, axis, up, 0.0);
  EXPECT_NEAR(below, 0.02 + 0.02 * std::sin(angle), 1e-12); // the lower corner
  const Eigen::VectorXd after = leg.vertices * up;
  EXPECT_NEAR(after.minCoeff(), 0.0, 1e-12);
  EXPECT_NEAR(after.maxCoeff(), before.maxCoeff(), 1e-12);
  for (Eigen::Index v = 0; v < after.size(); ++v)
  {
    EXPECT_NEAR(after[v], std::max(0.0, before[v]), 1e-12);
  }
  EXPECT_EQ(levelOnFloor(leg.vertices, axis, up, 0.0), 0.0); // level now
  TriangleMesh rail = transformed(makeBox(Eigen::Vector3d(0.5, 0.04, 0.04)),
    Eigen::Affine3d(Eigen::Translation3d(0.0, 0.0, 0.01)));
  EXPECT_NEAR(levelOnFloor(rail.vertices, Eigen::Vector3d::UnitX(), up, 0.0), 0.01, 1e-12);
  EXPECT_NEAR((rail.vertices * up).minCoeff(), 0.0, 1e-12);
  EXPECT_NEAR((rail.vertices * up).maxCoeff(), 0.04, 1e-12);
}

TEST(ContactSolve, ALegLeftShortReachesTheFloorAgain)
{
  // A leg 0.5 long raked 30 degrees, its lowest corner 0.01 above the floor:
  // stretched down along its length onto it, its top end where it was. One
  // farther up than allowed, and a bar lying across, are left alone.
  const double angle = 30.0 * 3.14159265358979 / 180.0;
  const Eigen::Vector3d up(0.0, 0.0, 1.0);
  Eigen::Vector3d axis;
  TriangleMesh leg = rakedLeg(30.0, axis);
  leg.vertices.rowwise() += (0.01 - (leg.vertices * up).minCoeff()) * up.transpose();
  const TriangleMesh before = leg;
  EXPECT_NEAR(reachFloor(leg.vertices, -axis, up, 0.0, 0.02), 0.01, 1e-12); // either way along
  EXPECT_NEAR((leg.vertices * up).minCoeff(), 0.0, 1e-9);
  const Eigen::VectorXd s0 = before.vertices * axis, s1 = leg.vertices * axis;
  Eigen::Index top = 0;
  s0.maxCoeff(&top);
  EXPECT_LT((leg.vertices.row(top) - before.vertices.row(top)).norm(), 1e-12);
  // Along the length only: the section is the same.
  for (Eigen::Index v = 0; v < leg.vertices.rows(); ++v)
  {
    const Eigen::Vector3d d = (leg.vertices.row(v) - before.vertices.row(v)).transpose();
    EXPECT_LT((d - d.dot(axis) * axis).norm(), 1e-12);
  }
  EXPECT_NEAR(s1.maxCoeff() - s1.minCoeff(), 0.5 + 0.01 / std::cos(angle), 1e-9);
  EXPECT_EQ(reachFloor(leg.vertices, axis, up, 0.0, 0.02), 0.0); // on it now
  TriangleMesh high = before;
  high.vertices.rowwise() += Eigen::RowVector3d(0.0, 0.0, 0.05);
  EXPECT_EQ(reachFloor(high.vertices, axis, up, 0.0, 0.02), 0.0);
  TriangleMesh rail = transformed(makeBox(Eigen::Vector3d(0.5, 0.04, 0.04)),
    Eigen::Affine3d(Eigen::Translation3d(0.0, 0.0, 0.03)));
  EXPECT_EQ(reachFloor(rail.vertices, Eigen::Vector3d::UnitX(), up, 0.0, 0.02), 0.0);
}

TEST(ContactSolve, ARakedLegsSquareFootIsCutLevel)
{
  // A leg 40 mm square and 0.5 long raked 15 degrees, standing on the
  // lower edge of its square end: the end's points slide along the leg onto
  // the floor (the upper edge by 0.04 sin 15 / cos 15), its top end stays.
  // One standing higher than `touch`, an upright one, and a bar lying
  // across are left alone.
  const double angle = 15.0 * 3.14159265358979 / 180.0;
  const Eigen::Vector3d up(0.0, 0.0, 1.0);
  Eigen::Vector3d axis;
  TriangleMesh leg = rakedLeg(15.0, axis, 2);
  leg.vertices.rowwise() -= (leg.vertices * up).minCoeff() * up.transpose();
  const TriangleMesh before = leg;
  EXPECT_NEAR(levelFoot(leg.vertices, leg.faces, axis, up, 0.0, 0.001), 0.04 * std::tan(angle), 1e-12);
  const Eigen::VectorXd s0 = before.vertices * axis, h1 = leg.vertices * up;
  int onFloor = 0;
  for (Eigen::Index v = 0; v < leg.vertices.rows(); ++v)
  {
    const Eigen::Vector3d d = (leg.vertices.row(v) - before.vertices.row(v)).transpose();
    EXPECT_LT((d - d.dot(axis) * axis).norm(), 1e-12); // along the leg only
    if (s0[v] <= s0.minCoeff() + 1e-9)
    {
      EXPECT_NEAR(h1[v], 0.0, 1e-12);
      ++onFloor;
    }
    else
    {
      EXPECT_LT(d.norm(), 1e-12) << v;
    }
  }
  EXPECT_GE(onFloor, 4);
  EXPECT_EQ(levelFoot(leg.vertices, leg.faces, axis, up, 0.0, 0.001), 0.0); // level now
  TriangleMesh high = before;
  high.vertices.rowwise() += Eigen::RowVector3d(0.0, 0.0, 0.01);
  EXPECT_EQ(levelFoot(high.vertices, high.faces, axis, up, 0.0, 0.001), 0.0);
  TriangleMesh upright = transformed(makeBox(Eigen::Vector3d(0.04, 0.04, 0.5)),
    Eigen::Affine3d(Eigen::Translation3d(0.0, 0.0, 0.25)));
  EXPECT_EQ(levelFoot(upright.vertices, upright.faces, up, up, 0.0, 0.001), 0.0);
  TriangleMesh rail = transformed(makeBox(Eigen::Vector3d(0.5, 0.04, 0.04)),
    Eigen::Affine3d(Eigen::Translation3d(0.0, 0.0, 0.02)));
  EXPECT_EQ(levelFoot(rail.vertices, rail.faces, Eigen::Vector3d::UnitX(), up, 0.0, 0.001), 0.0);
}

TEST(ContactSolve, ARunnerTiltedOffTheFloorIsShearedBackOntoIt)
{
  // A runner 0.9 long that stood on the floor at both ends, replaced by one
  // whose back end is 0.03 up: sheared down, the front end staying, the
  // section and length as they were. Where the original stood only at its
  // front (its back end up on a block), the back is left up. A leg standing
  // upright is not this function's.
  const Eigen::Vector3d up(0.0, 0.0, 1.0);
  const TriangleMesh original = transformed(makeBox(Eigen::Vector3d(0.9, 0.04, 0.03)),
    Eigen::Affine3d(Eigen::Translation3d(0.45, 0.0, 0.015)));
  TriangleMesh tilted = original;
  for (Eigen::Index v = 0; v < tilted.vertices.rows(); ++v)
  {
    tilted.vertices(v, 2) += 0.03 * tilted.vertices(v, 0) / 0.9;
  }
  TriangleMesh settled = tilted;
  EXPECT_NEAR(settleOnFloor(settled.vertices, original.vertices, Eigen::Vector3d::UnitX(), up, 0.0, 0.005, 0.05),
    0.03, 1e-12);
  EXPECT_LT((settled.vertices - original.vertices).cwiseAbs().maxCoeff(), 1e-12);
  // Farther up than allowed: left alone.
  TriangleMesh high = tilted;
  EXPECT_EQ(settleOnFloor(high.vertices, original.vertices, Eigen::Vector3d::UnitX(), up, 0.0, 0.005, 0.02), 0.0);
  // The original's back end was up on a block: only a front end off the
  // floor would be moved, and it is on it.
  TriangleMesh onBlock = original;
  for (Eigen::Index v = 0; v < onBlock.vertices.rows(); ++v)
  {
    onBlock.vertices(v, 2) += 0.03 * onBlock.vertices(v, 0) / 0.9;
  }
  TriangleMesh same = tilted;
  EXPECT_EQ(settleOnFloor(same.vertices, onBlock.vertices, Eigen::Vector3d::UnitX(), up, 0.0, 0.005, 0.05), 0.0);
  EXPECT_EQ(same.vertices, tilted.vertices);
  const TriangleMesh leg = transformed(makeBox(Eigen::Vector3d(0.04, 0.04, 0.7)),
    Eigen::Affine3d(Eigen::Translation3d(0.0, 0.0, 0.36)));
  TriangleMesh legCopy = leg;
  EXPECT_EQ(settleOnFloor(legCopy.vertices, leg.vertices, Eigen::Vector3d::UnitZ(), up, 0.0, 0.005, 0.05), 0.0);
}

TEST(ContactSolve, ALegPulledDownByTheTopShortensAboveTheFloor)
{
  // A leg 0.72 long standing on the floor (z = 0, up z) whose head is 0.02
  // inside the fixed top (its underside at 0.70): without the floor it moves
  // down 0.02, through the floor (a stretch costs more than a move); with
  // the floor as one more contact it shortens and its foot stays on the floor.
  const std::vector<std::array<int, 2>> contacts{ { { 0, 1 } } };
  const std::vector<std::array<Eigen::Vector3d, 2>> feet{
    { { Eigen::Vector3d(0, 0, 0.70), Eigen::Vector3d(0, 0, 0.72) } }
  };
  const std::vector<Eigen::Vector3d> centers{ Eigen::Vector3d(0, 0, 0.71), Eigen::Vector3d(0, 0, 0.36) };
  const std::vector<Eigen::Vector3d> axes{ Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ() };
  const std::vector<FloorFoot> floor{ { 1, Eigen::Vector3d(0, 0, 0.0), 0.0 } };
  Eigen::MatrixX3d t;
  Eigen::VectorXd s;
  ASSERT_TRUE(solveContactMotions(2, contacts, feet, { 0 }, centers, axes, { 1.0, 0.72 }, 0.001, t, s).ok());
  EXPECT_NEAR(t(1, 2), -0.02, 1e-3);
  ASSERT_TRUE(solveContactMotions(
    2, contacts, feet, { 0 }, centers, axes, { 1.0, 0.72 }, 0.001, t, s, floor, Eigen::Vector3d::UnitZ())
                .ok());
  const double foot = t(1, 2) + s[1] * (0.0 - 0.36);
  const double head = 0.72 + t(1, 2) + s[1] * (0.72 - 0.36);
  EXPECT_NEAR(foot, 0.0, 1e-3);
  EXPECT_NEAR(head, 0.70, 1e-3);
  EXPECT_LT(s[1], -0.02);
}

struct Fixture
{
  std::vector<Model> models;
  TrainedDatabase trained;
  Fixture()
  {
    models = testing::generatedModels(3000, 3);
    Warnings warnings;
    EXPECT_TRUE(trainDatabase(models, TrainingOptions(), trained, warnings).ok());
  }
};

const Fixture& fixture()
{
  static Fixture f;
  return f;
}

void checkReform(FurnitureCategory category, FurnitureStyle style, Material to, std::uint64_t seed)
{
  Model model = testing::generatedModels(seed, 1, { category }, { style })[0];
  const Model original = model;
  std::vector<Material> targets(model.parts.size(), to);
  ReformReport report;
  Warnings warnings;
  const std::string label =
    std::string(categoryName(category)) + "/" + styleName(style) + " to " + materialName(to);
  // Part for part (members are split in the test below).
  ReformOptions options;
  options.splitMembers = false;
  ASSERT_TRUE(
    reformModel(model, targets, fixture().models, fixture().trained, options, report, warnings)
      .ok())
    << label;
  ASSERT_EQ(model.parts.size(), original.parts.size());
  EXPECT_TRUE(model.analysed);
  for (std::size_t p = 0; p < model.parts.size(); ++p)
  {
    EXPECT_EQ(model.parts[p].material, to) << label;
    const auto& source = fixture().trained.parts[static_cast<std::size_t>(report.chosen[p])];
    EXPECT_EQ(source.material, to) << label << " part " << p;
    EXPECT_EQ(model.parts[p].sourceModel, source.model);
    EXPECT_EQ(model.parts[p].sourcePart, source.part);
    // Scaled along the original's longest axis to about its length (the
    // contact solve may stretch it a little further to meet its neighbours).
    const Eigen::Vector3d axis = original.parts[p].box.axes.col(0);
    const Eigen::VectorXd along = model.parts[p].vertices * axis;
    const double length = along.maxCoeff() - along.minCoeff();
    EXPECT_NEAR(length, original.parts[p].box.extent[0], 0.25 * original.parts[p].box.extent[0])
      << label << " part " << p;
  }
  for (const auto& r : original.repetitions)
  {
    EXPECT_EQ(
      report.chosen[static_cast<std::size_t>(r[0])], report.chosen[static_cast<std::size_t>(r[1])])
      << label;
  }
  EXPECT_LE(report.largestGap, 0.01 * original.scale) << label;
  // The original contacts are contacts of the reformed model.
  std::set<std::array<int, 2>> found;
  for (const auto& c : model.contacts)
  {
    found.insert(c.parts);
  }
  for (const auto& c : original.contacts)
  {
    EXPECT_TRUE(found.count(c.parts))
      << label << " lost contact " << original.parts[static_cast<std::size_t>(c.parts[0])].name
      << "-" << original.parts[static_cast<std::size_t>(c.parts[1])].name;
  }
}

TEST(Reform, WoodenChairToMetal)
{
  checkReform(FurnitureCategory::Chair, FurnitureStyle::Wood, Material::Metal, 777);
}

TEST(Reform, MetalChairToWood)
{
  checkReform(FurnitureCategory::Chair, FurnitureStyle::Metal, Material::Wood, 778);
}

TEST(Reform, WoodenTableToMetal)
{
  checkReform(FurnitureCategory::Table, FurnitureStyle::Wood, Material::Metal, 779);
}

// The five-box table (50 mm square legs, a 30 mm top) reformed with the
// design fitting keeps its sizes: to wood every section is wooden stock and
// stays; to metal the legs become 50 mm tube and the top, too thick for any
// steel, takes a stock section. Drawn in millimetres, the same design.
Model woodenTable(double unitsPerMetre)
{
  Model model = testing::makeFiveBoxTable();
  for (auto& part : model.parts)
  {
    part.material = Material::Wood;
    part.vertices *= unitsPerMetre;
  }
  model.up = Eigen::Vector3d::UnitZ();
  Warnings warnings;
  EXPECT_TRUE(analyzeModel(model, PartAnalysisOptions(), warnings).ok());
  return model;
}

DesignCheckResult reformAndCheck(const Model& input, Material to, ReformFit fit, Model& output)
{
  output = input;
  ReformOptions options;
  options.fit = fit;
  ReformReport report;
  Warnings warnings;
  EXPECT_TRUE(reformModel(output,
    std::vector<Material>(input.parts.size(), to),
    fixture().models,
    fixture().trained,
    options,
    report,
    warnings)
                .ok());
  DesignCheckResult result;
  DesignCheckOptions checkOptions;
  checkOptions.interference = false;
  EXPECT_TRUE(checkDesign(input, output, checkOptions, result, warnings).ok());
  return result;
}

TEST(ReformFit, ALevelSheetOfSteelIsAsThickAsItsSpanAsks)
{
  // sheetForSpan: t^3 = 12 (1 - 0.09) 0.0116 1000 a / (200000 0.01), up to
  // half a millimetre.
  EXPECT_DOUBLE_EQ(sheetForSpan(450.0), 3.5); // 3.05 mm
  EXPECT_DOUBLE_EQ(sheetForSpan(300.0), 3.0); // 2.67 mm
  EXPECT_DOUBLE_EQ(sheetForSpan(100.0), 2.0); // 1.85 mm
  EXPECT_DOUBLE_EQ(sheetForSpan(0.0), 0.0);
  // An 18 mm wooden seat board 450 by 400 mm, level, and the same board
  // standing up (a back), reformed to metal from a 1.2 mm database sheet:
  // the seat is a 3 mm sheet (its 400 mm span asks 2.94); the back, which
  // carries no sitter, and any board of a model whose up is unknown, keep the
  // database's 1.2 mm. To wood both keep their 18 mm.
  Model seat;
  seat.parts.push_back(testing::makePart("seat", makeBox(Eigen::Vector3d(0.45, 0.40, 0.018))));
  Warnings warnings;
  ASSERT_TRUE(analyzeModel(seat, PartAnalysisOptions(), warnings).ok());
  Model back;
  back.parts.push_back(testing::makePart("back",
    transformed(makeBox(Eigen::Vector3d(0.45, 0.40, 0.018)),
      Eigen::Affine3d(Eigen::AngleAxisd(0.5 * M_PI, Eigen::Vector3d::UnitX())))));
  ASSERT_TRUE(analyzeModel(back, PartAnalysisOptions(), warnings).ok());
  Model database;
  database.parts.push_back(testing::makePart("sheet", makeBox(Eigen::Vector3d(0.5, 0.4, 0.0012))));
  ASSERT_TRUE(analyzeModel(database, PartAnalysisOptions(), warnings).ok());
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  auto thickness = [&](const Model& model, Material target, const Eigen::Vector3d& upward)
  {
    Eigen::MatrixX3d v;
    Eigen::MatrixX3i f;
    placeReplacement(database.parts[0], model.parts[0], target, database.scale, model.scale,
      ReformOptions(), 1000.0, v, f, nullptr, upward);
    return fitOrientedBox(v).extent[2];
  };
  EXPECT_NEAR(thickness(seat, Material::Metal, up), 0.003, 1e-9);
  EXPECT_NEAR(thickness(back, Material::Metal, up), 0.0012, 1e-9);
  EXPECT_NEAR(thickness(seat, Material::Metal, Eigen::Vector3d::Zero()), 0.0012, 1e-9);
  EXPECT_NEAR(thickness(seat, Material::Wood, up), 0.018, 1e-9);
}

TEST(ReformFit, ASteelBarBendsAlongItsCentreLineAndAWoodenOneIsSawnStraight)
{
  // A tube leg 25 mm square: 600 mm straight up, then a hook 130 mm long
  // turned 50 degrees out towards +x. A straight database tube (a prism:
  // rings at its ends only) placed on it to metal is swept with rings along
  // its length, so that its straight run stays on the leg's and its top
  // follows the hook; to wood it stays a straight prism whose ends follow.
  const TriangleMesh run = transformed(subdivided(makeBox(Eigen::Vector3d(0.025, 0.025, 0.6)), 2),
    Eigen::Affine3d(Eigen::Translation3d(0.0, 0.0, 0.3)));
  const double turn = 50.0 * 3.14159265358979 / 180.0;
  const TriangleMesh hook = transformed(subdivided(makeBox(Eigen::Vector3d(0.025, 0.025, 0.13)), 2),
    Eigen::Translation3d(0.065 * std::sin(turn), 0.0, 0.6 + 0.065 * std::cos(turn)) *
      Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitY()));
  Model leg;
  leg.parts.push_back(testing::makePart("leg", merged(run, hook)));
  Warnings warnings;
  ASSERT_TRUE(analyzeModel(leg, PartAnalysisOptions(), warnings).ok());
  Model database;
  database.parts.push_back(testing::makePart("tube", makeBox(Eigen::Vector3d(0.03, 0.03, 1.0))));
  ASSERT_TRUE(analyzeModel(database, PartAnalysisOptions(), warnings).ok());
  const Part& tube = database.parts[0];
  ASSERT_EQ(tube.shapeClass, ShapeClass::Linear);
  for (const Material target : { Material::Metal, Material::Wood })
  {
    Eigen::MatrixX3d v;
    Eigen::MatrixX3i f;
    placeReplacement(tube, leg.parts[0], target, database.scale, leg.scale, ReformOptions(), 1000.0, v, f);
    double straightest = 0.0, farthest = -1.0;
    int middle = 0;
    for (Eigen::Index r = 0; r < v.rows(); ++r)
    {
      if (v(r, 2) > 0.15 && v(r, 2) < 0.45)
      {
        ++middle;
        straightest = std::max(straightest, std::abs(v(r, 0)));
      }
      farthest = std::max(farthest, v(r, 0));
    }
    Part placed;
    placed.vertices = v;
    placed.faces = f;
    std::string reason;
    EXPECT_TRUE(isSolid(placed, reason)) << reason;
    if (target == Material::Metal)
    {
      EXPECT_EQ(v.rows(), 25 * 4 + 2);
      EXPECT_GT(middle, 8);
      EXPECT_LT(straightest, 0.02); // on the straight run (12.5 mm each side of it)
      EXPECT_GT(farthest, 0.05);    // out along the hook
    }
    else
    {
      EXPECT_EQ(v.rows(), 8);
      EXPECT_EQ(middle, 0);
    }
  }
}

TEST(ReformFit, TheTableKeepsItsSizesInWood)
{
  for (double unitsPerMetre : { 1.0, 1000.0 })
  {
    const Model table = woodenTable(unitsPerMetre);
    Model out;
    const DesignCheckResult r = reformAndCheck(table, Material::Wood, ReformFit::Design, out);
    const std::string label = unitsPerMetre == 1.0 ? "metres" : "millimetres";
    EXPECT_DOUBLE_EQ(r.millimetresPerUnit, 1000.0 / unitsPerMetre) << label;
    EXPECT_TRUE(r.shapeKept) << label << " hd95 " << r.hd95;
    EXPECT_TRUE(r.boxKept) << label << " " << r.boxRatio.transpose();
    EXPECT_TRUE(r.floorKept) << label;
    EXPECT_TRUE(r.noFloating) << label;
    EXPECT_TRUE(r.inStock) << label;
    ASSERT_EQ(out.parts.size(), 5u);
    for (int leg = 0; leg < 4; ++leg)
    {
      EXPECT_NEAR(r.sections[static_cast<std::size_t>(leg)][0], 50.0, 1.0) << label;
      EXPECT_NEAR(r.sections[static_cast<std::size_t>(leg)][1], 50.0, 1.0) << label;
    }
    EXPECT_NEAR(r.sections[4][0], 30.0, 1.0) << label;
    EXPECT_NEAR(out.parts[4].box.extent[0], 1.0 * unitsPerMetre, 0.05 * unitsPerMetre) << label;
    EXPECT_NEAR(out.parts[4].box.extent[1], 0.6 * unitsPerMetre, 0.05 * unitsPerMetre) << label;
  }
}

TEST(ReformFit, TheTableToMetal)
{
  const Model table = woodenTable(1.0);
  Model out;
  const DesignCheckResult r = reformAndCheck(table, Material::Metal, ReformFit::Design, out);
  EXPECT_TRUE(r.shapeKept) << r.hd95;
  EXPECT_TRUE(r.boxKept) << r.boxRatio.transpose();
  EXPECT_TRUE(r.inStock) << "top " << r.sections[4][0] << " x " << r.sections[4][1] << " mm, "
                         << shapeClassName(out.parts[4].shapeClass);
  for (int leg = 0; leg < 4; ++leg)
  {
    EXPECT_NEAR(r.sections[static_cast<std::size_t>(leg)][1], 50.0, 1.0);
    EXPECT_EQ(out.parts[static_cast<std::size_t>(leg)].material, Material::Metal);
  }
  // No steel stock is a 30 mm slab 600 mm wide: the top takes a metal section.
  EXPECT_LE(r.sections[4][0], 12.0);
}

TEST(ReformFit, ThePaperFittingScalesTheLengthOnly)
{
  const Model table = woodenTable(1.0);
  Model out;
  reformAndCheck(table, Material::Metal, ReformFit::Paper, out);
  ASSERT_EQ(out.parts.size(), 5u);
  // Each leg is scaled to the 0.7 m length (within the contact solve's stretch);
  // its section is the database part's, relative to its model's size.
  for (int leg = 0; leg < 4; ++leg)
  {
    const Part& part = out.parts[static_cast<std::size_t>(leg)];
    EXPECT_NEAR(part.box.extent[0], 0.7, 0.7 * 0.2);
    const Model& sourceModel = fixture().models[static_cast<std::size_t>(part.sourceModel)];
    const Part& source = sourceModel.parts[static_cast<std::size_t>(part.sourcePart)];
    const double relative = table.scale / sourceModel.scale;
    EXPECT_NEAR(part.box.extent[2], source.box.extent[2] * relative, 0.05 * source.box.extent[2] * relative);
  }
}

// A metal chair's bent tube frames, reformed to wood, become straight wooden
// members that follow the tubes; kept whole (SplitMembers off), one part each.
TEST(ReformFit, BentFramesBecomeWoodenMembers)
{
  const Model chair =
    testing::generatedModels(778, 1, { FurnitureCategory::Chair }, { FurnitureStyle::Metal })[0];
  Model wood;
  const DesignCheckResult r = reformAndCheck(chair, Material::Wood, ReformFit::Design, wood);
  EXPECT_GT(wood.parts.size(), chair.parts.size());
  for (const auto& part : wood.parts)
  {
    EXPECT_EQ(part.material, Material::Wood);
    EXPECT_NE(part.shapeClass, ShapeClass::Curvilinear) << part.name;
  }
  EXPECT_TRUE(r.shapeKept) << r.hd95;
  EXPECT_TRUE(r.boxKept) << r.boxRatio.transpose();
  Model whole = chair;
  ReformOptions options;
  options.splitMembers = false;
  ReformReport report;
  Warnings warnings;
  ASSERT_TRUE(reformModel(whole, std::vector<Material>(chair.parts.size(), Material::Wood),
    fixture().models, fixture().trained, options, report, warnings)
                .ok());
  EXPECT_EQ(whole.parts.size(), chair.parts.size());
  EXPECT_EQ(report.splitParts, 0);
}

// The members split beforehand (as the filter does while the database
// loads) give the reform that reform's own split gives, part for part.
TEST(ReformFit, MembersSplitBeforehandReformAsReformsOwnSplit)
{
  Model chair = testing::generatedModels(778, 1, { FurnitureCategory::Chair }, { FurnitureStyle::Metal })[0];
  Warnings analysisWarnings;
  ASSERT_TRUE(analyzeModel(chair, PartAnalysisOptions(), analysisWarnings).ok());
  const std::vector<Material> wood(chair.parts.size(), Material::Wood);
  ReformOptions options;
  ReformMembers members;
  ASSERT_TRUE(splitReformMembers(chair, options, members).ok());
  EXPECT_TRUE(members.prepared);
  ASSERT_GT(members.split, 0);
  EXPECT_EQ(members.origin.size(), members.members.parts.size());
  Model own = chair, given = chair;
  ReformReport ownReport, givenReport;
  Warnings ownWarnings, givenWarnings;
  ASSERT_TRUE(reformModel(own, wood, fixture().models, fixture().trained, options, ownReport, ownWarnings).ok());
  ASSERT_TRUE(reformModel(given, wood, fixture().models, fixture().trained, options, givenReport, givenWarnings,
    ProgressCallback(), &members)
                .ok());
  EXPECT_EQ(givenReport.splitParts, ownReport.splitParts);
  EXPECT_EQ(givenReport.members, ownReport.members);
  EXPECT_EQ(givenWarnings, ownWarnings);
  ASSERT_EQ(given.parts.size(), own.parts.size());
  for (std::size_t p = 0; p < own.parts.size(); ++p)
  {
    EXPECT_EQ(given.parts[p].name, own.parts[p].name);
    EXPECT_TRUE(given.parts[p].vertices == own.parts[p].vertices) << own.parts[p].name;
    EXPECT_TRUE(given.parts[p].faces == own.parts[p].faces) << own.parts[p].name;
  }
}

// A stool's parts made wooden, z up, and analysed; and reformed to steel
// with `options` (members not split): one part for each.
void stoolToMetal(Model& stool, Model& steel, ReformOptions options, Warnings& warnings)
{
  for (auto& part : stool.parts)
  {
    part.material = Material::Wood;
  }
  stool.up = Eigen::Vector3d::UnitZ();
  ASSERT_TRUE(analyzeModel(stool, PartAnalysisOptions(), warnings).ok());
  steel = stool;
  options.splitMembers = false;
  ReformReport report;
  ASSERT_TRUE(reformModel(steel, std::vector<Material>(stool.parts.size(), Material::Metal), fixture().models,
    fixture().trained, options, report, warnings)
                .ok());
  ASSERT_EQ(steel.parts.size(), stool.parts.size());
}

// A stool whose seat is a slab 50 mm thick (z 0.40 to 0.45) on four legs,
// with two rails between the legs sunk 20 mm into the seat's underside, as a
// moulded seat wraps its rails. To metal the seat becomes a plate thinner
// than the slab, within it: the rails, pushed out of it along their contact's
// normal, lie under it, not through it, and still meet it.
TEST(ReformFit, AThickSeatMadeOfAPlateLiesOnItsRailsNotThroughThem)
{
  auto box = [](const char* name, const Eigen::Vector3d& size, const Eigen::Vector3d& centre)
  {
    return testing::makePart(
      name, transformed(subdivided(makeBox(size), 2), Eigen::Affine3d(Eigen::Translation3d(centre))));
  };
  Model stool;
  stool.parts.push_back(box("seat", Eigen::Vector3d(0.46, 0.46, 0.05), Eigen::Vector3d(0.0, 0.0, 0.425)));
  int leg = 0;
  for (const double x : { -0.2, 0.2 })
  {
    for (const double y : { -0.2, 0.2 })
    {
      stool.parts.push_back(box(
        leg++ % 2 ? "leg_b" : "leg_a", Eigen::Vector3d(0.04, 0.04, 0.4), Eigen::Vector3d(x, y, 0.2)));
    }
  }
  for (const double x : { -0.2, 0.2 })
  {
    stool.parts.push_back(box("rail", Eigen::Vector3d(0.03, 0.36, 0.03), Eigen::Vector3d(x, 0.0, 0.405)));
  }
  Warnings warnings;
  Model steel;
  ReformOptions options;
  stoolToMetal(stool, steel, options, warnings);
  if (HasFatalFailure())
  {
    return;
  }
  const Eigen::VectorXd seat = steel.parts[0].vertices.col(2);
  EXPECT_LT(seat.maxCoeff() - seat.minCoeff(), 0.03); // a plate, not the slab
  EXPECT_GT(seat.minCoeff(), 0.399);
  EXPECT_LT(seat.maxCoeff(), 0.45);
  // The solves leave the rails in the plate, level with its top at most
  // (the legs they butt against stretch up to the plate and take them
  // along); joint forming then trims them to butt against its underside.
  for (const std::size_t rail : { 5u, 6u })
  {
    EXPECT_LT(steel.parts[rail].vertices.col(2).maxCoeff(), seat.maxCoeff() + 0.001) << rail;
  }
  for (Contact& contact : steel.contacts)
  {
    contact.jointType = "weld";
  }
  steel.jointsInferred = true;
  JointFormingReport formed;
  ASSERT_TRUE(formJoints(steel, JointFormingOptions(), formed, warnings).ok());
  for (const std::size_t rail : { 5u, 6u })
  {
    EXPECT_NEAR(steel.parts[rail].vertices.col(2).maxCoeff(), seat.minCoeff(), 0.001) << rail;
  }
  DesignCheckResult result;
  ASSERT_TRUE(checkDesign(stool, steel, DesignCheckOptions(), result, warnings).ok());
  EXPECT_TRUE(result.noInterference) << result.maxInterference;
  EXPECT_TRUE(result.noFloating);
  EXPECT_TRUE(result.floorKept);
  // The paper's feet (the points of each part nearest the contact point)
  // take the rails' far sides to the plate's underside: through the plate.
  Model paper;
  options.contactNormals = false;
  stoolToMetal(stool, paper, options, warnings);
  if (HasFatalFailure())
  {
    return;
  }
  EXPECT_GT(paper.parts[5].vertices.col(2).maxCoeff(), paper.parts[0].vertices.col(2).maxCoeff());
}

TEST(ReformFit, TubeLegsMetEndOnStandWhereTheyStoodUnderAPlate)
{
  // A stool of a 50 mm seat on four round legs 40 mm across. To metal the
  // legs are tubes, whose ends the contact line meets down their bores, and
  // the seat a plate at its middle: each leg reaches up to the plate's
  // underside at its end's ring and stands where it stood, on the floor.
  // The nearest points of a bore are on its wall beside the line, which
  // took the legs sideways; and the solves stopped once the legs met the
  // plate, with the stool lifted off the floor by half the seat.
  Model stool;
  stool.parts.push_back(testing::makePart("seat",
    transformed(subdivided(makeBox(Eigen::Vector3d(0.46, 0.46, 0.05)), 2),
      Eigen::Affine3d(Eigen::Translation3d(0.0, 0.0, 0.425)))));
  const std::vector<Eigen::Vector2d> feet{ { -0.2, -0.2 }, { 0.2, -0.2 }, { -0.2, 0.2 }, { 0.2, 0.2 } };
  for (const auto& at : feet)
  {
    stool.parts.push_back(testing::makePart(
      "leg", transformed(makeCylinder(0.02, 0.4), Eigen::Affine3d(Eigen::Translation3d(at[0], at[1], 0.0)))));
  }
  Warnings warnings;
  Model steel;
  stoolToMetal(stool, steel, ReformOptions(), warnings);
  if (HasFatalFailure())
  {
    return;
  }
  ASSERT_EQ(stool.contacts.size(), 4u);
  const Eigen::VectorXd seat = steel.parts[0].vertices.col(2);
  EXPECT_LT(seat.maxCoeff() - seat.minCoeff(), 0.03); // a plate, not the slab
  for (std::size_t leg = 1; leg <= feet.size(); ++leg)
  {
    const Eigen::MatrixX3d& v = steel.parts[leg].vertices;
    // A tube: its section's middle is hollow.
    const Eigen::Vector2d axis = 0.5 * (v.leftCols<2>().colwise().minCoeff() + v.leftCols<2>().colwise().maxCoeff()).transpose();
    double nearest = std::numeric_limits<double>::infinity();
    for (Eigen::Index r = 0; r < v.rows(); ++r)
    {
      nearest = std::min(nearest, (v.row(r).leftCols<2>().transpose() - axis).norm());
    }
    ASSERT_GT(nearest, 0.005) << leg;
    EXPECT_LT((axis - feet[leg - 1]).norm(), 0.002) << leg;
    // On the floor: the first solve lifts every leg alike to the plate,
    // and the next ones, holding them on the floor, stretch them down again.
    EXPECT_NEAR(v.col(2).minCoeff(), 0.0, 0.0005) << leg;
    EXPECT_NEAR(v.col(2).maxCoeff(), seat.minCoeff(), 0.001) << leg;
  }
  DesignCheckResult result;
  ASSERT_TRUE(checkDesign(stool, steel, DesignCheckOptions(), result, warnings).ok());
  EXPECT_TRUE(result.noInterference) << result.maxInterference;
  EXPECT_TRUE(result.floorKept) << result.feetLift;
}

// A moulded tub 500 x 400 x 300 mm with walls 10 mm thick, drawn as five
// overlapping boards in one mesh (as moulded parts are drawn, with their
// bosses), on four legs. No database part is such a shell: to wood it keeps
// its own form, to be moulded, its five pieces united into one solid, and
// is said; the legs are replaced.
TEST(ReformFit, AShellNoDatabasePartFitsKeepsItsOwnForm)
{
  auto box = [](const Eigen::Vector3d& size, const Eigen::Vector3d& centre)
  { return transformed(subdivided(makeBox(size), 1), Eigen::Affine3d(Eigen::Translation3d(centre))); };
  const double z = 0.45;
  TriangleMesh tray = box(Eigen::Vector3d(0.5, 0.4, 0.01), Eigen::Vector3d(0.0, 0.0, z + 0.005));
  for (const double s : { -1.0, 1.0 })
  {
    // Each wall set into the bottom and into the walls across it.
    tray = merged(tray, box(Eigen::Vector3d(0.484, 0.01, 0.296), Eigen::Vector3d(0.0, s * 0.19, z + 0.152)));
    tray = merged(tray, box(Eigen::Vector3d(0.01, 0.396, 0.296), Eigen::Vector3d(s * 0.24, 0.0, z + 0.152)));
  }
  Model model;
  model.parts.push_back(testing::makePart("tray", tray));
  for (const double x : { -0.2, 0.2 })
  {
    for (const double y : { -0.15, 0.15 })
    {
      model.parts.push_back(testing::makePart(
        "leg", box(Eigen::Vector3d(0.04, 0.04, z), Eigen::Vector3d(x, y, 0.5 * z))));
    }
  }
  for (auto& part : model.parts)
  {
    part.material = Material::Metal;
  }
  model.up = Eigen::Vector3d::UnitZ();
  Warnings warnings;
  ASSERT_TRUE(analyzeModel(model, PartAnalysisOptions(), warnings).ok());
  ASSERT_EQ(model.parts[0].shapeClass, ShapeClass::Other);
  ASSERT_LT(model.parts[0].thickness, 0.25 * model.parts[0].box.extent[2]);
  std::string reason;
  ASSERT_FALSE(isSolid(model.parts[0], reason)); // its boards cross
  Model wood = model;
  ReformOptions options;
  options.splitMembers = false;
  ReformReport report;
  warnings.clear();
  ASSERT_TRUE(reformModel(wood, std::vector<Material>(model.parts.size(), Material::Wood), fixture().models,
    fixture().trained, options, report, warnings)
                .ok());
  ASSERT_EQ(report.mouldedParts, std::vector<int>{ 0 });
  EXPECT_EQ(wood.parts[0].material, Material::Wood);
  EXPECT_EQ(wood.parts[0].sourceModel, -1);
  EXPECT_TRUE(isSolid(wood.parts[0], reason)) << reason;
  // The union of the five boards, exactly: the bottom, the four walls above
  // it (0.29 high), less the four corners where the walls cross (7 x 10 mm);
  // 10 mm is a wooden stock thickness, so the wall is kept.
  const double united = 0.5 * 0.4 * 0.01 + 2 * 0.484 * 0.01 * 0.29 + 2 * 0.396 * 0.01 * 0.29 - 4 * 0.007 * 0.01 * 0.29;
  EXPECT_NEAR(solidVolume(wood.parts[0]), united, 1e-9);
  const Eigen::Vector3d size = wood.parts[0].vertices.colwise().maxCoeff() - wood.parts[0].vertices.colwise().minCoeff();
  EXPECT_NEAR(size.x(), 0.5, 0.02);
  EXPECT_NEAR(size.y(), 0.4, 0.02);
  bool said = false;
  for (const std::string& w : warnings)
  {
    said = said || w.find("'tray' keeps its own form, to be moulded in wood") != std::string::npos;
  }
  EXPECT_TRUE(said);
  for (std::size_t leg = 1; leg < wood.parts.size(); ++leg)
  {
    EXPECT_GE(wood.parts[leg].sourceModel, 0);
  }
  // Off, it is replaced from the database like any part.
  Model replaced = model;
  options.mouldedShellDistance = 0.0;
  ASSERT_TRUE(reformModel(replaced, std::vector<Material>(model.parts.size(), Material::Wood), fixture().models,
    fixture().trained, options, report, warnings)
                .ok());
  EXPECT_TRUE(report.mouldedParts.empty());
  EXPECT_GE(replaced.parts[0].sourceModel, 0);
}

TEST(Reform, BadInput)
{
  Model model =
    testing::generatedModels(780, 1, { FurnitureCategory::Chair }, { FurnitureStyle::Wood })[0];
  ReformReport report;
  Warnings warnings;
  Model unknown = model;
  for (auto& part : unknown.parts)
  {
    part.material = Material::Unknown;
  }
  const std::vector<Material> keep(model.parts.size(), Material::Unknown);
  EXPECT_FALSE(reformModel(
    unknown, keep, fixture().models, fixture().trained, ReformOptions(), report, warnings)
                 .ok());
  EXPECT_FALSE(
    reformModel(model, {}, fixture().models, fixture().trained, ReformOptions(), report, warnings)
      .ok());
  // A database of wooden models only cannot make metal furniture.
  std::vector<Model> wood =
    testing::generatedModels(781, 1, { FurnitureCategory::Chair }, { FurnitureStyle::Wood });
  TrainedDatabase woodOnly;
  ASSERT_TRUE(trainDatabase(wood, TrainingOptions(), woodOnly, warnings).ok());
  const std::vector<Material> metal(model.parts.size(), Material::Metal);
  const Status status =
    reformModel(model, metal, wood, woodOnly, ReformOptions(), report, warnings);
  EXPECT_FALSE(status.ok());
  EXPECT_NE(status.message().find("no metal part"), std::string::npos);
  // A model past the part limit is refused with its count, before any work.
  ReformOptions few;
  few.maximumParts = model.numberOfParts() - 1;
  const Status refused = reformModel(model, metal, fixture().models, fixture().trained, few, report, warnings);
  EXPECT_FALSE(refused.ok());
  EXPECT_NE(refused.message().find("the model has " + std::to_string(model.numberOfParts()) +
              " parts; reform takes at most " + std::to_string(few.maximumParts)),
    std::string::npos)
    << refused.message();
}

} // namespace
} // namespace mesh2fab
