#include "Members.h"

#include "DisjointSets.h"
#include "Geometry.h"
#include "OrientedBoxFit.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <numeric>
#include <queue>
#include <random>

namespace mesh2fab
{
namespace
{
// The eight neighbours of a cell, clockwise from north (north is +v).
constexpr std::array<int, 8> stepU{ { 0, 1, 1, 1, 0, -1, -1, -1 } };
constexpr std::array<int, 8> stepV{ { 1, 1, 0, -1, -1, -1, 0, 1 } };

// A raster of the plan, with a border of empty cells all round.
struct Raster
{
  int width = 0;
  int height = 0;
  std::vector<char> on;

  int index(int u, int v) const { return v * width + u; }
  int u(int i) const { return i % width; }
  int v(int i) const { return i / width; }
  bool at(int u, int v) const { return on[static_cast<std::size_t>(index(u, v))] != 0; }
  std::size_t size() const { return on.size(); }
};

// Zhang and Suen's thinning (Comm. ACM 27(3), 1984): two sub-steps that peel
// the south-east and the north-west boundary in turn, until nothing changes.
void thin(Raster& r)
{
  std::vector<int> removed;
  for (bool changed = true; changed;)
  {
    changed = false;
    for (int step = 0; step < 2; ++step)
    {
      removed.clear();
      for (int v = 1; v + 1 < r.height; ++v)
      {
        for (int u = 1; u + 1 < r.width; ++u)
        {
          if (!r.at(u, v))
          {
            continue;
          }
          std::array<int, 8> p{};
          int set = 0;
          for (int k = 0; k < 8; ++k)
          {
            p[static_cast<std::size_t>(k)] = r.at(u + stepU[static_cast<std::size_t>(k)], v + stepV[static_cast<std::size_t>(k)]) ? 1 : 0;
            set += p[static_cast<std::size_t>(k)];
          }
          if (set < 2 || set > 6)
          {
            continue;
          }
          int transitions = 0;
          for (std::size_t k = 0; k < 8; ++k)
          {
            transitions += p[k] == 0 && p[(k + 1) % 8] == 1 ? 1 : 0;
          }
          if (transitions != 1)
          {
            continue;
          }
          // p[0] north, p[2] east, p[4] south, p[6] west.
          const bool peel = step == 0 ? (p[0] * p[2] * p[4] == 0 && p[2] * p[4] * p[6] == 0)
                                      : (p[0] * p[2] * p[6] == 0 && p[0] * p[4] * p[6] == 0);
          if (peel)
          {
            removed.push_back(r.index(u, v));
          }
        }
      }
      for (int i : removed)
      {
        r.on[static_cast<std::size_t>(i)] = 0;
      }
      changed = changed || !removed.empty();
    }
  }
}

// The skeleton neighbours of a pixel: its orthogonal neighbours, and a
// diagonal one only where neither orthogonal pixel between the two is set, so
// that a staircase is a line and not a row of junctions. Symmetric.
int neighbours(const Raster& s, int i, std::array<int, 8>& out)
{
  const int u = s.u(i), v = s.v(i);
  int n = 0;
  for (std::size_t k = 0; k < 8; ++k)
  {
    if (!s.at(u + stepU[k], v + stepV[k]))
    {
      continue;
    }
    if (k % 2 == 1 && (s.at(u + stepU[k - 1], v + stepV[k - 1]) || s.at(u + stepU[(k + 1) % 8], v + stepV[(k + 1) % 8])))
    {
      continue;
    }
    out[static_cast<std::size_t>(n++)] = s.index(u + stepU[k], v + stepV[k]);
  }
  return n;
}

// Chamfer (3-4) distance of every set cell to the nearest empty one, in cells.
std::vector<double> distanceToEdge(const Raster& r)
{
  const double far = 1e9;
  std::vector<double> d(r.size());
  for (std::size_t i = 0; i < r.size(); ++i)
  {
    d[i] = r.on[i] ? far : 0.0;
  }
  auto relax = [&](int u, int v, int du, int dv, double w)
  {
    const int uu = u + du, vv = v + dv;
    if (uu < 0 || vv < 0 || uu >= r.width || vv >= r.height)
    {
      return;
    }
    double& here = d[static_cast<std::size_t>(r.index(u, v))];
    here = std::min(here, d[static_cast<std::size_t>(r.index(uu, vv))] + w);
  };
  for (int v = 0; v < r.height; ++v)
  {
    for (int u = 0; u < r.width; ++u)
    {
      relax(u, v, -1, 0, 3.0);
      relax(u, v, 0, -1, 3.0);
      relax(u, v, -1, -1, 4.0);
      relax(u, v, 1, -1, 4.0);
    }
  }
  for (int v = r.height - 1; v >= 0; --v)
  {
    for (int u = r.width - 1; u >= 0; --u)
    {
      relax(u, v, 1, 0, 3.0);
      relax(u, v, 0, 1, 3.0);
      relax(u, v, 1, 1, 4.0);
      relax(u, v, -1, 1, 4.0);
    }
  }
  for (double& x : d)
  {
    x /= 3.0;
  }
  return d;
}

// A chain of skeleton pixels between two nodes (clusters of end or junction
// pixels; -1 at an end of a loop or of a piece cut at a bend).
struct Chain
{
  std::vector<int> pixels;
  std::array<int, 2> node{ { -1, -1 } };
  bool loop = false;
};

double chainLength(const Raster& r, const std::vector<int>& pixels)
{
  double length = 0.0;
  for (std::size_t k = 1; k < pixels.size(); ++k)
  {
    length += std::hypot(r.u(pixels[k]) - r.u(pixels[k - 1]), r.v(pixels[k]) - r.v(pixels[k - 1]));
  }
  return length;
}

double medianOf(std::vector<double>& values)
{
  if (values.empty())
  {
    return 0.0;
  }
  const std::size_t k = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}
// Half a member's width: the median distance to the plan's edge along its skeleton.
double medianHalfWidth(const std::vector<double>& edge, const std::vector<int>& pixels)
{
  std::vector<double> d(pixels.size());
  for (std::size_t k = 0; k < pixels.size(); ++k)
  {
    d[k] = edge[static_cast<std::size_t>(pixels[k])];
  }
  return std::max(1.0, medianOf(d));
}
} // namespace

bool convexPlan(const Part& part, const OrientedBox& box)
{
  return planCover(part.vertices, part.faces, box.axes, 0.9).cornersOnHull;
}

std::vector<std::vector<int>> skeletonFrameMembers(const Part& part)
{
  const std::vector<std::vector<int>> none;
  const int nf = static_cast<int>(part.faces.rows());
  if (nf < 12)
  {
    return none;
  }
  const Eigen::MatrixX3d points = referencedVertices(part.vertices, part.faces);
  const OrientedBox box = fitOrientedBox(points, OrientedBoxOptions());
  if (!(box.extent[1] > 0.0) || !(box.extent[0] > 0.0) || box.extent[2] > 0.35 * box.extent[1] ||
    convexPlan(part, box))
  {
    return none;
  }
  // Cells of a quarter of the frame's thickness (its members are at least
  // about that wide), 256 to 512 along the frame's length.
  const double cell = std::max(box.extent[0] / 512.0, std::min(box.extent[0] / 256.0, box.extent[2] / 4.0));
  Raster plan;
  plan.width = static_cast<int>(std::ceil(box.extent[0] / cell)) + 2;
  plan.height = static_cast<int>(std::ceil(box.extent[1] / cell)) + 2;
  if (plan.height < 8 || plan.height > 1024)
  {
    return none;
  }
  plan.on.assign(static_cast<std::size_t>(plan.width) * static_cast<std::size_t>(plan.height), 0);
  auto cellOf = [&](const Eigen::Vector3d& p)
  {
    const Eigen::Vector3d l = box.axes.transpose() * (p - box.center);
    const int u = std::clamp(static_cast<int>(std::floor((l[0] + 0.5 * box.extent[0]) / cell)), 0, plan.width - 3);
    const int v = std::clamp(static_cast<int>(std::floor((l[1] + 0.5 * box.extent[1]) / cell)), 0, plan.height - 3);
    return plan.index(u + 1, v + 1);
  };
  double area = 0.0;
  for (int f = 0; f < nf; ++f)
  {
    area += triangleArea(part.vertices, part.faces, f);
  }
  const std::size_t count = static_cast<std::size_t>(std::clamp(6.0 * area / (cell * cell), 20000.0, 400000.0));
  // A plan that fills more than 0.6 of its box is a board, not a frame.
  // The cells set by the samples drawn so far are a part of those of the
  // whole draw, and the closing below only adds cells: once they pass that
  // share, the whole draw would too, and the drawing stops there.
  const double board = 0.6 * (plan.width - 2) * (plan.height - 2);
  double set = 0.0;
  std::mt19937_64 generator(7);
  visitSurfaceSamples(part.vertices, part.faces, count, generator,
    [&](const SurfaceSample& s)
    {
      char& on = plan.on[static_cast<std::size_t>(cellOf(s.position))];
      if (!on)
      {
        on = 1;
        set += 1.0;
      }
      return !(set > board);
    });
  if (set > board)
  {
    return none; // a board
  }
  // Close pinholes between samples: a cell with three or four set neighbours is set.
  {
    std::vector<char> closed = plan.on;
    for (int v = 1; v + 1 < plan.height; ++v)
    {
      for (int u = 1; u + 1 < plan.width; ++u)
      {
        const int n = plan.at(u - 1, v) + plan.at(u + 1, v) + plan.at(u, v - 1) + plan.at(u, v + 1);
        if (n >= 3)
        {
          closed[static_cast<std::size_t>(plan.index(u, v))] = 1;
        }
      }
    }
    plan.on.swap(closed);
  }
  const double filled = static_cast<double>(std::count(plan.on.begin(), plan.on.end(), 1));
  if (filled > board)
  {
    return none; // a board, not a frame
  }
  const std::vector<double> edge = distanceToEdge(plan);
  Raster skeleton = plan;
  thin(skeleton);

  // Nodes: skeleton pixels that do not continue a line (ends, junctions),
  // clustered where they touch.
  const std::size_t cells = plan.size();
  std::vector<int> degree(cells, 0);
  std::array<int, 8> next{};
  for (std::size_t i = 0; i < cells; ++i)
  {
    if (skeleton.on[i])
    {
      degree[i] = neighbours(skeleton, static_cast<int>(i), next);
    }
  }
  auto isNode = [&](int i) { return skeleton.on[static_cast<std::size_t>(i)] && degree[static_cast<std::size_t>(i)] != 2; };
  std::vector<int> cluster(cells, -1);
  int clusters = 0;
  for (std::size_t i = 0; i < cells; ++i)
  {
    if (!isNode(static_cast<int>(i)) || cluster[i] >= 0 || degree[i] == 0)
    {
      continue;
    }
    std::vector<int> stack{ static_cast<int>(i) };
    cluster[i] = clusters;
    while (!stack.empty())
    {
      const int p = stack.back();
      stack.pop_back();
      for (std::size_t k = 0; k < 8; ++k)
      {
        const int q = skeleton.index(skeleton.u(p) + stepU[k], skeleton.v(p) + stepV[k]);
        if (isNode(q) && degree[static_cast<std::size_t>(q)] > 0 && cluster[static_cast<std::size_t>(q)] < 0)
        {
          cluster[static_cast<std::size_t>(q)] = clusters;
          stack.push_back(q);
        }
      }
    }
    ++clusters;
  }
  // Chains between nodes, then the loops that have none.
  std::vector<Chain> chains;
  std::vector<char> visited(cells, 0);
  std::vector<std::array<int, 2>> direct; // node pairs joined without a pixel between
  for (std::size_t i = 0; i < cells; ++i)
  {
    if (cluster[i] < 0)
    {
      continue;
    }
    const int n = neighbours(skeleton, static_cast<int>(i), next);
    const std::array<int, 8> start = next;
    for (int k = 0; k < n; ++k)
    {
      const int q = start[static_cast<std::size_t>(k)];
      const int cq = cluster[static_cast<std::size_t>(q)];
      if (cq >= 0)
      {
        const std::array<int, 2> pair{ { std::min(cq, cluster[i]), std::max(cq, cluster[i]) } };
        if (cq != cluster[i] && std::find(direct.begin(), direct.end(), pair) == direct.end())
        {
          direct.push_back(pair);
          Chain c;
          c.pixels = { static_cast<int>(i), q };
          c.node = { { cluster[i], cq } };
          chains.push_back(std::move(c));
        }
        continue;
      }
      if (visited[static_cast<std::size_t>(q)])
      {
        continue;
      }
      Chain c;
      c.pixels.push_back(static_cast<int>(i));
      int previous = static_cast<int>(i), current = q;
      for (std::size_t steps = 0; steps < cells; ++steps)
      {
        c.pixels.push_back(current);
        if (cluster[static_cast<std::size_t>(current)] >= 0)
        {
          break;
        }
        visited[static_cast<std::size_t>(current)] = 1;
        const int m = neighbours(skeleton, current, next);
        int following = -1;
        for (int j = 0; j < m; ++j)
        {
          if (next[static_cast<std::size_t>(j)] != previous && !visited[static_cast<std::size_t>(next[static_cast<std::size_t>(j)])])
          {
            following = next[static_cast<std::size_t>(j)];
            break;
          }
        }
        if (following < 0)
        {
          break;
        }
        previous = current;
        current = following;
      }
      c.node = { { cluster[i], cluster[static_cast<std::size_t>(c.pixels.back())] } };
      chains.push_back(std::move(c));
    }
  }
  for (std::size_t i = 0; i < cells; ++i)
  {
    if (!skeleton.on[i] || cluster[i] >= 0 || visited[i] || degree[i] != 2)
    {
      continue;
    }
    Chain c;
    c.loop = true;
    int previous = -1, current = static_cast<int>(i);
    for (std::size_t steps = 0; steps < cells && current >= 0; ++steps)
    {
      c.pixels.push_back(current);
      visited[static_cast<std::size_t>(current)] = 1;
      const int m = neighbours(skeleton, current, next);
      int following = -1;
      for (int j = 0; j < m; ++j)
      {
        const int q = next[static_cast<std::size_t>(j)];
        if (q != previous && !visited[static_cast<std::size_t>(q)])
        {
          following = q;
          break;
        }
      }
      previous = current;
      current = following;
    }
    if (c.pixels.size() >= 8)
    {
      chains.push_back(std::move(c));
    }
  }
  if (chains.empty())
  {
    return none;
  }
  auto halfWidth = [&](const std::vector<int>& pixels) { return medianHalfWidth(edge, pixels); };
  auto endsAt = [](const Chain& c, int node) { return !c.loop && (c.node[0] == node || c.node[1] == node); };
  std::vector<char> alive(chains.size(), 1);
  auto nodeDegree = [&](int node)
  {
    int n = 0;
    for (std::size_t c = 0; c < chains.size(); ++c)
    {
      if (alive[c])
      {
        n += (chains[c].node[0] == node && !chains[c].loop ? 1 : 0) + (chains[c].node[1] == node && !chains[c].loop ? 1 : 0);
      }
    }
    return n;
  };
  // Spurs: a chain from a free end to a junction, shorter than the junction is wide.
  for (int round = 0; round < 2; ++round)
  {
    std::vector<std::size_t> spurs;
    for (std::size_t c = 0; c < chains.size(); ++c)
    {
      if (!alive[c] || chains[c].loop)
      {
        continue;
      }
      for (int e = 0; e < 2; ++e)
      {
        const int free = chains[c].node[static_cast<std::size_t>(e)], joint = chains[c].node[static_cast<std::size_t>(1 - e)];
        if (free == joint || nodeDegree(free) != 1 || nodeDegree(joint) < 3)
        {
          continue;
        }
        const int at = e == 0 ? chains[c].pixels.back() : chains[c].pixels.front();
        if (chainLength(skeleton, chains[c].pixels) < 2.0 * edge[static_cast<std::size_t>(at)] + 2.0)
        {
          spurs.push_back(c);
          break;
        }
      }
    }
    for (std::size_t c : spurs)
    {
      alive[c] = 0;
    }
    // Bridges: a chain between two junctions closer than they are wide is
    // one junction (where an X brace crosses, thinning leaves two).
    for (std::size_t c = 0; c < chains.size(); ++c)
    {
      Chain& bridge = chains[c];
      if (!alive[c] || bridge.loop || bridge.node[0] == bridge.node[1] || nodeDegree(bridge.node[0]) < 3 ||
        nodeDegree(bridge.node[1]) < 3)
      {
        continue;
      }
      const double wide = std::max(edge[static_cast<std::size_t>(bridge.pixels.front())], edge[static_cast<std::size_t>(bridge.pixels.back())]);
      if (chainLength(skeleton, bridge.pixels) >= 2.0 * wide)
      {
        continue;
      }
      alive[c] = 0;
      const int from = bridge.node[1], into = bridge.node[0];
      for (std::size_t k = 0; k < chains.size(); ++k)
      {
        for (int& node : chains[k].node)
        {
          node = node == from ? into : node;
        }
      }
    }
    // A node left between two chains joins them.
    for (bool joined = true; joined;)
    {
      joined = false;
      for (int node = 0; node < clusters && !joined; ++node)
      {
        if (nodeDegree(node) != 2)
        {
          continue;
        }
        std::vector<std::size_t> at;
        for (std::size_t c = 0; c < chains.size(); ++c)
        {
          if (alive[c] && endsAt(chains[c], node))
          {
            at.push_back(c);
          }
        }
        if (at.size() == 1)
        {
          // Both ends of one chain: a loop.
          chains[at[0]].loop = true;
          chains[at[0]].node = { { -1, -1 } };
          joined = true;
          continue;
        }
        if (at.size() != 2)
        {
          continue;
        }
        Chain& a = chains[at[0]];
        Chain& b = chains[at[1]];
        if (a.node[1] != node)
        {
          std::reverse(a.pixels.begin(), a.pixels.end());
          std::swap(a.node[0], a.node[1]);
        }
        if (b.node[0] != node)
        {
          std::reverse(b.pixels.begin(), b.pixels.end());
          std::swap(b.node[0], b.node[1]);
        }
        a.pixels.insert(a.pixels.end(), b.pixels.begin() + 1, b.pixels.end());
        a.node[1] = b.node[1];
        alive[at[1]] = 0;
        if (a.node[0] == a.node[1])
        {
          a.loop = true;
          a.node = { { -1, -1 } };
        }
        joined = true;
      }
    }
  }
  // Pieces: the chains cut where they bend by more than 30 degrees. Each cut
  // is a corner, recorded as a node of its own between the two pieces.
  std::vector<Chain> pieces;
  int corners = clusters;
  const double bend = std::cos(30.0 * 3.14159265358979323846 / 180.0);
  for (std::size_t c = 0; c < chains.size(); ++c)
  {
    if (!alive[c] || chains[c].pixels.size() < 2)
    {
      continue;
    }
    const Chain& chain = chains[c];
    const std::vector<int>& p = chain.pixels;
    const int n = static_cast<int>(p.size());
    const double width = 2.0 * halfWidth(p);
    auto pixel = [&](int k) { return chain.loop ? p[static_cast<std::size_t>(((k % n) + n) % n)] : p[static_cast<std::size_t>(std::clamp(k, 0, n - 1))]; };
    auto at = [&](int k) { return Eigen::Vector2d(skeleton.u(pixel(k)), skeleton.v(pixel(k))); };
    // The chain's corners: the vertices of its Douglas-Peucker simplification
    // (to half a member's width); turns less than three widths apart are one
    // bend (a rounded corner), cut at its sharpest vertex.
    std::vector<int> vertices;
    std::function<void(int, int)> simplify = [&](int first, int last)
    {
      const Eigen::Vector2d a = at(first), b = at(last), ab = b - a;
      double worst = -1.0;
      int farthest = -1;
      for (int k = first + 1; k < last; ++k)
      {
        const Eigen::Vector2d ap = at(k) - a;
        const double t = ab.squaredNorm() > 0.0 ? std::clamp(ap.dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
        const double d = (ap - t * ab).norm();
        if (d > worst)
        {
          worst = d;
          farthest = k;
        }
      }
      if (farthest >= 0 && worst > std::max(1.5, 0.5 * width))
      {
        simplify(first, farthest);
        vertices.push_back(farthest);
        simplify(farthest, last);
      }
    };
    int opposite = n - 1;
    if (chain.loop)
    {
      double far = -1.0;
      for (int k = 0; k < n; ++k)
      {
        if ((at(k) - at(0)).squaredNorm() > far)
        {
          far = (at(k) - at(0)).squaredNorm();
          opposite = k;
        }
      }
    }
    vertices.push_back(0);
    simplify(0, opposite);
    if (chain.loop)
    {
      vertices.push_back(opposite);
      simplify(opposite, n);
    }
    else
    {
      vertices.push_back(n - 1);
    }
    const int nv = static_cast<int>(vertices.size());
    auto turnAt = [&](int i)
    {
      // The turning angle at vertex i, in degrees.
      const int previous = chain.loop ? vertices[static_cast<std::size_t>((i + nv - 1) % nv)] : vertices[static_cast<std::size_t>(i - 1)];
      const int following = chain.loop ? vertices[static_cast<std::size_t>((i + 1) % nv)] : vertices[static_cast<std::size_t>(i + 1)];
      const int here = vertices[static_cast<std::size_t>(i)];
      const Eigen::Vector2d u = at(here) - at(previous);
      const Eigen::Vector2d w = at(following) - at(here);
      if (!(u.norm() > 0.0) || !(w.norm() > 0.0))
      {
        return 0.0;
      }
      return std::acos(std::clamp(u.dot(w) / (u.norm() * w.norm()), -1.0, 1.0)) * 180.0 / 3.14159265358979323846;
    };
    std::vector<int> cuts;
    const int firstVertex = chain.loop ? 0 : 1, to = chain.loop ? nv : nv - 1;
    for (int i = firstVertex; i < to;)
    {
      const int here = vertices[static_cast<std::size_t>(i)];
      if (!chain.loop && (here < width || here > n - 1 - width))
      {
        ++i;
        continue;
      }
      double total = turnAt(i), sharpest = total;
      int cut = here, j = i + 1;
      while (j < to && std::abs(vertices[static_cast<std::size_t>(j)] - vertices[static_cast<std::size_t>(j - 1)]) < 3.0 * width &&
        (chain.loop || vertices[static_cast<std::size_t>(j)] <= n - 1 - width))
      {
        const double t = turnAt(j);
        total += t;
        if (t > sharpest)
        {
          sharpest = t;
          cut = vertices[static_cast<std::size_t>(j)];
        }
        ++j;
      }
      if (total > 30.0)
      {
        cuts.push_back(cut % n);
      }
      i = j;
    }
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
    if (cuts.empty())
    {
      pieces.push_back(chain);
      continue;
    }
    if (chain.loop)
    {
      // Start the loop at its first cut; its pieces run from cut to cut.
      std::vector<int> ring;
      for (int k = 0; k <= n; ++k)
      {
        ring.push_back(pixel(cuts[0] + k));
      }
      // Read before the loop: the loop's first step sets cuts[0] itself to 0.
      const int first = cuts[0];
      for (int& cut : cuts)
      {
        cut = ((cut - first) % n + n) % n;
      }
      // Cut k is the node corners + k; piece k runs from cut k to the next.
      const int m = static_cast<int>(cuts.size());
      cuts.push_back(n);
      for (int k = 0; k < m; ++k)
      {
        Chain piece;
        piece.pixels.assign(ring.begin() + cuts[static_cast<std::size_t>(k)], ring.begin() + cuts[static_cast<std::size_t>(k + 1)] + 1);
        piece.node = { { corners + k, corners + (k + 1) % m } };
        pieces.push_back(std::move(piece));
      }
      corners += m;
      continue;
    }
    int from = 0, node = chain.node[0];
    for (int cut : cuts)
    {
      Chain piece;
      piece.pixels.assign(p.begin() + from, p.begin() + cut + 1);
      piece.node = { { node, corners } };
      pieces.push_back(std::move(piece));
      from = cut;
      node = corners++;
    }
    Chain tail;
    tail.pixels.assign(p.begin() + from, p.end());
    tail.node = { { node, chain.node[1] } };
    pieces.push_back(std::move(tail));
  }
  // Members: pieces that continue each other straight through a junction.
  const int np = static_cast<int>(pieces.size());
  DisjointSets members(static_cast<std::size_t>(np));
  auto outward = [&](const Chain& c, int end)
  {
    // The direction from the node into the piece, over about two widths.
    const int n = static_cast<int>(c.pixels.size());
    const int reach = std::min(n - 1, std::max(2, static_cast<int>(std::lround(4.0 * halfWidth(c.pixels)))));
    const int a = end == 0 ? c.pixels.front() : c.pixels.back();
    const int b = end == 0 ? c.pixels[static_cast<std::size_t>(reach)] : c.pixels[static_cast<std::size_t>(n - 1 - reach)];
    const Eigen::Vector2d d(skeleton.u(b) - skeleton.u(a), skeleton.v(b) - skeleton.v(a));
    return d.norm() > 0.0 ? Eigen::Vector2d(d.normalized()) : Eigen::Vector2d::Zero();
  };
  std::map<int, std::vector<std::array<int, 2>>> ends; // node -> (piece, end)
  for (int k = 0; k < np; ++k)
  {
    for (int e = 0; e < 2; ++e)
    {
      if (pieces[static_cast<std::size_t>(k)].node[static_cast<std::size_t>(e)] >= 0)
      {
        ends[pieces[static_cast<std::size_t>(k)].node[static_cast<std::size_t>(e)]].push_back({ { k, e } });
      }
    }
  }
  std::map<int, std::vector<int>> throughPieces; // node -> the pieces merged across it
  for (const auto& [node, at] : ends)
  {
    if (node >= clusters || at.size() < 3)
    {
      continue; // corners are cut on purpose; two pieces at a junction were joined above
    }
    struct Pair
    {
      double straightness;
      int a, b;
    };
    std::vector<Pair> pairs;
    for (std::size_t x = 0; x < at.size(); ++x)
    {
      for (std::size_t y = x + 1; y < at.size(); ++y)
      {
        if (at[x][0] == at[y][0])
        {
          continue;
        }
        const double straight = -outward(pieces[static_cast<std::size_t>(at[x][0])], at[x][1])
                                   .dot(outward(pieces[static_cast<std::size_t>(at[y][0])], at[y][1]));
        if (straight > bend)
        {
          pairs.push_back({ straight, at[x][0], at[y][0] });
        }
      }
    }
    std::sort(pairs.begin(), pairs.end(), [](const Pair& l, const Pair& r) { return l.straightness > r.straightness; });
    std::vector<int> taken;
    for (const Pair& pair : pairs)
    {
      if (std::find(taken.begin(), taken.end(), pair.a) != taken.end() ||
        std::find(taken.begin(), taken.end(), pair.b) != taken.end())
      {
        continue;
      }
      taken.push_back(pair.a);
      taken.push_back(pair.b);
      members.unite(pair.a, pair.b);
      throughPieces[node].push_back(pair.a);
      throughPieces[node].push_back(pair.b);
    }
  }
  // Each member's pixels, length and width.
  std::map<int, int> memberOf;
  std::vector<std::vector<int>> memberPieces;
  for (int k = 0; k < np; ++k)
  {
    const auto it = memberOf.emplace(members.find(k), static_cast<int>(memberPieces.size())).first;
    if (it->second == static_cast<int>(memberPieces.size()))
    {
      memberPieces.emplace_back();
    }
    memberPieces[static_cast<std::size_t>(it->second)].push_back(k);
  }
  const std::size_t nm = memberPieces.size();
  std::vector<double> length(nm, 0.0), half(nm, 1.0);
  for (std::size_t m = 0; m < nm; ++m)
  {
    std::vector<int> all;
    for (int k : memberPieces[m])
    {
      length[m] += chainLength(skeleton, pieces[static_cast<std::size_t>(k)].pixels);
      all.insert(all.end(), pieces[static_cast<std::size_t>(k)].pixels.begin(), pieces[static_cast<std::size_t>(k)].pixels.end());
    }
    half[m] = halfWidth(all);
  }
  auto pieceMember = [&](int k) { return memberOf.at(members.find(k)); };
  // Where members meet, the one that runs through keeps the node (the longest
  // at a corner); the others stop at its surface.
  std::vector<std::vector<int>> seeds(nm);
  std::vector<char> dropped(cells, 0);
  for (const auto& [node, at] : ends)
  {
    std::vector<int> meeting;
    for (const auto& e : at)
    {
      meeting.push_back(pieceMember(e[0]));
    }
    std::sort(meeting.begin(), meeting.end());
    meeting.erase(std::unique(meeting.begin(), meeting.end()), meeting.end());
    if (meeting.size() < 2)
    {
      continue;
    }
    int keeper = -1;
    const auto tp = throughPieces.find(node);
    if (tp != throughPieces.end())
    {
      // The longest of the members that run through it.
      for (int k : tp->second)
      {
        const int m = pieceMember(k);
        if (keeper < 0 || length[static_cast<std::size_t>(m)] > length[static_cast<std::size_t>(keeper)])
        {
          keeper = m;
        }
      }
    }
    else
    {
      for (int m : meeting)
      {
        if (keeper < 0 || length[static_cast<std::size_t>(m)] > length[static_cast<std::size_t>(keeper)])
        {
          keeper = m;
        }
      }
    }
    // The node's centre: the end pixel of the keeper's piece there.
    int centre = -1;
    for (const auto& e : at)
    {
      if (pieceMember(e[0]) == keeper)
      {
        const Chain& c = pieces[static_cast<std::size_t>(e[0])];
        centre = e[1] == 0 ? c.pixels.front() : c.pixels.back();
        break;
      }
    }
    // The others' skeleton stops where it enters the keeper: within the
    // keeper's half width of the keeper's own skeleton, near the node.
    const double radius = edge[static_cast<std::size_t>(centre)] + 1.0;
    const double inside = half[static_cast<std::size_t>(keeper)] + 1.0;
    std::vector<int> keeperPixels;
    for (const auto& e : at)
    {
      if (pieceMember(e[0]) == keeper)
      {
        const auto& px = pieces[static_cast<std::size_t>(e[0])].pixels;
        keeperPixels.insert(keeperPixels.end(), px.begin(), px.end());
      }
    }
    for (const auto& e : at)
    {
      if (pieceMember(e[0]) == keeper)
      {
        continue;
      }
      for (int p : pieces[static_cast<std::size_t>(e[0])].pixels)
      {
        if (std::hypot(skeleton.u(p) - skeleton.u(centre), skeleton.v(p) - skeleton.v(centre)) >= radius + inside)
        {
          continue;
        }
        for (int q : keeperPixels)
        {
          if (std::hypot(skeleton.u(p) - skeleton.u(q), skeleton.v(p) - skeleton.v(q)) < inside)
          {
            dropped[static_cast<std::size_t>(p)] = 1;
            break;
          }
        }
      }
    }
  }
  // Members whose skeleton is shorter than three widths (a corner block, the
  // arc of a rounded corner, a knob) are no members:
  // their cells go to their neighbours.
  std::vector<int> kept;
  for (std::size_t m = 0; m < nm; ++m)
  {
    if (length[m] >= 3.0 * (2.0 * half[m]) && length[m] >= 6.0)
    {
      kept.push_back(static_cast<int>(m));
    }
  }
  // Two to sixteen members: more is a lattice, a grille or a carving, which
  // is made as one piece (or cut from a board), not joined from members.
  if (kept.size() < 2 || kept.size() > 16)
  {
    return none;
  }
  // Members have depth: a frame-shaped sheet of no thickness (one side of a
  // surface) is a sheet.
  std::vector<double> widths;
  for (int m : kept)
  {
    widths.push_back(2.0 * half[static_cast<std::size_t>(m)] * cell);
  }
  if (box.extent[2] < 0.1 * medianOf(widths))
  {
    return none;
  }
  // Every cell to the member nearest it through the plan (cells outside the
  // plan cost fifty times more to cross), by a multi-source Dijkstra.
  std::vector<int> label(cells, -1);
  std::vector<double> cost(cells, std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for (std::size_t j = 0; j < kept.size(); ++j)
  {
    for (int k : memberPieces[static_cast<std::size_t>(kept[j])])
    {
      for (int p : pieces[static_cast<std::size_t>(k)].pixels)
      {
        if (!dropped[static_cast<std::size_t>(p)] && cost[static_cast<std::size_t>(p)] > 0.0)
        {
          cost[static_cast<std::size_t>(p)] = 0.0;
          label[static_cast<std::size_t>(p)] = static_cast<int>(j);
          queue.push({ 0.0, p });
        }
      }
    }
  }
  while (!queue.empty())
  {
    const auto [d, p] = queue.top();
    queue.pop();
    if (d > cost[static_cast<std::size_t>(p)])
    {
      continue;
    }
    const int u = plan.u(p), v = plan.v(p);
    for (std::size_t k = 0; k < 8; ++k)
    {
      const int uu = u + stepU[k], vv = v + stepV[k];
      if (uu < 0 || vv < 0 || uu >= plan.width || vv >= plan.height)
      {
        continue;
      }
      const int q = plan.index(uu, vv);
      const double step = (k % 2 == 0 ? 1.0 : std::sqrt(2.0)) * (plan.on[static_cast<std::size_t>(q)] ? 1.0 : 50.0);
      if (d + step < cost[static_cast<std::size_t>(q)])
      {
        cost[static_cast<std::size_t>(q)] = d + step;
        label[static_cast<std::size_t>(q)] = label[static_cast<std::size_t>(p)];
        queue.push({ d + step, q });
      }
    }
  }
  std::vector<std::vector<int>> result(kept.size());
  for (int f = 0; f < nf; ++f)
  {
    const Eigen::Vector3d c = (part.vertices.row(part.faces(f, 0)) + part.vertices.row(part.faces(f, 1)) +
                                part.vertices.row(part.faces(f, 2)))
                                .transpose() /
      3.0;
    const int l = label[static_cast<std::size_t>(cellOf(c))];
    result[static_cast<std::size_t>(std::max(0, l))].push_back(f);
  }
  result.erase(std::remove_if(result.begin(), result.end(), [](const std::vector<int>& m) { return m.size() < 4; }),
    result.end());
  if (result.size() < 2)
  {
    return none;
  }
  return result;
}

std::vector<std::vector<int>> frameMembers(const Part& part)
{
  auto members = skeletonFrameMembers(part);
  return members.empty() ? solidFrameMembers(part) : members;
}
} // namespace mesh2fab
