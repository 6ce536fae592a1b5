// The whole pipeline on a 27-part chair with the default database, stage by
// stage, beside the paper's figures (material suggestion 4.6 s, reform 15.3 s,
// joint inference 3.9 s; goal: under 1 s from file to written outputs).
//
// The chair is written as an OBJ and read back (the reader's work), then
// analysed, its materials suggested, reformed to metal, its angles optimized,
// its joints inferred and formed, and its cut list, OBJ and STL files written.
// The database is trained once beforehand (the filters cache the training).
// With the path of the mesh2fab command line as argument, the chair and the
// project's STEFAN chair (Data/ikea/chair_stefan) are also run as new
// processes, as a user runs them: `mesh2fab analyze` and `mesh2fab reform
// --to metal` (no picture, with and without the workshop plan), seven times
// each, and the median wall times printed with reform's over analyze's
// (the goal: reform under 1 s, at most 3 times analyze).
//
//   BenchmarkPipeline [path/to/mesh2fab]
#include "AngleOptimization.h"
#include "BenchmarkModels.h"
#include "Fabrication.h"
#include "JointForming.h"
#include "JointInference.h"
#include "MaterialSuggestion.h"
#include "ObjParts.h"
#include "PartAnalysis.h"
#include "Reform.h"
#include "Training.h"
#include "Workshop.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

using namespace mesh2fab;

namespace
{
using Clock = std::chrono::steady_clock;
double since(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}
void check(const Status& status, const char* stage)
{
  if (!status)
  {
    std::fprintf(stderr, "%s failed: %s\n", stage, status.message().c_str());
    std::exit(EXIT_FAILURE);
  }
}
} // namespace

int main(int argc, char* argv[])
{
  const std::vector<Model> models = benchmark::defaultDatabaseModels();
  Warnings warnings;
  TrainedDatabase trained;
  const auto trainStart = Clock::now();
  check(trainDatabase(models, TrainingOptions(), trained, warnings), "training");
  const double training = since(trainStart);

  const std::filesystem::path folder =
    std::filesystem::temp_directory_path() / "mesh2fab-benchmark-pipeline";
  std::filesystem::create_directories(folder / "parts");
  const std::string input = (folder / "armchair.obj").string();
  Model chair = benchmark::makeArmchair(32, 0);
  check(writeObjParts(input, chair.parts), "writing the input");

  struct Stage
  {
    const char* name;
    double seconds;
    const char* paper;
  };
  std::vector<Stage> stages;
  const auto total = Clock::now();
  auto start = Clock::now();
  Model model;
  check(readObjParts(input, model.parts, warnings), "reading");
  stages.push_back({ "read OBJ", since(start), "" });
  start = Clock::now();
  check(analyzeModel(model, PartAnalysisOptions(), warnings), "part analysis");
  stages.push_back({ "part analysis", since(start), "" });
  start = Clock::now();
  check(suggestMaterials(model,
          trained,
          std::vector<Material>(model.parts.size(), Material::Unknown),
          MaterialSuggestionOptions(),
          warnings),
    "material suggestion");
  stages.push_back({ "material suggestion", since(start), "4.6 s" });
  start = Clock::now();
  ReformReport reformReport;
  check(reformModel(model,
          std::vector<Material>(model.parts.size(), Material::Metal),
          models,
          trained,
          ReformOptions(),
          reformReport,
          warnings),
    "reform");
  stages.push_back({ "reform to metal", since(start), "15.3 s" });
  start = Clock::now();
  AngleOptimizationReport angleReport;
  check(optimizeAngles(model, trained, AngleOptimizationOptions(), angleReport, warnings),
    "angle optimization");
  stages.push_back({ "angle optimization", since(start), "" });
  start = Clock::now();
  check(inferJoints(model, trained, JointInferenceOptions(), warnings), "joint inference");
  stages.push_back({ "joint inference", since(start), "3.9 s" });
  start = Clock::now();
  JointFormingReport formingReport;
  check(formJoints(model, JointFormingOptions(), formingReport, warnings), "joint forming");
  stages.push_back({ "joint forming", since(start), "" });
  start = Clock::now();
  const auto cuts = cutList(model);
  const auto joints = jointList(model, FabricationOptions());
  std::ofstream(folder / "cutlist.txt") << cuts.size() << " rows, " << joints.size() << " joints\n";
  check(writeObjParts((folder / "model.obj").string(), model.parts), "writing the OBJ");
  for (std::size_t p = 0; p < model.parts.size(); ++p)
  {
    check(writeStlPart((folder / "parts" / (fileSafeName(model.parts[p].name) + ".stl")).string(),
            model.parts[p]),
      "writing an STL");
  }
  stages.push_back({ "specification and files", since(start), "" });
  start = Clock::now();
  WorkshopOptions workshopOptions;
  workshopOptions.millimetresPerUnit = 1000.0;
  WorkshopPlan plan;
  check(planWorkshop(model, defaultCatalogue(), workshopOptions, plan, warnings), "workshop plan");
  std::vector<std::string> names;
  for (const Part& part : model.parts)
  {
    names.push_back(part.name);
  }
  check(drawCuttingDiagrams(plan, names, (folder / "cutting.svg").string(), (folder / "cutting.pdf").string()),
    "cutting diagrams");
  const double workshop = since(start);
  stages.push_back({ "workshop plan, diagrams", workshop, "" });
  const double all = since(total);

  std::printf("Whole pipeline on a %zu-part armchair (%zu triangles in, %zu contacts), default "
              "database of %d models (trained once beforehand in %.2f s)\n",
    model.parts.size(),
    chair.numberOfTriangles(),
    model.contacts.size(),
    trained.numberOfModels,
    training);
  std::printf("%-26s %10s %10s\n", "stage", "seconds", "paper");
  for (const Stage& stage : stages)
  {
    std::printf("%-26s %10.4f %10s\n", stage.name, stage.seconds, stage.paper);
  }
  std::printf("%-26s %10.4f %10s   (goal: under 1 s)\n", "file to written outputs", all, "23.8 s");
  std::printf("workshop: %.4f s (goal: the whole package under 2 s): %zu sheets, %zu lengths, %.1f kg, "
              "%.0f %s to buy, tipping angle %.1f degrees (up %.0f %.0f %.0f, centre of mass %.0f mm high, %zu support points); "
              "assembly %s in %zu steps\n",
    workshop,
    plan.sheets.size(),
    plan.bars.size(),
    plan.mass,
    plan.boughtCost,
    plan.currency.c_str(),
    plan.stability.tippingAngle, plan.stability.up.x(), plan.stability.up.y(), plan.stability.up.z(),
    plan.stability.height, plan.stability.support.size(), plan.assembly.complete ? "complete" : "blocked",
    plan.assembly.steps.size());
  std::printf("(%d joints formed, %zu cut list rows, %d infeasible angles before, %d after)\n",
    formingReport.formed,
    cuts.size(),
    angleReport.infeasibleBefore,
    angleReport.infeasibleAfter);

  if (argc > 1)
  {
    // The median of seven runs of a command (its output thrown away).
    auto median = [](const std::string& command) {
      std::vector<double> times;
      for (int run = 0; run < 7; ++run)
      {
        const auto begin = Clock::now();
        if (std::system((command + " > /dev/null 2>&1").c_str()) != 0)
        {
          std::fprintf(stderr, "failed: %s\n", command.c_str());
          std::exit(EXIT_FAILURE);
        }
        times.push_back(since(begin));
      }
      std::sort(times.begin(), times.end());
      return times[times.size() / 2];
    };
    // Paths quoted for the shell (a folder may hold spaces).
    auto quoted = [](const std::string& path) { return "'" + path + "'"; };
    const std::string tool = quoted(argv[1]);
    const std::string out = quoted((folder / "cli").string());
    std::printf("\nnew processes (median of 7 wall times; VTK start-up, the database's models and "
                "training loaded from the disk cache):\n");
    std::printf("%-28s %10s %10s %10s %8s\n", "model", "analyze", "reform", "+workshop", "ratio");
    for (const auto& [name, path] : { std::pair<std::string, std::string>{ "27-part armchair", input },
           { "STEFAN chair (6 parts)", std::string(MESH2FAB_DATA_DIR) + "/ikea/chair_stefan" } })
    {
      const double analyze = median(tool + " analyze " + quoted(path) + " --no-picture --overwrite --out " + out);
      const double reform =
        median(tool + " reform " + quoted(path) + " --to metal --no-picture --no-workshop --overwrite --out " + out);
      const double workshop = median(tool + " reform " + quoted(path) + " --to metal --no-picture --overwrite --out " + out);
      std::printf("%-28s %9.3fs %9.3fs %9.3fs %7.1fx\n", name.c_str(), analyze, reform, workshop, reform / analyze);
    }
    std::printf("(goal: reform under 1 s, at most 3x analyze)\n");
  }
  return EXIT_SUCCESS;
}
