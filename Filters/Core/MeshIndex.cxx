#include "MeshIndex.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

#include <iterator>
#include <limits>
#include <vector>

namespace mesh2fab
{

namespace
{
using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;
using TriangleIterator = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, TriangleIterator>;
using Traits = CGAL::AABB_traits<Kernel, Primitive>;
using Tree = CGAL::AABB_tree<Traits>;

Point toPoint(const Eigen::Vector3d& p)
{
  return Point(p.x(), p.y(), p.z());
}
} // namespace

struct MeshIndex::Impl
{
  std::vector<Triangle> triangles;
  std::vector<int> faceOf; // source face index of each stored triangle
  Tree tree;
};

MeshIndex::MeshIndex(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces)
  : Internals(new Impl)
{
  auto& in = *this->Internals;
  in.triangles.reserve(static_cast<std::size_t>(faces.rows()));
  for (int f = 0; f < static_cast<int>(faces.rows()); ++f)
  {
    const Eigen::Vector3d a = vertices.row(faces(f, 0)).transpose();
    const Eigen::Vector3d b = vertices.row(faces(f, 1)).transpose();
    const Eigen::Vector3d c = vertices.row(faces(f, 2)).transpose();
    if ((b - a).cross(c - a).squaredNorm() <= 0.0)
    {
      continue; // degenerate: CGAL's ray traversal must not see it
    }
    in.triangles.emplace_back(toPoint(a), toPoint(b), toPoint(c));
    in.faceOf.push_back(f);
  }
  if (!in.triangles.empty())
  {
    in.tree.insert(in.triangles.cbegin(), in.triangles.cend());
    in.tree.build();
    in.tree.accelerate_distance_queries();
    // CGAL builds its search structures at the first query: do it now, so that
    // later queries from several threads only read.
    in.tree.squared_distance(in.triangles.front().vertex(0));
  }
}

MeshIndex::~MeshIndex() = default;
MeshIndex::MeshIndex(MeshIndex&&) noexcept = default;
MeshIndex& MeshIndex::operator=(MeshIndex&&) noexcept = default;

bool MeshIndex::valid() const
{
  return !this->Internals->triangles.empty();
}

double MeshIndex::squaredDistance(const Eigen::Vector3d& p) const
{
  if (!this->valid())
  {
    return std::numeric_limits<double>::infinity();
  }
  return this->Internals->tree.squared_distance(toPoint(p));
}

bool MeshIndex::closestPoint(const Eigen::Vector3d& p, Eigen::Vector3d& closest) const
{
  if (!this->valid())
  {
    return false;
  }
  const Point c = this->Internals->tree.closest_point(toPoint(p));
  closest = Eigen::Vector3d(c.x(), c.y(), c.z());
  return true;
}

bool MeshIndex::nearestHitAlongLine(const Eigen::Vector3d& origin,
  const Eigen::Vector3d& direction,
  int skipFace,
  double minDistance,
  double& distance) const
{
  if (!this->valid())
  {
    return false;
  }
  const auto& in = *this->Internals;
  // The line's vector as long as the mesh is wide: the tree's tests take a
  // second point on the line, origin + vector, which a unit vector far from
  // the origin (a model in large units) would not move off the first.
  const auto box = in.tree.bbox();
  const double reach = std::max({ box.xmax() - box.xmin(), box.ymax() - box.ymin(),
    box.zmax() - box.zmin(), std::abs(origin.x()), std::abs(origin.y()), std::abs(origin.z()) });
  const Eigen::Vector3d along = direction * (reach > 0.0 ? reach / std::max(direction.norm(), 1e-300) : 1.0);
  const Kernel::Line_3 line(toPoint(origin), Kernel::Vector_3(along.x(), along.y(), along.z()));
  std::vector<TriangleIterator> candidates;
  in.tree.all_intersected_primitives(line, std::back_inserter(candidates));
  const auto begin = in.triangles.cbegin();
  double best = std::numeric_limits<double>::infinity();
  for (const TriangleIterator& t : candidates)
  {
    if (in.faceOf[static_cast<std::size_t>(t - begin)] == skipFace)
    {
      continue;
    }
    // Moller-Trumbore: the line parameter of the hit (any sign).
    const Eigen::Vector3d a(t->vertex(0).x(), t->vertex(0).y(), t->vertex(0).z());
    const Eigen::Vector3d e1 =
      Eigen::Vector3d(t->vertex(1).x(), t->vertex(1).y(), t->vertex(1).z()) - a;
    const Eigen::Vector3d e2 =
      Eigen::Vector3d(t->vertex(2).x(), t->vertex(2).y(), t->vertex(2).z()) - a;
    const Eigen::Vector3d p = direction.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-300)
    {
      continue; // the line lies in the triangle's plane
    }
    const Eigen::Vector3d q = (origin - a).cross(e1);
    const double at = std::abs(e2.dot(q) / det);
    if (at >= minDistance && at < best)
    {
      best = at;
    }
  }
  if (!std::isfinite(best))
  {
    return false;
  }
  distance = best;
  return true;
}

bool MeshIndex::contains(const Eigen::Vector3d& p) const
{
  if (!this->valid())
  {
    return false;
  }
  const auto& in = *this->Internals;
  const auto box = in.tree.bbox();
  const Point origin = toPoint(p);
  if (p.x() < box.xmin() || p.x() > box.xmax() || p.y() < box.ymin() || p.y() > box.ymax() ||
    p.z() < box.zmin() || p.z() > box.zmax())
  {
    return false;
  }
  // Skew directions, so that rays along a box's faces or edges are rare.
  static const Kernel::Vector_3 directions[3] = { Kernel::Vector_3(0.5773, 0.5917, 0.5627),
    Kernel::Vector_3(-0.6421, 0.3123, 0.7001), Kernel::Vector_3(0.2213, -0.8179, 0.5311) };
  int odd = 0;
  for (const Kernel::Vector_3& d : directions)
  {
    const Kernel::Ray_3 ray(origin, d);
    odd += static_cast<int>(in.tree.number_of_intersected_primitives(ray) % 2);
  }
  return odd >= 2;
}

} // namespace mesh2fab
