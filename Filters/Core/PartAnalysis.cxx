#include "PartAnalysis.h"

#include "Geometry.h"
#include "MeshIndex.h"
#include "Parallel.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <numeric>
#include <random>
#include <sstream>
#include <tuple>

namespace mesh2fab
{

namespace
{

std::string partLabel(const Model& model, int i)
{
  std::ostringstream out;
  out << "part " << i;
  if (!model.parts[static_cast<std::size_t>(i)].name.empty())
  {
    out << " '" << model.parts[static_cast<std::size_t>(i)].name << "'";
  }
  return out.str();
}

// A generator whose stream depends only on the seed and the given keys, so that
// results do not depend on the order in which parts or pairs are visited.
std::mt19937_64 seededGenerator(std::uint64_t seed, std::uint64_t a, std::uint64_t b = 0)
{
  std::seed_seq sequence{ static_cast<std::uint32_t>(seed),
    static_cast<std::uint32_t>(seed >> 32),
    static_cast<std::uint32_t>(a),
    static_cast<std::uint32_t>(b) };
  return std::mt19937_64(sequence);
}

// What the analysis keeps per part while it runs.
struct PartCache
{
  AlignedBox bounds;
  std::vector<AlignedBox> faceBounds;
  MeshIndex index;
  std::vector<SurfaceSample> repetitionSamples;

  PartCache(const Part& part)
    : index(part.vertices, part.faces)
  {
    bounds = boundingBox(part.vertices);
    faceBounds.reserve(static_cast<std::size_t>(part.faces.rows()));
    for (int f = 0; f < static_cast<int>(part.faces.rows()); ++f)
    {
      faceBounds.push_back(triangleBox(part.vertices, part.faces, f));
    }
  }

  std::vector<int> facesIn(const AlignedBox& region) const
  {
    std::vector<int> faces;
    for (std::size_t f = 0; f < faceBounds.size(); ++f)
    {
      if (faceBounds[f].intersects(region))
      {
        faces.push_back(static_cast<int>(f));
      }
    }
    return faces;
  }
};

// Voted thickness d* of section 4.1. Rays leave each sample along the inward and
// the outward normal and the nearer hit counts, so that the vote does not depend
// on the orientation of the triangles (real meshes are often inconsistent).
double voteThickness(const Part& part,
  const PartCache& cache,
  double scale,
  const PartAnalysisOptions& options,
  std::mt19937_64& generator,
  int& hits)
{
  const auto samples = sampleSurface(part.vertices,
    part.faces,
    static_cast<std::size_t>(std::max(0, options.thicknessSamples)),
    generator);
  const double minDistance = 1e-7 * scale;
  std::vector<double> distances;
  distances.reserve(samples.size());
  for (const auto& s : samples)
  {
    const Eigen::Vector3d n = triangleNormal(part.vertices, part.faces, s.face);
    if (n.squaredNorm() == 0.0)
    {
      continue;
    }
    double best = std::numeric_limits<double>::infinity();
    cache.index.nearestHitAlongLine(s.position, n, s.face, minDistance, best);
    if (std::isfinite(best))
    {
      distances.push_back(best);
    }
  }
  hits = static_cast<int>(distances.size());
  if (distances.empty())
  {
    return 0.0;
  }
  const double binWidth = std::max(options.thicknessBinFraction, 1e-9) * scale; // relative: any unit
  std::map<long long, std::pair<int, double>> bins; // bin -> (votes, sum of distances)
  for (double d : distances)
  {
    auto& bin = bins[static_cast<long long>(std::floor(d / binWidth))];
    bin.first += 1;
    bin.second += d;
  }
  auto winner = bins.begin();
  for (auto it = bins.begin(); it != bins.end(); ++it)
  {
    if (it->second.first > winner->second.first)
    {
      winner = it; // ties keep the thinner bin (map order)
    }
  }
  return winner->second.second / winner->second.first;
}

// Direction of part i at a contact point for the contact angle (section 4.2);
// zero when the part is neither linear nor curvilinear.
Eigen::Vector3d directionAtContact(const Part& part,
  const PartCache& cache,
  const Eigen::Vector3d& point,
  double scale,
  const PartAnalysisOptions& options,
  std::mt19937_64& generator)
{
  if (part.shapeClass == ShapeClass::Linear)
  {
    return part.box.axes.col(0);
  }
  if (part.shapeClass != ShapeClass::Curvilinear)
  {
    return Eigen::Vector3d::Zero();
  }
  const double radius = options.angleNeighborhoodFraction * scale;
  AlignedBox ball;
  ball.extend(point);
  ball = ball.inflated(radius);
  const auto faces = cache.facesIn(ball);
  if (faces.empty())
  {
    return Eigen::Vector3d::Zero();
  }
  const auto samples =
    sampleSurfaceBySpacing(part.vertices, part.faces, radius / 10.0, 4000, generator, faces);
  std::vector<Eigen::Vector3d> local;
  for (const auto& s : samples)
  {
    if ((s.position - point).squaredNorm() <= radius * radius)
    {
      local.push_back(s.position);
    }
  }
  return principalDirection(local);
}

// The contact between parts i and j, if their minimum distance is under d_c.
bool detectContact(const Model& model,
  const std::vector<std::unique_ptr<PartCache>>& caches,
  int i,
  int j,
  double contactDistance,
  const PartAnalysisOptions& options,
  Contact& contact)
{
  const auto& ci = *caches[static_cast<std::size_t>(i)];
  const auto& cj = *caches[static_cast<std::size_t>(j)];
  const AlignedBox region =
    ci.bounds.inflated(contactDistance).intersection(cj.bounds.inflated(contactDistance));
  if (region.empty())
  {
    return false;
  }
  const double spacing = std::max(contactDistance * options.contactSampleSpacing, 1e-9 * model.scale);
  const double limit2 = contactDistance * contactDistance;
  double minDistance2 = std::numeric_limits<double>::infinity();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::size_t count = 0;
  Eigen::Vector3d vertexSum = Eigen::Vector3d::Zero();
  std::size_t vertexCount = 0;

  auto gather = [&](int a, const PartCache& from, const PartCache& to, std::uint64_t key)
  {
    const Part& part = model.parts[static_cast<std::size_t>(a)];
    const auto faces = from.facesIn(region);
    if (faces.empty())
    {
      return;
    }
    auto generator = seededGenerator(options.seed, key, static_cast<std::uint64_t>(a));
    const auto samples = sampleSurfaceBySpacing(part.vertices,
      part.faces,
      spacing,
      static_cast<std::size_t>(std::max(1, options.maxContactSamples)),
      generator,
      faces);
    for (const auto& s : samples)
    {
      if (!region.contains(s.position))
      {
        continue;
      }
      const double d2 = to.index.squaredDistance(s.position);
      if (d2 < limit2)
      {
        minDistance2 = std::min(minDistance2, d2);
        sum += s.position;
        ++count;
      }
    }
    // Vertices catch the minimum distance at corners that samples may miss.
    std::vector<char> seen(static_cast<std::size_t>(part.vertices.rows()), 0);
    for (int f : faces)
    {
      for (int k = 0; k < 3; ++k)
      {
        const int v = part.faces(f, k);
        if (seen[static_cast<std::size_t>(v)])
        {
          continue;
        }
        seen[static_cast<std::size_t>(v)] = 1;
        const Eigen::Vector3d p = part.vertices.row(v).transpose();
        if (!region.contains(p))
        {
          continue;
        }
        const double d2 = to.index.squaredDistance(p);
        if (d2 < limit2)
        {
          minDistance2 = std::min(minDistance2, d2);
          vertexSum += p;
          ++vertexCount;
        }
      }
    }
  };
  const std::uint64_t key = (static_cast<std::uint64_t>(i) << 32) | static_cast<std::uint64_t>(j);
  gather(i, ci, cj, key);
  gather(j, cj, ci, key);
  if (!std::isfinite(minDistance2))
  {
    return false;
  }
  contact.parts = { { i, j } };
  contact.distance = std::sqrt(minDistance2);
  // c_ij: barycentre of the dense samples of both parts within d_c.
  contact.point = count > 0 ? Eigen::Vector3d(sum / static_cast<double>(count))
                            : Eigen::Vector3d(vertexSum / static_cast<double>(vertexCount));
  return true;
}

// The rigid maps (rotation about the centres, possibly a reflection) that take
// part a's OBB onto part b's, over the axis sign and equal-extent permutation
// ambiguities.
std::vector<Eigen::Matrix3d> boxAlignments(const OrientedBox& a,
  const OrientedBox& b,
  double tolerance,
  bool mirrored)
{
  std::vector<std::array<int, 3>> permutations;
  std::array<int, 3> p{ { 0, 1, 2 } };
  do
  {
    bool compatible = true;
    for (int k = 0; k < 3; ++k)
    {
      compatible = compatible && std::abs(a.extent[k] - b.extent[p[k]]) <= tolerance;
    }
    if (compatible)
    {
      permutations.push_back(p);
    }
  } while (std::next_permutation(p.begin(), p.end()));
  std::vector<Eigen::Matrix3d> maps;
  for (const auto& perm : permutations)
  {
    for (int signs = 0; signs < 8; ++signs)
    {
      Eigen::Matrix3d target;
      for (int k = 0; k < 3; ++k)
      {
        target.col(k) = ((signs >> k) & 1 ? -1.0 : 1.0) * b.axes.col(perm[k]);
      }
      const Eigen::Matrix3d map = target * a.axes.transpose();
      if (!mirrored && map.determinant() < 0.0)
      {
        continue;
      }
      maps.push_back(map);
    }
  }
  return maps;
}

// RMS distance of the mapped samples to a mesh; stops early (returning +inf)
// once the RMS over all `count` samples must exceed `limit`.
double rmsDistance(const std::vector<SurfaceSample>& samples,
  const Eigen::Matrix3d& map,
  const Eigen::Vector3d& fromCenter,
  const Eigen::Vector3d& toCenter,
  const MeshIndex& to,
  std::size_t count,
  double limit)
{
  count = std::min(count, samples.size());
  if (count == 0)
  {
    return std::numeric_limits<double>::infinity();
  }
  const double budget = limit * limit * static_cast<double>(count);
  double sum = 0.0;
  for (std::size_t s = 0; s < count; ++s)
  {
    sum += to.squaredDistance(toCenter + map * (samples[s].position - fromCenter));
    if (sum > budget)
    {
      return std::numeric_limits<double>::infinity();
    }
  }
  return std::sqrt(sum / static_cast<double>(count));
}

bool congruent(const Part& a,
  const PartCache& ca,
  const Part& b,
  const PartCache& cb,
  double tolerance,
  const PartAnalysisOptions& options,
  Eigen::Matrix3d* found = nullptr)
{
  const double extentTolerance =
    options.repetitionExtentTolerance * std::max(a.box.extent[0], b.box.extent[0]);
  const auto maps = boxAlignments(a.box, b.box, extentTolerance, options.mirroredRepetitions);
  const std::size_t quick = std::min<std::size_t>(32, ca.repetitionSamples.size());
  for (const auto& map : maps)
  {
    // A few samples first: most wrong alignments fail at once.
    if (!std::isfinite(rmsDistance(
          ca.repetitionSamples, map, a.box.center, b.box.center, cb.index, quick, 2.0 * tolerance)))
    {
      continue;
    }
    if (std::isfinite(rmsDistance(ca.repetitionSamples,
          map,
          a.box.center,
          b.box.center,
          cb.index,
          ca.repetitionSamples.size(),
          tolerance)) &&
      std::isfinite(rmsDistance(cb.repetitionSamples,
        map.transpose(),
        b.box.center,
        a.box.center,
        ca.index,
        cb.repetitionSamples.size(),
        tolerance)))
    {
      if (found)
      {
        *found = map;
      }
      return true;
    }
  }
  return false;
}

} // namespace

bool congruenceMap(const Part& a, const Part& b, double modelScale, const PartAnalysisOptions& options,
  Eigen::Matrix3d& map)
{
  if (a.faces.rows() == 0 || b.faces.rows() == 0 || !(modelScale > 0.0))
  {
    return false;
  }
  PartCache ca(a), cb(b);
  for (auto [part, cache, stream] : { std::tuple{ &a, &ca, 0 }, std::tuple{ &b, &cb, 1 } })
  {
    auto generator = seededGenerator(options.seed, static_cast<std::uint64_t>(stream), 3);
    cache->repetitionSamples = sampleSurface(part->vertices, part->faces,
      static_cast<std::size_t>(std::max(1, options.repetitionSamples)), generator);
  }
  return congruent(a, ca, b, cb, options.repetitionToleranceFraction * modelScale, options, &map);
}

Status validateModel(const Model& model)
{
  if (model.parts.empty())
  {
    return Status::error("the model has no parts (no triangles)");
  }
  for (int i = 0; i < model.numberOfParts(); ++i)
  {
    const Part& part = model.parts[static_cast<std::size_t>(i)];
    if (part.faces.rows() == 0)
    {
      return Status::error(partLabel(model, i) + " has no triangles");
    }
    if (!part.vertices.allFinite())
    {
      return Status::error(partLabel(model, i) + " has NaN or infinite coordinates");
    }
    // Squared distances and areas of larger coordinates overflow.
    if (part.vertices.rows() > 0 && part.vertices.cwiseAbs().maxCoeff() > maxCoordinate)
    {
      return Status::error(
        partLabel(model, i) + " has coordinates beyond 1e100 (rescale the model)");
    }
    if (part.faces.minCoeff() < 0 || part.faces.maxCoeff() >= part.vertices.rows())
    {
      return Status::error(
        partLabel(model, i) + " has a triangle with a vertex index out of range");
    }
  }
  return Status::success();
}

double computeModelScale(const Model& model, const OrientedBoxOptions& options)
{
  Eigen::Index total = 0;
  for (const auto& part : model.parts)
  {
    total += part.vertices.rows();
  }
  Eigen::MatrixX3d all(total, 3);
  Eigen::Index row = 0;
  for (const auto& part : model.parts)
  {
    all.middleRows(row, part.vertices.rows()) = part.vertices;
    row += part.vertices.rows();
  }
  return fitOrientedBox(all, options).diagonal();
}

ShapeClass classifyShape(const Part& part, const PartAnalysisOptions& options)
{
  const Eigen::Vector3d& e = part.box.extent;
  const bool elongated = e[0] >= options.elongationRatio * e[1];
  if (part.areaRatio >= options.linearAreaRatio)
  {
    if (elongated)
    {
      return ShapeClass::Linear;
    }
    return e[2] < options.planarFlatness * e[1] ? ShapeClass::Planar : ShapeClass::Other;
  }
  // Low area ratio: a bent or hollow thin part, or a blob.
  if (part.thickness > 0.0 && part.thickness < options.curvilinearThicknessRatio * e[1])
  {
    return ShapeClass::Curvilinear;
  }
  if (elongated)
  {
    return ShapeClass::Linear; // a round rod: area ratio pi/4 of its box
  }
  return ShapeClass::Other;
}

Status analyzeModel(Model& model,
  const PartAnalysisOptions& options,
  Warnings& warnings,
  const ProgressCallback& progress)
{
  Status valid = validateModel(model);
  if (!valid)
  {
    return valid;
  }
  const ProgressRange range(progress);
  // The analysis sees each surface once: twin and degenerate triangles, and
  // stray pieces far from the part (withoutStrayPieces), are set aside while
  // it runs, and the user's faces are put back whatever happens.
  struct FacesGuard
  {
    Model& model;
    std::vector<Eigen::MatrixX3i> original;
    std::vector<char> swapped;
    ~FacesGuard()
    {
      for (std::size_t i = 0; i < original.size(); ++i)
      {
        if (swapped[i])
        {
          model.parts[i].faces = std::move(original[i]);
        }
      }
    }
  } guard{ model,
    std::vector<Eigen::MatrixX3i>(model.parts.size()),
    std::vector<char>(model.parts.size(), 0) };
  model.scale = computeModelScale(model, options.box);
  if (!(model.scale > 0.0) || !std::isfinite(model.scale))
  {
    return Status::error("the model has zero size: all its vertices coincide");
  }
  const int n = model.numberOfParts();
  if (n == 1)
  {
    warnings.push_back("the model has one part only: it has no contacts or repetitions");
  }

  // Parts: OBB, area, area ratio, thickness, shape class.
  std::vector<std::unique_ptr<PartCache>> caches(static_cast<std::size_t>(n));
  std::vector<int> hits(static_cast<std::size_t>(n), 0);
  const bool partsDone = parallelFor(
    n,
    [&](int i)
    {
      Part& part = model.parts[static_cast<std::size_t>(i)];
      Eigen::MatrixX3i unique = withoutStrayPieces(part.vertices, uniqueFaces(part.vertices, part.faces));
      guard.original[static_cast<std::size_t>(i)] = std::move(part.faces);
      part.faces = std::move(unique);
      guard.swapped[static_cast<std::size_t>(i)] = 1;
      caches[static_cast<std::size_t>(i)] = std::make_unique<PartCache>(part);
      PartCache& cache = *caches[static_cast<std::size_t>(i)];
      if (!cache.index.valid())
      {
        return;
      }
      // The box of the surface (the points its faces use), not of every point
      // the part carries.
      part.box = fitOrientedBox(referencedVertices(part.vertices, part.faces), options.box);
      part.area = surfaceArea(part.vertices, part.faces);
      const double boxArea = part.box.area();
      part.areaRatio = boxArea > 0.0 ? part.area / boxArea : 0.0;
      auto generator = seededGenerator(options.seed, static_cast<std::uint64_t>(i), 1);
      if (options.keepThickness && part.thickness > 0.0)
      {
        hits[static_cast<std::size_t>(i)] = 1;
      }
      else
      {
        part.thickness = voteThickness(
          part, cache, model.scale, options, generator, hits[static_cast<std::size_t>(i)]);
      }
      part.shapeClass = classifyShape(part, options);
      auto repetitionGenerator = seededGenerator(options.seed, static_cast<std::uint64_t>(i), 2);
      cache.repetitionSamples = sampleSurface(part.vertices,
        part.faces,
        static_cast<std::size_t>(std::max(1, options.repetitionSamples)),
        repetitionGenerator);
    },
    range.sub(0.0, 0.45),
    options.threads);
  if (!partsDone)
  {
    return Status::aborted();
  }
  for (int i = 0; i < n; ++i)
  {
    if (!caches[static_cast<std::size_t>(i)]->index.valid())
    {
      return Status::error(partLabel(model, i) + " has only degenerate (zero-area) triangles");
    }
    if (hits[static_cast<std::size_t>(i)] == 0)
    {
      warnings.push_back(partLabel(model, i) +
        " is an open flat sheet: no ray from its surface hits it again, so its thickness is 0");
    }
  }

  // Contact graph G_c (section 4.1) and contact angles (section 4.2). Only
  // pairs whose bounding boxes come within d_c are examined. Joint tags the
  // model had (a tagged database model) stay with their pair.
  std::map<std::array<int, 2>, std::string> jointTags;
  for (const auto& contact : model.contacts)
  {
    if (!contact.jointType.empty())
    {
      jointTags[{ { std::min(contact.parts[0], contact.parts[1]),
        std::max(contact.parts[0], contact.parts[1]) } }] = contact.jointType;
    }
  }
  model.contacts.clear();
  const double contactDistance = options.contactDistanceFraction * model.scale;
  if (options.computeContacts && n > 1)
  {
    std::vector<AlignedBox> bounds;
    bounds.reserve(caches.size());
    for (const auto& cache : caches)
    {
      bounds.push_back(cache->bounds);
    }
    const std::vector<std::array<int, 2>> candidates = meetingBoxPairs(bounds, contactDistance);
    std::vector<Contact> found(candidates.size());
    std::vector<char> inContact(candidates.size(), 0);
    const bool contactsDone = parallelFor(
      static_cast<int>(candidates.size()),
      [&](int c)
      {
        const auto& pair = candidates[static_cast<std::size_t>(c)];
        inContact[static_cast<std::size_t>(c)] = detectContact(model,
          caches,
          pair[0],
          pair[1],
          contactDistance,
          options,
          found[static_cast<std::size_t>(c)]);
      },
      range.sub(0.45, 0.85),
      options.threads);
    if (!contactsDone)
    {
      return Status::aborted();
    }
    for (std::size_t c = 0; c < candidates.size(); ++c)
    {
      if (inContact[c])
      {
        const auto tag = jointTags.find(found[c].parts);
        if (tag != jointTags.end())
        {
          found[c].jointType = tag->second;
        }
        model.contacts.push_back(found[c]);
      }
    }
    for (auto& contact : model.contacts)
    {
      const int a = contact.parts[0];
      const int b = contact.parts[1];
      auto generator = seededGenerator(
        options.seed, static_cast<std::uint64_t>(a), static_cast<std::uint64_t>(b) + 7);
      const Eigen::Vector3d da = directionAtContact(model.parts[static_cast<std::size_t>(a)],
        *caches[static_cast<std::size_t>(a)],
        contact.point,
        model.scale,
        options,
        generator);
      const Eigen::Vector3d db = directionAtContact(model.parts[static_cast<std::size_t>(b)],
        *caches[static_cast<std::size_t>(b)],
        contact.point,
        model.scale,
        options,
        generator);
      contact.angle = lineAngleDegrees(da, db);
    }
    std::vector<int> degree(static_cast<std::size_t>(n), 0);
    for (const auto& contact : model.contacts)
    {
      ++degree[static_cast<std::size_t>(contact.parts[0])];
      ++degree[static_cast<std::size_t>(contact.parts[1])];
    }
    for (int i = 0; i < n; ++i)
    {
      if (degree[static_cast<std::size_t>(i)] == 0)
      {
        warnings.push_back(partLabel(model, i) + " touches no other part");
      }
    }
  }
  if (!range.report(0.85))
  {
    return Status::aborted();
  }

  // Repetition graph G_r: each part is matched (in parallel) with the first
  // earlier part of equal OBB extents that is congruent to it; congruence
  // classes follow, and the members of a class are all joined.
  model.repetitions.clear();
  if (options.computeRepetitions && n > 1)
  {
    const double tolerance = options.repetitionToleranceFraction * model.scale;
    std::vector<int> match(static_cast<std::size_t>(n), -1);
    // Only parts of near-equal longest extent can match: those are found in
    // the parts sorted by it, not by a pass over every earlier part.
    std::vector<int> byExtent(static_cast<std::size_t>(n));
    std::iota(byExtent.begin(), byExtent.end(), 0);
    auto longest = [&](int i) { return model.parts[static_cast<std::size_t>(i)].box.extent[0]; };
    std::sort(byExtent.begin(), byExtent.end(),
      [&](int a, int b) { return longest(a) < longest(b) || (longest(a) == longest(b) && a < b); });
    const double slack = std::min(0.999, std::max(0.0, options.repetitionExtentTolerance));
    const bool repetitionsDone = parallelFor(
      n,
      [&](int i)
      {
        const Part& part = model.parts[static_cast<std::size_t>(i)];
        // |e_j - e_i| <= t max(e_i, e_j) holds only for e_j in [e_i (1 - t), e_i / (1 - t)].
        const double e = longest(i);
        auto first = std::lower_bound(byExtent.begin(), byExtent.end(), e * (1.0 - slack) * (1.0 - 1e-12),
          [&](int k, double v) { return longest(k) < v; });
        auto last = std::upper_bound(first, byExtent.end(), e / (1.0 - slack) * (1.0 + 1e-12),
          [&](double v, int k) { return v < longest(k); });
        std::vector<int> earlierParts;
        for (auto it = first; it != last; ++it)
        {
          if (*it < i)
          {
            earlierParts.push_back(*it);
          }
        }
        std::sort(earlierParts.begin(), earlierParts.end());
        for (int j : earlierParts)
        {
          const Part& earlier = model.parts[static_cast<std::size_t>(j)];
          const double extentTolerance =
            options.repetitionExtentTolerance * std::max(part.box.extent[0], earlier.box.extent[0]);
          if ((part.box.extent - earlier.box.extent).cwiseAbs().maxCoeff() > extentTolerance)
          {
            continue;
          }
          if (congruent(earlier,
                *caches[static_cast<std::size_t>(j)],
                part,
                *caches[static_cast<std::size_t>(i)],
                tolerance,
                options))
          {
            match[static_cast<std::size_t>(i)] = j;
            return;
          }
        }
      },
      range.sub(0.85, 1.0),
      options.threads);
    if (!repetitionsDone)
    {
      return Status::aborted();
    }
    std::vector<int> classOf(static_cast<std::size_t>(n));
    std::map<int, std::vector<int>> members;
    for (int i = 0; i < n; ++i)
    {
      const int m = match[static_cast<std::size_t>(i)];
      classOf[static_cast<std::size_t>(i)] = m < 0 ? i : classOf[static_cast<std::size_t>(m)];
      members[classOf[static_cast<std::size_t>(i)]].push_back(i);
    }
    for (const auto& entry : members)
    {
      const auto& group = entry.second;
      // Small classes are joined as cliques (the paper's figure); large ones
      // as a star around their first member, the same classes with a linear
      // number of edges.
      const bool clique = static_cast<int>(group.size()) <= options.repetitionCliqueLimit;
      for (std::size_t a = 0; a < (clique ? group.size() : 1); ++a)
      {
        for (std::size_t b = a + 1; b < group.size(); ++b)
        {
          model.repetitions.push_back({ { group[a], group[b] } });
        }
      }
    }
    std::sort(model.repetitions.begin(), model.repetitions.end());
  }
  model.analysed = true;
  model.jointsInferred = false; // the contacts are new
  model.anglesOptimized = false;
  model.brokenContacts.clear();
  range.report(1.0);
  return Status::success();
}

} // namespace mesh2fab
