// The one translation unit of CGAL's quadratic programming solver.
#include "PartRefinement.h"

#include "DisjointSets.h"
#include "Geometry.h"
#include "Joints.h"
#include "OrientedBoxFit.h"

#include <CGAL/Gmpzf.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <limits>
#include <array>
#include <chrono>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <utility>

namespace mesh2fab
{

namespace
{

// sum_k coefficient(part, k) e(part, k) <= bound (== bound when `equal`), on
// the parts' absolute sides.
struct Row
{
  std::vector<std::pair<std::pair<int, int>, double>> terms; // ((part, axis), coefficient)
  double bound = 0.0;
  bool equal = false;
};

bool hasTenon(const Model& model, const Contact& contact)
{
  JointKind kind;
  const int n = model.numberOfParts();
  return parseJointTag(contact.jointType, kind) &&
    jointVocabulary()[static_cast<std::size_t>(kind)].hasTenon && contact.tenonPart >= 0 &&
    contact.mortisePart >= 0 && contact.tenonPart < n && contact.mortisePart < n &&
    contact.tenonPart != contact.mortisePart;
}

// The depth of part `m` along unit `u` (chordAlong, Fabrication.h) as a term
// on the side that bounds it, times `factor`.
void addChordAlong(Row& row, const Model& model, int m, const Eigen::Vector3d& u, double factor)
{
  const OrientedBox& box = model.parts[static_cast<std::size_t>(m)].box;
  int k = 0;
  if (chordAlong(box, u, &k) > 0.0)
  {
    row.terms.push_back({ { m, k }, factor / std::abs(box.axes.col(k).dot(u)) });
  }
}

// The compatibility rows of a tenon joint (header): the tenon block (its
// centre c_T + (e_T,0 / 2 + f_d D / 2) a, its half sides f_d D / 2 along a,
// f_w e_T,1 / 2 along T's width w and f_t e_T,2 / 2 along n) inside M's box
// less the wall, side by side of M: on the side k* the tenon enters through
// (the one that bounds the chord D) only at the far face, on the others at
// both; and M's depth D kept.
std::vector<Row> jointRows(const Model& model,
  const Contact& contact,
  const PartRefinementOptions& options)
{
  const int t = contact.tenonPart, m = contact.mortisePart;
  const OrientedBox& tb = model.parts[static_cast<std::size_t>(t)].box;
  const OrientedBox& mb = model.parts[static_cast<std::size_t>(m)].box;
  const double side = (contact.point - tb.center).dot(tb.axes.col(0)) >= 0.0 ? 1.0 : -1.0;
  const Eigen::Vector3d a = side * tb.axes.col(0);
  const Eigen::Vector3d w = tb.axes.col(1);
  const Eigen::Vector3d n = a.cross(w);
  int entry = 0;
  const double depth = chordAlong(mb, a, &entry);
  const double wall = options.wallFraction * depth;
  const double fd = options.sizes.tenonDepthFraction;
  const double fw = options.sizes.tenonWidthFraction;
  const double ft = options.sizes.tenonThicknessFraction;
  const double entryCosine = std::abs(mb.axes.col(entry).dot(a));
  std::vector<Row> rows;
  for (int k = 0; k < 3; ++k)
  {
    const Eigen::Vector3d u = mb.axes.col(k);
    const double au = a.dot(u);
    const double offset = (tb.center - mb.center).dot(u);
    // Along u, the block reaches s (centre - c_M) . u + its half shadow.
    // Rows for s = +1 and -1; on the entry side only the far one.
    for (double s : { 1.0, -1.0 })
    {
      if (k == entry && s * au < 0.0)
      {
        continue;
      }
      const double alongA = k == entry ? fd * std::abs(au) : 0.5 * fd * (s * au + std::abs(au));
      Row row;
      row.terms.push_back({ { t, 0 }, 0.5 * s * au });
      row.terms.push_back({ { t, 1 }, 0.5 * fw * std::abs(u.dot(w)) });
      row.terms.push_back({ { t, 2 }, 0.5 * ft * std::abs(u.dot(n)) });
      row.terms.push_back({ { m, k }, -0.5 });
      row.terms.push_back({ { m, entry }, alongA / entryCosine });
      row.bound = -wall - s * offset;
      rows.push_back(std::move(row));
    }
  }
  // The shoulder stays in the mortise part (shortened about its centre, the
  // tenon part would pull its end out): on the entry side k*, with
  // sigma = sign(a . u), -(e_T,0 / 2) |a . u| - e_M,k* / 2 <= sigma (c_T - c_M) . u.
  {
    const Eigen::Vector3d u = mb.axes.col(entry);
    const double au = a.dot(u);
    Row row;
    row.terms.push_back({ { t, 0 }, -0.5 * std::abs(au) });
    row.terms.push_back({ { m, entry }, -0.5 });
    row.bound = (au >= 0.0 ? 1.0 : -1.0) * (tb.center - mb.center).dot(u);
    rows.push_back(std::move(row));
  }
  // The mortise part keeps its depth along the tenon: grown about its centre
  // it would push into the tenon part's shoulder.
  Row keep;
  addChordAlong(keep, model, m, a, 1.0);
  keep.bound = depth;
  keep.equal = true;
  rows.push_back(std::move(keep));
  return rows;
}

double evaluate(const Model& model, const Row& row)
{
  double value = 0.0;
  for (const auto& [index, coefficient] : row.terms)
  {
    value +=
      coefficient * model.parts[static_cast<std::size_t>(index.first)].box.extent[index.second];
  }
  return value;
}

bool validOptions(const PartRefinementOptions& options)
{
  return validFabricationOptions(options.sizes) && options.wallFraction >= 0.0 &&
    options.wallFraction < 0.5 && options.minimumScale > 0.0 && options.minimumScale <= 1.0 &&
    options.maximumScale >= 1.0 && std::isfinite(options.maximumScale) && options.tolerance >= 0.0;
}

// Scales part p about its box centre by `scale` along its box axes.
void scalePart(Part& part, const Eigen::Vector3d& scale)
{
  const OrientedBox& box = part.box;
  const Eigen::Matrix3d map = box.axes * scale.asDiagonal() * box.axes.transpose();
  for (Eigen::Index v = 0; v < part.vertices.rows(); ++v)
  {
    const Eigen::Vector3d p = part.vertices.row(v).transpose();
    part.vertices.row(v) = (box.center + map * (p - box.center)).transpose();
  }
  part.thickness *= scale[2];
  // The new sides, longest first, on a right-handed frame.
  const Eigen::Vector3d sides = part.box.extent.cwiseProduct(scale);
  std::array<int, 3> order{ { 0, 1, 2 } };
  std::sort(order.begin(), order.end(), [&](int i, int j) { return sides[i] > sides[j]; });
  const Eigen::Matrix3d axes = part.box.axes;
  for (int k = 0; k < 3; ++k)
  {
    part.box.axes.col(k) = axes.col(order[static_cast<std::size_t>(k)]);
    part.box.extent[k] = sides[order[static_cast<std::size_t>(k)]];
  }
  if (part.box.axes.determinant() < 0.0)
  {
    part.box.axes.col(2) = -part.box.axes.col(2);
  }
  part.area = surfaceArea(part.vertices, part.faces);
  part.areaRatio = part.box.area() > 0.0 ? part.area / part.box.area() : 0.0;
}

} // namespace

bool jointFits(const Model& model, const Contact& contact, const PartRefinementOptions& options)
{
  if (!hasTenon(model, contact))
  {
    return true;
  }
  for (const Row& row : jointRows(model, contact, options))
  {
    if (row.equal)
    {
      continue;
    }
    const double scale = std::max(std::abs(row.bound), 1e-12 * std::max(1.0, model.scale));
    if (evaluate(model, row) > row.bound + 1e-9 * scale)
    {
      return false;
    }
  }
  return true;
}

Status refineParts(Model& model,
  const PartRefinementOptions& options,
  PartRefinementReport& report,
  Warnings& warnings)
{
  const auto start = std::chrono::steady_clock::now();
  report = PartRefinementReport();
  if (!validOptions(options))
  {
    return Status::error("part refinement options out of range (wall fraction in [0, 0.5), "
                         "minimum scale in (0, 1], maximum scale >= 1)");
  }
  if (!model.analysed)
  {
    return Status::error("part refinement needs an analysed model (run part analysis first)");
  }
  // Variables: three normalised sides x = e / e0 per part in a tenon joint.
  std::map<int, int> firstVariable;
  std::vector<std::vector<Row>> jointRowSets;
  std::vector<int> jointContacts;
  std::vector<bool> fits;
  for (std::size_t c = 0; c < model.contacts.size(); ++c)
  {
    const Contact& contact = model.contacts[c];
    if (!hasTenon(model, contact))
    {
      continue;
    }
    const Part& tenon = model.parts[static_cast<std::size_t>(contact.tenonPart)];
    const Part& mortise = model.parts[static_cast<std::size_t>(contact.mortisePart)];
    if (!(tenon.box.extent.minCoeff() > 0.0) || !(mortise.box.extent.minCoeff() > 0.0))
    {
      continue; // a flat or empty box has no sides to scale
    }
    if (!tenonInMortise(model, contact, options.sizes))
    {
      continue; // no tenon will be cut (joint forming says why)
    }
    ++report.joints;
    fits.push_back(jointFits(model, contact, options));
    if (!fits.back())
    {
      ++report.violatedBefore;
    }
    for (int p : { contact.tenonPart, contact.mortisePart })
    {
      if (!firstVariable.count(p))
      {
        const int next = static_cast<int>(firstVariable.size()) * 3;
        firstVariable[p] = next;
      }
    }
    jointRowSets.push_back(jointRows(model, contact, options));
    jointContacts.push_back(static_cast<int>(c));
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (report.violatedBefore == 0)
  {
    return Status::success(); // every joint fits: the closest dimensions are the current ones
  }

  // Congruent parts share their corresponding sides' variables (of the sides
  // of q as long as side k of p, the sides of a square section tie, the one
  // most nearly parallel): union-find over the sides.
  const int sides = static_cast<int>(firstVariable.size()) * 3;
  DisjointSets shared(static_cast<std::size_t>(sides));
  for (const auto& edge : model.repetitions)
  {
    const auto a = firstVariable.find(edge[0]), b = firstVariable.find(edge[1]);
    if (a == firstVariable.end() || b == firstVariable.end())
    {
      continue;
    }
    const OrientedBox& pa = model.parts[static_cast<std::size_t>(edge[0])].box;
    const OrientedBox& pb = model.parts[static_cast<std::size_t>(edge[1])].box;
    for (int k = 0; k < 3; ++k)
    {
      int match = k;
      double best = -1.0;
      for (int l = 0; l < 3; ++l)
      {
        const bool tie =
          std::abs(pb.extent[l] - pa.extent[k]) <= 1e-6 * std::max(pa.extent[k], 1e-300);
        const double score = std::abs(pa.axes.col(k).dot(pb.axes.col(l))) + (tie ? 1.0 : 0.0);
        if ((tie || l == k) && score > best)
        {
          best = score;
          match = l;
        }
      }
      shared.unite(a->second + k, b->second + match);
    }
  }
  std::vector<int> variableOf(static_cast<std::size_t>(sides), -1);
  int variables = 0;
  for (int v = 0; v < sides; ++v)
  {
    const int root = shared.find(v);
    if (variableOf[static_cast<std::size_t>(root)] < 0)
    {
      variableOf[static_cast<std::size_t>(root)] = variables++;
    }
    variableOf[static_cast<std::size_t>(v)] = variableOf[static_cast<std::size_t>(root)];
  }
  auto extentOf = [&](int p, int k)
  { return model.parts[static_cast<std::size_t>(p)].box.extent[k]; };

  // The program over the joints marked in `included`; the solution, per
  // side, in x. A kept size along one side is a fixed variable; rows that
  // repeat another (the same side kept by two joints) are dropped, so that
  // the program has no redundant equalities (on which the simplex could stall).
  using ET = CGAL::Gmpzf;
  std::vector<double> x;
  auto solve = [&](const std::vector<bool>& included) -> bool
  {
    CGAL::Quadratic_program_options settings;
    settings.set_pricing_strategy(CGAL::QP_BLAND); // no cycling on degenerate programs
    CGAL::Quadratic_program<double> qp(
      CGAL::SMALLER, true, options.minimumScale, true, options.maximumScale);
    for (int j = 0; j < variables; ++j)
    {
      qp.set_d(j, j, 2.0); // (x - 1)^2 = x^2 - 2x + 1
      qp.set_c(j, -2.0);
    }
    qp.set_c0(static_cast<double>(variables));
    std::set<std::vector<std::pair<int, long long>>> seen;
    int r = 0;
    for (std::size_t joint = 0; joint < jointRowSets.size(); ++joint)
    {
      if (!included[joint])
      {
        continue;
      }
      for (const Row& row : jointRowSets[joint])
      {
        std::map<int, double> terms; // on the shared variables
        for (const auto& [index, coefficient] : row.terms)
        {
          terms[variableOf[static_cast<std::size_t>(firstVariable.at(index.first) +
            index.second)]] += coefficient * extentOf(index.first, index.second);
        }
        if (row.equal && terms.size() == 1)
        {
          const auto& [j, a] = *terms.begin();
          qp.set_l(j, true, row.bound / a);
          qp.set_u(j, true, row.bound / a);
          continue;
        }
        std::vector<std::pair<int, long long>> key;
        const double unit = 1e-12 * std::max(std::abs(row.bound), 1e-300);
        for (const auto& [j, a] : terms)
        {
          key.emplace_back(j, std::llround(a / unit));
        }
        key.emplace_back(row.equal ? -1 : -2, std::llround(row.bound / unit));
        if (!seen.insert(key).second)
        {
          continue;
        }
        for (const auto& [j, a] : terms)
        {
          qp.set_a(j, r, a);
        }
        qp.set_b(r, row.bound);
        if (row.equal)
        {
          qp.set_r(r, CGAL::EQUAL);
        }
        ++r;
      }
    }
    const CGAL::Quadratic_program_solution<ET> solution =
      CGAL::solve_quadratic_program(qp, ET(), settings);
    if (solution.is_infeasible() || !solution.is_optimal())
    {
      return false;
    }
    report.objective = CGAL::to_double(solution.objective_value());
    std::vector<double> values;
    for (auto it = solution.variable_values_begin(); it != solution.variable_values_end(); ++it)
    {
      values.push_back(CGAL::to_double(*it));
    }
    x.assign(static_cast<std::size_t>(sides), 1.0);
    for (int v = 0; v < sides; ++v)
    {
      x[static_cast<std::size_t>(v)] =
        values[static_cast<std::size_t>(variableOf[static_cast<std::size_t>(v)])];
    }
    return true;
  };
  std::vector<bool> included(jointRowSets.size(), true);
  if (!solve(included))
  {
    // The joints that fit hold as they are; the others join one at a time,
    // those that cannot be made to fit with the rest are left out.
    report.feasible = false;
    included = fits;
    std::string names;
    for (std::size_t joint = 0; joint < included.size(); ++joint)
    {
      if (included[joint])
      {
        continue;
      }
      included[joint] = true;
      if (!solve(included))
      {
        included[joint] = false;
        const Contact& contact = model.contacts[static_cast<std::size_t>(jointContacts[joint])];
        report.unfitted.push_back(jointContacts[joint]);
        names += (names.empty() ? "" : ", ") + std::to_string(jointContacts[joint]) + " ('" +
          model.parts[static_cast<std::size_t>(contact.tenonPart)].name + "' into '" +
          model.parts[static_cast<std::size_t>(contact.mortisePart)].name + "')";
      }
    }
    warnings.push_back("part refinement: " + std::to_string(report.unfitted.size()) +
      " tenon joint(s) cannot be made to fit with the others within the scale bounds, and are "
      "cut as they are: " +
      names);
    solve(included); // feasible: it was when the last joint was kept
  }
  // The floor, where the model says which way is up: a part standing on it
  // (its lowest point within 1% of the model's height of the lowest of all)
  // is scaled about its centre and then set back on the floor, so that a
  // leg grown to reach into the part above grows upwards, not through the
  // floor (the part above then trims it to butt); any other scaled part that
  // would reach below the floor (a leg standing on a runner) is lifted onto it.
  // A standing part that the scaling lifts off the floor, and that runs up
  // and down, is stretched back down onto it.
  const Eigen::Vector3d up = model.up.squaredNorm() > 0.0 ? Eigen::Vector3d(model.up.normalized()) : Eigen::Vector3d::Zero();
  double floor = std::numeric_limits<double>::infinity(), top = -floor;
  for (const Part& part : model.parts)
  {
    if (part.vertices.rows() > 0 && up.squaredNorm() > 0.0)
    {
      const Eigen::VectorXd h = part.vertices * up;
      floor = std::min(floor, h.minCoeff());
      top = std::max(top, h.maxCoeff());
    }
  }
  for (const auto& [p, j] : firstVariable)
  {
    const Eigen::Vector3d scale(x[static_cast<std::size_t>(j)],
      x[static_cast<std::size_t>(j + 1)],
      x[static_cast<std::size_t>(j + 2)]);
    if ((scale.array() - 1.0).abs().maxCoeff() <= options.tolerance)
    {
      continue;
    }
    Part& part = model.parts[static_cast<std::size_t>(p)];
    const bool standing = options.keepFloor && std::isfinite(floor) && part.vertices.rows() > 0 &&
      (part.vertices * up).minCoeff() <= floor + 0.01 * (top - floor);
    const double before = standing ? (part.vertices * up).minCoeff() : 0.0;
    scalePart(part, scale);
    // One that did not (a leg on a runner) reaches no lower than the floor.
    const double lift = standing ? before - (part.vertices * up).minCoeff()
      : options.keepFloor && std::isfinite(floor) && part.vertices.rows() > 0
      ? floor - (part.vertices * up).minCoeff()
      : 0.0;
    if (lift > 0.0)
    {
      part.vertices.rowwise() += lift * up.transpose();
      part.box.center += lift * up;
    }
    else if (standing && lift < 0.0 &&
      reachFloor(part.vertices, part.box.axes.col(0), up, before, std::numeric_limits<double>::infinity()) > 0.0)
    {
      // Shrunk off the floor (a raked leg made slimmer about its centre
      // lifts its lowest corner): its foot is stretched back down onto it,
      // its top end staying in the joint above.
      part.box = fitOrientedBox(part.vertices, OrientedBoxOptions());
    }
    report.refinedParts.push_back(p);
    report.scales.push_back(scale);
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return Status::success();
}

} // namespace mesh2fab
