// The outline of a flat part and the prism cut to it.
#include "JointForming.h"
#include "Members.h"
#include "Outline.h"
#include "Primitives.h"
#include "TestShapes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mesh2fab
{
namespace
{

OrientedBox flatBox(double length, double width, double thickness, const Eigen::Vector3d& centre)
{
  OrientedBox box;
  box.center = centre;
  box.extent = Eigen::Vector3d(length, width, thickness);
  return box;
}

// The prism of an outline, as a part, must be one closed solid of the
// outline's area times its thickness.
void expectPrism(const Outline& outline, const OrientedBox& box, double thickness)
{
  TriangleMesh mesh;
  ASSERT_TRUE(extrudedOutline(outline, box, -0.5 * thickness, 0.5 * thickness, mesh));
  const Part part = testing::makePart("prism", mesh);
  std::string reason;
  EXPECT_TRUE(isSolid(part, reason)) << reason;
  EXPECT_NEAR(solidVolume(part), outline.area * thickness, 1e-9 * outline.area);
  const Eigen::Vector3d lo = mesh.vertices.colwise().minCoeff(), hi = mesh.vertices.colwise().maxCoeff();
  EXPECT_NEAR(hi.z() - lo.z(), thickness, 1e-12);
  EXPECT_NEAR(0.5 * (hi.z() + lo.z()), box.center.z(), 1e-12);
}

TEST(Outline, ARoundTopKeepsItsCircle)
{
  // A round top 1.2 m across, 20 mm thick, 0.7 m above the floor.
  Eigen::Affine3d pose = Eigen::Affine3d::Identity();
  pose.translation() = Eigen::Vector3d(0.3, -0.2, 0.69);
  const TriangleMesh disk = transformed(makeCylinder(0.6, 0.02, 96), pose);
  const OrientedBox box = flatBox(1.2, 1.2, 0.02, Eigen::Vector3d(0.3, -0.2, 0.7));
  const Outline outline = partOutline(disk.vertices, disk.faces, box);
  ASSERT_EQ(outline.loops.size(), 1u);
  EXPECT_NEAR(outline.area, M_PI * 0.36, 0.01 * M_PI * 0.36);
  for (const Eigen::Vector2d& p : outline.loops[0])
  {
    EXPECT_NEAR(p.norm(), 0.6, 0.006); // within a cell and the tolerance of the rim
  }
  EXPECT_LT(outline.loops[0].size(), 120u);
  EXPECT_GT(outline.loops[0].size(), 16u);
  expectPrism(outline, box, 0.018);
}

TEST(Outline, ARingKeepsItsHoleAndSmallHolesAreFilled)
{
  // A ring 1.0 m across with a wall of 40 mm, and a disk with a 10 mm hole
  // (under half a percent of its area: filled).
  const TriangleMesh ring = makeTube(0.5, 0.46, 0.03, 128);
  const OrientedBox box = flatBox(1.0, 1.0, 0.03, Eigen::Vector3d(0.0, 0.0, 0.015));
  const Outline outline = partOutline(ring.vertices, ring.faces, box);
  ASSERT_EQ(outline.loops.size(), 2u);
  const double area = M_PI * (0.25 - 0.46 * 0.46);
  EXPECT_NEAR(outline.area, area, 0.03 * area);
  expectPrism(outline, box, 0.03);
  const TriangleMesh pierced = makeTube(0.5, 0.005, 0.03, 64);
  const Outline filled = partOutline(pierced.vertices, pierced.faces, box);
  ASSERT_EQ(filled.loops.size(), 1u);
  EXPECT_NEAR(filled.area, M_PI * 0.25, 0.01 * M_PI * 0.25);
}

TEST(Outline, ARectangleIsItsBoxAndNothingIsNoOutline)
{
  const TriangleMesh board = makeBox(Eigen::Vector3d(0.8, 0.3, 0.018));
  const OrientedBox box = flatBox(0.8, 0.3, 0.018, Eigen::Vector3d::Zero());
  const Outline outline = partOutline(board.vertices, board.faces, box);
  ASSERT_EQ(outline.loops.size(), 1u);
  EXPECT_NEAR(outline.area, 0.8 * 0.3, 0.005 * 0.8 * 0.3);
  EXPECT_LE(outline.loops[0].size(), 8u); // four corners, each cut by half a cell at most
  expectPrism(outline, box, 0.018);
  EXPECT_TRUE(partOutline(Eigen::MatrixX3d(), Eigen::MatrixX3i(), box).loops.empty());
  // Two slats 10 mm apart in one mesh have no one outline.
  Eigen::Affine3d left = Eigen::Affine3d::Identity(), right = Eigen::Affine3d::Identity();
  left.translation() = Eigen::Vector3d(0.0, -0.08, 0.0);
  right.translation() = Eigen::Vector3d(0.0, 0.08, 0.0);
  const TriangleMesh slats = merged(transformed(makeBox(Eigen::Vector3d(0.8, 0.14, 0.018)), left),
    transformed(makeBox(Eigen::Vector3d(0.8, 0.14, 0.018)), right));
  EXPECT_TRUE(partOutline(slats.vertices, slats.faces, box).loops.empty());
  TriangleMesh mesh;
  EXPECT_FALSE(extrudedOutline(Outline(), box, 0.0, 1.0, mesh));
  EXPECT_FALSE(extrudedOutline(outline, box, 0.01, -0.01, mesh));
}

TEST(Outline, AConvexPlanIsItsHullExactlyAndANotchIsTraced)
{
  // A lone triangle (a part of an STL exported without its groups): its
  // outline is its three corners, exactly, and it has no members.
  Eigen::MatrixX3d v(3, 3);
  v << 0.0, 0.0, 0.0, 0.4, 0.0, 0.0, 0.1, 0.3, 0.0;
  Eigen::MatrixX3i f(1, 3);
  f << 0, 1, 2;
  OrientedBox box;
  box.center = Eigen::Vector3d(0.2, 0.15, 0.0);
  box.extent = Eigen::Vector3d(0.4, 0.3, 0.0);
  const Outline triangle = partOutline(v, f, box);
  ASSERT_EQ(triangle.loops.size(), 1u);
  ASSERT_EQ(triangle.loops[0].size(), 3u);
  EXPECT_NEAR(triangle.area, 0.06, 1e-15);
  for (const Eigen::Vector2d& p : triangle.loops[0])
  {
    double nearest = 1.0;
    for (Eigen::Index k = 0; k < 3; ++k)
    {
      nearest = std::min(nearest, (p - (v.row(k).head<2>().transpose() - box.center.head<2>())).norm());
    }
    EXPECT_LT(nearest, 1e-15);
  }
  Part lone = testing::makePart("triangle", TriangleMesh{ v, f });
  EXPECT_TRUE(convexPlan(lone, box));
  EXPECT_TRUE(skeletonFrameMembers(lone).empty());
  // An L-shaped board 0.6 by 0.6, arms 0.1 wide: its plan is a third of its
  // hull, so it is traced (and its area is the L's, not the hull's).
  const TriangleMesh arm = makeBox(Eigen::Vector3d(0.6, 0.1, 0.018));
  Eigen::Affine3d along = Eigen::Affine3d::Identity(), up = Eigen::Affine3d::Identity();
  along.translation() = Eigen::Vector3d(0.0, -0.25, 0.0);
  up.linear() = Eigen::AngleAxisd(0.5 * M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  up.translation() = Eigen::Vector3d(-0.25, 0.05, 0.0);
  const TriangleMesh ell = merged(transformed(arm, along), transformed(makeBox(Eigen::Vector3d(0.5, 0.1, 0.018)), up));
  const OrientedBox square = flatBox(0.6, 0.6, 0.018, Eigen::Vector3d::Zero());
  const Outline traced = partOutline(ell.vertices, ell.faces, square);
  EXPECT_NEAR(traced.area, 0.11, 0.02 * 0.11);
  EXPECT_FALSE(convexPlan(testing::makePart("ell", ell), square));
}

} // namespace
} // namespace mesh2fab
