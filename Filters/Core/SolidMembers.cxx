#include "Members.h"

#include "DisjointSets.h"
#include "Geometry.h"
#include "OrientedBoxFit.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numeric>
#include <queue>

namespace mesh2fab
{
namespace
{
// The line directions of a voxel grid sampled finely enough for members a few
// degrees off the grid: integer steps with components in -2..2, one per line
// (first non-zero component positive), primitive (no common divisor).
struct Directions
{
  std::vector<std::array<int, 3>> step;
  std::vector<Eigen::Vector3d> unit;
  std::vector<double> length;

  Directions()
  {
    for (int a = -2; a <= 2; ++a)
    {
      for (int b = -2; b <= 2; ++b)
      {
        for (int c = -2; c <= 2; ++c)
        {
          const std::array<int, 3> s{ { a, b, c } };
          const int first = a != 0 ? a : (b != 0 ? b : c);
          if (first <= 0)
          {
            continue;
          }
          const int g = std::gcd(std::gcd(std::abs(a), std::abs(b)), std::abs(c));
          if (g != 1)
          {
            continue;
          }
          step.push_back(s);
          const Eigen::Vector3d v(a, b, c);
          length.push_back(v.norm());
          unit.push_back(v.normalized());
        }
      }
    }
  }

  int size() const { return static_cast<int>(step.size()); }

  int nearest(const Eigen::Vector3d& v) const
  {
    int best = 0;
    double cosine = -1.0;
    for (int d = 0; d < size(); ++d)
    {
      const double c = std::abs(unit[static_cast<std::size_t>(d)].dot(v));
      if (c > cosine)
      {
        cosine = c;
        best = d;
      }
    }
    return best;
  }
};

const Directions& directions()
{
  static const Directions table;
  return table;
}

// A component of voxels of one kind, by its moments.
struct Component
{
  int kind = 0; // 0 bar, 1 plate, 2 blob
  double count = 0.0;
  double thin = 0.0; // sum of the cells' shortest chords
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();

  Eigen::Vector3d centroid() const { return sum / count; }
  Eigen::Matrix3d covariance() const
  {
    const Eigen::Vector3d c = centroid();
    return outer / count - c * c.transpose();
  }
  void absorb(const Component& o)
  {
    count += o.count;
    thin += o.thin;
    sum += o.sum;
    outer += o.outer;
  }
};
// A tree of boxes over points (median splits along the widest side, leaves
// of at most 16 points), to find the points that may lie above a plane
// without visiting those that cannot.
class PointTree
{
public:
  explicit PointTree(const Eigen::MatrixX3d& points)
    : points_(points)
  {
    order_.resize(static_cast<std::size_t>(points.rows()));
    std::iota(order_.begin(), order_.end(), Eigen::Index(0));
    if (!order_.empty())
    {
      nodes_.emplace_back();
      fill(0, 0, order_.size());
    }
  }

  // The largest n.(p - a) over the points, each product computed as a plain
  // pass over every point computes it, or the first found above `stop`. A
  // box is passed over where its highest corner lies at least `margin` (a
  // bound on the products' rounding) below the largest found so far, so the
  // largest may be missed by no more than that.
  double highest(const Eigen::Vector3d& n, const Eigen::Vector3d& a, double stop, double margin) const
  {
    double best = -std::numeric_limits<double>::infinity();
    if (nodes_.empty())
    {
      return best;
    }
    const Eigen::Vector3d span = n.cwiseAbs();
    std::vector<int> stack{ 0 };
    while (!stack.empty())
    {
      const Node& node = nodes_[static_cast<std::size_t>(stack.back())];
      stack.pop_back();
      const Eigen::Vector3d centre = 0.5 * (node.box.min + node.box.max);
      const Eigen::Vector3d half = 0.5 * (node.box.max - node.box.min);
      if (n.dot(centre - a) + span.dot(half) <= best - margin)
      {
        continue;
      }
      if (node.left < 0)
      {
        for (std::size_t k = node.begin; k < node.end; ++k)
        {
          best = std::max(best, n.dot(points_.row(order_[k]).transpose() - a));
        }
        if (best > stop)
        {
          return best;
        }
        continue;
      }
      stack.push_back(node.left);
      stack.push_back(node.left + 1);
    }
    return best;
  }

private:
  struct Node
  {
    AlignedBox box;
    std::size_t begin = 0, end = 0;
    int left = -1; // the children are left and left + 1
  };

  // The subtree of the points order_[begin, end) into the node at `at`.
  void fill(int at, std::size_t begin, std::size_t end)
  {
    AlignedBox box;
    for (std::size_t k = begin; k < end; ++k)
    {
      box.extend(points_.row(order_[k]).transpose());
    }
    nodes_[static_cast<std::size_t>(at)].box = box;
    nodes_[static_cast<std::size_t>(at)].begin = begin;
    nodes_[static_cast<std::size_t>(at)].end = end;
    if (end - begin <= 16)
    {
      return;
    }
    int axis = 0;
    (box.max - box.min).maxCoeff(&axis);
    const std::size_t middle = begin + (end - begin) / 2;
    std::nth_element(order_.begin() + static_cast<std::ptrdiff_t>(begin),
      order_.begin() + static_cast<std::ptrdiff_t>(middle), order_.begin() + static_cast<std::ptrdiff_t>(end),
      [&](Eigen::Index p, Eigen::Index q) { return points_(p, axis) < points_(q, axis); });
    const int left = static_cast<int>(nodes_.size());
    nodes_.emplace_back();
    nodes_.emplace_back();
    nodes_[static_cast<std::size_t>(at)].left = left;
    fill(left, begin, middle);
    fill(left + 1, middle, end);
  }

  const Eigen::MatrixX3d& points_;
  std::vector<Eigen::Index> order_;
  std::vector<Node> nodes_;
};

} // namespace

bool convexSolid(const Part& part, double tolerance)
{
  const Eigen::Index nf = part.faces.rows();
  std::vector<Eigen::Vector3d> normal(static_cast<std::size_t>(nf));
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double area = 0.0;
  for (Eigen::Index f = 0; f < nf; ++f)
  {
    const Eigen::Vector3d a = part.vertices.row(part.faces(f, 0)).transpose();
    const Eigen::Vector3d b = part.vertices.row(part.faces(f, 1)).transpose();
    const Eigen::Vector3d c = part.vertices.row(part.faces(f, 2)).transpose();
    normal[static_cast<std::size_t>(f)] = (b - a).cross(c - a);
    const double w = normal[static_cast<std::size_t>(f)].norm();
    centre += w * (a + b + c) / 3.0;
    area += w;
  }
  if (!(area > 0.0) || !part.vertices.allFinite())
  {
    return false;
  }
  centre /= area; // inside a convex solid, whichever way its faces turn
  // n.(p - a) is rounded by a few units in the last place of the largest
  // coordinate; a thousand times that bounds it.
  const double margin = 1e-12 * (part.vertices.cwiseAbs().maxCoeff() + std::abs(tolerance));
  const PointTree tree(part.vertices);
  // The faces of one plane (a side drawn as many triangles) need one search.
  // For a face of normal n through a and a plane searched before, of normal
  // m through b whose highest point lay h above it, every point p has
  //   n.(p - a) = m.(p - b) + (n - m).(p - o) + m.(b - o) - n.(a - o)
  //             <= h + |n - m| R + m.(b - o) - n.(a - o),
  // R the farthest point's distance from o. Where that bound is below the
  // tolerance by the margin, the face passes without a search.
  double reach = 0.0;
  for (Eigen::Index v = 0; v < part.vertices.rows(); ++v)
  {
    reach = std::max(reach, (part.vertices.row(v).transpose() - centre).norm());
  }
  reach *= 1.0 + 1e-12;
  struct Searched
  {
    Eigen::Vector3d normal;
    double offset; // m.(b - o)
    double height; // h
  };
  std::vector<Searched> searched; // the latest few
  std::size_t next = 0;
  for (Eigen::Index f = 0; f < nf; ++f)
  {
    const double length = normal[static_cast<std::size_t>(f)].norm();
    if (length <= 0.0)
    {
      continue; // no plane
    }
    Eigen::Vector3d n = normal[static_cast<std::size_t>(f)] / length;
    const Eigen::Vector3d a = part.vertices.row(part.faces(f, 0)).transpose();
    if (n.dot(centre - a) > 0.0)
    {
      n = -n; // outward
    }
    const double offset = n.dot(a - centre);
    bool passes = false;
    for (const Searched& s : searched)
    {
      if (s.height + (n - s.normal).norm() * reach + (s.offset - offset) <= tolerance - 2.0 * margin)
      {
        passes = true;
        break;
      }
    }
    if (passes)
    {
      continue;
    }
    const double height = tree.highest(n, a, tolerance, margin);
    if (height > tolerance)
    {
      return false;
    }
    const Searched found{ n, offset, height + margin };
    if (searched.size() < 8)
    {
      searched.push_back(found);
    }
    else
    {
      searched[next] = found;
      next = (next + 1) % searched.size();
    }
  }
  return true;
}

std::vector<std::vector<int>> solidFrameMembers(const Part& part)
{
  const std::vector<std::vector<int>> none;
  const int nf = static_cast<int>(part.faces.rows());
  if (nf <= 12) // a hexahedron at most: one block
  {
    return none;
  }
  const Eigen::MatrixX3d points = referencedVertices(part.vertices, part.faces);
  const OrientedBox box = fitOrientedBox(points, OrientedBoxOptions());
  if (!(box.extent[1] > 0.0) || !(box.extent[2] > 0.35 * box.extent[1]))
  {
    return none; // flat: skeletonFrameMembers' domain
  }
  if (convexSolid(part, 1e-6 * box.diagonal()))
  {
    return none; // a turned leg, a prism, a block: one member, without voxels
  }
  // The grid follows the model's axes when the part's box does (furniture is
  // drawn upright and square), else the box's.
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  for (int k = 0; k < 3; ++k)
  {
    if (box.axes.col(k).cwiseAbs().maxCoeff() < std::cos(15.0 * M_PI / 180.0))
    {
      axes = box.axes;
      break;
    }
  }
  const Eigen::MatrixX3d local = points * axes;
  const Eigen::Vector3d low = local.colwise().minCoeff().transpose();
  const Eigen::Vector3d extent = local.colwise().maxCoeff().transpose() - low;
  double area = 0.0;
  for (int f = 0; f < nf; ++f)
  {
    area += triangleArea(part.vertices, part.faces, f);
  }
  if (!(area > 0.0) || !(extent.minCoeff() > 0.0))
  {
    return none;
  }

  // Voxels: the surface sampled into cells of a quarter of the part's
  // thickness, 160 to 480 along its length, the outside flooded from the border,
  // the rest solid. A mesh with holes larger than a cell keeps only its
  // shell, whose members are still elongated.
  double cell = extent.maxCoeff() / 160.0;
  if (part.thickness > 0.0)
  {
    cell = std::clamp(part.thickness / 4.0, extent.maxCoeff() / 480.0, cell);
  }
  std::array<int, 3> n{};
  std::vector<int> solidId;
  std::vector<int> voxel; // grid index of each solid cell
  auto gridIndex = [&](int i, int j, int k)
  { return (static_cast<std::size_t>(k) * static_cast<std::size_t>(n[1]) + static_cast<std::size_t>(j)) * static_cast<std::size_t>(n[0]) + static_cast<std::size_t>(i); };
  // Dilation by the 3 by 3 by 3 cube, in three passes of three cells.
  auto dilate = [&](std::vector<char>& grid)
  {
    std::vector<char> pass(grid.size());
    const std::array<std::size_t, 3> stride{ { 1, static_cast<std::size_t>(n[0]),
      static_cast<std::size_t>(n[0]) * static_cast<std::size_t>(n[1]) } };
    for (int axis = 0; axis < 3; ++axis)
    {
      const std::size_t step = stride[static_cast<std::size_t>(axis)];
      const std::size_t span = step * static_cast<std::size_t>(n[static_cast<std::size_t>(axis)]);
      // Row by row of `span` cells: the first and last `step` cells of a
      // row have a neighbour on one side only.
      for (std::size_t row = 0; row < grid.size(); row += span)
      {
        const char* in = grid.data() + row;
        char* out = pass.data() + row;
        const std::size_t inner = span > step ? span - step : 0;
        for (std::size_t a = 0; a < span; ++a)
        {
          char v = in[a];
          if (a >= step)
          {
            v |= in[a - step];
          }
          if (a < inner)
          {
            v |= in[a + step];
          }
          out[a] = v;
        }
      }
      grid.swap(pass);
    }
  };
  auto cellOf = [&](const Eigen::Vector3d& p)
  {
    const Eigen::Vector3d l = axes.transpose() * p - low;
    std::array<int, 3> c{};
    for (int a = 0; a < 3; ++a)
    {
      c[static_cast<std::size_t>(a)] = std::clamp(static_cast<int>(std::floor(l[a] / cell)), 0, n[static_cast<std::size_t>(a)] - 5) + 2;
    }
    return c;
  };
  for (int attempt = 0; attempt < 8; ++attempt)
  {
    for (int a = 0; a < 3; ++a)
    {
      n[static_cast<std::size_t>(a)] = static_cast<int>(std::ceil(extent[a] / cell)) + 4; // two empty cells all round
    }
    const std::size_t cells = static_cast<std::size_t>(n[0]) * static_cast<std::size_t>(n[1]) * static_cast<std::size_t>(n[2]);
    if (cells > 6000000)
    {
      cell *= 1.25;
      continue;
    }
    std::vector<char> surface(cells, 0);
    // Each triangle in rows parallel to its longest edge, half a cell apart
    // and sampled every half cell, so that no cell it crosses is missed and the
    // flood cannot leak through the surface.
    const double spacing = 0.5 * cell;
    for (int f = 0; f < nf; ++f)
    {
      std::array<Eigen::Vector3d, 3> corner;
      for (int c = 0; c < 3; ++c)
      {
        corner[static_cast<std::size_t>(c)] = part.vertices.row(part.faces(f, c)).transpose();
      }
      int longest = 0;
      double edge = -1.0;
      for (int c = 0; c < 3; ++c)
      {
        const double e = (corner[static_cast<std::size_t>((c + 1) % 3)] - corner[static_cast<std::size_t>(c)]).norm();
        if (e > edge)
        {
          edge = e;
          longest = c;
        }
      }
      const Eigen::Vector3d A = corner[static_cast<std::size_t>(longest)];
      const Eigen::Vector3d B = corner[static_cast<std::size_t>((longest + 1) % 3)];
      const Eigen::Vector3d C = corner[static_cast<std::size_t>((longest + 2) % 3)];
      if (!A.allFinite() || !B.allFinite() || !C.allFinite())
      {
        continue;
      }
      const double height = edge > 0.0 ? (C - A).cross(B - A).norm() / edge : 0.0;
      const int rows = std::min(100000, static_cast<int>(std::ceil(height / spacing)));
      for (int r = 0; r <= rows; ++r)
      {
        const double t = rows > 0 ? static_cast<double>(r) / rows : 0.0;
        const Eigen::Vector3d P = A + t * (C - A), Q = B + t * (C - B);
        const int steps = std::min(100000, static_cast<int>(std::ceil((Q - P).norm() / spacing)));
        for (int k = 0; k <= steps; ++k)
        {
          const auto c = cellOf(steps > 0 ? Eigen::Vector3d(P + (static_cast<double>(k) / steps) * (Q - P)) : P);
          surface[gridIndex(c[0], c[1], c[2])] = 1;
        }
      }
    }
    // A closing (dilate the surface by a cell, flood, dilate the outside back):
    // the hollow of a tube drawn with its bore, narrower than two cells, is
    // solid, and nothing thin is lost.
    dilate(surface);
    std::vector<char> outside(cells, 0);
    std::vector<std::size_t> stack{ 0 };
    outside[0] = 1;
    while (!stack.empty())
    {
      const std::size_t p = stack.back();
      stack.pop_back();
      const int i = static_cast<int>(p % static_cast<std::size_t>(n[0]));
      const int j = static_cast<int>((p / static_cast<std::size_t>(n[0])) % static_cast<std::size_t>(n[1]));
      const int k = static_cast<int>(p / (static_cast<std::size_t>(n[0]) * static_cast<std::size_t>(n[1])));
      const std::array<std::array<int, 3>, 6> next{ { { { i - 1, j, k } }, { { i + 1, j, k } }, { { i, j - 1, k } },
        { { i, j + 1, k } }, { { i, j, k - 1 } }, { { i, j, k + 1 } } } };
      for (const auto& q : next)
      {
        if (q[0] < 0 || q[1] < 0 || q[2] < 0 || q[0] >= n[0] || q[1] >= n[1] || q[2] >= n[2])
        {
          continue;
        }
        const std::size_t qi = gridIndex(q[0], q[1], q[2]);
        if (!outside[qi] && !surface[qi])
        {
          outside[qi] = 1;
          stack.push_back(qi);
        }
      }
    }
    dilate(outside);
    solidId.assign(cells, -1);
    voxel.clear();
    for (std::size_t p = 0; p < cells; ++p)
    {
      if (!outside[p])
      {
        solidId[p] = static_cast<int>(voxel.size());
        voxel.push_back(static_cast<int>(p));
      }
    }
    if (voxel.size() <= 700000)
    {
      break;
    }
    cell *= 1.3;
    voxel.clear();
  }
  const std::size_t S = voxel.size();
  if (S < 64)
  {
    return none;
  }
  auto coordinates = [&](std::size_t p)
  {
    return std::array<int, 3>{ { static_cast<int>(p % static_cast<std::size_t>(n[0])),
      static_cast<int>((p / static_cast<std::size_t>(n[0])) % static_cast<std::size_t>(n[1])),
      static_cast<int>(p / (static_cast<std::size_t>(n[0]) * static_cast<std::size_t>(n[1]))) } };
  };
  // Every solid cell lies at least two cells inside the grid: the surface
  // is marked at least two cells in and dilated by one, so the outermost
  // layer is outside, and the outside dilated by one takes the next. So a
  // step of up to two cells along each axis from a solid cell stays in the
  // grid, and its neighbours are found by adding an offset to its index.
  const std::ptrdiff_t strideY = n[0], strideZ = static_cast<std::ptrdiff_t>(n[0]) * n[1];
  auto offsetOf = [&](int i, int j, int k) { return i + j * strideY + k * strideZ; };
  // The solid cell at `offset` from the solid cell at grid index p, or -1.
  auto solidNear = [&](std::ptrdiff_t p, std::ptrdiff_t offset)
  { return solidId[static_cast<std::size_t>(p + offset)]; };

  // Chords: for every solid cell and direction, the length of the run of
  // solid cells through it.
  const Directions& dirs = directions();
  const int D = dirs.size();
  std::vector<std::uint16_t> run(S * static_cast<std::size_t>(D), 0);
  for (int d = 0; d < D; ++d)
  {
    const auto& s = dirs.step[static_cast<std::size_t>(d)];
    const std::ptrdiff_t step = offsetOf(s[0], s[1], s[2]);
    for (std::size_t v = 0; v < S; ++v)
    {
      const std::ptrdiff_t p = voxel[v];
      if (solidNear(p, -step) >= 0)
      {
        continue; // not the start of its run
      }
      int length = 0;
      for (std::ptrdiff_t q = p; solidNear(q, 0) >= 0; q += step)
      {
        ++length;
      }
      const std::uint16_t value = static_cast<std::uint16_t>(std::min(length, 65535));
      std::ptrdiff_t q = p;
      for (int m = 0; m < length; q += step, ++m)
      {
        run[static_cast<std::size_t>(solidNear(q, 0)) * static_cast<std::size_t>(D) + static_cast<std::size_t>(d)] = value;
      }
    }
  }
  // Each cell takes the longest chord of its neighbours in each direction (a
  // 3 by 3 by 3 maximum, in three passes), so that the cells at the rim of a
  // round or slightly slanted member, whose own chords leave it early, see
  // the member's length as its middle cells do.
  {
    std::vector<std::uint16_t> pass(run.size());
    for (int axis = 0; axis < 3; ++axis)
    {
      for (std::size_t v = 0; v < S; ++v)
      {
        const std::ptrdiff_t along = axis == 0 ? 1 : (axis == 1 ? strideY : strideZ);
        const int a = solidNear(voxel[v], -along), b = solidNear(voxel[v], along);
        for (int d = 0; d < D; ++d)
        {
          std::uint16_t m = run[v * static_cast<std::size_t>(D) + static_cast<std::size_t>(d)];
          if (a >= 0)
          {
            m = std::max(m, run[static_cast<std::size_t>(a) * static_cast<std::size_t>(D) + static_cast<std::size_t>(d)]);
          }
          if (b >= 0)
          {
            m = std::max(m, run[static_cast<std::size_t>(b) * static_cast<std::size_t>(D) + static_cast<std::size_t>(d)]);
          }
          pass[v * static_cast<std::size_t>(D) + static_cast<std::size_t>(d)] = m;
        }
      }
      run.swap(pass);
    }
  }
  // Diagonals between two directions, looked up once.
  std::vector<std::array<int, 2>> between(static_cast<std::size_t>(D * D));
  for (int a = 0; a < D; ++a)
  {
    for (int b = 0; b < D; ++b)
    {
      const Eigen::Vector3d& ua = dirs.unit[static_cast<std::size_t>(a)];
      Eigen::Vector3d ub = dirs.unit[static_cast<std::size_t>(b)];
      between[static_cast<std::size_t>(a * D + b)] = { { dirs.nearest(ua + ub), dirs.nearest(ua - ub) } };
    }
  }

  // Each cell's kind. Along a bar one chord is far longer than every chord
  // across it; in a plate two crossing chords and the diagonal between them
  // are long and one is short; where two bars meet, the two bars' chords are
  // long but the diagonal between them is not, and the cell goes to the
  // longer bar (the one that runs through, or the longer at a corner). Labels:
  // 0..D-1 a bar along that direction, D..2D-1 a plate across it, 2D a blob.
  std::vector<int> label(S, 2 * D);
  std::vector<float> shortest(S, 0.0f);
  std::vector<float> chord(static_cast<std::size_t>(D));
  for (std::size_t v = 0; v < S; ++v)
  {
    for (int d = 0; d < D; ++d)
    {
      // From the first cell's centre to the last's, and a cell: a line of
      // long steps that meets one cell has crossed one cell, not a step.
      const int cellsOn = run[v * static_cast<std::size_t>(D) + static_cast<std::size_t>(d)];
      chord[static_cast<std::size_t>(d)] = static_cast<float>(std::max(0, cellsOn - 1) * dirs.length[static_cast<std::size_t>(d)] + 1.0);
    }
    const int d1 = static_cast<int>(std::max_element(chord.begin(), chord.end()) - chord.begin());
    const double r1 = chord[static_cast<std::size_t>(d1)];
    const double thin = *std::min_element(chord.begin(), chord.end());
    shortest[v] = static_cast<float>(thin);
    int d2 = -1;
    double r2 = 0.0;
    for (int d = 0; d < D; ++d)
    {
      if (std::abs(dirs.unit[static_cast<std::size_t>(d)].dot(dirs.unit[static_cast<std::size_t>(d1)])) < 0.5 &&
        chord[static_cast<std::size_t>(d)] > r2)
      {
        r2 = chord[static_cast<std::size_t>(d)];
        d2 = d;
      }
    }
    if (d2 < 0 || r1 >= 3.0 * r2)
    {
      label[v] = d1;
      continue;
    }
    if (r2 < 3.0 * thin)
    {
      continue; // a blob
    }
    const auto& diagonal = between[static_cast<std::size_t>(d1 * D + d2)];
    const double across = std::max(chord[static_cast<std::size_t>(diagonal[0])], chord[static_cast<std::size_t>(diagonal[1])]);
    if (across >= 0.5 * std::min(r1, r2))
    {
      label[v] = D + dirs.nearest(dirs.unit[static_cast<std::size_t>(d1)].cross(dirs.unit[static_cast<std::size_t>(d2)]));
    }
    else
    {
      label[v] = d1;
    }
  }

  // The commonest label of each cell's neighbourhood (itself and its 26
  // neighbours), so that a cell between two sampled directions does not make
  // a piece of its own.
  std::vector<std::array<int, 3>> offsets;
  for (int a = -1; a <= 1; ++a)
  {
    for (int b = -1; b <= 1; ++b)
    {
      for (int c = -1; c <= 1; ++c)
      {
        if (a != 0 || b != 0 || c != 0)
        {
          offsets.push_back({ { a, b, c } });
        }
      }
    }
  }
  std::vector<std::ptrdiff_t> around; // the offsets as index offsets
  for (const auto& o : offsets)
  {
    around.push_back(offsetOf(o[0], o[1], o[2]));
  }
  {
    std::vector<int> smoothed(label);
    std::vector<int> votes(static_cast<std::size_t>(2 * D + 1), 0);
    std::vector<int> seen;
    seen.reserve(27);
    for (std::size_t v = 0; v < S; ++v)
    {
      seen.assign(1, label[v]);
      ++votes[static_cast<std::size_t>(label[v])];
      for (const std::ptrdiff_t o : around)
      {
        const int q = solidNear(voxel[v], o);
        if (q >= 0)
        {
          const int l = label[static_cast<std::size_t>(q)];
          if (votes[static_cast<std::size_t>(l)]++ == 0)
          {
            seen.push_back(l);
          }
        }
      }
      int best = label[v];
      for (int l : seen)
      {
        if (votes[static_cast<std::size_t>(l)] > votes[static_cast<std::size_t>(best)])
        {
          best = l;
        }
      }
      for (int l : seen)
      {
        votes[static_cast<std::size_t>(l)] = 0;
      }
      smoothed[v] = best;
    }
    label.swap(smoothed);
  }

  // Components of one label (26-connected), and which touch which.
  std::vector<int> component(S, -1);
  std::vector<Component> parts;
  for (std::size_t v = 0; v < S; ++v)
  {
    if (component[v] >= 0)
    {
      continue;
    }
    const int id = static_cast<int>(parts.size());
    Component comp;
    comp.kind = label[v] < D ? 0 : (label[v] < 2 * D ? 1 : 2);
    std::vector<std::size_t> stack{ v };
    component[v] = id;
    while (!stack.empty())
    {
      const std::size_t w = stack.back();
      stack.pop_back();
      const auto c = coordinates(static_cast<std::size_t>(voxel[w]));
      const Eigen::Vector3d x(c[0], c[1], c[2]);
      comp.count += 1.0;
      comp.thin += shortest[w];
      comp.sum += x;
      comp.outer += x * x.transpose();
      for (const std::ptrdiff_t o : around)
      {
        const int q = solidNear(voxel[w], o);
        if (q >= 0 && component[static_cast<std::size_t>(q)] < 0 && label[static_cast<std::size_t>(q)] == label[v])
        {
          component[static_cast<std::size_t>(q)] = id;
          stack.push_back(static_cast<std::size_t>(q));
        }
      }
    }
    parts.push_back(comp);
  }
  std::map<std::pair<int, int>, int> touching;
  for (std::size_t v = 0; v < S; ++v)
  {
    for (std::size_t o = 0; o < 13; ++o) // half of the 26 offsets: each pair once
    {
      const int q = solidNear(voxel[v], around[o]);
      if (q >= 0 && component[static_cast<std::size_t>(q)] != component[v])
      {
        const int a = std::min(component[v], component[static_cast<std::size_t>(q)]);
        const int b = std::max(component[v], component[static_cast<std::size_t>(q)]);
        ++touching[{ a, b }];
      }
    }
  }

  // Pieces of one member split by the direction sampling (a member between two
  // of the grid's directions, a slight bend) are one: two touching bars that
  // lie along one line, two touching plates in one plane.
  DisjointSets merged(parts.size());
  std::vector<Component> group = parts;
  auto axisOf = [](const Component& c)
  {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(c.covariance());
    return std::pair<Eigen::Vector3d, Eigen::Vector3d>(eigen.eigenvectors().col(2), eigen.eigenvalues());
  };
  for (bool changed = true; changed;)
  {
    changed = false;
    for (const auto& [pair, contacts] : touching)
    {
      const int a = merged.find(pair.first), b = merged.find(pair.second);
      if (a == b || group[static_cast<std::size_t>(a)].kind != group[static_cast<std::size_t>(b)].kind ||
        group[static_cast<std::size_t>(a)].kind == 2)
      {
        continue;
      }
      const Component& A = group[static_cast<std::size_t>(a)];
      const Component& B = group[static_cast<std::size_t>(b)];
      const auto [axisA, spreadA] = axisOf(A);
      const auto [axisB, spreadB] = axisOf(B);
      bool join = false;
      if (A.kind == 0)
      {
        // Along one line: parallel within 20 degrees, and each centroid within
        // the other's width of the other's axis.
        const double widthA = 4.0 * std::sqrt(std::max(spreadA[1], 0.25));
        const double widthB = 4.0 * std::sqrt(std::max(spreadB[1], 0.25));
        const Eigen::Vector3d offset = B.centroid() - A.centroid();
        const double fromA = (offset - offset.dot(axisA) * axisA).norm();
        const double fromB = (offset - offset.dot(axisB) * axisB).norm();
        join = std::abs(axisA.dot(axisB)) > std::cos(20.0 * M_PI / 180.0) && fromA < std::max(widthA, widthB) &&
          fromB < std::max(widthA, widthB);
      }
      else
      {
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> ea(A.covariance()), eb(B.covariance());
        const Eigen::Vector3d normalA = ea.eigenvectors().col(0), normalB = eb.eigenvectors().col(0);
        const double thick = 4.0 * std::sqrt(std::max({ ea.eigenvalues()[0], eb.eigenvalues()[0], 0.25 }));
        join = std::abs(normalA.dot(normalB)) > std::cos(20.0 * M_PI / 180.0) &&
          std::abs((B.centroid() - A.centroid()).dot(normalA)) < thick;
      }
      if (join)
      {
        merged.unite(a, b);
        const int root = merged.find(a);
        Component sum = A;
        sum.absorb(B);
        group[static_cast<std::size_t>(root)] = sum;
        changed = true;
      }
    }
  }

  // Members: bars at least three times as long as they are wide, plates at
  // least three times as wide as they are thick, both straight. What is left (blobs, the
  // short ends of pieces at a junction, a rounded corner) goes to its nearest member.
  const double solidCount = static_cast<double>(S);
  std::vector<int> roots;
  double blob = 0.0, kept = 0.0;
  for (std::size_t c = 0; c < parts.size(); ++c)
  {
    if (merged.find(static_cast<int>(c)) != static_cast<int>(c))
    {
      continue;
    }
    const Component& g = group[c];
    if (g.kind == 2)
    {
      blob += g.count;
      continue;
    }
    if (g.count < 0.005 * solidCount || g.count < 27.0)
    {
      continue;
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(g.covariance());
    const Eigen::Vector3d spread = eigen.eigenvalues().cwiseMax(0.0).cwiseSqrt(); // ascending
    // A uniform bar of length L has a spread of L / sqrt(12) along it.
    // and straight: the member's least extent (a bar's narrow side, a
    // plate's thickness) about as small as its cells' shortest chords. The
    // bands of a moulded shell, curved across, are not.
    const bool straight = std::sqrt(12.0) * spread[0] <= 2.0 * g.thin / g.count + 2.0;
    const bool member = straight &&
      (g.kind == 0 ? spread[2] >= 3.0 * std::max(spread[1], 0.5) : spread[1] >= 3.0 * std::max(spread[0], 0.5));
    if (member)
    {
      roots.push_back(static_cast<int>(c));
      kept += g.count;
    }
  }
  // Two to twenty-four members, most of the solid in them, little of it in
  // blobs (a cushion, a carved or moulded shape is not a frame).
  if (roots.size() < 2 || roots.size() > 24 || kept < 0.6 * solidCount || blob > 0.15 * solidCount)
  {
    return none;
  }
  // Members that meet at an angle: two bars or two plates 30 degrees apart or
  // more, or a bar across a plate. Bars side by side along one way are the
  // layers of one curved or profiled piece (a bent back rail), not a frame.
  {
    std::vector<Eigen::Vector3d> bars, plates;
    for (int r : roots)
    {
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(group[static_cast<std::size_t>(r)].covariance());
      if (group[static_cast<std::size_t>(r)].kind == 0)
      {
        bars.push_back(eigen.eigenvectors().col(2));
      }
      else
      {
        plates.push_back(eigen.eigenvectors().col(0));
      }
    }
    auto spans = [](const std::vector<Eigen::Vector3d>& axes)
    {
      for (std::size_t a = 0; a < axes.size(); ++a)
      {
        for (std::size_t b = a + 1; b < axes.size(); ++b)
        {
          if (lineAngleDegrees(axes[a], axes[b]) >= 30.0)
          {
            return true;
          }
        }
      }
      return false;
    };
    // A bar meets a plate at an angle where it leaves the plate's plane by
    // 30 degrees or more (a leg under a seat); one in the plate's plane (the
    // bend at a plank's end read as a plate) does not.
    bool across = false;
    for (const Eigen::Vector3d& bar : bars)
    {
      for (const Eigen::Vector3d& normal : plates)
      {
        across = across || lineAngleDegrees(bar, normal) <= 60.0;
      }
    }
    if (!(spans(bars) || spans(plates) || across))
    {
      return none;
    }
  }
  std::vector<int> memberOf(parts.size(), -1);
  for (std::size_t m = 0; m < roots.size(); ++m)
  {
    memberOf[static_cast<std::size_t>(roots[m])] = static_cast<int>(m);
  }
  const std::size_t cells = solidId.size();
  std::vector<int> owner(cells, -1);
  std::queue<std::size_t> queue;
  for (std::size_t v = 0; v < S; ++v)
  {
    const int m = memberOf[static_cast<std::size_t>(merged.find(component[v]))];
    if (m >= 0)
    {
      owner[static_cast<std::size_t>(voxel[v])] = m;
      queue.push(static_cast<std::size_t>(voxel[v]));
    }
  }
  // Breadth first through the solid, then through the outside, so that faces
  // just beyond the solid and stray pieces apart from it go to the member
  // nearest them.
  auto spread = [&](bool intoOutside)
  {
    std::queue<std::size_t> next;
    while (!queue.empty())
    {
      const std::size_t p = queue.front();
      queue.pop();
      const auto c = coordinates(p);
      for (const auto& o : offsets)
      {
        const int i = c[0] + o[0], j = c[1] + o[1], k = c[2] + o[2];
        if (i < 0 || j < 0 || k < 0 || i >= n[0] || j >= n[1] || k >= n[2])
        {
          continue;
        }
        const std::size_t q = gridIndex(i, j, k);
        if (owner[q] < 0 && (intoOutside || solidId[q] >= 0))
        {
          owner[q] = owner[p];
          queue.push(q);
        }
      }
    }
  };
  spread(false);
  for (std::size_t p = 0; p < cells; ++p)
  {
    if (owner[p] >= 0)
    {
      queue.push(p);
    }
  }
  spread(true);
  std::vector<std::vector<int>> result(roots.size());
  for (int f = 0; f < nf; ++f)
  {
    const Eigen::Vector3d centre = (part.vertices.row(part.faces(f, 0)) + part.vertices.row(part.faces(f, 1)) +
                                     part.vertices.row(part.faces(f, 2)))
                                     .transpose() /
      3.0;
    const auto c = cellOf(centre);
    const int m = owner[gridIndex(c[0], c[1], c[2])];
    result[static_cast<std::size_t>(std::max(0, m))].push_back(f);
  }
  result.erase(std::remove_if(result.begin(), result.end(), [](const std::vector<int>& m) { return m.size() < 4; }),
    result.end());
  if (result.size() < 2)
  {
    return none;
  }
  return result;
}
} // namespace mesh2fab
