#include "Reform.h"

#include "Geometry.h"
#include "MeshIndex.h"

#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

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

double logObb(const PartFeatures& a, const PartFeatures& b, const SimilarityOptions& s)
{
  const double d = (a.extent - b.extent).cwiseAbs().sum();
  return -(d * d) / (s.sigmaObb * s.sigmaObb);
}

double logArea(const PartFeatures& a, const PartFeatures& b, const SimilarityOptions& s)
{
  const double d = a.areaRatio - b.areaRatio;
  return -(d * d) / (s.sigmaAreaRatio * s.sigmaAreaRatio);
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
  const int mi = materialIndex(a), mj = materialIndex(b);
  if (labels == db.candidates)
  {
    return options.compact ? db.compactPairTables[mi][mj] : db.pairTables[mi][mj];
  }
  const Eigen::Index k = static_cast<Eigen::Index>(labels.size());
  const Eigen::Index parts = static_cast<Eigen::Index>(db.parts.size());
  Eigen::MatrixXd rho(k, parts);
  for (Eigen::Index l = 0; l < k; ++l)
  {
    const auto& candidate = db.parts[static_cast<std::size_t>(labels[static_cast<std::size_t>(l)])];
    for (Eigen::Index u = 0; u < parts; ++u)
    {
      const auto& other = db.parts[static_cast<std::size_t>(u)];
      double r = rhoObb(candidate.features, other.features, options.similarity);
      if (options.compact)
      {
        r *= rhoArea(candidate.features, other.features, options.similarity);
      }
      rho(l, u) = r;
    }
  }
  std::vector<Eigen::Triplet<double>> entries;
  for (const auto& contact : db.contacts)
  {
    for (int order = 0; order < 2; ++order)
    {
      const int u = contact.parts[static_cast<std::size_t>(order)];
      const int v = contact.parts[static_cast<std::size_t>(1 - order)];
      if (db.parts[static_cast<std::size_t>(u)].material == a &&
        db.parts[static_cast<std::size_t>(v)].material == b)
      {
        entries.emplace_back(u, v, 1.0);
      }
    }
  }
  Eigen::SparseMatrix<double> w(parts, parts);
  w.setFromTriplets(entries.begin(), entries.end());
  return rho * (w * rho.transpose());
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
  if (residual.cwiseAbs().maxCoeff() > 1e-6 * std::max(1.0, rhs.cwiseAbs().maxCoeff()))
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
  Eigen::VectorXd& stretches)
{
  translations = Eigen::MatrixX3d::Zero(parts, 3);
  stretches = Eigen::VectorXd::Zero(parts);
  if (contacts.size() != feet.size() || static_cast<int>(centers.size()) != parts ||
    static_cast<int>(axes.size()) != parts || static_cast<int>(lengths.size()) != parts)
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
    for (int k = 0; k < 3; ++k, ++row)
    {
      for (int side = 0; side < 2; ++side)
      {
        const int p = contacts[c][static_cast<std::size_t>(side)];
        const double sign = side == 0 ? 1.0 : -1.0;
        const Eigen::Vector3d& a = axes[static_cast<std::size_t>(p)];
        const double along =
          (feet[c][static_cast<std::size_t>(side)] - centers[static_cast<std::size_t>(p)]).dot(a);
        if (tIndex[static_cast<std::size_t>(p)] >= 0)
        {
          jacobian.emplace_back(row, tIndex[static_cast<std::size_t>(p)] + k, sign);
        }
        jacobian.emplace_back(row, sIndex[static_cast<std::size_t>(p)], sign * along * a[k]);
      }
      target.push_back(feet[c][1][k] - feet[c][0][k]);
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
    (normal * x - rhs).cwiseAbs().maxCoeff() > 1e-6 * std::max(1.0, rhs.cwiseAbs().maxCoeff()))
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

Status reformModel(Model& model,
  const std::vector<Material>& targets,
  const std::vector<Model>& databaseModels,
  const TrainedDatabase& database,
  const ReformOptions& options,
  ReformReport& report,
  Warnings& warnings,
  const ProgressCallback& progress)
{
  report = ReformReport();
  if (!model.analysed || !(model.scale > 0.0))
  {
    return Status::error("the model is not analysed: run part analysis first");
  }
  const int n = model.numberOfParts();
  if (static_cast<int>(targets.size()) != n)
  {
    return Status::error("the target materials must list every part");
  }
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
    for (std::size_t p = 0; p < database.parts.size(); ++p)
    {
      if (database.parts[p].representative && database.parts[p].material != Material::Unknown)
      {
        labels.push_back(static_cast<int>(p));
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
      unary[l] =
        logObb(features[static_cast<std::size_t>(i)], candidate.features, options.similarity) +
        (options.compact
            ? logArea(features[static_cast<std::size_t>(i)], candidate.features, options.similarity)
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

  // Replace: align each candidate's OBB to the part's, scaled along the longest axis.
  Model reformed = model;
  report.chosen.resize(static_cast<std::size_t>(n));
  report.belief.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
  {
    const int label = result.labels[static_cast<std::size_t>(i)];
    const int chosen = labels[static_cast<std::size_t>(label)];
    report.chosen[static_cast<std::size_t>(i)] = chosen;
    report.belief[static_cast<std::size_t>(i)] = result.beliefs[static_cast<std::size_t>(i)][label];
    const DatabasePart& source = database.parts[static_cast<std::size_t>(chosen)];
    const Part& replacement = databaseModels[static_cast<std::size_t>(source.model)]
                                .parts[static_cast<std::size_t>(source.part)];
    const Part& original = model.parts[static_cast<std::size_t>(i)];
    const OrientedBox from = skewOrientedBox(replacement);
    const OrientedBox to = skewOrientedBox(original);
    const double stretch = from.extent[0] > 0.0 ? to.extent[0] / from.extent[0] : 1.0;
    const Eigen::Matrix3d scale = Eigen::Vector3d(stretch, 1.0, 1.0).asDiagonal();
    const Eigen::Matrix3d map = to.axes * scale * from.axes.transpose();
    Part& part = reformed.parts[static_cast<std::size_t>(i)];
    part.vertices =
      ((replacement.vertices.rowwise() - from.center.transpose()) * map.transpose()).rowwise() +
      to.center.transpose();
    part.faces = replacement.faces;
    if (map.determinant() < 0.0)
    {
      part.faces.col(1).swap(part.faces.col(2));
    }
    part.thickness = replacement.thickness; // scaling along the longest axis keeps it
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
  for (const auto& c : model.contacts)
  {
    ++degree[static_cast<std::size_t>(c.parts[0])];
    ++degree[static_cast<std::size_t>(c.parts[1])];
    pairs.push_back(c.parts);
    points.push_back(c.point);
  }
  // One fixed part per connected group of touching parts.
  std::vector<int> group(static_cast<std::size_t>(n), -1);
  std::vector<int> fixed;
  for (int seed = 0; seed < n; ++seed)
  {
    if (group[static_cast<std::size_t>(seed)] >= 0)
    {
      continue;
    }
    std::vector<int> stack{ seed }, members;
    group[static_cast<std::size_t>(seed)] = seed;
    while (!stack.empty())
    {
      const int p = stack.back();
      stack.pop_back();
      members.push_back(p);
      for (const auto& c : pairs)
      {
        for (int side = 0; side < 2; ++side)
        {
          const int q = c[static_cast<std::size_t>(1 - side)];
          if (c[static_cast<std::size_t>(side)] == p && group[static_cast<std::size_t>(q)] < 0)
          {
            group[static_cast<std::size_t>(q)] = seed;
            stack.push_back(q);
          }
        }
      }
    }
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
  for (int solve = 0; solve < std::max(1, options.restoreIterations) && !pairs.empty(); ++solve)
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
      for (int side = 0; side < 2; ++side)
      {
        Eigen::Vector3d foot = points[c];
        indices[static_cast<std::size_t>(pairs[c][static_cast<std::size_t>(side)])].closestPoint(
          points[c], foot);
        feet[c][static_cast<std::size_t>(side)] = foot;
      }
      gap = std::max(gap, (feet[c][0] - feet[c][1]).norm());
    }
    report.largestGap = gap;
    if (gap <= tolerance && solve > 0)
    {
      break;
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
          stretches)
      : solveContactTranslations(n, pairs, feet, fixed, translations);
    if (!status)
    {
      return status;
    }
    ++report.solves;
    for (int i = 0; i < n; ++i)
    {
      const double s = std::max(-options.maxStretch, std::min(options.maxStretch, stretches[i]));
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
    if (!range.report(0.6 + 0.2 * (solve + 1) / std::max(1, options.restoreIterations)))
    {
      return Status::aborted();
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
      Eigen::Vector3d a = points[c], b = points[c];
      indices[static_cast<std::size_t>(pairs[c][0])].closestPoint(points[c], a);
      indices[static_cast<std::size_t>(pairs[c][1])].closestPoint(points[c], b);
      gap = std::max(gap, (a - b).norm());
    }
    report.largestGap = gap;
  }

  // A fresh analysis: the reformed model is a model like any other.
  for (auto& contact : reformed.contacts)
  {
    contact.jointType.clear();
  }
  const ProgressRange analysisRange = range.sub(0.8, 1.0);
  status = analyzeModel(reformed,
    options.analysis,
    warnings,
    [&analysisRange](double f) { return analysisRange.report(f); });
  if (!status)
  {
    return status;
  }
  model = std::move(reformed);
  return Status::success();
}

} // namespace mesh2fab
