// Helpers shared by the filter tests: models built from VTK sources and an
// observer that records the errors a filter reports.
#ifndef Mesh2FabTestUtilities_h
#define Mesh2FabTestUtilities_h

#include "vtkMesh2FabArrayNames.h"

#include "vtkAlgorithm.h"
#include "vtkAppendPolyData.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkCubeSource.h"
#include "vtkExecutive.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <iostream>
#include <string>
#include <vector>

namespace mesh2fab_test
{

// Records ErrorEvent and WarningEvent messages instead of printing them.
class MessageObserver : public vtkCommand
{
public:
  static MessageObserver* New() { return new MessageObserver; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    const std::string text = data ? static_cast<const char*>(data) : "";
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings).push_back(text);
  }
  // Listens to an algorithm and to its executive (which reports a failed request).
  void Watch(vtkAlgorithm* algorithm)
  {
    algorithm->AddObserver(vtkCommand::ErrorEvent, this);
    algorithm->AddObserver(vtkCommand::WarningEvent, this);
    algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this->Executive);
  }
  void Clear()
  {
    this->Errors.clear();
    this->Warnings.clear();
  }
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;

private:
  // Failed requests: expected whenever the filter reported an error.
  class Swallow : public vtkCommand
  {
  public:
    static Swallow* New() { return new Swallow; }
    void Execute(vtkObject*, unsigned long, void*) override {}
  };
  vtkNew<Swallow> Executive;
};

// An axis-aligned box (quads) from (x0, y0, z0) to (x1, y1, z1), all cells tagged `part`.
inline vtkSmartPointer<vtkPolyData>
Box(double x0, double y0, double z0, double x1, double y1, double z1, vtkIdType part)
{
  vtkNew<vtkCubeSource> cube;
  cube->SetBounds(x0, x1, y0, y1, z0, z1);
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

// Table of five boxes: a 1.0 x 0.6 x 0.03 top on four 0.05 x 0.05 x 0.7 legs
// inset by 0.05 from its corners. Parts 0..3 legs, 4 the top.
inline vtkSmartPointer<vtkPolyData> FiveBoxTable()
{
  vtkNew<vtkAppendPolyData> append;
  vtkIdType id = 0;
  for (double x : { -0.425, 0.425 })
  {
    for (double y : { -0.225, 0.225 })
    {
      append->AddInputData(Box(x - 0.025, y - 0.025, 0.0, x + 0.025, y + 0.025, 0.7, id++));
    }
  }
  append->AddInputData(Box(-0.5, -0.3, 0.7, 0.5, 0.3, 0.73, 4));
  append->Update();
  auto table = vtkSmartPointer<vtkPolyData>::New();
  table->ShallowCopy(append->GetOutput());
  return table;
}

#define M2F_CHECK(condition)                                                                       \
  do                                                                                               \
  {                                                                                                \
    if (!(condition))                                                                              \
    {                                                                                              \
      std::cerr << __FILE__ << ":" << __LINE__ << ": check failed: " #condition "\n";              \
      return EXIT_FAILURE;                                                                         \
    }                                                                                              \
  } while (false)

} // namespace mesh2fab_test

#endif
