#include "Primitives.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

namespace mesh2fab
{

TriangleMesh makeBox(const Eigen::Vector3d& size)
{
  TriangleMesh mesh;
  mesh.vertices.resize(8, 3);
  const Eigen::Vector3d h = 0.5 * size;
  for (int v = 0; v < 8; ++v)
  {
    mesh.vertices.row(v) << ((v & 1) ? h.x() : -h.x()), ((v & 2) ? h.y() : -h.y()),
      ((v & 4) ? h.z() : -h.z());
  }
  // Two triangles per side, counter-clockwise from outside.
  mesh.faces.resize(12, 3);
  mesh.faces << 0, 2, 3, 0, 3, 1, // -z
    4, 5, 7, 4, 7, 6,             // +z
    0, 1, 5, 0, 5, 4,             // -y
    2, 6, 7, 2, 7, 3,             // +y
    0, 4, 6, 0, 6, 2,             // -x
    1, 3, 7, 1, 7, 5;             // +x
  return mesh;
}

namespace
{
// A ring of `segments` vertices at height z.
void addRing(std::vector<Eigen::Vector3d>& vertices, double radius, double z, int segments)
{
  for (int s = 0; s < segments; ++s)
  {
    const double a = 2.0 * M_PI * s / segments;
    vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), z);
  }
}

// Quads between ring r0 and ring r1 (vertex offsets), outward when `outward`.
void addWall(std::vector<Eigen::Vector3i>& faces, int r0, int r1, int segments, bool outward)
{
  for (int s = 0; s < segments; ++s)
  {
    const int t = (s + 1) % segments;
    if (outward)
    {
      faces.emplace_back(r0 + s, r0 + t, r1 + t);
      faces.emplace_back(r0 + s, r1 + t, r1 + s);
    }
    else
    {
      faces.emplace_back(r0 + s, r1 + t, r0 + t);
      faces.emplace_back(r0 + s, r1 + s, r1 + t);
    }
  }
}

TriangleMesh toMesh(const std::vector<Eigen::Vector3d>& vertices,
  const std::vector<Eigen::Vector3i>& faces)
{
  TriangleMesh mesh;
  mesh.vertices.resize(static_cast<Eigen::Index>(vertices.size()), 3);
  for (std::size_t i = 0; i < vertices.size(); ++i)
  {
    mesh.vertices.row(static_cast<Eigen::Index>(i)) = vertices[i].transpose();
  }
  mesh.faces.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t i = 0; i < faces.size(); ++i)
  {
    mesh.faces.row(static_cast<Eigen::Index>(i)) = faces[i].transpose();
  }
  return mesh;
}
} // namespace

TriangleMesh makeCylinder(double radius, double length, int segments)
{
  std::vector<Eigen::Vector3d> v;
  std::vector<Eigen::Vector3i> f;
  addRing(v, radius, 0.0, segments);
  addRing(v, radius, length, segments);
  const int bottom = static_cast<int>(v.size());
  v.emplace_back(0.0, 0.0, 0.0);
  const int top = static_cast<int>(v.size());
  v.emplace_back(0.0, 0.0, length);
  addWall(f, 0, segments, segments, true);
  for (int s = 0; s < segments; ++s)
  {
    const int t = (s + 1) % segments;
    f.emplace_back(bottom, t, s);
    f.emplace_back(top, segments + s, segments + t);
  }
  return toMesh(v, f);
}

TriangleMesh makeTube(double outerRadius, double innerRadius, double length, int segments)
{
  std::vector<Eigen::Vector3d> v;
  std::vector<Eigen::Vector3i> f;
  addRing(v, outerRadius, 0.0, segments);      // 0
  addRing(v, outerRadius, length, segments);   // segments
  addRing(v, innerRadius, 0.0, segments);      // 2 segments
  addRing(v, innerRadius, length, segments);   // 3 segments
  addWall(f, 0, segments, segments, true);
  addWall(f, 2 * segments, 3 * segments, segments, false);
  // End caps: the bottom faces -z, the top +z.
  addWall(f, 2 * segments, 0, segments, true);
  addWall(f, segments, 3 * segments, segments, true);
  return toMesh(v, f);
}

TriangleMesh transformed(const TriangleMesh& mesh, const Eigen::Affine3d& transform)
{
  TriangleMesh out = mesh;
  for (Eigen::Index i = 0; i < out.vertices.rows(); ++i)
  {
    out.vertices.row(i) = (transform * Eigen::Vector3d(mesh.vertices.row(i).transpose())).transpose();
  }
  if (transform.linear().determinant() < 0.0)
  {
    out.faces.col(1).swap(out.faces.col(2));
  }
  return out;
}

TriangleMesh subdivided(const TriangleMesh& mesh, int levels)
{
  TriangleMesh current = mesh;
  for (int level = 0; level < levels; ++level)
  {
    std::vector<Eigen::Vector3d> v;
    v.reserve(static_cast<std::size_t>(current.vertices.rows() + 3 * current.faces.rows() / 2));
    for (Eigen::Index i = 0; i < current.vertices.rows(); ++i)
    {
      v.push_back(current.vertices.row(i).transpose());
    }
    std::map<std::pair<int, int>, int> midpoints;
    auto midpoint = [&](int a, int b) {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = midpoints.find(key);
      if (it == midpoints.end())
      {
        it = midpoints.emplace(key, static_cast<int>(v.size())).first;
        v.push_back(0.5 * (v[static_cast<std::size_t>(a)] + v[static_cast<std::size_t>(b)]));
      }
      return it->second;
    };
    std::vector<Eigen::Vector3i> f;
    f.reserve(static_cast<std::size_t>(4 * current.faces.rows()));
    for (Eigen::Index t = 0; t < current.faces.rows(); ++t)
    {
      const int a = current.faces(t, 0);
      const int b = current.faces(t, 1);
      const int c = current.faces(t, 2);
      const int ab = midpoint(a, b);
      const int bc = midpoint(b, c);
      const int ca = midpoint(c, a);
      f.emplace_back(a, ab, ca);
      f.emplace_back(ab, b, bc);
      f.emplace_back(ca, bc, c);
      f.emplace_back(ab, bc, ca);
    }
    current = toMesh(v, f);
  }
  return current;
}

TriangleMesh merged(const TriangleMesh& a, const TriangleMesh& b)
{
  TriangleMesh out;
  out.vertices.resize(a.vertices.rows() + b.vertices.rows(), 3);
  out.vertices << a.vertices, b.vertices;
  out.faces.resize(a.faces.rows() + b.faces.rows(), 3);
  out.faces << a.faces, (b.faces.array() + static_cast<int>(a.vertices.rows())).matrix();
  return out;
}

} // namespace mesh2fab
