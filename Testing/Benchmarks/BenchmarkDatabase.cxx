// Generating and training the default database and its 10x and 100x copies:
// seconds and peak memory for each step.
//
//   BenchmarkDatabase [largest scale: 1, 10 or 100 (default 10)]
#include "Furniture.h"
#include "PartAnalysis.h"
#include "Training.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sys/resource.h>

namespace
{
double peakMegabytes()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0; // kilobytes on Linux
}

double since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
} // namespace

int main(int argc, char* argv[])
{
  const int largest = argc > 1 ? std::atoi(argv[1]) : 10;
  std::printf("%6s %7s %8s %9s %12s %10s %12s %10s\n",
    "scale",
    "models",
    "parts",
    "contacts",
    "generate s",
    "train s",
    "s per model",
    "peak MB");
  for (int scale : { 1, 10, 100 })
  {
    if (scale > largest)
    {
      break;
    }
    const auto recipe = mesh2fab::defaultDatabaseRecipe(2014, scale);
    std::vector<mesh2fab::Model> models;
    models.reserve(recipe.size());
    std::size_t parts = 0, contacts = 0;
    auto start = std::chrono::steady_clock::now();
    for (const auto& entry : recipe)
    {
      mesh2fab::FurnitureOptions options;
      options.category = entry.category;
      options.style = entry.style;
      options.seed = entry.seed;
      mesh2fab::Model model;
      mesh2fab::Warnings warnings;
      if (!mesh2fab::generateFurniture(options, model) ||
        !mesh2fab::analyzeModel(model, mesh2fab::PartAnalysisOptions(), warnings))
      {
        std::fprintf(
          stderr, "generation failed at seed %llu\n", static_cast<unsigned long long>(entry.seed));
        return EXIT_FAILURE;
      }
      parts += model.parts.size();
      contacts += model.contacts.size();
      models.push_back(std::move(model));
    }
    const double generate = since(start);
    start = std::chrono::steady_clock::now();
    mesh2fab::TrainedDatabase trained;
    mesh2fab::Warnings warnings;
    if (!mesh2fab::trainDatabase(models, mesh2fab::TrainingOptions(), trained, warnings))
    {
      std::fprintf(stderr, "training failed\n");
      return EXIT_FAILURE;
    }
    const double train = since(start);
    std::printf("%6d %7zu %8zu %9zu %12.2f %10.3f %12.4f %10.0f\n",
      scale,
      models.size(),
      parts,
      contacts,
      generate,
      train,
      generate / models.size(),
      peakMegabytes());
    std::fflush(stdout);
  }
  return EXIT_SUCCESS;
}
