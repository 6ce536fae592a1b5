#include "Picture.h"

#include "vtkMesh2FabArrayNames.h"

#include "vtkActor.h"
#include "vtkAxis.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkIdList.h"
#include "vtkIntArray.h"
#include "vtkPoints.h"
#include "vtkChartLegend.h"
#include "vtkChartXY.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkDoubleArray.h"
#include "vtkPen.h"
#include "vtkPlot.h"
#include "vtkTable.h"
#include "vtkTextProperty.h"
#include "vtkDataArray.h"
#include "vtkGeometryFilter.h"
#include "vtkLookupTable.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkThreshold.h"
#include "vtkTubeFilter.h"
#include "vtkWindowToImageFilter.h"

#include <X11/Xlib.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace mesh2fab
{

namespace
{
// Tubes along the graph edges of one kind (0 contact, 1 repetition).
vtkSmartPointer<vtkActor> graphActor(vtkPolyData* graph,
  int kind,
  double radius,
  const double color[3])
{
  vtkNew<vtkThreshold> select;
  select->SetInputData(graph);
  select->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, arrays::GraphEdgeKind);
  select->SetLowerThreshold(kind - 0.5);
  select->SetUpperThreshold(kind + 0.5);
  select->SetThresholdFunction(vtkThreshold::THRESHOLD_BETWEEN);
  vtkNew<vtkGeometryFilter> surface;
  surface->SetInputConnection(select->GetOutputPort());
  vtkNew<vtkTubeFilter> tubes;
  tubes->SetInputConnection(surface->GetOutputPort());
  tubes->SetRadius(radius);
  tubes->SetNumberOfSides(10);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(tubes->GetOutputPort());
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(color[0], color[1], color[2]);
  return actor;
}
// The X display every picture is drawn in: opened once for the process and
// held open to its end. An X server that resets when its last client
// leaves (xvfb-run without -noreset, as two runs share it) cannot then reset
// between two pictures or while VTK connects, which made VTK abort the
// process; and a display that does not answer (tried for two seconds) is
// said, where VTK would abort.
struct SharedDisplay
{
  Display* display = nullptr;
  std::string problem;
  SharedDisplay()
  {
    const char* name = std::getenv("DISPLAY");
    if (!name || !*name)
    {
      problem = "no X display to render in (DISPLAY is not set); run under xvfb-run -a";
      return;
    }
    for (int attempt = 0; attempt < 20 && !display; ++attempt)
    {
      display = XOpenDisplay(name);
      if (!display)
      {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
    }
    if (!display)
    {
      problem = std::string("cannot connect to the X display '") + name + "' (tried for 2 s)";
    }
  }
  ~SharedDisplay()
  {
    if (display)
    {
      XCloseDisplay(display);
    }
  }
  SharedDisplay(const SharedDisplay&) = delete;
  SharedDisplay& operator=(const SharedDisplay&) = delete;
};

SharedDisplay& sharedDisplay()
{
  static SharedDisplay shared;
  return shared;
}

// A new offscreen window on the shared display.
void useSharedDisplay(vtkRenderWindow* window)
{
  if (Display* display = sharedDisplay().display)
  {
    window->SetDisplayId(display);
  }
}
} // namespace

bool CanRender(std::string* problem)
{
  const SharedDisplay& shared = sharedDisplay();
  if (problem)
  {
    *problem = shared.problem;
  }
  return shared.display != nullptr;
}

vtkSmartPointer<vtkRenderWindow> RenderModel(vtkPolyData* model,
  vtkPolyData* graph,
  const PictureOptions& options,
  vtkRenderWindow* reuse)
{
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);

  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(model);
  normals->SplittingOn();
  normals->SetFeatureAngle(40.0);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(normals->GetOutputPort());
  vtkNew<vtkLookupTable> colors;
  if (options.colorBy == ColorBy::Role)
  {
    colors->SetNumberOfTableValues(2);
    colors->SetTableValue(0, 0.80, 0.78, 0.74);
    colors->SetTableValue(1, 0.95, 0.50, 0.10);
    colors->SetTableRange(0, 1);
    mapper->SelectColorArray("AssemblyRole");
    mapper->SetScalarRange(0, 1);
  }
  else if (options.colorBy == ColorBy::Material)
  {
    colors->SetNumberOfTableValues(3);
    colors->SetTableValue(0, 0.85, 0.85, 0.80);
    colors->SetTableValue(1, 0.72, 0.50, 0.28); // wood
    colors->SetTableValue(2, 0.55, 0.60, 0.66); // metal
    colors->SetTableRange(0, 2);
    mapper->SelectColorArray(arrays::Material);
    mapper->SetScalarRange(0, 2);
  }
  else
  {
    vtkDataArray* ids = model->GetCellData()->GetArray(arrays::PartId);
    const int parts = ids ? static_cast<int>(ids->GetRange()[1]) + 1 : 1;
    colors->SetNumberOfTableValues(parts);
    for (int p = 0; p < parts; ++p)
    {
      // Golden-ratio hues: neighbouring ids get distant colours.
      const double hue = std::fmod(0.11 + 0.618033988749895 * p, 1.0);
      double rgb[3];
      vtkMath::HSVToRGB(hue, 0.55, 0.95, rgb, rgb + 1, rgb + 2);
      colors->SetTableValue(p, rgb[0], rgb[1], rgb[2]);
    }
    colors->SetTableRange(0, parts - 1);
    mapper->SelectColorArray(arrays::PartId);
    mapper->SetScalarRange(0, parts - 1);
  }
  mapper->SetLookupTable(colors);
  mapper->SetScalarModeToUseCellFieldData();
  mapper->ScalarVisibilityOn();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  if (options.drawGraph && graph && graph->GetNumberOfCells() > 0)
  {
    actor->GetProperty()->SetOpacity(0.55);
  }
  renderer->AddActor(actor);

  double bounds[6];
  model->GetBounds(bounds);
  if (options.fitBounds)
  {
    std::copy(options.fitBounds, options.fitBounds + 6, bounds);
  }
  const double diagonal = std::sqrt(std::pow(bounds[1] - bounds[0], 2) +
    std::pow(bounds[3] - bounds[2], 2) + std::pow(bounds[5] - bounds[4], 2));
  if (options.drawGraph && graph && graph->GetNumberOfCells() > 0)
  {
    const double red[3] = { 0.85, 0.1, 0.1 };
    const double blue[3] = { 0.1, 0.3, 0.9 };
    renderer->AddActor(graphActor(graph, 0, 0.004 * diagonal, red));
    renderer->AddActor(graphActor(graph, 1, 0.0025 * diagonal, blue));
  }
  if (options.markers && options.markers->GetNumberOfLines() > 0)
  {
    vtkNew<vtkTubeFilter> tubes;
    tubes->SetInputData(options.markers);
    tubes->SetRadius(0.003 * diagonal);
    tubes->SetNumberOfSides(8);
    vtkNew<vtkPolyDataMapper> markerMapper;
    markerMapper->SetInputConnection(tubes->GetOutputPort());
    markerMapper->ScalarVisibilityOff();
    vtkNew<vtkActor> markerActor;
    markerActor->SetMapper(markerMapper);
    markerActor->GetProperty()->SetColor(0.9, 0.45, 0.0);
    renderer->AddActor(markerActor);
  }

  // A three-quarter view from the front, right and above.
  const int up = options.upAxis;
  double upVector[3] = { 0, 0, 0 };
  upVector[up] = 1.0;
  double direction[3] = { 0, 0, 0 };
  const int a = (up + 1) % 3;
  const int b = (up + 2) % 3;
  direction[a] = options.frontView ? 0.3 : 1.0;
  direction[b] = -1.6;
  direction[up] = options.frontView ? 0.7 : 0.9;
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(direction);
  camera->SetViewUp(upVector);
  if (options.fitBounds)
  {
    renderer->ResetCamera(bounds);
  }
  else
  {
    renderer->ResetCamera();
  }
  camera->Zoom(options.zoom);

  vtkSmartPointer<vtkRenderWindow> window = reuse;
  if (window)
  {
    while (vtkRenderer* old = window->GetRenderers()->GetFirstRenderer())
    {
      window->RemoveRenderer(old);
    }
  }
  else
  {
    window = vtkSmartPointer<vtkRenderWindow>::New();
    useSharedDisplay(window);
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
  }
  window->SetSize(options.width, options.height);
  window->AddRenderer(renderer);
  return window;
}

namespace
{
// Writes what a rendered window shows as a PNG.
bool writeWindow(vtkRenderWindow* window, const std::string& fileName, std::string& error)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(fileName.c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    error = "cannot write '" + fileName + "'";
    return false;
  }
  return true;
}
} // namespace

bool WritePicture(vtkPolyData* model,
  vtkPolyData* graph,
  const PictureOptions& options,
  const std::string& fileName,
  std::string& error,
  vtkRenderWindow* reuse)
{
  if (!CanRender(&error))
  {
    error += error.rfind("xvfb-run -a") != std::string::npos ? " for a picture" : "";
    return false;
  }
  auto window = RenderModel(model, graph, options, reuse);
  window->Render();
  return writeWindow(window, fileName, error);
}

bool WriteAssemblyPictures(vtkPolyData* model,
  vtkPolyData* exploded,
  vtkTable* assembly,
  const PictureOptions& options,
  const std::string& folder,
  std::vector<std::string>& files,
  std::string& error)
{
  if (!CanRender(&error))
  {
    error += error.rfind("xvfb-run -a") != std::string::npos ? " for pictures" : "";
    return false;
  }
  PictureOptions look = options;
  look.drawGraph = false;
  look.colorBy = ColorBy::Material;
  look.markers = nullptr;
  // One window for every picture.
  vtkNew<vtkRenderWindow> window;
  useSharedDisplay(window);
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  if (!WritePicture(exploded, nullptr, look, folder + "/exploded.png", error, window))
  {
    return false;
  }
  files.emplace_back("exploded.png");
  vtkDataArray* partOf = model->GetCellData()->GetArray(arrays::PartId);
  if (!partOf || !assembly->GetColumnByName("Parts"))
  {
    error = "the model has no PartId or the assembly no Parts column";
    return false;
  }
  double whole[6];
  model->GetBounds(whole);
  // The view fits the model with the first part's way in.
  double fit[6];
  std::copy(whole, whole + 6, fit);
  const double size = std::sqrt(std::pow(whole[1] - whole[0], 2) + std::pow(whole[3] - whole[2], 2) +
    std::pow(whole[5] - whole[4], 2));
  for (int k = 0; k < 3; ++k)
  {
    fit[2 * k] -= 0.2 * size;
    fit[2 * k + 1] += 0.2 * size;
  }
  look.colorBy = ColorBy::Role;
  look.fitBounds = fit;
  look.zoom = 1.4 * options.zoom;
  const vtkIdType steps = assembly->GetNumberOfRows();
  // The step that puts each part in place, and the parts each step moves.
  std::vector<int> stepOfPart;
  std::vector<std::vector<int>> movingOf(static_cast<std::size_t>(steps));
  for (vtkIdType s = 0; s < steps; ++s)
  {
    std::istringstream list(assembly->GetValueByName(s, "Parts").ToString());
    for (int part; list >> part;)
    {
      if (part >= static_cast<int>(stepOfPart.size()))
      {
        stepOfPart.resize(part + 1, -1);
      }
      stepOfPart[part] = static_cast<int>(s);
      movingOf[s].push_back(part);
    }
  }
  for (vtkIdType s = 0; s < steps; ++s)
  {
    const double d[3] = { assembly->GetValueByName(s, "DirectionX").ToDouble(),
      assembly->GetValueByName(s, "DirectionY").ToDouble(), assembly->GetValueByName(s, "DirectionZ").ToDouble() };
    const bool moves = d[0] != 0.0 || d[1] != 0.0 || d[2] != 0.0;
    const std::vector<int>& moving = movingOf[s];
    auto movingNow = [&](int part) { return std::find(moving.begin(), moving.end(), part) != moving.end(); };
    // The parts of steps up to this one; the moving part short of its place.
    vtkNew<vtkPolyData> scene;
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> polys;
    vtkNew<vtkIntArray> role;
    role->SetName("AssemblyRole");
    std::vector<vtkIdType> map(static_cast<std::size_t>(model->GetNumberOfPoints()), -1);
    vtkIdList* ids = vtkIdList::New();
    for (vtkIdType c = 0; c < model->GetNumberOfCells(); ++c)
    {
      const int part = static_cast<int>(partOf->GetComponent(c, 0));
      const int at = part < static_cast<int>(stepOfPart.size()) ? stepOfPart[part] : -1;
      if (at < 0 || at > s)
      {
        continue;
      }
      const bool now = movingNow(part) && moves;
      model->GetCellPoints(c, ids);
      std::vector<vtkIdType> cell;
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      {
        const vtkIdType id = ids->GetId(k);
        if (map[id] < 0)
        {
          double x[3];
          model->GetPoint(id, x);
          if (now)
          {
            for (int j = 0; j < 3; ++j)
            {
              x[j] -= 0.15 * size * d[j];
            }
          }
          map[id] = points->InsertNextPoint(x);
        }
        cell.push_back(map[id]);
      }
      polys->InsertNextCell(static_cast<vtkIdType>(cell.size()), cell.data());
      role->InsertNextValue(movingNow(part) ? 1 : 0);
    }
    ids->Delete();
    scene->SetPoints(points);
    scene->SetPolys(polys);
    scene->GetCellData()->AddArray(role);
    char name[32];
    std::snprintf(name, sizeof(name), "step_%02d.png", static_cast<int>(s) + 1);
    if (!WritePicture(scene, nullptr, look, folder + "/" + name, error, window))
    {
      return false;
    }
    files.emplace_back(name);
  }
  return true;
}

bool WriteAngleHistograms(const std::array<std::vector<double>, 2>& histograms,
  double binWidth,
  double threshold,
  const std::string& title,
  const std::string& fileName,
  std::string& error)
{
  if (!CanRender(&error))
  {
    error += error.rfind("xvfb-run -a") != std::string::npos ? " for a picture" : "";
    return false;
  }
  const std::size_t bins = std::max(histograms[0].size(), histograms[1].size());
  if (bins == 0 || !(binWidth > 0.0))
  {
    error = "the database has no contact angle histograms";
    return false;
  }
  // One row per bin: its centre, the two feasibilities, the threshold.
  vtkNew<vtkTable> table;
  const char* names[] = { "angle", "wood-wood", "metal-metal", "threshold" };
  for (const char* name : names)
  {
    vtkNew<vtkDoubleArray> column;
    column->SetName(name);
    table->AddColumn(column);
  }
  table->SetNumberOfRows(static_cast<vtkIdType>(bins));
  for (std::size_t b = 0; b < bins; ++b)
  {
    const auto row = static_cast<vtkIdType>(b);
    table->SetValue(row, 0, (static_cast<double>(b) + 0.5) * binWidth);
    for (int h = 0; h < 2; ++h)
    {
      const auto& histogram = histograms[static_cast<std::size_t>(h)];
      table->SetValue(row, h + 1, b < histogram.size() ? histogram[b] : 0.0);
    }
    table->SetValue(row, 3, threshold);
  }
  vtkNew<vtkContextView> view;
  useSharedDisplay(view->GetRenderWindow());
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetSize(900, 450);
  view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  chart->SetTitle(title);
  chart->GetTitleProperties()->SetFontSize(16);
  chart->SetShowLegend(true);
  // At the top middle, where neither histogram reaches (the feasible bins
  // are at 0 and 75 to 90 degrees for wood, and metal's middle is below 0.7),
  // over headroom above the bars.
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::CENTER);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  chart->SetBarWidthFraction(0.85f);
  const unsigned char colours[2][3] = { { 184, 135, 77 }, { 128, 143, 161 } };
  for (int h = 0; h < 2; ++h)
  {
    vtkPlot* bars = chart->AddPlot(vtkChart::BAR);
    bars->SetInputData(table, 0, h + 1);
    bars->SetColor(colours[h][0], colours[h][1], colours[h][2], 255);
  }
  vtkPlot* line = chart->AddPlot(vtkChart::LINE);
  line->SetInputData(table, 0, 3);
  line->SetColor(200, 30, 30, 255);
  line->SetWidth(2.0f);
  line->GetPen()->SetLineType(vtkPen::DASH_LINE);
  vtkAxis* x = chart->GetAxis(vtkAxis::BOTTOM);
  x->SetTitle("contact angle (degrees)");
  x->SetBehavior(vtkAxis::FIXED);
  x->SetRange(0.0, binWidth * static_cast<double>(bins));
  vtkAxis* y = chart->GetAxis(vtkAxis::LEFT);
  y->SetTitle("feasibility");
  y->SetBehavior(vtkAxis::FIXED);
  y->SetRange(0.0, 1.25);
  view->GetRenderWindow()->Render();
  return writeWindow(view->GetRenderWindow(), fileName, error);
}

} // namespace mesh2fab
