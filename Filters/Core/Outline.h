#pragma once
// The outline of a flat part, and the prism that cuts it from a sheet.
//
// A board or sheet part is cut from stock of one thickness to any outline
// (a round tabletop, a shaped chair back, a ring): its outline is what a
// maker draws on the sheet. It is measured here by rasterising the part's
// faces projected along its box's third axis, tracing the boundary of the
// largest piece (marching squares) and simplifying it (Douglas-Peucker);
// the prism is that outline extruded, its caps a constrained Delaunay
// triangulation (CGAL) of the loops.
#include "Model.h"
#include "Primitives.h"

#include <Eigen/Core>

#include <vector>

namespace mesh2fab
{

struct Outline
{
  // Closed loops in the box's first two coordinates (relative to its centre):
  // the outer boundary counter-clockwise, holes clockwise. No point repeats.
  std::vector<std::vector<Eigen::Vector2d>> loops;
  // The area inside (the outer loop's less its holes').
  double area = 0.0;
};

struct OutlineOptions
{
  // Raster cells along the box's longer side.
  int resolution = 1024;
  // Loops are simplified to within this fraction of the longer side (at
  // least 1.5 cells).
  double tolerance = 0.002;
  // A part whose pieces other than the largest hold more than this fraction
  // of its area (slats in one mesh) has no outline; smaller ones are dropped.
  double maximumRest = 0.02;
  // Holes smaller than this fraction of the part's area are filled.
  double minimumHole = 0.005;
  // Every loop moved outwards (away from the inside) by this distance, in
  // the part's units, after simplification: an outline that holds the part
  // (the chords of a simplified curve lie inside it). 0: as traced.
  double grow = 0.0;
};
// The distance by which a traced outline may lie inside the part (its
// simplification tolerance), for a box of that longer side.
double outlineTolerance(double longerSide, const OutlineOptions& options = OutlineOptions());

// The outline of the faces (vertices, faces) seen along box.axes.col(2), in
// box coordinates. Empty loops when the part has no faces or no area there,
// or is several pieces.
Outline partOutline(const Eigen::MatrixX3d& vertices,
  const Eigen::MatrixX3i& faces,
  const OrientedBox& box,
  const OutlineOptions& options = OutlineOptions());

// The outline extruded from z0 to z1 (box coordinates along axes.col(2)) and
// placed in the world by the box: a closed, consistently oriented solid.
// False (and mesh untouched) when the loops cross or touch each other.
bool extrudedOutline(const Outline& outline, const OrientedBox& box, double z0, double z1, TriangleMesh& mesh);

} // namespace mesh2fab
