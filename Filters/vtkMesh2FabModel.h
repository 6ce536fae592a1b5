/**
 * @file   vtkMesh2FabModel.h
 * @brief  The one place that converts between vtkPolyData and the core model.
 *
 * Every Mesh2Fab filter reads its input with mesh2fab::ReadModel and writes its
 * output with mesh2fab::WriteModelArrays (geometry kept) or
 * mesh2fab::ToPolyData (new geometry), so that the arrays of
 * vtkMesh2FabArrayNames.h mean the same everywhere.
 */
#ifndef vtkMesh2FabModel_h
#define vtkMesh2FabModel_h

#include "Model.h"

#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkPolyData;

namespace mesh2fab
{

// A model read from a vtkPolyData, with the triangulated input it came from.
struct PolyDataModel
{
  Model model;
  // The input's polygons as triangles (other cells dropped), with all of the
  // input's point, cell and field data.
  vtkSmartPointer<vtkPolyData> triangles;
  // Part index of each cell of `triangles`.
  std::vector<int> cellPart;
  // Whether the input carried the arrays of part analysis.
  bool analysed = false;
};

// Reads parts from `input`: triangulates polygons and strips, groups the
// triangles by the PartId cell array (parts by face connectivity where there is
// none), and reads every per-part, per-contact and per-model array present.
// Returns false with a message for input that cannot be a model: no points, no
// polygons, NaN or infinite coordinates, a PartId array that is not integral,
// has the wrong length or negative values, per-part arrays of the wrong length.
bool ReadModel(vtkPolyData* input, PolyDataModel& result, std::string& error);

// Adds to `output` (whose cells are result.triangles' cells) the PartId and
// Material cell arrays and every field array of `model`.
void WriteModelArrays(const Model& model, const std::vector<int>& cellPart, vtkPolyData* output);

// A new vtkPolyData with the model's parts as geometry and all its arrays.
vtkSmartPointer<vtkPolyData> ToPolyData(const Model& model);

// The contact and repetition graphs as lines: part centres (points 0..N-1) to
// contact points, and centre to centre for repetitions, with the per-contact
// arrays as cell data.
vtkSmartPointer<vtkPolyData> ToGraph(const Model& model);

// Writes a stage's outputs: the input's triangles with the model's arrays on
// port 0, and the graphs on port 1.
void WriteStageOutputs(const PolyDataModel& result, vtkPolyData* output, vtkPolyData* graph);

} // namespace mesh2fab

#endif
