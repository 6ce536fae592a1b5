#include "Geometry.h"

#include "DisjointSets.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <limits>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <unordered_set>

namespace mesh2fab
{

bool bisectLongTriangles(Eigen::MatrixX3d& vertices,
  Eigen::MatrixX3i& faces,
  double maxEdge,
  Eigen::Index maxFaces,
  std::vector<int>* parent)
{
  if (!(maxEdge > 0.0) || !std::isfinite(maxEdge))
  {
    return false;
  }
  std::vector<Eigen::Vector3d> points(static_cast<std::size_t>(vertices.rows()));
  for (Eigen::Index v = 0; v < vertices.rows(); ++v)
  {
    points[static_cast<std::size_t>(v)] = vertices.row(v).transpose();
  }
  std::map<std::pair<int, int>, int> midpoints;
  std::vector<std::array<int, 4>> pending, done; // three corners and the original face
  for (Eigen::Index f = faces.rows() - 1; f >= 0; --f)
  {
    pending.push_back({ { faces(f, 0), faces(f, 1), faces(f, 2), static_cast<int>(f) } });
  }
  const double limit = maxEdge * maxEdge;
  while (!pending.empty())
  {
    const std::array<int, 4> t = pending.back();
    pending.pop_back();
    int longest = 0;
    double length = -1.0;
    for (int e = 0; e < 3; ++e)
    {
      const double l = (points[static_cast<std::size_t>(t[static_cast<std::size_t>((e + 1) % 3)])] -
        points[static_cast<std::size_t>(t[static_cast<std::size_t>(e)])])
                         .squaredNorm();
      if (l > length)
      {
        length = l;
        longest = e;
      }
    }
    if (!(length > limit))
    {
      done.push_back(t);
      continue;
    }
    if (static_cast<Eigen::Index>(done.size() + pending.size()) + 2 > maxFaces)
    {
      return false;
    }
    const int a = t[static_cast<std::size_t>(longest)], b = t[static_cast<std::size_t>((longest + 1) % 3)],
              c = t[static_cast<std::size_t>((longest + 2) % 3)];
    const auto key = std::make_pair(std::min(a, b), std::max(a, b));
    auto it = midpoints.find(key);
    if (it == midpoints.end())
    {
      points.push_back(0.5 * (points[static_cast<std::size_t>(a)] + points[static_cast<std::size_t>(b)]));
      it = midpoints.emplace(key, static_cast<int>(points.size()) - 1).first;
    }
    const int m = it->second;
    pending.push_back({ { m, b, c, t[3] } });
    pending.push_back({ { a, m, c, t[3] } });
  }
  if (static_cast<Eigen::Index>(done.size()) == faces.rows())
  {
    if (parent)
    {
      parent->resize(done.size());
      std::iota(parent->begin(), parent->end(), 0);
    }
    return false;
  }
  vertices.resize(static_cast<Eigen::Index>(points.size()), 3);
  for (std::size_t v = 0; v < points.size(); ++v)
  {
    vertices.row(static_cast<Eigen::Index>(v)) = points[v].transpose();
  }
  faces.resize(static_cast<Eigen::Index>(done.size()), 3);
  if (parent)
  {
    parent->resize(done.size());
  }
  for (std::size_t f = 0; f < done.size(); ++f)
  {
    faces.row(static_cast<Eigen::Index>(f)) << done[f][0], done[f][1], done[f][2];
    if (parent)
    {
      (*parent)[f] = done[f][3];
    }
  }
  return true;
}

AlignedBox boundingBox(const Eigen::MatrixX3d& vertices)
{
  AlignedBox box;
  for (Eigen::Index i = 0; i < vertices.rows(); ++i)
  {
    box.extend(vertices.row(i).transpose());
  }
  return box;
}

std::vector<std::array<int, 2>> meetingBoxPairs(const std::vector<AlignedBox>& boxes, double margin)
{
  std::vector<std::array<int, 2>> pairs;
  const int n = static_cast<int>(boxes.size());
  AlignedBox all;
  std::vector<int> order;
  order.reserve(boxes.size());
  for (int i = 0; i < n; ++i)
  {
    if (!boxes[static_cast<std::size_t>(i)].empty())
    {
      all.extend(boxes[static_cast<std::size_t>(i)].min);
      all.extend(boxes[static_cast<std::size_t>(i)].max);
      order.push_back(i);
    }
  }
  if (order.size() < 2)
  {
    return pairs;
  }
  int axis = 0;
  (all.max - all.min).maxCoeff(&axis);
  auto low = [&](int i) { return boxes[static_cast<std::size_t>(i)].min[axis]; };
  std::sort(order.begin(), order.end(), [&](int a, int b) { return low(a) < low(b) || (low(a) == low(b) && a < b); });
  for (std::size_t k = 0; k < order.size(); ++k)
  {
    const AlignedBox grown = boxes[static_cast<std::size_t>(order[k])].inflated(margin);
    for (std::size_t l = k + 1; l < order.size() && low(order[l]) <= grown.max[axis]; ++l)
    {
      if (grown.intersects(boxes[static_cast<std::size_t>(order[l])]))
      {
        pairs.push_back({ { std::min(order[k], order[l]), std::max(order[k], order[l]) } });
      }
    }
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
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

void visitSurfaceSamples(const Eigen::MatrixX3d& vertices,
  const Eigen::MatrixX3i& faces,
  std::size_t count,
  std::mt19937_64& generator,
  const std::function<bool(const SurfaceSample&)>& visit,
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
  if (total <= 0.0 || count == 0)
  {
    return;
  }
  // The face of a pick is the first whose cumulative area exceeds it. A guide
  // table (as many buckets as faces) narrows the search to the faces whose
  // cumulative areas span the pick's bucket; the answer is checked against
  // its neighbours and searched for over all faces where the bucket was
  // misjudged by rounding, so the faces picked are those of a plain binary
  // search over all, sample for sample.
  const std::size_t buckets = cumulative.size();
  std::vector<std::size_t> guide(buckets + 1);
  for (std::size_t b = 0; b <= buckets; ++b)
  {
    const double at = total * static_cast<double>(b) / static_cast<double>(buckets);
    guide[b] = static_cast<std::size_t>(
      std::upper_bound(cumulative.begin(), cumulative.end(), at) - cumulative.begin());
  }
  auto faceOf = [&](double pick)
  {
    const double scaled = pick / total * static_cast<double>(buckets);
    const std::size_t b = scaled >= 0.0 ? std::min(buckets - 1, static_cast<std::size_t>(scaled)) : 0;
    const auto from = cumulative.begin() + static_cast<std::ptrdiff_t>(guide[b]);
    const auto to = cumulative.begin() + static_cast<std::ptrdiff_t>(std::min(buckets, guide[b + 1] + 1));
    auto it = std::upper_bound(from, to, pick);
    if ((it != cumulative.begin() && *(it - 1) > pick) || (it == to && to != cumulative.end()))
    {
      it = std::upper_bound(cumulative.begin(), cumulative.end(), pick);
    }
    return it == cumulative.end() ? buckets - 1 : static_cast<std::size_t>(it - cumulative.begin());
  };
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (std::size_t s = 0; s < count; ++s)
  {
    const int face = candidates[faceOf(uniform(generator) * total)];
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
    if (!visit({ a + u * (b - a) + v * (c - a), face }))
    {
      return;
    }
  }
}

std::vector<SurfaceSample> sampleSurface(const Eigen::MatrixX3d& vertices,
  const Eigen::MatrixX3i& faces,
  std::size_t count,
  std::mt19937_64& generator,
  const std::vector<int>& faceSubset)
{
  std::vector<SurfaceSample> samples;
  samples.reserve(count);
  visitSurfaceSamples(
    vertices, faces, count, generator, [&samples](const SurfaceSample& s)
    {
      samples.push_back(s);
      return true;
    }, faceSubset);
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
    {
      const Eigen::Vector3d a = vertices.row(faces(f, 0)).transpose();
      const Eigen::Vector3d b = vertices.row(faces(f, 1)).transpose();
      const Eigen::Vector3d c = vertices.row(faces(f, 2)).transpose();
      const double longest = std::max({ (b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm() });
      if (!((b - a).cross(c - a).norm() > 1e-12 * longest))
      {
        continue; // no area
      }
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

Eigen::MatrixX3d referencedVertices(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces)
{
  std::vector<char> used(static_cast<std::size_t>(vertices.rows()), 0);
  for (Eigen::Index f = 0; f < faces.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      used[static_cast<std::size_t>(faces(f, c))] = 1;
    }
  }
  Eigen::MatrixX3d points(std::count(used.begin(), used.end(), 1), 3);
  for (Eigen::Index v = 0, k = 0; v < vertices.rows(); ++v)
  {
    if (used[static_cast<std::size_t>(v)])
    {
      points.row(k++) = vertices.row(v);
    }
  }
  return points;
}

Eigen::MatrixX3i withoutStrayPieces(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces)
{
  const Eigen::Index nf = faces.rows();
  if (nf < 2)
  {
    return faces;
  }
  std::map<std::array<double, 3>, int> welded;
  std::vector<int> id(static_cast<std::size_t>(vertices.rows()));
  for (Eigen::Index v = 0; v < vertices.rows(); ++v)
  {
    const std::array<double, 3> key{ { vertices(v, 0), vertices(v, 1), vertices(v, 2) } };
    id[static_cast<std::size_t>(v)] = welded.emplace(key, static_cast<int>(welded.size())).first->second;
  }
  DisjointSets sets(welded.size());
  for (Eigen::Index f = 0; f < nf; ++f)
  {
    sets.unite(id[static_cast<std::size_t>(faces(f, 0))], id[static_cast<std::size_t>(faces(f, 1))]);
    sets.unite(id[static_cast<std::size_t>(faces(f, 0))], id[static_cast<std::size_t>(faces(f, 2))]);
  }
  std::map<int, double> area;
  std::map<int, AlignedBox> box;
  double total = 0.0;
  std::vector<int> pieceOf(static_cast<std::size_t>(nf));
  for (Eigen::Index f = 0; f < nf; ++f)
  {
    const int piece = sets.find(id[static_cast<std::size_t>(faces(f, 0))]);
    pieceOf[static_cast<std::size_t>(f)] = piece;
    const double a = triangleArea(vertices, faces, static_cast<int>(f));
    area[piece] += a;
    total += a;
    const AlignedBox b = triangleBox(vertices, faces, static_cast<int>(f));
    box[piece].extend(b.min);
    box[piece].extend(b.max);
  }
  if (area.size() < 2 || !(total > 0.0))
  {
    return faces;
  }
  AlignedBox main;
  for (const auto& [piece, a] : area)
  {
    if (a >= 0.01 * total)
    {
      main.extend(box[piece].min);
      main.extend(box[piece].max);
    }
  }
  if (main.empty())
  {
    return faces;
  }
  const double reach = 0.1 * (main.max - main.min).norm();
  std::map<int, char> stray;
  for (const auto& [piece, a] : area)
  {
    const AlignedBox& b = box[piece];
    const Eigen::Vector3d gap = (main.min - b.max).cwiseMax(b.min - main.max).cwiseMax(0.0);
    stray[piece] = a < 0.01 * total && gap.norm() > reach ? 1 : 0;
  }
  std::vector<Eigen::Index> keep;
  for (Eigen::Index f = 0; f < nf; ++f)
  {
    if (!stray[pieceOf[static_cast<std::size_t>(f)]])
    {
      keep.push_back(f);
    }
  }
  if (static_cast<Eigen::Index>(keep.size()) == nf)
  {
    return faces;
  }
  Eigen::MatrixX3i out(static_cast<Eigen::Index>(keep.size()), 3);
  for (std::size_t k = 0; k < keep.size(); ++k)
  {
    out.row(static_cast<Eigen::Index>(k)) = faces.row(keep[k]);
  }
  return out;
}

void offsetSurface(Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces, double offset)
{
  double volume = 0.0;
  for (Eigen::Index f = 0; f < faces.rows(); ++f)
  {
    volume += vertices.row(faces(f, 0)).dot(
      vertices.row(faces(f, 1)).cross(vertices.row(faces(f, 2))));
  }
  const double sign = volume < 0.0 ? -1.0 : 1.0;
  std::map<std::array<double, 3>, Eigen::Vector3d> normals;
  auto key = [&](Eigen::Index v)
  { return std::array<double, 3>{ vertices(v, 0), vertices(v, 1), vertices(v, 2) }; };
  for (Eigen::Index f = 0; f < faces.rows(); ++f)
  {
    const Eigen::Vector3d a = vertices.row(faces(f, 0)), b = vertices.row(faces(f, 1)),
                          c = vertices.row(faces(f, 2));
    const Eigen::Vector3d n = (b - a).cross(c - a); // twice the area, outward
    for (int j = 0; j < 3; ++j)
    {
      auto [it, fresh] = normals.emplace(key(faces(f, j)), Eigen::Vector3d::Zero());
      it->second += n;
    }
  }
  Eigen::MatrixX3d moved = vertices;
  for (Eigen::Index v = 0; v < vertices.rows(); ++v)
  {
    const auto it = normals.find(key(v));
    if (it != normals.end() && it->second.squaredNorm() > 0.0)
    {
      moved.row(v) += (sign * offset * it->second.normalized()).transpose();
    }
  }
  vertices = std::move(moved);
}

double levelOnFloor(Eigen::MatrixX3d& vertices, const Eigen::Vector3d& axis, const Eigen::Vector3d& up,
  double floorHeight)
{
  if (vertices.rows() == 0)
  {
    return 0.0;
  }
  const Eigen::VectorXd h = vertices * up;
  const double below = floorHeight - h.minCoeff();
  if (!(below > 0.0))
  {
    return 0.0;
  }
  const double c = axis.dot(up);
  if (std::abs(c) >= 0.5)
  {
    for (Eigen::Index v = 0; v < vertices.rows(); ++v)
    {
      if (h[v] < floorHeight)
      {
        vertices.row(v) += ((floorHeight - h[v]) / c) * axis.transpose();
      }
    }
  }
  else
  {
    vertices.rowwise() += below * up.transpose();
  }
  return below;
}

double levelFoot(Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces, const Eigen::Vector3d& axis,
  const Eigen::Vector3d& up, double floorHeight, double touch)
{
  if (vertices.rows() == 0 || faces.rows() == 0)
  {
    return 0.0;
  }
  const double c = axis.dot(up);
  if (std::abs(c) < std::cos(M_PI / 4.0))
  {
    return 0.0;
  }
  const Eigen::VectorXd h = vertices * up;
  if (h.minCoeff() - floorHeight > touch)
  {
    return 0.0;
  }
  const Eigen::Vector3d a = c > 0.0 ? axis : Eigen::Vector3d(-axis); // pointing up
  const Eigen::VectorXd s = vertices * a;
  const double bottom = s.minCoeff(), length = s.maxCoeff() - bottom;
  if (!(length > 0.0))
  {
    return 0.0;
  }
  // The end: the faces square to the axis (either way round) in the lowest
  // tenth, and how far up the axis their points reach.
  double band = -1.0;
  for (Eigen::Index f = 0; f < faces.rows(); ++f)
  {
    const Eigen::Vector3d p0 = vertices.row(faces(f, 0)), p1 = vertices.row(faces(f, 1)),
                          p2 = vertices.row(faces(f, 2));
    const Eigen::Vector3d n = (p1 - p0).cross(p2 - p0);
    const double reach = std::max({ s[faces(f, 0)], s[faces(f, 1)], s[faces(f, 2)] }) - bottom;
    if (reach <= 0.1 * length && n.squaredNorm() > 0.0 && std::abs(n.normalized().dot(a)) >= 0.9)
    {
      band = std::max(band, reach);
    }
  }
  if (band < 0.0)
  {
    return 0.0;
  }
  band += 1e-9 * length;
  const double ca = a.dot(up);
  double longest = 0.0;
  for (Eigen::Index v = 0; v < vertices.rows(); ++v)
  {
    if (s[v] <= bottom + band)
    {
      const double slide = (h[v] - floorHeight) / ca; // down the axis; negative: up it
      vertices.row(v) -= slide * a.transpose();
      longest = std::max(longest, std::abs(slide));
    }
  }
  return longest;
}

double reachFloor(Eigen::MatrixX3d& vertices, const Eigen::Vector3d& axis, const Eigen::Vector3d& up,
  double floorHeight, double largestGap)
{
  if (vertices.rows() == 0)
  {
    return 0.0;
  }
  const double c = axis.dot(up);
  const double gap = (vertices * up).minCoeff() - floorHeight;
  if (std::abs(c) < 0.5 || !(gap > 0.0) || gap > largestGap)
  {
    return 0.0;
  }
  const Eigen::Vector3d a = c > 0.0 ? axis : Eigen::Vector3d(-axis); // pointing up
  const Eigen::VectorXd s = vertices * a;
  const double top = s.maxCoeff(), bottom = s.minCoeff();
  if (!(top > bottom))
  {
    return 0.0;
  }
  // Along the length, the bottom end by gap / cos, the top end not at all.
  const double reach = gap / std::abs(c);
  for (Eigen::Index v = 0; v < vertices.rows(); ++v)
  {
    vertices.row(v) -= (reach * (top - s[v]) / (top - bottom)) * a.transpose();
  }
  return gap;
}

namespace
{
// The lowest height (along `up`) of the points in each end's tenth of the
// length along `axis`, and where the ends are along it.
struct EndHeights
{
  double low[2] = { std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity() };
  double from = 0.0, to = 0.0;
};
EndHeights endHeights(const Eigen::MatrixX3d& vertices, const Eigen::Vector3d& axis, const Eigen::Vector3d& up)
{
  EndHeights e;
  const Eigen::VectorXd s = vertices * axis, h = vertices * up;
  e.from = s.minCoeff();
  e.to = s.maxCoeff();
  const double reach = 0.1 * (e.to - e.from);
  for (Eigen::Index v = 0; v < vertices.rows(); ++v)
  {
    if (s[v] <= e.from + reach)
    {
      e.low[0] = std::min(e.low[0], h[v]);
    }
    if (s[v] >= e.to - reach)
    {
      e.low[1] = std::min(e.low[1], h[v]);
    }
  }
  return e;
}
} // namespace

Eigen::Vector3d anyNormal(const Eigen::Vector3d& axis)
{
  const Eigen::Vector3d other =
    std::abs(axis.x()) < 0.9 * axis.norm() ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return axis.cross(other).normalized();
}

double settleOnFloor(Eigen::MatrixX3d& vertices,
  const Eigen::MatrixX3d& original,
  const Eigen::Vector3d& axis,
  const Eigen::Vector3d& up,
  double floorHeight,
  double tolerance,
  double largestGap)
{
  if (vertices.rows() == 0 || original.rows() == 0 || std::abs(axis.dot(up)) >= 0.5)
  {
    return 0.0;
  }
  // The axis across: its part along up taken out.
  Eigen::Vector3d along = axis - axis.dot(up) * up;
  if (!(along.norm() > 0.0))
  {
    return 0.0;
  }
  along.normalize();
  const EndHeights now = endHeights(vertices, along, up), before = endHeights(original, along, up);
  if (!(now.to > now.from))
  {
    return 0.0;
  }
  double drop[2] = { 0.0, 0.0 };
  for (int k = 0; k < 2; ++k)
  {
    const bool stood = before.low[k] <= floorHeight + tolerance;
    if (stood && now.low[k] > floorHeight + 1e-12)
    {
      drop[k] = now.low[k] - floorHeight;
    }
  }
  const double largest = std::max(drop[0], drop[1]);
  if (!(largest > tolerance * 1e-3) || largest > largestGap)
  {
    return 0.0;
  }
  const Eigen::VectorXd s = vertices * along;
  for (Eigen::Index v = 0; v < vertices.rows(); ++v)
  {
    const double t = (s[v] - now.from) / (now.to - now.from);
    vertices.row(v) -= ((1.0 - t) * drop[0] + t * drop[1]) * up.transpose();
  }
  return largest;
}

bool isClosedSurface(const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces)
{
  if (faces.rows() == 0)
  {
    return false;
  }
  std::map<std::array<double, 3>, int> weld;
  std::vector<int> id(static_cast<std::size_t>(vertices.rows()));
  for (Eigen::Index v = 0; v < vertices.rows(); ++v)
  {
    id[static_cast<std::size_t>(v)] =
      weld.emplace(std::array<double, 3>{ vertices(v, 0), vertices(v, 1), vertices(v, 2) },
            static_cast<int>(weld.size()))
        .first->second;
  }
  std::map<std::array<int, 2>, int> edges;
  for (Eigen::Index f = 0; f < faces.rows(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int a = id[static_cast<std::size_t>(faces(f, k))];
      const int b = id[static_cast<std::size_t>(faces(f, (k + 1) % 3))];
      if (a != b)
      {
        ++edges[{ { std::min(a, b), std::max(a, b) } }];
      }
    }
  }
  return std::all_of(edges.begin(), edges.end(), [](const auto& e) { return e.second == 2; });
}

} // namespace mesh2fab
