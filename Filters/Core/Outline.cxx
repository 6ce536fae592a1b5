#include "Outline.h"

#include "OrientedBoxFit.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <numeric>
#include <unordered_map>

namespace mesh2fab
{
namespace
{

// A binary raster of (nx + 2) by (ny + 2) cells, a border of empty cells
// round the part's box.
struct Raster
{
  int nx = 0, ny = 0;
  double cell = 0.0;
  Eigen::Vector2d origin; // the centre of cell (0, 0)
  std::vector<std::uint8_t> value;

  int index(int i, int j) const { return j * (this->nx + 2) + i; }
  Eigen::Vector2d centre(int i, int j) const { return this->origin + this->cell * Eigen::Vector2d(i, j); }
};

// Every cell whose centre lies in a projected triangle (the faces of a flat
// part's sides cover its outline: every centre inside falls in one of them;
// its walls, seen edge-on, cover nothing).
void rasterise(Raster& raster, const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c)
{
  auto toGrid = [&](const Eigen::Vector2d& p) -> Eigen::Vector2d { return (p - raster.origin) / raster.cell; };
  const Eigen::Vector2d ga = toGrid(a), gb = toGrid(b), gc = toGrid(c);
  const double area = (gb - ga).x() * (gc - ga).y() - (gb - ga).y() * (gc - ga).x();
  if (!(std::abs(area) > 1e-12))
  {
    return;
  }
  const int i0 = std::max(1, static_cast<int>(std::floor(std::min({ ga.x(), gb.x(), gc.x() }))));
  const int i1 = std::min(raster.nx, static_cast<int>(std::ceil(std::max({ ga.x(), gb.x(), gc.x() }))));
  const int j0 = std::max(1, static_cast<int>(std::floor(std::min({ ga.y(), gb.y(), gc.y() }))));
  const int j1 = std::min(raster.ny, static_cast<int>(std::ceil(std::max({ ga.y(), gb.y(), gc.y() }))));
  const double eps = -1e-9 * std::abs(area);
  for (int j = j0; j <= j1; ++j)
  {
    for (int i = i0; i <= i1; ++i)
    {
      const Eigen::Vector2d p(i, j);
      auto edge = [&](const Eigen::Vector2d& u, const Eigen::Vector2d& v)
      { return ((v - u).x() * (p - u).y() - (v - u).y() * (p - u).x()) * (area > 0.0 ? 1.0 : -1.0); };
      if (edge(ga, gb) >= eps && edge(gb, gc) >= eps && edge(gc, ga) >= eps)
      {
        raster.value[static_cast<std::size_t>(raster.index(i, j))] = 1;
      }
    }
  }
}

// 4-connected pieces of cells of `value` (labels from 0; -1 elsewhere) and
// their sizes.
std::vector<int> pieces(const Raster& raster, std::uint8_t value, std::vector<int>& sizes)
{
  std::vector<int> label(raster.value.size(), -1);
  sizes.clear();
  std::deque<int> queue;
  const int width = raster.nx + 2;
  for (std::size_t start = 0; start < raster.value.size(); ++start)
  {
    if (raster.value[start] != value || label[start] >= 0)
    {
      continue;
    }
    const int id = static_cast<int>(sizes.size());
    sizes.push_back(0);
    label[start] = id;
    queue.push_back(static_cast<int>(start));
    while (!queue.empty())
    {
      const int c = queue.front();
      queue.pop_front();
      ++sizes.back();
      const int i = c % width, j = c / width;
      for (const auto& [di, dj] : { std::pair{ 1, 0 }, { -1, 0 }, { 0, 1 }, { 0, -1 } })
      {
        const int ni = i + di, nj = j + dj;
        if (ni < 0 || nj < 0 || ni >= width || nj >= raster.ny + 2)
        {
          continue;
        }
        const int n = raster.index(ni, nj);
        if (raster.value[static_cast<std::size_t>(n)] == value && label[static_cast<std::size_t>(n)] < 0)
        {
          label[static_cast<std::size_t>(n)] = id;
          queue.push_back(n);
        }
      }
    }
  }
  return label;
}

// The boundary of the filled cells by marching squares over the cell
// centres, inside on the left of every loop (outer boundaries counter-
// clockwise); diagonal neighbours are apart (4-connectivity), so loops never
// cross.
std::vector<std::vector<Eigen::Vector2d>> traceLoops(const Raster& raster)
{
  const int width = raster.nx + 2, height = raster.ny + 2;
  // Crossing points: on the edge between sample (i, j) and (i + 1, j) (key
  // 2 * index) or (i, j) and (i, j + 1) (key 2 * index + 1).
  auto point = [&](int key) -> Eigen::Vector2d
  {
    const int c = key / 2, i = c % width, j = c / width;
    return raster.centre(i, j) + 0.5 * raster.cell * (key % 2 == 0 ? Eigen::Vector2d(1, 0) : Eigen::Vector2d(0, 1));
  };
  std::unordered_map<int, int> next;
  auto in = [&](int i, int j) { return raster.value[static_cast<std::size_t>(raster.index(i, j))] != 0; };
  for (int j = 0; j + 1 < height; ++j)
  {
    for (int i = 0; i + 1 < width; ++i)
    {
      // Corners a (i, j), b (i+1, j), c (i+1, j+1), d (i, j+1); edges
      // bottom (a-b), right (b-c), top (d-c), left (a-d).
      const bool a = in(i, j), b = in(i + 1, j), c = in(i + 1, j + 1), d = in(i, j + 1);
      const int code = (a ? 1 : 0) | (b ? 2 : 0) | (c ? 4 : 0) | (d ? 8 : 0);
      if (code == 0 || code == 15)
      {
        continue;
      }
      const int bottom = 2 * raster.index(i, j), left = 2 * raster.index(i, j) + 1;
      const int top = 2 * raster.index(i, j + 1), right = 2 * raster.index(i + 1, j) + 1;
      std::vector<std::array<int, 2>> segments;
      segments.reserve(2);
      switch (code)
      {
        case 5: // a and c, apart
          segments.push_back({ { bottom, left } });
          segments.push_back({ { top, right } });
          break;
        case 10: // b and d, apart
          segments.push_back({ { right, bottom } });
          segments.push_back({ { left, top } });
          break;
        default:
        {
          std::vector<int> crossed;
          if (a != b) crossed.push_back(bottom);
          if (b != c) crossed.push_back(right);
          if (d != c) crossed.push_back(top);
          if (a != d) crossed.push_back(left);
          segments.push_back({ { crossed[0], crossed[1] } });
        }
      }
      const std::array<std::pair<Eigen::Vector2d, bool>, 4> corners = { { { raster.centre(i, j), a },
        { raster.centre(i + 1, j), b }, { raster.centre(i + 1, j + 1), c }, { raster.centre(i, j + 1), d } } };
      for (auto& s : segments)
      {
        // Oriented by the corner nearest its middle: inside on the left.
        const Eigen::Vector2d p = point(s[0]), q = point(s[1]), m = 0.5 * (p + q);
        std::size_t nearest = 0;
        for (std::size_t k = 1; k < 4; ++k)
        {
          if ((corners[k].first - m).squaredNorm() < (corners[nearest].first - m).squaredNorm() - 1e-12 * raster.cell * raster.cell)
          {
            nearest = k;
          }
        }
        const Eigen::Vector2d e = q - p, r = corners[nearest].first - p;
        const bool leftSide = e.x() * r.y() - e.y() * r.x() > 0.0;
        if (leftSide != corners[nearest].second)
        {
          std::swap(s[0], s[1]);
        }
        next[s[0]] = s[1];
      }
    }
  }
  std::vector<std::vector<Eigen::Vector2d>> loops;
  while (!next.empty())
  {
    const int start = next.begin()->first;
    std::vector<Eigen::Vector2d> loop;
    int key = start;
    while (true)
    {
      auto it = next.find(key);
      if (it == next.end())
      {
        break;
      }
      loop.push_back(point(key));
      key = it->second;
      next.erase(it);
      if (key == start)
      {
        break;
      }
    }
    if (key == start && loop.size() >= 3)
    {
      loops.push_back(std::move(loop));
    }
  }
  return loops;
}

double signedArea(const std::vector<Eigen::Vector2d>& loop)
{
  double area = 0.0;
  for (std::size_t k = 0; k < loop.size(); ++k)
  {
    const Eigen::Vector2d& p = loop[k];
    const Eigen::Vector2d& q = loop[(k + 1) % loop.size()];
    area += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * area;
}

// Douglas-Peucker on the open run first..last (inclusive) of a loop.
void simplifyRun(const std::vector<Eigen::Vector2d>& loop, std::size_t first, std::size_t last, double tolerance, std::vector<bool>& keep)
{
  const std::size_t n = loop.size();
  const Eigen::Vector2d& p = loop[first % n];
  const Eigen::Vector2d& q = loop[last % n];
  const Eigen::Vector2d d = q - p;
  const double length = d.norm();
  double worst = -1.0;
  std::size_t at = first;
  for (std::size_t k = first + 1; k < last; ++k)
  {
    const Eigen::Vector2d r = loop[k % n] - p;
    const double distance = length > 0.0 ? std::abs(d.x() * r.y() - d.y() * r.x()) / length : r.norm();
    if (distance > worst)
    {
      worst = distance;
      at = k;
    }
  }
  if (worst > tolerance)
  {
    keep[at % n] = true;
    simplifyRun(loop, first, at, tolerance, keep);
    simplifyRun(loop, at, last, tolerance, keep);
  }
}

std::vector<Eigen::Vector2d> simplified(const std::vector<Eigen::Vector2d>& loop, double tolerance)
{
  const std::size_t n = loop.size();
  // Split at the point farthest from the first, and from that one.
  std::size_t a = 0, b = 0;
  for (int round = 0; round < 2; ++round)
  {
    std::size_t far = a;
    for (std::size_t k = 0; k < n; ++k)
    {
      if ((loop[k] - loop[a]).squaredNorm() > (loop[far] - loop[a]).squaredNorm())
      {
        far = k;
      }
    }
    b = a;
    a = far;
  }
  if (a > b)
  {
    std::swap(a, b);
  }
  std::vector<bool> keep(n, false);
  keep[a] = keep[b] = true;
  simplifyRun(loop, a, b, tolerance, keep);
  simplifyRun(loop, b, a + n, tolerance, keep);
  std::vector<Eigen::Vector2d> out;
  for (std::size_t k = 0; k < n; ++k)
  {
    if (keep[k])
    {
      out.push_back(loop[k]);
    }
  }
  return out;
}

// The loops of the faces' plan (local: vertices in box coordinates) traced
// on a raster: the largest piece, its holes below the limit filled. Empty
// when the plan is several pieces of comparable size.
std::vector<std::vector<Eigen::Vector2d>> rasterOutline(const Eigen::MatrixX3d& local,
  const Eigen::MatrixX3i& faces,
  const OrientedBox& box,
  const OutlineOptions& options)
{
  const double longer = std::max(box.extent[0], box.extent[1]);
  Raster raster;
  raster.cell = longer / options.resolution;
  raster.nx = std::max(1, static_cast<int>(std::ceil(box.extent[0] / raster.cell)) + 1);
  raster.ny = std::max(1, static_cast<int>(std::ceil(box.extent[1] / raster.cell)) + 1);
  raster.origin = -0.5 * raster.cell * Eigen::Vector2d(raster.nx + 1, raster.ny + 1);
  raster.value.assign(static_cast<std::size_t>((raster.nx + 2) * (raster.ny + 2)), 0);
  for (Eigen::Index f = 0; f < faces.rows(); ++f)
  {
    auto at = [&](int k) -> Eigen::Vector2d
    {
      const int v = faces(f, k);
      return Eigen::Vector2d(local(v, 0), local(v, 1));
    };
    rasterise(raster, at(0), at(1), at(2));
  }
  // The largest piece alone; holes in it below the limit filled.
  std::vector<int> sizes;
  const std::vector<int> filled = pieces(raster, 1, sizes);
  if (sizes.empty())
  {
    return {};
  }
  const int largest = static_cast<int>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  // Several pieces (the slats of a top in one mesh) have no one outline.
  const double all = std::accumulate(sizes.begin(), sizes.end(), 0.0);
  if (sizes[static_cast<std::size_t>(largest)] < (1.0 - options.maximumRest) * all)
  {
    return {};
  }
  for (std::size_t c = 0; c < raster.value.size(); ++c)
  {
    raster.value[c] = filled[c] == largest ? 1 : 0;
  }
  const std::vector<int> empty = pieces(raster, 0, sizes);
  const int outside = empty[0]; // the border cell (0, 0)
  const double minimum = options.minimumHole *
    static_cast<double>(std::count(raster.value.begin(), raster.value.end(), std::uint8_t{ 1 }));
  for (std::size_t c = 0; c < raster.value.size(); ++c)
  {
    if (empty[c] >= 0 && empty[c] != outside && sizes[static_cast<std::size_t>(empty[c])] < minimum)
    {
      raster.value[c] = 1;
    }
  }
  return traceLoops(raster);
}

// A plan that covers its convex hull once (the faces seen from one side add
// up to the hull's area, to half a percent, and every corner is on the hull)
// is that hull, exactly and with
// no raster: a board's rectangle, a disc, a lone triangle. Empty otherwise.
std::vector<std::vector<Eigen::Vector2d>> convexOutline(const Eigen::MatrixX3d& local, const Eigen::MatrixX3i& faces)
{
  const PlanCover cover = planCover(local, faces, Eigen::Matrix3d::Identity(), 0.995);
  if (!cover.cornersOnHull || cover.faceArea > 1.005 * cover.hullArea)
  {
    return {};
  }
  return { cover.hull };
}

} // namespace

double outlineTolerance(double longerSide, const OutlineOptions& options)
{
  const double cell = longerSide / std::max(8, options.resolution);
  return std::max(1.5 * cell, options.tolerance * longerSide);
}

Outline partOutline(const Eigen::MatrixX3d& vertices,
  const Eigen::MatrixX3i& faces,
  const OrientedBox& box,
  const OutlineOptions& options)
{
  Outline outline;
  const double longer = std::max(box.extent[0], box.extent[1]);
  if (faces.rows() == 0 || !(longer > 0.0) || !(box.extent[1] > 0.0) || options.resolution < 8)
  {
    return outline;
  }
  const double tolerance = outlineTolerance(longer, options);
  const Eigen::MatrixX3d local = (vertices.rowwise() - box.center.transpose()) * box.axes;
  std::vector<std::vector<Eigen::Vector2d>> traced = convexOutline(local, faces);
  if (traced.empty())
  {
    traced = rasterOutline(local, faces, box, options);
  }
  for (const auto& loop : traced)
  {
    std::vector<Eigen::Vector2d> simple = simplified(loop, tolerance);
    if (options.grow != 0.0 && simple.size() >= 3)
    {
      // Each corner moved along the bisector of its two sides' outward
      // normals (inside is on the left), so that both sides move by grow.
      std::vector<Eigen::Vector2d> moved(simple.size());
      for (std::size_t k = 0; k < simple.size(); ++k)
      {
        const Eigen::Vector2d& prev = simple[(k + simple.size() - 1) % simple.size()];
        const Eigen::Vector2d& next = simple[(k + 1) % simple.size()];
        const Eigen::Vector2d e0 = (simple[k] - prev).normalized(), e1 = (next - simple[k]).normalized();
        const Eigen::Vector2d n0(e0.y(), -e0.x()), n1(e1.y(), -e1.x());
        Eigen::Vector2d bisector = n0 + n1;
        const double length = bisector.norm();
        bisector = length > 1e-9 ? Eigen::Vector2d(bisector / length) : n0;
        moved[k] = simple[k] + options.grow / std::max(0.5, bisector.dot(n0)) * bisector;
      }
      simple = std::move(moved);
    }
    const double area = signedArea(simple);
    if (simple.size() < 3 || (area > 0.0) != (signedArea(loop) > 0.0))
    {
      continue; // a sliver gone to nothing
    }
    outline.area += area;
    outline.loops.push_back(std::move(simple));
  }
  // The outer loop first.
  std::stable_sort(outline.loops.begin(), outline.loops.end(),
    [](const auto& l, const auto& r) { return signedArea(l) > signedArea(r); });
  if (outline.loops.empty() || !(signedArea(outline.loops[0]) > 0.0))
  {
    return Outline();
  }
  return outline;
}

bool extrudedOutline(const Outline& outline, const OrientedBox& box, double z0, double z1, TriangleMesh& mesh)
{
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  struct FaceInfo
  {
    int nesting = -1;
  };
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
  using Fbb = CGAL::Triangulation_face_base_with_info_2<FaceInfo, K>;
  using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbb>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
  using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;
  if (outline.loops.empty() || !(z1 > z0))
  {
    return false;
  }
  Cdt cdt;
  std::vector<Eigen::Vector2d> points;
  std::vector<std::pair<int, int>> sides;
  for (const auto& loop : outline.loops)
  {
    if (loop.size() < 3)
    {
      return false;
    }
    const int first = static_cast<int>(points.size());
    std::vector<Cdt::Vertex_handle> handles;
    for (const Eigen::Vector2d& p : loop)
    {
      const std::size_t before = cdt.number_of_vertices();
      Cdt::Vertex_handle v = cdt.insert(Cdt::Point(p.x(), p.y()));
      if (cdt.number_of_vertices() == before)
      {
        return false; // a point twice
      }
      v->info() = static_cast<int>(points.size());
      points.push_back(p);
      handles.push_back(v);
    }
    for (std::size_t k = 0; k < handles.size(); ++k)
    {
      cdt.insert_constraint(handles[k], handles[(k + 1) % handles.size()]);
      sides.push_back({ first + static_cast<int>(k), first + static_cast<int>((k + 1) % handles.size()) });
    }
  }
  // A crossing adds a vertex: the loops must stay apart.
  if (cdt.number_of_vertices() != points.size())
  {
    return false;
  }
  // Inside: an odd number of constrained edges crossed from the infinite face.
  std::deque<std::pair<Cdt::Face_handle, int>> queue{ { cdt.infinite_face(), 0 } };
  std::vector<std::pair<Cdt::Face_handle, int>> border;
  while (!queue.empty() || !border.empty())
  {
    if (queue.empty())
    {
      queue.push_back(border.back());
      border.pop_back();
    }
    auto [face, level] = queue.front();
    queue.pop_front();
    if (face->info().nesting >= 0)
    {
      continue;
    }
    face->info().nesting = level;
    for (int i = 0; i < 3; ++i)
    {
      Cdt::Face_handle n = face->neighbor(i);
      if (n->info().nesting >= 0)
      {
        continue;
      }
      if (cdt.is_constrained(Cdt::Edge(face, i)))
      {
        border.push_back({ n, level + 1 });
      }
      else
      {
        queue.push_back({ n, level });
      }
    }
  }
  const int n = static_cast<int>(points.size());
  std::vector<Eigen::Vector3i> triangles;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
  {
    if (f->info().nesting % 2 == 1)
    {
      const int a = f->vertex(0)->info(), b = f->vertex(1)->info(), c = f->vertex(2)->info();
      triangles.emplace_back(a + n, b + n, c + n); // the top, counter-clockwise seen from above
      triangles.emplace_back(a, c, b);             // the bottom
    }
  }
  if (triangles.empty())
  {
    return false;
  }
  for (const auto& [p, q] : sides)
  {
    // Inside on the left of p -> q: the wall faces right, outwards.
    triangles.emplace_back(p, q, q + n);
    triangles.emplace_back(p, q + n, p + n);
  }
  const bool mirrored = box.axes.determinant() < 0.0;
  mesh.vertices.resize(2 * n, 3);
  for (int k = 0; k < n; ++k)
  {
    const Eigen::Vector2d& p = points[static_cast<std::size_t>(k)];
    mesh.vertices.row(k) = (box.center + box.axes * Eigen::Vector3d(p.x(), p.y(), z0)).transpose();
    mesh.vertices.row(k + n) = (box.center + box.axes * Eigen::Vector3d(p.x(), p.y(), z1)).transpose();
  }
  mesh.faces.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    const Eigen::Vector3i& f = triangles[t];
    mesh.faces.row(static_cast<Eigen::Index>(t)) =
      mirrored ? Eigen::RowVector3i(f[0], f[2], f[1]) : Eigen::RowVector3i(f[0], f[1], f[2]);
  }
  return true;
}

} // namespace mesh2fab
