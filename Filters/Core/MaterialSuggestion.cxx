#include "MaterialSuggestion.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mesh2fab
{

namespace
{
// A factor that is exactly zero in the paper (rho_mat = 0, rho_ca = 0) is kept
// as this log value, so that hard constraints and evidence that contradict
// each other still give finite beliefs instead of 0/0.
constexpr double logZero = -690.0;
// rho_mat = 0 of equ:mat_congruent, as 1e-15 before the exponent beta.
const double logRhoMatZero = std::log(1e-15);

int labelOf(Material m)
{
  return m == Material::Metal ? 1 : 0;
}
Material materialOf(int label)
{
  return label == 1 ? Material::Metal : Material::Wood;
}


// log rho_ca (logZero where the paper's factor is 0).
double logAngle(double a, double b, const SimilarityOptions& s)
{
  const double rho = rhoAngle(a, b, s);
  return rho > 0.0 ? std::log(rho) : logZero;
}

// Accumulates log(sum exp(x)) one term at a time.
struct LogSum
{
  double top = -std::numeric_limits<double>::infinity();
  double sum = 0.0;
  void add(double x)
  {
    if (x <= top)
    {
      sum += std::exp(x - top);
    }
    else
    {
      sum = sum * std::exp(top - x) + 1.0;
      top = x;
    }
  }
  double value() const { return std::isfinite(top) ? top + std::log(sum) : logZero; }
};
} // namespace

Status suggestMaterials(Model& model,
  const TrainedDatabase& database,
  const std::vector<Material>& fixed,
  const MaterialSuggestionOptions& options,
  Warnings& warnings,
  const ProgressCallback& progress)
{
  if (!model.analysed || !(model.scale > 0.0))
  {
    return Status::error("the model is not analysed: run part analysis first");
  }
  const int n = model.numberOfParts();
  if (!fixed.empty() && static_cast<int>(fixed.size()) != n)
  {
    return Status::error("the fixed materials must list every part");
  }
  if (database.parts.empty())
  {
    return Status::error("the database has no parts");
  }
  bool hasMaterial[2] = { false, false };
  for (const auto& p : database.parts)
  {
    if (p.material != Material::Unknown)
    {
      hasMaterial[labelOf(p.material)] = true;
    }
  }
  if (!hasMaterial[0] && !hasMaterial[1])
  {
    return Status::error("no part of the database has a material");
  }
  for (int m = 0; m < 2; ++m)
  {
    if (!hasMaterial[m])
    {
      warnings.push_back(std::string("the database has no ") + materialName(materialOf(m)) +
        " part: every free part will be suggested " + materialName(materialOf(1 - m)));
    }
  }
  const ProgressRange range(progress);
  const SimilarityOptions& s = options.similarity;
  std::vector<PartFeatures> features(static_cast<std::size_t>(n));
  std::vector<Eigen::Vector3d> barycenters(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
  {
    features[static_cast<std::size_t>(i)] =
      partFeatures(model.parts[static_cast<std::size_t>(i)], model.scale);
    barycenters[static_cast<std::size_t>(i)] =
      surfaceBarycenter(model.parts[static_cast<std::size_t>(i)]);
  }
  // log rho_shp between every query part and every database part.
  const std::size_t K = database.parts.size();
  Eigen::MatrixXd logShapes(n, static_cast<Eigen::Index>(K));
  for (int i = 0; i < n; ++i)
  {
    for (std::size_t k = 0; k < K; ++k)
    {
      logShapes(i, static_cast<Eigen::Index>(k)) =
        logRhoShape(features[static_cast<std::size_t>(i)], database.parts[k].features, s);
    }
  }

  PairwiseMRF mrf;
  mrf.unary.assign(static_cast<std::size_t>(n), Eigen::VectorXd::Zero(2));
  // Unary phi (equ:mat_part), or the user's evidence.
  for (int i = 0; i < n; ++i)
  {
    const Material given = fixed.empty() ? Material::Unknown : fixed[static_cast<std::size_t>(i)];
    if (given == Material::Wood || given == Material::Metal)
    {
      mrf.unary[static_cast<std::size_t>(i)] << logZero, logZero;
      mrf.unary[static_cast<std::size_t>(i)][labelOf(given)] = 0.0;
      continue;
    }
    LogSum phi[2];
    for (std::size_t k = 0; k < K; ++k)
    {
      const Material m = database.parts[k].material;
      if (m != Material::Unknown)
      {
        phi[labelOf(m)].add(logShapes(i, static_cast<Eigen::Index>(k)));
      }
    }
    mrf.unary[static_cast<std::size_t>(i)] << phi[0].value(), phi[1].value();
  }
  if (!range.report(0.3))
  {
    return Status::aborted();
  }

  // Contact term psi_c^alpha (equ:mat_contact), over the database's contacts in both orders.
  if (options.useContactTerm)
  {
    for (const auto& contact : model.contacts)
    {
      const int i = contact.parts[0], j = contact.parts[1];
      const double dij =
        (barycenters[static_cast<std::size_t>(i)] - barycenters[static_cast<std::size_t>(j)])
          .norm() /
        model.scale;
      LogSum psi[2][2];
      for (const auto& example : database.contacts)
      {
        const double shared = logGaussian(dij - example.distance, s.sigmaDistance) +
          (options.useAngleTerm ? logAngle(contact.angle, example.angle, s) : 0.0);
        for (int order = 0; order < 2; ++order)
        {
          const int u = example.parts[static_cast<std::size_t>(order)];
          const int v = example.parts[static_cast<std::size_t>(1 - order)];
          const Material mu = database.parts[static_cast<std::size_t>(u)].material;
          const Material mv = database.parts[static_cast<std::size_t>(v)].material;
          if (mu == Material::Unknown || mv == Material::Unknown)
          {
            continue;
          }
          psi[labelOf(mu)][labelOf(mv)].add(logShapes(i, u) + logShapes(j, v) + shared);
        }
      }
      PairwiseMRF::Edge edge;
      edge.a = i;
      edge.b = j;
      edge.logPotential.resize(2, 2);
      for (int a = 0; a < 2; ++a)
      {
        for (int b = 0; b < 2; ++b)
        {
          edge.logPotential(a, b) = options.alpha * psi[a][b].value();
        }
      }
      // Only the relative values matter: keep the numbers small.
      edge.logPotential.array() -= edge.logPotential.maxCoeff();
      mrf.edges.push_back(edge);
    }
  }
  if (!range.report(0.7))
  {
    return Status::aborted();
  }
  // Repetition term psi_r^beta = rho_mat^beta (equ:mat_congruent).
  if (options.useRepetitionTerm)
  {
    for (const auto& r : model.repetitions)
    {
      const Material fa = fixed.empty() ? Material::Unknown : fixed[static_cast<std::size_t>(r[0])];
      const Material fb = fixed.empty() ? Material::Unknown : fixed[static_cast<std::size_t>(r[1])];
      if (fa != Material::Unknown && fb != Material::Unknown && fa != fb)
      {
        warnings.push_back("congruent parts '" + model.parts[static_cast<std::size_t>(r[0])].name +
          "' and '" + model.parts[static_cast<std::size_t>(r[1])].name +
          "' are fixed to different materials");
        continue;
      }
      PairwiseMRF::Edge edge;
      edge.a = r[0];
      edge.b = r[1];
      edge.logPotential.resize(2, 2);
      edge.logPotential << 0.0, options.beta * logRhoMatZero, options.beta * logRhoMatZero, 0.0;
      mrf.edges.push_back(edge);
    }
  }
  BeliefPropagationResult result;
  const ProgressRange bpRange = range.sub(0.7, 1.0);
  const Status status = runBeliefPropagation(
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
  for (int i = 0; i < n; ++i)
  {
    Part& part = model.parts[static_cast<std::size_t>(i)];
    part.material = materialOf(result.labels[static_cast<std::size_t>(i)]);
    part.materialConfidence =
      result.beliefs[static_cast<std::size_t>(i)][result.labels[static_cast<std::size_t>(i)]];
  }
  return Status::success();
}

} // namespace mesh2fab
