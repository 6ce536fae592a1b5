// Oriented bounding boxes (section 4.1, "Part analysis").
#pragma once

#include "Model.h"

#include <Eigen/Core>

#include <vector>

namespace mesh2fab
{

struct OrientedBoxOptions
{
  // Rounds of the refinement that fixes one axis and fits the other two by
  // rotating calipers (Toussaint 1983) on the projected convex hull.
  int refinementRounds = 10;
  // A round that shrinks the volume by less than this fraction ends the refinement.
  double relativeTolerance = 1e-9;
};

// Box of the points along their principal axes (PCA), axes ordered by extent.
OrientedBox principalAxesBox(const Eigen::MatrixX3d& points);

// The PCA box refined by rotating calipers: for each axis in turn, that axis is
// kept and the other two are replaced by the sides of the minimum-area rectangle
// enclosing the points projected on their plane. The volume never grows, so the
// result is never larger than the PCA box. Axes are ordered by extent, largest
// first, and form a right-handed frame. Points: #P by 3.
OrientedBox fitOrientedBox(const Eigen::MatrixX3d& points,
  const OrientedBoxOptions& options = OrientedBoxOptions());

// The box with axes re-ordered by descending extent and made right-handed.
OrientedBox canonicalBox(const OrientedBox& box);

// How a set of faces covers its convex hull, seen along axes.col(2), in
// the coordinates along axes.col(0) and axes.col(1): the hull (counter-
// clockwise), its area, the faces' area on the side that sees more of them,
// and whether every corner the faces use lies on the hull's boundary (to a
// millionth of its size; no reflex corner of a concave outline, no hole's
// rim). The corners are checked only where `minimumCover` (a fraction of the
// hull's area) is reached; otherwise cornersOnHull is false.
struct PlanCover
{
  std::vector<Eigen::Vector2d> hull;
  double hullArea = 0.0;
  double faceArea = 0.0;
  bool cornersOnHull = false;
};
// The convex hull of points in a plane, counter-clockwise (CGAL); fewer
// than three points where they have no area.
std::vector<Eigen::Vector2d> convexHull2(const std::vector<Eigen::Vector2d>& points);

PlanCover planCover(const Eigen::MatrixX3d& vertices,
  const Eigen::MatrixX3i& faces,
  const Eigen::Matrix3d& axes,
  double minimumCover);

} // namespace mesh2fab
