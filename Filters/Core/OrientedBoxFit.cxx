#include "OrientedBoxFit.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/min_quadrilateral_2.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>
#include <vector>

namespace mesh2fab
{

namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point2 = Kernel::Point_2;

// Box with the given orthonormal axes that encloses the points.
OrientedBox enclose(const Eigen::MatrixX3d& points, const Eigen::Matrix3d& axes)
{
  const Eigen::MatrixX3d local = points * axes; // coordinates along each axis
  const Eigen::RowVector3d lo = local.colwise().minCoeff();
  const Eigen::RowVector3d hi = local.colwise().maxCoeff();
  OrientedBox box;
  box.axes = axes;
  box.extent = (hi - lo).transpose();
  box.center = axes * (0.5 * (hi + lo)).transpose();
  return box;
}

// Keeps axis `fixed` and fits the other two by the minimum-area rectangle of the
// projected convex hull.
OrientedBox refineAroundAxis(const Eigen::MatrixX3d& points, const Eigen::Matrix3d& axes, int fixed)
{
  const Eigen::Vector3d n = axes.col(fixed);
  const Eigen::Vector3d u = axes.col((fixed + 1) % 3);
  const Eigen::Vector3d v = n.cross(u);
  std::vector<Point2> projected;
  projected.reserve(static_cast<std::size_t>(points.rows()));
  for (Eigen::Index i = 0; i < points.rows(); ++i)
  {
    const Eigen::Vector3d p = points.row(i).transpose();
    projected.emplace_back(p.dot(u), p.dot(v));
  }
  std::vector<Point2> hull;
  CGAL::convex_hull_2(projected.begin(), projected.end(), std::back_inserter(hull));
  if (hull.size() < 3)
  {
    return enclose(points, axes);
  }
  std::vector<Point2> rectangle;
  CGAL::min_rectangle_2(hull.begin(), hull.end(), std::back_inserter(rectangle));
  if (rectangle.size() != 4)
  {
    return enclose(points, axes);
  }
  Eigen::Vector2d side(rectangle[1].x() - rectangle[0].x(), rectangle[1].y() - rectangle[0].y());
  if (!(side.norm() > 0.0))
  {
    side =
      Eigen::Vector2d(rectangle[2].x() - rectangle[1].x(), rectangle[2].y() - rectangle[1].y());
  }
  if (!(side.norm() > 0.0))
  {
    return enclose(points, axes);
  }
  side.normalize();
  Eigen::Matrix3d refined;
  refined.col(0) = (side.x() * u + side.y() * v).normalized();
  refined.col(1) = n.cross(refined.col(0)).normalized();
  refined.col(2) = n;
  return enclose(points, refined);
}
} // namespace

std::vector<Eigen::Vector2d> convexHull2(const std::vector<Eigen::Vector2d>& points)
{
  std::vector<Point2> projected, hull;
  projected.reserve(points.size());
  for (const auto& p : points)
  {
    projected.emplace_back(p.x(), p.y());
  }
  CGAL::convex_hull_2(projected.begin(), projected.end(), std::back_inserter(hull));
  std::vector<Eigen::Vector2d> out;
  out.reserve(hull.size());
  for (const auto& p : hull)
  {
    out.emplace_back(p.x(), p.y());
  }
  return out;
}

PlanCover planCover(const Eigen::MatrixX3d& vertices,
  const Eigen::MatrixX3i& faces,
  const Eigen::Matrix3d& axes,
  double minimumCover)
{
  PlanCover cover;
  const Eigen::MatrixX3d local = vertices * axes;
  double up = 0.0, down = 0.0;
  std::vector<char> used(static_cast<std::size_t>(vertices.rows()), 0);
  for (Eigen::Index f = 0; f < faces.rows(); ++f)
  {
    const Eigen::Vector2d a = local.row(faces(f, 0)).head<2>().transpose();
    const Eigen::Vector2d b = local.row(faces(f, 1)).head<2>().transpose();
    const Eigen::Vector2d c = local.row(faces(f, 2)).head<2>().transpose();
    const double area = 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
    (area > 0.0 ? up : down) += std::abs(area);
    for (int k = 0; k < 3; ++k)
    {
      used[static_cast<std::size_t>(faces(f, k))] = 1;
    }
  }
  cover.faceArea = std::max(up, down);
  std::vector<Point2> projected, hull;
  for (Eigen::Index v = 0; v < local.rows(); ++v)
  {
    if (used[static_cast<std::size_t>(v)])
    {
      projected.emplace_back(local(v, 0), local(v, 1));
    }
  }
  CGAL::convex_hull_2(projected.begin(), projected.end(), std::back_inserter(hull));
  if (hull.size() < 3)
  {
    return cover;
  }
  double twice = 0.0, size = 0.0;
  for (std::size_t k = 0; k < hull.size(); ++k)
  {
    const Point2& a = hull[k];
    const Point2& b = hull[(k + 1) % hull.size()];
    twice += a.x() * b.y() - a.y() * b.x();
    size = std::max(size, std::abs(a.x() - hull[0].x()) + std::abs(a.y() - hull[0].y()));
    cover.hull.emplace_back(a.x(), a.y());
  }
  cover.hullArea = 0.5 * std::abs(twice);
  if (!(cover.hullArea > 0.0) || cover.faceArea < minimumCover * cover.hullArea)
  {
    return cover;
  }
  const double tolerance = 1e-6 * size;
  cover.cornersOnHull = true;
  for (std::size_t i = 0; i < projected.size() && cover.cornersOnHull; ++i)
  {
    const Eigen::Vector2d p(projected[i].x(), projected[i].y());
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < cover.hull.size() && nearest > tolerance; ++k)
    {
      const Eigen::Vector2d& a = cover.hull[k];
      const Eigen::Vector2d d = cover.hull[(k + 1) % cover.hull.size()] - a;
      const double t = d.squaredNorm() > 0.0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
      nearest = std::min(nearest, (p - a - t * d).norm());
    }
    cover.cornersOnHull = nearest <= tolerance;
  }
  return cover;
}

OrientedBox canonicalBox(const OrientedBox& box)
{
  std::array<int, 3> order{ { 0, 1, 2 } };
  std::sort(
    order.begin(), order.end(), [&](int a, int b) { return box.extent[a] > box.extent[b]; });
  OrientedBox out;
  out.center = box.center;
  for (int k = 0; k < 3; ++k)
  {
    out.axes.col(k) = box.axes.col(order[k]);
    out.extent[k] = box.extent[order[k]];
  }
  // Deterministic signs: the largest component of axes 0 and 1 positive.
  for (int k = 0; k < 2; ++k)
  {
    Eigen::Index largest = 0;
    out.axes.col(k).cwiseAbs().maxCoeff(&largest);
    if (out.axes(largest, k) < 0.0)
    {
      out.axes.col(k) = -out.axes.col(k);
    }
  }
  out.axes.col(2) = out.axes.col(0).cross(out.axes.col(1)).normalized();
  return out;
}

OrientedBox principalAxesBox(const Eigen::MatrixX3d& points)
{
  if (points.rows() == 0)
  {
    return OrientedBox();
  }
  const Eigen::RowVector3d mean = points.colwise().mean();
  const Eigen::MatrixX3d centered = points.rowwise() - mean;
  const Eigen::Matrix3d covariance = centered.transpose() * centered;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  Eigen::Matrix3d axes = solver.eigenvectors();
  axes.col(2) = axes.col(0).cross(axes.col(1)).normalized();
  return canonicalBox(enclose(points, axes));
}

OrientedBox fitOrientedBox(const Eigen::MatrixX3d& points, const OrientedBoxOptions& options)
{
  OrientedBox best = principalAxesBox(points);
  if (points.rows() < 4)
  {
    return best;
  }
  // Smaller volume wins; among (near) equal volumes, as for flat parts, smaller area.
  auto smaller = [](const OrientedBox& a, const OrientedBox& b)
  {
    const double eps = 1e-12;
    return a.volume() < b.volume() * (1.0 - eps) ||
      (a.volume() <= b.volume() * (1.0 + eps) && a.area() < b.area() * (1.0 - eps));
  };
  for (int round = 0; round < options.refinementRounds; ++round)
  {
    const OrientedBox before = best;
    for (int fixed = 0; fixed < 3; ++fixed)
    {
      const OrientedBox candidate = refineAroundAxis(points, best.axes, fixed);
      if (smaller(candidate, best))
      {
        best = candidate;
      }
    }
    const double gain = before.volume() > 0.0 ? 1.0 - best.volume() / before.volume()
                                              : 1.0 - best.area() / std::max(before.area(), 1e-300);
    if (gain < options.relativeTolerance)
    {
      break;
    }
  }
  return canonicalBox(best);
}

} // namespace mesh2fab
