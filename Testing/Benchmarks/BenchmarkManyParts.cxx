// Many parts: part analysis and reform of a model of N loose triangles (one
// part each, scattered in a metre cube, about 2 cm across: the worst case of
// an STL exported without its groups), for N = 1,000, 10,000 and 100,000.
// Prints the seconds of each stage and how they grow with N (the exponent b
// of time ~ N^b between successive sizes: 1 is linear). Reform is run up to
// `--reform-limit` parts (default 10,000).
//
//   BenchmarkManyParts [--quick] [--reform-limit N]
#include "BenchmarkModels.h"
#include "PartAnalysis.h"
#include "Reform.h"
#include "Training.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>

using namespace mesh2fab;

namespace
{
using Clock = std::chrono::steady_clock;
double since(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

Model looseTriangles(int n)
{
  std::mt19937_64 generator(1);
  std::uniform_real_distribution<double> at(0.0, 1.0), jitter(-0.01, 0.01);
  Model model;
  model.parts.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
  {
    Part& part = model.parts[static_cast<std::size_t>(i)];
    part.name = "triangle " + std::to_string(i);
    const Eigen::Vector3d c(at(generator), at(generator), at(generator));
    part.vertices.resize(3, 3);
    for (int k = 0; k < 3; ++k)
    {
      part.vertices.row(k) = (c + Eigen::Vector3d(jitter(generator), jitter(generator), jitter(generator))).transpose();
    }
    part.faces.resize(1, 3);
    part.faces << 0, 1, 2;
  }
  return model;
}

std::string growth(double previous, double now, double previousN, double n)
{
  if (!(previous > 0.0) || !(now > 0.0))
  {
    return "";
  }
  char text[32];
  std::snprintf(text, sizeof(text), "N^%.2f", std::log(now / previous) / std::log(n / previousN));
  return text;
}
} // namespace

int main(int argc, char* argv[])
{
  bool quick = false;
  int reformLimit = 10000;
  for (int a = 1; a < argc; ++a)
  {
    if (std::strcmp(argv[a], "--quick") == 0)
    {
      quick = true;
    }
    else if (std::strcmp(argv[a], "--reform-limit") == 0 && a + 1 < argc)
    {
      reformLimit = std::atoi(argv[++a]);
    }
  }
  const std::vector<Model> database = benchmark::defaultDatabaseModels();
  TrainedDatabase trained;
  Warnings ignored;
  if (!trainDatabase(database, TrainingOptions(), trained, ignored))
  {
    std::fprintf(stderr, "training failed\n");
    return EXIT_FAILURE;
  }
  std::printf("Many loose triangles, one part each (default database of %d models)\n",
    trained.numberOfModels);
  std::printf("%8s %9s %12s %9s %12s %9s\n", "parts", "contacts", "analysis s", "growth", "reform s",
    "growth");
  double previousN = 0.0, previousAnalysis = 0.0, previousReform = 0.0;
  for (int n : { 1000, 10000, 100000 })
  {
    if (quick && n > 1000)
    {
      break;
    }
    Model model = looseTriangles(n);
    Warnings warnings;
    auto start = Clock::now();
    const Status analysed = analyzeModel(model, PartAnalysisOptions(), warnings);
    const double analysis = since(start);
    if (!analysed)
    {
      std::fprintf(stderr, "analysis of %d parts failed: %s\n", n, analysed.message().c_str());
      return EXIT_FAILURE;
    }
    double reform = 0.0;
    std::string reformText = "not run";
    if (n <= reformLimit)
    {
      ReformReport report;
      start = Clock::now();
      const Status reformed = reformModel(model,
        std::vector<Material>(model.parts.size(), Material::Wood),
        database,
        trained,
        ReformOptions(),
        report,
        warnings);
      reform = since(start);
      if (!reformed)
      {
        std::fprintf(stderr, "reform of %d parts failed: %s\n", n, reformed.message().c_str());
        return EXIT_FAILURE;
      }
      char text[32];
      std::snprintf(text, sizeof(text), "%.2f", reform);
      reformText = text;
    }
    std::printf("%8d %9zu %12.2f %9s %12s %9s\n", n, model.contacts.size(), analysis,
      growth(previousAnalysis, analysis, previousN, n).c_str(), reformText.c_str(),
      growth(previousReform, reform, previousN, n).c_str());
    std::fflush(stdout);
    previousN = n;
    previousAnalysis = analysis;
    previousReform = reform;
  }
  return EXIT_SUCCESS;
}
