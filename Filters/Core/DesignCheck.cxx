#include "DesignCheck.h"

#include "AngleOptimization.h"
#include "DisjointSets.h"
#include "Geometry.h"
#include "JointForming.h"
#include "MeshIndex.h"
#include "Parallel.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <map>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <random>
#include <set>
#include <tuple>

namespace mesh2fab
{

namespace
{
// Every part's triangles as one mesh.
void wholeMesh(const Model& model, Eigen::MatrixX3d& vertices, Eigen::MatrixX3i& faces)
{
  Eigen::Index nv = 0, nf = 0;
  for (const Part& p : model.parts)
  {
    nv += p.vertices.rows();
    nf += p.faces.rows();
  }
  vertices.resize(nv, 3);
  faces.resize(nf, 3);
  Eigen::Index v = 0, f = 0;
  for (const Part& p : model.parts)
  {
    vertices.middleRows(v, p.vertices.rows()) = p.vertices;
    faces.middleRows(f, p.faces.rows()) = p.faces.array() + static_cast<int>(v);
    v += p.vertices.rows();
    f += p.faces.rows();
  }
}

// The lowest point of a mesh's surface (its height along `up` less `floor`)
// over the disc of `radius` about `centre` in the plane across `up`: exact
// over each triangle, whose height is linear on the convex piece the disc
// cuts from it (its lowest is at a corner inside the disc, where an edge
// leaves the disc, or where the disc's rim is lowest inside the triangle).
// Infinity where no triangle reaches into the disc.
double lowestOverDisc(const Eigen::MatrixX3d& vertices,
  const Eigen::MatrixX3i& faces,
  const Eigen::Vector3d& up,
  double floor,
  const Eigen::Vector3d& centre,
  double radius)
{
  const Eigen::Vector3d u = up.unitOrthogonal(), w = up.cross(u);
  const Eigen::Vector2d f(centre.dot(u), centre.dot(w));
  const double r2 = radius * radius;
  double lowest = std::numeric_limits<double>::infinity();
  for (Eigen::Index t = 0; t < faces.rows(); ++t)
  {
    std::array<Eigen::Vector2d, 3> q;
    std::array<double, 3> h;
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (int k = 0; k < 3; ++k)
    {
      const Eigen::Vector3d x = vertices.row(faces(t, k)).transpose();
      q[k] = Eigen::Vector2d(x.dot(u), x.dot(w)) - f;
      h[k] = x.dot(up) - floor;
      lo = lo.cwiseMin(q[k]);
      hi = hi.cwiseMax(q[k]);
    }
    if ((lo.array() > radius).any() || (hi.array() < -radius).any() ||
      *std::min_element(h.begin(), h.end()) >= lowest)
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      const Eigen::Vector2d& a = q[k];
      const Eigen::Vector2d d = q[(k + 1) % 3] - a;
      if (a.squaredNorm() <= r2)
      {
        lowest = std::min(lowest, h[k]);
      }
      // Where the edge crosses the rim: |a + s d|^2 = r^2.
      const double A = d.squaredNorm(), B = a.dot(d), C = a.squaredNorm() - r2;
      const double disc = B * B - A * C;
      if (A > 0.0 && disc >= 0.0)
      {
        for (double s : { (-B - std::sqrt(disc)) / A, (-B + std::sqrt(disc)) / A })
        {
          if (s >= 0.0 && s <= 1.0)
          {
            lowest = std::min(lowest, h[k] + s * (h[(k + 1) % 3] - h[k]));
          }
        }
      }
    }
    // Inside the triangle: its height's planar gradient says where on the
    // disc it is lowest (the centre where the triangle is level).
    const Eigen::Vector2d e1 = q[1] - q[0], e2 = q[2] - q[0];
    const double det = e1.x() * e2.y() - e1.y() * e2.x();
    if (std::abs(det) <= 1e-14 * (e1.squaredNorm() + e2.squaredNorm()))
    {
      continue; // seen edge-on from above: its edges said all
    }
    // h(p) = h0 + g . (p - q0), with g from the two edges.
    const Eigen::Vector2d g((e2.y() * (h[1] - h[0]) - e1.y() * (h[2] - h[0])) / det,
      (e1.x() * (h[2] - h[0]) - e2.x() * (h[1] - h[0])) / det);
    const Eigen::Vector2d p = g.squaredNorm() > 0.0 ? Eigen::Vector2d(-radius * g.normalized())
                                                   : Eigen::Vector2d::Zero();
    const Eigen::Vector2d x = p - q[0];
    const double b1 = (x.x() * e2.y() - x.y() * e2.x()) / det, b2 = (e1.x() * x.y() - e1.y() * x.x()) / det;
    if (b1 >= 0.0 && b2 >= 0.0 && b1 + b2 <= 1.0)
    {
      lowest = std::min(lowest, h[0] + g.dot(x));
    }
  }
  return lowest;
}

double percentile95(std::vector<double>& values)
{
  if (values.empty())
  {
    return 0.0;
  }
  const std::size_t k = static_cast<std::size_t>(std::ceil(0.95 * values.size())) - 1;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

// The 95th percentile of the distances from samples of `from` to `to`.
double oneSided95(const Eigen::MatrixX3d& fv,
  const Eigen::MatrixX3i& ff,
  const MeshIndex& to,
  int samples,
  unsigned seed)
{
  std::mt19937_64 generator(seed);
  const auto points = sampleSurface(fv, ff, static_cast<std::size_t>(std::max(1, samples)), generator);
  std::vector<double> d;
  d.reserve(points.size());
  for (const auto& s : points)
  {
    d.push_back(std::sqrt(to.squaredDistance(s.position)));
  }
  return percentile95(d);
}

std::string partList(const Model& model, const std::vector<int>& parts, std::size_t most = 6)
{
  std::string s;
  for (std::size_t k = 0; k < parts.size() && k < most; ++k)
  {
    s += (k ? ", '" : "'") + model.parts[static_cast<std::size_t>(parts[k])].name + "'";
  }
  if (parts.size() > most)
  {
    s += " and " + std::to_string(parts.size() - most) + " more";
  }
  return s;
}
} // namespace

double surfaceDistance95(const Model& a, const Model& b, int samples, unsigned seed, int threads)
{
  Eigen::MatrixX3d av, bv;
  Eigen::MatrixX3i af, bf;
  wholeMesh(a, av, af);
  wholeMesh(b, bv, bf);
  const MeshIndex ai(av, af), bi(bv, bf);
  if (!ai.valid() || !bi.valid())
  {
    return std::numeric_limits<double>::infinity();
  }
  // The two sides on two threads (each reads its own index).
  std::array<double, 2> side{ { 0.0, 0.0 } };
  parallelFor(2,
    [&](int k)
    {
      side[static_cast<std::size_t>(k)] =
        k == 0 ? oneSided95(av, af, bi, samples, seed) : oneSided95(bv, bf, ai, samples, seed + 1);
    },
    ProgressRange(ProgressCallback()),
    threads);
  return std::max(side[0], side[1]);
}

std::vector<int> floatingParts(const Model& model, double touchFraction)
{
  const int n = model.numberOfParts();
  DisjointSets sets(static_cast<std::size_t>(n));
  for (const Contact& c : model.contacts)
  {
    if (c.parts[0] >= 0 && c.parts[1] >= 0 && c.parts[0] < n && c.parts[1] < n)
    {
      sets.unite(c.parts[0], c.parts[1]);
    }
  }
  // Parts a stage added without contacts (dowels) or moved into touch: by
  // distance, for the pairs not yet joined whose boxes come near.
  const double reach = touchFraction * model.scale;
  std::vector<AlignedBox> boxes;
  for (const Part& part : model.parts)
  {
    boxes.push_back(boundingBox(part.vertices).inflated(0.5 * reach));
  }
  std::vector<std::unique_ptr<MeshIndex>> indices(static_cast<std::size_t>(n));
  std::vector<double> areas;
  for (const Part& part : model.parts)
  {
    areas.push_back(part.area > 0.0 ? part.area : surfaceArea(part.vertices, part.faces));
  }
  for (const auto& [a, b] : meetingBoxPairs(boxes))
  {
    if (sets.find(a) == sets.find(b))
    {
      continue;
    }
    // The smaller part's surface sampled against the larger one's (200
    // samples on a table top would seldom come near a dowel in it).
    const bool aSmaller = areas[static_cast<std::size_t>(a)] <= areas[static_cast<std::size_t>(b)];
    const int small = aSmaller ? a : b, large = aSmaller ? b : a;
    const Part& pa = model.parts[static_cast<std::size_t>(small)];
    auto& index = indices[static_cast<std::size_t>(large)];
    if (!index)
    {
      const Part& pb = model.parts[static_cast<std::size_t>(large)];
      index = std::make_unique<MeshIndex>(pb.vertices, pb.faces);
    }
    std::mt19937_64 generator(static_cast<std::uint64_t>(a) * 7919u + static_cast<std::uint64_t>(b));
    for (const auto& s : sampleSurface(pa.vertices, pa.faces, 200, generator))
    {
      if (index->squaredDistance(s.position) <= reach * reach)
      {
        sets.unite(a, b);
        break;
      }
    }
  }
  // The largest group by surface area: a model's main structure, not a heap of screws.
  std::vector<double> weight(static_cast<std::size_t>(n), 0.0);
  for (int p = 0; p < n; ++p)
  {
    weight[static_cast<std::size_t>(sets.find(p))] += areas[static_cast<std::size_t>(p)];
  }
  const int main = static_cast<int>(
    std::max_element(weight.begin(), weight.end()) - weight.begin());
  std::vector<int> floating;
  for (int p = 0; p < n; ++p)
  {
    if (sets.find(p) != sets.find(main))
    {
      floating.push_back(p);
    }
  }
  return floating;
}

Status checkDesign(const Model& input,
  const Model& output,
  const DesignCheckOptions& options,
  DesignCheckResult& result,
  Warnings& warnings,
  const ProgressCallback& progress)
{
  result = DesignCheckResult();
  if (input.parts.empty() || output.parts.empty())
  {
    return Status::error("the design check needs the input model and a stage's output, both with parts");
  }
  if (!input.analysed || !output.analysed || !(input.scale > 0.0))
  {
    return Status::error("the design check needs analysed models: run part analysis first");
  }
  if (options.samples < 1 || !(options.hd95Limit >= 0.0) || !(options.boxTolerance >= 0.0) ||
    !(options.floorTolerance >= 0.0) || !(options.interferenceLimit >= 0.0) ||
    !(options.millimetresPerUnit >= 0.0))
  {
    return Status::error("the design check's samples and thresholds must be positive");
  }
  const StockTable& stock = options.stock ? *options.stock : defaultStockTable();
  const ProgressRange range(progress);

  // Shape kept.
  result.hd95 = surfaceDistance95(input, output, options.samples, options.seed, options.threads) / input.scale;
  if (!range.report(0.3))
  {
    return Status::aborted();
  }
  Eigen::MatrixX3d iv, ov;
  Eigen::MatrixX3i unused, of;
  wholeMesh(input, iv, unused);
  wholeMesh(output, ov, of);
  const AlignedBox ib = boundingBox(iv), ob = boundingBox(ov);
  for (int k = 0; k < 3; ++k)
  {
    const double a = ib.max[k] - ib.min[k], b = ob.max[k] - ob.min[k];
    result.boxRatio[k] = a > 0.0 ? b / a : (b > 0.0 ? std::numeric_limits<double>::infinity() : 1.0);
  }

  // The floor.
  result.up = input.up.squaredNorm() > 0.0 ? Eigen::Vector3d(input.up.normalized())
                                           : detectUpDirection(input);
  const Eigen::VectorXd ih = iv * result.up, oh = ov * result.up;
  const double height = ih.maxCoeff() - ih.minCoeff();
  result.floorDepth =
    height > 0.0 ? std::max(0.0, ih.minCoeff() - oh.minCoeff()) / height : 0.0;
  // The feet: each input part with points on the input's floor stands on
  // them; the output's surface must reach its own floor near there.
  if (height > 0.0)
  {
    const double tolerance = options.floorTolerance * height;
    const double radius = options.footRadius * input.scale;
    const double inFloor = ih.minCoeff(), outFloor = oh.minCoeff();
    auto planar = [&](const Eigen::Vector3d& x) -> Eigen::Vector3d { return x - x.dot(result.up) * result.up; };
    for (int p = 0; p < input.numberOfParts(); ++p)
    {
      // The part's points on the floor, grouped into feet (a frame with two
      // legs stands on two): points within half the radius of each other.
      const Part& part = input.parts[static_cast<std::size_t>(p)];
      std::vector<Eigen::Vector3d> ground;
      for (Eigen::Index v = 0; v < part.vertices.rows(); ++v)
      {
        const Eigen::Vector3d x = part.vertices.row(v).transpose();
        if (x.dot(result.up) - inFloor <= tolerance)
        {
          ground.push_back(planar(x));
        }
      }
      if (ground.size() > 1500)
      {
        // A fine mesh: every k-th point is enough to tell its feet apart.
        const std::size_t stride = ground.size() / 1000 + 1;
        std::vector<Eigen::Vector3d> fewer;
        for (std::size_t a = 0; a < ground.size(); a += stride)
        {
          fewer.push_back(ground[a]);
        }
        ground.swap(fewer);
      }
      DisjointSets feet(static_cast<int>(ground.size()));
      for (std::size_t a = 0; a < ground.size(); ++a)
      {
        for (std::size_t b = a + 1; b < ground.size(); ++b)
        {
          if ((ground[a] - ground[b]).norm() <= 0.5 * radius)
          {
            feet.unite(static_cast<int>(a), static_cast<int>(b));
          }
        }
      }
      // Each foot in cells of the disc's radius across the floor, a point
      // where the foot is in each (the mean of its ground points there): a
      // long foot (a runner, a U-shaped base) has points along it, where
      // its mean may lie off the part. The foot stands where the output
      // reaches the floor over half of them (the lower median): a runner a little
      // shorter still stands, one lifted off, or tipped up, does not.
      const Eigen::Vector3d across = result.up.unitOrthogonal(), along = result.up.cross(across);
      std::map<std::tuple<int, long long, long long>, std::pair<Eigen::Vector3d, int>> cells;
      for (std::size_t a = 0; a < ground.size(); ++a)
      {
        const auto key = std::make_tuple(feet.find(static_cast<int>(a)),
          static_cast<long long>(std::floor(ground[a].dot(across) / radius)),
          static_cast<long long>(std::floor(ground[a].dot(along) / radius)));
        auto& [sum, count] = cells.try_emplace(key, Eigen::Vector3d::Zero(), 0).first->second;
        sum += ground[a];
        ++count;
      }
      std::map<int, std::vector<double>> lows; // per foot, over its cells
      for (const auto& [key, cell] : cells)
      {
        // The output's surface over the point, not only its corners: a
        // replaced leg's few vertices may all lie off the disc.
        lows[std::get<0>(key)].push_back(
          lowestOverDisc(ov, of, result.up, outFloor, cell.first / cell.second, radius));
      }
      bool lifted = false;
      for (auto& [root, low] : lows)
      {
        // The lower median: a foot of two cells stands on either.
        const std::size_t middle = (low.size() - 1) / 2;
        std::nth_element(low.begin(), low.begin() + static_cast<std::ptrdiff_t>(middle), low.end());
        const double lowest = low[middle];
        if (lowest > tolerance)
        {
          lifted = true;
          result.feetLift = std::max(result.feetLift, std::isfinite(lowest) ? lowest / height : 1.0);
        }
      }
      if (lifted)
      {
        result.liftedFeet.push_back(p);
      }
    }
  }

  // Floating parts.
  result.floatingInput = static_cast<int>(floatingParts(input, options.touchFraction).size());
  result.floating = floatingParts(output, options.touchFraction);

  // Closed parts and stock.
  result.millimetresPerUnit = options.millimetresPerUnit > 0.0
    ? options.millimetresPerUnit
    : detectMillimetresPerUnit(input.scale);
  const int n = output.numberOfParts();
  std::vector<char> solid(static_cast<std::size_t>(n), 0);
  std::vector<double> volume(static_cast<std::size_t>(n), 0.0);
  std::vector<std::string> reasons(static_cast<std::size_t>(n));
  if (!parallelFor(n,
        [&](int p)
        {
          const auto i = static_cast<std::size_t>(p);
          const Part& part = output.parts[i];
          solid[i] = isSolid(part, reasons[i]) ? 1 : 0;
          if (solid[i])
          {
            volume[i] = solidVolume(part);
          }
        },
        range.sub(0.3, 0.45),
        options.threads))
  {
    return Status::aborted();
  }
  for (int p = 0; p < n; ++p)
  {
    const Part& part = output.parts[static_cast<std::size_t>(p)];
    if (!solid[static_cast<std::size_t>(p)])
    {
      result.open.push_back(p);
      result.openReasons.push_back(reasons[static_cast<std::size_t>(p)]);
    }
    double t = 0.0, w = 0.0;
    partSection(part, result.millimetresPerUnit, t, w);
    result.sections.push_back({ { t, w } });
    const StockForm* form = stock.formFor(part.material, t, w);
    result.stockForms.push_back(form ? form->name : std::string());
    if (!form && part.material != Material::Unknown)
    {
      result.offStock.push_back(p);
    }
    if (!range.report(0.45 + 0.05 * (p + 1) / n))
    {
      return Status::aborted();
    }
  }

  // Interference between touching solids.
  if (options.interference)
  {
    std::vector<AlignedBox> boxes;
    for (const Part& part : output.parts)
    {
      boxes.push_back(boundingBox(part.vertices));
    }
    // The touching pairs of closed parts whose boxes meet, measured together
    // (each part made a solid once).
    std::vector<std::array<int, 2>> measured;
    for (std::size_t c = 0; c < output.contacts.size(); ++c)
    {
      const auto& pair = output.contacts[c].parts;
      if (pair[0] < 0 || pair[1] < 0 || pair[0] >= n || pair[1] >= n ||
        !solid[static_cast<std::size_t>(pair[0])] || !solid[static_cast<std::size_t>(pair[1])])
      {
        continue;
      }
      measured.push_back(pair);
    }
    if (!range.report(0.55))
    {
      return Status::aborted();
    }
    std::vector<std::array<int, 2>> meeting;
    for (const auto& pair : measured)
    {
      if (boxes[static_cast<std::size_t>(pair[0])].intersects(boxes[static_cast<std::size_t>(pair[1])]))
      {
        meeting.push_back(pair);
      }
    }
    const ProgressRange measuring = range.sub(0.55, 1.0);
    const std::vector<double> volumes = intersectionVolumes(
      output.parts, meeting, [&measuring](double f) { return measuring.report(f); }, true, options.threads);
    if (volumes.size() != meeting.size())
    {
      return Status::aborted();
    }
    std::size_t next = 0;
    for (const auto& pair : measured)
    {
      InterferenceFigure figure;
      figure.parts = pair;
      if (next < meeting.size() && meeting[next] == pair)
      {
        figure.volume = volumes[next++];
      }
      const double smaller =
        std::min(volume[static_cast<std::size_t>(pair[0])], volume[static_cast<std::size_t>(pair[1])]);
      figure.ratio = smaller > 0.0 ? figure.volume / smaller : 0.0;
      result.maxInterference = std::max(result.maxInterference, figure.ratio);
      result.interference.push_back(figure);
    }
    if (!range.report(0.9))
    {
      return Status::aborted();
    }
    // Collisions: closed parts that do not touch in the design but whose
    // boxes meet (joints crossing inside a part), tested quickly first.
    std::set<std::array<int, 2>> touching;
    for (const auto& pair : measured)
    {
      touching.insert({ { std::min(pair[0], pair[1]), std::max(pair[0], pair[1]) } });
    }
    std::vector<std::array<int, 2>> near;
    for (const auto& pair : meetingBoxPairs(boxes))
    {
      if (solid[static_cast<std::size_t>(pair[0])] && solid[static_cast<std::size_t>(pair[1])] &&
        !touching.count(pair))
      {
        near.push_back(pair);
      }
    }
    const ProgressRange colliding = range.sub(0.9, 1.0);
    const std::vector<double> crossing = intersectionVolumes(
      output.parts, near, [&colliding](double f) { return colliding.report(f); }, true, options.threads);
    if (crossing.size() != near.size())
    {
      return Status::aborted();
    }
    for (std::size_t k = 0; k < near.size(); ++k)
    {
      const double smaller = std::min(
        volume[static_cast<std::size_t>(near[k][0])], volume[static_cast<std::size_t>(near[k][1])]);
      const double ratio = smaller > 0.0 ? crossing[k] / smaller : 0.0;
      if (ratio > options.interferenceLimit)
      {
        result.collisions.push_back({ near[k], crossing[k], ratio });
      }
    }
  }

  // The verdicts, a warning per failed check.
  result.shapeKept = result.hd95 <= options.hd95Limit;
  if (!result.shapeKept)
  {
    warnings.push_back("design check: the shape is not kept: hd95 " + decimals(result.hd95, 3) +
      " of the model's size (at most " + decimals(options.hd95Limit, 3) + ")");
  }
  result.boxKept = ((result.boxRatio.array() - 1.0).abs() <= options.boxTolerance).all();
  if (!result.boxKept)
  {
    warnings.push_back("design check: the bounding box changed: " + decimals(result.boxRatio[0], 2) +
      " x " + decimals(result.boxRatio[1], 2) + " x " + decimals(result.boxRatio[2], 2) +
      " of the input's (within " + decimals(100.0 * options.boxTolerance, 0) + "% wanted)");
  }
  result.floorKept = result.floorDepth <= options.floorTolerance && result.liftedFeet.empty();
  if (!result.floorKept)
  {
    // One warning for the check: below the floor, feet lifted, or both.
    std::string text = "design check: ";
    if (result.floorDepth > options.floorTolerance)
    {
      text += "parts reach " + decimals(100.0 * result.floorDepth, 1) + "% of the height below the floor";
    }
    if (!result.liftedFeet.empty())
    {
      std::string names;
      for (int p : result.liftedFeet)
      {
        names += (names.empty() ? "'" : ", '") + input.parts[static_cast<std::size_t>(p)].name + "'";
      }
      text += std::string(result.floorDepth > options.floorTolerance ? "; it" : "the result") +
        " does not stand where the input stood on " + names + " (up to " + decimals(100.0 * result.feetLift, 1) +
        "% of the height above the floor)";
    }
    warnings.push_back(text);
  }
  result.noFloating = static_cast<int>(result.floating.size()) <= result.floatingInput;
  if (!result.noFloating)
  {
    warnings.push_back("design check: " + std::to_string(result.floating.size()) +
      " parts touch nothing of the main structure (the input had " +
      std::to_string(result.floatingInput) + "): " + partList(output, result.floating));
  }
  std::vector<std::string> overlapping;
  for (const auto& f : result.interference)
  {
    if (f.ratio > options.interferenceLimit)
    {
      overlapping.push_back("'" + output.parts[static_cast<std::size_t>(f.parts[0])].name + "' and '" +
        output.parts[static_cast<std::size_t>(f.parts[1])].name + "' (" +
        decimals(100.0 * f.ratio, 1) + "%)");
    }
  }
  result.noInterference = overlapping.empty();
  result.noCollision = result.collisions.empty();
  if (!result.noCollision)
  {
    std::string list;
    for (std::size_t k = 0; k < result.collisions.size() && k < 6; ++k)
    {
      const auto& f = result.collisions[k];
      list += std::string(k ? ", " : "") + "'" +
        output.parts[static_cast<std::size_t>(f.parts[0])].name + "' and '" +
        output.parts[static_cast<std::size_t>(f.parts[1])].name + "' (" + decimals(100.0 * f.ratio, 1) +
        "%)";
    }
    warnings.push_back("design check: " + std::to_string(result.collisions.size()) +
      " pairs of parts that do not touch in the design cut into each other (joints crossing "
      "inside a part) by more than " +
      decimals(100.0 * options.interferenceLimit, 1) + "% of the smaller part: " + list);
  }
  if (!result.noInterference)
  {
    std::string list;
    for (std::size_t k = 0; k < overlapping.size() && k < 6; ++k)
    {
      list += (k ? ", " : "") + overlapping[k];
    }
    warnings.push_back("design check: " + std::to_string(overlapping.size()) +
      " touching pairs overlap by more than " + decimals(100.0 * options.interferenceLimit, 1) +
      "% of the smaller part: " + list);
  }
  result.closed = result.open.empty();
  if (!result.closed)
  {
    warnings.push_back("design check: " + std::to_string(result.open.size()) +
      " parts are not closed solids: " + partList(output, result.open) + " (first: " +
      result.openReasons.front() + ")");
  }
  result.inStock = result.offStock.empty();
  if (!result.inStock)
  {
    const int p = result.offStock.front();
    warnings.push_back("design check: " + std::to_string(result.offStock.size()) +
      " parts have a section no stock form of their material admits: " +
      partList(output, result.offStock) + " (first: " +
      decimals(result.sections[static_cast<std::size_t>(p)][0], 1) + " x " +
      decimals(result.sections[static_cast<std::size_t>(p)][1], 1) + " mm of " +
      materialName(output.parts[static_cast<std::size_t>(p)].material) + ")");
  }
  range.report(1.0);
  return Status::success();
}

} // namespace mesh2fab
