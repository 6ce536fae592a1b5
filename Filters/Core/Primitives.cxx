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
  addRing(v, outerRadius, 0.0, segments);    // 0
  addRing(v, outerRadius, length, segments); // segments
  addRing(v, innerRadius, 0.0, segments);    // 2 segments
  addRing(v, innerRadius, length, segments); // 3 segments
  addWall(f, 0, segments, segments, true);
  addWall(f, 2 * segments, 3 * segments, segments, false);
  // End caps: the bottom faces -z, the top +z.
  addWall(f, 2 * segments, 0, segments, true);
  addWall(f, segments, 3 * segments, segments, true);
  return toMesh(v, f);
}

std::vector<Eigen::Vector3d> filletPolyline(const std::vector<Eigen::Vector3d>& points,
  double bendRadius,
  int arcSegments,
  bool closed)
{
  const std::size_t n = points.size();
  if (n < 3 || bendRadius <= 0.0)
  {
    return points;
  }
  std::vector<Eigen::Vector3d> out;
  auto corner = [&](const Eigen::Vector3d& prev,
                  const Eigen::Vector3d& p,
                  const Eigen::Vector3d& next,
                  bool halfPrev,
                  bool halfNext)
  {
    const Eigen::Vector3d a = (prev - p);
    const Eigen::Vector3d b = (next - p);
    const double la = a.norm();
    const double lb = b.norm();
    const Eigen::Vector3d ua = a / la;
    const Eigen::Vector3d ub = b / lb;
    const double cosTurn = std::max(-1.0, std::min(1.0, ua.dot(ub)));
    const double opening = std::acos(cosTurn); // angle between the two legs
    if (opening > M_PI - 1e-6 || opening < 1e-6)
    {
      out.push_back(p); // straight (or folded back): no arc
      return;
    }
    // Tangent length for radius r: r / tan(opening / 2), limited by the legs.
    const double maxTangent = std::min(halfPrev ? 0.5 * la : la, halfNext ? 0.5 * lb : lb);
    double radius = bendRadius;
    double tangent = radius / std::tan(0.5 * opening);
    if (tangent > maxTangent)
    {
      tangent = maxTangent;
      radius = tangent * std::tan(0.5 * opening);
    }
    const Eigen::Vector3d start = p + tangent * ua;
    const Eigen::Vector3d end = p + tangent * ub;
    const Eigen::Vector3d bisector = (ua + ub).normalized();
    const Eigen::Vector3d center = p + bisector * (radius / std::sin(0.5 * opening));
    const Eigen::Vector3d u = (start - center).normalized();
    Eigen::Vector3d w = (end - center);
    w = (w - w.dot(u) * u).normalized();
    const double sweep = M_PI - opening;
    for (int k = 0; k <= arcSegments; ++k)
    {
      const double t = sweep * k / arcSegments;
      out.push_back(center + radius * (std::cos(t) * u + std::sin(t) * w));
    }
  };
  if (!closed)
  {
    out.push_back(points.front());
    for (std::size_t i = 1; i + 1 < n; ++i)
    {
      corner(points[i - 1], points[i], points[i + 1], i > 1, i + 2 < n);
    }
    out.push_back(points.back());
    return out;
  }
  out.push_back(0.5 * (points[0] + points[1]));
  for (std::size_t i = 1; i <= n; ++i)
  {
    corner(points[i - 1], points[i % n], points[(i + 1) % n], true, true);
  }
  return out;
}

TriangleMesh sweptTube(const std::vector<Eigen::Vector3d>& line,
  double outerRadius,
  double innerRadius,
  int segments,
  bool closed)
{
  // Drop repeated points: they have no tangent.
  // "Repeated" relative to the line's size: a model may be in any unit.
  double size = 0.0;
  for (const auto& p : line)
  {
    size = std::max(size, (p - line.front()).cwiseAbs().maxCoeff());
  }
  const double repeated = 1e-12 * size;
  std::vector<Eigen::Vector3d> c;
  for (const auto& p : line)
  {
    if (c.empty() || (p - c.back()).norm() > repeated)
    {
      c.push_back(p);
    }
  }
  if (closed && c.size() > 1 && (c.front() - c.back()).norm() <= repeated)
  {
    c.pop_back();
  }
  const std::size_t n = c.size();
  if (n < 2)
  {
    return TriangleMesh();
  }
  // Tangents: averaged directions of the adjacent segments.
  std::vector<Eigen::Vector3d> tangent(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    Eigen::Vector3d t = Eigen::Vector3d::Zero();
    if (i + 1 < n || closed)
    {
      t += (c[(i + 1) % n] - c[i]).normalized();
    }
    if (i > 0 || closed)
    {
      t += (c[i] - c[(i + n - 1) % n]).normalized();
    }
    tangent[i] = t.normalized();
  }
  // Parallel transport of a normal.
  std::vector<Eigen::Vector3d> normal(n);
  Eigen::Vector3d seed = tangent[0].unitOrthogonal();
  normal[0] = seed;
  for (std::size_t i = 1; i < n; ++i)
  {
    const Eigen::Quaterniond turn = Eigen::Quaterniond::FromTwoVectors(tangent[i - 1], tangent[i]);
    normal[i] = (turn * normal[i - 1]);
    normal[i] = (normal[i] - normal[i].dot(tangent[i]) * tangent[i]).normalized();
  }
  double twist = 0.0;
  if (closed)
  {
    // Spread the holonomy of the loop over its rings so that the last ring meets the first.
    const Eigen::Quaterniond turn = Eigen::Quaterniond::FromTwoVectors(tangent[n - 1], tangent[0]);
    Eigen::Vector3d back = turn * normal[n - 1];
    back = (back - back.dot(tangent[0]) * tangent[0]).normalized();
    twist = std::atan2(normal[0].cross(back).dot(tangent[0]), normal[0].dot(back));
  }
  std::vector<Eigen::Vector3d> v;
  std::vector<Eigen::Vector3i> f;
  auto ring = [&](double radius, std::size_t i)
  {
    const double correction = closed ? -twist * static_cast<double>(i) / n : 0.0;
    const Eigen::Vector3d nn = Eigen::AngleAxisd(correction, tangent[i]) * normal[i];
    const Eigen::Vector3d bb = tangent[i].cross(nn);
    for (int s = 0; s < segments; ++s)
    {
      const double a = 2.0 * M_PI * s / segments;
      v.push_back(c[i] + radius * (std::cos(a) * nn + std::sin(a) * bb));
    }
  };
  const bool hollow = innerRadius > 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    ring(outerRadius, i);
  }
  const int innerStart = static_cast<int>(v.size());
  if (hollow)
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      ring(innerRadius, i);
    }
  }
  const int rings = static_cast<int>(n);
  const int spans = closed ? rings : rings - 1;
  for (int i = 0; i < spans; ++i)
  {
    const int j = (i + 1) % rings;
    addWall(f, i * segments, j * segments, segments, true);
    if (hollow)
    {
      addWall(f, innerStart + i * segments, innerStart + j * segments, segments, false);
    }
  }
  if (!closed)
  {
    const int last = (rings - 1) * segments;
    if (hollow)
    {
      addWall(f, innerStart, 0, segments, true);
      addWall(f, last, innerStart + last, segments, true);
    }
    else
    {
      const int startCenter = static_cast<int>(v.size());
      v.push_back(c.front());
      const int endCenter = static_cast<int>(v.size());
      v.push_back(c.back());
      for (int s = 0; s < segments; ++s)
      {
        const int t = (s + 1) % segments;
        f.emplace_back(startCenter, t, s);
        f.emplace_back(endCenter, last + s, last + t);
      }
    }
  }
  return toMesh(v, f);
}

TriangleMesh transformed(const TriangleMesh& mesh, const Eigen::Affine3d& transform)
{
  TriangleMesh out = mesh;
  for (Eigen::Index i = 0; i < out.vertices.rows(); ++i)
  {
    out.vertices.row(i) =
      (transform * Eigen::Vector3d(mesh.vertices.row(i).transpose())).transpose();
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
    auto midpoint = [&](int a, int b)
    {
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
