// Oriented bounding boxes against known answers.
#include "OrientedBoxFit.h"
#include "Primitives.h"
#include "TestShapes.h"

#include <gtest/gtest.h>

#include <random>

namespace mesh2fab
{
namespace
{

Eigen::Affine3d randomPose(unsigned seed)
{
  Eigen::Affine3d pose = Eigen::Affine3d::Identity();
  pose.linear() = testing::randomRotation(seed);
  pose.translation() = Eigen::Vector3d(0.1 * seed, -0.2, 0.3);
  return pose;
}

// The fitted box of a rotated box is the box itself: extents within 1%,
// volume within 1% and never above the PCA box.
TEST(OrientedBox, RandomRotatedBoxesWithinOnePercent)
{
  for (unsigned seed = 1; seed <= 40; ++seed)
  {
    const Eigen::Vector3d size(0.4, 0.05 + 0.004 * seed, 0.02);
    const TriangleMesh mesh = transformed(makeBox(size), randomPose(seed));
    const OrientedBox pca = principalAxesBox(mesh.vertices);
    const OrientedBox box = fitOrientedBox(mesh.vertices);
    Eigen::Vector3d sorted = size;
    std::sort(sorted.data(), sorted.data() + 3, std::greater<double>());
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(box.extent[k], sorted[k], 0.005 * sorted[k]) << "seed " << seed << " axis " << k;
    }
    EXPECT_NEAR(box.volume(), size.prod(), 0.01 * size.prod()) << "seed " << seed;
    EXPECT_LE(box.volume(), pca.volume() * (1.0 + 1e-9)) << "seed " << seed;
    EXPECT_NEAR(box.axes.determinant(), 1.0, 1e-9);
  }
}

// A cylinder of radius r and length L: the best box is 2r x 2r x L; the
// polygonal cylinder's true box is within 1% of it.
TEST(OrientedBox, RandomRotatedCylindersWithinOnePercent)
{
  for (unsigned seed = 1; seed <= 20; ++seed)
  {
    const double radius = 0.01 + 0.001 * seed;
    const double length = 0.5;
    const TriangleMesh mesh = transformed(makeCylinder(radius, length, 64), randomPose(seed));
    const OrientedBox pca = principalAxesBox(mesh.vertices);
    const OrientedBox box = fitOrientedBox(mesh.vertices);
    const double trueVolume = 4.0 * radius * radius * length;
    EXPECT_NEAR(box.extent[0], length, 1e-6 * length);
    EXPECT_NEAR(box.volume(), trueVolume, 0.01 * trueVolume) << "seed " << seed;
    EXPECT_LE(box.volume(), pca.volume() * (1.0 + 1e-9)) << "seed " << seed;
  }
}

// Uneven triangulation (many vertices on one face) misleads PCA; the
// refinement recovers the true box.
TEST(OrientedBox, RefinementFixesSkewedPca)
{
  TriangleMesh mesh = makeBox(Eigen::Vector3d(0.3, 0.2, 0.1));
  Eigen::MatrixX3d points(mesh.vertices.rows() + 200, 3);
  points.topRows(mesh.vertices.rows()) = mesh.vertices;
  std::mt19937 generator(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 200; ++i)
  {
    // A dense diagonal strip of vertices on the top face.
    const double t = u(generator);
    points.row(mesh.vertices.rows() + i) << 0.15 * t, 0.1 * t, 0.05;
  }
  const OrientedBox pca = principalAxesBox(points);
  const OrientedBox box = fitOrientedBox(points);
  EXPECT_GT(pca.volume(), 1.05 * 0.006);
  EXPECT_NEAR(box.volume(), 0.006, 0.006 * 1e-6);
}

TEST(OrientedBox, FlatAndDegeneratePointSets)
{
  Eigen::MatrixX3d square(4, 3);
  square << 0, 0, 0, 1, 0, 0, 1, 2, 0, 0, 2, 0;
  const OrientedBox box = fitOrientedBox(square);
  EXPECT_NEAR(box.extent[0], 2.0, 1e-12);
  EXPECT_NEAR(box.extent[1], 1.0, 1e-12);
  EXPECT_NEAR(box.extent[2], 0.0, 1e-12);
  Eigen::MatrixX3d single(1, 3);
  single << 1, 2, 3;
  const OrientedBox point = fitOrientedBox(single);
  EXPECT_EQ(point.extent, Eigen::Vector3d::Zero());
  EXPECT_EQ(point.center, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(fitOrientedBox(Eigen::MatrixX3d(0, 3)).volume(), 0.0);
}

} // namespace
} // namespace mesh2fab
