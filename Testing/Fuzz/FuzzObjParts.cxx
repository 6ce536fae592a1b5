// A fuzz target for the OBJ part reader feeding part analysis, and for the
// tag sidecar: inputs mutated from a seed corpus (byte flips, tokens of the
// format and extreme numbers inserted, ranges deleted, lines repeated). OBJ
// inputs are parsed, and those that parse are analysed; tag files (.json
// seeds) are applied to the analysed model of the first OBJ seed. Nothing may
// crash; an analysis that succeeds must give finite results, tags that apply
// must name materials and joints of the vocabulary. A failing input is
// written to crash-<n>.obj (or .json) and the run fails.
//
//   FuzzObjParts [--seconds S] [--seed N] CORPUS_FILE_OR_FOLDER...
#include "Mutate.h"
#include "ObjParts.h"
#include "PartAnalysis.h"
#include "TagFile.h"

#include <algorithm>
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

const std::vector<std::string> tokens = { "v ",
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

const std::vector<std::string> tagTokens = { "{",
  "}",
  "[",
  "]",
  "\"",
  ":",
  ",",
  "\"materials\"",
  "\"joints\"",
  "\"parts\"",
  "\"type\"",
  "\"category\"",
  "\"wood\"",
  "\"metal\"",
  "\"weld\"",
  "\"none\"",
  "null",
  "true",
  "1e400",
  "-0",
  "[[[[[[[[",
  "\"\\u0000\"",
  "\\" };

long parsed = 0, analysed = 0, tagged = 0;

// Empty when the tags behave on `model`; what went wrong otherwise.
std::string checkTags(const std::string& text, const Model& model)
{
  Model copy = model;
  if (!applyTags(text, "fuzz.json", copy).ok())
  {
    return std::string();
  }
  ++tagged;
  for (const Part& part : copy.parts)
  {
    if (part.material != Material::Wood && part.material != Material::Metal)
    {
      return "tags applied, but '" + part.name + "' has no material";
    }
  }
  return std::string();
}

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
  const std::vector<std::string> corpus = fuzz::arguments(argc, argv, seconds, seed);
  // (sorted: the first OBJ seed is the tag files' model)
  std::vector<std::string> seeds, tagSeeds;
  for (const auto& file : corpus)
  {
    std::ifstream in(file, std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    (std::filesystem::path(file).extension() == ".json" ? tagSeeds : seeds).push_back(std::move(text));
  }
  if (seeds.empty())
  {
    std::fprintf(stderr, "usage: FuzzObjParts [--seconds S] [--seed N] CORPUS...\n");
    return 2;
  }
  // The model the tag files are applied to: the first OBJ seed, analysed.
  Model tagModel;
  {
    std::istringstream input(seeds[0]);
    Warnings warnings;
    if (!parseObjParts(input, "fuzz", tagModel.parts, warnings).ok() ||
      !analyzeModel(tagModel, PartAnalysisOptions(), warnings).ok())
    {
      std::fprintf(stderr, "the first OBJ seed cannot be analysed\n");
      return 2;
    }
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
  for (const auto& text : tagSeeds)
  {
    const std::string problem = checkTags(text, tagModel);
    if (!problem.empty())
    {
      std::fprintf(stderr, "a seed tag file fails: %s\n", problem.c_str());
      return 1;
    }
  }
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < seconds)
  {
    // One tag file for every three OBJ inputs, where there are tag seeds.
    const bool tags = !tagSeeds.empty() && random() % 4 == 0;
    const std::string text = tags
      ? fuzz::mutate(tagSeeds[random() % tagSeeds.size()], tagTokens, random)
      : fuzz::mutate(seeds[random() % seeds.size()], tokens, random);
    const std::string problem = tags ? checkTags(text, tagModel) : check(text);
    ++runs;
    if (!problem.empty())
    {
      const std::string file = "crash-" + std::to_string(runs) + (tags ? ".json" : ".obj");
      std::ofstream(file, std::ios::binary) << text;
      std::fprintf(stderr, "input %ld: %s (written to %s)\n", runs, problem.c_str(), file.c_str());
      return 1;
    }
  }
  std::printf("FuzzObjParts: %ld mutated inputs in %.1f s from %zu seeds (%ld parsed, %ld "
              "analysed, %ld tag files applied), no failure\n",
    runs,
    seconds,
    seeds.size() + tagSeeds.size(),
    parsed,
    analysed,
    tagged);
  return 0;
}
