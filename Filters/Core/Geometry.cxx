#include "Geometry.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <unordered_set>

namespace mesh2fab
{

AlignedBox boundingBox(const Eigen::MatrixX3d& vertices)
{
  AlignedBox box;
  for (Eigen::Index i = 0; i < vertices.rows(); ++i)
  {
    box.extend(vertices.row(i).transpose());
  }
  return box;
}

AlignedBox triangleBox(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces, int face)
{
  AlignedBox box;
  for (int k = 0; k < 3; ++k)
  {
    box.extend(vertices.row(faces(face, k)).transpose());
  }
  return box;
}

namespace
{
Eigen::Vector3d triangleCross(const Eigen::MatrixX3d& vertices,
  const Eigen::MatrixX3i& faces,
  int face)
{
  const Eigen::Vector3d a = vertices.row(faces(face, 0)).transpose();
  const Eigen::Vector3d b = vertices.row(faces(face, 1)).transpose();
  const Eigen::Vector3d c = vertices.row(faces(face, 2)).transpose();
  return (b - a).cross(c - a);
}
} // namespace

double triangleArea(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces, int face)
{
  return 0.5 * triangleCross(vertices, faces, face).norm();
}

double surfaceArea(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces)
{
  double area = 0.0;
  for (int f = 0; f < static_cast<int>(faces.rows()); ++f)
  {
    area += triangleArea(vertices, faces, f);
  }
  return area;
}

Eigen::Vector3d triangleNormal(const Eigen::MatrixX3d& vertices,
  const Eigen::MatrixX3i& faces,
  int face)
{
  const Eigen::Vector3d n = triangleCross(vertices, faces, face);
  const double length = n.norm();
  return length > 0.0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
}

std::vector<SurfaceSample> sampleSurface(const Eigen::MatrixX3d& vertices,
  const Eigen::MatrixX3i& faces,
  std::size_t count,
  std::mt19937_64& generator,
  const std::vector<int>& faceSubset)
{
  std::vector<int> candidates = faceSubset;
  if (candidates.empty())
  {
    candidates.resize(static_cast<std::size_t>(faces.rows()));
    std::iota(candidates.begin(), candidates.end(), 0);
  }
  std::vector<double> cumulative;
  cumulative.reserve(candidates.size());
  double total = 0.0;
  for (int f : candidates)
  {
    total += triangleArea(vertices, faces, f);
    cumulative.push_back(total);
  }
  std::vector<SurfaceSample> samples;
  if (total <= 0.0 || count == 0)
  {
    return samples;
  }
  samples.reserve(count);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (std::size_t s = 0; s < count; ++s)
  {
    const double pick = uniform(generator) * total;
    auto it = std::upper_bound(cumulative.begin(), cumulative.end(), pick);
    if (it == cumulative.end())
    {
      --it;
    }
    const int face = candidates[static_cast<std::size_t>(it - cumulative.begin())];
    double u = uniform(generator);
    double v = uniform(generator);
    if (u + v > 1.0)
    {
      u = 1.0 - u;
      v = 1.0 - v;
    }
    const Eigen::Vector3d a = vertices.row(faces(face, 0)).transpose();
    const Eigen::Vector3d b = vertices.row(faces(face, 1)).transpose();
    const Eigen::Vector3d c = vertices.row(faces(face, 2)).transpose();
    samples.push_back({ a + u * (b - a) + v * (c - a), face });
  }
  return samples;
}

std::vector<SurfaceSample> sampleSurfaceBySpacing(const Eigen::MatrixX3d& vertices,
  const Eigen::MatrixX3i& faces,
  double spacing,
  std::size_t maxCount,
  std::mt19937_64& generator,
  const std::vector<int>& faceSubset)
{
  double area = 0.0;
  if (faceSubset.empty())
  {
    area = surfaceArea(vertices, faces);
  }
  else
  {
    for (int f : faceSubset)
    {
      area += triangleArea(vertices, faces, f);
    }
  }
  if (!(spacing > 0.0) || !(area > 0.0))
  {
    return {};
  }
  const double wanted = std::ceil(area / (spacing * spacing));
  const std::size_t count =
    static_cast<std::size_t>(std::min(static_cast<double>(maxCount), std::max(1.0, wanted)));
  return sampleSurface(vertices, faces, count, generator, faceSubset);
}

namespace
{
using TriangleKey = std::array<std::array<double, 3>, 3>;
struct TriangleKeyHash
{
  std::size_t operator()(const TriangleKey& key) const
  {
    std::size_t h = 1469598103934665603ull;
    for (const auto& corner : key)
    {
      for (double c : corner)
      {
        h = (h ^ std::hash<double>()(c)) * 1099511628211ull;
      }
    }
    return h;
  }
};
} // namespace

Eigen::MatrixX3i uniqueFaces(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces)
{
  std::unordered_set<TriangleKey, TriangleKeyHash> seen;
  seen.reserve(static_cast<std::size_t>(faces.rows()));
  std::vector<int> keep;
  keep.reserve(static_cast<std::size_t>(faces.rows()));
  for (int f = 0; f < static_cast<int>(faces.rows()); ++f)
  {
    if (faces(f, 0) == faces(f, 1) || faces(f, 1) == faces(f, 2) || faces(f, 0) == faces(f, 2))
    {
      continue;
    }
    TriangleKey key;
    for (int k = 0; k < 3; ++k)
    {
      const auto v = faces(f, k);
      key[static_cast<std::size_t>(k)] = { { vertices(v, 0), vertices(v, 1), vertices(v, 2) } };
    }
    std::sort(key.begin(), key.end());
    if (seen.insert(key).second)
    {
      keep.push_back(f);
    }
  }
  if (keep.size() == static_cast<std::size_t>(faces.rows()))
  {
    return faces;
  }
  Eigen::MatrixX3i out(static_cast<Eigen::Index>(keep.size()), 3);
  for (std::size_t i = 0; i < keep.size(); ++i)
  {
    out.row(static_cast<Eigen::Index>(i)) = faces.row(keep[i]);
  }
  return out;
}

Eigen::Vector3d principalDirection(const std::vector<Eigen::Vector3d>& points)
{
  if (points.size() < 2)
  {
    return Eigen::Vector3d::Zero();
  }
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points)
  {
    mean += p;
  }
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const auto& p : points)
  {
    const Eigen::Vector3d d = p - mean;
    covariance += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  return solver.eigenvectors().col(2).normalized(); // eigenvalues ascend
}

double lineAngleDegrees(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const double na = a.norm();
  const double nb = b.norm();
  if (!(na > 0.0) || !(nb > 0.0))
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const double c = std::min(1.0, std::abs(a.dot(b)) / (na * nb));
  return std::acos(c) * 180.0 / M_PI;
}

} // namespace mesh2fab
