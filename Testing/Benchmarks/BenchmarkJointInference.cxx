// Joint inference report (the paper's fig:statistics, right): accuracy per
// category with each query model left out of the database, a confusion
// matrix of joint types, and the time for a 27-part model with 50 contacts;
// then the time to form the joints of that model.
//
//   BenchmarkJointInference [--quick]
#include "BenchmarkModels.h"
#include "Furniture.h"
#include "JointForming.h"
#include "JointInference.h"
#include "PartAnalysis.h"
#include "PartRefinement.h"
#include "Training.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <map>
#include <set>

using namespace mesh2fab;

int main(int argc, char* argv[])
{
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const std::vector<Model> models = benchmark::defaultDatabaseModels();
  const std::size_t queries = quick ? 12 : models.size();
  std::map<std::string, std::pair<int, int>> perCategory; // right, total
  std::map<std::string, std::map<std::string, int>> confusion;
  std::set<std::string> types;
  int paperRight = 0; // with the paper's potential (no endness factor)
  for (std::size_t q = 0; q < queries; ++q)
  {
    const std::size_t m = quick ? q * (models.size() / queries) : q;
    std::vector<Model> others;
    for (std::size_t o = 0; o < models.size(); ++o)
    {
      if (o != m)
      {
        others.push_back(models[o]);
      }
    }
    TrainedDatabase trained;
    Warnings warnings;
    TrainingOptions training;
    training.clusters = 10; // candidates are not used here
    trainDatabase(others, training, trained, warnings);
    Model query = models[m];
    inferJoints(query, trained, JointInferenceOptions(), warnings);
    Model paperQuery = models[m];
    JointInferenceOptions paper;
    paper.sigmaEndness = 0.0;
    inferJoints(paperQuery, trained, paper, warnings);
    for (std::size_t c = 0; c < paperQuery.contacts.size(); ++c)
    {
      paperRight += paperQuery.contacts[c].jointType == models[m].contacts[c].jointType;
    }
    for (std::size_t c = 0; c < query.contacts.size(); ++c)
    {
      const std::string& truth = models[m].contacts[c].jointType;
      const std::string& guess = query.contacts[c].jointType;
      auto& score = perCategory[query.category];
      score.first += truth == guess;
      ++score.second;
      ++confusion[truth][guess];
      types.insert(truth);
      types.insert(guess);
    }
  }
  std::printf("Joint type inference, each of %zu query models left out of the database\n", queries);
  int right = 0, total = 0;
  for (const auto& [category, score] : perCategory)
  {
    std::printf("  %-8s %5.3f  (%d of %d joints)\n",
      category.c_str(),
      static_cast<double>(score.first) / score.second,
      score.first,
      score.second);
    right += score.first;
    total += score.second;
  }
  std::printf("  %-8s %5.3f  (%d of %d joints)\n", "all", static_cast<double>(right) / total, right, total);
  std::printf("  the paper's potential (no endness factor): %5.3f  (%d of %d joints)\n",
    static_cast<double>(paperRight) / total, paperRight, total);
  std::printf("\nconfusion (rows: tagged, columns: inferred)\n%18s", "");
  for (const auto& t : types)
  {
    std::printf("%7.6s", t.c_str());
  }
  std::printf("\n");
  for (const auto& truth : types)
  {
    std::printf("%18s", truth.c_str());
    for (const auto& guess : types)
    {
      const auto row = confusion.find(truth);
      const int count =
        row == confusion.end() || !row->second.count(guess) ? 0 : row->second.at(guess);
      std::printf("%7d", count);
    }
    std::printf("\n");
  }
  // Timing against the whole database, trained once.
  TrainedDatabase trained;
  Warnings warnings;
  trainDatabase(models, TrainingOptions(), trained, warnings);
  Model chair = benchmark::makeArmchair(32, 0);
  analyzeModel(chair, PartAnalysisOptions(), warnings);
  for (auto& part : chair.parts)
  {
    part.material = Material::Wood;
  }
  double best = 1e9;
  for (int run = 0; run < 10; ++run)
  {
    Model query = chair;
    const auto start = std::chrono::steady_clock::now();
    inferJoints(query, trained, JointInferenceOptions(), warnings);
    best = std::min(
      best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::printf(
    "\n27-part model, %zu contacts, against %zu tagged joints: %.4f s (paper: 3.9 s for 55 "
    "contacts; goal: under 0.01 s)\n",
    chair.contacts.size(),
    trained.contacts.size(),
    best);

  // Joint forming of the same chair with its inferred joints (CSG on its
  // closed meshes).
  Model jointed = chair;
  inferJoints(jointed, trained, JointInferenceOptions(), warnings);
  std::map<std::string, int> inferred;
  for (const auto& contact : jointed.contacts)
  {
    ++inferred[contact.jointType];
  }
  double forming = 1e9;
  JointFormingReport report;
  const int formingRuns = quick ? 1 : 3;
  for (int run = 0; run < formingRuns; ++run)
  {
    Model query = jointed;
    Warnings formingWarnings;
    const auto start = std::chrono::steady_clock::now();
    formJoints(query, JointFormingOptions(), report, formingWarnings);
    forming = std::min(
      forming, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::printf("joint forming of its %d cut joints and %zu markers (%zu triangles): %.4f s (goal: "
              "under 3 s; part refinement %.4f s for %d tenon joints, %zu parts resized), %zu "
              "left unformed, %zu dowels added; joint types:",
    report.formed,
    report.markers.size(),
    jointed.numberOfTriangles(),
    forming,
    report.refinement.seconds,
    report.refinement.joints,
    report.refinement.refinedParts.size(),
    report.skippedContacts.size(),
    report.addedParts.size());
  for (const auto& [type, count] : inferred)
  {
    std::printf(" %s %d", type.c_str(), count);
  }
  std::printf("\n");

  // Part refinement where every tenon joint is violated: walls of 45% of the
  // mortise depth leave the tenons no room unless the parts are resized.
  PartRefinementOptions tight;
  tight.wallFraction = 0.45;
  tight.minimumScale = 0.2;
  tight.maximumScale = 5.0;
  PartRefinementReport refined;
  double refinement = 1e9;
  for (int run = 0; run < formingRuns; ++run)
  {
    Model query = jointed;
    Warnings refineWarnings;
    refineParts(query, tight, refined, refineWarnings);
    refinement = std::min(refinement, refined.seconds);
  }
  std::printf("part refinement QP with %d of %d tenon joints violated: %.4f s, %zu parts resized, "
              "%s\n",
    refined.violatedBefore,
    refined.joints,
    refinement,
    refined.refinedParts.size(),
    refined.feasible ? "feasible" : "infeasible");
  return 0;
}
