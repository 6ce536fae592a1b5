// A fuzz target for the OBJ part reader feeding part analysis: inputs mutated
// from a seed corpus (byte flips, OBJ tokens and extreme numbers inserted,
// ranges deleted, lines repeated) are parsed, and those that parse are
// analysed. Nothing may crash; an analysis that succeeds must give finite
// results. A failing input is written to crash-<n>.obj and the run fails.
//
//   FuzzObjParts [--seconds S] [--seed N] CORPUS_FILE_OR_FOLDER...
#include "ObjParts.h"
#include "PartAnalysis.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace mesh2fab;

namespace
{

const char* const tokens[] = { "v ",
  "f ",
  "o ",
  "g ",
  "vt ",
  "vn ",
  "#",
  "/",
  "//",
  "-",
  "-1",
  "0",
  "1",
  "2",
  "999999999",
  "-2147483648",
  "nan",
  "inf",
  "-inf",
  "1e308",
  "1e-308",
  "\n",
  " ",
  "\t",
  "\r\n",
  "f 1 1 1\n",
  "v 0 0 0\n",
  "f 1 2\n",
  "o \n",
  "\\\n" };

std::string mutate(std::string text, std::mt19937_64& random)
{
  std::uniform_int_distribution<int> count(1, 8);
  const int n = count(random);
  for (int m = 0; m < n; ++m)
  {
    const std::size_t size = text.size();
    std::uniform_int_distribution<std::size_t> at(0, size);
    switch (std::uniform_int_distribution<int>(0, 4)(random))
    {
      case 0: // flip a byte
        if (size > 0)
        {
          text[at(random) % size] ^= static_cast<char>(1 << (random() % 8));
        }
        break;
      case 1: // insert a token
        text.insert(at(random), tokens[random() % (sizeof tokens / sizeof tokens[0])]);
        break;
      case 2: // delete a range
        if (size > 0)
        {
          const std::size_t from = at(random) % size;
          text.erase(from, std::uniform_int_distribution<std::size_t>(1, 16)(random));
        }
        break;
      case 3: // repeat a line
      {
        const std::size_t from = text.rfind('\n', at(random));
        const std::size_t begin = from == std::string::npos ? 0 : from + 1;
        const std::size_t end = text.find('\n', begin);
        const std::string line =
          text.substr(begin, (end == std::string::npos ? text.size() : end + 1) - begin);
        text.insert(begin, line);
        break;
      }
      default: // replace a number by an extreme one
      {
        const std::size_t digit = text.find_first_of("0123456789", at(random));
        if (digit != std::string::npos)
        {
          const char* extreme[] = { "1e300", "-1e300", "nan", "0", "-0", "4294967297", "1e-300" };
          text.replace(digit, 1, extreme[random() % 7]);
        }
        break;
      }
    }
  }
  return text;
}

long parsed = 0, analysed = 0;

// Empty when the input behaves; what went wrong otherwise.
std::string check(const std::string& text)
{
  std::istringstream input(text);
  std::vector<Part> parts;
  Warnings warnings;
  if (!parseObjParts(input, "fuzz", parts, warnings).ok())
  {
    return std::string();
  }
  ++parsed;
  std::size_t faces = 0;
  for (const Part& part : parts)
  {
    faces += static_cast<std::size_t>(part.faces.rows());
    for (Eigen::Index f = 0; f < part.faces.rows(); ++f)
    {
      for (int k = 0; k < 3; ++k)
      {
        if (part.faces(f, k) < 0 || part.faces(f, k) >= part.vertices.rows())
        {
          return "a face index out of range after parsing";
        }
      }
    }
  }
  if (faces > 20000)
  {
    return std::string();
  }
  Model model;
  model.parts = std::move(parts);
  PartAnalysisOptions options;
  options.thicknessSamples = 50;
  options.repetitionSamples = 50;
  options.maxContactSamples = 2000;
  options.threads = 1;
  if (!analyzeModel(model, options, warnings).ok())
  {
    return std::string();
  }
  ++analysed;
  if (!std::isfinite(model.scale))
  {
    return "a non-finite model scale";
  }
  for (const Part& part : model.parts)
  {
    if (!part.box.extent.allFinite() || !part.box.center.allFinite() ||
      !std::isfinite(part.thickness) || !std::isfinite(part.areaRatio))
    {
      return "a non-finite part analysis for '" + part.name + "'";
    }
  }
  for (const Contact& contact : model.contacts)
  {
    if (!contact.point.allFinite() ||
      (!std::isnan(contact.angle) && !(contact.angle >= 0.0 && contact.angle <= 90.0)))
    {
      return "a contact with a non-finite point or an angle out of [0, 90]";
    }
  }
  return std::string();
}

} // namespace

int main(int argc, char* argv[])
{
  double seconds = 10.0;
  std::uint64_t seed = 1;
  std::vector<std::string> corpus;
  for (int a = 1; a < argc; ++a)
  {
    if (std::strcmp(argv[a], "--seconds") == 0 && a + 1 < argc)
    {
      seconds = std::atof(argv[++a]);
    }
    else if (std::strcmp(argv[a], "--seed") == 0 && a + 1 < argc)
    {
      seed = std::strtoull(argv[++a], nullptr, 10);
    }
    else if (std::filesystem::is_directory(argv[a]))
    {
      for (const auto& entry : std::filesystem::directory_iterator(argv[a]))
      {
        corpus.push_back(entry.path().string());
      }
    }
    else
    {
      corpus.push_back(argv[a]);
    }
  }
  std::vector<std::string> seeds;
  for (const auto& file : corpus)
  {
    std::ifstream in(file, std::ios::binary);
    seeds.emplace_back((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
  if (seeds.empty())
  {
    std::fprintf(stderr, "usage: FuzzObjParts [--seconds S] [--seed N] CORPUS...\n");
    return 2;
  }
  std::mt19937_64 random(seed);
  const auto start = std::chrono::steady_clock::now();
  long runs = 0;
  // The seeds as they are first, then mutants until the time is up.
  for (const auto& text : seeds)
  {
    const std::string problem = check(text);
    if (!problem.empty())
    {
      std::fprintf(stderr, "a seed input fails: %s\n", problem.c_str());
      return 1;
    }
  }
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < seconds)
  {
    const std::string text = mutate(seeds[random() % seeds.size()], random);
    const std::string problem = check(text);
    ++runs;
    if (!problem.empty())
    {
      const std::string file = "crash-" + std::to_string(runs) + ".obj";
      std::ofstream(file, std::ios::binary) << text;
      std::fprintf(stderr, "input %ld: %s (written to %s)\n", runs, problem.c_str(), file.c_str());
      return 1;
    }
  }
  std::printf("FuzzObjParts: %ld mutated inputs in %.1f s from %zu seeds (%ld parsed, %ld "
              "analysed), no failure\n",
    runs,
    seconds,
    seeds.size(),
    parsed,
    analysed);
  return 0;
}
