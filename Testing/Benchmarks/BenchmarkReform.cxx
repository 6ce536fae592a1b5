// Reform of a 27-part model against the default database and its 10x (and,
// when asked, 100x) copies: seconds per reform (training excluded: the filters
// train a database once), and how the time grows with the database.
//
//   BenchmarkReform [largest scale: 1, 10 or 100 (default 10)]
#include "BenchmarkModels.h"
#include "Furniture.h"
#include "PartAnalysis.h"
#include "Reform.h"
#include "Training.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

using namespace mesh2fab;

int main(int argc, char* argv[])
{
  const int largest = argc > 1 ? std::atoi(argv[1]) : 10;
  Model chair = benchmark::makeArmchair(32, 0);
  Warnings warnings;
  analyzeModel(chair, PartAnalysisOptions(), warnings);
  for (auto& part : chair.parts)
  {
    part.material = Material::Wood;
  }
  std::printf("Reform of a 27-part wooden armchair (%zu contacts, %zu repetition edges) to metal\n",
    chair.contacts.size(),
    chair.repetitions.size());
  std::printf("%6s %8s %10s %12s %14s %8s %10s\n",
    "scale",
    "models",
    "parts",
    "candidates",
    "reform s",
    "growth",
    "gap/scale");
  double previous = 0.0;
  std::size_t previousParts = 0;
  for (int scale : { 1, 10, 100 })
  {
    if (scale > largest)
    {
      break;
    }
    const std::vector<Model> models = benchmark::defaultDatabaseModels(scale);
    TrainedDatabase trained;
    trainDatabase(models, TrainingOptions(), trained, warnings);
    double best = 1e9;
    ReformReport report;
    for (int run = 0; run < 3; ++run)
    {
      Model query = chair;
      const std::vector<Material> targets(query.parts.size(), Material::Metal);
      const auto start = std::chrono::steady_clock::now();
      const Status status =
        reformModel(query, targets, models, trained, ReformOptions(), report, warnings);
      best = std::min(
        best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      if (!status)
      {
        std::fprintf(stderr, "reform failed: %s\n", status.message().c_str());
        return EXIT_FAILURE;
      }
    }
    char growth[32] = "";
    if (previous > 0.0)
    {
      std::snprintf(growth,
        sizeof growth,
        "%.2f",
        std::log(best / previous) /
          std::log(static_cast<double>(trained.parts.size()) / previousParts));
    }
    std::printf("%6d %8zu %10zu %12zu %14.4f %8s %10.4f\n",
      scale,
      models.size(),
      trained.parts.size(),
      trained.candidates.size(),
      best,
      growth,
      report.largestGap / chair.scale);
    std::fflush(stdout);
    previous = best;
    previousParts = trained.parts.size();
    if (scale == 1)
    {
      // Where the time goes, from the progress reports of one run.
      Model timed = chair;
      const auto began = std::chrono::steady_clock::now();
      double marks[4] = { 0, 0, 0, 0 };
      const double edges[4] = { 0.1, 0.5, 0.8, 1.0 };
      reformModel(timed,
        std::vector<Material>(timed.parts.size(), Material::Metal),
        models,
        trained,
        ReformOptions(),
        report,
        warnings,
        [&](double f)
        {
          const double now =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
          for (int m = 0; m < 4; ++m)
          {
            if (f <= edges[m] + 1e-12)
            {
              marks[m] = std::max(marks[m], now);
            }
          }
          return true;
        });
      std::printf(
        "%6s one run: potentials %.4f s, belief propagation %.4f s, replacement and contact "
        "restoration %.4f s, analysis of the result %.4f s\n",
        "",
        marks[0],
        marks[1] - marks[0],
        marks[2] - marks[1],
        marks[3] - marks[2]);
      Model query = chair;
      ReformOptions all;
      all.useAllParts = true;
      const auto start = std::chrono::steady_clock::now();
      reformModel(query,
        std::vector<Material>(query.parts.size(), Material::Metal),
        models,
        trained,
        all,
        report,
        warnings);
      std::printf("%6s %8s %10s %12s %14.4f   (every distinct part as a label)\n",
        "",
        "",
        "",
        "all",
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
  }
  std::printf("paper: 15.3 s on a 2.66 GHz Xeon; goal: under 0.05 s here\n");
  return EXIT_SUCCESS;
}
