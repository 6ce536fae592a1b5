#include "AngleOptimization.h"

#include "DesignCheck.h"
#include "DisjointSets.h"
#include "OrientedBoxFit.h"
#include "Outline.h"

#include <ceres/ceres.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <memory>
#include <numeric>
#include <set>

namespace mesh2fab
{

const char* angleRelaxationName(AngleRelaxation relaxation)
{
  switch (relaxation)
  {
    case AngleRelaxation::Slide:
      return "slide";
    case AngleRelaxation::Rotate:
      return "rotate";
    case AngleRelaxation::Release:
      return "release";
    case AngleRelaxation::Turn:
      return "turn";
    case AngleRelaxation::Keep:
      break;
  }
  return "keep";
}

double targetAngle(const TrainedDatabase& database,
  Material material,
  double angle,
  double threshold)
{
  if (std::isnan(angle) || (material != Material::Wood && material != Material::Metal))
  {
    return angle;
  }
  const auto& histogram = database.angleHistograms[material == Material::Wood ? 0 : 1];
  if (histogram.empty() || database.feasibility(material, angle) >= threshold)
  {
    return angle;
  }
  const double width = database.angleBinWidth;
  const int bins = static_cast<int>(histogram.size());
  double best = angle;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (int b = 0; b < bins; ++b)
  {
    if (histogram[static_cast<std::size_t>(b)] < threshold)
    {
      continue;
    }
    const double lo = b * width;
    const double hi = std::min(90.0, (b + 1) * width);
    const double distance = angle < lo ? lo - angle : (angle > hi ? angle - hi : 0.0);
    // The first and last bins hold the exact 0 and 90 degrees of parallel and
    // orthogonal parts; an inner bin is represented by its centre.
    const double point = b == 0 ? 0.0 : (b == bins - 1 ? 90.0 : 0.5 * (lo + hi));
    if (distance < bestDistance - 1e-12)
    {
      bestDistance = distance;
      best = point;
    }
  }
  return best;
}

std::array<double, 2> feasibleRange(const TrainedDatabase& database,
  Material material,
  double angle,
  double threshold,
  double margin)
{
  const std::array<double, 2> keep{ { angle, angle } };
  if (std::isnan(angle) || (material != Material::Wood && material != Material::Metal))
  {
    return keep;
  }
  const auto& histogram = database.angleHistograms[material == Material::Wood ? 0 : 1];
  const double width = database.angleBinWidth;
  const int bins = static_cast<int>(histogram.size());
  // The runs of feasible bins, in degrees.
  std::vector<std::array<double, 2>> runs;
  for (int b = 0; b < bins; ++b)
  {
    if (histogram[static_cast<std::size_t>(b)] < threshold)
    {
      continue;
    }
    const double lo = b * width, hi = std::min(90.0, (b + 1) * width);
    if (!runs.empty() && std::abs(runs.back()[1] - lo) < 1e-9)
    {
      runs.back()[1] = hi;
    }
    else
    {
      runs.push_back({ { lo, hi } });
    }
  }
  if (runs.empty())
  {
    return keep;
  }
  std::size_t nearest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t r = 0; r < runs.size(); ++r)
  {
    const double distance =
      angle < runs[r][0] ? runs[r][0] - angle : (angle > runs[r][1] ? angle - runs[r][1] : 0.0);
    if (distance < best - 1e-12)
    {
      best = distance;
      nearest = r;
    }
  }
  std::array<double, 2> range = runs[nearest];
  const double lo = range[0] > 1e-9 ? range[0] + margin : range[0];
  const double hi = range[1] < 90.0 - 1e-9 ? range[1] - margin : range[1];
  // The first and last bins alone hold the exact 0 and 90 degrees of
  // parallel and orthogonal parts (targetAngle).
  if (range[1] - range[0] <= width + 1e-9 && (range[0] < 1e-9 || range[1] > 90.0 - 1e-9))
  {
    range[0] = range[1] = range[0] < 1e-9 ? 0.0 : 90.0;
  }
  else if (lo > hi)
  {
    range = { { 0.5 * (range[0] + range[1]), 0.5 * (range[0] + range[1]) } };
  }
  else
  {
    range = { { lo, hi } };
  }
  if (best == 0.0)
  {
    range[0] = std::min(range[0], angle);
    range[1] = std::max(range[1], angle);
  }
  return range;
}

namespace
{
// Whether a point lies at the end face of a linear part's box: no further
// from the face across its longest axis than from the nearest side face, to a
// tenth of the part's thickness (a point outside the box counts by how far it
// lies beyond each face's plane), so that a contact at the edge where the end
// meets a side (a rail set on a leg's top, flush with its side) is at the end.
bool atEndFace(const Part& part, const Eigen::Vector3d& point)
{
  const OrientedBox& box = part.box;
  const Eigen::Vector3d local = box.axes.transpose() * (point - box.center);
  const double end = 0.5 * box.extent[0] - std::abs(local[0]);
  const double side =
    std::min(0.5 * box.extent[1] - std::abs(local[1]), 0.5 * box.extent[2] - std::abs(local[2]));
  return end <= side + 0.1 * box.extent[2];
}

// The normal of the side face of a linear part's box nearest a point.
Eigen::Vector3d nearestSideNormal(const Part& part, const Eigen::Vector3d& point)
{
  const OrientedBox& box = part.box;
  const Eigen::Vector3d local = box.axes.transpose() * (point - box.center);
  const int k =
    0.5 * box.extent[1] - std::abs(local[1]) <= 0.5 * box.extent[2] - std::abs(local[2]) ? 1 : 2;
  return box.axes.col(k);
}
} // namespace

bool isLapContact(const Model& model, const Contact& contact)
{
  const Part& a = model.parts[static_cast<std::size_t>(contact.parts[0])];
  const Part& b = model.parts[static_cast<std::size_t>(contact.parts[1])];
  if (a.shapeClass != ShapeClass::Linear || b.shapeClass != ShapeClass::Linear ||
    atEndFace(a, contact.point) || atEndFace(b, contact.point))
  {
    return false;
  }
  // Face on face: each side face across the other part's axis (to 15
  // degrees), the parts in parallel planes, one over the other. Two bars side
  // by side in one plane at an angle (a brace's side against a leg) touch
  // along an edge, and their joint is cut to that angle.
  const double most = std::sin(15.0 * M_PI / 180.0);
  return std::abs(nearestSideNormal(a, contact.point).dot(b.box.axes.col(0))) <= most &&
    std::abs(nearestSideNormal(b, contact.point).dot(a.box.axes.col(0))) <= most;
}

Material contactMaterial(const Model& model, const Contact& contact, bool judgeLaps)
{
  const Material a = model.parts[static_cast<std::size_t>(contact.parts[0])].material;
  const Material b = model.parts[static_cast<std::size_t>(contact.parts[1])].material;
  if (!(a == b && (a == Material::Wood || a == Material::Metal)))
  {
    return Material::Unknown;
  }
  return !judgeLaps && isLapContact(model, contact) ? Material::Unknown : a;
}

void computeFeasibility(Model& model, const TrainedDatabase& database, bool judgeLaps)
{
  for (Contact& contact : model.contacts)
  {
    contact.feasibility =
      database.feasibility(contactMaterial(model, contact, judgeLaps), contact.angle);
  }
}

Eigen::Vector3d detectUpDirection(const Model& model)
{
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const Part& part : model.parts)
  {
    if (part.vertices.rows() > 0)
    {
      lo = lo.cwiseMin(part.vertices.colwise().minCoeff().transpose());
      hi = hi.cwiseMax(part.vertices.colwise().maxCoeff().transpose());
    }
  }
  const Eigen::Vector3d size = (hi - lo).cwiseMax(0.0);
  const double tolerance = 0.005 * std::max(size.norm(), 1e-12);
  // Candidates in the order that wins ties: +Z, +Y, +X, -Z, -Y, -X.
  const int axes[6] = { 2, 1, 0, 2, 1, 0 };
  const double signs[6] = { 1, 1, 1, -1, -1, -1 };
  Eigen::Vector3d best = Eigen::Vector3d::UnitZ();
  int bestFeet = -1;
  for (int k = 0; k < 6; ++k)
  {
    const int axis = axes[k];
    const double sign = signs[k];
    const double ground = sign > 0 ? lo[axis] : -hi[axis];
    const int u = (axis + 1) % 3;
    const int v = (axis + 2) % 3;
    const double width = std::max(size[u], size[v]);
    int feet = 0;
    for (const Part& part : model.parts)
    {
      double minU = std::numeric_limits<double>::infinity(), maxU = -minU;
      double minV = minU, maxV = -minU;
      bool touches = false;
      for (Eigen::Index i = 0; i < part.vertices.rows(); ++i)
      {
        if (sign * part.vertices(i, axis) - ground <= tolerance)
        {
          touches = true;
          minU = std::min(minU, part.vertices(i, u));
          maxU = std::max(maxU, part.vertices(i, u));
          minV = std::min(minV, part.vertices(i, v));
          maxV = std::max(maxV, part.vertices(i, v));
        }
      }
      if (touches && std::max(maxU - minU, maxV - minV) < 0.25 * width)
      {
        ++feet;
      }
    }
    if (feet > bestFeet)
    {
      bestFeet = feet;
      best = Eigen::Vector3d::Zero();
      best[axis] = sign;
    }
  }
  return best;
}

namespace
{

using Vec3 = Eigen::Vector3d;

// Ceres residuals of equ:angle_opt, in coordinates normalised by ModelScale.

// theta(s_i, s_j) - theta*: the angle of two lines, in [0, pi/2].
struct AngleCost
{
  double lo, hi; // the range asked for (lo == hi: a target)
  template <typename T>
  bool operator()(const T* a1, const T* b1, const T* a2, const T* b2, T* r) const
  {
    T d1[3], d2[3];
    for (int k = 0; k < 3; ++k)
    {
      d1[k] = b1[k] - a1[k];
      d2[k] = b2[k] - a2[k];
    }
    const T cx = d1[1] * d2[2] - d1[2] * d2[1];
    const T cy = d1[2] * d2[0] - d1[0] * d2[2];
    const T cz = d1[0] * d2[1] - d1[1] * d2[0];
    const T cross = sqrt(cx * cx + cy * cy + cz * cz + T(1e-18));
    const T dot = d1[0] * d2[0] + d1[1] * d2[1] + d1[2] * d2[2];
    const T angle = atan2(cross, sqrt(dot * dot + T(1e-18)));
    if (angle < T(lo))
    {
      r[0] = angle - T(lo);
    }
    else if (angle > T(hi))
    {
      r[0] = angle - T(hi);
    }
    else
    {
      r[0] = T(0.0);
    }
    return true;
  }
};

// An end that slides on another part's segment: end = a + t (b - a) + offset.
struct SlideCost
{
  Vec3 offset;
  double weight;
  template <typename T>
  bool operator()(const T* end, const T* a, const T* b, const T* t, T* r) const
  {
    for (int k = 0; k < 3; ++k)
    {
      r[k] = T(this->weight) * (end[k] - (a[k] + t[0] * (b[k] - a[k])) - T(this->offset[k]));
    }
    return true;
  }
};

// A fixed point that stays on a moving segment: a + t (b - a) + offset = point.
struct ThroughCost
{
  Vec3 point;
  double weight;
  template <typename T>
  bool operator()(const T* a, const T* b, const T* t, T* r) const
  {
    for (int k = 0; k < 3; ++k)
    {
      r[k] = T(this->weight) * (a[k] + t[0] * (b[k] - a[k]) - T(this->point[k]));
    }
    return true;
  }
};

// weight (x - x0): an end pinned at a point (rotation about it) or, with a small
// weight, pulled towards where it was.
struct PointCost
{
  Vec3 point;
  double weight;
  template <typename T>
  bool operator()(const T* x, T* r) const
  {
    for (int k = 0; k < 3; ++k)
    {
      r[k] = T(this->weight) * (x[k] - T(this->point[k]));
    }
    return true;
  }
};

// weight (x - x0) . n: a point that stays in a plane.
struct PlaneCost
{
  Vec3 point;
  Vec3 normal;
  double weight;
  template <typename T>
  bool operator()(const T* x, T* r) const
  {
    r[0] = T(0);
    for (int k = 0; k < 3; ++k)
    {
      r[0] += T(this->weight) * (x[k] - T(this->point[k])) * T(this->normal[k]);
    }
    return true;
  }
};

// weight (b - a) x d0 / |b - a|: a segment that keeps its direction d0 (it may
// move and stretch, not turn).
struct DirectionCost
{
  Vec3 direction;
  double weight;
  template <typename T>
  bool operator()(const T* a, const T* b, T* r) const
  {
    T d[3];
    T l2 = T(1e-18);
    for (int k = 0; k < 3; ++k)
    {
      d[k] = b[k] - a[k];
      l2 += d[k] * d[k];
    }
    const T l = sqrt(l2);
    const T u[3] = { T(this->direction[0]), T(this->direction[1]), T(this->direction[2]) };
    r[0] = T(this->weight) * (d[1] * u[2] - d[2] * u[1]) / l;
    r[1] = T(this->weight) * (d[2] * u[0] - d[0] * u[2]) / l;
    r[2] = T(this->weight) * (d[0] * u[1] - d[1] * u[0]) / l;
    return true;
  }
};

// sqrt(w_l) (|a - b|^2 - |a0 - b0|^2).
struct LengthCost
{
  double squaredLength;
  double weight;
  template <typename T>
  bool operator()(const T* a, const T* b, T* r) const
  {
    T l2 = T(0);
    for (int k = 0; k < 3; ++k)
    {
      l2 += (a[k] - b[k]) * (a[k] - b[k]);
    }
    r[0] = T(std::sqrt(this->weight)) * (l2 - T(this->squaredLength));
    return true;
  }
};

// sqrt(w_r) exp(-(|a_m - a_n|^2 + |b_m - b_n|^2) / (2 sigma^2)): squared, the
// paper's Repulse(s_m, s_n) times w_r.
struct RepulsionCost
{
  double sigma;
  double weight;
  template <typename T>
  bool operator()(const T* am, const T* bm, const T* an, const T* bn, T* r) const
  {
    T d = T(0);
    for (int k = 0; k < 3; ++k)
    {
      d += (am[k] - an[k]) * (am[k] - an[k]) + (bm[k] - bn[k]) * (bm[k] - bn[k]);
    }
    r[0] = T(std::sqrt(this->weight)) * exp(-d / T(2.0 * this->sigma * this->sigma));
    return true;
  }
};

double lineAngle(const Vec3& d1, const Vec3& d2)
{
  const double cross = d1.cross(d2).norm();
  return std::atan2(cross, std::abs(d1.dot(d2)));
}

// The motion that maps a part's old segment onto its new one: rotation of the
// old direction onto the new, scaling along it, translation of the midpoint.
struct SegmentMotion
{
  Vec3 c0 = Vec3::Zero(), u0 = Vec3::UnitX(), c1 = Vec3::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  double stretch = 1.0;

  SegmentMotion() = default;
  SegmentMotion(const Vec3& a0, const Vec3& b0, const Vec3& a1, const Vec3& b1)
  {
    this->c0 = 0.5 * (a0 + b0);
    this->c1 = 0.5 * (a1 + b1);
    const double l0 = (b0 - a0).norm();
    const double l1 = (b1 - a1).norm();
    this->u0 = (b0 - a0) / l0;
    this->rotation = Eigen::Quaterniond::FromTwoVectors(this->u0, (b1 - a1) / l1);
    this->stretch = l1 / l0;
  }
  Vec3 apply(const Vec3& p) const
  {
    Vec3 q = p - this->c0;
    q += (this->stretch - 1.0) * q.dot(this->u0) * this->u0;
    return this->c1 + this->rotation * q;
  }
};

struct ContactInfo
{
  std::array<bool, 2> segment{ { false, false } }; // the part is abstracted by a segment
  std::array<double, 2> lambda{ { 0.0, 0.0 } };    // projection of c on the part's segment
  std::array<int, 2> end{ { -1, -1 } };            // 0 or 1: c is at that end; -1: not at an end
  Material material = Material::Unknown;
  bool lap = false; // a lap left unjudged (AngleOptimizationOptions::judgeLaps off)
  bool infeasible = false;
  double target = notApplicable; // degrees
  std::array<double, 2> range{ { notApplicable, notApplicable } }; // asked for, degrees
  std::array<bool, 2> mover{ { false, false } };
  int group = -1; // class of symmetric infeasible contacts
  int side0 = 0;  // which of parts[0], parts[1] is side 0 of the class
};

struct Choice
{
  AngleRelaxation relaxation = AngleRelaxation::Keep;
  int side = 0; // the side of the class that moves
};

// Everything an assignment's solve and evaluation need, in normalised units.
class Problem
{
public:
  Problem(const Model& model,
    const TrainedDatabase& database,
    const AngleOptimizationOptions& options,
    const Vec3& up)
    : M(model)
    , Database(database)
    , Options(options)
    , Up(up)
  {
    const std::size_t n = model.parts.size();
    this->Scale = model.scale > 0.0 ? model.scale : 1.0;
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d hi = -lo;
    for (const Part& part : model.parts)
    {
      lo = lo.cwiseMin(part.vertices.colwise().minCoeff().transpose());
      hi = hi.cwiseMax(part.vertices.colwise().maxCoeff().transpose());
    }
    this->Origin = 0.5 * (lo + hi);
    this->ContactDistance = options.analysis.contactDistanceFraction;

    this->IsSegment.assign(n, false);
    this->A0.assign(n, Vec3::Zero());
    this->B0.assign(n, Vec3::Zero());
    this->Lowest.assign(n, 0.0);
    double ground = std::numeric_limits<double>::infinity();
    for (std::size_t p = 0; p < n; ++p)
    {
      const Part& part = model.parts[p];
      double lowest = std::numeric_limits<double>::infinity();
      for (Eigen::Index v = 0; v < part.vertices.rows(); ++v)
      {
        lowest = std::min(lowest, this->normalise(part.vertices.row(v).transpose()).dot(up));
      }
      this->Lowest[p] = lowest;
      ground = std::min(ground, lowest);
      if (part.shapeClass != ShapeClass::Linear || !(part.box.extent[0] > 0.0))
      {
        continue;
      }
      const Vec3 axis = part.box.axes.col(0);
      const Vec3 c = this->normalise(part.box.center);
      const double half = 0.5 * part.box.extent[0] / this->Scale;
      this->IsSegment[p] = true;
      this->A0[p] = c - half * axis;
      this->B0[p] = c + half * axis;
    }
    this->Ground = ground;
    // Ends on the ground: of a part that stands on it, the ends of its segment
    // within its half section of the ground (a leg's foot, both ends of a
    // runner lying on it).
    this->GroundEnd.assign(n, { { false, false } });
    for (std::size_t p = 0; p < n; ++p)
    {
      if (!this->IsSegment[p] || this->Lowest[p] - ground > this->ContactDistance)
      {
        continue;
      }
      const double reach =
        this->ContactDistance + 0.55 * model.parts[p].box.extent[1] / this->Scale;
      this->GroundEnd[p][0] = this->A0[p].dot(up) - ground <= reach;
      this->GroundEnd[p][1] = this->B0[p].dot(up) - ground <= reach;
    }

    // Contacts: where they lie on each segment, and which are infeasible.
    this->Info.resize(model.contacts.size());
    std::vector<std::array<bool, 2>> hasEnd = this->GroundEnd;
    for (std::size_t e = 0; e < model.contacts.size(); ++e)
    {
      const Contact& contact = model.contacts[e];
      ContactInfo& info = this->Info[e];
      const Vec3 c = this->normalise(contact.point);
      for (int s = 0; s < 2; ++s)
      {
        const auto p = static_cast<std::size_t>(contact.parts[static_cast<std::size_t>(s)]);
        if (!this->IsSegment[p])
        {
          continue;
        }
        const Vec3 d = this->B0[p] - this->A0[p];
        const double lambda = std::clamp((c - this->A0[p]).dot(d) / d.squaredNorm(), 0.0, 1.0);
        info.segment[static_cast<std::size_t>(s)] = true;
        info.lambda[static_cast<std::size_t>(s)] = lambda;
        info.end[static_cast<std::size_t>(s)] =
          lambda <= options.endFraction ? 0 : (lambda >= 1.0 - options.endFraction ? 1 : -1);
        if (info.end[static_cast<std::size_t>(s)] >= 0)
        {
          hasEnd[p][static_cast<std::size_t>(info.end[static_cast<std::size_t>(s)])] = true;
        }
      }
      info.material = contactMaterial(model, contact, options.judgeLaps);
      info.lap = !options.judgeLaps && isLapContact(model, contact);
      info.target =
        targetAngle(database, info.material, contact.angle, options.feasibilityThreshold);
      info.infeasible = !std::isnan(contact.angle) && (info.segment[0] || info.segment[1]) &&
        database.feasibility(info.material, contact.angle) < options.feasibilityThreshold &&
        std::abs(info.target - contact.angle) > 1e-9;
      info.range = options.paperTargets
        ? std::array<double, 2>{ { info.infeasible ? info.target : contact.angle,
            info.infeasible ? info.target : contact.angle } }
        : feasibleRange(database, info.material, contact.angle, options.feasibilityThreshold,
            options.feasibleMargin);
    }

    // Repetition classes; which parts may move (section 4.4: parts with no
    // contact at one end are fixed, and parts whose symmetric partners have no
    // angle problem).
    DisjointSets repeated(n);
    for (const auto& r : model.repetitions)
    {
      repeated.unite(r[0], r[1]);
    }
    this->RepetitionClass.resize(n);
    for (std::size_t p = 0; p < n; ++p)
    {
      this->RepetitionClass[p] = repeated.find(static_cast<int>(p));
    }
    std::vector<bool> hasProblem(n, false);
    for (std::size_t e = 0; e < model.contacts.size(); ++e)
    {
      if (this->Info[e].infeasible)
      {
        for (int p : model.contacts[e].parts)
        {
          hasProblem[static_cast<std::size_t>(p)] = true;
        }
      }
    }
    this->Movable.assign(n, false);
    this->CanFollow.assign(n, false);
    // A part is kept still where more of its congruent partners have no
    // angle problem than have one: moving it would break the symmetry of
    // the design. After reform, unrelated parts are often congruent (the same
    // database part fitted to a leg and to a back rail), so a single fine
    // partner does not fix a part whose like parts all need to move.
    std::map<int, std::array<int, 2>> classProblems; // fine, with a problem
    for (std::size_t p = 0; p < n; ++p)
    {
      ++classProblems[this->RepetitionClass[p]][hasProblem[p] ? 1 : 0];
    }
    for (std::size_t p = 0; p < n; ++p)
    {
      const auto& counts = classProblems[this->RepetitionClass[p]];
      const bool partnerFine = options.paperSymmetry ? counts[0] > 0 : counts[0] > counts[1];
      const bool grounded = this->Lowest[p] - this->Ground <= this->ContactDistance;
      this->Movable[p] = this->IsSegment[p] && hasProblem[p] && hasEnd[p][0] && hasEnd[p][1] &&
        !partnerFine && !(grounded && options.fixGrounded);
      this->CanFollow[p] = options.followNeighbours && this->IsSegment[p] && hasEnd[p][0] &&
        hasEnd[p][1] && !(grounded && options.fixGrounded);
    }

    // Classes of symmetric infeasible contacts, and their choices.
    std::map<std::array<int, 2>, int> groupOf;
    for (std::size_t e = 0; e < model.contacts.size(); ++e)
    {
      ContactInfo& info = this->Info[e];
      if (!info.infeasible)
      {
        continue;
      }
      const Contact& contact = model.contacts[e];
      for (int s = 0; s < 2; ++s)
      {
        const auto p = static_cast<std::size_t>(contact.parts[static_cast<std::size_t>(s)]);
        // A part met at one of its ends slides or rotates; one met mid-span
        // by another segment turns.
        info.mover[static_cast<std::size_t>(s)] = this->Movable[p] &&
          (info.end[static_cast<std::size_t>(s)] >= 0 ||
            (options.turnMidSpan && info.segment[0] && info.segment[1]));
      }
      const int c0 = this->RepetitionClass[static_cast<std::size_t>(contact.parts[0])];
      const int c1 = this->RepetitionClass[static_cast<std::size_t>(contact.parts[1])];
      info.side0 = c0 < c1 ? 0 : (c1 < c0 ? 1 : (info.end[0] >= 0 ? 0 : 1));
      const std::array<int, 2> key{ { std::min(c0, c1), std::max(c0, c1) } };
      auto it = groupOf.find(key);
      if (it == groupOf.end())
      {
        it = groupOf.emplace(key, static_cast<int>(this->Choices.size())).first;
        std::vector<Choice> choices;
        for (int side = 0; side < 2; ++side)
        {
          const int s = side == 0 ? info.side0 : 1 - info.side0;
          if (!info.mover[static_cast<std::size_t>(s)])
          {
            continue;
          }
          if (info.end[static_cast<std::size_t>(s)] >= 0)
          {
            choices.push_back({ AngleRelaxation::Slide, side });
            choices.push_back({ AngleRelaxation::Rotate, side });
          }
          else
          {
            choices.push_back({ AngleRelaxation::Turn, side });
          }
        }
        if (choices.empty())
        {
          choices.push_back({ AngleRelaxation::Keep, 0 });
        }
        else
        {
          choices.push_back({ AngleRelaxation::Release, 0 });
        }
        this->Choices.push_back(choices);
        this->Representative.push_back(static_cast<int>(e));
      }
      info.group = it->second;
    }
  }

  Vec3 normalise(const Vec3& x) const { return (x - this->Origin) / this->Scale; }
  Vec3 denormalise(const Vec3& x) const { return this->Origin + this->Scale * x; }

  const std::vector<std::vector<Choice>>& choices() const { return this->Choices; }
  const std::vector<ContactInfo>& info() const { return this->Info; }

  // The assignment that moves nothing: every class released (or kept).
  std::vector<int> identity() const
  {
    std::vector<int> assignment;
    for (const auto& choices : this->Choices)
    {
      assignment.push_back(static_cast<int>(choices.size()) - 1);
    }
    return assignment;
  }

  // Classes of infeasible contacts whose possible movers are the same parts or
  // touch, as connected groups. Groups do not interact: each is enumerated
  // with the others kept still, so the work is a sum over groups instead of a
  // product.
  std::vector<std::vector<int>> independentGroups() const
  {
    const std::size_t n = this->M.parts.size();
    const std::size_t classes = this->Choices.size();
    std::vector<std::vector<int>> classesOf(n);
    for (std::size_t e = 0; e < this->Info.size(); ++e)
    {
      const ContactInfo& info = this->Info[e];
      for (int s = 0; s < 2; ++s)
      {
        if (info.infeasible && info.mover[static_cast<std::size_t>(s)])
        {
          classesOf[static_cast<std::size_t>(
                      this->M.contacts[e].parts[static_cast<std::size_t>(s)])]
            .push_back(info.group);
        }
      }
    }
    DisjointSets sets(classes);
    auto unite = [&](const std::vector<int>& a, const std::vector<int>& b)
    {
      for (int x : a)
      {
        for (int y : b)
        {
          sets.unite(x, y);
        }
      }
    };
    for (std::size_t p = 0; p < n; ++p)
    {
      unite(classesOf[p], classesOf[p]);
    }
    for (const Contact& contact : this->M.contacts)
    {
      unite(classesOf[static_cast<std::size_t>(contact.parts[0])],
        classesOf[static_cast<std::size_t>(contact.parts[1])]);
    }
    std::map<int, std::vector<int>> byRoot;
    for (std::size_t g = 0; g < classes; ++g)
    {
      byRoot[sets.find(static_cast<int>(g))].push_back(static_cast<int>(g));
    }
    std::vector<std::vector<int>> groups;
    for (auto& [root, members] : byRoot)
    {
      groups.push_back(members);
    }
    std::sort(groups.begin(), groups.end());
    return groups;
  }

  // The relaxation and moving part of contact e under an assignment.
  std::pair<AngleRelaxation, int> relaxationOf(std::size_t e,
    const std::vector<int>& assignment) const
  {
    const ContactInfo& info = this->Info[e];
    if (!info.infeasible)
    {
      return { AngleRelaxation::Keep, -1 };
    }
    const Choice& choice = this->Choices[static_cast<std::size_t>(
      info.group)][static_cast<std::size_t>(assignment[static_cast<std::size_t>(info.group)])];
    if (choice.relaxation == AngleRelaxation::Keep || choice.relaxation == AngleRelaxation::Release)
    {
      return { choice.relaxation, -1 };
    }
    const int s = choice.side == 0 ? info.side0 : 1 - info.side0;
    if (!info.mover[static_cast<std::size_t>(s)])
    {
      return { AngleRelaxation::Release, -1 };
    }
    return { choice.relaxation, this->M.contacts[e].parts[static_cast<std::size_t>(s)] };
  }

  struct Solution
  {
    std::vector<Vec3> a, b;      // segments after, normalised
    std::vector<bool> moving;    // per part
    std::vector<bool> rotating;  // per part
    std::vector<bool> keptByFit; // per contact: a constraint holds it
    std::vector<Vec3> carry;     // per part that is not a moving segment: its translation
    double objective = 0.0;      // equ:angle_formulation plus the w_l, w_r terms
    int broken = 0;
    bool hanging = false;
    bool stretched = false; // a turning part changed its length beyond the bound
    double movement = 0.0;
  };

  // Solves equ:angle_opt for one assignment and evaluates the result.
  Solution solve(const std::vector<int>& assignment) const
  {
    const std::size_t n = this->M.parts.size();
    Solution solution;
    solution.a = this->A0;
    solution.b = this->B0;
    solution.moving.assign(n, false);
    solution.rotating.assign(n, false);
    solution.keptByFit.assign(this->M.contacts.size(), false);
    std::vector<std::pair<AngleRelaxation, int>> relaxation(this->M.contacts.size());
    std::vector<bool> turning(n, false);
    for (std::size_t e = 0; e < this->M.contacts.size(); ++e)
    {
      relaxation[e] = this->relaxationOf(e, assignment);
      if (relaxation[e].second >= 0)
      {
        solution.moving[static_cast<std::size_t>(relaxation[e].second)] = true;
        // (A part that turns is held at both ends, by its contacts and the
        // ground, and takes the length they give it; its ends slide over
        // boards and the ground, so a firmer pull keeps them near.)
        turning[static_cast<std::size_t>(relaxation[e].second)] =
          turning[static_cast<std::size_t>(relaxation[e].second)] ||
          relaxation[e].first == AngleRelaxation::Turn;
        if (relaxation[e].first == AngleRelaxation::Rotate)
        {
          solution.rotating[static_cast<std::size_t>(relaxation[e].second)] = true;
        }
      }
    }
    if (std::none_of(solution.moving.begin(), solution.moving.end(), [](bool m) { return m; }))
    {
      this->evaluate(solution);
      return solution;
    }
    // Linear parts whose end rests on the middle of a moving part follow it,
    // keeping their direction (they slide and stretch with it, they do not
    // turn).
    std::vector<bool> followers(n, false);
    {
      std::vector<bool> follows(n, false);
      for (std::size_t e = 0; e < this->M.contacts.size(); ++e)
      {
        const Contact& contact = this->M.contacts[e];
        const ContactInfo& info = this->Info[e];
        for (std::size_t s = 0; s < 2; ++s)
        {
          // q's end on the middle of p: kept still, it would pin p's axis
          // to the point.
          const auto p = static_cast<std::size_t>(contact.parts[s]);
          const auto q = static_cast<std::size_t>(contact.parts[1 - s]);
          follows[q] = follows[q] ||
            (solution.moving[p] && !solution.moving[q] && this->CanFollow[q] &&
              info.segment[0] && info.segment[1] && info.end[s] < 0 && info.end[1 - s] >= 0);
        }
      }
      for (std::size_t p = 0; p < n; ++p)
      {
        solution.moving[p] = solution.moving[p] || follows[p];
      }
      followers = follows;
    }

    ceres::Problem::Options problemOptions;
    ceres::Problem problem(problemOptions);
    std::vector<std::array<double, 3>> ends(2 * n);
    for (std::size_t p = 0; p < n; ++p)
    {
      for (int k = 0; k < 3; ++k)
      {
        ends[2 * p][static_cast<std::size_t>(k)] = this->A0[p][k];
        ends[2 * p + 1][static_cast<std::size_t>(k)] = this->B0[p][k];
      }
    }
    std::set<std::size_t> used;
    auto block = [&](std::size_t p, int which) -> double*
    {
      double* x = ends[2 * p + static_cast<std::size_t>(which)].data();
      if (used.insert(2 * p + static_cast<std::size_t>(which)).second)
      {
        problem.AddParameterBlock(x, 3);
        if (!solution.moving[p])
        {
          problem.SetParameterBlockConstant(x);
        }
      }
      return x;
    };
    const double w = this->Options.constraintWeight;
    std::deque<double> parameters; // t of each slide, stable addresses
    struct Constraint
    {
      std::size_t contact;
      int kind; // 0 slide, 1 through, 2 pin, 3 on a board's plane
      std::size_t part, host;
      int end;
      double* t;
      Vec3 offset;
    };
    std::vector<Constraint> constraints;
    // Slides per part: the hosts its ends slide on (for the repulsion term).
    std::vector<std::array<int, 2>> slideHost(n, { { -1, -1 } });

    auto addSlide = [&](std::size_t e, std::size_t p, int end, std::size_t host, double lambda)
    {
      if (host == p || !(lambda >= 0.0 && lambda <= 1.0))
      {
        return; // one block twice, or a start outside the bounds: the solver would abort
      }
      const Vec3 endPoint = end == 0 ? this->A0[p] : this->B0[p];
      const Vec3 foot = this->A0[host] + lambda * (this->B0[host] - this->A0[host]);
      parameters.push_back(lambda);
      double* t = &parameters.back();
      auto* cost = new ceres::AutoDiffCostFunction<SlideCost, 3, 3, 3, 3, 1>(
        new SlideCost{ endPoint - foot, w });
      problem.AddResidualBlock(cost, nullptr, block(p, end), block(host, 0), block(host, 1), t);
      problem.SetParameterLowerBound(t, 0, 0.0);
      problem.SetParameterUpperBound(t, 0, 1.0);
      constraints.push_back({ e, 0, p, host, end, t, endPoint - foot });
      slideHost[p][static_cast<std::size_t>(end)] = static_cast<int>(host);
    };
    auto addPin = [&](std::size_t e, std::size_t p, int end)
    {
      const Vec3 endPoint = end == 0 ? this->A0[p] : this->B0[p];
      auto* cost = new ceres::AutoDiffCostFunction<PointCost, 3, 3>(new PointCost{ endPoint, w });
      problem.AddResidualBlock(cost, nullptr, block(p, end));
      constraints.push_back({ e, 2, p, p, end, nullptr, Vec3::Zero() });
    };
    // An end on a board stays in the plane of the board's face (it may slide
    // over the board); the contact holds while it stays over the board.
    auto addPlane = [&](std::size_t e, std::size_t p, int end, std::size_t board)
    {
      const Vec3 endPoint = end == 0 ? this->A0[p] : this->B0[p];
      const Vec3 normal = this->M.parts[board].box.axes.col(2);
      auto* cost =
        new ceres::AutoDiffCostFunction<PlaneCost, 1, 3>(new PlaneCost{ endPoint, normal, w });
      problem.AddResidualBlock(cost, nullptr, block(p, end));
      const Vec3 c = this->normalise(this->M.contacts[e].point);
      constraints.push_back({ e, 3, p, board, end, nullptr, endPoint - c });
    };
    auto addThrough = [&](std::size_t e, std::size_t p, double lambda)
    {
      if (!(lambda >= 0.0 && lambda <= 1.0))
      {
        return;
      }
      parameters.push_back(lambda);
      double* t = &parameters.back();
      // The foot of the point on the segment stays where it is (the point keeps
      // its offset from the axis).
      const Vec3 foot = this->A0[p] + lambda * (this->B0[p] - this->A0[p]);
      auto* cost =
        new ceres::AutoDiffCostFunction<ThroughCost, 3, 3, 3, 1>(new ThroughCost{ foot, w });
      problem.AddResidualBlock(cost, nullptr, block(p, 0), block(p, 1), t);
      problem.SetParameterLowerBound(t, 0, 0.0);
      problem.SetParameterUpperBound(t, 0, 1.0);
      constraints.push_back({ e, 1, p, p, -1, t, foot });
    };

    for (std::size_t e = 0; e < this->M.contacts.size(); ++e)
    {
      const Contact& contact = this->M.contacts[e];
      const ContactInfo& info = this->Info[e];
      const auto p0 = static_cast<std::size_t>(contact.parts[0]);
      const auto p1 = static_cast<std::size_t>(contact.parts[1]);
      // (A part in contact with itself would give a residual one block twice,
      // which the solver refuses by aborting.)
      if ((!solution.moving[p0] && !solution.moving[p1]) || p0 == p1)
      {
        continue;
      }
      const AngleRelaxation r = relaxation[e].first;
      if (r == AngleRelaxation::Release)
      {
        continue;
      }
      if (r == AngleRelaxation::Slide || r == AngleRelaxation::Rotate)
      {
        // (A part that turns keeps the contact as a kept one, below.)
        const auto m = static_cast<std::size_t>(relaxation[e].second);
        const int s = m == p0 ? 0 : 1;
        const auto host = s == 0 ? p1 : p0;
        const int end = info.end[static_cast<std::size_t>(s)];
        if (r == AngleRelaxation::Slide && info.segment[static_cast<std::size_t>(1 - s)])
        {
          addSlide(e, m, end, host, info.lambda[static_cast<std::size_t>(1 - s)]);
        }
        else
        {
          addPin(e, m, end);
          // The part it turns about keeps the contact point too.
          if (solution.moving[host] && info.segment[static_cast<std::size_t>(1 - s)])
          {
            addThrough(e, host, info.lambda[static_cast<std::size_t>(1 - s)]);
          }
        }
      }
      else if (info.segment[0] && info.segment[1])
      {
        // A kept contact between two segments: an end of a moving part slides
        // on the other part; a moving part that hosts a fixed one keeps it.
        bool constrained = false;
        for (int s = 0; s < 2; ++s)
        {
          const auto p = s == 0 ? p0 : p1;
          const auto other = s == 0 ? p1 : p0;
          if (solution.moving[p] && info.end[static_cast<std::size_t>(s)] >= 0)
          {
            addSlide(e,
              p,
              info.end[static_cast<std::size_t>(s)],
              other,
              info.lambda[static_cast<std::size_t>(1 - s)]);
            constrained = true;
          }
        }
        if (!constrained)
        {
          for (int s = 0; s < 2; ++s)
          {
            const auto p = s == 0 ? p0 : p1;
            const auto other = s == 0 ? p1 : p0;
            if (solution.moving[p] && !solution.moving[other])
            {
              addThrough(e, p, info.lambda[static_cast<std::size_t>(s)]);
            }
          }
        }
      }
      else if (info.segment[0] != info.segment[1])
      {
        // An end of a moving part on a board slides over the board; on any
        // other part it stays where it is.
        const int s = info.segment[0] ? 0 : 1;
        const auto p = s == 0 ? p0 : p1;
        const auto other = s == 0 ? p1 : p0;
        const int end = info.end[static_cast<std::size_t>(s)];
        if (solution.moving[p] && end >= 0)
        {
          if (this->M.parts[other].shapeClass == ShapeClass::Planar)
          {
            addPlane(e, p, end, other);
          }
          else
          {
            addPin(e, p, end);
          }
        }
      }
      // The angle term, for every kept contact between two segments but a
      // lap, which holds at any angle.
      if (info.segment[0] && info.segment[1] && !std::isnan(contact.angle) && !info.lap)
      {
        auto* cost = new ceres::AutoDiffCostFunction<AngleCost, 1, 3, 3, 3, 3>(
          new AngleCost{ info.range[0] * M_PI / 180.0, info.range[1] * M_PI / 180.0 });
        problem.AddResidualBlock(
          cost, nullptr, block(p0, 0), block(p0, 1), block(p1, 0), block(p1, 1));
      }
    }
    for (std::size_t p = 0; p < n; ++p)
    {
      if (!solution.moving[p])
      {
        continue;
      }
      for (int which = 0; which < 2; ++which)
      {
        const Vec3& at = which == 0 ? this->A0[p] : this->B0[p];
        // A turning part on the ground pivots about its foot, so that the
        // piece keeps its footprint.
        const bool foot = turning[p] && this->GroundEnd[p][static_cast<std::size_t>(which)];
        auto* anchor = new ceres::AutoDiffCostFunction<PointCost, 3, 3>(new PointCost{ at,
          foot ? this->Options.footAnchorWeight
               : (followers[p] || turning[p] ? this->Options.followerAnchorWeight
                                             : this->Options.anchorWeight) });
        problem.AddResidualBlock(anchor, nullptr, block(p, which));
        // An end on the ground slides over it.
        if (this->GroundEnd[p][static_cast<std::size_t>(which)])
        {
          auto* ground =
            new ceres::AutoDiffCostFunction<PlaneCost, 1, 3>(new PlaneCost{ at, this->Up, w });
          problem.AddResidualBlock(ground, nullptr, block(p, which));
        }
      }
      if (followers[p])
      {
        auto* cost = new ceres::AutoDiffCostFunction<DirectionCost, 3, 3, 3>(
          new DirectionCost{ (this->B0[p] - this->A0[p]).normalized(), w });
        problem.AddResidualBlock(cost, nullptr, block(p, 0), block(p, 1));
      }
      if (solution.rotating[p])
      {
        auto* cost = new ceres::AutoDiffCostFunction<LengthCost, 1, 3, 3>(
          new LengthCost{ (this->B0[p] - this->A0[p]).squaredNorm(), this->Options.lengthWeight });
        problem.AddResidualBlock(cost, nullptr, block(p, 0), block(p, 1));
      }
    }
    // Repulsion between parts that slide on the same two parts.
    for (std::size_t m = 0; m < n; ++m)
    {
      for (std::size_t q = m + 1; q < n; ++q)
      {
        if (!solution.moving[m] || !solution.moving[q] || slideHost[m][0] < 0 ||
          slideHost[m][1] < 0)
        {
          continue;
        }
        std::array<int, 2> hm = slideHost[m], hq = slideHost[q];
        bool swapped = false;
        if (!(hm == hq))
        {
          std::swap(hq[0], hq[1]);
          swapped = true;
          if (!(hm == hq))
          {
            continue;
          }
        }
        auto* cost = new ceres::AutoDiffCostFunction<RepulsionCost, 1, 3, 3, 3, 3>(
          new RepulsionCost{ this->Options.repulsionSigma, this->Options.repulsionWeight });
        problem.AddResidualBlock(cost,
          nullptr,
          block(m, 0),
          block(m, 1),
          block(q, swapped ? 1 : 0),
          block(q, swapped ? 0 : 1));
      }
    }

    ceres::Solver::Options solverOptions;
    solverOptions.linear_solver_type = ceres::DENSE_QR;
    solverOptions.max_num_iterations = this->Options.maxSolverIterations;
    solverOptions.logging_type = ceres::SILENT;
    solverOptions.minimizer_progress_to_stdout = false;
    solverOptions.num_threads = 1;
    solverOptions.function_tolerance = 1e-12;
    solverOptions.parameter_tolerance = 1e-12;
    ceres::Solver::Summary summary;
    ceres::Solve(solverOptions, &problem, &summary);

    for (std::size_t p = 0; p < n; ++p)
    {
      if (solution.moving[p])
      {
        solution.a[p] = Vec3(ends[2 * p][0], ends[2 * p][1], ends[2 * p][2]);
        solution.b[p] = Vec3(ends[2 * p + 1][0], ends[2 * p + 1][1], ends[2 * p + 1][2]);
        if (!((solution.b[p] - solution.a[p]).norm() > 1e-6))
        {
          solution.hanging = true; // collapsed: reject
          return solution;
        }
        // A turning part takes the length its contacts give it, within
        // bounds: a leg stood upright shortens by a few percent; much more
        // would change the design, not its angles. (The paper's slides are
        // not bounded; followers stretch as far as the parts they rest on
        // take them.)
        const double stretch =
          (solution.b[p] - solution.a[p]).norm() / (this->B0[p] - this->A0[p]).norm();
        if (turning[p] && std::abs(stretch - 1.0) > this->Options.maxTurnStretch)
        {
          solution.stretched = true;
        }
      }
    }
    // A part that did not move is not moving.
    for (std::size_t p = 0; p < n; ++p)
    {
      if (solution.moving[p] && (solution.a[p] - this->A0[p]).norm() < 1e-7 &&
        (solution.b[p] - this->B0[p]).norm() < 1e-7)
      {
        solution.moving[p] = false;
        solution.rotating[p] = false;
        solution.a[p] = this->A0[p];
        solution.b[p] = this->B0[p];
      }
    }
    // Contacts whose constraints all hold are kept.
    const double tolerance = 0.25 * this->ContactDistance;
    std::vector<bool> failed(this->M.contacts.size(), false);
    for (const Constraint& c : constraints)
    {
      const Vec3 end = c.end == 0 ? solution.a[c.part] : solution.b[c.part];
      Vec3 gap;
      if (c.kind == 0)
      {
        gap =
          end - (solution.a[c.host] + *c.t * (solution.b[c.host] - solution.a[c.host])) - c.offset;
      }
      else if (c.kind == 1)
      {
        gap = solution.a[c.part] + *c.t * (solution.b[c.part] - solution.a[c.part]) - c.offset;
      }
      else if (c.kind == 2)
      {
        gap = end - (c.end == 0 ? this->A0[c.part] : this->B0[c.part]);
      }
      else
      {
        // In the board's plane, and over the board.
        const OrientedBox& box = this->M.parts[c.host].box;
        const Vec3 foot = end - c.offset;
        const Vec3 local = box.axes.transpose() * (foot - this->normalise(box.center));
        gap = Vec3(0.0,
          0.0,
          local[2] -
            (this->normalise(this->M.contacts[c.contact].point) - this->normalise(box.center))
              .dot(box.axes.col(2)));
        const double margin = this->ContactDistance;
        for (int k = 0; k < 2; ++k)
        {
          if (std::abs(local[k]) > 0.5 * box.extent[k] / this->Scale + margin)
          {
            gap[k] = 1.0; // off the board
          }
        }
      }
      if (gap.norm() > tolerance)
      {
        failed[c.contact] = true;
      }
      else
      {
        solution.keptByFit[c.contact] = true;
      }
    }
    for (std::size_t e = 0; e < failed.size(); ++e)
    {
      solution.keptByFit[e] = solution.keptByFit[e] && !failed[e];
    }
    this->evaluate(solution);
    return solution;
  }

  // equ:angle_formulation on the solution's segments, and the hanging test.
  void evaluate(Solution& solution) const
  {
    const std::size_t n = this->M.parts.size();
    std::vector<SegmentMotion> motion(n);
    for (std::size_t p = 0; p < n; ++p)
    {
      if (solution.moving[p])
      {
        motion[p] = SegmentMotion(this->A0[p], this->B0[p], solution.a[p], solution.b[p]);
        solution.movement +=
          (solution.a[p] - this->A0[p]).norm() + (solution.b[p] - this->B0[p]).norm();
      }
    }
    // A part off the ground that is not a moving segment and touches only
    // moving parts (a shelf on stretchers that follow turning legs) is
    // carried with them where it would lose them: translated by the mean
    // motion of its contacts that no constraint held.
    solution.carry.assign(n, Vec3::Zero());
    {
      std::vector<Vec3> sum(n, Vec3::Zero());
      std::vector<int> loose(n, 0);
      std::vector<bool> onlyMoving(n, true);
      for (std::size_t e = 0; e < this->M.contacts.size(); ++e)
      {
        const Contact& contact = this->M.contacts[e];
        for (std::size_t s = 0; s < 2; ++s)
        {
          const auto q = static_cast<std::size_t>(contact.parts[s]);
          const auto p = static_cast<std::size_t>(contact.parts[1 - s]);
          if (!solution.moving[p])
          {
            onlyMoving[q] = false;
            continue;
          }
          const Vec3 c = this->normalise(contact.point);
          const Vec3 d = motion[p].apply(c) - c;
          if (!solution.keptByFit[e] && d.norm() > this->ContactDistance)
          {
            sum[q] += d;
            ++loose[q];
          }
        }
      }
      for (std::size_t q = 0; q < n; ++q)
      {
        if (!solution.moving[q] && onlyMoving[q] && loose[q] > 0 &&
          this->Lowest[q] - this->Ground > this->ContactDistance)
        {
          solution.carry[q] = sum[q] / loose[q];
          solution.movement += 2.0 * solution.carry[q].norm();
        }
      }
    }
    auto moved = [&](std::size_t p, const Vec3& x)
    { return solution.moving[p] ? motion[p].apply(x) : Vec3(x + solution.carry[p]); };

    std::vector<std::vector<Vec3>> pointsBefore(n), pointsAfter(n);
    double objective = 0.0;
    for (std::size_t e = 0; e < this->M.contacts.size(); ++e)
    {
      const Contact& contact = this->M.contacts[e];
      const ContactInfo& info = this->Info[e];
      const auto p0 = static_cast<std::size_t>(contact.parts[0]);
      const auto p1 = static_cast<std::size_t>(contact.parts[1]);
      const Vec3 c = this->normalise(contact.point);
      pointsBefore[p0].push_back(c);
      pointsBefore[p1].push_back(c);
      bool persists = true;
      Vec3 c0 = c, c1 = c;
      if (solution.moving[p0] || solution.moving[p1])
      {
        c0 = moved(p0, c);
        c1 = moved(p1, c);
        const double reach = this->ContactDistance + contact.distance / this->Scale;
        persists = solution.keptByFit[e] || (c0 - c1).norm() <= reach;
        // A segment that moves over a board or block it lay on still lies on
        // it while the point stays within the part's box.
        for (std::size_t s = 0; s < 2 && !persists; ++s)
        {
          const auto p = s == 0 ? p0 : p1;
          const auto q = s == 0 ? p1 : p0;
          if (!solution.moving[p] || this->IsSegment[q])
          {
            continue;
          }
          const OrientedBox& box = this->M.parts[q].box;
          const Vec3 local = box.axes.transpose() *
            ((s == 0 ? c0 : c1) - solution.carry[q] - this->normalise(box.center));
          bool inside = true;
          for (int k = 0; k < 3; ++k)
          {
            inside = inside && std::abs(local[k]) <= 0.5 * box.extent[k] / this->Scale + reach;
          }
          persists = inside;
          if (inside)
          {
            (s == 0 ? c1 : c0) = s == 0 ? c0 : c1; // where it lies now
          }
        }
      }
      if (!persists)
      {
        ++solution.broken;
        continue;
      }
      pointsAfter[p0].push_back(c0);
      pointsAfter[p1].push_back(c1);
      double angle = contact.angle;
      if (std::isnan(angle))
      {
        continue;
      }
      if ((solution.moving[p0] || solution.moving[p1]) && info.segment[0] && info.segment[1])
      {
        angle = lineAngle(solution.b[p0] - solution.a[p0], solution.b[p1] - solution.a[p1]) *
          180.0 / M_PI;
      }
      const double target =
        targetAngle(this->Database, info.material, angle, this->Options.feasibilityThreshold);
      objective += std::pow((angle - target) * M_PI / 180.0, 2);
    }
    for (std::size_t p = 0; p < n; ++p)
    {
      if (solution.rotating[p])
      {
        const double l0 = (this->B0[p] - this->A0[p]).squaredNorm();
        const double l1 = (solution.b[p] - solution.a[p]).squaredNorm();
        objective += this->Options.lengthWeight * (l1 - l0) * (l1 - l0);
      }
    }
    solution.objective = objective;

    // No hanging part: every part keeps at least two distinct contact points
    // (the ground counts as one), or as many as it had.
    const double groundTolerance = this->ContactDistance;
    for (std::size_t p = 0; p < n; ++p)
    {
      const Part& part = this->M.parts[p];
      if (this->Lowest[p] - this->Ground <= groundTolerance)
      {
        pointsBefore[p].push_back(this->lowestPoint(part, SegmentMotion(), false));
      }
      if (solution.moving[p])
      {
        const Vec3 low = this->lowestPoint(part, motion[p], true);
        if (low.dot(this->Up) - this->Ground <= groundTolerance)
        {
          pointsAfter[p].push_back(low);
        }
        else if (this->Lowest[p] - this->Ground <= groundTolerance)
        {
          ++solution.broken; // it left the ground
        }
      }
      else if (this->Lowest[p] - this->Ground <= groundTolerance)
      {
        pointsAfter[p].push_back(this->lowestPoint(part, SegmentMotion(), false));
      }
      const double spacing =
        std::max(this->ContactDistance, 0.1 * part.box.extent[0] / this->Scale);
      const int before = distinctPoints(pointsBefore[p], spacing);
      const int after = distinctPoints(pointsAfter[p], spacing);
      if (after < std::min(2, before))
      {
        solution.hanging = true;
      }
    }
  }

  Vec3 lowestPoint(const Part& part, const SegmentMotion& motion, bool move) const
  {
    Vec3 best = Vec3::Zero();
    double lowest = std::numeric_limits<double>::infinity();
    for (Eigen::Index v = 0; v < part.vertices.rows(); ++v)
    {
      Vec3 x = this->normalise(part.vertices.row(v).transpose());
      if (move)
      {
        x = motion.apply(x);
      }
      const double h = x.dot(this->Up);
      if (h < lowest)
      {
        lowest = h;
        best = x;
      }
    }
    return best;
  }

  static int distinctPoints(const std::vector<Vec3>& points, double spacing)
  {
    std::vector<Vec3> kept;
    for (const Vec3& x : points)
    {
      if (std::none_of(
            kept.begin(), kept.end(), [&](const Vec3& y) { return (x - y).norm() <= spacing; }))
      {
        kept.push_back(x);
      }
    }
    return static_cast<int>(kept.size());
  }

  // Moves the parts of `model` by a solution.
  void apply(const Solution& solution, Model& model) const
  {
    for (std::size_t p = 0; p < model.parts.size(); ++p)
    {
      if (!solution.moving[p])
      {
        if (p < solution.carry.size() && solution.carry[p].squaredNorm() > 0.0)
        {
          const Vec3 shift = this->Scale * solution.carry[p];
          model.parts[p].vertices.rowwise() += shift.transpose();
        }
        continue;
      }
      const SegmentMotion motion(this->A0[p], this->B0[p], solution.a[p], solution.b[p]);
      Part& part = model.parts[p];
      double lowest = std::numeric_limits<double>::infinity();
      for (Eigen::Index v = 0; v < part.vertices.rows(); ++v)
      {
        const Vec3 x = motion.apply(this->normalise(part.vertices.row(v).transpose()));
        lowest = std::min(lowest, x.dot(this->Up));
        part.vertices.row(v) = this->denormalise(x).transpose();
      }
      // A part that stood on the ground stands on it again: a foot turned
      // about its axis's end dips a corner below the ground or lifts one.
      if (this->Lowest[p] - this->Ground <= this->ContactDistance)
      {
        const Vec3 shift = this->Scale * (this->Lowest[p] - lowest) * this->Up;
        part.vertices.rowwise() += shift.transpose();
      }
    }
  }

private:
  const Model& M;
  const TrainedDatabase& Database;
  const AngleOptimizationOptions& Options;
  Vec3 Up;
  double Scale = 1.0;
  Vec3 Origin = Vec3::Zero();
  double ContactDistance = 0.01;
  double Ground = 0.0;
  std::vector<bool> IsSegment, Movable, CanFollow;
  std::vector<std::array<bool, 2>> GroundEnd; // per segment end: it stands on the ground
  std::vector<Vec3> A0, B0;
  std::vector<double> Lowest;
  std::vector<int> RepetitionClass;
  std::vector<ContactInfo> Info;
  std::vector<std::vector<Choice>> Choices;
  std::vector<int> Representative;
};

// What is wrong with the parts of `after` (the model `before`, its parts
// moved and analysed again), or empty: a part that touched another part or
// stood on the ground and now does neither, or a part carried further than
// half the model's size.
std::string detachedPart(const Model& before,
  const Model& after,
  const Eigen::Vector3d& up,
  const AngleOptimizationOptions& options)
{
  const double tolerance = options.analysis.contactDistanceFraction * before.scale;
  auto held = [&](const Model& m)
  {
    std::vector<bool> touching(m.parts.size(), false);
    double ground = std::numeric_limits<double>::infinity();
    std::vector<double> lowest(m.parts.size(), std::numeric_limits<double>::infinity());
    for (std::size_t p = 0; p < m.parts.size(); ++p)
    {
      if (m.parts[p].vertices.rows() > 0)
      {
        lowest[p] = (m.parts[p].vertices * up).minCoeff();
      }
      ground = std::min(ground, lowest[p]);
    }
    for (const Contact& contact : m.contacts)
    {
      for (int p : contact.parts)
      {
        touching[static_cast<std::size_t>(p)] = true;
      }
    }
    for (std::size_t p = 0; p < m.parts.size(); ++p)
    {
      touching[p] = touching[p] || lowest[p] - ground <= tolerance;
    }
    return touching;
  };
  const std::vector<bool> was = held(before), is = held(after);
  for (std::size_t p = 0; p < before.parts.size() && p < after.parts.size(); ++p)
  {
    const Part& part = after.parts[p];
    if (was[p] && !is[p])
    {
      return "left '" + part.name + "' touching nothing";
    }
    if (part.vertices.rows() == before.parts[p].vertices.rows() && part.vertices.rows() > 0 &&
      (part.vertices - before.parts[p].vertices).rowwise().norm().maxCoeff() > 0.5 * before.scale)
    {
      return "carried '" + part.name + "' further than half the model's size";
    }
  }
  return std::string();
}

std::array<int, 2> pairKey(const Contact& contact)
{
  return { { std::min(contact.parts[0], contact.parts[1]),
    std::max(contact.parts[0], contact.parts[1]) } };
}

// Where a contact point lies along a linear part: within `endFraction` of
// its length of one of its ends.
bool atAnEnd(const Part& part, const Eigen::Vector3d& point, double endFraction)
{
  const double half = 0.5 * part.box.extent[0];
  if (!(half > 0.0))
  {
    return false;
  }
  const double s = (point - part.box.center).dot(part.box.axes.col(0)) / half; // in [-1, 1]
  return std::abs(s) >= 1.0 - 2.0 * endFraction;
}

// The faces of several parts as one mesh.
TriangleMesh stacked(const Model& model, const std::vector<int>& parts)
{
  Eigen::Index nv = 0, nf = 0;
  for (int p : parts)
  {
    nv += model.parts[static_cast<std::size_t>(p)].vertices.rows();
    nf += model.parts[static_cast<std::size_t>(p)].faces.rows();
  }
  TriangleMesh mesh;
  mesh.vertices.resize(nv, 3);
  mesh.faces.resize(nf, 3);
  Eigen::Index v = 0, f = 0;
  for (int p : parts)
  {
    const Part& part = model.parts[static_cast<std::size_t>(p)];
    mesh.vertices.middleRows(v, part.vertices.rows()) = part.vertices;
    mesh.faces.middleRows(f, part.faces.rows()) = part.faces.array() + static_cast<int>(v);
    v += part.vertices.rows();
    f += part.faces.rows();
  }
  return mesh;
}

// A kink to be sawn through: its contact's point and parts.
struct Kink
{
  Eigen::Vector3d point;
  std::array<int, 2> parts;
};

// The board `parts` are sawn from, to their outline: the outline of their
// faces seen along the thinnest axis of their box, with the elbow of each
// kink filled (the convex hull of their corners within one and a half widths
// of the kink's contact point, so that the outer corner has no notch and the
// inner no step, as a joiner draws it), extruded through the depth of the
// deepest of them along that axis, about the box's middle (a member fitted a
// little twisted against the next does not make the board thicker; a bar
// kinked across its thickness is sawn from a board as thick as it is wide).
// False where they do not lie in one plane (the box deeper than
// `depthFactor` times the deepest of them), are not square to it (a side of
// each one's section within 15 degrees of facing its normal) or do not make
// one piece.
bool sawnBoard(const Model& model,
  const std::vector<int>& parts,
  const std::vector<Kink>& kinks,
  double depthFactor,
  TriangleMesh& board)
{
  TriangleMesh all = stacked(model, parts);
  if (all.faces.rows() == 0)
  {
    return false;
  }
  // Each part's depth through the board (a bar kinked across its
  // thickness is sawn from a board as thick as the bar is wide).
  // The board's plane: that of the parts' box, or that of each kink's two
  // axes (their cross product its normal; the box of the parts may lie
  // across it where they are about as deep as wide), whichever is thinner
  // against the parts' depth through it; its length along the longest
  // part's axis in that plane.
  std::vector<OrientedBox> frames{ fitOrientedBox(all.vertices) };
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  for (const Kink& kink : kinks)
  {
    Eigen::Vector3d n = model.parts[static_cast<std::size_t>(kink.parts[0])].box.axes.col(0).cross(
      model.parts[static_cast<std::size_t>(kink.parts[1])].box.axes.col(0));
    if (n.norm() > 1e-6)
    {
      n.normalize();
      normal += normal.dot(n) < 0.0 ? -n : n;
    }
  }
  if (normal.norm() > 0.0)
  {
    normal.normalize();
    int longest = parts.front();
    for (int p : parts)
    {
      if (model.parts[static_cast<std::size_t>(p)].box.extent[0] >
        model.parts[static_cast<std::size_t>(longest)].box.extent[0])
      {
        longest = p;
      }
    }
    Eigen::Vector3d along = model.parts[static_cast<std::size_t>(longest)].box.axes.col(0);
    along = (along - along.dot(normal) * normal).normalized();
    OrientedBox plane;
    plane.axes.col(0) = along;
    plane.axes.col(1) = normal.cross(along);
    plane.axes.col(2) = normal;
    const Eigen::MatrixX3d local = all.vertices * plane.axes;
    const Eigen::RowVector3d lo = local.colwise().minCoeff(), hi = local.colwise().maxCoeff();
    plane.extent = (hi - lo).transpose();
    plane.center = plane.axes * (0.5 * (lo + hi)).transpose();
    frames.push_back(plane);
  }
  // Each part's depth through the board (its section seen along the
  // board's normal: a bar kinked across its thickness is sawn from a board
  // as thick as the bar is wide; its length, tilted out of the plane, does
  // not count).
  auto depthThrough = [&](const OrientedBox& frame) {
    double depth = 0.0;
    for (int p : parts)
    {
      const OrientedBox& b = model.parts[static_cast<std::size_t>(p)].box;
      const Eigen::Vector3d n = frame.axes.col(2);
      depth = std::max(depth, b.extent[1] * std::abs(b.axes.col(1).dot(n)) + b.extent[2] * std::abs(b.axes.col(2).dot(n)));
    }
    return depth;
  };
  std::size_t chosen = 0;
  for (std::size_t k = 1; k < frames.size(); ++k)
  {
    if (frames[k].extent[2] * depthThrough(frames[chosen]) < frames[chosen].extent[2] * depthThrough(frames[k]))
    {
      chosen = k;
    }
  }
  const OrientedBox box = frames[chosen];
  const double deepest = depthThrough(box);
  double widest = 0.0;
  for (int p : parts)
  {
    widest = std::max(widest, model.parts[static_cast<std::size_t>(p)].box.extent[1]);
  }
  if (!(box.extent[2] > 0.0) || box.extent[2] > depthFactor * deepest)
  {
    return false;
  }
  // Each part square to the board: a side of its section faces the board's
  // normal (a bar turned about its axis would be sawn with its corners cut).
  // A round one (a turned leg: its section about as deep as wide, its
  // surface short of its box's) faces every way.
  for (int p : parts)
  {
    const Part& part = model.parts[static_cast<std::size_t>(p)];
    const OrientedBox& b = part.box;
    const bool round = b.extent[1] <= 1.1 * b.extent[2] && part.areaRatio < 0.9;
    if (!round && std::max(std::abs(b.axes.col(1).dot(box.axes.col(2))), std::abs(b.axes.col(2).dot(box.axes.col(2)))) <
      std::cos(15.0 * M_PI / 180.0))
    {
      return false;
    }
  }
  std::vector<Eigen::Vector3d> fill;
  std::vector<Eigen::Vector3i> fan;
  for (const Kink& elbow : kinks)
  {
    const Eigen::Vector3d& kink = elbow.point;
    const double r2 = std::pow(1.5 * widest, 2);
    // Points along the edges (a bar's silhouette lies on them), a quarter
    // of a width apart.
    std::vector<Eigen::Vector2d> near;
    for (Eigen::Index f = 0; f < all.faces.rows(); ++f)
    {
      for (int k = 0; k < 3; ++k)
      {
        const Eigen::Vector3d a = all.vertices.row(all.faces(f, k)).transpose();
        const Eigen::Vector3d b = all.vertices.row(all.faces(f, (k + 1) % 3)).transpose();
        const int steps = std::clamp(static_cast<int>(std::ceil((b - a).norm() / (0.25 * widest))), 1, 256);
        for (int t = 0; t < steps; ++t)
        {
          const Eigen::Vector3d x = a + (b - a) * (static_cast<double>(t) / steps);
          if ((x - kink).squaredNorm() <= r2)
          {
            near.push_back((box.axes.leftCols<2>().transpose() * (x - box.center)));
          }
        }
      }
    }
    const std::vector<Eigen::Vector2d> hull = convexHull2(near);
    const int first = static_cast<int>(all.vertices.rows() + static_cast<Eigen::Index>(fill.size()));
    for (std::size_t k = 0; hull.size() >= 3 && k < hull.size(); ++k)
    {
      fill.push_back(box.center + box.axes.leftCols<2>() * hull[k]);
      if (k >= 2)
      {
        fan.emplace_back(first, first + static_cast<int>(k) - 1, first + static_cast<int>(k));
      }
    }
  }
  if (!fill.empty())
  {
    const Eigen::Index nv = all.vertices.rows(), nf = all.faces.rows();
    all.vertices.conservativeResize(nv + static_cast<Eigen::Index>(fill.size()), 3);
    all.faces.conservativeResize(nf + static_cast<Eigen::Index>(fan.size()), 3);
    for (std::size_t k = 0; k < fill.size(); ++k)
    {
      all.vertices.row(nv + static_cast<Eigen::Index>(k)) = fill[k].transpose();
    }
    for (std::size_t k = 0; k < fan.size(); ++k)
    {
      all.faces.row(nf + static_cast<Eigen::Index>(k)) = fan[k].transpose();
    }
  }
  OutlineOptions outlining;
  outlining.grow = outlineTolerance(box.extent[0], outlining);
  const Outline outline = partOutline(all.vertices, all.faces, box, outlining);
  return !outline.loops.empty() &&
    extrudedOutline(outline, box, -0.5 * deepest, 0.5 * deepest, board);
}

// Beyond the paper: wooden linear parts that meet end to end (the contact
// within half of options.endFraction of an end of each: butted, not lapped
// along each other) at an infeasible kink of at most options.sawnKinkAngle,
// in one plane, become one part sawn from a board to their outline
// (sawnBoard; a round member's blank is sawn square, to be rounded by
// hand). `partMap` gets, per
// part given, the part it is in now. Returns the contacts sawn through; the
// model is analysed again where there are any.
int sawKinks(Model& model,
  const TrainedDatabase& database,
  const AngleOptimizationOptions& options,
  std::vector<int>& partMap,
  Warnings& warnings,
  Status& status)
{
  const std::size_t n = model.parts.size();
  partMap.resize(n);
  std::iota(partMap.begin(), partMap.end(), 0);
  status = Status::success();
  if (!(options.sawnKinkAngle > 0.0))
  {
    return 0;
  }
  // The kinks, gentlest first.
  std::vector<std::size_t> kinks;
  for (std::size_t e = 0; e < model.contacts.size(); ++e)
  {
    const Contact& contact = model.contacts[e];
    const Part& a = model.parts[static_cast<std::size_t>(contact.parts[0])];
    const Part& b = model.parts[static_cast<std::size_t>(contact.parts[1])];
    if (a.material == Material::Wood && b.material == Material::Wood && a.shapeClass == ShapeClass::Linear &&
      b.shapeClass == ShapeClass::Linear && !std::isnan(contact.angle) && contact.angle <= options.sawnKinkAngle &&
      database.feasibility(Material::Wood, contact.angle) < options.feasibilityThreshold &&
      atAnEnd(a, contact.point, 0.5 * options.endFraction) && atAnEnd(b, contact.point, 0.5 * options.endFraction))
    {
      kinks.push_back(e);
    }
  }
  std::sort(kinks.begin(), kinks.end(), [&](std::size_t x, std::size_t y) {
    return model.contacts[x].angle < model.contacts[y].angle;
  });
  DisjointSets groups(n);
  std::map<int, std::vector<int>> members; // of each merged group, by representative
  std::map<int, TriangleMesh> boards;
  std::map<int, std::vector<Kink>> elbows; // the kinks sawn through
  int sawn = 0;
  for (std::size_t e : kinks)
  {
    const int a = groups.find(model.contacts[e].parts[0]);
    const int b = groups.find(model.contacts[e].parts[1]);
    if (a == b)
    {
      ++sawn; // a contact of parts already sawn as one
      continue;
    }
    auto of = [&](int root) {
      const auto it = members.find(root);
      return it == members.end() ? std::vector<int>{ root } : it->second;
    };
    std::vector<int> together = of(a);
    const std::vector<int> other = of(b);
    together.insert(together.end(), other.begin(), other.end());
    std::sort(together.begin(), together.end());
    std::vector<Kink> points = elbows[a];
    points.insert(points.end(), elbows[b].begin(), elbows[b].end());
    points.push_back(Kink{ model.contacts[e].point, model.contacts[e].parts });
    TriangleMesh board;
    if (!sawnBoard(model, together, points, options.sawnDepthFactor, board))
    {
      continue;
    }
    members.erase(a);
    members.erase(b);
    boards.erase(a);
    boards.erase(b);
    elbows.erase(a);
    elbows.erase(b);
    groups.unite(a, b);
    const int root = groups.find(a);
    members[root] = together;
    boards[root] = std::move(board);
    elbows[root] = std::move(points);
    ++sawn;
  }
  if (members.empty())
  {
    return 0;
  }
  // The parts as they are now: each sawn group at its first part's place.
  std::vector<Part> parts;
  std::vector<int> placed(n, -1);
  for (std::size_t p = 0; p < n; ++p)
  {
    const int root = groups.find(static_cast<int>(p));
    const auto group = members.find(root);
    if (group == members.end())
    {
      placed[p] = static_cast<int>(parts.size());
      parts.push_back(model.parts[p]);
      continue;
    }
    const std::vector<int>& together = group->second;
    if (static_cast<int>(p) != together.front())
    {
      continue;
    }
    Part board;
    const Part& first = model.parts[p];
    board.material = Material::Wood;
    board.materialConfidence = first.materialConfidence;
    board.sourceModel = first.sourceModel;
    board.sourcePart = first.sourcePart;
    // Members of one part ("07.1", "07.2") that are all of it take its
    // name; others are named together ("07.1+12").
    std::string prefix;
    bool common = true;
    for (int q : together)
    {
      const std::string& name = model.parts[static_cast<std::size_t>(q)].name;
      const std::string head = name.substr(0, name.rfind('.'));
      common = common && name.rfind('.') != std::string::npos && (prefix.empty() || head == prefix);
      prefix = head;
      board.thickness = std::max(board.thickness, model.parts[static_cast<std::size_t>(q)].thickness);
    }
    for (std::size_t r = 0; r < n && common; ++r)
    {
      const std::string& name = model.parts[r].name;
      common = std::binary_search(together.begin(), together.end(), static_cast<int>(r)) ||
        name.rfind(prefix + ".", 0) != 0;
    }
    if (common)
    {
      board.name = prefix;
    }
    else
    {
      for (int q : together)
      {
        board.name += (board.name.empty() ? "" : "+") + model.parts[static_cast<std::size_t>(q)].name;
      }
    }
    const TriangleMesh& mesh = boards.at(root);
    board.vertices = mesh.vertices;
    board.faces = mesh.faces;
    std::string names;
    for (int q : together)
    {
      names += (names.empty() ? "'" : ", '") + model.parts[static_cast<std::size_t>(q)].name + "'";
    }
    warnings.push_back("wooden parts " + names + " meet at kinks wood is not joined at: they are sawn as one part, '" +
      board.name + "', from one board to their outline");
    for (int q : together)
    {
      placed[static_cast<std::size_t>(q)] = static_cast<int>(parts.size());
    }
    parts.push_back(std::move(board));
  }
  // Contacts (and the joint tags they carry) follow their parts; those
  // inside a sawn part are gone.
  std::vector<Contact> contacts;
  std::set<std::array<int, 2>> seen;
  for (Contact contact : model.contacts)
  {
    contact.parts = { { placed[static_cast<std::size_t>(contact.parts[0])],
      placed[static_cast<std::size_t>(contact.parts[1])] } };
    if (contact.parts[0] != contact.parts[1] && seen.insert(pairKey(contact)).second)
    {
      contacts.push_back(contact);
    }
  }
  model.parts = std::move(parts);
  model.contacts = std::move(contacts);
  partMap = placed;
  PartAnalysisOptions analysis = options.analysis;
  analysis.keepThickness = true;
  status = analyzeModel(model, analysis, warnings);
  return sawn;
}

// One run of the stage: optimizeAngles runs it once, or twice (retryMargin).
Status optimizeAnglesOnce(Model& model,
  const TrainedDatabase& database,
  const AngleOptimizationOptions& options,
  AngleOptimizationReport& report,
  Warnings& warnings,
  const ProgressCallback& progress)
{
  const auto start = std::chrono::steady_clock::now();
  report = AngleOptimizationReport();
  if (Status status = validateModel(model); !status)
  {
    return status;
  }
  if (!model.analysed)
  {
    return Status::error("angle optimization needs an analysed model (run part analysis first)");
  }
  if (database.angleHistograms[0].empty() && database.angleHistograms[1].empty())
  {
    return Status::error("the database has no contact-angle histograms (no wood-wood or "
                         "metal-metal contact with an angle)");
  }
  if (!(options.feasibilityThreshold >= 0.0 && options.feasibilityThreshold <= 1.0))
  {
    return Status::error("the feasibility threshold must lie in [0, 1]");
  }
  if (options.maxAssignments < 1)
  {
    return Status::error("at least one assignment must be allowed");
  }
  const bool unknownMaterial = std::any_of(model.parts.begin(),
    model.parts.end(),
    [](const Part& part) { return part.material == Material::Unknown; });
  if (unknownMaterial)
  {
    warnings.push_back("some parts have no material: their contacts are not judged (run "
                       "material suggestion or reform first)");
  }

  // Up direction: the caller's, the model's, or detected.
  Vec3 up = options.up;
  if (!(up.norm() > 0.0) || !up.allFinite())
  {
    up = model.up;
  }
  if (!(up.norm() > 0.0) || !up.allFinite())
  {
    up = detectUpDirection(model);
    report.upDetected = true;
  }
  up.normalize();
  report.up = up;

  const ProgressRange range(progress);
  auto infeasibleIn = [&](const Model& m)
  {
    int count = 0;
    for (const Contact& contact : m.contacts)
    {
      count += database.feasibility(contactMaterial(m, contact, options.judgeLaps), contact.angle) <
          options.feasibilityThreshold
        ? 1
        : 0;
    }
    return count;
  };
  report.infeasibleBefore = infeasibleIn(model);
  // Gentle wooden kinks sawn through first (sawnKinkAngle).
  const Model given = model;
  {
    Status status = Status::success();
    report.sawnContacts = sawKinks(model, database, options, report.partMap, warnings, status);
    if (!status)
    {
      model = given;
      return status;
    }
  }
  const int infeasibleSawn = infeasibleIn(model);
  if (!range.report(0.05))
  {
    model = given;
    return Status::aborted();
  }
  const Problem problem(model, database, options, up);
  const auto& info = problem.info();
  for (std::size_t e = 0; e < info.size(); ++e)
  {
    if (info[e].infeasible)
    {
      report.infeasibleContacts.push_back(static_cast<int>(e));
    }
  }
  const auto& choices = problem.choices();
  report.contactClasses = static_cast<int>(choices.size());

  // Enumerate the assignments (mixed radix) of each independent group up to
  // the bound, the other groups kept still.
  const std::vector<std::vector<int>> groups = problem.independentGroups();
  report.independentGroups = static_cast<int>(groups.size());
  std::vector<int> counts;
  std::vector<bool> exhaustive;
  double planned = 0.0;
  for (const auto& group : groups)
  {
    double total = 1.0;
    for (int g : group)
    {
      total *= static_cast<double>(choices[static_cast<std::size_t>(g)].size());
    }
    report.assignmentsTotal += total;
    const int count =
      static_cast<int>(std::min<double>(total, static_cast<double>(options.maxAssignments)));
    counts.push_back(count);
    exhaustive.push_back(total <= count);
    planned += count;
    if (total > count)
    {
      report.truncated = true;
      warnings.push_back("the angle optimization searched at most " + std::to_string(count) +
        " of " + std::to_string(static_cast<long long>(total)) +
        " slide/rotate/release assignments of a group of contacts, by local search (raise the "
        "bound to search them all)");
    }
  }

  auto scoreOf = [&](const Problem::Solution& solution)
  {
    // Between solutions of (nearly) equal angles, the one that breaks fewer
    // contacts and moves less wins.
    return solution.objective + options.brokenContactWeight * solution.broken +
      options.movementWeight * solution.movement;
  };
  const std::vector<int> identity = problem.identity();
  Problem::Solution still = problem.solve(identity);
  const double stillScore = scoreOf(still);
  struct GroupBest
  {
    std::vector<int> assignment;
    Problem::Solution solution;
    double gain = 0.0;
  };
  std::vector<GroupBest> groupBest;
  int solved = 0;
  bool aborted = false;
  for (std::size_t c = 0; c < groups.size() && !aborted; ++c)
  {
    GroupBest best;
    best.assignment = identity;
    double bestScore = stillScore;
    // Solves one assignment; true where it stands and beats the best so far.
    auto evaluate = [&](const std::vector<int>& assignment)
    {
      if (!range.report(0.8 * solved / std::max(1.0, planned)))
      {
        aborted = true;
        return false;
      }
      Problem::Solution solution = problem.solve(assignment);
      ++solved;
      ++report.assignmentsSolved;
      if (solution.stretched)
      {
        ++report.rejectedStretched;
        return false;
      }
      if (solution.hanging)
      {
        ++report.rejectedHanging;
        return false;
      }
      const double score = scoreOf(solution);
      if (score < bestScore - 1e-12)
      {
        bestScore = score;
        best.assignment = assignment;
        best.solution = std::move(solution);
        return true;
      }
      return false;
    };
    if (!exhaustive[c])
    {
      // Too many assignments to solve them all: a local search instead (the
      // paper enumerates, which grows as a product over the classes). From
      // the model as it is, each sweep tries every other choice of one class
      // at a time, the rest as the best so far, and keeps the best of the
      // sweep; sweeps go on while they gain and the bound allows.
      int budget = counts[c];
      bool gained = true;
      while (gained && budget > 0 && !aborted)
      {
        gained = false;
        const std::vector<int> centre = best.assignment;
        for (int g : groups[c])
        {
          const auto x = static_cast<std::size_t>(g);
          for (int choice = 0; choice < static_cast<int>(choices[x].size()) && budget > 0 && !aborted;
               ++choice)
          {
            if (choice == centre[x])
            {
              continue;
            }
            std::vector<int> trial = centre;
            trial[x] = choice;
            --budget;
            gained = evaluate(trial) || gained;
          }
        }
      }
      if (aborted)
      {
        return Status::aborted();
      }
      best.gain = stillScore - bestScore;
      if (best.gain > 0.0)
      {
        groupBest.push_back(std::move(best));
      }
      continue;
    }
    std::vector<int> assignment = identity;
    for (int k = 0; k < counts[c] && !aborted; ++k)
    {
      int rest = k;
      for (int g : groups[c])
      {
        const int base = static_cast<int>(choices[static_cast<std::size_t>(g)].size());
        assignment[static_cast<std::size_t>(g)] = rest % base;
        rest /= base;
      }
      evaluate(assignment);
    }
    if (aborted)
    {
      return Status::aborted();
    }
    best.gain = stillScore - bestScore;
    if (best.gain > 0.0)
    {
      groupBest.push_back(std::move(best));
    }
  }

  // The groups' best assignments together; should parts they share as
  // neighbours then hang, groups are added one at a time, largest gain first,
  // each kept only where the whole still stands.
  std::vector<int> best = identity;
  Problem::Solution bestSolution = std::move(still);
  double bestScore = stillScore;
  bool chosen = false;
  if (groupBest.size() == 1)
  {
    best = groupBest[0].assignment;
    bestSolution = std::move(groupBest[0].solution);
    bestScore = stillScore - groupBest[0].gain;
    chosen = true;
  }
  else if (!groupBest.empty())
  {
    // `base` with the classes a group's best assignment moves.
    auto overlay = [&](std::vector<int> base, const GroupBest& g)
    {
      for (std::size_t x = 0; x < base.size(); ++x)
      {
        if (g.assignment[x] != identity[x])
        {
          base[x] = g.assignment[x];
        }
      }
      return base;
    };
    auto consider = [&](const std::vector<int>& trial)
    {
      Problem::Solution solution = problem.solve(trial);
      ++report.assignmentsSolved;
      if (!solution.hanging && !solution.stretched && scoreOf(solution) < bestScore)
      {
        best = trial;
        bestScore = scoreOf(solution);
        bestSolution = std::move(solution);
        chosen = true;
        return true;
      }
      return false;
    };
    std::vector<int> all = identity;
    for (const auto& g : groupBest)
    {
      all = overlay(all, g);
    }
    if (!consider(all))
    {
      std::sort(groupBest.begin(),
        groupBest.end(),
        [](const GroupBest& a, const GroupBest& b) { return a.gain > b.gain; });
      for (const auto& g : groupBest)
      {
        consider(overlay(best, g));
      }
    }
  }

  // The objective of the model as it is.
  {
    double before = 0.0;
    for (std::size_t e = 0; e < model.contacts.size(); ++e)
    {
      const Contact& contact = model.contacts[e];
      if (!std::isnan(contact.angle))
      {
        const double target = targetAngle(
          database, contactMaterial(model, contact, options.judgeLaps), contact.angle,
          options.feasibilityThreshold);
        before += std::pow((contact.angle - target) * M_PI / 180.0, 2);
      }
    }
    report.objectiveBefore = before;
    if (!chosen || !(bestScore < before - 1e-12))
    {
      chosen = false;
    }
  }

  const Model before = model;
  std::vector<bool> moving(model.parts.size(), false);
  if (chosen)
  {
    moving = bestSolution.moving;
    for (std::size_t p = 0; p < moving.size() && p < bestSolution.carry.size(); ++p)
    {
      moving[p] = moving[p] || bestSolution.carry[p].squaredNorm() > 0.0;
    }
    report.objective = bestSolution.objective;
    for (std::size_t e = 0; e < report.infeasibleContacts.size(); ++e)
    {
      const auto r =
        problem.relaxationOf(static_cast<std::size_t>(report.infeasibleContacts[e]), best);
      report.relaxations.push_back(r.first);
      report.movers.push_back(r.second);
    }
  }
  else
  {
    report.objective = report.objectiveBefore;
    for (std::size_t e = 0; e < report.infeasibleContacts.size(); ++e)
    {
      report.relaxations.push_back(AngleRelaxation::Keep);
      report.movers.push_back(-1);
    }
  }
  for (std::size_t p = 0; p < moving.size(); ++p)
  {
    if (moving[p])
    {
      report.movedParts.push_back(static_cast<int>(p));
    }
  }

  if (!report.movedParts.empty())
  {
    problem.apply(bestSolution, model);
    PartAnalysisOptions analysis = options.analysis;
    analysis.keepThickness = true;
    Warnings analysisWarnings;
    if (Status status = analyzeModel(
          model, analysis, analysisWarnings, [&](double f) { return range.report(0.8 + 0.2 * f); });
        !status)
    {
      model = before;
      return status;
    }
    // A result that leaves a part touching nothing, neither another part
    // nor the ground, where it touched something, or that carries a part
    // further than half the model's size, is no answer (the solve's
    // penalties gave way): the model stays as it was, with a warning.
    const std::string detached = detachedPart(before, model, up, options);
    if (!detached.empty())
    {
      warnings.push_back("angle optimization: its answer was undone, as it " + detached);
      report.revertedDetached = true;
    }
    // With feasibleGainOnly, a result that leaves no fewer contacts
    // infeasible, found anew, than there were (after sawing) is not kept:
    // the model stays as it was.
    if (!detached.empty() || (options.feasibleGainOnly && infeasibleIn(model) >= infeasibleSawn))
    {
      model = before;
      report.movedParts.clear();
      std::fill(report.relaxations.begin(), report.relaxations.end(), AngleRelaxation::Keep);
      std::fill(report.movers.begin(), report.movers.end(), -1);
      report.objective = report.objectiveBefore;
      report.revertedNoGain = detached.empty();
    }
  }

  // Kinks the solve has made gentle enough are sawn through too.
  {
    std::vector<int> second;
    Status status = Status::success();
    const int more = sawKinks(model, database, options, second, warnings, status);
    if (!status)
    {
      model = given;
      return status;
    }
    if (more > 0)
    {
      report.sawnContacts += more;
      for (int& p : report.partMap)
      {
        p = second[static_cast<std::size_t>(p)];
      }
      std::set<int> moved;
      for (int p : report.movedParts)
      {
        moved.insert(second[static_cast<std::size_t>(p)]);
      }
      report.movedParts.assign(moved.begin(), moved.end());
      for (int& m : report.movers)
      {
        m = m >= 0 ? second[static_cast<std::size_t>(m)] : m;
      }
    }
    std::vector<int> size(model.parts.size(), 0);
    for (int p : report.partMap)
    {
      ++size[static_cast<std::size_t>(p)];
    }
    for (std::size_t p = 0; p < size.size(); ++p)
    {
      if (size[p] > 1)
      {
        report.sawnParts.push_back(static_cast<int>(p));
      }
    }
  }

  // Compare the contacts after with those given (their parts where they
  // are now; those inside a sawn part are neither kept nor broken).
  auto now = [&](const Contact& contact) {
    Contact moved = contact;
    moved.parts = { { report.partMap[static_cast<std::size_t>(contact.parts[0])],
      report.partMap[static_cast<std::size_t>(contact.parts[1])] } };
    return moved;
  };
  std::map<std::array<int, 2>, const Contact*> old;
  for (const Contact& contact : given.contacts)
  {
    old.emplace(pairKey(now(contact)), &contact);
  }
  std::set<std::array<int, 2>> found;
  computeFeasibility(model, database, options.judgeLaps);
  for (Contact& contact : model.contacts)
  {
    const auto key = pairKey(contact);
    found.insert(key);
    const auto it = old.find(key);
    contact.isNew = it == old.end();
    contact.angleBefore = contact.isNew ? notApplicable : it->second->angle;
    report.newContacts += contact.isNew ? 1 : 0;
    if (contact.feasibility < options.feasibilityThreshold)
    {
      ++report.infeasibleAfter;
    }
  }
  model.brokenContacts.clear();
  for (const Contact& contact : given.contacts)
  {
    const Contact moved = now(contact);
    if (moved.parts[0] != moved.parts[1] && found.count(pairKey(moved)) == 0)
    {
      model.brokenContacts.push_back(moved);
    }
  }
  report.brokenContacts = static_cast<int>(model.brokenContacts.size());
  model.anglesOptimized = true;
  model.up = up;
  if (report.infeasibleAfter > 0)
  {
    warnings.push_back(std::to_string(report.infeasibleAfter) +
      " contact angle(s) remain infeasible for their material");
  }
  range.report(1.0);
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return Status::success();
}

} // namespace

Status optimizeAngles(Model& model,
  const TrainedDatabase& database,
  const AngleOptimizationOptions& options,
  AngleOptimizationReport& report,
  Warnings& warnings,
  const ProgressCallback& progress)
{
  const bool retry = !options.paperTargets && options.retryMargin > options.feasibleMargin;
  const Model given = model;
  const ProgressRange range(progress);
  Warnings said;
  Status status = optimizeAnglesOnce(model, database, options, report, said,
    [sub = range.sub(0.0, retry ? 0.5 : 1.0)](double f) { return sub.report(f); });
  if (!status || !retry || report.infeasibleAfter == 0)
  {
    warnings.insert(warnings.end(), said.begin(), said.end());
    return status;
  }
  // Contacts left short of their ranges: asked again, further inside. The
  // answer is kept where it leaves fewer contacts infeasible, stands on
  // every foot the first answer stood on, and goes no deeper below the floor
  // than the first answer or the design check's tolerance.
  Model again = given;
  AngleOptimizationOptions further = options;
  further.feasibleMargin = options.retryMargin;
  AngleOptimizationReport second;
  Warnings secondSaid;
  status = optimizeAnglesOnce(again, database, further, second, secondSaid,
    [sub = range.sub(0.5, 1.0)](double f) { return sub.report(f); });
  if (status.wasAborted())
  {
    model = given;
    return status;
  }
  if (!status)
  {
    said.push_back("the angle stage's second run failed (" + status.message() + "); its first answer is kept");
  }
  bool better = status.ok() && second.infeasibleAfter < report.infeasibleAfter;
  if (better)
  {
    DesignCheckOptions checking;
    checking.interference = false;
    checking.samples = 500;
    checking.footRadius *= 0.5;
    DesignCheckResult first, other;
    Warnings quiet;
    better = checkDesign(given, model, checking, first, quiet).ok() &&
      checkDesign(given, again, checking, other, quiet).ok() &&
      other.liftedFeet.size() <= first.liftedFeet.size() &&
      other.floorDepth <= std::max(first.floorDepth, checking.floorTolerance);
  }
  if (better)
  {
    model = std::move(again);
    report = std::move(second);
    said = std::move(secondSaid);
  }
  report.retried = true;
  report.retryKept = better;
  warnings.insert(warnings.end(), said.begin(), said.end());
  return Status::success();
}

} // namespace mesh2fab
