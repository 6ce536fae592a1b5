#include "BeliefPropagation.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mesh2fab
{

double logSumExp(const Eigen::VectorXd& v)
{
  if (v.size() == 0)
  {
    return -std::numeric_limits<double>::infinity();
  }
  const double top = v.maxCoeff();
  if (!std::isfinite(top))
  {
    return top;
  }
  return top + std::log((v.array() - top).exp().sum());
}

namespace
{
// Makes a log vector sum to one in probability (or peak at 0 when all are -inf).
void normalise(Eigen::VectorXd& v)
{
  const double z = logSumExp(v);
  if (std::isfinite(z))
  {
    v.array() -= z;
  }
  else
  {
    v.setZero(); // no information: uniform
  }
}
} // namespace

Status runBeliefPropagation(const PairwiseMRF& mrf,
  const BeliefPropagationOptions& options,
  BeliefPropagationResult& result,
  const ProgressCallback& progress)
{
  result = BeliefPropagationResult();
  const int n = static_cast<int>(mrf.unary.size());
  for (int i = 0; i < n; ++i)
  {
    if (mrf.unary[static_cast<std::size_t>(i)].size() == 0)
    {
      return Status::error("variable " + std::to_string(i) + " has no label");
    }
    if (mrf.unary[static_cast<std::size_t>(i)].array().isNaN().any())
    {
      return Status::error("variable " + std::to_string(i) + " has a NaN potential");
    }
  }
  // Directed messages: 2e is a -> b, 2e+1 is b -> a.
  const std::size_t edges = mrf.edges.size();
  std::vector<std::vector<std::size_t>> incoming(static_cast<std::size_t>(n));
  for (std::size_t e = 0; e < edges; ++e)
  {
    const auto& edge = mrf.edges[e];
    if (edge.a < 0 || edge.b < 0 || edge.a >= n || edge.b >= n || edge.a == edge.b)
    {
      return Status::error("edge " + std::to_string(e) + " joins invalid variables");
    }
    if (edge.logPotential.rows() != mrf.unary[static_cast<std::size_t>(edge.a)].size() ||
      edge.logPotential.cols() != mrf.unary[static_cast<std::size_t>(edge.b)].size())
    {
      return Status::error("edge " + std::to_string(e) + " has a potential of the wrong size");
    }
    if (edge.logPotential.array().isNaN().any())
    {
      return Status::error("edge " + std::to_string(e) + " has a NaN potential");
    }
    incoming[static_cast<std::size_t>(edge.b)].push_back(2 * e);
    incoming[static_cast<std::size_t>(edge.a)].push_back(2 * e + 1);
  }
  std::vector<Eigen::VectorXd> messages(2 * edges);
  for (std::size_t e = 0; e < edges; ++e)
  {
    const auto& edge = mrf.edges[e];
    messages[2 * e] = Eigen::VectorXd::Zero(mrf.unary[static_cast<std::size_t>(edge.b)].size());
    messages[2 * e + 1] = Eigen::VectorXd::Zero(mrf.unary[static_cast<std::size_t>(edge.a)].size());
  }
  // Sum-product messages are matrix-vector products in the probability domain:
  // m(t) = log sum_s exp(cavity_s) exp(psi(s, t)), with exp(psi - max psi)
  // computed once per edge, so that an update costs no exponential per entry.
  std::vector<Eigen::MatrixXd> expPotential(options.maxProduct ? 0 : edges);
  std::vector<double> potentialPeak(edges, 0.0);
  for (std::size_t e = 0; !options.maxProduct && e < edges; ++e)
  {
    const Eigen::MatrixXd& psi = mrf.edges[e].logPotential;
    double peak = psi.maxCoeff();
    if (!std::isfinite(peak))
    {
      peak = 0.0;
    }
    potentialPeak[e] = peak;
    expPotential[e] = (psi.array() - peak).exp().matrix();
  }
  // Sum of the unary and every incoming message at a variable.
  auto gather = [&](int v)
  {
    Eigen::VectorXd total = mrf.unary[static_cast<std::size_t>(v)];
    for (std::size_t m : incoming[static_cast<std::size_t>(v)])
    {
      total += messages[m];
    }
    return total;
  };
  const ProgressRange range(progress);
  for (int iteration = 0; iteration < std::max(1, options.maxIterations); ++iteration)
  {
    double change = 0.0;
    for (std::size_t e = 0; e < edges; ++e)
    {
      const auto& edge = mrf.edges[e];
      for (int direction = 0; direction < 2; ++direction)
      {
        const int from = direction == 0 ? edge.a : edge.b;
        const std::size_t out = 2 * e + static_cast<std::size_t>(direction);
        const std::size_t back = 2 * e + static_cast<std::size_t>(1 - direction);
        // Cavity: everything at `from` except what the target sent.
        const Eigen::VectorXd cavity = gather(from) - messages[back];
        const Eigen::MatrixXd& psi = edge.logPotential;
        const Eigen::Index targetLabels = direction == 0 ? psi.cols() : psi.rows();
        Eigen::VectorXd fresh(targetLabels);
        if (options.maxProduct)
        {
          for (Eigen::Index t = 0; t < targetLabels; ++t)
          {
            const Eigen::VectorXd terms = cavity +
              (direction == 0 ? Eigen::VectorXd(psi.col(t))
                              : Eigen::VectorXd(psi.row(t).transpose()));
            fresh[t] = terms.maxCoeff();
          }
        }
        else
        {
          const double top = cavity.maxCoeff();
          const Eigen::VectorXd weights = std::isfinite(top)
            ? Eigen::VectorXd((cavity.array() - top).exp())
            : Eigen::VectorXd::Zero(cavity.size());
          const Eigen::VectorXd sums = direction == 0
            ? Eigen::VectorXd(expPotential[e].transpose() * weights)
            : Eigen::VectorXd(expPotential[e] * weights);
          fresh = sums.array().log() + top + potentialPeak[e];
        }
        normalise(fresh);
        if (options.damping > 0.0)
        {
          // Damping in the probability domain, then back to logs.
          const Eigen::VectorXd mixed = ((1.0 - options.damping) * fresh.array().exp() +
            options.damping * messages[out].array().exp())
                                          .log();
          fresh = mixed;
          normalise(fresh);
        }
        // Change measured on the normalised messages as probabilities: the far
        // tail of a log message (a near-impossible label) may wander without
        // changing any belief.
        change =
          std::max(change, (fresh.array().exp() - messages[out].array().exp()).abs().maxCoeff());
        messages[out] = fresh;
      }
    }
    result.iterations = iteration + 1;
    if (change < options.tolerance)
    {
      result.converged = true;
      break;
    }
    if (!range.report(static_cast<double>(iteration + 1) / options.maxIterations))
    {
      return Status::aborted();
    }
  }
  result.beliefs.resize(static_cast<std::size_t>(n));
  result.labels.resize(static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v)
  {
    Eigen::VectorXd belief = gather(v);
    normalise(belief);
    Eigen::VectorXd probability = belief.array().exp();
    probability /= probability.sum();
    Eigen::Index best = 0;
    probability.maxCoeff(&best);
    result.beliefs[static_cast<std::size_t>(v)] = probability;
    result.labels[static_cast<std::size_t>(v)] = static_cast<int>(best);
  }
  range.report(1.0);
  return Status::success();
}

} // namespace mesh2fab
