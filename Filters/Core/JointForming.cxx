// The one translation unit of CGAL's corefinement (heavy to compile).
#include "JointForming.h"
#include "Outline.h"

#include "DisjointSets.h"
#include "Geometry.h"
#include "Joints.h"
#include "OrientedBoxFit.h"
#include "Parallel.h"
#include "Primitives.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/intersection.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <Eigen/Geometry>

// Solids are measured on several threads (intersectionVolumes), and share
// the lazy exact kernel's numbers between them: CGAL makes those thread-safe
// (atomic counts, each exact value computed once under std::call_once) only
// where it knows of threads.
#ifndef CGAL_HAS_THREADS
#error "Mesh2Fab needs CGAL built with thread support (CGAL_HAS_THREADS)"
#endif

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <deque>
#include <future>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <random>
#include <set>

namespace mesh2fab
{

namespace
{

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
namespace PMP = CGAL::Polygon_mesh_processing;

// A part's triangles as a solid: coincident vertices merged, oriented to bound
// its volume. False with the reason when it is not one. The part's corners
// are doubles, so the checks (repair, orientation, self-intersection, the
// volume bounded) run in the kernel of exact predicates over doubles, whose
// answers on them are the exact kernel's, without its lazy rationals (two
// triangles of one box face are coplanar, a case where every filter fails
// and the exact kernel computes in rationals); only the solid found is made
// exact, for the Boolean operations.
bool toSolid(const Part& part, Mesh& mesh, std::string& reason)
{
  using Fast = CGAL::Exact_predicates_inexact_constructions_kernel;
  using FastMesh = CGAL::Surface_mesh<Fast::Point_3>;
  std::vector<Fast::Point_3> points;
  points.reserve(static_cast<std::size_t>(part.vertices.rows()));
  for (Eigen::Index v = 0; v < part.vertices.rows(); ++v)
  {
    points.emplace_back(part.vertices(v, 0), part.vertices(v, 1), part.vertices(v, 2));
  }
  std::vector<std::vector<std::size_t>> polygons;
  polygons.reserve(static_cast<std::size_t>(part.faces.rows()));
  for (Eigen::Index f = 0; f < part.faces.rows(); ++f)
  {
    polygons.push_back({ static_cast<std::size_t>(part.faces(f, 0)),
      static_cast<std::size_t>(part.faces(f, 1)),
      static_cast<std::size_t>(part.faces(f, 2)) });
  }
  PMP::repair_polygon_soup(points, polygons);
  if (polygons.empty())
  {
    reason = "has no triangles left after repair";
    return false;
  }
  if (!PMP::orient_polygon_soup(points, polygons))
  {
    reason = "is not manifold";
    return false;
  }
  FastMesh fast;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, fast);
  if (!CGAL::is_closed(fast))
  {
    reason = "is not closed";
    return false;
  }
  if (PMP::does_self_intersect(fast))
  {
    reason = "intersects itself";
    return false;
  }
  if (!PMP::does_bound_a_volume(fast))
  {
    reason = "does not bound a volume";
    return false;
  }
  PMP::orient_to_bound_a_volume(fast);
  // The same vertices and faces, in the same order, in the exact kernel.
  mesh.clear();
  mesh.reserve(fast.number_of_vertices(), fast.number_of_edges(), fast.number_of_faces());
  std::vector<Mesh::Vertex_index> vertex(fast.num_vertices());
  for (const auto v : fast.vertices())
  {
    const Fast::Point_3& p = fast.point(v);
    vertex[static_cast<std::size_t>(v)] = mesh.add_vertex(Point(p.x(), p.y(), p.z()));
  }
  for (const auto f : fast.faces())
  {
    std::vector<Mesh::Vertex_index> corners;
    for (const auto v : CGAL::vertices_around_face(fast.halfedge(f), fast))
    {
      corners.push_back(vertex[static_cast<std::size_t>(v)]);
    }
    if (mesh.add_face(corners) == Mesh::null_face())
    {
      reason = "is not manifold";
      return false;
    }
  }
  return true;
}

AlignedBox meshBox(const Mesh& mesh)
{
  AlignedBox extent;
  for (const auto v : mesh.vertices())
  {
    const Point& p = mesh.point(v);
    extent.extend(Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())));
  }
  return extent;
}

// The mesh rebuilt in a canonical order: its vertices by position (the
// nearest doubles, the exact points where those tie), each face from its
// first vertex in that order, the faces sorted, and the halfedges as adding
// the faces in that order makes them. The exact points are kept. CGAL's
// corefinement builds its output in an order that follows the addresses its
// containers were given, and its next corefinement of that output finds
// the intersections in the order of the output's elements: where four
// points are cocircular, that order chose the diagonal, so a run on a heap
// laid out otherwise (another thread's allocations, address-space
// randomisation) formed other triangles, and could take other decisions on
// them. Every result of a Boolean operation here passes through this, so
// the next one starts from the same mesh whatever the heap, and its points
// are exact, so that their doubles (here, in the parts, in the files) are
// the same whichever thread asked for them first. A mesh whose
// faces cannot be added back one by one (a vertex where two solids meet at
// a point) is left as it is.
void canonicalize(Mesh& mesh)
{
  std::vector<Mesh::Vertex_index> vertices(mesh.vertices().begin(), mesh.vertices().end());
  std::vector<std::array<double, 3>> near(mesh.num_vertices());
  for (const auto v : vertices)
  {
    // Exact first: a lazy number's double is refined once its exact value
    // is known, which another thread may have made it compute; the exact
    // value's double is the same whenever it is read.
    const Point& p = mesh.point(v);
    CGAL::exact(p);
    near[v.idx()] = { { CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()) } };
  }
  std::sort(vertices.begin(), vertices.end(),
    [&](Mesh::Vertex_index a, Mesh::Vertex_index b)
    {
      if (near[a.idx()] != near[b.idx()])
      {
        return near[a.idx()] < near[b.idx()];
      }
      return CGAL::compare_xyz(mesh.point(a), mesh.point(b)) == CGAL::SMALLER;
    });
  std::vector<int> rank(mesh.num_vertices(), -1);
  for (std::size_t r = 0; r < vertices.size(); ++r)
  {
    rank[vertices[r].idx()] = static_cast<int>(r);
  }
  std::vector<std::vector<int>> faces;
  faces.reserve(mesh.number_of_faces());
  for (const auto f : mesh.faces())
  {
    std::vector<int> corners;
    for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
    {
      corners.push_back(rank[v.idx()]);
    }
    std::rotate(corners.begin(), std::min_element(corners.begin(), corners.end()), corners.end());
    faces.push_back(std::move(corners));
  }
  std::sort(faces.begin(), faces.end());
  Mesh out;
  out.reserve(static_cast<Mesh::size_type>(vertices.size()), static_cast<Mesh::size_type>(mesh.number_of_edges()),
    static_cast<Mesh::size_type>(faces.size()));
  std::vector<Mesh::Vertex_index> added;
  added.reserve(vertices.size());
  for (const auto v : vertices)
  {
    added.push_back(out.add_vertex(mesh.point(v)));
  }
  std::vector<Mesh::Vertex_index> corners;
  for (const auto& face : faces)
  {
    corners.clear();
    for (const int r : face)
    {
      corners.push_back(added[static_cast<std::size_t>(r)]);
    }
    if (out.add_face(corners) == Mesh::null_face())
    {
      return;
    }
  }
  mesh = std::move(out);
}

// CGAL's Boolean operations, their results in canonical order.
bool difference(Mesh& a, Mesh& b, Mesh& out)
{
  const bool done = PMP::corefine_and_compute_difference(a, b, out);
  canonicalize(out);
  return done;
}

bool unite(Mesh& a, Mesh& b, Mesh& out)
{
  const bool done = PMP::corefine_and_compute_union(a, b, out);
  canonicalize(out);
  return done;
}

bool intersect(Mesh& a, Mesh& b, Mesh& out)
{
  const bool done = PMP::corefine_and_compute_intersection(a, b, out);
  canonicalize(out);
  return done;
}

void toPart(const Mesh& mesh, Part& part)
{
  // In a canonical order (vertices by position, each face from its first
  // vertex in that order, faces sorted): corefinement's own order follows
  // the memory its containers were given, so a run would not repeat the last
  // one's files byte for byte.
  std::vector<std::array<double, 3>> points;
  std::map<Mesh::Vertex_index, int> index;
  for (const auto vertex : mesh.vertices())
  {
    const Point& p = mesh.point(vertex);
    index[vertex] = static_cast<int>(points.size());
    points.push_back({ { CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()) } });
  }
  std::vector<int> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return points[static_cast<std::size_t>(a)] < points[static_cast<std::size_t>(b)]; });
  std::vector<int> rank(points.size());
  part.vertices.resize(static_cast<Eigen::Index>(points.size()), 3);
  for (std::size_t r = 0; r < order.size(); ++r)
  {
    rank[static_cast<std::size_t>(order[r])] = static_cast<int>(r);
    const auto& p = points[static_cast<std::size_t>(order[r])];
    part.vertices.row(static_cast<Eigen::Index>(r)) << p[0], p[1], p[2];
  }
  std::vector<std::array<int, 3>> faces;
  faces.reserve(mesh.number_of_faces());
  for (const auto face : mesh.faces())
  {
    std::array<int, 3> corners{ { 0, 0, 0 } };
    int k = 0;
    for (const auto vertex : CGAL::vertices_around_face(mesh.halfedge(face), mesh))
    {
      if (k < 3)
      {
        corners[static_cast<std::size_t>(k)] = rank[static_cast<std::size_t>(index[vertex])];
      }
      ++k;
    }
    std::rotate(corners.begin(), std::min_element(corners.begin(), corners.end()), corners.end());
    faces.push_back(corners);
  }
  std::sort(faces.begin(), faces.end());
  part.faces.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    part.faces.row(static_cast<Eigen::Index>(f)) << faces[f][0], faces[f][1], faces[f][2];
  }
}

// Whether the exact solid stays one once its points are rounded to doubles, as
// the model stores them (corefinement can put points closer than a double
// resolves).
bool solidOnceRounded(const Mesh& mesh, std::string& reason)
{
  Part rounded;
  toPart(mesh, rounded);
  Mesh again;
  return toSolid(rounded, again, reason);
}

// The solid grown by `distance` on every side of its box: scaled about the
// box's centre along its axes (exactly, in the solid's kernel).
Mesh inflated(const Mesh& mesh, const OrientedBox& box, double distance)
{
  Eigen::Vector3d factor;
  for (int k = 0; k < 3; ++k)
  {
    factor[k] = box.extent[k] > 0.0 ? 1.0 + 2.0 * distance / box.extent[k] : 1.0;
  }
  const Eigen::Matrix3d m = box.axes * factor.asDiagonal() * box.axes.transpose();
  const Eigen::Vector3d t = box.center - m * box.center;
  const CGAL::Aff_transformation_3<Kernel> map(m(0, 0), m(0, 1), m(0, 2), t.x(), m(1, 0), m(1, 1), m(1, 2), t.y(),
    m(2, 0), m(2, 1), m(2, 2), t.z());
  Mesh out = mesh;
  for (const auto v : out.vertices())
  {
    out.point(v) = map.transform(out.point(v));
  }
  return out;
}

// A box mesh: `size` along the columns of `axes`, centred at `center`.
Mesh boxMesh(const Eigen::Vector3d& center,
  const Eigen::Matrix3d& axes,
  const Eigen::Vector3d& size)
{
  Eigen::Affine3d pose = Eigen::Affine3d::Identity();
  pose.linear() = axes;
  pose.translation() = center;
  Part part;
  const TriangleMesh box = transformed(makeBox(size), pose);
  part.vertices = box.vertices;
  part.faces = box.faces;
  Mesh mesh;
  std::string reason;
  toSolid(part, mesh, reason);
  return mesh;
}

// The volume enclosed, from the corners' double approximations. PMP::volume
// sums exact lazy numbers, and reading their sum as a double makes CGAL
// evaluate the whole sum in rationals wherever the interval is wide (a
// corefined solid, faces that cancel): most of the forming stage's time for
// figures that are compared to a tolerance of a fraction of a percent.
double volumeOf(const Mesh& mesh)
{
  if (mesh.is_empty())
  {
    return 0.0;
  }
  // The middle of each coordinate's interval: to_double would refine a
  // coordinate near zero exactly, to_interval never does.
  auto middle = [](const Kernel::FT& x) {
    const std::pair<double, double> i = CGAL::to_interval(x);
    return 0.5 * (i.first + i.second);
  };
  auto approx = [&](Mesh::Vertex_index v) {
    const Point& p = mesh.point(v);
    return Eigen::Vector3d(middle(p.x()), middle(p.y()), middle(p.z()));
  };
  // The same sum whatever the order of the mesh's elements (a Boolean result
  // that canonicalize could not rebuild keeps the order of corefinement,
  // which follows heap addresses): from the lowest corner, each face from
  // its lowest corner, the faces' terms added in ascending order.
  auto lower = [](const Eigen::Vector3d& p, const Eigen::Vector3d& q)
  { return std::lexicographical_compare(p.data(), p.data() + 3, q.data(), q.data() + 3); };
  Eigen::Vector3d origin = approx(*mesh.vertices().begin());
  for (const auto v : mesh.vertices())
  {
    const Eigen::Vector3d p = approx(v);
    if (lower(p, origin))
    {
      origin = p;
    }
  }
  std::vector<double> terms;
  terms.reserve(mesh.number_of_faces());
  for (const auto f : mesh.faces())
  {
    std::array<Eigen::Vector3d, 3> corner;
    int k = 0;
    for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
    {
      if (k < 3)
      {
        corner[static_cast<std::size_t>(k)] = approx(v) - origin;
      }
      ++k;
    }
    if (k == 3)
    {
      const auto first = std::min_element(corner.begin(), corner.end(), lower);
      std::rotate(corner.begin(), first, corner.end());
      terms.push_back(corner[0].dot(corner[1].cross(corner[2])));
    }
  }
  std::sort(terms.begin(), terms.end());
  const double sixfold = std::accumulate(terms.begin(), terms.end(), 0.0);
  return std::abs(sixfold) / 6.0;
}

// A solid in double precision with a search tree, and points spread over its
// surface: a quick test of whether two solids overlap (some surface point of
// one lies inside the other, farther than a margin from its surface), before
// the exact corefinement. Where two solids' interiors overlap, each one's
// surface enters the other (or one holds the other whole), so the test misses
// only overlaps thinner than the margin or smaller than the samples' spacing.
class Probe
{
public:
  using Fast = CGAL::Exact_predicates_inexact_constructions_kernel;
  using FastMesh = CGAL::Surface_mesh<Fast::Point_3>;
  using Tree = CGAL::AABB_tree<
    CGAL::AABB_traits<Fast, CGAL::AABB_face_graph_triangle_primitive<FastMesh>>>;

  Probe(const Mesh& solid, int samples)
  {
    std::map<Mesh::Vertex_index, FastMesh::Vertex_index> map;
    for (const auto v : solid.vertices())
    {
      const Point& p = solid.point(v);
      map[v] = this->Surface.add_vertex(
        Fast::Point_3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())));
      this->Samples.push_back(this->Surface.point(map[v]));
    }
    std::vector<double> areas;
    std::vector<std::array<Fast::Point_3, 3>> triangles;
    for (const auto f : solid.faces())
    {
      std::vector<FastMesh::Vertex_index> corners;
      for (const auto v : CGAL::vertices_around_face(solid.halfedge(f), solid))
      {
        corners.push_back(map[v]);
      }
      if (corners.size() != 3)
      {
        continue;
      }
      this->Surface.add_face(corners[0], corners[1], corners[2]);
      const std::array<Fast::Point_3, 3> t{ this->Surface.point(corners[0]),
        this->Surface.point(corners[1]), this->Surface.point(corners[2]) };
      areas.push_back(std::sqrt(CGAL::to_double(CGAL::squared_area(t[0], t[1], t[2]))));
      triangles.push_back(t);
      this->Samples.push_back(CGAL::centroid(t[0], t[1], t[2]));
    }
    if (!areas.empty() && samples > 0)
    {
      std::mt19937 generator(7);
      std::discrete_distribution<std::size_t> pick(areas.begin(), areas.end());
      std::uniform_real_distribution<double> unit(0.0, 1.0);
      for (int k = 0; k < samples; ++k)
      {
        const auto& t = triangles[pick(generator)];
        double u = unit(generator), v = unit(generator);
        if (u + v > 1.0)
        {
          u = 1.0 - u;
          v = 1.0 - v;
        }
        this->Samples.push_back(t[0] + u * (t[1] - t[0]) + v * (t[2] - t[0]));
      }
    }
    this->Search = std::make_unique<Tree>(
      faces(this->Surface).first, faces(this->Surface).second, this->Surface);
    this->Search->accelerate_distance_queries();
  }

  // Whether some surface point of `other` lies inside this solid, more than
  // `margin` from its surface.
  bool holdsSomeOf(const Probe& other, double margin) const
  {
    const CGAL::Bbox_3 box = this->Search->bbox();
    for (const auto& p : other.Samples)
    {
      if (p.x() <= box.xmin() || p.x() >= box.xmax() || p.y() <= box.ymin() ||
        p.y() >= box.ymax() || p.z() <= box.zmin() || p.z() >= box.zmax())
      {
        continue;
      }
      if (this->Search->squared_distance(p) > margin * margin && this->encloses(p))
      {
        return true;
      }
    }
    return false;
  }

  // Whether a point lies inside the solid.
  bool contains(const Eigen::Vector3d& p) const
  {
    return this->encloses(Fast::Point_3(p.x(), p.y(), p.z()));
  }

private:
  // Ray parity along three fixed skew directions, by majority: a ray through
  // an edge or vertex can miscount, three seldom all do (and the time is
  // bounded, unlike a search for a ray that hits no edge).
  bool encloses(const Fast::Point_3& p) const
  {
    static const std::array<Fast::Vector_3, 3> directions{ Fast::Vector_3(0.5773, 0.6193, 0.5321),
      Fast::Vector_3(-0.7071, 0.3001, 0.6403), Fast::Vector_3(0.2113, -0.8914, 0.4009) };
    // The direction as long as the solid is wide: a unit vector added to a
    // point of a model drawn 2^100 units wide would vanish in rounding.
    const CGAL::Bbox_3 box = this->Search->bbox();
    const double size = std::max({ box.xmax() - box.xmin(), box.ymax() - box.ymin(), box.zmax() - box.zmin() });
    const double length = size > 0.0 && std::isfinite(size) ? size : 1.0;
    int odd = 0;
    for (const auto& d : directions)
    {
      odd += this->Search->number_of_intersected_primitives(Fast::Ray_3(p, length * d)) % 2;
    }
    return odd >= 2;
  }

  FastMesh Surface;
  std::vector<Fast::Point_3> Samples;
  std::unique_ptr<Tree> Search;
};

// Whether two oriented boxes come closer than `gap` (or overlap), by
// separating axes.
bool boxesMeet(const OrientedBox& a, const OrientedBox& b, double gap)
{
  std::vector<Eigen::Vector3d> axes;
  for (int i = 0; i < 3; ++i)
  {
    axes.push_back(a.axes.col(i));
    axes.push_back(b.axes.col(i));
    for (int j = 0; j < 3; ++j)
    {
      const Eigen::Vector3d c = a.axes.col(i).cross(b.axes.col(j));
      if (c.norm() > 1e-9)
      {
        axes.push_back(c.normalized());
      }
    }
  }
  const Eigen::Vector3d d = b.center - a.center;
  for (const Eigen::Vector3d& u : axes)
  {
    double ra = 0.0, rb = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      ra += 0.5 * a.extent[k] * std::abs(a.axes.col(k).dot(u));
      rb += 0.5 * b.extent[k] * std::abs(b.axes.col(k).dot(u));
    }
    if (std::abs(d.dot(u)) >= ra + rb + gap)
    {
      return false;
    }
  }
  return true;
}

// The box of `points` along the axes of `box` (its centre and sides refitted),
// re-ordered by extent.
OrientedBox refitBox(const OrientedBox& box, const Eigen::MatrixX3d& points)
{
  if (points.rows() == 0)
  {
    return box;
  }
  const Eigen::MatrixX3d local = points * box.axes;
  const Eigen::RowVector3d lo = local.colwise().minCoeff(), hi = local.colwise().maxCoeff();
  OrientedBox out = box;
  out.extent = (hi - lo).transpose();
  out.center = box.axes * (0.5 * (lo + hi)).transpose();
  return canonicalBox(out);
}

// A convex polygon, given in the plane of unit axes (u, v) through `origin`,
// extruded along unit axis w from w0 to w1: a solid.
Mesh prismMesh(const Eigen::Vector3d& origin,
  const Eigen::Vector3d& u,
  const Eigen::Vector3d& v,
  const Eigen::Vector3d& w,
  const std::vector<Eigen::Vector2d>& polygon,
  double w0,
  double w1)
{
  const int m = static_cast<int>(polygon.size());
  Part part;
  part.vertices.resize(2 * m, 3);
  for (int k = 0; k < m; ++k)
  {
    const Eigen::Vector3d p = origin + polygon[static_cast<std::size_t>(k)].x() * u +
      polygon[static_cast<std::size_t>(k)].y() * v;
    part.vertices.row(k) = (p + w0 * w).transpose();
    part.vertices.row(m + k) = (p + w1 * w).transpose();
  }
  part.faces.resize(2 * (m - 2) + 2 * m, 3);
  int f = 0;
  for (int k = 1; k + 1 < m; ++k)
  {
    part.faces.row(f++) << 0, k + 1, k;
    part.faces.row(f++) << m, m + k, m + k + 1;
  }
  for (int k = 0; k < m; ++k)
  {
    const int next = (k + 1) % m;
    part.faces.row(f++) << k, next, m + next;
    part.faces.row(f++) << k, m + next, m + k;
  }
  Mesh mesh;
  std::string reason;
  toSolid(part, mesh, reason);
  return mesh;
}

// A trapezoid in the (a, s) plane, symmetric about s = centre: half-width
// h0 at a = a0 growing linearly to h1 at a = a1.
std::vector<Eigen::Vector2d> trapezoid(double a0, double a1, double centre, double h0, double h1)
{
  return { { a0, centre - h0 }, { a1, centre - h1 }, { a1, centre + h1 }, { a0, centre + h0 } };
}

// A round solid (16 sides) of `radius` along unit `axis` from `from` to
// `from + length axis`; `side` is a unit direction normal to the axis.
Mesh cylinderMesh(const Eigen::Vector3d& from,
  const Eigen::Vector3d& axis,
  const Eigen::Vector3d& side,
  double radius,
  double length)
{
  Eigen::Affine3d pose = Eigen::Affine3d::Identity();
  pose.linear().col(0) = side;
  pose.linear().col(1) = axis.cross(side);
  pose.linear().col(2) = axis;
  pose.translation() = from;
  const TriangleMesh cylinder = transformed(makeCylinder(radius, length, 16), pose);
  Part part;
  part.vertices = cylinder.vertices;
  part.faces = cylinder.faces;
  Mesh mesh;
  std::string reason;
  toSolid(part, mesh, reason);
  return mesh;
}

// The frame of a joint at the end part's end: a along it into the face part,
// w along its width, n = a x w; `shoulder` the centre of its end face.
struct EndFrame
{
  Eigen::Vector3d a, w, n, shoulder;
  double length = 0.0, width = 0.0, thickness = 0.0; // the end part's sides
  double through = 0.0; // from the shoulder to the face part's far side, along a
  double depth = 0.0;   // the face part's size along a
};

EndFrame endFrame(const Model& model, const Contact& contact, int end, int face)
{
  const OrientedBox& e = model.parts[static_cast<std::size_t>(end)].box;
  const OrientedBox& f = model.parts[static_cast<std::size_t>(face)].box;
  EndFrame frame;
  const double side = (contact.point - e.center).dot(e.axes.col(0)) >= 0.0 ? 1.0 : -1.0;
  frame.a = side * e.axes.col(0);
  frame.w = e.axes.col(1);
  frame.n = frame.a.cross(frame.w);
  frame.length = e.extent[0];
  frame.width = e.extent[1];
  frame.thickness = e.extent[2];
  frame.shoulder = e.center + 0.5 * e.extent[0] * frame.a;
  frame.depth = chordAlong(f, frame.a);
  frame.through = (f.center - frame.shoulder).dot(frame.a) + 0.5 * frame.depth;
  return frame;
}

// The outward normal of the face of `box` nearest `point`, and the box's size
// along it.
Eigen::Vector3d nearestFaceNormal(const OrientedBox& box,
  const Eigen::Vector3d& point,
  double& size)
{
  int best = 0;
  double bestValue = -1.0;
  double sign = 1.0;
  for (int k = 0; k < 3; ++k)
  {
    const double half = std::max(0.5 * box.extent[k], 1e-300);
    const double s = (point - box.center).dot(box.axes.col(k)) / half;
    if (std::abs(s) > bestValue)
    {
      bestValue = std::abs(s);
      best = k;
      sign = s >= 0.0 ? 1.0 : -1.0;
    }
  }
  size = box.extent[best];
  return sign * box.axes.col(best);
}

// The outward normal of the face of `box` that `other` lies against at
// `point`, and the box's size along it: of `other`'s surface near the point,
// the samples that touch the box's surface each vote for the face they lie
// on. The face nearest the point alone is not enough: a stretcher that meets a
// long leg near its foot is nearer the leg's end face than its side in the
// box's own proportions, and a fastener there would run the length of the leg.
Eigen::Vector3d contactFaceNormal(const OrientedBox& box,
  const Part& other,
  const Eigen::Vector3d& point,
  double& size)
{
  const double radius = 2.0 * std::max(box.extent[1], other.box.extent[1]);
  const double band = 0.25 * std::min(box.extent[2], other.box.extent[2]);
  std::mt19937_64 generator(11);
  std::array<int, 6> votes{};
  int count = 0;
  for (const SurfaceSample& sample : sampleSurfaceBySpacing(other.vertices,
         other.faces,
         std::max(band, radius / 40.0),
         20000,
         generator))
  {
    if ((sample.position - point).norm() > radius)
    {
      continue;
    }
    const Eigen::Vector3d local = box.axes.transpose() * (sample.position - box.center);
    int face = 0;
    double outside = -std::numeric_limits<double>::infinity();
    for (int k = 0; k < 6; ++k)
    {
      const double d = (k % 2 == 0 ? 1.0 : -1.0) * local[k / 2] - 0.5 * box.extent[k / 2];
      if (d > outside)
      {
        outside = d;
        face = k;
      }
    }
    if (std::abs(outside) <= band)
    {
      ++votes[static_cast<std::size_t>(face)];
      ++count;
    }
  }
  if (count == 0)
  {
    return nearestFaceNormal(box, point, size);
  }
  const auto best =
    static_cast<int>(std::max_element(votes.begin(), votes.end()) - votes.begin());
  size = box.extent[best / 2];
  return (best % 2 == 0 ? 1.0 : -1.0) * box.axes.col(best / 2);
}

// The frame of a joint across the face part's face nearest the contact (for
// parts that meet side to face, not end to face): a = into the face part along
// the face's inward normal, w = the end part's long axis laid on the face, the
// shoulder the middle of where the two parts overlap on the face; the width
// and thickness are the overlap's sides.
EndFrame faceFrame(const Model& model, const Contact& contact, int end, int face)
{
  const OrientedBox& e = model.parts[static_cast<std::size_t>(end)].box;
  const OrientedBox& f = model.parts[static_cast<std::size_t>(face)].box;
  double faceSize = 0.0;
  const Eigen::Vector3d normal =
    contactFaceNormal(f, model.parts[static_cast<std::size_t>(end)], contact.point, faceSize);
  EndFrame frame;
  frame.a = -normal;
  Eigen::Vector3d w = e.axes.col(0) - e.axes.col(0).dot(frame.a) * frame.a;
  if (w.norm() < 0.1)
  {
    w = e.axes.col(1) - e.axes.col(1).dot(frame.a) * frame.a;
  }
  frame.w = w.normalized();
  frame.n = frame.a.cross(frame.w);
  // The overlap of the two boxes along w and n.
  auto overlap = [&](const Eigen::Vector3d& u, double& middle)
  {
    const double ec = e.center.dot(u), eh = 0.5 * sizeAlong(e, u);
    const double fc = f.center.dot(u), fh = 0.5 * sizeAlong(f, u);
    const double lo = std::max(ec - eh, fc - fh), hi = std::min(ec + eh, fc + fh);
    middle = 0.5 * (lo + hi);
    return std::max(0.0, hi - lo);
  };
  double mw = 0.0, mn = 0.0;
  frame.width = overlap(frame.w, mw);
  frame.thickness = overlap(frame.n, mn);
  if (frame.width < frame.thickness)
  {
    std::swap(frame.width, frame.thickness);
    std::swap(mw, mn);
    // w' = n, n' = a x w' = -w: the frame stays right-handed.
    frame.w = -frame.w;
    std::swap(frame.w, frame.n);
    mn = -mn;
  }
  const double faceLevel = f.center.dot(normal) + 0.5 * faceSize;
  frame.shoulder = mw * frame.w + mn * frame.n + faceLevel * normal;
  frame.length = sizeAlong(e, frame.a);
  frame.depth = faceSize;
  frame.through = faceSize;
  return frame;
}

// A stock dowel's diameter (model units): the standard size nearest
// `diameter`, no more than half of `thickness`; 0 where no standard size
// fits (parts too thin for stock dowels).
double stockDowelDiameter(double diameter, double thickness, double millimetresPerUnit)
{
  static const double standard[] = { 4.0, 5.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0, 20.0, 25.0 };
  const double wanted = diameter * millimetresPerUnit;
  const double most = 0.5 * thickness * millimetresPerUnit;
  double best = -1.0;
  for (double size : standard)
  {
    if (size <= most && (best < 0.0 || std::abs(size - wanted) < std::abs(best - wanted)))
    {
      best = size;
    }
  }
  return best > 0.0 ? best / millimetresPerUnit : 0.0;
}

// The longest fastener of a kind one buys for furniture, in millimetres:
// wood screws to 120 (6 x 120), bolts to 200 (M8 x 200, through a leg and a
// rail), blind rivets to 30.
double fastenerLength(JointKind kind)
{
  switch (kind)
  {
    case JointKind::Screw:
      return 120.0;
    case JointKind::Bolt:
      return 200.0;
    default:
      return 30.0;
  }
}

// Loops (or open chains) where the plane (point, normal) cuts a part's
// triangles.
std::vector<std::vector<Eigen::Vector3d>> sectionChains(const Part& part,
  const Eigen::Vector3d& point,
  const Eigen::Vector3d& normal,
  std::vector<bool>& closed)
{
  const double scale = std::max(part.box.diagonal(), 1e-300);
  const double tolerance = 1e-9 * scale;
  auto key = [&](const Eigen::Vector3d& p)
  {
    return std::array<long long, 3>{ { std::llround(p.x() / tolerance),
      std::llround(p.y() / tolerance),
      std::llround(p.z() / tolerance) } };
  };
  auto distance = [&](Eigen::Index v)
  {
    const double d = (part.vertices.row(v).transpose() - point).dot(normal);
    return d == 0.0 ? tolerance * 1e-3 : d; // on the plane counts as above
  };
  // The crossing on an edge, computed the same way from both of its triangles
  // (from its lexicographically smaller end).
  auto crossing = [&](Eigen::Index i, Eigen::Index j)
  {
    const Eigen::Vector3d pi = part.vertices.row(i).transpose();
    const Eigen::Vector3d pj = part.vertices.row(j).transpose();
    if (std::lexicographical_compare(pj.data(), pj.data() + 3, pi.data(), pi.data() + 3))
    {
      std::swap(i, j);
    }
    const double di = distance(i), dj = distance(j);
    const double t = di / (di - dj);
    return Eigen::Vector3d(part.vertices.row(i).transpose() +
      t * (part.vertices.row(j) - part.vertices.row(i)).transpose());
  };
  std::vector<std::array<Eigen::Vector3d, 2>> segments;
  for (Eigen::Index f = 0; f < part.faces.rows(); ++f)
  {
    std::vector<Eigen::Vector3d> ends;
    for (int k = 0; k < 3; ++k)
    {
      const Eigen::Index i = part.faces(f, k), j = part.faces(f, (k + 1) % 3);
      if ((distance(i) > 0.0) != (distance(j) > 0.0))
      {
        ends.push_back(crossing(i, j));
      }
    }
    if (ends.size() == 2 && (ends[0] - ends[1]).norm() > tolerance)
    {
      segments.push_back({ { ends[0], ends[1] } });
    }
  }
  std::map<std::array<long long, 3>, std::vector<std::size_t>> at;
  for (std::size_t s = 0; s < segments.size(); ++s)
  {
    at[key(segments[s][0])].push_back(s);
    at[key(segments[s][1])].push_back(s);
  }
  std::vector<bool> used(segments.size(), false);
  std::vector<std::vector<Eigen::Vector3d>> chains;
  closed.clear();
  for (std::size_t first = 0; first < segments.size(); ++first)
  {
    if (used[first])
    {
      continue;
    }
    used[first] = true;
    std::deque<Eigen::Vector3d> chain{ segments[first][0], segments[first][1] };
    // Grows the chain at its back (forward) or front until no unused segment continues it.
    auto grow = [&](bool forward)
    {
      for (;;)
      {
        const Eigen::Vector3d tip = forward ? chain.back() : chain.front();
        bool grew = false;
        for (std::size_t s : at[key(tip)])
        {
          if (used[s])
          {
            continue;
          }
          used[s] = true;
          const bool firstEnd = key(segments[s][0]) == key(tip);
          const Eigen::Vector3d next = firstEnd ? segments[s][1] : segments[s][0];
          forward ? chain.push_back(next) : chain.push_front(next);
          grew = true;
          break;
        }
        if (!grew)
        {
          return;
        }
      }
    };
    grow(true);
    const bool loop = chain.size() > 3 && key(chain.front()) == key(chain.back());
    if (loop)
    {
      chain.pop_back();
    }
    else
    {
      grow(false);
    }
    chains.emplace_back(chain.begin(), chain.end());
    closed.push_back(loop);
  }
  return chains;
}

double chainLength(const std::vector<Eigen::Vector3d>& chain, bool closed)
{
  double length = 0.0;
  for (std::size_t k = 1; k < chain.size(); ++k)
  {
    length += (chain[k] - chain[k - 1]).norm();
  }
  return closed && chain.size() > 2 ? length + (chain.front() - chain.back()).norm() : length;
}

double distanceToChain(const std::vector<Eigen::Vector3d>& chain, const Eigen::Vector3d& p)
{
  double best = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& q : chain)
  {
    best = std::min(best, (q - p).norm());
  }
  return best;
}

} // namespace

bool isSolid(const Part& part, std::string& reason)
{
  Mesh mesh;
  return toSolid(part, mesh, reason);
}

bool unitePieces(Part& part, std::string& reason)
{
  Mesh whole;
  if (toSolid(part, whole, reason))
  {
    return true;
  }
  // Its pieces: faces joined across edges that two faces share (vertices
  // at the same position are one), so that pieces that only touch along an
  // edge or at a corner stay apart.
  std::map<std::array<double, 3>, int> byPosition;
  std::vector<int> vertexOf(static_cast<std::size_t>(part.vertices.rows()));
  for (Eigen::Index v = 0; v < part.vertices.rows(); ++v)
  {
    const std::array<double, 3> key{ part.vertices(v, 0), part.vertices(v, 1), part.vertices(v, 2) };
    vertexOf[static_cast<std::size_t>(v)] =
      byPosition.emplace(key, static_cast<int>(byPosition.size())).first->second;
  }
  std::map<std::pair<int, int>, std::vector<int>> facesOnEdge;
  for (Eigen::Index f = 0; f < part.faces.rows(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int a = vertexOf[static_cast<std::size_t>(part.faces(f, k))];
      const int b = vertexOf[static_cast<std::size_t>(part.faces(f, (k + 1) % 3))];
      facesOnEdge[{ std::min(a, b), std::max(a, b) }].push_back(static_cast<int>(f));
    }
  }
  DisjointSets pieces(static_cast<std::size_t>(part.faces.rows()));
  for (const auto& [edge, faces] : facesOnEdge)
  {
    if (faces.size() == 2)
    {
      pieces.unite(faces[0], faces[1]);
    }
  }
  std::map<int, std::vector<Eigen::Index>> facesOf;
  for (Eigen::Index f = 0; f < part.faces.rows(); ++f)
  {
    facesOf[pieces.find(static_cast<int>(f))].push_back(f);
  }
  if (facesOf.size() < 2)
  {
    return false; // one piece that is no solid: the reason stands
  }
  std::optional<Mesh> united;
  for (const auto& [root, faces] : facesOf)
  {
    Part piece;
    piece.vertices = part.vertices;
    piece.faces.resize(static_cast<Eigen::Index>(faces.size()), 3);
    for (std::size_t f = 0; f < faces.size(); ++f)
    {
      piece.faces.row(static_cast<Eigen::Index>(f)) = part.faces.row(faces[f]);
    }
    Mesh solid;
    if (!toSolid(piece, solid, reason))
    {
      reason = "a piece of it is no solid: " + reason;
      return false;
    }
    if (!united)
    {
      united = std::move(solid);
      continue;
    }
    Mesh out;
    if (!unite(*united, solid, out) || !CGAL::is_closed(out))
    {
      reason = "the union of its pieces failed";
      return false;
    }
    united = std::move(out);
  }
  if (!solidOnceRounded(*united, reason))
  {
    reason = "the union of its pieces is no solid once rounded: " + reason;
    return false;
  }
  toPart(*united, part);
  return true;
}

double solidVolume(const Part& part)
{
  Mesh mesh;
  std::string reason;
  return toSolid(part, mesh, reason) ? volumeOf(mesh) : 0.0;
}

double intersectionVolume(const Part& a, const Part& b)
{
  Mesh ma, mb, out;
  std::string reason;
  if (!toSolid(a, ma, reason) || !toSolid(b, mb, reason))
  {
    return 0.0;
  }
  if (!intersect(ma, mb, out))
  {
    return 0.0;
  }
  return volumeOf(out);
}

std::vector<double> intersectionVolumes(const std::vector<Part>& parts,
  const std::vector<std::array<int, 2>>& pairs,
  const ProgressCallback& progress,
  bool probeFirst,
  int threads)
{
  // Each part a pair names made a solid once (and probed), then the pairs
  // measured, both on every core: every item writes its own slot only, and
  // the lazy exact kernel's shared numbers are thread-safe (CGAL 5.5), so
  // the figures are those of a single thread.
  const ProgressRange range(progress);
  std::vector<int> named;
  {
    std::vector<char> seen(parts.size(), 0);
    for (const auto& pair : pairs)
    {
      for (const int p : pair)
      {
        if (p >= 0 && p < static_cast<int>(parts.size()) && !seen[static_cast<std::size_t>(p)])
        {
          seen[static_cast<std::size_t>(p)] = 1;
          named.push_back(p);
        }
      }
    }
  }
  std::vector<std::optional<Mesh>> solids(parts.size());
  std::vector<std::unique_ptr<Probe>> probes(parts.size());
  if (!parallelFor(static_cast<int>(named.size()),
        [&](int k)
        {
          const auto p = static_cast<std::size_t>(named[static_cast<std::size_t>(k)]);
          Mesh mesh;
          std::string reason;
          if (toSolid(parts[p], mesh, reason))
          {
            if (probeFirst)
            {
              probes[p] = std::make_unique<Probe>(mesh, 1000);
            }
            solids[p] = std::move(mesh);
          }
        },
        range.sub(0.0, 0.3),
        threads))
  {
    return {};
  }
  std::vector<double> volumes(pairs.size(), 0.0);
  if (!parallelFor(static_cast<int>(pairs.size()),
        [&](int k)
        {
          const auto& pair = pairs[static_cast<std::size_t>(k)];
          const int n = static_cast<int>(parts.size());
          if (pair[0] == pair[1] || pair[0] < 0 || pair[1] < 0 || pair[0] >= n || pair[1] >= n)
          {
            return;
          }
          const auto i = static_cast<std::size_t>(pair[0]), j = static_cast<std::size_t>(pair[1]);
          if (!solids[i] || !solids[j])
          {
            return;
          }
          if (probeFirst)
          {
            AlignedBox box = boundingBox(parts[i].vertices);
            const AlignedBox other = boundingBox(parts[j].vertices);
            box.extend(other.min);
            box.extend(other.max);
            const double margin = 1e-6 * (box.max - box.min).norm();
            if (!probes[i]->holdsSomeOf(*probes[j], margin) && !probes[j]->holdsSomeOf(*probes[i], margin))
            {
              return;
            }
          }
          Mesh ca = *solids[i], cb = *solids[j], out;
          if (intersect(ca, cb, out) && !out.is_empty())
          {
            volumes[static_cast<std::size_t>(k)] = volumeOf(out);
          }
        },
        range.sub(0.3, 1.0),
        threads))
  {
    return {};
  }
  return volumes;
}

// A trim's first cut: the end part's solid minus the face part's, its
// volume, and (once `finished`) its largest piece and whether that stays a
// solid once rounded.
struct FirstCut
{
  bool done = false;
  bool closed = false;
  bool empty = true;
  double after = 0.0;
  Mesh out;
  bool finished = false;
  bool rounded = false;
};

void finishFirstCut(FirstCut& cut)
{
  if (cut.finished)
  {
    return;
  }
  cut.finished = true;
  PMP::keep_largest_connected_components(cut.out, 1);
  std::string why;
  cut.rounded = solidOnceRounded(cut.out, why);
}

FirstCut firstCut(Mesh a, Mesh b, bool finish)
{
  FirstCut cut;
  cut.done = difference(a, b, cut.out);
  cut.closed = CGAL::is_closed(cut.out);
  cut.empty = cut.out.is_empty();
  if (cut.done && cut.closed && !cut.empty)
  {
    cut.after = volumeOf(cut.out);
    if (finish)
    {
      finishFirstCut(cut);
    }
  }
  return cut;
}

// A first cut made ahead, on another thread, from the two parts' solids at
// the revisions given.
struct Ahead
{
  int end = -1;
  int face = -1;
  std::uint64_t endRevision = 0;
  std::uint64_t faceRevision = 0;
  std::future<FirstCut> cut;
};

Status formJoints(Model& model,
  const JointFormingOptions& options,
  JointFormingReport& report,
  Warnings& warnings,
  const ProgressCallback& progress)
{
  const auto start = std::chrono::steady_clock::now();
  report = JointFormingReport();
  if (!validFabricationOptions(options.sizes))
  {
    return Status::error("the tenon fractions must lie in (0, 1]");
  }
  if (!(options.clearanceMm >= 0.0) || !(options.millimetresPerUnit > 0.0))
  {
    return Status::error("the clearance must be >= 0 and the millimetres per unit > 0");
  }
  if (!model.analysed)
  {
    return Status::error("joint forming needs an analysed model (run part analysis first)");
  }
  const double clearance = options.clearanceMm / options.millimetresPerUnit;
  const ProgressRange range(progress);
  std::set<int> changed;
  if (options.refine)
  {
    PartRefinementOptions refinement = options.refinement;
    refinement.sizes = options.sizes;
    const Status refined = refineParts(model, refinement, report.refinement, warnings);
    if (!refined.ok())
    {
      return refined;
    }
    changed.insert(report.refinement.refinedParts.begin(), report.refinement.refinedParts.end());
  }
  if (!range.report(0.05))
  {
    return Status::aborted();
  }

  report.status.assign(model.contacts.size(), std::string());
  report.notes.assign(model.contacts.size(), std::string());
  std::vector<std::optional<Mesh>> solids(model.parts.size());
  std::vector<std::string> notSolid(model.parts.size());
  std::vector<bool> tried(model.parts.size(), false);
  auto solid = [&](int p) -> Mesh*
  {
    const auto i = static_cast<std::size_t>(p);
    if (!tried[i])
    {
      tried[i] = true;
      Mesh mesh;
      if (toSolid(model.parts[i], mesh, notSolid[i]))
      {
        solids[i] = std::move(mesh);
      }
    }
    return solids[i] ? &*solids[i] : nullptr;
  };
  auto name = [&](int p) { return "'" + model.parts[static_cast<std::size_t>(p)].name + "'"; };

  // Parts that enter each other are trimmed first, so that they butt (the
  // paper's first CSG step, the end part minus the face part): where the
  // contacts were restored, a replacement's end often lies inside the part it
  // meets. The end part yields; where that would cut it in two (it passes
  // through) or take most of it, the face part is notched instead; where
  // neither works, the pair is left and said. Half laps resolve their own
  // crossing.
  // Quick inside tests on the solids (of closed parts only), made again
  // when a part changes.
  std::vector<std::unique_ptr<Probe>> probes(model.parts.size());
  // How many times each part's solid has been replaced (by a trim, a housing
  // or a move), so that a cut made ahead from an older solid is known stale.
  std::vector<std::uint64_t> revision(model.parts.size(), 0);
  auto probe = [&](int p) -> const Probe&
  {
    auto& slot = probes[static_cast<std::size_t>(p)];
    if (!slot)
    {
      slot = std::make_unique<Probe>(*solid(p), 1000);
    }
    return *slot;
  };
  // The pocket in `outer` that houses `inner`: the inner part's outline,
  // seen along the outer part's thinnest axis and grown by the fit clearance
  // and the outline's tolerance, swept from the inner part out of the outer
  // through its nearer side (the side that loses less). Refused where the
  // pocket would cut the outer part in two or take more than
  // maxTrimmedFraction of it.
  auto house = [&](int inner, int outer) -> bool
  {
    const Part& in = model.parts[static_cast<std::size_t>(inner)];
    const OrientedBox& box = model.parts[static_cast<std::size_t>(outer)].box;
    if (in.faces.rows() == 0 || !(box.extent[2] > 0.0))
    {
      return false;
    }
    const Eigen::MatrixX3d local = (in.vertices.rowwise() - box.center.transpose()) * box.axes;
    const Eigen::Vector3d lo = local.colwise().minCoeff().transpose(), hi = local.colwise().maxCoeff().transpose();
    OrientedBox frame;
    frame.axes = box.axes;
    frame.center = box.center + box.axes * (0.5 * (lo + hi));
    frame.extent = hi - lo;
    OutlineOptions outlining;
    outlining.grow = clearance + outlineTolerance(std::max(frame.extent[0], frame.extent[1]), outlining);
    const Outline outline = partOutline(in.vertices, in.faces, frame, outlining);
    if (outline.loops.empty())
    {
      return false;
    }
    const double c2 = 0.5 * (lo[2] + hi[2]), beyond = 0.5 * box.extent[2] + 0.1 * box.extent[2];
    const double before = volumeOf(*solid(outer));
    std::optional<Mesh> best;
    double bestKept = 0.0;
    for (const bool up : { true, false })
    {
      const double z0 = up ? lo[2] - c2 - clearance : -beyond - c2;
      const double z1 = up ? beyond - c2 : hi[2] - c2 + clearance;
      TriangleMesh prism;
      Part toolPart;
      Mesh tool, out, a = *solid(outer);
      std::string why;
      if (!extrudedOutline(outline, frame, z0, z1, prism))
      {
        return false;
      }
      toolPart.vertices = prism.vertices;
      toolPart.faces = prism.faces;
      if (!toSolid(toolPart, tool, why) || !difference(a, tool, out) ||
        out.is_empty() || !CGAL::is_closed(out) || !solidOnceRounded(out, why))
      {
        continue;
      }
      std::vector<std::size_t> component(num_faces(out));
      const std::size_t pieces = PMP::connected_components(
        out, CGAL::make_property_map(component));
      const double kept = volumeOf(out);
      if (pieces != 1 || kept < (1.0 - options.maxTrimmedFraction) * before || kept <= bestKept)
      {
        continue;
      }
      bestKept = kept;
      best = std::move(out);
    }
    if (!best)
    {
      return false;
    }
    *solids[static_cast<std::size_t>(outer)] = std::move(*best);
    ++revision[static_cast<std::size_t>(outer)];
    probes[static_cast<std::size_t>(outer)].reset();
    changed.insert(outer);
    Part& part = model.parts[static_cast<std::size_t>(outer)];
    toPart(*solids[static_cast<std::size_t>(outer)], part);
    part.box = refitBox(part.box, part.vertices);
    report.trimmedVolume += before - bestKept;
    return true;
  };
  // The floor, where the model says which way is up: no part is moved
  // below it and no tenon passes through it (a tenon into a foot rail at
  // floor level stops above it). Trims and moves do not lower it.
  const Eigen::Vector3d floorUp =
    model.up.squaredNorm() > 0.0 ? Eigen::Vector3d(model.up.normalized()) : Eigen::Vector3d::Zero();
  double floorLevel = -std::numeric_limits<double>::infinity();
  if (floorUp.squaredNorm() > 0.0)
  {
    floorLevel = std::numeric_limits<double>::infinity();
    for (const Part& part : model.parts)
    {
      if (part.vertices.rows() > 0)
      {
        floorLevel = std::min(floorLevel, (part.vertices * floorUp).minCoeff());
      }
    }
  }
  // A part that passes through the other where neither can be trimmed (a
  // sheet seat laid across its rails and sunk into them, a rail through a
  // panel's thickness) is moved out of it: along one of the two parts' box
  // axes, either way, by the least distance (at least the depth of their
  // exact intersection that way, found by bisection) after which their
  // exact intersection (CGAL) is gone. The shortest such move that takes
  // nothing below the floor, enters no other part and moves no part a joint
  // is cut into is made, up to maxMoveFraction of the model's size.
  auto moveApart = [&](int i, int j, double margin) -> bool
  {
    Mesh a = *solid(i), b = *solid(j), common;
    if (!intersect(a, b, common) || common.is_empty())
    {
      return false;
    }
    Eigen::MatrixX3d corners(static_cast<Eigen::Index>(common.number_of_vertices()), 3);
    Eigen::Index row = 0;
    for (const auto v : common.vertices())
    {
      const Point& q = common.point(v);
      corners.row(row++) = Eigen::RowVector3d(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()));
    }
    const double smaller = std::min(volumeOf(*solid(i)), volumeOf(*solid(j)));
    auto translated = [&](int p, const Eigen::Vector3d& t)
    {
      Mesh moved = *solid(p);
      const Kernel::Vector_3 shift(t.x(), t.y(), t.z());
      for (const auto v : moved.vertices())
      {
        moved.point(v) = moved.point(v) + shift;
      }
      return moved;
    };
    auto clears = [&](int p, const Eigen::Vector3d& t)
    {
      Mesh x = translated(p, t), y = *solid(p == i ? j : i), left;
      return intersect(x, y, left) &&
        (left.is_empty() || volumeOf(left) <= options.trimTolerance * smaller);
    };
    struct Move
    {
      double distance;
      int part;
      Eigen::Vector3d direction;
    };
    std::vector<Move> moves;
    const double farthest = options.maxMoveFraction * model.scale;
    for (const int p : { i, j })
    {
      const OrientedBox& box = model.parts[static_cast<std::size_t>(p)].box;
      for (int k = 0; k < 3; ++k)
      {
        const Eigen::Vector3d axis = box.axes.col(k);
        // Either way: the shortest move that clears wins.
        for (const double sign : { 1.0, -1.0 })
        {
          const Eigen::Vector3d direction = sign * axis;
          // At least the intersection's depth that way; found by bisection
          // to a fiftieth of the farthest move.
          const Eigen::VectorXd along = corners * axis;
          double near = along.maxCoeff() - along.minCoeff(), far = farthest;
          if (!(near < far) || !clears(p, far * direction))
          {
            continue;
          }
          if (clears(p, near * direction))
          {
            far = near;
          }
          while (far - near > 0.02 * farthest)
          {
            const double mid = 0.5 * (near + far);
            (clears(p, mid * direction) ? far : near) = mid;
          }
          moves.push_back({ far + margin, p, direction });
        }
      }
    }
    std::sort(moves.begin(), moves.end(), [](const Move& x, const Move& y) { return x.distance < y.distance; });
    // A part some joint is cut into stays: its joints are placed from where
    // the contacts were found.
    auto cutInto = [&](int p)
    {
      for (const Contact& contact : model.contacts)
      {
        JointKind kind = JointKind::None;
        if ((contact.parts[0] == p || contact.parts[1] == p) && parseJointTag(contact.jointType, kind) &&
          jointVocabulary()[static_cast<std::size_t>(kind)].cutsParts)
        {
          return true;
        }
      }
      return false;
    };
    for (const Move& move : moves)
    {
      if (cutInto(move.part))
      {
        continue;
      }
      const int other = move.part == i ? j : i;
      const Eigen::Vector3d t = move.distance * move.direction;
      const Part& mover = model.parts[static_cast<std::size_t>(move.part)];
      if (std::isfinite(floorLevel) && (mover.vertices * floorUp).minCoeff() + t.dot(floorUp) < floorLevel - margin)
      {
        continue;
      }
      Mesh moved = translated(move.part, t);
      // No other part entered that it was not in already.
      const Probe now(moved, 1000);
      const Probe& before = probe(move.part);
      bool enters = false;
      for (int r = 0; r < model.numberOfParts() && !enters; ++r)
      {
        if (r == move.part || r == other || !solid(r))
        {
          continue;
        }
        const Probe& them = probe(r);
        enters = (now.holdsSomeOf(them, margin) || them.holdsSomeOf(now, margin)) &&
          !(before.holdsSomeOf(them, margin) || them.holdsSomeOf(before, margin));
      }
      if (enters)
      {
        continue;
      }
      canonicalize(moved); // its points exact, as every solid's
      *solids[static_cast<std::size_t>(move.part)] = std::move(moved);
      ++revision[static_cast<std::size_t>(move.part)];
      probes[static_cast<std::size_t>(move.part)].reset();
      changed.insert(move.part);
      Part& part = model.parts[static_cast<std::size_t>(move.part)];
      toPart(*solids[static_cast<std::size_t>(move.part)], part);
      part.box.center += t;
      report.movedParts.push_back(move.part);
      report.movedDistances.push_back(move.distance);
      return true;
    }
    return false;
  };
  if (options.trimOverlaps)
  {
    const double margin = 1e-6 * model.scale;
    const double hair = 1e-5 * model.scale;
    const std::size_t total = model.contacts.size();
    auto halfLap = [&](std::size_t c)
    {
      JointKind kind = JointKind::None;
      const Contact& contact = model.contacts[c];
      return !contact.jointType.empty() && parseJointTag(contact.jointType, kind) && kind == JointKind::HalfLap;
    };
    // The trims run one contact after another (each may change a part the
    // next one cuts), but the first cut of a later contact (its end part
    // minus its face part, the costly step) is made ahead on a second
    // thread where no contact before it, not yet trimmed, is expected to
    // change either part (a contact's end part is the one it trims; both
    // may be read by others). The cut ahead is used only where neither part
    // has changed since and the contact still takes the same end and face
    // parts; otherwise it is made again here. A cut is a function of its two
    // solids alone (their points exact, their elements in canonical order),
    // so the parts come out as they do with every cut made here.
    std::map<std::size_t, Ahead> ahead;
    std::vector<std::future<FirstCut>> stale; // left to finish, unread
    std::size_t planned = 0; // contacts before this one were considered for a cut ahead
    auto endPartOf = [&](std::size_t c)
    {
      int end = -1, face = -1;
      endAndFaceParts(model, model.contacts[c], end, face);
      return std::make_pair(end, face);
    };
    auto planAhead = [&](std::size_t current)
    {
      const std::size_t lookahead = 12;
      if (ahead.size() >= 2 || !options.cutAhead)
      {
        return;
      }
      planned = std::max(planned, current + 1);
      for (std::size_t d = planned; d < total && d < current + lookahead && ahead.size() < 2; ++d)
      {
        if (halfLap(d))
        {
          planned = d + 1;
          continue;
        }
        const auto [end, face] = endPartOf(d);
        if (end < 0 || face < 0 || !solid(end) || !solid(face))
        {
          planned = d + 1;
          continue;
        }
        bool waits = false;
        for (std::size_t k = current; k < d && !waits; ++k)
        {
          if (!halfLap(k))
          {
            const int writes = endPartOf(k).first;
            waits = writes == end || writes == face;
          }
        }
        if (waits)
        {
          break; // in order: a later contact would start ahead of it
        }
        Ahead next;
        next.end = end;
        next.face = face;
        next.endRevision = revision[static_cast<std::size_t>(end)];
        next.faceRevision = revision[static_cast<std::size_t>(face)];
        next.cut = std::async(std::launch::async,
          [a = *solid(end), b = *solid(face)]() mutable { return firstCut(a, b, true); });
        ahead.emplace(d, std::move(next));
        planned = d + 1;
      }
    };
    // The first cut of contact c, end minus face: made ahead, or here.
    auto firstCutOf = [&](std::size_t c, int end, int face) -> FirstCut
    {
      const auto it = ahead.find(c);
      if (it != ahead.end())
      {
        Ahead made = std::move(it->second);
        ahead.erase(it);
        if (made.end == end && made.face == face &&
          made.endRevision == revision[static_cast<std::size_t>(end)] &&
          made.faceRevision == revision[static_cast<std::size_t>(face)])
        {
          ++report.cutsAhead;
          return made.cut.get();
        }
        stale.push_back(std::move(made.cut));
      }
      return firstCut(*solid(end), *solid(face), false);
    };
    for (std::size_t c = 0; c < total; ++c)
    {
      if (!range.report(0.05 + 0.25 * static_cast<double>(c) / std::max<std::size_t>(1, total)))
      {
        return Status::aborted();
      }
      // Cuts made ahead for contacts passed over (they only touched) are not waited for.
      while (!ahead.empty() && ahead.begin()->first < c)
      {
        stale.push_back(std::move(ahead.begin()->second.cut));
        ahead.erase(ahead.begin());
      }
      const Contact& contact = model.contacts[c];
      if (halfLap(c))
      {
        continue;
      }
      planAhead(c);
      const int i = contact.parts[0], j = contact.parts[1];
      Mesh* mi = solid(i);
      Mesh* mj = solid(j);
      if (!mi || !mj)
      {
        continue; // said by the joint, where one is formed
      }
      if (!probe(i).holdsSomeOf(probe(j), margin) && !probe(j).holdsSomeOf(probe(i), margin))
      {
        continue; // they only touch
      }
      const double smaller = std::min(volumeOf(*mi), volumeOf(*mj));
      int end = -1, face = -1;
      endAndFaceParts(model, contact, end, face);
      bool trimmed = false;
      double shared = 0.0; // the end part's volume inside the face part
      for (const auto& [yield, keep] : { std::pair<int, int>{ end, face }, { face, end } })
      {
        Mesh a;
        const double before = volumeOf(*solid(yield));
        FirstCut cut = yield == end ? firstCutOf(c, end, face) : firstCut(*solid(yield), *solid(keep), false);
        Mesh& out = cut.out;
        if (!cut.done || !cut.closed || cut.empty)
        {
          if (yield == end && cut.done && cut.empty)
          {
            shared = before; // wholly inside
          }
          continue;
        }
        const double after = cut.after;
        if (yield == end)
        {
          shared = before - after;
          if (!(shared > options.trimTolerance * smaller))
          {
            break; // they only touch
          }
        }
        // What sticks out beyond the other part, if small, goes with the trim;
        // a large piece there means the part passes through.
        finishFirstCut(cut);
        if (!cut.rounded)
        {
          std::string why;
          // Faces of the two that are coplanar but for rounding (two boards
          // of one thickness laid edge to edge) leave slivers that cross
          // once rounded: cut again by the other grown a hair, which puts
          // its faces clear of them.
          Mesh grown = inflated(*solid(keep), model.parts[static_cast<std::size_t>(keep)].box, hair);
          a = *solid(yield);
          out.clear();
          if (!difference(a, grown, out) || !CGAL::is_closed(out) || out.is_empty())
          {
            continue;
          }
          PMP::keep_largest_connected_components(out, 1);
          if (!solidOnceRounded(out, why))
          {
            continue;
          }
        }
        const double kept = volumeOf(out);
        // A hollow (a part inside the other) is no trim: the overlap must go.
        if (kept < after - options.maxOverhangFraction * before ||
          kept < (1.0 - options.maxTrimmedFraction) * before || before - kept < 0.99 * shared)
        {
          continue;
        }
        *solids[static_cast<std::size_t>(yield)] = std::move(out);
        ++revision[static_cast<std::size_t>(yield)];
        probes[static_cast<std::size_t>(yield)].reset();
        changed.insert(yield);
        // Its box shrinks along the same axes, for the joints that follow.
        Part& part = model.parts[static_cast<std::size_t>(yield)];
        toPart(*solids[static_cast<std::size_t>(yield)], part);
        part.box = refitBox(part.box, part.vertices);
        report.trimmedContacts.push_back(static_cast<int>(c));
        report.trimmedParts.push_back(yield);
        report.trimmedVolume += before - kept;
        report.notes[c] = name(yield) + " trimmed to butt against " + name(keep);
        trimmed = true;
        break;
      }
      if (!trimmed && !(shared > options.trimTolerance * smaller))
      {
        continue;
      }
      // A part that lies inside the other (a glass in a tray, a panel in a
      // frame's thickness) sits in a housing: the face part is pocketed
      // from its nearer side, to the inner part's outline.
      const bool iInner = volumeOf(*solid(i)) <= volumeOf(*solid(j));
      const int inner = iInner ? i : j, outer = iInner ? j : i;
      if (!trimmed && options.housings && shared >= 0.5 * volumeOf(*solid(inner)) && house(inner, outer))
      {
        report.trimmedContacts.push_back(static_cast<int>(c));
        report.trimmedParts.push_back(outer);
        report.notes[c] = name(outer) + " pocketed to house " + name(inner);
        trimmed = true;
      }
      if (!trimmed && moveApart(i, j, margin))
      {
        report.movedContacts.push_back(static_cast<int>(c));
        std::ostringstream moved;
        moved << name(report.movedParts.back()) << " moved "
              << std::lround(report.movedDistances.back() * options.millimetresPerUnit) << " mm out of "
              << name(report.movedParts.back() == i ? j : i) << " to rest against it";
        report.notes[c] = moved.str();
        trimmed = true;
      }
      if (!trimmed)
      {
        report.overlappingContacts.push_back(static_cast<int>(c));
        report.notes[c] = "the parts overlap and neither can be trimmed to the other";
        warnings.push_back("parts " + name(i) + " and " + name(j) + " overlap by " +
          std::to_string(static_cast<int>(std::lround(100.0 * shared / smaller))) +
          "% of the smaller and neither can be trimmed to the other (one passes through or "
          "lies mostly inside the other)");
      }
    }
  }

  // Unions (add) and differences (!add) on the parts' solids, all or none.
  struct Cut
  {
    int part;
    Mesh tool;
    bool add;
  };
  std::string failure;
  auto apply = [&](std::vector<Cut>& cuts) -> bool
  {
    std::map<int, Mesh> result;
    for (const Cut& cut : cuts)
    {
      Mesh* current = solid(cut.part);
      if (!current)
      {
        failure = "part " + name(cut.part) + " " + notSolid[static_cast<std::size_t>(cut.part)];
        return false;
      }
      if (!result.count(cut.part))
      {
        result[cut.part] = *current;
      }
    }
    for (Cut& cut : cuts)
    {
      Mesh target = result[cut.part], out;
      const bool done = cut.add ? unite(target, cut.tool, out)
                                : difference(target, cut.tool, out);
      if (!done || !CGAL::is_closed(out) || out.number_of_faces() == 0)
      {
        failure = "the CSG on part " + name(cut.part) + " failed";
        return false;
      }
      result[cut.part] = std::move(out);
    }
    // A cut that meets an earlier one closely (a hole grazing a tenon's
    // shoulder) can leave a surface that, exact here, crosses itself once its
    // points are rounded to the doubles of the output: not a solid a maker
    // could cut, so the joint is made another way or not at all.
    for (const auto& [p, mesh] : result)
    {
      std::string why;
      if (!solidOnceRounded(mesh, why))
      {
        failure = "the cut would leave part " + name(p) + " not a solid (it " + why + ")";
        return false;
      }
    }
    for (auto& [p, mesh] : result)
    {
      *solids[static_cast<std::size_t>(p)] = std::move(mesh);
      probes[static_cast<std::size_t>(p)].reset();
      changed.insert(p);
    }
    return true;
  };

  std::vector<Part> dowels;
  // What the joints made so far take inside each part (tenons in their
  // mortise parts, dowels in both), with their contact: a later joint that
  // would cross one is shortened, or made another way.
  std::vector<std::vector<std::pair<OrientedBox, int>>> taken(model.parts.size());
  // Whether a joint's solid (a dowel) enters a part other than its two: an
  // exact test against the solids whose boxes it meets.
  std::vector<AlignedBox> partBoxes;
  for (const Part& part : model.parts)
  {
    partBoxes.push_back(boundingBox(part.vertices));
  }
  auto entered = [&](const Mesh& piece, int a, int b) -> int
  {
    const AlignedBox extent = meshBox(piece);
    for (int q = 0; q < model.numberOfParts(); ++q)
    {
      if (q != a && q != b && partBoxes[static_cast<std::size_t>(q)].intersects(extent) && solid(q) &&
        PMP::do_intersect(piece,
          *solid(q),
          CGAL::parameters::do_overlap_test_of_bounded_sides(true),
          CGAL::parameters::do_overlap_test_of_bounded_sides(true)))
      {
        return q;
      }
    }
    return -1;
  };
  auto entersOther = [&](const Mesh& piece, int a, int b) -> bool { return entered(piece, a, b) >= 0; };
  auto collision = [&](int part, const OrientedBox& box) -> int
  {
    for (const auto& [other, c] : taken[static_cast<std::size_t>(part)])
    {
      if (boxesMeet(box, other, clearance))
      {
        return c;
      }
    }
    return -1;
  };
  // The longest a tenon from `shoulder` along unit `along` (its other sides
  // `block`'s) may be and stay above the floor; infinite when it rises.
  auto aboveFloor = [&](const OrientedBox& block, const Eigen::Vector3d& shoulder) -> double
  {
    const double descent = -block.axes.col(0).dot(floorUp);
    if (!(descent > 1e-9) || !std::isfinite(floorLevel))
    {
      return std::numeric_limits<double>::infinity();
    }
    const double sides = 0.5 * (block.extent[1] * std::abs(block.axes.col(1).dot(floorUp)) +
                                 block.extent[2] * std::abs(block.axes.col(2).dot(floorUp)));
    return (shoulder.dot(floorUp) - sides - floorLevel) / descent;
  };
  const std::size_t count = model.contacts.size();
  // Parts held together by joints (contacts of a joint type other than none):
  // a pair tagged none may rest on each other only where something else holds
  // them together; else a joiner would fix them, and so does this stage.
  DisjointSets held(model.parts.size());
  int jointsNeeded = 0;
  for (const Contact& contact : model.contacts)
  {
    JointKind kind;
    if (parseJointTag(contact.jointType, kind) && kind != JointKind::None)
    {
      held.unite(contact.parts[0], contact.parts[1]);
    }
  }
  for (std::size_t c = 0; c < count; ++c)
  {
    if (!range.report(0.3 + 0.7 * static_cast<double>(c) / std::max<std::size_t>(1, count)))
    {
      return Status::aborted();
    }
    const Contact& contact = model.contacts[c];
    JointKind kind;
    if (contact.jointType.empty())
    {
      report.status[c] = "none";
      report.notes[c] = "no joint type (run joint inference or tag it)";
      continue;
    }
    if (!parseJointTag(contact.jointType, kind))
    {
      report.status[c] = "none";
      report.notes[c] = "unknown joint type '" + contact.jointType + "'";
      continue;
    }
    std::string needed;
    if (kind == JointKind::None)
    {
      const int a = contact.parts[0], b = contact.parts[1];
      if (held.find(a) == held.find(b))
      {
        report.status[c] = "rests";
        report.notes[c] = "no joint needed: " + name(a) + " and " + name(b) +
          " only touch, and joints elsewhere hold the two together";
        continue;
      }
      // Nothing else holds them: a screw between wooden parts, a bolt where
      // metal is one of them, a weld between metal parts.
      const Material ma = model.parts[static_cast<std::size_t>(a)].material;
      const Material mb = model.parts[static_cast<std::size_t>(b)].material;
      kind = ma == Material::Metal && mb == Material::Metal
        ? JointKind::Weld
        : (ma == Material::Metal || mb == Material::Metal ? JointKind::Bolt : JointKind::Screw);
      held.unite(a, b);
      needed = std::string(jointTag(kind)) + " instead of none: nothing else holds " + name(a) +
        " to " + name(b);
    }
    // A joint that cannot be made as inferred is made as a joiner would
    // instead (a dowel for a tenon that has nowhere to go, a screw where no
    // dowel fits); the note says why.
    const std::vector<JointKind> attempts =
      options.alternatives ? jointAlternatives(kind) : std::vector<JointKind>{ kind };
    const std::string inferred = contact.jointType;
    std::vector<std::string> failures;
    auto skip = [&](const std::string& why)
    { failures.push_back(std::string(jointTag(kind)) + ": " + why); };
    bool done = false;
    for (std::size_t attempt = 0; attempt < attempts.size() && !done; ++attempt)
    {
    kind = attempts[attempt];
    model.contacts[c].jointType = jointTag(kind);
    int end = -1, face = -1;
    endAndFaceParts(model, contact, end, face);
    const OrientedBox& endBox = model.parts[static_cast<std::size_t>(end)].box;
    const OrientedBox& faceBox = model.parts[static_cast<std::size_t>(face)].box;
    if (!(endBox.extent.minCoeff() > 0.0) || !(faceBox.extent.minCoeff() > 0.0))
    {
      skip("a part of it is flat or empty");
      continue;
    }
    const EndFrame frame = endFrame(model, contact, end, face);
    const double overlap = 0.1 * std::min(frame.thickness, std::max(frame.depth, 1e-300));
    std::vector<Cut> cuts;
    std::vector<std::pair<int, OrientedBox>> takes; // recorded once the joint is made
    std::vector<Part> made;                         // dowels, added once it is made
    bool marked = false;
    switch (kind)
    {
      case JointKind::MortiseAndTenon:
      {
        OrientedBox block;
        if (contact.tenonPart < 0 || !tenonBlock(model, contact, options.sizes, block))
        {
          skip("it has no tenon and mortise parts");
          continue;
        }
        if (!tenonInMortise(model, contact, options.sizes))
        {
          skip("the end of " + name(end) + " does not meet " + name(face) +
            ": the tenon would stand outside it");
          continue;
        }
        // A tenon that would meet another joint's in the mortise part, or
        // pass through the mortise part into a third (where three members
        // meet), is shortened from its end (as a joiner mitres or cuts back
        // tenons meeting in a leg), down to a third of its length.
        const int tenonPart = contact.tenonPart, mortisePart = contact.mortisePart;
        // (tested a little inside its faces: a tenon flush with a third
        // part's face only touches it)
        auto third = [&](const OrientedBox& b)
        {
          const double inset = std::max(clearance, 0.05 * std::min(b.extent[1], b.extent[2]));
          const Eigen::Vector3d inner = b.extent - Eigen::Vector3d::Constant(2.0 * inset);
          return inner.minCoeff() > 0.0
            ? entered(boxMesh(b.center, b.axes, inner), tenonPart, mortisePart)
            : -1;
        };
        // Through the floor: cut back to stay above it (a third of its
        // length at least).
        {
          const Eigen::Vector3d shoulder = block.center - 0.5 * block.extent[0] * block.axes.col(0);
          const double longest = aboveFloor(block, shoulder);
          if (longest < block.extent[0])
          {
            if (!(longest >= 0.35 * block.extent[0]))
            {
              skip("its tenon would pass through the floor");
              continue;
            }
            block.extent[0] = longest;
            block.center = shoulder + 0.5 * longest * block.axes.col(0);
          }
        }
        int blocker = collision(mortisePart, block);
        int intruded = blocker >= 0 ? -1 : third(block);
        if (blocker >= 0 || intruded >= 0)
        {
          const Eigen::Vector3d shoulder = block.center - 0.5 * block.extent[0] * block.axes.col(0);
          const double full = block.extent[0];
          for (const double f : { 0.75, 0.5, 0.35 })
          {
            block.extent[0] = f * full;
            block.center = shoulder + 0.5 * block.extent[0] * block.axes.col(0);
            blocker = collision(mortisePart, block);
            intruded = blocker >= 0 ? -1 : third(block);
            if (blocker < 0 && intruded < 0)
            {
              break;
            }
          }
          if (blocker >= 0)
          {
            skip("its tenon would cross the joint of contact " + std::to_string(blocker) + " in " +
              name(mortisePart));
            continue;
          }
          if (intruded >= 0)
          {
            skip("its tenon would pass through " + name(mortisePart) + " into " + name(intruded));
            continue;
          }
        }
        takes.push_back({ contact.mortisePart, block });
        // The tenon reaches a little back into its part so that the union has
        // no coplanar shoulder; the mortise is the tenon grown by the
        // clearance on its sides and at its end.
        const double back = 0.1 * block.extent[0];
        const Eigen::Vector3d along = block.axes.col(0);
        cuts.push_back({ contact.tenonPart,
          boxMesh(block.center - 0.5 * back * along,
            block.axes,
            Eigen::Vector3d(block.extent[0] + back, block.extent[1], block.extent[2])),
          true });
        cuts.push_back({ contact.mortisePart,
          boxMesh(block.center + 0.5 * (clearance - back) * along,
            block.axes,
            Eigen::Vector3d(block.extent[0] + back + clearance,
              block.extent[1] + 2.0 * clearance,
              block.extent[2] + 2.0 * clearance)),
          false });
        break;
      }
      case JointKind::Dovetail:
      {
        const double t = frame.thickness, width = frame.width;
        const Eigen::Vector3d centre = model.parts[static_cast<std::size_t>(end)].box.center;
        const OrientedBox& fb = faceBox;
        const double faceN = sizeAlong(fb, frame.n);
        const double top = (fb.center - centre).dot(frame.n) + 0.5 * faceN;
        const double bottom = (fb.center - centre).dot(frame.n) - 0.5 * faceN;
        const double flush = 0.25 * t;
        const int open = std::abs(top - 0.5 * t) <= flush ? 1
          : std::abs(bottom + 0.5 * t) <= flush           ? -1
                                                          : 0;
        if (open != 0)
        {
          // Through dovetails at a corner.
          const double d = frame.through;
          if (!(d > 0.0) ||
            !insideBox(faceBox, frame.shoulder + 0.5 * d * frame.a, 1e-9 * model.scale))
          {
            skip("the tail part " + name(end) + " does not reach the pin part " + name(face));
            continue;
          }
          const int tails = std::clamp(static_cast<int>(std::lround(width / (3.0 * t))), 1, 12);
          const double pitch = width / tails;
          const double slope = std::min(1.0 / 6.0, 0.2 * pitch / d);
          const double half = 0.25 * pitch;
          const double grow = clearance * std::sqrt(1.0 + slope * slope);
          for (int k = 0; k < tails; ++k)
          {
            const double w = -0.5 * width + pitch * (k + 0.5);
            cuts.push_back({ end,
              prismMesh(frame.shoulder,
                frame.a,
                frame.w,
                frame.n,
                trapezoid(-overlap, d, w, half - overlap * slope, half + d * slope),
                -0.5 * t,
                0.5 * t),
              true });
            const double n0 = open > 0 ? -0.5 * t - clearance : -0.5 * t - overlap;
            const double n1 = open > 0 ? 0.5 * t + overlap : 0.5 * t + clearance;
            cuts.push_back({ face,
              prismMesh(frame.shoulder,
                frame.a,
                frame.w,
                frame.n,
                trapezoid(-overlap,
                  d + overlap,
                  w,
                  half - overlap * slope + grow,
                  half + (d + overlap) * slope + grow),
                n0,
                n1),
              false });
          }
        }
        else
        {
          // A sliding dovetail: one flared tongue across the width.
          const double d = options.sizes.tenonDepthFraction * frame.depth;
          const double h0 = 0.5 * options.sizes.tenonThicknessFraction * t;
          const double slope = std::min(1.0 / 6.0, std::max(0.0, 0.45 * t - h0) / d);
          const double grow = clearance * std::sqrt(1.0 + slope * slope);
          cuts.push_back({ end,
            prismMesh(frame.shoulder,
              frame.a,
              frame.n,
              frame.w,
              trapezoid(-overlap, d, 0.0, h0 - overlap * slope, h0 + d * slope),
              -0.5 * width,
              0.5 * width),
            true });
          cuts.push_back({ face,
            prismMesh(frame.shoulder,
              frame.a,
              frame.n,
              frame.w,
              trapezoid(-overlap,
                d + clearance,
                0.0,
                h0 - overlap * slope + grow,
                h0 + (d + clearance) * slope + grow),
              -0.5 * width - clearance,
              0.5 * width + clearance),
            false });
        }
        break;
      }
      case JointKind::Dowel:
      {
        // End to face, or (where the end part's end does not meet the face
        // part) side to face, across the contact.
        const Part& endPart = model.parts[static_cast<std::size_t>(end)];
        const EndFrame across = frame.through > 0.0 && endness(endPart, contact.point) >= 0.5 &&
            insideBox(faceBox,
              frame.shoulder + 0.5 * std::min(frame.through, frame.depth) * frame.a,
              1e-9 * model.scale)
          ? frame
          : faceFrame(model, contact, end, face);
        const double wanted = options.sizes.tenonThicknessFraction * across.thickness;
        const double diameter =
          stockDowelDiameter(wanted, across.thickness, options.millimetresPerUnit);
        const double d = diameter > 0.0 ? diameter : wanted; // for the fit below
        double intoFace = std::min(options.sizes.tenonDepthFraction * across.through, 3.0 * d);
        double intoEnd = std::min(0.4 * across.length, 3.0 * d);
        // Where the parts barely overlap on the face, no dowel fits.
        if (!(intoFace > 0.0) || across.thickness < 0.25 * endBox.extent[2])
        {
          skip(name(end) + " and " + name(face) +
            " share no face that dowels could cross (they meet at an edge or a corner)");
          continue;
        }
        if (!(diameter > 0.0))
        {
          skip(name(end) + " and " + name(face) + " are too thin for a stock dowel (4 mm at least)");
          continue;
        }
        if (intoEnd + intoFace < 2.0 * diameter)
        {
          skip(name(end) + " and " + name(face) + " overlap too little for a dowel twice as long as it is wide");
          continue;
        }
        const int count = across.width < 4.0 * diameter
          ? 1
          : std::clamp(static_cast<int>(std::lround(across.width / (16.0 * diameter))), 2, 12);
        // Each dowel's two halves must lie in their parts (a contact whose
        // frame misreads the parts, or a part far from its box, would put
        // dowels in the air): their axes tested against the solids.
        Mesh* endSolid = solid(end);
        Mesh* faceSolid = solid(face);
        if (!endSolid || !faceSolid)
        {
          const int bad = endSolid ? face : end;
          skip("part " + name(bad) + " " + notSolid[static_cast<std::size_t>(bad)]);
          continue;
        }
        bool inside = true;
        for (int k = 0; k < count && inside; ++k)
        {
          const Eigen::Vector3d base = across.shoulder + across.width * ((k + 0.5) / count - 0.5) * across.w;
          for (const double f : { 0.25, 0.75 })
          {
            inside = inside && probe(end).contains(base - f * intoEnd * across.a) &&
              probe(face).contains(base + f * intoFace * across.a);
          }
        }
        if (!inside)
        {
          skip(name(end) + " and " + name(face) + ": dowels across their contact would leave the parts");
          continue;
        }
        // Dowels that would cross another joint's in either part are
        // shortened together (both halves), to no less than twice their
        // diameter in all.
        auto dowelBox = [&](int k, double inEnd, double inFace)
        {
          OrientedBox box;
          box.center = across.shoulder + across.width * ((k + 0.5) / count - 0.5) * across.w +
            0.5 * (inFace - inEnd) * across.a;
          box.axes.col(0) = across.a;
          box.axes.col(1) = across.w;
          box.axes.col(2) = across.n;
          box.extent = Eigen::Vector3d(inEnd + inFace, diameter, diameter);
          return box;
        };
        int blocker = -1;
        for (const double f : { 1.0, 0.75, 0.5 })
        {
          const double inEnd = f * intoEnd, inFace = f * intoFace;
          if (f < 1.0 && inEnd + inFace < 2.0 * diameter)
          {
            break; // too short to hold: the last blocker stands
          }
          blocker = -1;
          for (int k = 0; k < count && blocker < 0; ++k)
          {
            const OrientedBox box = dowelBox(k, inEnd, inFace);
            blocker = collision(end, box);
            blocker = blocker >= 0 ? blocker : collision(face, box);
            // Its tips stay in their parts (a dowel through a thin rail would
            // come out into the leg beyond).
            const Eigen::Vector3d base =
              across.shoulder + across.width * ((k + 0.5) / count - 0.5) * across.w;
            if (blocker < 0 &&
              (!probe(end).contains(base - 0.95 * inEnd * across.a) ||
                !probe(face).contains(base + 0.95 * inFace * across.a) ||
                entersOther(cylinderMesh(base - inEnd * across.a,
                              across.a,
                              across.w,
                              0.5 * diameter,
                              inEnd + inFace),
                  end,
                  face)))
            {
              blocker = static_cast<int>(c);
            }
          }
          if (blocker < 0)
          {
            intoEnd = inEnd;
            intoFace = inFace;
            break;
          }
        }
        if (blocker == static_cast<int>(c))
        {
          skip("its dowels would come out of " + name(end) + " or " + name(face) +
            " (or into another part)");
          continue;
        }
        if (blocker >= 0)
        {
          skip("its dowels would cross the joint of contact " + std::to_string(blocker));
          continue;
        }
        for (int k = 0; k < count; ++k)
        {
          const OrientedBox box = dowelBox(k, intoEnd, intoFace);
          takes.push_back({ end, box });
          takes.push_back({ face, box });
        }
        for (int k = 0; k < count; ++k)
        {
          const double w = across.width * ((k + 0.5) / count - 0.5);
          const Eigen::Vector3d base = across.shoulder + w * across.w;
          const Mesh hole = cylinderMesh(base - (intoEnd + clearance) * across.a,
            across.a,
            across.w,
            0.5 * diameter + clearance,
            intoEnd + intoFace + 2.0 * clearance);
          cuts.push_back({ end, hole, false });
          cuts.push_back({ face, hole, false });
          Part dowel;
          toPart(
            cylinderMesh(
              base - intoEnd * across.a, across.a, across.w, 0.5 * diameter, intoEnd + intoFace),
            dowel);
          dowel.name = "dowel_" + std::to_string(c) + "_" + std::to_string(k);
          dowel.material = Material::Wood;
          dowel.materialConfidence = 1.0;
          dowel.box.center = base + 0.5 * (intoFace - intoEnd) * across.a;
          dowel.box.axes.col(0) = across.a;
          dowel.box.axes.col(1) = across.w;
          dowel.box.axes.col(2) = across.n;
          dowel.box.extent = Eigen::Vector3d(intoEnd + intoFace, diameter, diameter);
          if (dowel.box.extent[0] < diameter)
          {
            // A short dowel: its round sides are its longest.
            dowel.box.axes.col(0) = across.w;
            dowel.box.axes.col(1) = across.n;
            dowel.box.axes.col(2) = across.a;
            dowel.box.extent = Eigen::Vector3d(diameter, diameter, intoEnd + intoFace);
          }
          dowel.area = surfaceArea(dowel.vertices, dowel.faces);
          dowel.areaRatio = dowel.area / dowel.box.area();
          dowel.thickness = diameter;
          dowel.shapeClass = ShapeClass::Linear;
          made.push_back(std::move(dowel));
        }
        break;
      }
      case JointKind::HalfLap:
      {
        const int a = contact.parts[0], b = contact.parts[1];
        Mesh* ma = solid(a);
        Mesh* mb = solid(b);
        if (!ma || !mb)
        {
          const int bad = ma ? b : a;
          skip("part " + name(bad) + " " + notSolid[static_cast<std::size_t>(bad)]);
          continue;
        }
        const OrientedBox& ba = model.parts[static_cast<std::size_t>(a)].box;
        const OrientedBox& bb = model.parts[static_cast<std::size_t>(b)].box;
        Eigen::Vector3d n = ba.axes.col(0).cross(bb.axes.col(0));
        if (n.norm() < 0.1)
        {
          skip("parts " + name(a) + " and " + name(b) + " are parallel: they do not cross");
          continue;
        }
        n.normalize();
        Mesh ca = *ma, cb = *mb, common;
        if (!intersect(ca, cb, common) || common.is_empty() ||
          volumeOf(common) <= 1e-9 * std::min(ba.volume(), bb.volume()))
        {
          skip("parts " + name(a) + " and " + name(b) +
            " do not overlap where they cross (a half lap needs them to)");
          continue;
        }
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        Eigen::Vector3d least = Eigen::Vector3d::Constant(lo), most = -least;
        for (const auto vertex : common.vertices())
        {
          const Point& q = common.point(vertex);
          const Eigen::Vector3d p(
            CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()));
          lo = std::min(lo, p.dot(n));
          hi = std::max(hi, p.dot(n));
          least = least.cwiseMin(p);
          most = most.cwiseMax(p);
        }
        const double mid = 0.5 * (lo + hi);
        const Eigen::Vector3d crossing = 0.5 * (least + most);
        // The upper part (along n) keeps the upper half of the crossing.
        const bool aUpper = (ba.center - bb.center).dot(n) >= 0.0;
        // Cuts `part` where `other` passes, between heights n0 and n1.
        auto slab = [&](const OrientedBox& other, const OrientedBox& part, double n0, double n1)
        {
          Eigen::Matrix3d axes;
          axes.col(0) = other.axes.col(0);
          axes.col(1) = n.cross(other.axes.col(0)).normalized();
          axes.col(2) = n;
          const double across = sizeAlong(other, axes.col(1)) + 2.0 * clearance;
          const double along = sizeAlong(part, axes.col(0)) + 2.0 * overlap + 2.0 * clearance;
          Eigen::Vector3d centre =
            crossing + (other.center - crossing).dot(axes.col(1)) * axes.col(1);
          centre += (0.5 * (n0 + n1) - centre.dot(n)) * n;
          return boxMesh(centre, axes, Eigen::Vector3d(along, across, n1 - n0));
        };
        const int upper = aUpper ? a : b, lower = aUpper ? b : a;
        const OrientedBox& bu = aUpper ? ba : bb;
        const OrientedBox& bl = aUpper ? bb : ba;
        cuts.push_back({ upper, slab(bl, bu, lo - clearance, mid), false });
        cuts.push_back({ lower, slab(bu, bl, mid, hi + clearance), false });
        break;
      }
      case JointKind::Weld:
      {
        // The seam runs round the smaller member where it meets the other:
        // across its local direction when its end meets the other part (a
        // tube on a frame), else parallel to the other part's face.
        // A member (a bar or tube) meeting a sheet or a block is the one the
        // seam runs round (a leg under a seat sheet is welded round its top,
        // not along a section of the sheet); else the smaller part.
        auto isMember = [](const OrientedBox& box) { return box.extent[0] >= 3.0 * box.extent[1]; };
        const int small = isMember(endBox) != isMember(faceBox)
          ? (isMember(endBox) ? end : face)
          : (endBox.volume() <= faceBox.volume() ? end : face);
        const int large = small == end ? face : end;
        const Part& member = model.parts[static_cast<std::size_t>(small)];
        const OrientedBox& other = model.parts[static_cast<std::size_t>(large)].box;
        const double size = member.box.extent[2];
        double faceSize = 0.0;
        const Eigen::Vector3d faceNormal = contactFaceNormal(other, member, contact.point, faceSize);
        std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> planes; // (point, normal)
        if (endness(member, contact.point) >= 0.5 || member.shapeClass == ShapeClass::Curvilinear)
        {
          std::mt19937_64 generator(7);
          std::vector<Eigen::Vector3d> near;
          for (const SurfaceSample& sample :
            sampleSurfaceBySpacing(member.vertices, member.faces, size / 8.0, 20000, generator))
          {
            if ((sample.position - contact.point).norm() <= 2.0 * size)
            {
              near.push_back(sample.position);
            }
          }
          // A straight member's own axis; a bent one's, locally.
          Eigen::Vector3d direction = member.shapeClass == ShapeClass::Curvilinear
            ? principalDirection(near)
            : Eigen::Vector3d(member.box.axes.col(0));
          if (direction.squaredNorm() > 0.5 && !near.empty())
          {
            Eigen::Vector3d middle = Eigen::Vector3d::Zero();
            for (const Eigen::Vector3d& p : near)
            {
              middle += p;
            }
            middle /= static_cast<double>(near.size());
            // Pointing from the contact into the member.
            if ((middle - contact.point).dot(direction) < 0.0)
            {
              direction = -direction;
            }
            // Just inside where the member begins (its end may stop short
            // of the contact point, against a round tube).
            double begins = std::numeric_limits<double>::infinity();
            for (const Eigen::Vector3d& p : near)
            {
              begins = std::min(begins, (p - contact.point).dot(direction));
            }
            planes.emplace_back(
              contact.point + (std::max(0.0, begins) + 0.1 * size) * direction, direction);
          }
        }
        planes.emplace_back(contact.point + 0.1 * size * faceNormal, faceNormal);
        int best = -1;
        double bestLength = 0.0;
        std::vector<std::vector<Eigen::Vector3d>> chains;
        std::vector<bool> closed;
        for (const auto& [point, normal] : planes)
        {
          chains = sectionChains(member, point, normal, closed);
          const double reach = 2.0 * member.box.extent[1] + faceSize;
          for (std::size_t k = 0; k < chains.size(); ++k)
          {
            const double length = chainLength(chains[k], closed[k]);
            if (distanceToChain(chains[k], contact.point) <= reach && length > bestLength)
            {
              best = static_cast<int>(k);
              bestLength = length;
            }
          }
          if (best >= 0)
          {
            break;
          }
        }
        JointMarker seam;
        seam.contact = static_cast<int>(c);
        seam.type = contact.jointType;
        if (best >= 0)
        {
          seam.points = chains[static_cast<std::size_t>(best)];
          seam.closed = closed[static_cast<std::size_t>(best)];
        }
        else
        {
          // No loop round the member near the contact (members side by
          // side, a sheet on a frame): a bead along the member through the
          // contact point, where both parts' shadows on that line overlap.
          const Eigen::Vector3d d = member.box.axes.col(0);
          const double lo = std::max(member.box.center.dot(d) - 0.5 * sizeAlong(member.box, d),
            other.center.dot(d) - 0.5 * sizeAlong(other, d));
          const double hi = std::min(member.box.center.dot(d) + 0.5 * sizeAlong(member.box, d),
            other.center.dot(d) + 0.5 * sizeAlong(other, d));
          if (!(hi > lo))
          {
            skip("no seam found where " + name(small) + " meets " + name(large));
            continue;
          }
          const double at = contact.point.dot(d);
          seam.points = { contact.point + (lo - at) * d, contact.point + (hi - at) * d };
        }
        report.markers.push_back(std::move(seam));
        marked = true;
        break;
      }
      case JointKind::Bolt:
      case JointKind::Screw:
      case JointKind::Rivet:
      {
        double faceSize = 0.0;
        const Eigen::Vector3d normal = contactFaceNormal(
          faceBox, model.parts[static_cast<std::size_t>(end)], contact.point, faceSize);
        const double radius = std::min(faceSize, endBox.extent[2]) / 6.0;
        // In from the face part's far side: across its wall where it is
        // thinner than its box (a moulded shell's box is as deep as the seat
        // is curved).
        const double wall = model.parts[static_cast<std::size_t>(face)].thickness;
        double across = wall > 0.0 ? std::min(faceSize, wall) : faceSize;
        // Into the end part by three times the wall it holds or six of its
        // diameters, whichever is more (the thread's bite), within half the
        // end part; and no longer than a fastener one can buy
        // (fastenerLength): the bite gives way to the wall down to a quarter
        // of that length, and where the wall is thicker than the rest, the
        // fastener is sunk into a counterbore.
        const double longest = fastenerLength(kind) / options.millimetresPerUnit;
        const double intoEnd = std::min({ std::max(3.0 * across, 12.0 * radius),
          0.5 * sizeAlong(endBox, normal), std::max(longest - across, 0.25 * longest) });
        across = std::min(across, longest - intoEnd);
        Eigen::Vector3d entry = contact.point - across * normal;
        Eigen::Vector3d tip = contact.point + intoEnd * normal;
        // The axis runs only where it is inside the two parts: a face part's
        // box can be deeper than the part is where the fastener goes in (a
        // slanted rail, a curved back), and an axis standing in the air reads
        // as a pin sticking out. Kept whole where either part is no solid or
        // the clipped axis would be short.
        if (solid(face) && solid(end) && across + intoEnd > 0.0)
        {
          const int steps = 48;
          auto at = [&](double t) { return Eigen::Vector3d(entry + t * (tip - entry)); };
          auto inside = [&](double t) { return probe(face).contains(at(t)) || probe(end).contains(at(t)); };
          const double middle = across / (across + intoEnd); // the contact point
          double lo = middle, hi = middle;
          for (int k = 1; k <= steps && inside(middle - middle * k / steps); ++k)
          {
            lo = middle - middle * k / steps;
          }
          for (int k = 1; k <= steps && inside(middle + (1.0 - middle) * k / steps); ++k)
          {
            hi = middle + (1.0 - middle) * k / steps;
          }
          if (hi - lo >= 0.25)
          {
            const Eigen::Vector3d a = at(lo), b = at(hi);
            entry = a;
            tip = b;
          }
        }
        JointMarker axis;
        axis.contact = static_cast<int>(c);
        axis.type = contact.jointType;
        axis.points = { entry, tip };
        JointMarker ring = axis;
        ring.points.clear();
        ring.closed = true;
        const Eigen::Vector3d u = anyNormal(normal), v = normal.cross(u);
        for (int k = 0; k < 24; ++k)
        {
          const double angle = 2.0 * M_PI * k / 24.0;
          ring.points.push_back(entry + radius * (std::cos(angle) * u + std::sin(angle) * v));
        }
        report.markers.push_back(std::move(axis));
        report.markers.push_back(std::move(ring));
        marked = true;
        break;
      }
      default:
        ++report.otherTypes;
        report.status[c] = "fitted";
        report.notes[c] = report.notes[c].empty() ? "hardware fitted at assembly, not cut"
                                                  : report.notes[c] + "; hardware fitted at assembly, not cut";
        done = true;
        continue;
    }
    if (!marked)
    {
      if (!apply(cuts))
      {
        skip(failure);
        continue;
      }
      ++report.formed;
      for (const Cut& cut : cuts)
      {
        partBoxes[static_cast<std::size_t>(cut.part)] = meshBox(*solid(cut.part));
      }
    }
    done = true;
    for (const auto& [part, box] : takes)
    {
      taken[static_cast<std::size_t>(part)].push_back({ box, static_cast<int>(c) });
    }
    for (Part& dowel : made)
    {
      dowels.push_back(std::move(dowel));
    }
    report.status[c] = marked ? "marked" : "cut";
    ++report.formedByType[jointTag(kind)];
    }
    std::string why;
    for (const std::string& f : failures)
    {
      why += (why.empty() ? "" : "; ") + f;
    }
    if (!failures.empty())
    {
      report.notes[c] = report.notes[c].empty() ? why : report.notes[c] + "; " + why;
    }
    if (!done)
    {
      model.contacts[c].jointType = inferred;
      report.status[c] = "not formed";
      report.skippedContacts.push_back(static_cast<int>(c));
      report.skippedReasons.push_back(why);
      warnings.push_back("joint " + std::to_string(c) + " (" + inferred + ") not formed: " + why);
    }
    else if (!failures.empty())
    {
      report.notes[c] += "; made as " + std::string(jointTag(kind)) + " instead";
    }
    if (done && !needed.empty())
    {
      report.notes[c] = report.notes[c].empty() ? needed : needed + "; " + report.notes[c];
      ++jointsNeeded;
    }
  }
  if (jointsNeeded > 0)
  {
    warnings.push_back(std::to_string(jointsNeeded) +
      " contacts inferred as none were given a joint: nothing else held their parts together "
      "(the joint list names them)");
  }
  for (int p : changed)
  {
    if (solids[static_cast<std::size_t>(p)])
    {
      toPart(*solids[static_cast<std::size_t>(p)], model.parts[static_cast<std::size_t>(p)]);
    }
  }
  report.formedParts.assign(changed.begin(), changed.end());
  // Dowels of one size are congruent: one row of the cut list.
  std::map<std::pair<long long, long long>, int> firstOfSize;
  for (Part& dowel : dowels)
  {
    const int index = model.numberOfParts();
    const double unit = 1e-9 * std::max(model.scale, 1e-300);
    const std::pair<long long, long long> size{ std::llround(dowel.box.extent[0] / unit),
      std::llround(dowel.box.extent[2] / unit) };
    const auto it = firstOfSize.find(size);
    if (it == firstOfSize.end())
    {
      firstOfSize[size] = index;
    }
    else
    {
      model.repetitions.push_back({ { it->second, index } });
    }
    model.parts.push_back(std::move(dowel));
    report.addedParts.push_back(index);
  }
  range.report(1.0);
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return Status::success();
}

} // namespace mesh2fab
