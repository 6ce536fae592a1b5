#include "Reform.h"

#include "DisjointSets.h"
#include "Geometry.h"
#include "JointForming.h"
#include "Members.h"
#include "Outline.h"
#include "MeshIndex.h"
#include "OrientedBoxFit.h"
#include "Parallel.h"

#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <memory>
#include <numeric>
#include <sstream>
#include <random>

namespace mesh2fab
{

namespace
{
constexpr double logZero = -690.0;
// delta = 0 of equ:reform_congurent, as 1e-15 before the exponent beta.
const double logDeltaZero = std::log(1e-15);

int materialIndex(Material m)
{
  return m == Material::Metal ? 1 : 0;
}


// Area-weighted triangle centroids of a part, with their areas.
void surfaceMoments(const Part& part,
  std::vector<Eigen::Vector3d>& centroids,
  std::vector<double>& areas)
{
  centroids.clear();
  areas.clear();
  for (int f = 0; f < static_cast<int>(part.faces.rows()); ++f)
  {
    centroids.push_back((part.vertices.row(part.faces(f, 0)) + part.vertices.row(part.faces(f, 1)) +
                          part.vertices.row(part.faces(f, 2)))
                          .transpose() /
      3.0);
    areas.push_back(triangleArea(part.vertices, part.faces, f));
  }
}

// The candidate-pair table of equ:reform_contact over `labels` for target
// materials (a, b): the precomputed one for the clustered candidates,
// computed here for other label sets.
Eigen::MatrixXd pairTable(const TrainedDatabase& db,
  const std::vector<int>& labels,
  Material a,
  Material b,
  const ReformOptions& options)
{
  // The trained tables where they are the ones asked for (the candidates, the
  // same sigmas), else computed.
  const SimilarityOptions& s = options.similarity;
  if (labels == db.candidates && s.sigmaObb == db.tableSimilarity.sigmaObb &&
    (!options.compact || s.sigmaAreaRatio == db.tableSimilarity.sigmaAreaRatio))
  {
    const int mi = materialIndex(a), mj = materialIndex(b);
    return options.compact ? db.compactPairTables[mi][mj] : db.pairTables[mi][mj];
  }
  return contactPairTable(db, labels, a, b, s, options.compact);
}
} // namespace

OrientedBox skewOrientedBox(const Part& part)
{
  OrientedBox box = part.box;
  std::vector<Eigen::Vector3d> centroids;
  std::vector<double> areas;
  surfaceMoments(part, centroids, areas);
  const double total = std::accumulate(areas.begin(), areas.end(), 0.0);
  if (!(total > 0.0))
  {
    return box;
  }
  for (int k = 0; k < 2; ++k)
  {
    const Eigen::Vector3d axis = box.axes.col(k);
    double m2 = 0.0, m3 = 0.0;
    for (std::size_t i = 0; i < centroids.size(); ++i)
    {
      const double x = (centroids[i] - box.center).dot(axis);
      m2 += areas[i] * x * x;
      m3 += areas[i] * x * x * x;
    }
    m2 /= total;
    m3 /= total;
    // A clearly skewed part (not a symmetric one, whose sign is noise) points its heavy side +.
    if (m2 > 0.0 && m3 < -1e-3 * std::pow(m2, 1.5))
    {
      box.axes.col(k) = -axis;
    }
  }
  box.axes.col(2) = box.axes.col(0).cross(box.axes.col(1)).normalized();
  return box;
}

namespace
{
// The 48 signed permutations: column j of the matrix is the original-box
// coordinate that replacement-box axis j goes to.
std::vector<Eigen::Matrix3d> signedPermutations()
{
  std::vector<Eigen::Matrix3d> maps;
  int perm[3] = { 0, 1, 2 };
  do
  {
    for (int signs = 0; signs < 8; ++signs)
    {
      Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
      for (int j = 0; j < 3; ++j)
      {
        m(perm[j], j) = (signs >> j) & 1 ? -1.0 : 1.0;
      }
      maps.push_back(m);
    }
  } while (std::next_permutation(perm, perm + 3));
  return maps;
}

// The cross-sections of a member along its box's longest axis: the median
// section (t <= w) and the centre of each slice, as an offset from the box's
// axis that interpolates linearly between slice centres.
struct MemberProfile
{
  Eigen::Vector2d section = Eigen::Vector2d::Zero();
  std::vector<double> positions;         // slice centres along axis 0
  std::vector<Eigen::Vector3d> offsets;  // slice centre minus axis point, world
  Eigen::Vector3d offset(double s) const
  {
    if (positions.empty())
    {
      return Eigen::Vector3d::Zero();
    }
    if (s <= positions.front())
    {
      return offsets.front();
    }
    for (std::size_t k = 1; k < positions.size(); ++k)
    {
      if (s <= positions[k])
      {
        const double f = (s - positions[k - 1]) / std::max(1e-300, positions[k] - positions[k - 1]);
        return (1.0 - f) * offsets[k - 1] + f * offsets[k];
      }
    }
    return offsets.back();
  }
};

MemberProfile memberProfile(const Eigen::MatrixX3d& samples, const OrientedBox& box)
{
  MemberProfile profile;
  profile.section = Eigen::Vector2d(box.extent[2], box.extent[1]);
  const int slices = 12;
  const double length = box.extent[0];
  if (!(length > 0.0) || samples.rows() < 4 * slices)
  {
    return profile;
  }
  const Eigen::MatrixX3d local = (samples.rowwise() - box.center.transpose()) * box.axes;
  std::vector<Eigen::Vector2d> lo(slices, Eigen::Vector2d::Constant(1e300)),
    hi(slices, Eigen::Vector2d::Constant(-1e300));
  std::vector<int> count(slices, 0);
  for (Eigen::Index r = 0; r < local.rows(); ++r)
  {
    const int k = std::min(slices - 1,
      std::max(0, static_cast<int>(std::floor((local(r, 0) / length + 0.5) * slices))));
    const Eigen::Vector2d yz(local(r, 1), local(r, 2));
    lo[static_cast<std::size_t>(k)] = lo[static_cast<std::size_t>(k)].cwiseMin(yz);
    hi[static_cast<std::size_t>(k)] = hi[static_cast<std::size_t>(k)].cwiseMax(yz);
    ++count[static_cast<std::size_t>(k)];
  }
  std::vector<double> w1, w2;
  for (int k = 0; k < slices; ++k)
  {
    if (count[static_cast<std::size_t>(k)] < 3)
    {
      continue;
    }
    const Eigen::Vector2d size = hi[static_cast<std::size_t>(k)] - lo[static_cast<std::size_t>(k)];
    const Eigen::Vector2d mid = 0.5 * (hi[static_cast<std::size_t>(k)] + lo[static_cast<std::size_t>(k)]);
    w1.push_back(size[0]);
    w2.push_back(size[1]);
    profile.positions.push_back((k + 0.5) / slices * length - 0.5 * length);
    profile.offsets.push_back(box.axes.col(1) * mid[0] + box.axes.col(2) * mid[1]);
  }
  if (w1.size() < 3)
  {
    profile.positions.clear();
    profile.offsets.clear();
    return profile;
  }
  auto median = [](std::vector<double> v)
  {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  const double a = std::min(median(w1), box.extent[1]), b = std::min(median(w2), box.extent[2]);
  profile.section = Eigen::Vector2d(std::min(a, b), std::max(a, b));
  // The centre line matters only where it leaves the section's own width.
  double largest = 0.0;
  for (const auto& o : profile.offsets)
  {
    largest = std::max(largest, o.norm());
  }
  if (largest < 0.1 * profile.section[1])
  {
    profile.positions.clear();
    profile.offsets.clear();
  }
  return profile;
}

// Samples of a mesh, as rows.
Eigen::MatrixX3d samplePoints(const Eigen::MatrixX3d& v, const Eigen::MatrixX3i& f, int count)
{
  std::mt19937_64 generator(12345);
  const auto samples = sampleSurface(v, f, static_cast<std::size_t>(count), generator);
  Eigen::MatrixX3d points(static_cast<Eigen::Index>(samples.size()), 3);
  for (std::size_t k = 0; k < samples.size(); ++k)
  {
    points.row(static_cast<Eigen::Index>(k)) = samples[k].position.transpose();
  }
  return points;
}
} // namespace

namespace
{
// The material defines a section only where the original is thin: a bar's
// two sides across an elongated original, a board's or frame's depth across
// a flat one (this fraction of the next side at most).
constexpr double thinSection = 0.35;
// An outline of at least this fraction of its box's rectangle is that rectangle.
constexpr double outlineOfBox = 0.97;

// What placing any replacement on one original needs, computed once per
// original: its box (squared with the world axes when round), surface
// samples, a search tree and its member profile.
struct FitTarget
{
  OrientedBox to;
  Eigen::MatrixX3d samples;
  MemberProfile profile;
  std::unique_ptr<MeshIndex> index;
  // A flat original's outline, where it is not its box's rectangle.
  Outline outline;
  ShapeClass shapeClass = ShapeClass::Other; // the original's
  // A flat original that lies level (a seat, a top, a shelf; the model's up
  // known): the span a sheet replacing it carries a load across, its box's
  // shorter side in the plane (model units); 0 otherwise.
  double loadSpan = 0.0;
};

FitTarget fitTarget(const Part& original, const ReformOptions& options, const Eigen::Vector3d& up)
{
  FitTarget fit;
  fit.shapeClass = original.shapeClass;
  OrientedBox& to = fit.to;
  to = skewOrientedBox(original);
  if (up.squaredNorm() > 0.0 && to.extent[2] <= thinSection * to.extent[1] &&
    std::abs(to.axes.col(2).dot(up.normalized())) >= std::cos(30.0 * M_PI / 180.0))
  {
    fit.loadSpan = to.extent[1];
  }
  const bool round = options.fit == ReformFit::Design && to.extent[1] > 0.9 * to.extent[0];
  const bool flat = options.fit == ReformFit::Design && options.cutOutlines &&
    to.extent[2] <= thinSection * to.extent[1];
  // Its surface: the faces and the points they use, collapsed triangles and stray pieces aside.
  const Eigen::MatrixX3i cleanFaces = round || flat
    ? withoutStrayPieces(original.vertices, uniqueFaces(original.vertices, original.faces))
    : Eigen::MatrixX3i();
  const Eigen::MatrixX3d surface = round ? referencedVertices(original.vertices, cleanFaces) : Eigen::MatrixX3d();
  if (round && surface.rows() > 0)
  {
    // A round part's box turns freely in its plane: square it with the world
    // axis nearest that plane, so that a replacement of another outline (a
    // square board for a round top) keeps the part's footprint.
    const Eigen::Vector3d normal = to.axes.col(2);
    int k = 0;
    (Eigen::Vector3d::Ones() - normal.cwiseAbs2()).maxCoeff(&k);
    const Eigen::Vector3d world = Eigen::Vector3d::Unit(k);
    const Eigen::Vector3d a0 = (world - world.dot(normal) * normal).normalized();
    to.axes.col(0) = a0;
    to.axes.col(1) = normal.cross(a0);
    const Eigen::MatrixX3d local = (surface.rowwise() - to.center.transpose()) * to.axes;
    const Eigen::RowVector3d lo = local.colwise().minCoeff(), hi = local.colwise().maxCoeff();
    to.center += to.axes * (0.5 * (lo + hi)).transpose();
    to.extent = (hi - lo).transpose();
  }
  if (flat)
  {
    fit.outline = partOutline(original.vertices, cleanFaces, to);
    // A rectangle (to a cell at its corners) is the database board's own.
    if (!(fit.outline.area < outlineOfBox * to.extent[0] * to.extent[1]))
    {
      fit.outline = Outline();
    }
  }
  if (options.fit == ReformFit::Design)
  {
    fit.samples = samplePoints(original.vertices, original.faces, 4 * options.orientationSamples);
    fit.profile = memberProfile(fit.samples, to);
    fit.index = std::make_unique<MeshIndex>(original.vertices, original.faces);
  }
  return fit;
}

// A prism along x (its vertices in two equal rings at x = -length/2 and
// +length/2, each a convex polygon), swept again with `rings` + 1 rings of
// the same polygon, closed by fans at its ends, faces outward. False (and
// nothing written) for a mesh that is no such prism.
bool resweptPrism(const Eigen::MatrixX3d& local, double length, int rings, Eigen::MatrixX3d& vertices,
  Eigen::MatrixX3i& faces)
{
  if (!(length > 0.0) || rings < 2 || local.rows() < 6)
  {
    return false;
  }
  std::vector<Eigen::Vector2d> end;
  Eigen::Index atEnd = 0;
  for (Eigen::Index r = 0; r < local.rows(); ++r)
  {
    if (std::abs(std::abs(local(r, 0)) - 0.5 * length) > 0.01 * length)
    {
      return false;
    }
    if (local(r, 0) > 0.0)
    {
      end.emplace_back(local(r, 1), local(r, 2));
      ++atEnd;
    }
  }
  if (2 * atEnd != local.rows() || end.size() < 3)
  {
    return false;
  }
  // The end ring's polygon, by angle about its centre; convex, or no prism.
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const auto& p : end)
  {
    centre += p;
  }
  centre /= static_cast<double>(end.size());
  std::sort(end.begin(), end.end(), [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b)
    { return std::atan2(a.y() - centre.y(), a.x() - centre.x()) < std::atan2(b.y() - centre.y(), b.x() - centre.x()); });
  end.erase(std::unique(end.begin(), end.end(), [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b)
              { return (a - b).norm() <= 1e-9 * length; }),
    end.end());
  const int m = static_cast<int>(end.size());
  if (m < 3)
  {
    return false;
  }
  for (int i = 0; i < m; ++i)
  {
    const Eigen::Vector2d u = end[static_cast<std::size_t>((i + 1) % m)] - end[static_cast<std::size_t>(i)];
    const Eigen::Vector2d w = end[static_cast<std::size_t>((i + 2) % m)] - end[static_cast<std::size_t>((i + 1) % m)];
    if (u.x() * w.y() - u.y() * w.x() < -1e-12 * length * length)
    {
      return false; // not convex (an angle section): left as it is
    }
  }
  const int n = rings + 1;
  vertices.resize(static_cast<Eigen::Index>(n * m + 2), 3);
  for (int k = 0; k < n; ++k)
  {
    const double x = -0.5 * length + length * k / rings;
    for (int i = 0; i < m; ++i)
    {
      vertices.row(static_cast<Eigen::Index>(k * m + i)) << x, end[static_cast<std::size_t>(i)].x(), end[static_cast<std::size_t>(i)].y();
    }
  }
  const int low = n * m, high = n * m + 1;
  vertices.row(low) << -0.5 * length, centre.x(), centre.y();
  vertices.row(high) << 0.5 * length, centre.x(), centre.y();
  // Counter-clockwise about +x: sides (k, i) (k, i+1) (k+1, i+1) face out.
  std::vector<Eigen::Vector3i> triangles;
  for (int k = 0; k + 1 < n; ++k)
  {
    for (int i = 0; i < m; ++i)
    {
      const int a = k * m + i, b = k * m + (i + 1) % m, c = (k + 1) * m + (i + 1) % m, d = (k + 1) * m + i;
      triangles.emplace_back(a, c, b);
      triangles.emplace_back(a, d, c);
    }
  }
  for (int i = 0; i < m; ++i)
  {
    triangles.emplace_back(low, i, (i + 1) % m);
    triangles.emplace_back(high, (n - 1) * m + (i + 1) % m, (n - 1) * m + i);
  }
  faces.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    faces.row(static_cast<Eigen::Index>(t)) = triangles[t].transpose();
  }
  // Outward: a positive volume.
  double volume = 0.0;
  for (Eigen::Index f = 0; f < faces.rows(); ++f)
  {
    volume += vertices.row(faces(f, 0)).dot(vertices.row(faces(f, 1)).cross(vertices.row(faces(f, 2))));
  }
  if (volume < 0.0)
  {
    faces.col(1).swap(faces.col(2));
  }
  return true;
}

bool placeOn(const Part& replacement,
  const FitTarget& fit,
  Material target,
  double databaseScale,
  double modelScale,
  const ReformOptions& options,
  double millimetresPerUnit,
  Eigen::MatrixX3d& vertices,
  Eigen::MatrixX3i& faces,
  double* fitDistance,
  double cutoff = std::numeric_limits<double>::infinity())
{
  if (fitDistance)
  {
    *fitDistance = std::numeric_limits<double>::infinity();
  }
  const OrientedBox from = skewOrientedBox(replacement);
  const OrientedBox& to = fit.to;
  faces = replacement.faces;
  auto apply = [&](const Eigen::Matrix3d& linear)
  {
    vertices = ((replacement.vertices.rowwise() - from.center.transpose()) * linear.transpose())
                 .rowwise() +
      to.center.transpose();
    if (linear.determinant() < 0.0)
    {
      faces.col(1).swap(faces.col(2));
    }
  };
  if (options.fit == ReformFit::Paper)
  {
    // Dominant axis to the original length; the others as in the database
    // part's model, relative to its size (the paper's uniform scaling).
    const double relative = databaseScale > 0.0 ? modelScale / databaseScale : 1.0;
    const double stretch = from.extent[0] > 0.0 ? to.extent[0] / from.extent[0] : 1.0;
    const Eigen::Matrix3d scale = Eigen::Vector3d(stretch, relative, relative).asDiagonal();
    apply(to.axes * scale * from.axes.transpose());
    return false;
  }
  // The material's section: the original's where stock has it, else the
  // replacement's in real size, moved into stock.
  const StockTable& stock = options.stock ? *options.stock : defaultStockTable();
  const double toMm = millimetresPerUnit;
  const double dbToModel = options.databaseMillimetresPerUnit / millimetresPerUnit;
  const Eigen::MatrixX3d& targetSamples = fit.samples;
  // A bar follows the original member: its section is the original's median
  // cross-section (not the box, which a raked or bent member widens), and its
  // centre line the original's, slice by slice along the length.
  // A bar placed on a flat original that is not elongated (a top, a panel)
  // takes the board's rule: only its depth is the material's.
  const bool bar = replacement.shapeClass == ShapeClass::Linear &&
    !(to.extent[1] > thinSection * to.extent[0] && to.extent[2] <= thinSection * to.extent[1]);
  const MemberProfile& profile = fit.profile;
  double t = bar ? profile.section[0] : to.extent[2], w = bar ? profile.section[1] : to.extent[1];
  // The material defines a section only where the original is thin: a bar's
  // two sides across an elongated original, a board's or frame's depth across
  // a flat one. A bulky original (a top and its aprons in one mesh) is filled
  // in all three dimensions.
  const bool thinOriginal =
    bar ? to.extent[1] <= thinSection * to.extent[0] : to.extent[2] <= thinSection * to.extent[1];
  // A frame bent in its plane is a tube as deep as its box (partSection):
  // its section is that diameter both ways. The result is one where the
  // replacement is, or where a board is cut to the outline of a bent frame
  // (an outline that fills less than half its box: a ring, a U); a bent
  // original of a full outline (a round top, a top with a curved edge
  // profile) gives a board.
  const bool bent = replacement.shapeClass == ShapeClass::Curvilinear ||
    (fit.shapeClass == ShapeClass::Curvilinear && replacement.shapeClass == ShapeClass::Planar &&
      !fit.outline.loops.empty() && fit.outline.area < 0.5 * to.extent[0] * to.extent[1]);
  bool keep = !thinOriginal || stock.formFor(target, t * toMm, (bent ? t : w) * toMm, true) != nullptr;
  if (!keep)
  {
    double nt = 0.0, nw = 0.0;
    const double rt = from.extent[2] * dbToModel * toMm, rw = from.extent[1] * dbToModel * toMm;
    // A board or sheet is only defined by its thickness: its width is the original's.
    stock.nearest(target, rt, bar ? rw : (bent ? rt : w * toMm), nt, nw);
    t = nt / toMm;
    w = bent ? w : nw / toMm;
    // A level sheet of metal in place of a board carries its load across
    // its span: it is at least as thick as sheetForSpan asks (a database
    // sheet's 1.2 mm sags 40 mm under a sitter across a 450 mm seat).
    if (target == Material::Metal && !bar && !bent && fit.loadSpan > 0.0)
    {
      const double need = sheetForSpan(fit.loadSpan * toMm);
      if (t * toMm < need)
      {
        stock.nearest(target, need, w * toMm, nt, nw);
        t = nt / toMm;
      }
    }
  }
  // A bulky original is filled at its own section where some stock form has
  // it (a glued-up block, plate, a large hollow section), else at the
  // nearest such section, centred on it.
  Eigen::Vector3d filled = to.extent;
  const bool movedIntoStock = !thinOriginal &&
    stock.formFor(target, to.extent[2] * toMm, to.extent[1] * toMm) == nullptr;
  if (movedIntoStock)
  {
    double nt = 0.0, nw = 0.0;
    stock.nearest(target, to.extent[2] * toMm, to.extent[1] * toMm, nt, nw, nullptr, true);
    filled[2] = nt / toMm;
    filled[1] = nw / toMm;
    keep = false;
  }
  // Which of the replacement's sides are the material's, and their sizes.
  Eigen::Vector3d defined = Eigen::Vector3d::Constant(-1.0);
  if (thinOriginal)
  {
    defined[2] = t;
    if (bar)
    {
      defined[1] = w;
    }
  }
  // Each signed map: sizes per replacement axis, then the score.
  const Eigen::MatrixX3d local = (replacement.vertices.rowwise() - from.center.transpose()) * from.axes;
  const Eigen::MatrixX3d localSamples =
    (samplePoints(replacement.vertices, replacement.faces, options.orientationSamples).rowwise() -
      from.center.transpose()) *
    from.axes;
  const MeshIndex& originalIndex = *fit.index;
  const Eigen::Index stride = std::max<Eigen::Index>(1, targetSamples.rows() / options.orientationSamples);
  // The score of a map on every `step`-th sample each way: the larger of the
  // two one-sided 90th-percentile distances (a candidate must cover the
  // original, not only lie on it, and lie on it). Infinite as soon as it is
  // known to be at least `limit` (a map that cannot win is not measured to
  // the end; one that can is measured whole, so the winner is the same).
  auto scoreOf = [&](const Eigen::Matrix3d& map, Eigen::Index step, Eigen::Matrix3d& linear,
                   double limit = std::numeric_limits<double>::infinity())
  {
    // Ties (symmetric parts) go to the map nearest the sorted alignment, proper before mirrored.
    const double tie = 1e-9 * to.extent.norm() *
      ((map - Eigen::Matrix3d::Identity()).cwiseAbs().sum() + (map.determinant() < 0.0 ? 10.0 : 0.0));
    const double bound = limit - tie; // a one-sided distance at least this cannot win
    if (!(bound > 0.0))
    {
      return std::numeric_limits<double>::infinity();
    }
    Eigen::Vector3d scale;
    for (int j = 0; j < 3; ++j)
    {
      int k = 0;
      map.col(j).cwiseAbs().maxCoeff(&k);
      const double size = defined[j] >= 0.0 ? defined[j] : filled[k];
      scale[j] = from.extent[j] > 0.0 ? size / from.extent[j] : 1.0;
    }
    // Replacement-box coordinates to world: scale, map into the original box, rotate.
    linear = to.axes * map * scale.asDiagonal();
    const Eigen::Index rows = (localSamples.rows() + step - 1) / step;
    Eigen::MatrixX3d placed(rows, 3);
    for (Eigen::Index r = 0; r < rows; ++r)
    {
      placed.row(r) = localSamples.row(r * step) * linear.transpose() + to.center.transpose();
    }
    if (bar && std::abs(map(0, 0)) > 0.5)
    {
      for (Eigen::Index r = 0; r < placed.rows(); ++r)
      {
        const double s = (placed.row(r).transpose() - to.center).dot(to.axes.col(0));
        placed.row(r) += profile.offset(s).transpose();
      }
    }
    auto p90 = [](std::vector<double>& d)
    {
      const std::size_t k = (9 * d.size()) / 10;
      std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(k), d.end());
      return std::sqrt(d[k]);
    };
    // The 90th percentile of n values (the k-th smallest, k = 9n/10) is at
    // least the bound once n - k of them are.
    const bool bounded = std::isfinite(bound);
    const double bound2 = bound * bound;
    std::vector<double> there, back;
    for (Eigen::Index r = 0; r < targetSamples.rows() && placed.rows() > 0; r += stride * step)
    {
      back.push_back((placed.rowwise() - targetSamples.row(r)).rowwise().squaredNorm().minCoeff());
    }
    if (back.empty() || placed.rows() == 0)
    {
      return std::numeric_limits<double>::infinity();
    }
    const double backSide = p90(back);
    if (bounded && backSide >= bound)
    {
      return std::numeric_limits<double>::infinity();
    }
    const auto count = static_cast<std::size_t>(placed.rows());
    const std::size_t enough = count - (9 * count) / 10;
    std::size_t beyond = 0;
    there.reserve(count);
    for (Eigen::Index r = 0; r < placed.rows(); ++r)
    {
      there.push_back(originalIndex.squaredDistance(placed.row(r).transpose()));
      if (bounded && there.back() >= bound2 && ++beyond >= enough)
      {
        return std::numeric_limits<double>::infinity();
      }
    }
    return std::max(p90(there), backSide) + tie;
  };
  // Coarse to fine: every map on a quarter of the samples each way, then
  // the few best (those within half again of the best, four to eight) on
  // all of them.
  // Only the maps that take a clearly longest side to the longest, and a
  // clearly thinnest to the thinnest, where both boxes have one (half again
  // the next side) and neither part is bent (whose box says little of its
  // shape): a bar's length goes along the member, a board's thickness
  // across the panel. 8 or 16 of the 48 where both do.
  static const std::vector<Eigen::Matrix3d> maps = signedPermutations();
  constexpr double distinct = 1.5;
  const bool straight = fit.shapeClass != ShapeClass::Curvilinear && replacement.shapeClass != ShapeClass::Curvilinear;
  const bool longest =
    straight && from.extent[0] > distinct * from.extent[1] && to.extent[0] > distinct * to.extent[1];
  const bool thinnest =
    straight && from.extent[1] > distinct * from.extent[2] && to.extent[1] > distinct * to.extent[2];
  std::vector<std::pair<double, std::size_t>> coarse;
  coarse.reserve(maps.size());
  Eigen::Matrix3d linear;
  for (std::size_t m = 0; m < maps.size(); ++m)
  {
    if ((longest && maps[m](0, 0) == 0.0) || (thinnest && maps[m](2, 2) == 0.0))
    {
      continue;
    }
    coarse.emplace_back(scoreOf(maps[m], 4, linear), m);
  }
  std::sort(coarse.begin(), coarse.end());
  double best = std::numeric_limits<double>::infinity();
  Eigen::Matrix3d bestLinear = to.axes * from.axes.transpose();
  for (std::size_t c = 0; c < coarse.size() && c < 8; ++c)
  {
    if (c >= 4 && !(coarse[c].first <= 1.5 * coarse[0].first))
    {
      break;
    }
    const double score = scoreOf(maps[coarse[c].second], 1, linear, std::min(best, cutoff));
    if (score < best)
    {
      best = score;
      bestLinear = linear;
    }
  }
  if (fitDistance)
  {
    *fitDistance = best;
  }
  faces = replacement.faces;
  const bool follows = bar && !profile.positions.empty() &&
    std::abs((to.axes.transpose() * bestLinear * Eigen::Vector3d::UnitX()).normalized()[0]) > 0.99;
  // A steel bar or tube meshed as a prism (rings at its two ends only)
  // cannot bend along the centre line it follows: it is swept again with a
  // ring every twenty-fourth of its length, as a tube bender would bend it
  // (a tube leg's foot, the hook where it meets a top ring). A wooden bar is
  // sawn straight: its ends follow the centre line, its length does not.
  Eigen::MatrixX3d swept;
  if (follows && target == Material::Metal && resweptPrism(local, from.extent[0], 24, swept, faces))
  {
    vertices = (swept * bestLinear.transpose()).rowwise() + to.center.transpose();
  }
  else
  {
    faces = replacement.faces;
    vertices = (local * bestLinear.transpose()).rowwise() + to.center.transpose();
  }
  // A bar along the original's length follows its centre line.
  if (follows)
  {
    for (Eigen::Index r = 0; r < vertices.rows(); ++r)
    {
      const double s = (vertices.row(r).transpose() - to.center).dot(to.axes.col(0));
      vertices.row(r) += profile.offset(s).transpose();
    }
  }
  if (bestLinear.determinant() < 0.0)
  {
    faces.col(1).swap(faces.col(2));
  }
  // A board or sheet is cut to the original's outline, at its thickness.
  TriangleMesh cut;
  if (!bar && thinOriginal && replacement.shapeClass == ShapeClass::Planar && !fit.outline.loops.empty() &&
    extrudedOutline(fit.outline, to, -0.5 * t, 0.5 * t, cut))
  {
    vertices = cut.vertices;
    faces = cut.faces;
  }
  return keep;
}
} // namespace

bool placeReplacement(const Part& replacement,
  const Part& original,
  Material target,
  double databaseScale,
  double modelScale,
  const ReformOptions& options,
  double millimetresPerUnit,
  Eigen::MatrixX3d& vertices,
  Eigen::MatrixX3i& faces,
  double* fitDistance,
  const Eigen::Vector3d& up)
{
  return placeOn(replacement,
    fitTarget(original, options, up),
    target,
    databaseScale,
    modelScale,
    options,
    millimetresPerUnit,
    vertices,
    faces,
    fitDistance);
}

std::vector<std::vector<int>> partMembers(const Part& part, bool frames)
{
  const int nf = static_cast<int>(part.faces.rows());
  std::vector<std::vector<int>> whole(1);
  whole[0].resize(static_cast<std::size_t>(nf));
  std::iota(whole[0].begin(), whole[0].end(), 0);
  if (nf < 2)
  {
    return whole;
  }
  // Weld vertices by position (to a millionth of the part's size: modellers'
  // seams are rarely exact), then join faces through shared vertices.
  const AlignedBox extent = boundingBox(part.vertices);
  const double quantum = std::max(1e-6 * (extent.max - extent.min).norm(), 1e-300);
  std::map<std::array<long long, 3>, int> welded;
  std::vector<int> vertexId(static_cast<std::size_t>(part.vertices.rows()));
  for (Eigen::Index v = 0; v < part.vertices.rows(); ++v)
  {
    const std::array<long long, 3> key{ { std::llround(part.vertices(v, 0) / quantum),
      std::llround(part.vertices(v, 1) / quantum), std::llround(part.vertices(v, 2) / quantum) } };
    vertexId[static_cast<std::size_t>(v)] =
      welded.emplace(key, static_cast<int>(welded.size())).first->second;
  }
  DisjointSets vertices(welded.size());
  for (int f = 0; f < nf; ++f)
  {
    vertices.unite(vertexId[static_cast<std::size_t>(part.faces(f, 0))],
      vertexId[static_cast<std::size_t>(part.faces(f, 1))]);
    vertices.unite(vertexId[static_cast<std::size_t>(part.faces(f, 0))],
      vertexId[static_cast<std::size_t>(part.faces(f, 2))]);
  }
  std::map<int, int> pieceOf;
  std::vector<std::vector<int>> pieces;
  for (int f = 0; f < nf; ++f)
  {
    const int root = vertices.find(vertexId[static_cast<std::size_t>(part.faces(f, 0))]);
    const auto it = pieceOf.emplace(root, static_cast<int>(pieces.size())).first;
    if (it->second == static_cast<int>(pieces.size()))
    {
      pieces.emplace_back();
    }
    pieces[static_cast<std::size_t>(it->second)].push_back(f);
  }
  if (pieces.size() < 2)
  {
    const auto frame = frames ? frameMembers(part) : std::vector<std::vector<int>>();
    return frame.empty() ? whole : frame;
  }
  const std::size_t np = pieces.size();
  std::vector<double> area(np, 0.0);
  std::vector<AlignedBox> box(np);
  double total = 0.0;
  AlignedBox all;
  for (std::size_t k = 0; k < np; ++k)
  {
    for (int f : pieces[k])
    {
      area[k] += triangleArea(part.vertices, part.faces, f);
      const AlignedBox b = triangleBox(part.vertices, part.faces, f);
      box[k].extend(b.min);
      box[k].extend(b.max);
    }
    total += area[k];
    all.extend(box[k].min);
    all.extend(box[k].max);
  }
  const double diagonal = (all.max - all.min).norm();
  if (!(total > 0.0) || !(diagonal > 0.0))
  {
    return whole;
  }
  auto volume = [](const AlignedBox& b)
  { return b.empty() ? 0.0 : (b.max - b.min).prod(); };
  // Pieces that mostly overlap are one member.
  DisjointSets members(np);
  std::vector<AlignedBox> grown(np);
  for (std::size_t k = 0; k < np; ++k)
  {
    grown[k] = box[k].inflated(0.05 * (box[k].max - box[k].min).norm() + 1e-12 * diagonal);
  }
  for (std::size_t a = 0; a < np; ++a)
  {
    for (std::size_t b = a + 1; b < np; ++b)
    {
      const double shared = volume(grown[a].intersection(grown[b]));
      if (shared > 0.5 * std::min(volume(grown[a]), volume(grown[b])))
      {
        members.unite(static_cast<int>(a), static_cast<int>(b));
      }
    }
  }
  // Substantial groups; the others join the nearest.
  std::map<int, double> groupArea;
  std::map<int, AlignedBox> groupBox;
  for (std::size_t k = 0; k < np; ++k)
  {
    const int g = members.find(static_cast<int>(k));
    groupArea[g] += area[k];
    groupBox[g].extend(box[k].min);
    groupBox[g].extend(box[k].max);
  }
  std::vector<int> big;
  for (const auto& [g, a] : groupArea)
  {
    if (a >= 0.02 * total && (groupBox[g].max - groupBox[g].min).norm() >= 0.1 * diagonal)
    {
      big.push_back(g);
    }
  }
  if (big.size() < 2)
  {
    const auto frame = frames ? frameMembers(part) : std::vector<std::vector<int>>();
    return frame.empty() ? whole : frame;
  }
  std::vector<std::vector<int>> result(big.size());
  for (std::size_t k = 0; k < np; ++k)
  {
    const int g = members.find(static_cast<int>(k));
    std::size_t into = 0;
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t m = 0; m < big.size(); ++m)
    {
      if (big[m] == g)
      {
        into = m;
        break;
      }
      const AlignedBox& b = groupBox[big[m]];
      const Eigen::Vector3d c = 0.5 * (box[k].min + box[k].max);
      const double d = (c.cwiseMax(b.min).cwiseMin(b.max) - c).norm();
      if (d < nearest)
      {
        nearest = d;
        into = m;
      }
    }
    result[into].insert(result[into].end(), pieces[k].begin(), pieces[k].end());
  }
  // A member that is itself a flat frame of straight members is split again.
  std::vector<std::vector<int>> split;
  for (const auto& member : result)
  {
    Part piece;
    piece.thickness = part.thickness;
    piece.vertices = part.vertices;
    piece.faces.resize(static_cast<Eigen::Index>(member.size()), 3);
    for (std::size_t f = 0; f < member.size(); ++f)
    {
      piece.faces.row(static_cast<Eigen::Index>(f)) = part.faces.row(member[f]);
    }
    const auto frame = frames ? frameMembers(piece) : std::vector<std::vector<int>>();
    if (frame.empty())
    {
      split.push_back(member);
      continue;
    }
    for (const auto& sub : frame)
    {
      std::vector<int> faces;
      for (int f : sub)
      {
        faces.push_back(member[static_cast<std::size_t>(f)]);
      }
      split.push_back(std::move(faces));
    }
  }
  return split;
}

namespace
{
// A part made ready for its members' search: its long triangles (a frame's
// side drawn as one polygon fanned across its members) bisected, so that each
// face lies in one member; `parent` gives each face's face of `given`, and
// `box` is given's box. Returns the members' depth: about the part's
// thickness, its box's depth for a flat frame, its voted thickness for one
// that is not.
double refineForMembers(const Part& given, OrientedBox& box, Part& refined, std::vector<int>& parent)
{
  box = given.faces.rows() > 0 ? fitOrientedBox(given.vertices, OrientedBoxOptions()) : OrientedBox();
  const double depth = given.thickness > 0.0 ? std::min(box.extent[2], 2.0 * given.thickness) : box.extent[2];
  refined = Part();
  refined.thickness = given.thickness;
  refined.vertices = given.vertices;
  refined.faces = given.faces;
  parent.clear();
  // A flat part whose plan fills its hull (a board, a lone triangle) has
  // no members to cut its faces at.
  const bool oneMember = given.faces.rows() > 0 && box.extent[2] <= 0.35 * box.extent[1] && convexPlan(given, box);
  if (given.faces.rows() > 0 && !oneMember)
  {
    bisectLongTriangles(refined.vertices, refined.faces, std::max(2.0 * depth, box.extent[0] / 64.0), 200000, &parent);
  }
  return depth;
}

// The members of `given` (named after it, ".1", ".2", ...), each made of its
// group of faces of `refined` (the given part, its faces perhaps cut), whose
// box is `box`.
std::vector<Part> memberParts(const Part& given, const Part& refined, const OrientedBox& box,
  std::vector<std::vector<int>> groups)
{
  // Faces of no area (a stray, collapsed triangle) are no surface of any
  // member; left in, one would stretch its member's box to wherever it is.
  const double negligible = 1e-12 * box.extent.squaredNorm();
  for (auto& group : groups)
  {
    group.erase(std::remove_if(group.begin(), group.end(),
                  [&](int f) { return triangleArea(refined.vertices, refined.faces, f) <= negligible; }),
      group.end());
  }
  groups.erase(std::remove_if(groups.begin(), groups.end(), [](const std::vector<int>& g) { return g.empty(); }), groups.end());
  std::vector<Part> out;
  for (std::size_t m = 0; m < groups.size(); ++m)
  {
    Part member;
    member.name = groups.size() == 1 ? given.name : given.name + "." + std::to_string(m + 1);
    member.material = given.material;
    member.materialConfidence = given.materialConfidence;
    std::map<int, int> vertexOf;
    member.faces.resize(static_cast<Eigen::Index>(groups[m].size()), 3);
    for (std::size_t f = 0; f < groups[m].size(); ++f)
    {
      for (int c = 0; c < 3; ++c)
      {
        const int v = refined.faces(groups[m][f], c);
        member.faces(static_cast<Eigen::Index>(f), c) =
          vertexOf.emplace(v, static_cast<int>(vertexOf.size())).first->second;
      }
    }
    member.vertices.resize(static_cast<Eigen::Index>(vertexOf.size()), 3);
    for (const auto& [v, id] : vertexOf)
    {
      member.vertices.row(id) = refined.vertices.row(v);
    }
    out.push_back(std::move(member));
  }
  return out;
}
} // namespace

std::vector<Part> transferredMembers(const Part& from, const std::vector<Part>& fromMembers, const Part& to,
  double modelScale)
{
  Eigen::Matrix3d map;
  if (fromMembers.empty() || !congruenceMap(from, to, modelScale, PartAnalysisOptions(), map))
  {
    return {};
  }
  if (fromMembers.size() == 1)
  {
    return { to };
  }
  OrientedBox box;
  Part refined;
  std::vector<int> parent;
  refineForMembers(to, box, refined, parent);
  std::vector<MeshIndex> indices;
  for (const Part& member : fromMembers)
  {
    indices.emplace_back(member.vertices, member.faces);
  }
  std::vector<std::vector<int>> groups(fromMembers.size());
  // The map takes from's box onto to's about their centres; its inverse is its transpose.
  auto there = [&](const Eigen::Vector3d& p) { return Eigen::Vector3d(from.box.center + map.transpose() * (p - to.box.center)); };
  for (Eigen::Index f = 0; f < refined.faces.rows(); ++f)
  {
    // The face's centre and corners: a face where two members meet (the
    // side of a post under a foot's end) lies on both at its centre, and on
    // its own member at every corner.
    std::array<Eigen::Vector3d, 4> points;
    points[3] = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k)
    {
      points[static_cast<std::size_t>(k)] = there(refined.vertices.row(refined.faces(f, k)).transpose());
      points[3] += points[static_cast<std::size_t>(k)] / 3.0;
    }
    std::size_t nearest = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t m = 0; m < indices.size(); ++m)
    {
      double d = 0.0;
      for (const Eigen::Vector3d& p : points)
      {
        d += indices[m].squaredDistance(p);
      }
      if (d < best)
      {
        best = d;
        nearest = m;
      }
    }
    groups[nearest].push_back(static_cast<int>(f));
  }
  return memberParts(to, refined, box, groups);
}

int splitMembers(Model& model, std::vector<int>& origin, Warnings* warnings)
{
  // Each part on its own (in parallel): its members, or itself, and what
  // it has to say; then all of them in the parts' order.
  const std::size_t count = model.parts.size();
  std::vector<std::vector<Part>> pieces(count);
  std::vector<Warnings> said(count);
  std::vector<char> wasSplit(count, 0);
  auto one = [&](std::size_t i) {
    std::vector<Part>& out = pieces[i];
    // Long triangles (a frame's side drawn as one polygon fanned across its
    // members) are bisected first, so that each face lies in one member.
    // A face whose pieces all go to one member stays whole.
    const Part& given = model.parts[i];
    OrientedBox box;
    Part refined;
    std::vector<int> parent;
    const double depth = refineForMembers(given, box, refined, parent);
    auto groups = partMembers(refined, true);
    bool dropped = false; // a stray sheet was left out
    // A member without depth (a cap or face of the mesh, far thinner than
    // the part) next to a member is no member: it joins that member.
    if (groups.size() >= 2)
    {
      std::vector<Eigen::Vector3d> centre(groups.size());
      std::vector<AlignedBox> extent(groups.size());
      std::vector<char> flat(groups.size(), 0);
      for (std::size_t g = 0; g < groups.size(); ++g)
      {
        Eigen::MatrixX3d corners(3 * static_cast<Eigen::Index>(groups[g].size()), 3);
        for (std::size_t f = 0; f < groups[g].size(); ++f)
        {
          for (int c = 0; c < 3; ++c)
          {
            corners.row(3 * static_cast<Eigen::Index>(f) + c) = refined.vertices.row(refined.faces(groups[g][f], c));
          }
        }
        centre[g] = corners.colwise().mean().transpose();
        extent[g] = boundingBox(corners);
        flat[g] = fitOrientedBox(corners, OrientedBoxOptions()).extent[2] < 0.1 * depth ? 1 : 0;
      }
      std::vector<std::vector<int>> deep;
      std::vector<std::size_t> deepSource;
      for (std::size_t g = 0; g < groups.size(); ++g)
      {
        if (!flat[g])
        {
          deep.push_back(groups[g]);
          deepSource.push_back(g);
        }
      }
      if (!deep.empty() && deep.size() < groups.size())
      {
        for (std::size_t g = 0; g < groups.size(); ++g)
        {
          if (!flat[g])
          {
            continue;
          }
          std::size_t nearest = 0;
          double distance = std::numeric_limits<double>::infinity();
          for (std::size_t d = 0; d < deep.size(); ++d)
          {
            const AlignedBox& b = extent[deepSource[d]];
            const double e = (centre[g].cwiseMax(b.min).cwiseMin(b.max) - centre[g]).norm();
            if (e < distance)
            {
              distance = e;
              nearest = d;
            }
          }
          if (distance <= 2.0 * depth)
          {
            deep[nearest].insert(deep[nearest].end(), groups[g].begin(), groups[g].end());
          }
          else if (warnings)
          {
            // A sheet of no thickness far from every member (a label, a
            // stray face): nothing to make, and no member's surface.
            std::ostringstream text;
            text << "part '" << given.name << "': a flat piece of no thickness (" << groups[g].size()
                 << " faces), " << distance << " from its members, is no member and is left out";
            said[i].push_back(text.str());
            dropped = true;
          }
          else
          {
            deep.push_back(groups[g]); // without a caller to tell, it stays apart
            deepSource.push_back(g);
          }
        }
        groups = std::move(deep);
      }
    }
    if (groups.size() >= 2 && refined.faces.rows() > given.faces.rows())
    {
      std::vector<int> groupOf(static_cast<std::size_t>(given.faces.rows()), -1);
      for (std::size_t g = 0; g < groups.size(); ++g)
      {
        for (int f : groups[g])
        {
          int& o = groupOf[static_cast<std::size_t>(parent[static_cast<std::size_t>(f)])];
          o = o == -1 || o == static_cast<int>(g) ? static_cast<int>(g) : -2;
        }
      }
      // Whole faces first (their corners are the given part's first vertices), then the split ones' pieces.
      const Eigen::Index whole = given.faces.rows();
      Eigen::MatrixX3i faces(refined.faces.rows() + whole, 3);
      std::vector<std::vector<int>> regrouped(groups.size());
      Eigen::Index row = 0;
      for (Eigen::Index f = 0; f < whole; ++f)
      {
        if (groupOf[static_cast<std::size_t>(f)] >= 0)
        {
          faces.row(row) = given.faces.row(f);
          regrouped[static_cast<std::size_t>(groupOf[static_cast<std::size_t>(f)])].push_back(static_cast<int>(row++));
        }
      }
      for (std::size_t g = 0; g < groups.size(); ++g)
      {
        for (int f : groups[g])
        {
          if (groupOf[static_cast<std::size_t>(parent[static_cast<std::size_t>(f)])] == -2)
          {
            faces.row(row) = refined.faces.row(f);
            regrouped[g].push_back(static_cast<int>(row++));
          }
        }
      }
      refined.faces = faces.topRows(row);
      groups = std::move(regrouped);
    }
    if (groups.size() < 2 && !dropped)
    {
      out.push_back(given);
      return;
    }
    wasSplit[i] = 1; // (or only cleared of a stray sheet: one member, the part's name)
    out = memberParts(given, refined, box, groups);
  };
  parallelFor(static_cast<int>(count), [&](int i) { one(static_cast<std::size_t>(i)); }, ProgressRange(ProgressCallback()));
  // Congruent parts (four legs, two side frames) are made alike: where their
  // searches split them differently (the samples of a plan fall differently
  // on a mirrored part), each takes the members of one of them, the split
  // most of the class share (the fewer members where as many share each),
  // carried over by the map of their congruence: a face goes to the member
  // nearest it there.
  if (!model.repetitions.empty() && model.analysed)
  {
    DisjointSets classes(count);
    for (const auto& r : model.repetitions)
    {
      classes.unite(r[0], r[1]);
    }
    std::map<int, std::vector<std::size_t>> byClass;
    for (std::size_t i = 0; i < count; ++i)
    {
      byClass[classes.find(static_cast<int>(i))].push_back(i);
    }
    std::vector<std::pair<std::size_t, std::size_t>> transfers; // (from, to)
    for (const auto& [root, members] : byClass)
    {
      std::map<std::size_t, int> share; // member count -> parts with it
      for (std::size_t i : members)
      {
        ++share[pieces[i].size()];
      }
      if (share.size() < 2)
      {
        continue;
      }
      std::size_t chosen = share.begin()->first;
      for (const auto& [size, parts] : share)
      {
        chosen = parts > share[chosen] ? size : chosen;
      }
      const auto from = *std::find_if(members.begin(), members.end(), [&](std::size_t i) { return pieces[i].size() == chosen; });
      for (std::size_t i : members)
      {
        if (pieces[i].size() != chosen)
        {
          transfers.emplace_back(from, i);
        }
      }
    }
    parallelFor(
      static_cast<int>(transfers.size()),
      [&](int t)
      {
        const auto [from, to] = transfers[static_cast<std::size_t>(t)];
        std::vector<Part> members = transferredMembers(model.parts[from], pieces[from], model.parts[to], model.scale);
        if (members.empty())
        {
          return; // congruent as a whole, not under one map: left as it was split
        }
        pieces[to] = std::move(members);
        wasSplit[to] = pieces[to].size() >= 2 ? 1 : 0;
        said[to].clear();
      },
      ProgressRange(ProgressCallback()));
  }
  std::vector<Part> parts;
  origin.clear();
  int split = 0;
  for (std::size_t i = 0; i < count; ++i)
  {
    for (Part& piece : pieces[i])
    {
      parts.push_back(std::move(piece));
      origin.push_back(static_cast<int>(i));
    }
    split += wasSplit[i];
    if (warnings)
    {
      warnings->insert(warnings->end(), said[i].begin(), said[i].end());
    }
  }
  if (split > 0)
  {
    model.parts = std::move(parts);
    model.contacts.clear();
    model.repetitions.clear();
    model.brokenContacts.clear();
    model.analysed = model.jointsInferred = model.anglesOptimized = false;
  }
  return split;
}

namespace
{
// The outward normal of the face of `box` nearest `p` (from inside, the
// face it is least deep under; from outside, the side it lies out of most),
// and in `out` how far outside that face p is (negative inside).
Eigen::Vector3d nearestBoxFace(const OrientedBox& box, const Eigen::Vector3d& p, double& out)
{
  const Eigen::Vector3d local = box.axes.transpose() * (p - box.center);
  int face = 0;
  out = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k)
  {
    const double s = std::abs(local[k]) - 0.5 * box.extent[k];
    if (s > out)
    {
      out = s;
      face = k;
    }
  }
  return (local[face] < 0.0 ? -1.0 : 1.0) * box.axes.col(face);
}

// The direction across a contact at `p` on a board's face, from part a to
// part b: the normal of the box face nearest p of the part whose surface it
// is on (or nearer to: a rail sunk into a seat's underside has the contact
// point on the seat's face, inside the rail), where the other part lies that
// way and it is a board's face (within 30 degrees of the thin axis of a flat
// part of the two: a seat on its rails, a top on its legs, two boards edge
// to edge); zero elsewhere (a splayed leg set into a deep apron, whose
// nearest face is its own side).
Eigen::Vector3d contactNormal(const Part& a, const Part& b, const Eigen::Vector3d& p)
{
  double outA = 0.0, outB = 0.0;
  const Eigen::Vector3d na = nearestBoxFace(a.box, p, outA), nb = nearestBoxFace(b.box, p, outB);
  const Eigen::Vector3d n = outB >= outA ? Eigen::Vector3d(-nb) : na;
  auto boardFace = [&](const Part& part)
  { return part.shapeClass == ShapeClass::Planar && std::abs(n.dot(part.box.axes.col(2))) > std::cos(M_PI / 6.0); };
  if (!boardFace(a) && !boardFace(b))
  {
    return Eigen::Vector3d::Zero();
  }
  return (b.box.center - a.box.center).dot(n) > 0.0 ? n : Eigen::Vector3d::Zero();
}

// The end of a part met end-on down its bore (a tube's hollow end, whose
// axis the line runs along): the farthest along `direction` of its
// `vertices` within `bore` of the line through the point and within
// `farthest` of the point along it, its end face's ring. False where none is.
bool boreEnd(const Eigen::MatrixX3d& vertices,
  const Eigen::Vector3d& point,
  const Eigen::Vector3d& direction,
  double bore,
  double farthest,
  double& height)
{
  bool found = false;
  height = -std::numeric_limits<double>::infinity();
  for (Eigen::Index r = 0; r < vertices.rows(); ++r)
  {
    const Eigen::Vector3d d = vertices.row(r).transpose() - point;
    const double along = d.dot(direction);
    if (std::abs(along) <= farthest && (d - along * direction).squaredNorm() <= bore * bore && along > height)
    {
      height = along;
      found = true;
    }
  }
  return found;
}

// Where a part's surface faces `direction` at `point`: the first hit coming
// from beyond the part (its vertices' `centre` and `radius`) on the line
// through the point along it, or on a line parallel to it within `spread`
// where that hit lies farther along `direction`, taken back onto the line.
// Where every line misses the part, or meets it farther than `farthest`
// from the point (down the bore of a tube to its other end), and the part
// is met end-on (`bore` > 0, its section's half diagonal), the end face
// around the line (boreEnd of its `vertices`). False where all of these miss.
bool facingSurface(const MeshIndex& index,
  const Eigen::Vector3d& point,
  const Eigen::Vector3d& direction,
  const Eigen::Vector3d& centre,
  double radius,
  double spread,
  Eigen::Vector3d& surface,
  const Eigen::MatrixX3d* vertices = nullptr,
  double bore = 0.0,
  double farthest = std::numeric_limits<double>::infinity())
{
  const double reach = (point - centre).norm() + radius + spread;
  // Lines parallel to the one through the point, within `spread` of it: of a
  // curved part (an oval or round tube, a rounded edge) the one that meets
  // its crown, the surface farthest towards the other part; a flat face
  // gives the same on every line.
  const Eigen::Vector3d u = direction.unitOrthogonal(), w = direction.cross(u);
  bool found = false;
  double best = -std::numeric_limits<double>::infinity();
  auto cast = [&](const Eigen::Vector3d& through)
  {
    const Eigen::Vector3d origin = through + reach * direction;
    double hit = 0.0;
    if (!index.nearestHitAlongLine(origin, -direction, -1, 0.0, hit))
    {
      return;
    }
    const double height = reach - hit; // of the surface along `direction`, from the point's plane
    if (height > best)
    {
      best = height;
      found = true;
    }
  };
  cast(point);
  if (spread > 0.0)
  {
    for (double ring : { 0.5, 1.0 })
    {
      for (int k = 0; k < 8; ++k)
      {
        const double a = k * M_PI / 4.0;
        cast(point + ring * spread * (std::cos(a) * u + std::sin(a) * w));
      }
    }
  }
  if ((!found || std::abs(best) > farthest) && vertices && bore > 0.0)
  {
    double end = 0.0;
    if (boreEnd(*vertices, point, direction, bore, farthest, end))
    {
      best = end;
      found = true;
    }
  }
  if (!found)
  {
    return false;
  }
  // On the line through the point: the feet move the parts across the contact only.
  surface = point + best * direction;
  return true;
}

// The feet of a contact at `point` on two parts. Across a known `normal`
// (from a to b): a's surface facing b and b's facing a on the line through
// the point along it (or, within each part's `spreads`, its crown: a tube's
// top off the line), so that parts that have come to overlap are pushed
// apart by their depth, and parts apart are brought together by their gap.
// A part met end-on down its bore (`bores`, with its `vertices`) meets the
// other at its end face around the line. Else (the normal unknown, the line
// missing a part or meeting it farther than `farthest` from the point) their
// points nearest it, the paper's. `across` says which.
std::array<Eigen::Vector3d, 2> contactFeet(const MeshIndex& a,
  const MeshIndex& b,
  const Eigen::Vector3d& point,
  const Eigen::Vector3d& normal,
  const std::array<Eigen::Vector3d, 2>& centres,
  const std::array<double, 2>& radii,
  const std::array<double, 2>& spreads,
  double farthest,
  bool& across,
  const std::array<const Eigen::MatrixX3d*, 2>& vertices = { { nullptr, nullptr } },
  const std::array<double, 2>& bores = { { 0.0, 0.0 } })
{
  std::array<Eigen::Vector3d, 2> feet{ point, point };
  across = normal.squaredNorm() > 0.0 &&
    facingSurface(a, point, normal, centres[0], radii[0], spreads[0], feet[0], vertices[0], bores[0], farthest) &&
    facingSurface(b, point, -normal, centres[1], radii[1], spreads[1], feet[1], vertices[1], bores[1], farthest) &&
    (feet[0] - point).norm() <= farthest && (feet[1] - point).norm() <= farthest;
  if (across)
  {
    return feet;
  }
  feet = { point, point };
  a.closestPoint(point, feet[0]);
  b.closestPoint(point, feet[1]);
  return feet;
}

// The size of the contact points' spread, the length against which a
// solve's residual is judged (a model may be in any unit).
double feetSize(const std::vector<std::array<Eigen::Vector3d, 2>>& feet)
{
  AlignedBox box;
  for (const auto& pair : feet)
  {
    box.extend(pair[0]);
    box.extend(pair[1]);
  }
  return box.empty() ? 0.0 : (box.max - box.min).norm();
}
} // namespace

Status solveContactTranslations(int parts,
  const std::vector<std::array<int, 2>>& contacts,
  const std::vector<std::array<Eigen::Vector3d, 2>>& feet,
  const std::vector<int>& fixed,
  Eigen::MatrixX3d& translations)
{
  translations = Eigen::MatrixX3d::Zero(parts, 3);
  if (contacts.size() != feet.size())
  {
    return Status::error("one pair of foot points per contact is needed");
  }
  std::vector<char> isFixed(static_cast<std::size_t>(parts), 0);
  for (int f : fixed)
  {
    if (f < 0 || f >= parts)
    {
      return Status::error("a fixed part is out of range");
    }
    isFixed[static_cast<std::size_t>(f)] = 1;
  }
  // Unknowns: the parts in some contact that are not fixed.
  std::vector<int> unknown(static_cast<std::size_t>(parts), -1);
  int count = 0;
  for (const auto& c : contacts)
  {
    for (int p : c)
    {
      if (p < 0 || p >= parts)
      {
        return Status::error("a contact refers to a part out of range");
      }
      if (!isFixed[static_cast<std::size_t>(p)] && unknown[static_cast<std::size_t>(p)] < 0)
      {
        unknown[static_cast<std::size_t>(p)] = count++;
      }
    }
  }
  if (count == 0)
  {
    return Status::success();
  }
  // Normal equations: for each contact, (t_i - t_j) should be d = p_j - p_i.
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixX3d rhs = Eigen::MatrixX3d::Zero(count, 3);
  for (std::size_t c = 0; c < contacts.size(); ++c)
  {
    const int i = contacts[c][0], j = contacts[c][1];
    const Eigen::RowVector3d d = (feet[c][1] - feet[c][0]).transpose();
    const int ui = unknown[static_cast<std::size_t>(i)], uj = unknown[static_cast<std::size_t>(j)];
    if (ui >= 0)
    {
      entries.emplace_back(ui, ui, 1.0);
      rhs.row(ui) += d;
    }
    if (uj >= 0)
    {
      entries.emplace_back(uj, uj, 1.0);
      rhs.row(uj) -= d;
    }
    if (ui >= 0 && uj >= 0)
    {
      entries.emplace_back(ui, uj, -1.0);
      entries.emplace_back(uj, ui, -1.0);
    }
  }
  Eigen::SparseMatrix<double> laplacian(count, count);
  laplacian.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(laplacian);
  if (solver.info() != Eigen::Success)
  {
    return Status::error(
      "the contact system is singular: a group of touching parts has no fixed part");
  }
  const Eigen::MatrixX3d solution = solver.solve(rhs);
  if (solver.info() != Eigen::Success || !solution.allFinite())
  {
    return Status::error(
      "the contact system is singular: a group of touching parts has no fixed part");
  }
  // A singular Laplacian (a group without a fixed part) shows as a huge residual.
  const Eigen::MatrixX3d residual = laplacian * solution - rhs;
  if (residual.cwiseAbs().maxCoeff() > 1e-6 * std::max(1e-6 * feetSize(feet), rhs.cwiseAbs().maxCoeff()))
  {
    return Status::error(
      "the contact system is singular: a group of touching parts has no fixed part");
  }
  for (int p = 0; p < parts; ++p)
  {
    if (unknown[static_cast<std::size_t>(p)] >= 0)
    {
      translations.row(p) = solution.row(unknown[static_cast<std::size_t>(p)]);
    }
  }
  return Status::success();
}


Status solveContactMotions(int parts,
  const std::vector<std::array<int, 2>>& contacts,
  const std::vector<std::array<Eigen::Vector3d, 2>>& feet,
  const std::vector<int>& fixed,
  const std::vector<Eigen::Vector3d>& centers,
  const std::vector<Eigen::Vector3d>& axes,
  const std::vector<double>& lengths,
  double weight,
  Eigen::MatrixX3d& translations,
  Eigen::VectorXd& stretches,
  const std::vector<FloorFoot>& floor,
  const Eigen::Vector3d& up,
  const std::vector<Eigen::Vector3d>& normals,
  double normalWeight,
  double tangentWeight)
{
  translations = Eigen::MatrixX3d::Zero(parts, 3);
  stretches = Eigen::VectorXd::Zero(parts);
  if (contacts.size() != feet.size() || static_cast<int>(centers.size()) != parts ||
    static_cast<int>(axes.size()) != parts || static_cast<int>(lengths.size()) != parts ||
    !(normals.empty() || normals.size() == contacts.size()))
  {
    return Status::error(
      "the contact system needs feet per contact and a centre, axis and length per part");
  }
  std::vector<char> isFixed(static_cast<std::size_t>(parts), 0);
  for (int f : fixed)
  {
    if (f < 0 || f >= parts)
    {
      return Status::error("a fixed part is out of range");
    }
    isFixed[static_cast<std::size_t>(f)] = 1;
  }
  // Unknowns: t (3) for moving parts in contact, s (1) for every part in contact.
  std::vector<int> tIndex(static_cast<std::size_t>(parts), -1),
    sIndex(static_cast<std::size_t>(parts), -1);
  int count = 0;
  for (const auto& c : contacts)
  {
    for (int p : c)
    {
      if (p < 0 || p >= parts)
      {
        return Status::error("a contact refers to a part out of range");
      }
      if (sIndex[static_cast<std::size_t>(p)] < 0)
      {
        if (!isFixed[static_cast<std::size_t>(p)])
        {
          tIndex[static_cast<std::size_t>(p)] = count;
          count += 3;
        }
        sIndex[static_cast<std::size_t>(p)] = count++;
      }
    }
  }
  if (count == 0)
  {
    return Status::success();
  }
  // Rows of the residual as sparse linear forms: residual = J x - r0.
  std::vector<Eigen::Triplet<double>> jacobian;
  std::vector<double> target;
  int row = 0;
  for (std::size_t c = 0; c < contacts.size(); ++c)
  {
    // The residual in a frame of the contact's normal (normalWeight) and two
    // tangents (tangentWeight), or in the world axes where it has none.
    Eigen::Matrix3d frame = Eigen::Matrix3d::Identity();
    if (!normals.empty() && normals[c].squaredNorm() > 0.0)
    {
      const Eigen::Vector3d n = normals[c].normalized();
      const Eigen::Vector3d u = anyNormal(n);
      frame.row(0) = normalWeight * n.transpose();
      frame.row(1) = tangentWeight * u.transpose();
      frame.row(2) = tangentWeight * n.cross(u).transpose();
    }
    for (int k = 0; k < 3; ++k, ++row)
    {
      const Eigen::Vector3d e = frame.row(k).transpose();
      for (int side = 0; side < 2; ++side)
      {
        const int p = contacts[c][static_cast<std::size_t>(side)];
        const double sign = side == 0 ? 1.0 : -1.0;
        const Eigen::Vector3d& a = axes[static_cast<std::size_t>(p)];
        const double along =
          (feet[c][static_cast<std::size_t>(side)] - centers[static_cast<std::size_t>(p)]).dot(a);
        if (tIndex[static_cast<std::size_t>(p)] >= 0)
        {
          for (int m = 0; m < 3; ++m)
          {
            if (e[m] != 0.0)
            {
              jacobian.emplace_back(row, tIndex[static_cast<std::size_t>(p)] + m, sign * e[m]);
            }
          }
        }
        jacobian.emplace_back(row, sIndex[static_cast<std::size_t>(p)], sign * along * a.dot(e));
      }
      target.push_back(e.dot(feet[c][1] - feet[c][0]));
    }
  }
  for (const FloorFoot& f : floor)
  {
    if (f.part < 0 || f.part >= parts || sIndex[static_cast<std::size_t>(f.part)] < 0 || up.squaredNorm() == 0.0)
    {
      continue; // a part in no contact does not move
    }
    const std::size_t p = static_cast<std::size_t>(f.part);
    for (int k = 0; k < 3 && tIndex[p] >= 0; ++k)
    {
      jacobian.emplace_back(row, tIndex[p] + k, up[k]);
    }
    jacobian.emplace_back(row, sIndex[p], (f.foot - centers[p]).dot(axes[p]) * axes[p].dot(up));
    target.push_back(f.height - f.foot.dot(up));
    ++row;
    if (f.anchor > 0.0)
    {
      // Across the floor: two directions square to up.
      const Eigen::Vector3d u = anyNormal(up), v = up.cross(u).normalized();
      for (const Eigen::Vector3d& e : { u, v })
      {
        for (int k = 0; k < 3 && tIndex[p] >= 0; ++k)
        {
          if (e[k] != 0.0)
          {
            jacobian.emplace_back(row, tIndex[p] + k, f.anchor * e[k]);
          }
        }
        jacobian.emplace_back(row, sIndex[p], f.anchor * (f.at - centers[p]).dot(axes[p]) * axes[p].dot(e));
        target.push_back(f.anchor * (f.stand - f.at).dot(e));
        ++row;
      }
    }
  }
  for (int p = 0; p < parts; ++p)
  {
    if (sIndex[static_cast<std::size_t>(p)] >= 0)
    {
      jacobian.emplace_back(row++,
        sIndex[static_cast<std::size_t>(p)],
        std::sqrt(weight) * lengths[static_cast<std::size_t>(p)]);
      target.push_back(0.0);
    }
  }
  Eigen::SparseMatrix<double> j(row, count);
  j.setFromTriplets(jacobian.begin(), jacobian.end());
  const Eigen::Map<const Eigen::VectorXd> r0(target.data(), row);
  const Eigen::SparseMatrix<double> normal = j.transpose() * j;
  const Eigen::VectorXd rhs = j.transpose() * r0;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(normal);
  if (solver.info() != Eigen::Success)
  {
    return Status::error(
      "the contact system is singular: a group of touching parts has no fixed part");
  }
  const Eigen::VectorXd x = solver.solve(rhs);
  if (solver.info() != Eigen::Success || !x.allFinite() ||
    (normal * x - rhs).cwiseAbs().maxCoeff() > 1e-6 * std::max(1e-6 * feetSize(feet), rhs.cwiseAbs().maxCoeff()))
  {
    return Status::error(
      "the contact system is singular: a group of touching parts has no fixed part");
  }
  for (int p = 0; p < parts; ++p)
  {
    if (tIndex[static_cast<std::size_t>(p)] >= 0)
    {
      translations.row(p) = x.segment<3>(tIndex[static_cast<std::size_t>(p)]).transpose();
    }
    if (sIndex[static_cast<std::size_t>(p)] >= 0)
    {
      stretches[p] = x[sIndex[static_cast<std::size_t>(p)]];
    }
  }
  return Status::success();
}

namespace
{
Status reformParts(Model& model,
  const std::vector<Material>& targets,
  const std::vector<Model>& databaseModels,
  const TrainedDatabase& database,
  const ReformOptions& options,
  ReformReport& report,
  Warnings& warnings,
  const ProgressCallback& progress,
  const std::vector<int>& origin = {})
{
  // reformModel has checked the model and the targets; `origin`, where
  // given, is the part each member (each part of `model`) was split from.
  report = ReformReport();
  const int n = model.numberOfParts();
  if (static_cast<int>(databaseModels.size()) != database.numberOfModels)
  {
    return Status::error("the database's models do not match its training");
  }
  std::vector<Material> target(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
  {
    const Part& part = model.parts[static_cast<std::size_t>(i)];
    target[static_cast<std::size_t>(i)] = targets[static_cast<std::size_t>(i)] != Material::Unknown
      ? targets[static_cast<std::size_t>(i)]
      : part.material;
    if (target[static_cast<std::size_t>(i)] == Material::Unknown)
    {
      return Status::error("part '" + part.name +
        "' has neither a material nor a target: suggest or tag the materials first, or give it a "
        "target");
    }
  }
  // Labels: the clustered candidates, or every representative with a material.
  std::vector<int> labels = database.candidates;
  if (options.useAllParts)
  {
    labels.clear();
    // Closed parts only, unless there are none (Training.cxx).
    for (bool closedOnly : { true, false })
    {
      if (!labels.empty())
      {
        break;
      }
      for (std::size_t p = 0; p < database.parts.size(); ++p)
      {
        if (database.parts[p].representative && (database.parts[p].closed || !closedOnly) &&
          database.parts[p].material != Material::Unknown)
        {
          labels.push_back(static_cast<int>(p));
        }
      }
    }
  }
  for (Material m : { Material::Wood, Material::Metal })
  {
    const bool wanted = std::count(target.begin(), target.end(), m) > 0;
    const bool available = std::any_of(labels.begin(),
      labels.end(),
      [&](int l) { return database.parts[static_cast<std::size_t>(l)].material == m; });
    if (wanted && !available)
    {
      return Status::error(std::string("the database has no ") + materialName(m) +
        " part to take: use a database with " + materialName(m) + " models");
    }
  }
  if (!(options.millimetresPerUnit >= 0.0) || !(options.databaseMillimetresPerUnit > 0.0) ||
    !(options.shapeClassMismatch > 0.0) || options.orientationSamples < 1 || options.fitCandidates < 1)
  {
    return Status::error("reform: units, the shape-class factor and the samples must be positive");
  }
  report.millimetresPerUnit = options.millimetresPerUnit > 0.0
    ? options.millimetresPerUnit
    : detectMillimetresPerUnit(model.scale);
  // Stock sections are real sizes: a model whose size in the unit taken is
  // no furniture's would get parts of no sense (a 25 mm tube on a chair a
  // millionth of a millimetre across).
  if (const double metres = model.scale * report.millimetresPerUnit / 1000.0;
      !(metres >= 0.001 && metres <= 1000.0))
  {
    std::ostringstream text;
    text << "the model is " << metres << " m across (" << model.scale << " units of "
         << report.millimetresPerUnit << " mm); furniture is 1 mm to 1 km: give the model's unit (--units, --mm-per-unit)";
    return Status::error(text.str());
  }
  const ProgressRange range(progress);
  const Eigen::Index k = static_cast<Eigen::Index>(labels.size());

  // The MRF of equ:reform_all, in logs.
  PairwiseMRF mrf;
  std::vector<PartFeatures> features(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
  {
    features[static_cast<std::size_t>(i)] =
      partFeatures(model.parts[static_cast<std::size_t>(i)], model.scale);
    Eigen::VectorXd unary(k);
    for (Eigen::Index l = 0; l < k; ++l)
    {
      const DatabasePart& candidate =
        database.parts[static_cast<std::size_t>(labels[static_cast<std::size_t>(l)])];
      if (candidate.material != target[static_cast<std::size_t>(i)])
      {
        unary[l] = logZero;
        continue;
      }
      const double classTerm = options.fit == ReformFit::Design &&
          candidate.shapeClass != model.parts[static_cast<std::size_t>(i)].shapeClass
        ? std::log(std::max(options.shapeClassMismatch, 1e-300))
        : 0.0;
      unary[l] = classTerm +
        logRhoObb(features[static_cast<std::size_t>(i)], candidate.features, options.similarity) +
        (options.compact
            ? logRhoArea(features[static_cast<std::size_t>(i)], candidate.features, options.similarity)
            : 0.0);
    }
    mrf.unary.push_back(unary.cwiseMax(logZero));
  }
  std::map<std::pair<int, int>, Eigen::MatrixXd> tables;
  for (const auto& contact : model.contacts)
  {
    const int i = contact.parts[0], j = contact.parts[1];
    const auto key = std::make_pair(materialIndex(target[static_cast<std::size_t>(i)]),
      materialIndex(target[static_cast<std::size_t>(j)]));
    auto it = tables.find(key);
    if (it == tables.end())
    {
      const Eigen::MatrixXd table = pairTable(database,
        labels,
        target[static_cast<std::size_t>(i)],
        target[static_cast<std::size_t>(j)],
        options);
      Eigen::MatrixXd logTable =
        table.unaryExpr([](double v) { return v > 0.0 ? std::log(v) : logZero; });
      logTable = logTable.cwiseMax(logZero);
      it = tables.emplace(key, logTable).first;
    }
    PairwiseMRF::Edge edge;
    edge.a = i;
    edge.b = j;
    edge.logPotential = options.alpha * it->second;
    edge.logPotential.array() -= edge.logPotential.maxCoeff();
    mrf.edges.push_back(std::move(edge));
  }
  for (const auto& r : model.repetitions)
  {
    PairwiseMRF::Edge edge;
    edge.a = r[0];
    edge.b = r[1];
    edge.logPotential = Eigen::MatrixXd::Constant(k, k, options.beta * logDeltaZero);
    edge.logPotential.diagonal().setZero();
    mrf.edges.push_back(std::move(edge));
  }
  if (!range.report(0.1))
  {
    return Status::aborted();
  }
  BeliefPropagationResult result;
  const ProgressRange bpRange = range.sub(0.1, 0.5);
  Status status = runBeliefPropagation(
    mrf, options.propagation, result, [&bpRange](double f) { return bpRange.report(f); });
  if (!status)
  {
    return status;
  }
  if (!result.converged)
  {
    warnings.push_back("belief propagation did not converge in " +
      std::to_string(options.propagation.maxIterations) + " iterations");
  }

  // Shells that keep their own form (ReformOptions::mouldedShellDistance).
  std::vector<char> moulded(static_cast<std::size_t>(n), 0);
  // A replacement placed on its original: the design fitting's placement of
  // the label it chose, reused where the part keeps that label.
  struct Placement
  {
    int label = -1;
    bool keptSection = false;
    Eigen::MatrixX3d vertices;
    Eigen::MatrixX3i faces;
  };
  std::vector<Placement> placed(static_cast<std::size_t>(n));
  // Design fitting: among the labels belief propagation ranks highest and the
  // closest boxes of the target material, each congruence class takes the one
  // that, fitted, lies closest to the original surface (the paper's choice
  // unless another fits clearly better).
  if (options.fit == ReformFit::Design && options.fitCandidates > 1)
  {
    DisjointSets classes(static_cast<std::size_t>(n));
    for (const auto& r : model.repetitions)
    {
      classes.unite(r[0], r[1]);
    }
    // One fitting per congruence class (its first part), the classes in
    // parallel: each writes only its own label.
    std::vector<int> representatives, firstOf(static_cast<std::size_t>(n), -1);
    for (int i = 0; i < n; ++i)
    {
      int& first = firstOf[static_cast<std::size_t>(classes.find(i))];
      if (first < 0)
      {
        first = i;
        representatives.push_back(i);
      }
    }
    std::vector<int> chosenOf(static_cast<std::size_t>(n), -1);
    std::vector<double> fitOf(static_cast<std::size_t>(n), 0.0);
    const bool fitted = parallelFor(
      static_cast<int>(representatives.size()),
      [&](int r)
      {
        const int i = representatives[static_cast<std::size_t>(r)];
        const Material m = target[static_cast<std::size_t>(i)];
        std::vector<std::pair<double, int>> byBelief, byBox;
        for (Eigen::Index l = 0; l < k; ++l)
        {
          const DatabasePart& candidate =
            database.parts[static_cast<std::size_t>(labels[static_cast<std::size_t>(l)])];
          if (candidate.material != m)
          {
            continue;
          }
          byBelief.emplace_back(-result.beliefs[static_cast<std::size_t>(i)][l], static_cast<int>(l));
          byBox.emplace_back(
            -logRhoObb(features[static_cast<std::size_t>(i)], candidate.features, options.similarity),
            static_cast<int>(l));
        }
        const std::size_t keep = static_cast<std::size_t>(options.fitCandidates);
        std::sort(byBelief.begin(), byBelief.end());
        std::sort(byBox.begin(), byBox.end());
        std::vector<int> tried;
        for (const auto* list : { &byBelief, &byBox })
        {
          for (std::size_t c = 0; c < std::min(keep, list->size()); ++c)
          {
            if (std::find(tried.begin(), tried.end(), (*list)[c].second) == tried.end())
            {
              tried.push_back((*list)[c].second);
            }
          }
        }
        const int first = result.labels[static_cast<std::size_t>(i)];
        if (std::find(tried.begin(), tried.end(), first) == tried.end())
        {
          tried.insert(tried.begin(), first);
        }
        const Part& original = model.parts[static_cast<std::size_t>(i)];
        double bestScore = std::numeric_limits<double>::infinity(), firstScore = bestScore;
        int bestLabel = first;
        const FitTarget fit = fitTarget(original, options, model.up); // once for every candidate
        Placement atFirst, atBest;
        for (int l : tried)
        {
          const DatabasePart& source =
            database.parts[static_cast<std::size_t>(labels[static_cast<std::size_t>(l)])];
          const Model& sourceModel = databaseModels[static_cast<std::size_t>(source.model)];
          Placement trial;
          trial.label = l;
          double score = 0.0;
          trial.keptSection = placeOn(sourceModel.parts[static_cast<std::size_t>(source.part)],
            fit,
            m,
            sourceModel.scale,
            model.scale,
            options,
            report.millimetresPerUnit,
            trial.vertices,
            trial.faces,
            &score,
            l == first ? std::numeric_limits<double>::infinity() : bestScore);
          if (l == first)
          {
            firstScore = score;
            atFirst = trial;
          }
          if (score < bestScore)
          {
            bestScore = score;
            bestLabel = l;
            atBest = std::move(trial);
          }
        }
        const bool keepFirst = firstScore <= 1.1 * bestScore;
        chosenOf[static_cast<std::size_t>(i)] = keepFirst ? first : bestLabel;
        fitOf[static_cast<std::size_t>(i)] = keepFirst ? firstScore : bestScore;
        placed[static_cast<std::size_t>(i)] = keepFirst ? std::move(atFirst) : std::move(atBest);
      },
      range.sub(0.5, 0.58),
      options.analysis.threads);
    if (!fitted)
    {
      return Status::aborted();
    }
    for (int i = 0; i < n; ++i)
    {
      const int first = firstOf[static_cast<std::size_t>(classes.find(i))];
      result.labels[static_cast<std::size_t>(i)] = chosenOf[static_cast<std::size_t>(first)];
      const Part& original = model.parts[static_cast<std::size_t>(i)];
      const bool shell = original.shapeClass != ShapeClass::Linear &&
        original.shapeClass != ShapeClass::Curvilinear && original.shapeClass != ShapeClass::Planar &&
        original.thickness > 0.0 && original.thickness < 0.25 * original.box.extent[2];
      if (shell && options.mouldedShellDistance > 0.0 &&
        fitOf[static_cast<std::size_t>(first)] > options.mouldedShellDistance * model.scale)
      {
        moulded[static_cast<std::size_t>(i)] = 1;
        if (i == first)
        {
          std::ostringstream said;
          said << "part '" << original.name << "' keeps its own form, to be moulded in "
               << materialName(target[static_cast<std::size_t>(i)]) << ": no "
               << materialName(target[static_cast<std::size_t>(i)])
               << " part of the database is a shell that fits it (the nearest lies "
               << std::lround(1000.0 * fitOf[static_cast<std::size_t>(first)] / model.scale) / 10.0
               << "% of the model's size from it)";
          warnings.push_back(said.str());
        }
      }
    }
  }

  // Replace: place each chosen database part on its original (ReformFit),
  // the parts in parallel (each writes only its own placement).
  Model reformed = model;
  report.chosen.resize(static_cast<std::size_t>(n));
  report.belief.resize(static_cast<std::size_t>(n));
  const bool placing = parallelFor(
    n,
    [&](int i)
    {
      const int label = result.labels[static_cast<std::size_t>(i)];
      Placement& placement = placed[static_cast<std::size_t>(i)];
      if (moulded[static_cast<std::size_t>(i)] || placement.label == label)
      {
        return;
      }
      const DatabasePart& source = database.parts[static_cast<std::size_t>(labels[static_cast<std::size_t>(label)])];
      const Model& sourceModel = databaseModels[static_cast<std::size_t>(source.model)];
      placement.label = label;
      placement.keptSection = placeReplacement(sourceModel.parts[static_cast<std::size_t>(source.part)],
        model.parts[static_cast<std::size_t>(i)],
        target[static_cast<std::size_t>(i)],
        sourceModel.scale,
        model.scale,
        options,
        report.millimetresPerUnit,
        placement.vertices,
        placement.faces,
        nullptr,
        model.up);
    },
    range.sub(0.58, 0.6),
    options.analysis.threads);
  if (!placing)
  {
    return Status::aborted();
  }
  for (int i = 0; i < n; ++i)
  {
    const int label = result.labels[static_cast<std::size_t>(i)];
    const int chosen = labels[static_cast<std::size_t>(label)];
    report.chosen[static_cast<std::size_t>(i)] = chosen;
    report.belief[static_cast<std::size_t>(i)] = result.beliefs[static_cast<std::size_t>(i)][label];
    const DatabasePart& source = database.parts[static_cast<std::size_t>(chosen)];
    Part& part = reformed.parts[static_cast<std::size_t>(i)];
    if (moulded[static_cast<std::size_t>(i)])
    {
      // Its own surface, made of the target material: no database part; the
      // pieces it is drawn in (bosses on a shell) moulded as one.
      std::string why;
      if (!unitePieces(part, why))
      {
        warnings.push_back("part '" + part.name + "', kept in its own form, is no solid to cut joints into: " + why);
      }
      part.material = target[static_cast<std::size_t>(i)];
      part.materialConfidence = 1.0;
      part.sourceModel = -1;
      part.sourcePart = -1;
      report.mouldedParts.push_back(i);
      continue;
    }
    Placement& placement = placed[static_cast<std::size_t>(i)];
    part.vertices = std::move(placement.vertices);
    part.faces = std::move(placement.faces);
    if (placement.keptSection)
    {
      ++report.keptSections;
    }
    part.material = target[static_cast<std::size_t>(i)];
    part.materialConfidence = 1.0;
    part.sourceModel = source.model;
    part.sourcePart = source.part;
  }
  if (!range.report(0.6))
  {
    return Status::aborted();
  }

  // Restore contact (equ:contact): the part with most contacts stays, others translate.
  std::vector<int> degree(static_cast<std::size_t>(n), 0);
  std::vector<std::array<int, 2>> pairs;
  std::vector<Eigen::Vector3d> points;
  std::vector<double> pairDistances; // in the original
  for (const auto& c : model.contacts)
  {
    ++degree[static_cast<std::size_t>(c.parts[0])];
    ++degree[static_cast<std::size_t>(c.parts[1])];
    pairs.push_back(c.parts);
    points.push_back(c.point);
    pairDistances.push_back(c.distance);
  }
  // One fixed part per connected group of touching parts.
  DisjointSets touching(static_cast<std::size_t>(n));
  for (const auto& c : pairs)
  {
    touching.unite(c[0], c[1]);
  }
  std::map<int, std::vector<int>> groups; // by representative, members in order
  for (int p = 0; p < n; ++p)
  {
    groups[touching.find(p)].push_back(p);
  }
  std::vector<std::vector<int>> ordered;
  for (auto& [root, members] : groups)
  {
    ordered.push_back(std::move(members));
  }
  // In the order of their first parts, as before.
  std::sort(ordered.begin(), ordered.end());
  std::vector<int> fixed;
  for (const std::vector<int>& members : ordered)
  {
    const int most = *std::max_element(members.begin(),
      members.end(),
      [&](int a, int b)
      { return degree[static_cast<std::size_t>(a)] < degree[static_cast<std::size_t>(b)]; });
    fixed.push_back(most);
    if (members.size() == static_cast<std::size_t>(n) || report.fixedPart < 0)
    {
      report.fixedPart = most;
    }
  }
  const double tolerance = options.contactTolerance * model.scale;
  // The parts that stand on the floor (their lowest point within 1% of the
  // model's height of the lowest of all), where the model says which way is up.
  const Eigen::Vector3d up = model.up.squaredNorm() > 0.0 ? Eigen::Vector3d(model.up.normalized()) : Eigen::Vector3d::Zero();
  std::vector<int> standing;
  // Legs that stop just short of the floor (within 5% of the height: a
  // chair drawn rocking onto its back legs), and the height of their foot:
  // the solves hold them there, as they hold the standing ones on the floor.
  std::vector<std::pair<int, double>> hovering;
  double floorHeight = 0.0;
  if (options.keepFloor && up.squaredNorm() > 0.0)
  {
    std::vector<double> lowest(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
    double top = -std::numeric_limits<double>::infinity();
    floorHeight = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i)
    {
      const Eigen::MatrixX3d& v = model.parts[static_cast<std::size_t>(i)].vertices;
      if (v.rows() == 0)
      {
        continue;
      }
      const Eigen::VectorXd h = v * up;
      lowest[static_cast<std::size_t>(i)] = h.minCoeff();
      floorHeight = std::min(floorHeight, h.minCoeff());
      top = std::max(top, h.maxCoeff());
    }
    for (int i = 0; i < n; ++i)
    {
      const double above = lowest[static_cast<std::size_t>(i)] - floorHeight;
      if (above <= 0.01 * (top - floorHeight))
      {
        standing.push_back(i);
      }
      else if (above <= 0.05 * (top - floorHeight) &&
        std::abs(model.parts[static_cast<std::size_t>(i)].box.axes.col(0).dot(up)) > std::cos(M_PI / 4.0))
      {
        hovering.emplace_back(i, lowest[static_cast<std::size_t>(i)]);
      }
    }
  }
  // The direction across each contact, from the original parts (beyond the
  // paper; see ReformOptions::contactNormals), and the feet of contact c on
  // the parts as they now are.
  std::vector<Eigen::Vector3d> normals(pairs.size(), Eigen::Vector3d::Zero());
  if (options.contactNormals && options.fit == ReformFit::Design)
  {
    for (std::size_t c = 0; c < pairs.size(); ++c)
    {
      // Two members of one part meet where the part's mesh ran on from one
      // into the other, inside each other: not across a face.
      if (!origin.empty() && origin[static_cast<std::size_t>(pairs[c][0])] == origin[static_cast<std::size_t>(pairs[c][1])])
      {
        continue;
      }
      normals[c] = contactNormal(model.parts[static_cast<std::size_t>(pairs[c][0])],
        model.parts[static_cast<std::size_t>(pairs[c][1])],
        points[c]);
    }
  }
  // Per contact, its normal where the last feet were found across it (the
  // solves weigh those along it), else zero.
  std::vector<Eigen::Vector3d> acrossNormals(pairs.size(), Eigen::Vector3d::Zero());
  auto footOf = [&](const std::vector<MeshIndex>& indices, std::size_t c)
  {
    std::array<Eigen::Vector3d, 2> centres;
    std::array<double, 2> radii{ 0.0, 0.0 };
    for (int side = 0; side < 2; ++side)
    {
      const Eigen::MatrixX3d& v = reformed.parts[static_cast<std::size_t>(pairs[c][static_cast<std::size_t>(side)])].vertices;
      centres[static_cast<std::size_t>(side)] = v.rows() > 0 ? Eigen::Vector3d(v.colwise().mean().transpose()) : points[c];
      radii[static_cast<std::size_t>(side)] =
        v.rows() > 0 ? (v.rowwise() - centres[static_cast<std::size_t>(side)].transpose()).rowwise().norm().maxCoeff() : 0.0;
    }
    bool across = false;
    // Where the line crosses a bar's side (across its length, not into its
    // end), lines within half the original bar's depth of the point find its
    // crown: an oval or round tube that the solves moved sideways would meet
    // a seat with its flank, and be lifted through it. A board's face and a
    // bar's end are flat there and keep the one line.
    // A part that is no board, met end-on at its end (a tube leg's end
    // under a seat), may be hollow there: where the line runs down its
    // bore, its end face around the line, within its section's half diagonal.
    std::array<double, 2> spreads{ { 0.0, 0.0 } }, bores{ { 0.0, 0.0 } };
    std::array<const Eigen::MatrixX3d*, 2> ends{ { nullptr, nullptr } };
    for (int side = 0; side < 2; ++side)
    {
      const int p = pairs[c][static_cast<std::size_t>(side)];
      const Part& original = model.parts[static_cast<std::size_t>(p)];
      const bool bar = original.shapeClass == ShapeClass::Linear;
      const bool endOn = std::abs(normals[c].dot(original.box.axes.col(0))) >= 0.5;
      if (bar && !endOn)
      {
        spreads[static_cast<std::size_t>(side)] = 0.5 * original.box.extent[2];
      }
      // At its end, within its section's width of it: a post that runs on
      // past a seat meets it along its length, not with its end.
      const bool atEnd = 0.5 * original.box.extent[0] -
          std::abs((points[c] - original.box.center).dot(original.box.axes.col(0))) <=
        original.box.extent[1];
      if (original.shapeClass != ShapeClass::Planar && endOn && atEnd)
      {
        bores[static_cast<std::size_t>(side)] =
          0.5 * std::hypot(original.box.extent[1], original.box.extent[2]);
        ends[static_cast<std::size_t>(side)] = &reformed.parts[static_cast<std::size_t>(p)].vertices;
      }
    }
    const auto feet = contactFeet(indices[static_cast<std::size_t>(pairs[c][0])],
      indices[static_cast<std::size_t>(pairs[c][1])],
      points[c],
      normals[c],
      centres,
      radii,
      spreads,
      std::max(model.parts[static_cast<std::size_t>(pairs[c][0])].box.extent[2],
        model.parts[static_cast<std::size_t>(pairs[c][1])].box.extent[2]),
      across,
      ends,
      bores);
    acrossNormals[c] = across ? normals[c] : Eigen::Vector3d::Zero();
    return feet;
  };
  // Each part's stretch so far, as a factor: maxStretch bounds the total over
  // all the solves, not each solve's (five solves of 15% each shrank a side
  // rail to half its length).
  std::vector<double> stretched(static_cast<std::size_t>(n), 1.0);
  // A part none of whose contacts comes within half the analysis's contact
  // distance after the solves asked for would be left touching nothing: the
  // solves go on (up to three times as many) while there is one.
  const int solves = std::max(1, options.restoreIterations);
  const double holding = 0.5 * options.analysis.contactDistanceFraction * model.scale;
  // Each standing part and the height its foot is held at (the floor),
  // then each hovering leg and its own.
  std::vector<std::pair<int, double>> feetHeld;
  for (int i : standing)
  {
    feetHeld.emplace_back(i, floorHeight);
  }
  feetHeld.insert(feetHeld.end(), hovering.begin(), hovering.end());
  for (int solve = 0; solve < 3 * solves && !pairs.empty(); ++solve)
  {
    std::vector<MeshIndex> indices;
    indices.reserve(static_cast<std::size_t>(n));
    for (const auto& part : reformed.parts)
    {
      indices.emplace_back(part.vertices, part.faces);
    }
    std::vector<std::array<Eigen::Vector3d, 2>> feet(pairs.size());
    double gap = 0.0;
    for (std::size_t c = 0; c < pairs.size(); ++c)
    {
      feet[c] = footOf(indices, c);
      gap = std::max(gap, (feet[c][0] - feet[c][1]).norm());
    }
    report.largestGap = gap;
    // Closed only with the floor: a first solve that lifts every leg alike
    // to a plate (thinner than the slab it replaces) closes the contacts
    // and leaves the piece off the floor, which the next solves, that hold
    // the standing parts on it, stretch the legs down to again.
    double lifted = 0.0;
    for (std::size_t k = 0; k < feetHeld.size(); ++k)
    {
      const Eigen::MatrixX3d& v = reformed.parts[static_cast<std::size_t>(feetHeld[k].first)].vertices;
      if (v.rows() > 0)
      {
        const double off = (v * up).minCoeff() - feetHeld[k].second;
        // Above the floor, or off a hovering leg's own height either way.
        lifted = std::max(lifted, k < standing.size() ? off : std::abs(off));
      }
    }
    if (gap <= tolerance && lifted <= tolerance && solve > 0)
    {
      break;
    }
    if (solve >= solves)
    {
      std::vector<char> held(static_cast<std::size_t>(n), 0), met(static_cast<std::size_t>(n), 0);
      for (std::size_t c = 0; c < pairs.size(); ++c)
      {
        const char closed = (feet[c][0] - feet[c][1]).norm() <= holding ? 1 : 0;
        for (int p : pairs[c])
        {
          met[static_cast<std::size_t>(p)] = 1;
          held[static_cast<std::size_t>(p)] |= closed;
        }
      }
      if (held == met)
      {
        break;
      }
    }
    Eigen::MatrixX3d translations;
    Eigen::VectorXd stretches = Eigen::VectorXd::Zero(n);
    std::vector<Eigen::Vector3d> centers, axes;
    std::vector<double> lengths;
    // Each part stretches along the original part's longest axis, about its centroid.
    for (int i = 0; i < n; ++i)
    {
      const Part& part = reformed.parts[static_cast<std::size_t>(i)];
      centers.push_back(part.vertices.colwise().mean().transpose());
      axes.push_back(model.parts[static_cast<std::size_t>(i)].box.axes.col(0));
      lengths.push_back(model.parts[static_cast<std::size_t>(i)].box.extent[0]);
    }
    // Where each standing part's (and hovering leg's) lowest point now is,
    // and where it stood.
    std::vector<FloorFoot> floor;
    for (const auto& held : feetHeld)
    {
      const int i = held.first;
      const double height = held.second;
      const Eigen::MatrixX3d& v = reformed.parts[static_cast<std::size_t>(i)].vertices;
      if (v.rows() == 0)
      {
        continue;
      }
      Eigen::Index lowest = 0;
      (v * up).minCoeff(&lowest);
      FloorFoot foot{ i, v.row(lowest).transpose(), height };
      // A leg (its length within 45 degrees of upright), not a runner lying
      // along the floor, whose replacement's foot is all of its length.
      const bool leg = std::abs(model.parts[static_cast<std::size_t>(i)].box.axes.col(0).dot(up)) > std::cos(M_PI / 4.0);
      if (options.footAnchorWeight > 0.0 && solve > 0 && leg)
      {
        // The centres of the two feet's ends (their points within 1% of
        // the length of each one's lowest along the leg), now and in the
        // original: a raked leg's straight replacement stands on the corner
        // of its square end, not under its middle, where the original's
        // round foot stood.
        const Eigen::Vector3d axis = model.parts[static_cast<std::size_t>(i)].box.axes.col(0);
        const Eigen::Vector3d along = axis.dot(up) > 0.0 ? axis : Eigen::Vector3d(-axis);
        auto centre = [&](const Eigen::MatrixX3d& points)
        {
          const Eigen::VectorXd h = points * along;
          const double low = h.minCoeff(), reach = 0.01 * (h.maxCoeff() - low);
          Eigen::Vector3d sum = Eigen::Vector3d::Zero();
          int count = 0;
          for (Eigen::Index r = 0; r < points.rows(); ++r)
          {
            if (h[r] <= low + reach)
            {
              sum += points.row(r).transpose();
              ++count;
            }
          }
          return Eigen::Vector3d(sum / std::max(1, count));
        };
        foot.at = centre(v);
        foot.stand = centre(model.parts[static_cast<std::size_t>(i)].vertices);
        foot.anchor = std::sqrt(options.footAnchorWeight);
      }
      floor.push_back(foot);
    }
    // The first solve is the paper's (translations only); later ones may also
    // stretch each part a little to close the gaps translations cannot.
    status = options.stretchToContacts && solve > 0
      ? solveContactMotions(n,
          pairs,
          feet,
          fixed,
          centers,
          axes,
          lengths,
          options.stretchWeight,
          translations,
          stretches,
          floor,
          up,
          acrossNormals,
          options.normalWeight,
          options.tangentWeight)
      : solveContactTranslations(n, pairs, feet, fixed, translations);
    if (!status)
    {
      return status;
    }
    ++report.solves;
    for (int i = 0; i < n; ++i)
    {
      double& factor = stretched[static_cast<std::size_t>(i)];
      const double total = std::clamp(factor * (1.0 + stretches[i]), 1.0 - options.maxStretch, 1.0 + options.maxStretch);
      const double s = total / factor - 1.0;
      factor = total;
      Eigen::MatrixX3d& v = reformed.parts[static_cast<std::size_t>(i)].vertices;
      const Eigen::VectorXd along =
        (v.rowwise() - centers[static_cast<std::size_t>(i)].transpose()) *
        axes[static_cast<std::size_t>(i)];
      v += s * along * axes[static_cast<std::size_t>(i)].transpose();
      v.rowwise() += translations.row(i);
      for (std::size_t c = 0; c < pairs.size(); ++c)
      {
        for (int side = 0; side < 2; ++side)
        {
          if (pairs[c][static_cast<std::size_t>(side)] == i)
          {
            Eigen::Vector3d& foot = feet[c][static_cast<std::size_t>(side)];
            foot += s *
                (foot - centers[static_cast<std::size_t>(i)])
                  .dot(axes[static_cast<std::size_t>(i)]) *
                axes[static_cast<std::size_t>(i)] +
              translations.row(i).transpose();
          }
        }
      }
    }
    // The next round measures from where the two feet now meet.
    for (std::size_t c = 0; c < pairs.size(); ++c)
    {
      points[c] = 0.5 * (feet[c][0] + feet[c][1]);
    }
    if (!range.report(0.6 + 0.2 * std::min(1.0, (solve + 1.0) / solves)))
    {
      return Status::aborted();
    }
  }
  // Nothing below the floor: the solves keep the standing parts' lowest
  // points on it in the least-squares sense only, and a straight replacement
  // of a raked leg has a square end whose corner reaches below.
  // And nothing that stood on it left above it: a standing leg that the
  // solves left short of the floor (by at most reachFloorFraction of the
  // height, within its stretch) is stretched down onto it, and a runner
  // tilted up off it at an end where the original stood is sheared back
  // down, so that the piece stands on every foot it stood on, not on three
  // and a gap.
  if (!standing.empty())
  {
    const double slack = 1e-4 * model.scale;
    double top = -std::numeric_limits<double>::infinity();
    for (const Part& part : model.parts)
    {
      if (part.vertices.rows() > 0)
      {
        top = std::max(top, (part.vertices * up).maxCoeff());
      }
    }
    // The floor they now stand on: the original's, or, where the solves
    // lifted the whole piece (every standing part higher), the lowest of
    // them (the piece stands where it stands; it is not stretched down).
    double ground = std::numeric_limits<double>::infinity();
    for (int i : standing)
    {
      const Eigen::MatrixX3d& v = reformed.parts[static_cast<std::size_t>(i)].vertices;
      if (v.rows() > 0)
      {
        ground = std::min(ground, (v * up).minCoeff());
      }
    }
    ground = std::isfinite(ground) ? std::max(ground, floorHeight) : floorHeight;
    for (int i : standing)
    {
      const Part& original = model.parts[static_cast<std::size_t>(i)];
      const double room = std::max(0.0, 1.0 + options.maxStretch - stretched[static_cast<std::size_t>(i)]) *
        original.box.extent[0] * std::abs(original.box.axes.col(0).dot(up));
      reachFloor(reformed.parts[static_cast<std::size_t>(i)].vertices,
        original.box.axes.col(0),
        up,
        ground,
        std::min(options.reachFloorFraction * (top - floorHeight), room));
      // One lying across it, on both ends where the original stood on both
      // (the original's ends measured on the original's floor).
      const Eigen::MatrixX3d lifted = original.vertices.rowwise() + (ground - floorHeight) * up.transpose();
      settleOnFloor(reformed.parts[static_cast<std::size_t>(i)].vertices,
        lifted,
        original.box.axes.col(0),
        up,
        ground,
        0.01 * (top - floorHeight),
        options.reachFloorFraction * (top - floorHeight));
      // A raked leg's square end, standing on a corner, cut level.
      levelFoot(reformed.parts[static_cast<std::size_t>(i)].vertices,
        reformed.parts[static_cast<std::size_t>(i)].faces,
        original.box.axes.col(0),
        up,
        ground,
        0.01 * (top - floorHeight));
    }
    for (int i = 0; i < n; ++i)
    {
      levelOnFloor(reformed.parts[static_cast<std::size_t>(i)].vertices,
        model.parts[static_cast<std::size_t>(i)].box.axes.col(0),
        up,
        floorHeight - slack);
    }
  }
  // The largest gap where the original contacts were, after the last solve.
  {
    std::vector<MeshIndex> indices;
    for (const auto& part : reformed.parts)
    {
      indices.emplace_back(part.vertices, part.faces);
    }
    double gap = 0.0;
    for (std::size_t c = 0; c < pairs.size(); ++c)
    {
      const auto foot = footOf(indices, c);
      gap = std::max(gap, (foot[0] - foot[1]).norm());
    }
    report.largestGap = gap;
  }

  // A fresh analysis: the reformed model is a model like any other.
  for (auto& contact : reformed.contacts)
  {
    contact.jointType.clear();
  }
  // (Its warnings once, of the last analysis.)
  Warnings analysisWarnings;
  auto analyse = [&](double from, double to)
  {
    const ProgressRange analysisRange = range.sub(from, to);
    analysisWarnings.clear();
    return analyzeModel(reformed,
      options.analysis,
      analysisWarnings,
      [&analysisRange](double f) { return analysisRange.report(f); });
  };
  status = analyse(0.8, 0.9);
  if (!status)
  {
    return status;
  }
  // A shell (a bent sheet, a moulded seat) fitted to a bulky original keeps
  // its replacement's wall, scaled with it: a wall thinner than any stock of
  // its material is thickened to the nearest stock thickness, half on each
  // side, and the model analysed again.
  if (options.fit == ReformFit::Design)
  {
    const StockTable& stock = options.stock ? *options.stock : defaultStockTable();
    const double toMm = report.millimetresPerUnit;
    bool thickened = false;
    for (Part& part : reformed.parts)
    {
      // (A bent tube, hollow, votes its wall: it is no shell.)
      const bool shell = part.shapeClass != ShapeClass::Linear &&
        part.shapeClass != ShapeClass::Curvilinear && part.thickness > 0.0 &&
        part.thickness < 0.5 * part.box.extent[2];
      if (!shell || part.material == Material::Unknown)
      {
        continue;
      }
      double t = 0.0, w = 0.0;
      partSection(part, toMm, t, w);
      if (stock.formFor(part.material, t, w))
      {
        continue;
      }
      double nt = 0.0, nw = 0.0;
      stock.nearest(part.material, t, w, nt, nw, nullptr, true);
      // Thickened a little past the stock's edge, so that the vote measures it inside.
      nt *= 1.02;
      if (nt > t && stock.formFor(part.material, nt, w))
      {
        offsetSurface(part.vertices, part.faces, 0.5 * (nt - t) / toMm);
        thickened = true;
      }
    }
    if (thickened)
    {
      status = analyse(0.9, 1.0);
      if (!status)
      {
        return status;
      }
    }
  }
  warnings.insert(warnings.end(), analysisWarnings.begin(), analysisWarnings.end());
  // The original contacts restoration left open: farther apart, in the
  // analysis of the result, than they were in the original by more than the
  // solves' tolerance, or no longer in contact at all. A joint there spans
  // a gap (a weld, a screw across it) until the parts are brought together.
  {
    std::map<std::pair<int, int>, double> found;
    for (const Contact& c : reformed.contacts)
    {
      found[std::minmax(c.parts[0], c.parts[1])] = c.distance;
    }
    // The result's contacts: the original ones, restored, and the pairs
    // that touch. A pair the analysis finds within its contact distance
    // that is neither (a member that comes near a rail another member of its
    // part meets, 17 mm off) does not touch: no joint is made across it.
    std::set<std::pair<int, int>> original;
    for (const auto& pair : pairs)
    {
      original.insert(std::minmax(pair[0], pair[1]));
    }
    reformed.contacts.erase(std::remove_if(reformed.contacts.begin(),
                              reformed.contacts.end(),
                              [&](const Contact& c)
                              {
                                return c.distance > tolerance &&
                                  original.count(std::minmax(c.parts[0], c.parts[1])) == 0;
                              }),
      reformed.contacts.end());
    const double reach = options.analysis.contactDistanceFraction * reformed.scale;
    std::string listed;
    for (std::size_t c = 0; c < pairs.size(); ++c)
    {
      const auto it = found.find(std::minmax(pairs[c][0], pairs[c][1]));
      const double gap = it == found.end() ? std::numeric_limits<double>::infinity() : it->second;
      if (!(gap > pairDistances[c] + tolerance))
      {
        continue;
      }
      report.openContacts.push_back({ { pairs[c][0], pairs[c][1] }, gap });
      if (report.openContacts.size() <= 6)
      {
        listed += std::string(listed.empty() ? "" : ", ") + "'" +
          reformed.parts[static_cast<std::size_t>(pairs[c][0])].name + "' and '" +
          reformed.parts[static_cast<std::size_t>(pairs[c][1])].name + "' (" +
          (std::isfinite(gap) ? decimals(gap * report.millimetresPerUnit, 1) + " mm"
                              : "over " + decimals(reach * report.millimetresPerUnit, 1) + " mm") +
          ")";
      }
    }
    if (!report.openContacts.empty())
    {
      warnings.push_back("contact restoration left " + std::to_string(report.openContacts.size()) + " of " +
        std::to_string(pairs.size()) + " original contacts open: " + listed +
        (report.openContacts.size() > 6 ? ", ..." : "") +
        "; their joints span the gap until the parts are brought together");
    }
  }
  model = std::move(reformed);
  return Status::success();
}

} // namespace

namespace
{
Status tooManyParts(int parts, int given, int maximum)
{
  return Status::error("the model has " + std::to_string(parts) + " parts" +
    (parts == given ? std::string() : " (of " + std::to_string(given) + " split into members)") +
    "; reform takes at most " + std::to_string(maximum) +
    " (an STL exported without its groups is a part per piece: export the model's parts as groups)");
}
} // namespace

Status splitReformMembers(const Model& model,
  const ReformOptions& options,
  ReformMembers& out,
  const ProgressCallback& progress)
{
  out = ReformMembers();
  out.prepared = true;
  if (options.fit != ReformFit::Design || !options.splitMembers || !model.analysed ||
    model.numberOfParts() > options.maximumParts)
  {
    return Status::success(); // reformModel says what is wrong, if anything
  }
  // Parts of several members: each member reformed as a part of its own.
  out.members = model;
  out.split = splitMembers(out.members, out.origin, &out.warnings);
  if (out.split == 0)
  {
    out.members = Model();
    out.origin.clear();
    return Status::success();
  }
  if (out.members.numberOfParts() > options.maximumParts)
  {
    return tooManyParts(out.members.numberOfParts(), model.numberOfParts(), options.maximumParts);
  }
  const ProgressRange range(progress);
  return analyzeModel(out.members, options.analysis, out.warnings, [&range](double f) { return range.report(f); });
}

Status reformModel(Model& model,
  const std::vector<Material>& targets,
  const std::vector<Model>& databaseModels,
  const TrainedDatabase& database,
  const ReformOptions& options,
  ReformReport& report,
  Warnings& warnings,
  const ProgressCallback& progress,
  const ReformMembers* prepared)
{
  report = ReformReport();
  if (!model.analysed || !(model.scale > 0.0))
  {
    return Status::error("the model is not analysed: run part analysis first");
  }
  if (static_cast<int>(targets.size()) != model.numberOfParts())
  {
    return Status::error("the target materials must list every part");
  }
  if (model.numberOfParts() > options.maximumParts)
  {
    return tooManyParts(model.numberOfParts(), model.numberOfParts(), options.maximumParts);
  }
  if (options.fit != ReformFit::Design || !options.splitMembers)
  {
    return reformParts(model, targets, databaseModels, database, options, report, warnings, progress);
  }
  const ProgressRange range(progress);
  ReformMembers own;
  const ReformMembers* split = prepared && prepared->prepared ? prepared : &own;
  if (split == &own)
  {
    if (Status status = splitReformMembers(model, options, own, [sub = range.sub(0.0, 0.15)](double f) { return sub.report(f); });
        !status)
    {
      return status;
    }
  }
  warnings.insert(warnings.end(), split->warnings.begin(), split->warnings.end());
  if (split->split == 0)
  {
    return reformParts(model, targets, databaseModels, database, options, report, warnings, progress);
  }
  if (split->members.numberOfParts() > options.maximumParts)
  {
    return tooManyParts(split->members.numberOfParts(), model.numberOfParts(), options.maximumParts);
  }
  if (!range.report(0.15))
  {
    return Status::aborted();
  }
  Model members = split->members;
  const std::vector<int>& origin = split->origin;
  std::vector<Material> memberTargets;
  for (int o : origin)
  {
    memberTargets.push_back(targets[static_cast<std::size_t>(o)]);
  }
  members.up = model.up;
  members.category = model.category;
  Status status = reformParts(members,
    memberTargets,
    databaseModels,
    database,
    options,
    report,
    warnings,
    [sub = range.sub(0.15, 1.0)](double f) { return sub.report(f); },
    origin);
  if (!status)
  {
    return status;
  }
  report.splitParts = split->split;
  report.members = static_cast<int>(origin.size()) - (model.numberOfParts() - split->split);
  model = std::move(members);
  return Status::success();
}

} // namespace mesh2fab
