// Material suggestion report (appendix A and the paper's fig:statistics, left):
// cross-validation over the default database with training ratios 0.2, 0.4,
// 0.6 and 0.8, 10 random splits each, the mean of the best 4 accuracies (per
// part); per category; ablations (unary only; without the contact-angle
// factor; and, beyond the paper, a tighter thickness sigma); and the time to
// suggest materials for a 27-part model against the default database.
//
//   BenchmarkMaterialSuggestion [--quick]
#include "BenchmarkModels.h"
#include "Furniture.h"
#include "MaterialSuggestion.h"
#include "PartAnalysis.h"
#include "Training.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <map>
#include <numeric>
#include <random>

using namespace mesh2fab;

namespace
{
struct Variant
{
  const char* name;
  MaterialSuggestionOptions options;
};

struct Score
{
  int right = 0;
  int total = 0;
  double accuracy() const { return total ? static_cast<double>(right) / total : 0.0; }
};

// Accuracy per part on the test models, in total and per category.
Score evaluate(const std::vector<Model>& models,
  const std::vector<int>& train,
  const std::vector<int>& test,
  const MaterialSuggestionOptions& options,
  std::map<std::string, Score>& perCategory)
{
  std::vector<Model> examples;
  for (int i : train)
  {
    examples.push_back(models[static_cast<std::size_t>(i)]);
  }
  TrainedDatabase trained;
  Warnings warnings;
  TrainingOptions training;
  training.clusters = 10; // candidates are not used by material suggestion
  trainDatabase(examples, training, trained, warnings);
  Score score;
  for (int i : test)
  {
    Model query = models[static_cast<std::size_t>(i)];
    for (auto& part : query.parts)
    {
      part.material = Material::Unknown;
    }
    if (!suggestMaterials(query, trained, {}, options, warnings))
    {
      continue;
    }
    for (std::size_t p = 0; p < query.parts.size(); ++p)
    {
      const bool right =
        query.parts[p].material == models[static_cast<std::size_t>(i)].parts[p].material;
      score.right += right;
      ++score.total;
      perCategory[query.category].right += right;
      ++perCategory[query.category].total;
    }
  }
  return score;
}
} // namespace

int main(int argc, char* argv[])
{
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const std::vector<Model> models = benchmark::defaultDatabaseModels(1, quick ? 40 : 0);
  std::vector<Variant> variants(4);
  variants[0].name = "paper (all terms)";
  variants[1].name = "unary only";
  variants[1].options.useContactTerm = false;
  variants[2].name = "no contact angle";
  variants[2].options.useAngleTerm = false;
  variants[3].name = "sigma_t = 0.005";
  variants[3].options.similarity.sigmaThickness = 0.005;
  const int splits = quick ? 2 : 10;
  const int best = quick ? 1 : 4;
  std::printf("Material suggestion, cross-validation on %zu generated models (%d splits per ratio, "
              "mean of the best %d, accuracy per part)\n",
    models.size(),
    splits,
    best);
  std::printf("%-20s", "variant \\ ratio");
  const double ratios[] = { 0.2, 0.4, 0.6, 0.8 };
  for (double r : ratios)
  {
    std::printf("%8.1f", r);
  }
  std::printf("\n");
  std::map<std::string, std::map<std::string, Score>> categories;
  for (const auto& variant : variants)
  {
    std::printf("%-20s", variant.name);
    for (double ratio : ratios)
    {
      std::vector<double> accuracies;
      for (int split = 0; split < splits; ++split)
      {
        std::vector<int> order(models.size());
        std::iota(order.begin(), order.end(), 0);
        std::mt19937 random(static_cast<unsigned>(1000 * ratio + split));
        std::shuffle(order.begin(), order.end(), random);
        const std::size_t cut = static_cast<std::size_t>(ratio * models.size());
        const std::vector<int> train(order.begin(), order.begin() + static_cast<long>(cut));
        const std::vector<int> test(order.begin() + static_cast<long>(cut), order.end());
        std::map<std::string, Score> perCategory;
        accuracies.push_back(
          evaluate(models, train, test, variant.options, perCategory).accuracy());
        if (ratio == 0.8)
        {
          for (const auto& [name, score] : perCategory)
          {
            categories[variant.name][name].right += score.right;
            categories[variant.name][name].total += score.total;
          }
        }
      }
      std::sort(accuracies.rbegin(), accuracies.rend());
      const double mean =
        std::accumulate(accuracies.begin(), accuracies.begin() + best, 0.0) / best;
      std::printf("%8.3f", mean);
      std::fflush(stdout);
    }
    std::printf("\n");
  }
  std::printf("\nper category at ratio 0.8 (all %d splits):\n%-20s", splits, "variant");
  for (const auto& [name, score] : categories.begin()->second)
  {
    std::printf("%10s", name.c_str());
  }
  std::printf("\n");
  for (const auto& variant : variants)
  {
    std::printf("%-20s", variant.name);
    for (const auto& [name, score] : categories[variant.name])
    {
      std::printf("%10.3f", score.accuracy());
    }
    std::printf("\n");
  }

  // Timing: a 27-part model against the whole database (trained once, as the filters do).
  TrainedDatabase trained;
  Warnings warnings;
  trainDatabase(models, TrainingOptions(), trained, warnings);
  Model chair = benchmark::makeArmchair(32, 0);
  analyzeModel(chair, PartAnalysisOptions(), warnings);
  double fastest = 1e9;
  for (int run = 0; run < 10; ++run)
  {
    Model query = chair;
    const auto start = std::chrono::steady_clock::now();
    suggestMaterials(query, trained, {}, MaterialSuggestionOptions(), warnings);
    fastest = std::min(
      fastest, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::printf("\n27-part model (%zu contacts) against %zu database parts and %zu contacts: %.4f s "
              "(paper: 4.6 s; goal: under 0.02 s)\n",
    chair.contacts.size(),
    trained.parts.size(),
    trained.contacts.size(),
    fastest);
  return 0;
}
