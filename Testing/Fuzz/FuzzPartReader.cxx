// A fuzz target for the part reader on the formats VTK's readers parse (PLY,
// STL, VTP): inputs mutated from a seed corpus are written to a file of the
// seed's extension and read by vtkMesh2FabPartReader, and those it reads are
// analysed by vtkMesh2FabPartAnalysis. Nothing may crash; a model that is
// read must have finite points and valid point ids, an analysis that succeeds
// finite part boxes. A failing input is written to crash-<n>.<ext> and the run
// fails.
//
//   FuzzPartReader [--seconds S] [--seed N] CORPUS_FILE_OR_FOLDER...
#include "Mutate.h"

#include "vtkMesh2FabArrayNames.h"
#include "vtkMesh2FabPartAnalysis.h"
#include "vtkMesh2FabPartReader.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace
{

const std::vector<std::string> tokens = { "ply\n",
  "format ascii 1.0\n",
  "format binary_little_endian 1.0\n",
  "format binary_big_endian 1.0\n",
  "element vertex ",
  "element face ",
  "property float x\n",
  "property list uchar int vertex_indices\n",
  "end_header\n",
  "solid ",
  "facet normal 0 0 1\n",
  "outer loop\n",
  "vertex ",
  "endloop\n",
  "endfacet\n",
  "endsolid\n",
  "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">",
  "</DataArray>",
  "NumberOfPoints=\"",
  "NumberOfPolys=\"",
  "<Piece ",
  "</Piece>",
  "PartId",
  "\"",
  "<",
  ">",
  "-1",
  "0",
  "3",
  "2147483647",
  "-2147483648",
  "4294967295",
  "2000000000",
  "nan",
  "inf",
  "1e308",
  std::string("\0\0\0\0", 4),
  std::string("\xff\xff\xff\xff", 4),
  "\n",
  " " };

long modelsRead = 0, analysed = 0;

// Empty when the input behaves; what went wrong otherwise.
std::string check(const std::string& file)
{
  vtkNew<vtkMesh2FabPartReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  auto* model = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!model || model->GetNumberOfCells() == 0)
  {
    return std::string();
  }
  ++modelsRead;
  const vtkIdType points = model->GetNumberOfPoints();
  for (vtkIdType p = 0; p < points; ++p)
  {
    double x[3];
    model->GetPoint(p, x);
    if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
    {
      return "a model read with a non-finite point";
    }
  }
  auto cells = vtk::TakeSmartPointer(model->GetPolys()->NewIterator());
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell())
  {
    vtkIdType size = 0;
    const vtkIdType* ids = nullptr;
    cells->GetCurrentCell(size, ids);
    for (vtkIdType k = 0; k < size; ++k)
    {
      if (ids[k] < 0 || ids[k] >= points)
      {
        return "a model read with a point id out of range";
      }
    }
  }
  if (model->GetNumberOfCells() > 20000)
  {
    return std::string();
  }
  vtkNew<vtkMesh2FabPartAnalysis> analysis;
  analysis->SetInputData(model);
  analysis->SetThicknessSamples(50);
  analysis->Update();
  auto* result = vtkPolyData::SafeDownCast(analysis->GetOutputDataObject(0));
  vtkDataArray* extent =
    result ? result->GetFieldData()->GetArray(mesh2fab::arrays::PartOBBExtent) : nullptr;
  if (!extent)
  {
    return std::string();
  }
  ++analysed;
  for (vtkIdType p = 0; p < extent->GetNumberOfTuples(); ++p)
  {
    for (int k = 0; k < extent->GetNumberOfComponents(); ++k)
    {
      if (!std::isfinite(extent->GetComponent(p, k)))
      {
        return "a non-finite part box after analysis";
      }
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
  std::vector<std::pair<std::string, std::string>> seeds; // (extension, content)
  for (const auto& file : corpus)
  {
    std::ifstream in(file, std::ios::binary);
    seeds.emplace_back(std::filesystem::path(file).extension().string(),
      std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()));
  }
  if (seeds.empty())
  {
    std::fprintf(stderr, "usage: FuzzPartReader [--seconds S] [--seed N] CORPUS...\n");
    return 2;
  }
  // The readers' errors and warnings are expected: they are not printed.
  vtkObject::GlobalWarningDisplayOff();
  std::string pattern =
    (std::filesystem::temp_directory_path() / "mesh2fab-fuzz-XXXXXX").string();
  if (!mkdtemp(&pattern[0]))
  {
    std::fprintf(stderr, "cannot make a temporary folder\n");
    return 2;
  }
  const std::filesystem::path folder(pattern);
  std::mt19937_64 random(seed);
  const auto start = std::chrono::steady_clock::now();
  long runs = 0;
  int status = 0;
  for (std::size_t s = 0; status == 0; ++runs)
  {
    const bool original = s < seeds.size();
    if (!original &&
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >= seconds)
    {
      break;
    }
    const auto& [extension, content] = seeds[original ? s++ : random() % seeds.size()];
    const std::string text = original ? content : fuzz::mutate(content, tokens, random);
    const std::string file = (folder / ("input" + extension)).string();
    std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
    const std::string problem = check(file);
    if (!problem.empty())
    {
      const std::string kept = "crash-" + std::to_string(runs) + extension;
      std::ofstream(kept, std::ios::binary) << text;
      std::fprintf(stderr, "%s %ld: %s (written to %s)\n", original ? "seed" : "input", runs,
        problem.c_str(), kept.c_str());
      status = 1;
    }
  }
  std::filesystem::remove_all(folder);
  if (status == 0)
  {
    std::printf("FuzzPartReader: %ld inputs in %.1f s from %zu seeds (%ld read, %ld analysed), "
                "no failure\n",
      runs,
      seconds,
      seeds.size(),
      modelsRead,
      analysed);
  }
  return status;
}
