// The one translation unit of CGAL's corefinement (heavy to compile).
#include "JointForming.h"

#include "Joints.h"
#include "Primitives.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <Eigen/Geometry>

#include <chrono>
#include <map>
#include <optional>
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
// its volume. False with the reason when it is not one.
bool toSolid(const Part& part, Mesh& mesh, std::string& reason)
{
  std::vector<Point> points;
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
  mesh.clear();
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  if (!CGAL::is_closed(mesh))
  {
    reason = "is not closed";
    return false;
  }
  if (PMP::does_self_intersect(mesh))
  {
    reason = "intersects itself";
    return false;
  }
  if (!PMP::does_bound_a_volume(mesh))
  {
    reason = "does not bound a volume";
    return false;
  }
  PMP::orient_to_bound_a_volume(mesh);
  return true;
}

void toPart(const Mesh& mesh, Part& part)
{
  std::map<Mesh::Vertex_index, int> index;
  part.vertices.resize(static_cast<Eigen::Index>(mesh.number_of_vertices()), 3);
  int v = 0;
  for (const auto vertex : mesh.vertices())
  {
    const Point& p = mesh.point(vertex);
    part.vertices.row(v) << CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z());
    index[vertex] = v++;
  }
  part.faces.resize(static_cast<Eigen::Index>(mesh.number_of_faces()), 3);
  int f = 0;
  for (const auto face : mesh.faces())
  {
    int k = 0;
    for (const auto vertex : CGAL::vertices_around_face(mesh.halfedge(face), mesh))
    {
      if (k < 3)
      {
        part.faces(f, k) = index[vertex];
      }
      ++k;
    }
    ++f;
  }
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

double volumeOf(const Mesh& mesh)
{
  return std::abs(CGAL::to_double(PMP::volume(mesh)));
}

} // namespace

bool isSolid(const Part& part, std::string& reason)
{
  Mesh mesh;
  return toSolid(part, mesh, reason);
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
  if (!PMP::corefine_and_compute_intersection(ma, mb, out))
  {
    return 0.0;
  }
  return volumeOf(out);
}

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
  std::set<int> formed;
  const std::size_t count = model.contacts.size();
  for (std::size_t c = 0; c < count; ++c)
  {
    if (!range.report(static_cast<double>(c) / std::max<std::size_t>(1, count)))
    {
      return Status::aborted();
    }
    const Contact& contact = model.contacts[c];
    if (contact.jointType.empty() || contact.jointType == "none")
    {
      continue;
    }
    OrientedBox block;
    if (contact.jointType != "mortise_and_tenon" ||
      !tenonBlock(model, contact, options.sizes, block))
    {
      ++report.otherTypes;
      continue;
    }
    auto skip = [&](const std::string& why)
    {
      report.skippedContacts.push_back(static_cast<int>(c));
      report.skippedReasons.push_back(why);
      warnings.push_back("joint " + std::to_string(c) + " not formed: " + why);
    };
    Mesh* tenon = solid(contact.tenonPart);
    Mesh* mortise = solid(contact.mortisePart);
    const std::string& tenonName = model.parts[static_cast<std::size_t>(contact.tenonPart)].name;
    const std::string& mortiseName =
      model.parts[static_cast<std::size_t>(contact.mortisePart)].name;
    if (!tenon)
    {
      skip(
        "tenon part '" + tenonName + "' " + notSolid[static_cast<std::size_t>(contact.tenonPart)]);
      continue;
    }
    if (!mortise)
    {
      skip("mortise part '" + mortiseName + "' " +
        notSolid[static_cast<std::size_t>(contact.mortisePart)]);
      continue;
    }
    // The tenon reaches a little back into its part so that the union has no
    // coplanar shoulder; the mortise is the tenon grown by the clearance on
    // its sides and at its end.
    const double overlap = 0.1 * block.extent[0];
    const Eigen::Vector3d along = block.axes.col(0);
    Mesh peg = boxMesh(block.center - 0.5 * overlap * along,
      block.axes,
      Eigen::Vector3d(block.extent[0] + overlap, block.extent[1], block.extent[2]));
    Mesh hole = boxMesh(block.center + 0.5 * (clearance - overlap) * along,
      block.axes,
      Eigen::Vector3d(block.extent[0] + overlap + clearance,
        block.extent[1] + 2.0 * clearance,
        block.extent[2] + 2.0 * clearance));
    Mesh tenonCopy = *tenon, mortiseCopy = *mortise;
    Mesh joined, cut;
    const bool united = PMP::corefine_and_compute_union(tenonCopy, peg, joined);
    const bool carved = united && PMP::corefine_and_compute_difference(mortiseCopy, hole, cut);
    if (!united || !carved || !CGAL::is_closed(joined) || !CGAL::is_closed(cut))
    {
      skip("the CSG of '" + tenonName + "' and '" + mortiseName + "' failed");
      continue;
    }
    *tenon = std::move(joined);
    *mortise = std::move(cut);
    formed.insert(contact.tenonPart);
    formed.insert(contact.mortisePart);
    ++report.formed;
  }
  for (int p : formed)
  {
    toPart(*solids[static_cast<std::size_t>(p)], model.parts[static_cast<std::size_t>(p)]);
  }
  report.formedParts.assign(formed.begin(), formed.end());
  range.report(1.0);
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return Status::success();
}

} // namespace mesh2fab
