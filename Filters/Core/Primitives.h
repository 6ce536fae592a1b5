// Closed, consistently oriented (outward) triangle meshes of simple solids:
// the building blocks of test models and of the furniture generator.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace mesh2fab
{

struct TriangleMesh
{
  Eigen::MatrixX3d vertices; // #V by 3
  Eigen::MatrixX3i faces;    // #F by 3, counter-clockwise seen from outside
};

// Box of full side lengths `size`, centred at the origin, axis aligned.
TriangleMesh makeBox(const Eigen::Vector3d& size);

// Solid cylinder of the given radius along +z from z = 0 to z = length.
TriangleMesh makeCylinder(double radius, double length, int segments = 32);

// Hollow tube (a closed solid: outer wall, inner wall, annular end caps) along
// +z from z = 0 to z = length.
TriangleMesh makeTube(double outerRadius, double innerRadius, double length, int segments = 32);

// A polyline whose interior corners are replaced by circular arcs of radius
// `bendRadius` (smaller where a segment is too short for it), each arc drawn with
// `arcSegments` segments: the centre line of a bent tube. When `closed`, the
// polyline is a loop and its first point is a corner too (the result then
// starts and ends at the middle of its first segment).
std::vector<Eigen::Vector3d> filletPolyline(const std::vector<Eigen::Vector3d>& points,
  double bendRadius,
  int arcSegments,
  bool closed = false);

// A tube swept along a centre line: a closed solid with an outer wall of
// `outerRadius`, and, when innerRadius > 0, an inner wall (a hollow tube with
// annular end caps; solid rod otherwise). Frames are carried along the line by
// parallel transport, so the tube does not twist. A closed loop (closed = true)
// has no end caps. `segments` sides around.
TriangleMesh sweptTube(const std::vector<Eigen::Vector3d>& centerLine,
  double outerRadius,
  double innerRadius,
  int segments = 24,
  bool closed = false);

// The mesh moved by a rigid (or any affine) transform; faces are flipped when the
// transform mirrors, so that the result stays outward-oriented.
TriangleMesh transformed(const TriangleMesh& mesh, const Eigen::Affine3d& transform);

// Each triangle split into four at its edge midpoints, `levels` times (shared
// edges split once, so a closed mesh stays closed). The shape does not change.
TriangleMesh subdivided(const TriangleMesh& mesh, int levels);

// Both meshes in one (no welding).
TriangleMesh merged(const TriangleMesh& a, const TriangleMesh& b);

} // namespace mesh2fab
