// Angle optimization (section 4.4) against the default database's histograms:
// seconds for a 27-part wooden armchair whose arm posts lean, and how the time
// grows with the number of infeasible contacts (a row of k leaning chairs, each
// with its own post length, so 2k infeasible contacts in k independent groups),
// and what it does on generated furniture reformed to wood and to metal.
//
//   BenchmarkAngleOptimization [--quick]
#include "AngleOptimization.h"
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
#include <cstring>

using namespace mesh2fab;

namespace
{

struct Timing
{
  double seconds = 1e9;
  double enumeration = 0.0; // of the best run: until the chosen solution is applied
  AngleOptimizationReport report;
};

Timing timeStage(const Model& model, const TrainedDatabase& trained, int runs)
{
  Timing timing;
  for (int run = 0; run < runs; ++run)
  {
    Model query = model;
    Warnings warnings;
    const auto start = std::chrono::steady_clock::now();
    double enumeration = 0.0;
    const Status status = optimizeAngles(query,
      trained,
      AngleOptimizationOptions(),
      timing.report,
      warnings,
      [&](double f)
      {
        if (f <= 0.8)
        {
          enumeration =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        }
        return true;
      });
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (seconds < timing.seconds)
    {
      timing.seconds = seconds;
      timing.enumeration = enumeration;
    }
    if (!status)
    {
      std::fprintf(stderr, "angle optimization failed: %s\n", status.message().c_str());
      std::exit(EXIT_FAILURE);
    }
  }
  return timing;
}

Model analysed(Model model)
{
  for (auto& part : model.parts)
  {
    part.material = Material::Wood;
  }
  model.up = Eigen::Vector3d::UnitZ();
  Warnings warnings;
  analyzeModel(model, PartAnalysisOptions(), warnings);
  return model;
}

} // namespace

int main(int argc, char* argv[])
{
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const int runs = quick ? 1 : 3;
  const std::vector<Model> models = benchmark::defaultDatabaseModels();
  Warnings warnings;
  TrainedDatabase trained;
  trainDatabase(models, TrainingOptions(), trained, warnings);

  const Model armchair = analysed(benchmark::makeArmchair(16, 0, 20.0));
  const Timing chair = timeStage(armchair, trained, runs);
  std::printf("Angle optimization of a %zu-part wooden armchair, arm posts leaning 20 degrees "
              "(%zu contacts)\n",
    armchair.parts.size(),
    armchair.contacts.size());
  std::printf("  %.4f s (best of %d; enumeration and solves %.4f s, analysis of the result "
              "%.4f s): %d infeasible before, %d after, %d assignments solved, %zu parts moved\n",
    chair.seconds,
    runs,
    chair.enumeration,
    chair.seconds - chair.enumeration,
    chair.report.infeasibleBefore,
    chair.report.infeasibleAfter,
    chair.report.assignmentsSolved,
    chair.report.movedParts.size());

  if (std::getenv("MESH2FAB_BENCHMARK_VERBOSE"))
  {
    for (std::size_t i = 0; i < chair.report.relaxations.size(); ++i)
    {
      const Contact& c =
        armchair.contacts[static_cast<std::size_t>(chair.report.infeasibleContacts[i])];
      std::printf("  %s - %s at %.1f: %s by %d\n",
        armchair.parts[c.parts[0]].name.c_str(),
        armchair.parts[c.parts[1]].name.c_str(),
        c.angle,
        angleRelaxationName(chair.report.relaxations[i]),
        chair.report.movers[i]);
    }
    std::printf("  objective %g before %g, rejected %d\n",
      chair.report.objective,
      chair.report.objectiveBefore,
      chair.report.rejectedHanging);
  }
  std::printf("\nGrowth with the number of infeasible contacts: a row of k leaning chairs\n");
  std::printf("%4s %6s %11s %8s %12s %8s %10s %10s %10s %8s\n",
    "k",
    "parts",
    "infeasible",
    "groups",
    "one product",
    "solved",
    "seconds",
    "solves s",
    "analysis s",
    "growth");
  double previous = 0.0;
  int previousInfeasible = 0;
  for (int k : { 1, 2, 4, 8 })
  {
    if (quick && k > 2)
    {
      break;
    }
    Model row;
    for (int c = 0; c < k; ++c)
    {
      benchmark::addLeaningChair(row, 70.0, 0.5 + 0.02 * c, 0.8 * c);
    }
    row = analysed(row);
    const Timing timing = timeStage(row, trained, runs);
    char growth[32] = "";
    if (previous > 0.0)
    {
      std::snprintf(growth,
        sizeof growth,
        "%.2f",
        std::log(timing.enumeration / previous) /
          std::log(static_cast<double>(timing.report.infeasibleBefore) / previousInfeasible));
    }
    std::printf("%4d %6zu %11d %8d %12.0f %8d %10.4f %10.4f %10.4f %8s\n",
      k,
      row.parts.size(),
      timing.report.infeasibleBefore,
      timing.report.independentGroups,
      std::pow(3.0, timing.report.contactClasses),
      timing.report.assignmentsSolved,
      timing.seconds,
      timing.enumeration,
      timing.seconds - timing.enumeration,
      growth);
    std::fflush(stdout);
    previous = timing.enumeration;
    previousInfeasible = timing.report.infeasibleBefore;
  }
  std::printf("(one product: the assignments of one exhaustive enumeration over all classes; "
              "growth: exponent of the solve time against infeasible contacts)\n");
  if (quick)
  {
    return EXIT_SUCCESS;
  }

  // What the stage does on what reform produces: generated furniture of every
  // category and style (seeds outside the database's), reformed to wood and
  // to metal, then the stage; infeasible contacts before and after, per
  // category and target.
  std::printf("\nOn reformed generated furniture (3 seeds of each category and style, each "
              "reformed to wood and to metal)\n");
  std::printf("%-9s %-6s %6s %8s %7s %7s %7s %11s\n", "category", "to", "runs", "contacts", "before",
    "after", "hanging", "paper b/a");
  int allBefore = 0, allAfter = 0, allRuns = 0, allPaper = 0, allPaperBefore = 0;
  for (auto category : { FurnitureCategory::Chair,
         FurnitureCategory::Table,
         FurnitureCategory::Bed,
         FurnitureCategory::Cabinet })
  {
    for (Material target : { Material::Wood, Material::Metal })
    {
      int before = 0, after = 0, count = 0, contacts = 0, hanging = 0, paper = 0, paperBefore = 0;
      for (auto style : { FurnitureStyle::Wood, FurnitureStyle::Metal, FurnitureStyle::Mixed })
      {
        for (std::uint64_t seed : { 9001u, 9002u, 9003u })
        {
          FurnitureOptions options;
          options.category = category;
          options.style = style;
          options.seed = seed;
          Model model;
          Warnings quiet;
          if (!generateFurniture(options, model) ||
            !analyzeModel(model, PartAnalysisOptions(), quiet))
          {
            continue;
          }
          ReformReport reformReport;
          if (!reformModel(model,
                std::vector<Material>(model.parts.size(), target),
                models,
                trained,
                ReformOptions(),
                reformReport,
                quiet))
          {
            continue;
          }
          // The paper's targets and choice, for comparison.
          Model paperModel = model;
          AngleOptimizationOptions paperOptions;
          paperOptions.paperTargets = true;
          paperOptions.feasibleGainOnly = false;
          paperOptions.sawnKinkAngle = 0.0;
          paperOptions.judgeLaps = true;
          AngleOptimizationReport paperReport;
          if (!optimizeAngles(paperModel, trained, paperOptions, paperReport, quiet))
          {
            continue;
          }
          AngleOptimizationReport report;
          if (!optimizeAngles(model, trained, AngleOptimizationOptions(), report, quiet))
          {
            continue;
          }
          if (std::getenv("MESH2FAB_BENCHMARK_VERBOSE"))
          {
            if (report.infeasibleBefore > 0)
            {
              std::printf("  %s/%s seed %d: %d groups, %d classes, %d solved, %d rejected "
                          "hanging, %d stretched%s, %zu moved, objective %g from %g\n",
                categoryName(category),
                styleName(style),
                static_cast<int>(seed),
                report.independentGroups,
                report.contactClasses,
                report.assignmentsSolved,
                report.rejectedHanging,
                report.rejectedStretched,
                report.truncated ? ", truncated" : "",
                report.movedParts.size(),
                report.objective,
                report.objectiveBefore);
            }
            for (const Contact& c : model.contacts)
            {
              if (c.feasibility < AngleOptimizationOptions().feasibilityThreshold)
              {
                std::printf("  %s/%s seed %d: %s - %s at %.1f (before %.1f)\n",
                  categoryName(category),
                  styleName(style),
                  static_cast<int>(seed),
                  model.parts[static_cast<std::size_t>(c.parts[0])].name.c_str(),
                  model.parts[static_cast<std::size_t>(c.parts[1])].name.c_str(),
                  c.angle,
                  c.angleBefore);
              }
            }
          }
          before += report.infeasibleBefore;
          after += report.infeasibleAfter;
          paper += paperReport.infeasibleAfter;
          paperBefore += paperReport.infeasibleBefore;
          hanging += report.rejectedHanging > 0 && report.movedParts.empty() ? 1 : 0;
          contacts += static_cast<int>(model.contacts.size());
          ++count;
        }
      }
      std::printf("%-9s %-6s %6d %8d %7d %7d %7d %5d/%-5d\n",
        categoryName(category),
        target == Material::Wood ? "wood" : "metal",
        count,
        contacts,
        before,
        after,
        hanging,
        paperBefore,
        paper);
      std::fflush(stdout);
      allBefore += before;
      allAfter += after;
      allRuns += count;
      allPaper += paper;
      allPaperBefore += paperBefore;
    }
  }
  std::printf("all: %d runs, %d infeasible contacts before the stage, %d after (goal: after at "
              "most a quarter of before); the paper's stage (its targets and choice, no kink "
              "sawn, laps judged): %d before, %d after; hanging: runs where every move found "
              "left a part hanging\n",
    allRuns,
    allBefore,
    allAfter,
    allPaperBefore,
    allPaper);
  return EXIT_SUCCESS;
}
