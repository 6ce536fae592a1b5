// Image baselines of analysed models: parts coloured by part, the contact graph
// in red and the repetition graph in blue.
//
//   Mesh2FabRenderTests NAME DATA_DIR -V baseline.png -T temporary_dir
#include "Picture.h"

#include "vtkMesh2FabArrayNames.h"
#include "vtkMesh2FabPartAnalysis.h"
#include "vtkMesh2FabPartReader.h"

#include "vtkAppendPolyData.h"
#include "vtkCellData.h"
#include "vtkCubeSource.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"

#include <cstdlib>
#include <iostream>
#include <string>

namespace
{
vtkSmartPointer<vtkPolyData> Box(const double bounds[6], vtkIdType part)
{
  vtkNew<vtkCubeSource> cube;
  cube->SetBounds(bounds);
  cube->Update();
  auto box = vtkSmartPointer<vtkPolyData>::New();
  box->DeepCopy(cube->GetOutput());
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName(mesh2fab::arrays::PartId);
  ids->SetNumberOfValues(box->GetNumberOfCells());
  ids->FillValue(part);
  box->GetCellData()->AddArray(ids);
  return box;
}

vtkSmartPointer<vtkPolyData> FiveBoxTable()
{
  vtkNew<vtkAppendPolyData> append;
  vtkIdType id = 0;
  for (double x : { -0.425, 0.425 })
  {
    for (double y : { -0.225, 0.225 })
    {
      const double leg[6] = { x - 0.025, x + 0.025, y - 0.025, y + 0.025, 0.0, 0.7 };
      append->AddInputData(Box(leg, id++));
    }
  }
  const double top[6] = { -0.5, 0.5, -0.3, 0.3, 0.7, 0.73 };
  append->AddInputData(Box(top, 4));
  append->Update();
  auto table = vtkSmartPointer<vtkPolyData>::New();
  table->ShallowCopy(append->GetOutput());
  return table;
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::cerr << "usage: Mesh2FabRenderTests NAME DATA_DIR -V baseline -T temporary\n";
    return EXIT_FAILURE;
  }
  const std::string name = argv[1];
  const std::string data = argv[2];
  vtkNew<vtkMesh2FabPartAnalysis> analysis;
  vtkNew<vtkMesh2FabPartReader> reader;
  mesh2fab::PictureOptions options;
  options.width = 400;
  options.height = 300;
  if (name == "FiveBoxTableGraph")
  {
    analysis->SetInputData(FiveBoxTable());
    options.upAxis = 2;
  }
  else if (name == "LackTableGraph")
  {
    reader->SetFileName((data + "/ikea/table_lack").c_str());
    analysis->SetInputConnection(reader->GetOutputPort());
    options.upAxis = 1;
  }
  else
  {
    std::cerr << "unknown test " << name << "\n";
    return EXIT_FAILURE;
  }
  analysis->Update();
  auto* graph = vtkPolyData::SafeDownCast(analysis->GetOutputDataObject(1));
  vtkSmartPointer<vtkRenderWindow> window =
    mesh2fab::RenderModel(analysis->GetOutput(), graph, options);
  window->Render();
  const int result = vtkRegressionTestImage(window);
  return result == vtkRegressionTester::PASSED ? EXIT_SUCCESS : EXIT_FAILURE;
}
