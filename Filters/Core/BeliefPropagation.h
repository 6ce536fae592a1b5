// Loopy belief propagation on a pairwise Markov random field, in log space.
//
// Used by material suggestion (appendix A, labels: materials) and by reform
// (section 4.3, labels: database candidates). Potentials are given as logs,
// so products of thousands of small factors neither underflow nor overflow;
// messages are normalised (log-sum-exp = 0) at every step. Sum-product gives
// marginals (the paper's choice, after Kschischang et al.); max-product gives
// max-marginals, whose arg-max is the MAP labelling on trees.
#pragma once

#include "Status.h"

#include <Eigen/Core>

#include <vector>

namespace mesh2fab
{

// A pairwise MRF: p(x) ~ prod_i exp(unary_i(x_i)) prod_(a,b) exp(pairwise_ab(x_a, x_b)).
struct PairwiseMRF
{
  // Log unary potential of each variable (its size is the variable's label count).
  std::vector<Eigen::VectorXd> unary;
  struct Edge
  {
    int a = -1;
    int b = -1;
    Eigen::MatrixXd logPotential; // labels(a) by labels(b)
  };
  std::vector<Edge> edges;
};

struct BeliefPropagationOptions
{
  int maxIterations = 200;
  // Fraction of the previous message kept at each update (0: none), which
  // helps loopy graphs converge.
  double damping = 0.5;
  // Largest change of a message (as normalised probabilities) below which the
  // messages have converged.
  double tolerance = 1e-6;
  // Max-product instead of sum-product.
  bool maxProduct = false;
};

struct BeliefPropagationResult
{
  // Normalised beliefs (sum 1) of each variable.
  std::vector<Eigen::VectorXd> beliefs;
  // Arg-max of each belief.
  std::vector<int> labels;
  int iterations = 0;
  bool converged = false;
};

// Runs loopy belief propagation. Fails on malformed graphs (edge endpoints out
// of range, potentials of the wrong size, a variable without labels, NaN).
Status runBeliefPropagation(const PairwiseMRF& mrf,
  const BeliefPropagationOptions& options,
  BeliefPropagationResult& result,
  const ProgressCallback& progress = ProgressCallback());

// log(sum(exp(v))), robust to -inf entries (returns -inf when all are).
double logSumExp(const Eigen::VectorXd& v);

} // namespace mesh2fab
