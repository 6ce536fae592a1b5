// Oriented bounding boxes (section 4.1, "Part analysis").
#pragma once

#include "Model.h"

#include <Eigen/Core>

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

// The area of the convex hull of the points projected on the plane through
// the origin normal to `normal` (a unit vector); 0 for fewer than 3 points
// off a line.
// With `allOnHull`, also whether every point lies on the hull's boundary
// (to a millionth of its size): no point inside, as in a concave polygon's
// reflex corners or a hole's rim.
double projectedHullArea(const Eigen::MatrixX3d& points, const Eigen::Vector3d& normal, bool* allOnHull = nullptr);

} // namespace mesh2fab
