// Image baselines of analysed models: parts coloured by part, the contact graph
// in red and the repetition graph in blue.
//
//   Mesh2FabRenderTests NAME DATA_DIR -V baseline.png -T temporary_dir
#include "Mesh2FabTestUtilities.h"
#include "Picture.h"

#include "vtkMesh2FabAngleOptimization.h"
#include "vtkMesh2FabArrayNames.h"
#include "vtkMesh2FabFurnitureSource.h"
#include "vtkMesh2FabJointForming.h"
#include "vtkMesh2FabJointInference.h"
#include "vtkMesh2FabPartAnalysis.h"
#include "vtkMesh2FabPartReader.h"
#include "vtkMesh2FabReform.h"
#include "vtkMesh2FabFabricationWriter.h"
#include "vtkMesh2FabWorkshopPlan.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCubeSource.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"
#include "vtkTrivialProducer.h"
#include "vtkImageData.h"
#include "vtkPNGReader.h"
#include "vtkTesting.h"

#include <vtksys/Directory.hxx>
#include <vtksys/SystemTools.hxx>

#include <array>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace
{
// What a test draws: a model, its graph where drawn, and the picture's options.
struct Scene
{
  vtkSmartPointer<vtkPolyData> model;
  vtkSmartPointer<vtkPolyData> graph;
  mesh2fab::PictureOptions options;
  // A picture drawn by the project itself (a cutting diagram), compared as it is.
  std::string image;
};

mesh2fab::PictureOptions smallPicture()
{
  mesh2fab::PictureOptions options;
  options.width = 400;
  options.height = 300;
  return options;
}

// An analysed model with its contact and repetition graphs.
Scene analysed(vtkAlgorithm* input, int upAxis)
{
  vtkNew<vtkMesh2FabPartAnalysis> analysis;
  analysis->SetInputConnection(input->GetOutputPort());
  analysis->Update();
  Scene scene;
  scene.model = analysis->GetOutput();
  scene.graph = vtkPolyData::SafeDownCast(analysis->GetOutputDataObject(1));
  scene.options = smallPicture();
  scene.options.upAxis = upAxis;
  return scene;
}

Scene fiveBoxTableGraph(const std::string&)
{
  vtkNew<vtkTrivialProducer> table;
  table->SetOutput(mesh2fab_test::FiveBoxTable());
  return analysed(table, 2);
}

Scene lackTableGraph(const std::string& data)
{
  vtkNew<vtkMesh2FabPartReader> reader;
  reader->SetFileName((data + "/ikea/table_lack").c_str());
  return analysed(reader, 1);
}

Scene generatedFurniture(const std::string&)
{
  mesh2fab::PictureOptions options = smallPicture();

  // A wooden stick chair, a metal cantilever chair, a mixed table and a metal bed
  // side by side, coloured by material.
  vtkNew<vtkAppendPolyData> row;
  const int kinds[4][3] = {
    { vtkMesh2FabFurnitureSource::CHAIR, vtkMesh2FabFurnitureSource::WOOD, 3 },
    { vtkMesh2FabFurnitureSource::CHAIR, vtkMesh2FabFurnitureSource::METAL, 2 },
    { vtkMesh2FabFurnitureSource::TABLE, vtkMesh2FabFurnitureSource::MIXED, 1 },
    { vtkMesh2FabFurnitureSource::BED, vtkMesh2FabFurnitureSource::METAL, 2 }
  };
  const double offsets[4] = { 0.0, 0.7, 1.75, 3.45 };
  for (int k = 0; k < 4; ++k)
  {
    vtkNew<vtkMesh2FabFurnitureSource> source;
    source->SetCategory(kinds[k][0]);
    source->SetStyle(kinds[k][1]);
    source->SetSeed(kinds[k][2]);
    vtkNew<vtkTransform> move;
    move->Translate(offsets[k], 0.0, 0.0);
    vtkNew<vtkTransformPolyDataFilter> place;
    place->SetInputConnection(source->GetOutputPort());
    place->SetTransform(move);
    place->Update();
    vtkNew<vtkPolyData> copy;
    copy->DeepCopy(place->GetOutput());
    row->AddInputData(copy);
  }
  row->Update();
  options.colorBy = mesh2fab::ColorBy::Material;
  options.drawGraph = false;
  options.frontView = true;
  options.zoom = 1.8;
  options.width = 600;
  options.height = 300;
  return { row->GetOutput(), nullptr, options, {} };
}

// The input on the left, the reformed model on the right, coloured by material.
Scene reformChair(bool toMetal)
{
  mesh2fab::PictureOptions options = smallPicture();

  vtkNew<vtkMesh2FabFurnitureSource> source;
  source->SetCategory(vtkMesh2FabFurnitureSource::CHAIR);
  source->SetStyle(
    toMetal ? vtkMesh2FabFurnitureSource::WOOD : vtkMesh2FabFurnitureSource::METAL);
  source->SetSeed(toMetal ? 21 : 22);
  vtkNew<vtkMesh2FabReform> reform;
  reform->SetInputConnection(source->GetOutputPort());
  reform->SetTarget(toMetal ? vtkMesh2FabReform::TO_METAL : vtkMesh2FabReform::TO_WOOD);
  vtkNew<vtkTransform> move;
  move->Translate(0.7, 0.0, 0.0);
  vtkNew<vtkTransformPolyDataFilter> place;
  place->SetInputConnection(reform->GetOutputPort());
  place->SetTransform(move);
  vtkNew<vtkAppendPolyData> pair;
  pair->AddInputConnection(source->GetOutputPort());
  pair->AddInputConnection(place->GetOutputPort());
  pair->Update();
  options.colorBy = mesh2fab::ColorBy::Material;
  options.drawGraph = false;
  options.frontView = true;
  options.zoom = 1.3;
  return { pair->GetOutput(), nullptr, options, {} };
}

Scene angleOptimizationLeaningChair(const std::string&)
{
  mesh2fab::PictureOptions options = smallPicture();
  vtkNew<vtkMesh2FabPartAnalysis> analysis;

  // A wooden chair whose back posts lean back at 70 degrees to the side rails
  // (left), and after the angle stage (right): the posts stood up to 77.5
  // degrees, the nearest splay the database's wooden furniture is built at,
  // still on the rails and holding the top rail.
  analysis->SetInputData(mesh2fab_test::LeaningChair(70.0, 1));
  vtkNew<vtkMesh2FabAngleOptimization> angles;
  angles->SetInputConnection(analysis->GetOutputPort());
  vtkNew<vtkTransform> move;
  move->Translate(0.8, 0.0, 0.0);
  vtkNew<vtkTransformPolyDataFilter> place;
  place->SetInputConnection(angles->GetOutputPort());
  place->SetTransform(move);
  vtkNew<vtkAppendPolyData> pair;
  pair->AddInputConnection(analysis->GetOutputPort());
  pair->AddInputConnection(place->GetOutputPort());
  pair->Update();
  options.drawGraph = false;
  options.zoom = 1.0;
  return { pair->GetOutput(), nullptr, options, {} };
}

// A generated wooden table (or a mixed one, wooden top on a metal frame,
// reformed to wood, or the bundled STEFAN chair reformed to wood) with its
// joints inferred and formed, every part pulled away from the middle so that
// the tenons and the mortises show.
Scene formedExploded(const std::string& data, bool chair, bool reformed)
{
  mesh2fab::PictureOptions options = smallPicture();
  vtkNew<vtkMesh2FabPartAnalysis> analysis;
  vtkNew<vtkMesh2FabPartReader> reader;

  vtkNew<vtkMesh2FabFurnitureSource> table;
  table->SetCategory(vtkMesh2FabFurnitureSource::TABLE);
  table->SetStyle(
    reformed ? vtkMesh2FabFurnitureSource::MIXED : vtkMesh2FabFurnitureSource::WOOD);
  table->SetSeed(reformed ? 4 : 8127); // a trestle
  reader->SetFileName((data + "/ikea/chair_stefan").c_str());
  analysis->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkMesh2FabReform> toWood;
  toWood->SetInputConnection(chair ? analysis->GetOutputPort() : table->GetOutputPort());
  toWood->SetTarget(vtkMesh2FabReform::TO_WOOD);
  vtkNew<vtkMesh2FabAngleOptimization> angles;
  angles->SetInputConnection(toWood->GetOutputPort());
  vtkNew<vtkMesh2FabJointInference> inference;
  inference->SetInputConnection(reformed ? angles->GetOutputPort() : table->GetOutputPort());
  vtkNew<vtkMesh2FabJointForming> forming;
  forming->SetInputConnection(inference->GetOutputPort());
  forming->Update();
  vtkNew<vtkPolyData> exploded;
  exploded->DeepCopy(forming->GetOutput());
  vtkPoints* points = exploded->GetPoints();
  auto* partOf =
    vtkIdTypeArray::SafeDownCast(exploded->GetCellData()->GetArray(mesh2fab::arrays::PartId));
  // Each part's centre from its points, then the part moved out by 40%.
  std::vector<int> pointPart(static_cast<std::size_t>(points->GetNumberOfPoints()), -1);
  for (vtkIdType c = 0; c < exploded->GetNumberOfCells(); ++c)
  {
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    exploded->GetPolys()->GetCellAtId(c, n, ids);
    for (vtkIdType k = 0; k < n; ++k)
    {
      pointPart[static_cast<std::size_t>(ids[k])] = static_cast<int>(partOf->GetValue(c));
    }
  }
  std::map<int, std::array<double, 4>> sums;
  double bounds[6];
  exploded->GetBounds(bounds);
  const double middle[3] = {
    0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5])
  };
  for (vtkIdType p = 0; p < points->GetNumberOfPoints(); ++p)
  {
    double x[3];
    points->GetPoint(p, x);
    auto& sum = sums[pointPart[static_cast<std::size_t>(p)]];
    sum[0] += x[0];
    sum[1] += x[1];
    sum[2] += x[2];
    sum[3] += 1.0;
  }
  for (vtkIdType p = 0; p < points->GetNumberOfPoints(); ++p)
  {
    double x[3];
    points->GetPoint(p, x);
    const auto& sum = sums[pointPart[static_cast<std::size_t>(p)]];
    for (int k = 0; k < 3; ++k)
    {
      x[k] += 0.4 * (sum[static_cast<std::size_t>(k)] / sum[3] - middle[k]);
    }
    points->SetPoint(p, x);
  }
  options.drawGraph = false;
  options.width = 500;
  options.height = 400;
  if (reformed && !chair)
  {
    options.colorBy = mesh2fab::ColorBy::Material;
  }
  if (chair)
  {
    options.upAxis = 1;
    options.width = 800;
    options.height = 700;
  }
  return { exploded, nullptr, options, {} };
}

// A generated wooden piece of `category`, its joints inferred and formed.
vtkSmartPointer<vtkMesh2FabJointForming> formedGenerated(int category, int seed)
{
  vtkNew<vtkMesh2FabFurnitureSource> source;
  source->SetCategory(category);
  source->SetStyle(vtkMesh2FabFurnitureSource::WOOD);
  source->SetSeed(seed);
  vtkNew<vtkMesh2FabJointInference> inference;
  inference->SetInputConnection(source->GetOutputPort());
  auto forming = vtkSmartPointer<vtkMesh2FabJointForming>::New();
  forming->SetInputConnection(inference->GetOutputPort());
  return forming;
}

// The exploded view of the workshop plan: every part moved out along its way in.
Scene workshopExplodedChair(const std::string&)
{
  vtkNew<vtkMesh2FabWorkshopPlan> plan;
  plan->SetInputConnection(formedGenerated(vtkMesh2FabFurnitureSource::CHAIR, 41)->GetOutputPort());
  plan->Update();
  Scene scene;
  scene.model = plan->GetExplodedView();
  scene.options = smallPicture();
  scene.options.width = 500;
  scene.options.height = 500;
  scene.options.drawGraph = false;
  scene.options.colorBy = mesh2fab::ColorBy::Material;
  return scene;
}

// The cutting diagram of a wooden cabinet as the fabrication package draws it.
Scene workshopCuttingDiagram(const std::string&)
{
  const std::string folder = vtksys::SystemTools::GetCurrentWorkingDirectory() + "/mesh2fab-cutting-test";
  vtksys::SystemTools::RemoveADirectory(folder);
  vtkNew<vtkMesh2FabFabricationWriter> writer;
  writer->SetInputConnection(formedGenerated(vtkMesh2FabFurnitureSource::CABINET, 3)->GetOutputPort());
  writer->SetFileName(folder.c_str());
  writer->Write();
  Scene scene;
  scene.image = folder + "/workshop/cutting.png";
  return scene;
}

// The drawing of a generated wooden chair's first part (a leg, its
// mortises marked and listed), as the fabrication package draws it.
Scene workshopPartDrawing(const std::string&)
{
  const std::string folder = vtksys::SystemTools::GetCurrentWorkingDirectory() + "/mesh2fab-drawing-test";
  vtksys::SystemTools::RemoveADirectory(folder);
  vtkNew<vtkMesh2FabFabricationWriter> writer;
  writer->SetInputConnection(formedGenerated(vtkMesh2FabFurnitureSource::CHAIR, 41)->GetOutputPort());
  writer->SetFileName(folder.c_str());
  writer->Write();
  vtksys::Directory drawings;
  drawings.Load(folder + "/workshop/drawings");
  Scene scene;
  for (unsigned long k = 0; k < drawings.GetNumberOfFiles(); ++k)
  {
    const std::string file = drawings.GetFile(k);
    if (file.rfind("00_", 0) == 0 && file.size() > 4 && file.substr(file.size() - 4) == ".png")
    {
      scene.image = folder + "/workshop/drawings/" + file;
    }
  }
  return scene;
}

const std::map<std::string, std::function<Scene(const std::string&)>>& scenes()
{
  static const std::map<std::string, std::function<Scene(const std::string&)>> all = {
    { "FiveBoxTableGraph", fiveBoxTableGraph },
    { "LackTableGraph", lackTableGraph },
    { "GeneratedFurniture", generatedFurniture },
    { "ReformWoodChairToMetal", [](const std::string&) { return reformChair(true); } },
    { "ReformMetalChairToWood", [](const std::string&) { return reformChair(false); } },
    { "AngleOptimizationLeaningChair", angleOptimizationLeaningChair },
    { "JointFormingExplodedTable",
      [](const std::string& data) { return formedExploded(data, false, false); } },
    { "MixedTableReformedToWoodFormed",
      [](const std::string& data) { return formedExploded(data, false, true); } },
    { "StefanToWoodFormedExploded",
      [](const std::string& data) { return formedExploded(data, true, true); } },
    { "WorkshopExplodedChair", workshopExplodedChair },
    { "WorkshopCuttingDiagram", workshopCuttingDiagram },
    { "WorkshopPartDrawing", workshopPartDrawing },
  };
  return all;
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::cerr << "usage: Mesh2FabRenderTests NAME DATA_DIR -V baseline -T temporary\n";
    return EXIT_FAILURE;
  }
  const auto scene = scenes().find(argv[1]);
  if (scene == scenes().end())
  {
    std::cerr << "unknown test " << argv[1] << "\n";
    return EXIT_FAILURE;
  }
  const Scene drawn = scene->second(argv[2]);
  if (!drawn.image.empty() || !drawn.model)
  {
    vtkNew<vtkTesting> testing;
    for (int k = 0; k < argc; ++k)
    {
      testing->AddArgument(argv[k]);
    }
    vtkNew<vtkPNGReader> reader;
    reader->SetFileName(drawn.image.c_str());
    reader->Update();
    if (drawn.image.empty() || reader->GetOutput()->GetNumberOfPoints() == 0)
    {
      std::cerr << "no picture at " << drawn.image << "\n";
      return EXIT_FAILURE;
    }
    return testing->RegressionTest(reader, 10.0) == vtkTesting::PASSED ? EXIT_SUCCESS : EXIT_FAILURE;
  }
  vtkSmartPointer<vtkRenderWindow> window =
    mesh2fab::RenderModel(drawn.model, drawn.graph, drawn.options);
  window->Render();
  const int result = vtkRegressionTestImage(window);
  return result == vtkRegressionTester::PASSED ? EXIT_SUCCESS : EXIT_FAILURE;
}
