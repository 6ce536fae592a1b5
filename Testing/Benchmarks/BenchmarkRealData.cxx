// The paper's evaluation on real tagged furniture (appendix A and
// fig:statistics): material suggestion and joint inference trained on the
// generated database and tested on the real tagged set, trained on the real
// set and tested on the generated one, and within the real set (material
// suggestion: training ratios 0.2 to 0.8, ten random splits each, the mean
// of the best four; joints: each model left out, also with the paper's
// potential, without the endness factor). Accuracies are per part
// and per tagged contact; parts tagged unknown and untagged contacts are not
// counted.
//
//   BenchmarkRealData REAL.vtpc [--quick] [--misses]
//
// --misses prints every part that suggestion trained on the generated set
// gets wrong (the model's index in the set, its category, the part's name and
// shape class, the tag and the guess; its features, its unary term per
// material and the nearest training part of each) and every tagged contact that joint
// inference, each model left out, gets wrong (the two parts with their
// materials, the tag and the guess).
// REAL.vtpc: `mesh2fab database build --out REAL.vtpc --tags-root Data/real
// ../shared/data/ikea-manuals-at-work` (the build writes it as
// share/mesh2fab/database-real.vtpc when the models are there).
#include "BenchmarkModels.h"
#include "JointInference.h"
#include "MaterialSuggestion.h"
#include "Training.h"
#include "vtkMesh2FabDatabase.h"

#include <vtkPartitionedDataSetCollection.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <string>

using namespace mesh2fab;

namespace
{
struct Score
{
  int right = 0;
  int total = 0;
  double accuracy() const { return total ? static_cast<double>(right) / total : 0.0; }
};

TrainedDatabase train(const std::vector<Model>& models)
{
  TrainedDatabase trained;
  Warnings warnings;
  TrainingOptions training;
  training.clusters = 10; // candidates are not used here
  trainDatabase(models, training, trained, warnings);
  return trained;
}

// The part's features, its log unary term per material (equ:mat_part) and
// the nearest training part of each material.
void explainPart(const TrainedDatabase& trained, const Model& model, std::size_t p)
{
  const PartFeatures f = partFeatures(model.parts[p], model.scale);
  const SimilarityOptions s;
  double sum[2] = { 0.0, 0.0 };
  double best[2] = { -1e300, -1e300 };
  int nearest[2] = { -1, -1 };
  for (std::size_t k = 0; k < trained.parts.size(); ++k)
  {
    const DatabasePart& d = trained.parts[k];
    if (d.material == Material::Unknown)
    {
      continue;
    }
    const int m = d.material == Material::Metal;
    const double l = logRhoShape(f, d.features, s);
    sum[m] += std::exp(l);
    if (l > best[m])
    {
      best[m] = l;
      nearest[m] = static_cast<int>(k);
    }
  }
  std::printf("        extent %.3f %.3f %.3f area ratio %.3f thickness %.3f; log phi wood %.1f "
              "metal %.1f\n",
    f.extent[0], f.extent[1], f.extent[2], f.areaRatio, f.thickness,
    sum[0] > 0 ? std::log(sum[0]) : -690.0, sum[1] > 0 ? std::log(sum[1]) : -690.0);
  for (int m = 0; m < 2; ++m)
  {
    if (nearest[m] < 0)
    {
      continue;
    }
    const DatabasePart& d = trained.parts[static_cast<std::size_t>(nearest[m])];
    std::printf("        nearest %s: model %d (%s) part %d, extent %.3f %.3f %.3f area ratio "
                "%.3f thickness %.3f, log rho %.1f\n",
      materialName(d.material), d.model, trained.categories[static_cast<std::size_t>(d.model)].c_str(),
      d.part, d.features.extent[0], d.features.extent[1], d.features.extent[2],
      d.features.areaRatio, d.features.thickness, best[m]);
  }
}

// Suggestion on `tests` from `trained`: per part of known material; the
// confusion counts [truth][guess] over wood (0) and metal (1).
Score suggest(const TrainedDatabase& trained, const std::vector<Model>& tests,
  std::map<std::string, Score>* perCategory = nullptr, int (*confusion)[2] = nullptr,
  bool printMisses = false)
{
  Score score;
  Warnings warnings;
  for (std::size_t m = 0; m < tests.size(); ++m)
  {
    const Model& truth = tests[m];
    Model query = truth;
    for (auto& part : query.parts)
    {
      part.material = Material::Unknown;
    }
    if (!suggestMaterials(query, trained, {}, MaterialSuggestionOptions(), warnings))
    {
      continue;
    }
    for (std::size_t p = 0; p < query.parts.size(); ++p)
    {
      const Material t = truth.parts[p].material;
      if (t == Material::Unknown)
      {
        continue;
      }
      const bool right = query.parts[p].material == t;
      score.right += right;
      ++score.total;
      if (perCategory)
      {
        (*perCategory)[truth.category].right += right;
        ++(*perCategory)[truth.category].total;
      }
      if (confusion && query.parts[p].material != Material::Unknown)
      {
        ++confusion[t == Material::Metal][query.parts[p].material == Material::Metal];
      }
      if (printMisses && !right)
      {
        std::printf("  miss: model %zu (%s) part %zu %s (%s): tagged %s, suggested %s\n", m,
          truth.category.c_str(), p, truth.parts[p].name.c_str(),
          shapeClassName(query.parts[p].shapeClass), materialName(t),
          materialName(query.parts[p].material));
        explainPart(trained, query, p);
      }
    }
  }
  return score;
}

// Joint inference on a model (materials as tagged) from `trained`, over its tagged contacts.
void inferTagged(const TrainedDatabase& trained, const Model& truth,
  std::map<std::string, Score>& perType, std::map<std::string, std::map<std::string, int>>& confusion,
  int printMisses = -1, const JointInferenceOptions& options = JointInferenceOptions())
{
  Model query = truth;
  Warnings warnings;
  // Joint inference needs every part's material: parts tagged unknown (a
  // plastic seat) take the suggested one, the others are fixed as tagged.
  std::vector<Material> fixed;
  for (const auto& part : truth.parts)
  {
    fixed.push_back(part.material);
  }
  if (std::count(fixed.begin(), fixed.end(), Material::Unknown) > 0 &&
    !suggestMaterials(query, trained, fixed, MaterialSuggestionOptions(), warnings))
  {
    return;
  }
  if (!inferJoints(query, trained, options, warnings))
  {
    return;
  }
  for (std::size_t c = 0; c < query.contacts.size(); ++c)
  {
    const std::string& tagged = truth.contacts[c].jointType;
    if (tagged.empty())
    {
      continue;
    }
    const std::string& guess = query.contacts[c].jointType;
    perType[tagged].right += guess == tagged;
    ++perType[tagged].total;
    ++confusion[tagged][guess.empty() ? "(none)" : guess];
    if (printMisses >= 0 && guess != tagged)
    {
      const Part& a = truth.parts[static_cast<std::size_t>(truth.contacts[c].parts[0])];
      const Part& b = truth.parts[static_cast<std::size_t>(truth.contacts[c].parts[1])];
      std::printf("  miss: model %d (%s) %s (%s) - %s (%s): tagged %s, inferred %s\n", printMisses,
        truth.category.c_str(), a.name.c_str(), materialName(a.material), b.name.c_str(),
        materialName(b.material), tagged.c_str(), guess.c_str());
    }
  }
}

void printJoints(const char* title, const std::map<std::string, Score>& perType,
  const std::map<std::string, std::map<std::string, int>>& confusion)
{
  Score all;
  std::printf("%s\n", title);
  for (const auto& [type, score] : perType)
  {
    std::printf("  %-18s %5.3f  (%d of %d)\n", type.c_str(), score.accuracy(), score.right, score.total);
    all.right += score.right;
    all.total += score.total;
  }
  std::printf("  %-18s %5.3f  (%d of %d)\n", "all", all.accuracy(), all.right, all.total);
  std::set<std::string> guesses;
  for (const auto& [truth, row] : confusion)
  {
    for (const auto& [guess, count] : row)
    {
      guesses.insert(guess);
    }
  }
  std::printf("  confusion (rows: tagged, columns: inferred)\n  %18s", "");
  for (const auto& g : guesses)
  {
    std::printf("%8.7s", g.c_str());
  }
  std::printf("\n");
  for (const auto& [truth, row] : confusion)
  {
    std::printf("  %18s", truth.c_str());
    for (const auto& g : guesses)
    {
      const auto it = row.find(g);
      std::printf("%8d", it == row.end() ? 0 : it->second);
    }
    std::printf("\n");
  }
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: BenchmarkRealData REAL.vtpc [--quick] [--misses]\n");
    return 2;
  }
  bool quick = false, misses = false;
  for (int a = 2; a < argc; ++a)
  {
    quick = quick || std::strcmp(argv[a], "--quick") == 0;
    misses = misses || std::strcmp(argv[a], "--misses") == 0;
  }
  vtkSmartPointer<vtkPartitionedDataSetCollection> file;
  std::string error;
  std::vector<Model> real;
  Warnings warnings;
  if (!ReadDatabaseFile(argv[1], file, error) || !ModelsFromDatabase(file, real, error, warnings))
  {
    std::fprintf(stderr, "BenchmarkRealData: %s\n", error.c_str());
    return 2;
  }
  const std::vector<Model> generated = benchmark::defaultDatabaseModels(1, quick ? 40 : 0);

  // The real set.
  std::map<Material, int> materials;
  std::map<std::string, int> joints;
  std::size_t parts = 0, contacts = 0;
  for (const Model& m : real)
  {
    parts += m.parts.size();
    contacts += m.contacts.size();
    for (const auto& p : m.parts)
    {
      ++materials[p.material];
    }
    for (const auto& c : m.contacts)
    {
      if (!c.jointType.empty())
      {
        ++joints[c.jointType];
      }
    }
  }
  std::printf("Real tagged set: %zu models, %zu parts (wood %d, metal %d, unknown %d), %zu "
              "contacts, tagged joints:",
    real.size(), parts, materials[Material::Wood], materials[Material::Metal],
    materials[Material::Unknown], contacts);
  for (const auto& [type, count] : joints)
  {
    std::printf(" %s %d", type.c_str(), count);
  }
  std::printf("\nGenerated set: %zu models\n\n", generated.size());

  // Material suggestion across the two sets.
  const TrainedDatabase fromGenerated = train(generated);
  const TrainedDatabase fromReal = train(real);
  {
    std::map<std::string, Score> perCategory;
    int confusion[2][2] = { { 0, 0 }, { 0, 0 } };
    const Score score = suggest(fromGenerated, real, &perCategory, confusion, misses);
    std::printf("Material suggestion trained on the generated set, tested on the real set: %.3f "
                "(%d of %d parts; goal 0.9)\n  per category:",
      score.accuracy(), score.right, score.total);
    for (const auto& [name, s] : perCategory)
    {
      std::printf(" %s %.3f (%d)", name.c_str(), s.accuracy(), s.total);
    }
    std::printf("\n  tagged wood: %d called wood, %d metal; tagged metal: %d wood, %d metal\n",
      confusion[0][0], confusion[0][1], confusion[1][0], confusion[1][1]);
  }
  {
    const Score score = suggest(fromReal, generated);
    std::printf("Material suggestion trained on the real set, tested on the generated set: %.3f "
                "(%d of %d parts)\n",
      score.accuracy(), score.right, score.total);
  }
  {
    const int splits = quick ? 2 : 10;
    const int best = quick ? 1 : 4;
    std::printf("Material suggestion within the real set (%d splits per ratio, mean of the best "
                "%d):",
      splits, best);
    for (double ratio : { 0.2, 0.4, 0.6, 0.8 })
    {
      std::vector<double> accuracies;
      for (int split = 0; split < splits; ++split)
      {
        std::vector<std::size_t> order(real.size());
        std::iota(order.begin(), order.end(), std::size_t(0));
        std::mt19937 random(static_cast<unsigned>(1000 * ratio + split));
        std::shuffle(order.begin(), order.end(), random);
        const std::size_t cut = std::max<std::size_t>(1, static_cast<std::size_t>(ratio * real.size()));
        std::vector<Model> training, tests;
        for (std::size_t i = 0; i < order.size(); ++i)
        {
          (i < cut ? training : tests).push_back(real[order[i]]);
        }
        accuracies.push_back(suggest(train(training), tests).accuracy());
      }
      std::sort(accuracies.rbegin(), accuracies.rend());
      std::printf("  %.1f: %.3f", ratio,
        std::accumulate(accuracies.begin(), accuracies.begin() + best, 0.0) / best);
      std::fflush(stdout);
    }
    std::printf("\n\n");
  }

  // Joint inference, and the share right with the paper's potential (no endness factor).
  JointInferenceOptions paper;
  paper.sigmaEndness = 0.0;
  auto total = [](const std::map<std::string, Score>& perType)
  {
    Score all;
    for (const auto& [type, score] : perType)
    {
      all.right += score.right;
      all.total += score.total;
    }
    return all;
  };
  {
    std::map<std::string, Score> perType, paperPerType;
    std::map<std::string, std::map<std::string, int>> confusion, paperConfusion;
    for (const Model& m : real)
    {
      inferTagged(fromGenerated, m, perType, confusion);
      inferTagged(fromGenerated, m, paperPerType, paperConfusion, -1, paper);
    }
    printJoints("Joint inference trained on the generated set, tested on the real set:", perType, confusion);
    const Score p = total(paperPerType);
    std::printf("  the paper's potential: %5.3f  (%d of %d)\n", p.accuracy(), p.right, p.total);
  }
  {
    std::map<std::string, Score> perType, paperPerType;
    std::map<std::string, std::map<std::string, int>> confusion, paperConfusion;
    for (std::size_t m = 0; m < real.size(); ++m)
    {
      std::vector<Model> others;
      for (std::size_t o = 0; o < real.size(); ++o)
      {
        if (o != m)
        {
          others.push_back(real[o]);
        }
      }
      const TrainedDatabase trained = train(others);
      inferTagged(trained, real[m], perType, confusion, misses ? static_cast<int>(m) : -1);
      inferTagged(trained, real[m], paperPerType, paperConfusion, -1, paper);
    }
    printJoints("Joint inference within the real set, each model left out (goal 0.85):", perType, confusion);
    const Score p = total(paperPerType);
    std::printf("  the paper's potential: %5.3f  (%d of %d)\n", p.accuracy(), p.right, p.total);
  }
  return 0;
}
