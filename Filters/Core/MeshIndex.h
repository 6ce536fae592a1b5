// A spatial search tree over one triangle mesh: closest points and line hits.
//
// Backed by CGAL's AABB tree; CGAL types stay in MeshIndex.cxx so that the
// heavy headers are compiled once.
#pragma once

#include <Eigen/Core>

#include <memory>

namespace mesh2fab
{

class MeshIndex
{
public:
  // Builds the tree over the non-degenerate triangles of the mesh.
  MeshIndex(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces);
  ~MeshIndex();
  MeshIndex(MeshIndex&&) noexcept;
  MeshIndex& operator=(MeshIndex&&) noexcept;
  MeshIndex(const MeshIndex&) = delete;
  MeshIndex& operator=(const MeshIndex&) = delete;

  // False when the mesh has no non-degenerate triangle (queries then find nothing).
  bool valid() const;

  // Squared distance from p to the mesh; +inf for an invalid index.
  double squaredDistance(const Eigen::Vector3d& p) const;
  // Closest point of the mesh to p; returns false for an invalid index.
  bool closestPoint(const Eigen::Vector3d& p, Eigen::Vector3d& closest) const;

  // Distance to the nearest hit on the mesh along the line through `origin`
  // with unit `direction`, on either side, ignoring triangle `skipFace` and hits
  // closer than minDistance. One traversal for both directions: cheaper than
  // two ray casts. Returns false when the line hits nothing else.
  bool nearestHitAlongLine(const Eigen::Vector3d& origin,
    const Eigen::Vector3d& direction,
    int skipFace,
    double minDistance,
    double& distance) const;

  // Whether p lies inside the closed mesh: the parity of the mesh's
  // crossings by three rays from p (fixed, skew directions), the majority of
  // them, so that a ray grazing an edge does not decide alone. For an open
  // mesh the answer means little.
  bool contains(const Eigen::Vector3d& p) const;

private:
  struct Impl;
  std::unique_ptr<Impl> Internals;
};

} // namespace mesh2fab
