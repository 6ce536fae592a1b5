// Part analysis of a 27-part armchair at about 10k, 100k and 1M triangles.
// Prints seconds (best of a few runs) and how the time grows with the triangle
// count (the exponent b of time ~ triangles^b between successive sizes).
#include "BenchmarkModels.h"
#include "PartAnalysis.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

int main(int argc, char* argv[])
{
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  struct Size
  {
    int segments;
    int levels;
    int runs;
  };
  const Size sizes[] = { { 96, 0, 5 }, { 256, 1, 3 }, { 144, 3, 1 } };
  std::printf("Part analysis of a 27-part armchair (paper defaults: 1000 thickness samples)\n");
  std::printf("%10s %6s %9s %9s %11s %8s\n",
    "triangles",
    "parts",
    "contacts",
    "repeats",
    "seconds",
    "growth");
  double previousTime = 0.0;
  double previousTriangles = 0.0;
  for (const Size& size : sizes)
  {
    if (quick && size.levels > 1)
    {
      break;
    }
    double best = 1e300;
    mesh2fab::Model model;
    for (int run = 0; run < size.runs; ++run)
    {
      model = mesh2fab::benchmark::makeArmchair(size.segments, size.levels);
      mesh2fab::Warnings warnings;
      const auto start = std::chrono::steady_clock::now();
      const mesh2fab::Status status =
        mesh2fab::analyzeModel(model, mesh2fab::PartAnalysisOptions(), warnings);
      const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (!status)
      {
        std::fprintf(stderr, "analysis failed: %s\n", status.message().c_str());
        return EXIT_FAILURE;
      }
      best = std::min(best, seconds);
    }
    const double triangles = static_cast<double>(model.numberOfTriangles());
    char growth[32] = "";
    if (previousTime > 0.0)
    {
      std::snprintf(growth,
        sizeof growth,
        "%.2f",
        std::log(best / previousTime) / std::log(triangles / previousTriangles));
    }
    std::printf("%10.0f %6d %9zu %9zu %11.4f %8s\n",
      triangles,
      model.numberOfParts(),
      model.contacts.size(),
      model.repetitions.size(),
      best,
      growth);
    previousTime = best;
    previousTriangles = triangles;
  }
  std::printf("goal: 27 parts, ~100k triangles in under 0.3 s\n");
  return EXIT_SUCCESS;
}
