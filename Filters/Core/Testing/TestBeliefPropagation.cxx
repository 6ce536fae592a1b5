// Loopy belief propagation against brute-force enumeration.
#include "BeliefPropagation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace mesh2fab
{
namespace
{

PairwiseMRF randomMRF(int variables,
  int labels,
  const std::vector<std::pair<int, int>>& edges,
  unsigned seed,
  double strength)
{
  std::mt19937 random(seed);
  std::normal_distribution<double> normal(0.0, strength);
  PairwiseMRF mrf;
  for (int v = 0; v < variables; ++v)
  {
    Eigen::VectorXd u(labels);
    for (int l = 0; l < labels; ++l)
    {
      u[l] = normal(random);
    }
    mrf.unary.push_back(u);
  }
  for (auto [a, b] : edges)
  {
    PairwiseMRF::Edge e;
    e.a = a;
    e.b = b;
    e.logPotential.resize(labels, labels);
    for (int i = 0; i < labels; ++i)
    {
      for (int j = 0; j < labels; ++j)
      {
        e.logPotential(i, j) = normal(random);
      }
    }
    mrf.edges.push_back(e);
  }
  return mrf;
}

// Exact marginals and MAP labelling by enumerating every labelling.
void bruteForce(const PairwiseMRF& mrf,
  std::vector<Eigen::VectorXd>& marginals,
  std::vector<int>& map)
{
  const int n = static_cast<int>(mrf.unary.size());
  const int labels = static_cast<int>(mrf.unary[0].size());
  marginals.assign(static_cast<std::size_t>(n), Eigen::VectorXd::Zero(labels));
  std::vector<int> x(static_cast<std::size_t>(n), 0);
  double best = -1e300;
  double total = 0.0;
  while (true)
  {
    double energy = 0.0;
    for (int v = 0; v < n; ++v)
    {
      energy += mrf.unary[static_cast<std::size_t>(v)][x[static_cast<std::size_t>(v)]];
    }
    for (const auto& e : mrf.edges)
    {
      energy += e.logPotential(x[static_cast<std::size_t>(e.a)], x[static_cast<std::size_t>(e.b)]);
    }
    const double p = std::exp(energy);
    total += p;
    for (int v = 0; v < n; ++v)
    {
      marginals[static_cast<std::size_t>(v)][x[static_cast<std::size_t>(v)]] += p;
    }
    if (energy > best)
    {
      best = energy;
      map = x;
    }
    int k = 0;
    while (k < n && ++x[static_cast<std::size_t>(k)] == labels)
    {
      x[static_cast<std::size_t>(k)] = 0;
      ++k;
    }
    if (k == n)
    {
      break;
    }
  }
  for (auto& m : marginals)
  {
    m /= total;
  }
}

TEST(BeliefPropagation, ExactOnTrees)
{
  const std::vector<std::pair<int, int>> tree{ { 0, 1 }, { 1, 2 }, { 1, 3 }, { 3, 4 }, { 3, 5 } };
  for (unsigned seed = 1; seed <= 10; ++seed)
  {
    const PairwiseMRF mrf = randomMRF(6, 3, tree, seed, 1.0);
    std::vector<Eigen::VectorXd> exact;
    std::vector<int> map;
    bruteForce(mrf, exact, map);
    BeliefPropagationResult result;
    BeliefPropagationOptions options;
    options.tolerance = 1e-13;
    ASSERT_TRUE(runBeliefPropagation(mrf, options, result).ok());
    EXPECT_TRUE(result.converged);
    for (int v = 0; v < 6; ++v)
    {
      EXPECT_LT((result.beliefs[static_cast<std::size_t>(v)] - exact[static_cast<std::size_t>(v)])
                  .cwiseAbs()
                  .maxCoeff(),
        1e-6)
        << "seed " << seed << " variable " << v;
    }
    options.maxProduct = true;
    ASSERT_TRUE(runBeliefPropagation(mrf, options, result).ok());
    EXPECT_EQ(result.labels, map) << "seed " << seed;
  }
}

TEST(BeliefPropagation, CloseOnSmallLoopyGraphs)
{
  const std::vector<std::pair<int, int>> loopy{
    { 0, 1 }, { 1, 2 }, { 2, 3 }, { 3, 0 }, { 0, 2 }, { 3, 4 }
  };
  double worst = 0.0;
  for (unsigned seed = 1; seed <= 20; ++seed)
  {
    const PairwiseMRF mrf = randomMRF(5, 2, loopy, seed, 0.5);
    std::vector<Eigen::VectorXd> exact;
    std::vector<int> map;
    bruteForce(mrf, exact, map);
    BeliefPropagationResult result;
    ASSERT_TRUE(runBeliefPropagation(mrf, BeliefPropagationOptions(), result).ok());
    for (int v = 0; v < 5; ++v)
    {
      worst = std::max(worst,
        (result.beliefs[static_cast<std::size_t>(v)] - exact[static_cast<std::size_t>(v)])
          .cwiseAbs()
          .maxCoeff());
    }
  }
  EXPECT_LT(worst, 0.05);
}

TEST(BeliefPropagation, ThousandsOfTinyFactorsNeitherUnderflowNorOverflow)
{
  const int n = 3000;
  PairwiseMRF mrf;
  for (int v = 0; v < n; ++v)
  {
    Eigen::VectorXd u(2);
    u << -800.0, -801.0; // exp() of these is 0 in doubles
    mrf.unary.push_back(u);
  }
  for (int v = 0; v + 1 < n; ++v)
  {
    PairwiseMRF::Edge e;
    e.a = v;
    e.b = v + 1;
    e.logPotential.resize(2, 2);
    e.logPotential << -900.0, -1000.0, -1000.0, -900.0;
    mrf.edges.push_back(e);
  }
  BeliefPropagationResult result;
  ASSERT_TRUE(runBeliefPropagation(mrf, BeliefPropagationOptions(), result).ok());
  for (const auto& b : result.beliefs)
  {
    ASSERT_TRUE(b.allFinite());
    EXPECT_NEAR(b.sum(), 1.0, 1e-12);
  }
  EXPECT_EQ(result.labels[n / 2], 0);
}

TEST(BeliefPropagation, MalformedGraphsAreRejected)
{
  PairwiseMRF mrf = randomMRF(3, 2, { { 0, 1 } }, 1, 1.0);
  BeliefPropagationResult result;
  mrf.edges[0].b = 7;
  EXPECT_FALSE(runBeliefPropagation(mrf, BeliefPropagationOptions(), result).ok());
  mrf.edges[0].b = 1;
  mrf.edges[0].logPotential.resize(3, 2);
  EXPECT_FALSE(runBeliefPropagation(mrf, BeliefPropagationOptions(), result).ok());
  mrf = randomMRF(3, 2, {}, 1, 1.0);
  mrf.unary[1][0] = std::nan("");
  EXPECT_FALSE(runBeliefPropagation(mrf, BeliefPropagationOptions(), result).ok());
}

} // namespace
} // namespace mesh2fab
