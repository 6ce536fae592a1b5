// Closed, consistently oriented (outward) triangle meshes of simple solids:
// the building blocks of test models and of the furniture generator.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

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

// The mesh moved by a rigid (or any affine) transform; faces are flipped when the
// transform mirrors, so that the result stays outward-oriented.
TriangleMesh transformed(const TriangleMesh& mesh, const Eigen::Affine3d& transform);

// Each triangle split into four at its edge midpoints, `levels` times (shared
// edges split once, so a closed mesh stays closed). The shape does not change.
TriangleMesh subdivided(const TriangleMesh& mesh, int levels);

// Both meshes in one (no welding).
TriangleMesh merged(const TriangleMesh& a, const TriangleMesh& b);

} // namespace mesh2fab
