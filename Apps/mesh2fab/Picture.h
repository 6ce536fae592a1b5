// Offscreen pictures of a Mesh2Fab model, shared by the command line and the
// image-baseline tests.
#pragma once

#include "vtkSmartPointer.h"

#include <array>
#include <string>
#include <vector>

class vtkPolyData;
class vtkRenderWindow;
class vtkTable;

namespace mesh2fab
{

enum class ColorBy
{
  Part,     // one hue per part
  Material, // wood brown, metal grey, unknown pale
  Role,     // the cell array AssemblyRole: 0 in place (pale), 1 moving into place (orange)
};

struct PictureOptions
{
  ColorBy colorBy = ColorBy::Part;
  int upAxis = 2; // 0 x, 1 y, 2 z: the model's up direction, for the camera
  int width = 800;
  int height = 600;
  bool drawGraph = true;  // contact edges red, repetition edges blue
  double zoom = 1.0;      // camera zoom after fitting the model
  bool frontView = false; // nearly from the front (for rows of models) instead of three-quarter
  // Joint markers (joint forming's output 2: weld seams, fastener axes), drawn
  // as dark orange tubes when given.
  vtkPolyData* markers = nullptr;
  // The camera fitted to these bounds instead of the model's (the same view
  // for every step of an assembly), where given.
  const double* fitBounds = nullptr;
};

// A render window (offscreen) showing the model and, when given, its graph;
// `reuse`, where given, is cleared and used instead of a new window (many
// pictures from one window: one connection to the X server, not one each).
vtkSmartPointer<vtkRenderWindow> RenderModel(vtkPolyData* model,
  vtkPolyData* graph,
  const PictureOptions& options,
  vtkRenderWindow* reuse = nullptr);

// Whether an X display is available to render in (VTK needs one here),
// with what is wrong where it is not. The display is opened once, held for
// the process, and every window of this file draws in it.
bool CanRender(std::string* problem = nullptr);

// Renders and writes a PNG (in `reuse` where given); returns false with a
// message when it cannot.
bool WritePicture(vtkPolyData* model,
  vtkPolyData* graph,
  const PictureOptions& options,
  const std::string& fileName,
  std::string& error,
  vtkRenderWindow* reuse = nullptr);

// The assembly pictures of a formed model into `folder`: exploded.png (the
// exploded view, by material) and step_NN.png for every step of the
// assembly table (vtkMesh2FabWorkshopPlan's), the parts in place pale and the
// part of the step orange, drawn short of its place along the way it moves
// in. The files written (relative to `folder`) go to `files`; false with a
// message when it cannot render.
bool WriteAssemblyPictures(vtkPolyData* model,
  vtkPolyData* exploded,
  vtkTable* assembly,
  const PictureOptions& options,
  const std::string& folder,
  std::vector<std::string>& files,
  std::string& error);

// A bar chart of the wood-wood and metal-metal contact angle histograms of a
// trained database (feasibility per bin of `binWidth` degrees, 0 to 90), with
// the infeasibility threshold as a line; written as a PNG. Returns false with
// a message when it cannot.
bool WriteAngleHistograms(const std::array<std::vector<double>, 2>& histograms,
  double binWidth,
  double threshold,
  const std::string& title,
  const std::string& fileName,
  std::string& error);

} // namespace mesh2fab
