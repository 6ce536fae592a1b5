// The one translation unit of CGAL's quadratic programming solver.
#include "PartRefinement.h"

#include "Geometry.h"
#include "Joints.h"

#include <CGAL/Gmpzf.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <map>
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

// The size of part `m` along unit `u` as terms on its sides, times `factor`.
void addSizeAlong(Row& row, const Model& model, int m, const Eigen::Vector3d& u, double factor)
{
  const OrientedBox& box = model.parts[static_cast<std::size_t>(m)].box;
  // The terms of sizeAlong (Fabrication.h), one per side.
  for (int k = 0; k < 3; ++k)
  {
    const double c = std::abs(box.axes.col(k).dot(u));
    if (c > 1e-12)
    {
      row.terms.push_back({ { m, k }, factor * c });
    }
  }
}

// The compatibility rows of a tenon joint (header): across the width and the
// thickness, along the tenon, and the mortise part's depth kept.
std::vector<Row> jointRows(const Model& model,
  const Contact& contact,
  const PartRefinementOptions& options)
{
  const int t = contact.tenonPart, m = contact.mortisePart;
  const OrientedBox& tb = model.parts[static_cast<std::size_t>(t)].box;
  const OrientedBox& mb = model.parts[static_cast<std::size_t>(m)].box;
  const double side = (contact.point - tb.center).dot(tb.axes.col(0)) >= 0.0 ? 1.0 : -1.0;
  const Eigen::Vector3d a = side * tb.axes.col(0);
  const double depth = sizeAlong(mb, a);
  const double wall = options.wallFraction * depth;
  std::vector<Row> rows;
  const double fractions[3] = {
    0.0, options.sizes.tenonWidthFraction, options.sizes.tenonThicknessFraction
  };
  for (int k = 1; k <= 2; ++k)
  {
    // f/2 e_T,k - D_M(u) / 2 <= -|(c_T - c_M) . u| - wall
    const Eigen::Vector3d u = tb.axes.col(k);
    Row row;
    row.terms.push_back({ { t, k }, 0.5 * fractions[k] });
    addSizeAlong(row, model, m, u, -0.5);
    row.bound = -std::abs((tb.center - mb.center).dot(u)) - wall;
    rows.push_back(std::move(row));
  }
  // The tenon's end a wall short of the far side:
  // e_T,0 / 2 + f_d D_M(a) <= (c_M - c_T) . a + D_M(a) / 2 - wall, with D_M(a) kept.
  Row row;
  row.terms.push_back({ { t, 0 }, 0.5 });
  row.bound =
    (mb.center - tb.center).dot(a) + (0.5 - options.sizes.tenonDepthFraction) * depth - wall;
  rows.push_back(std::move(row));
  // The mortise part keeps its depth along the tenon: grown about its centre
  // it would push into the tenon part's shoulder.
  Row keep;
  addSizeAlong(keep, model, m, a, 1.0);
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

  // Congruent parts' corresponding sides: of the sides of q as long as side k
  // of p (the sides of a square section tie), the one most nearly parallel.
  std::vector<std::array<int, 3>> congruent; // (variable of p, variable of q, 0)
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
      congruent.push_back({ { a->second + k, b->second + match, 0 } });
    }
  }

  // The program over the joints marked in `included`; the solution in x.
  using ET = CGAL::Gmpzf;
  const int variables = static_cast<int>(firstVariable.size()) * 3;
  auto extentOf = [&](int p, int k)
  { return model.parts[static_cast<std::size_t>(p)].box.extent[k]; };
  std::vector<double> x;
  auto solve = [&](const std::vector<bool>& included) -> bool
  {
    CGAL::Quadratic_program<double> qp(
      CGAL::SMALLER, true, options.minimumScale, true, options.maximumScale);
    for (int j = 0; j < variables; ++j)
    {
      qp.set_d(j, j, 2.0); // (x - 1)^2 = x^2 - 2x + 1
      qp.set_c(j, -2.0);
    }
    qp.set_c0(static_cast<double>(variables));
    int r = 0;
    for (std::size_t joint = 0; joint < jointRowSets.size(); ++joint)
    {
      if (!included[joint])
      {
        continue;
      }
      for (const Row& row : jointRowSets[joint])
      {
        for (const auto& [index, coefficient] : row.terms)
        {
          const int j = firstVariable.at(index.first) + index.second;
          qp.set_a(j, r, coefficient * extentOf(index.first, index.second));
        }
        qp.set_b(r, row.bound);
        if (row.equal)
        {
          qp.set_r(r, CGAL::EQUAL);
        }
        ++r;
      }
    }
    for (const auto& pair : congruent)
    {
      qp.set_a(pair[0], r, 1.0);
      qp.set_a(pair[1], r, -1.0);
      qp.set_r(r, CGAL::EQUAL);
      qp.set_b(r, 0.0);
      ++r;
    }
    const CGAL::Quadratic_program_solution<ET> solution = CGAL::solve_quadratic_program(qp, ET());
    if (solution.is_infeasible() || !solution.is_optimal())
    {
      return false;
    }
    report.objective = CGAL::to_double(solution.objective_value());
    x.clear();
    for (auto it = solution.variable_values_begin(); it != solution.variable_values_end(); ++it)
    {
      x.push_back(CGAL::to_double(*it));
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
  for (const auto& [p, j] : firstVariable)
  {
    const Eigen::Vector3d scale(x[static_cast<std::size_t>(j)],
      x[static_cast<std::size_t>(j + 1)],
      x[static_cast<std::size_t>(j + 2)]);
    if ((scale.array() - 1.0).abs().maxCoeff() <= options.tolerance)
    {
      continue;
    }
    scalePart(model.parts[static_cast<std::size_t>(p)], scale);
    report.refinedParts.push_back(p);
    report.scales.push_back(scale);
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return Status::success();
}

} // namespace mesh2fab
