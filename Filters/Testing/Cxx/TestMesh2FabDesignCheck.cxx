// The design check filter: the same table passes; a top scaled by 1.5 fails
// the shape and box checks with the figures as field data; bad input.
#include "Mesh2FabTestUtilities.h"

#include "vtkMesh2FabDesignCheck.h"
#include "vtkMesh2FabPartAnalysis.h"

#include "vtkFieldData.h"
#include "vtkStringArray.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

#include <cmath>

int TestMesh2FabDesignCheck(int, char*[])
{
  namespace a = mesh2fab::arrays;
  vtkNew<vtkMesh2FabPartAnalysis> original;
  original->SetInputData(mesh2fab_test::FiveBoxTable());

  // The model against itself: every check passes.
  vtkNew<vtkMesh2FabPartAnalysis> same;
  same->SetInputData(mesh2fab_test::FiveBoxTable());
  vtkNew<vtkMesh2FabDesignCheck> check;
  check->SetInputConnection(same->GetOutputPort());
  check->SetOriginalConnection(original->GetOutputPort());
  std::size_t warnings = 0;
  M2F_CHECK(mesh2fab_test::Run(check, &warnings) == 0);
  M2F_CHECK(warnings == 0);
  M2F_CHECK(check->GetPassed());
  M2F_CHECK(check->GetHD95() < 1e-9);
  vtkFieldData* fd = check->GetOutput()->GetFieldData();
  M2F_CHECK(fd->GetArray(a::DesignPassed) && fd->GetArray(a::DesignPassed)->GetComponent(0, 0) == 1);
  M2F_CHECK(fd->GetArray(a::PartSectionMm) && fd->GetArray(a::PartSectionMm)->GetNumberOfTuples() == 5);
  // 30 x 600 mm, within the single precision of the cube source's points.
  M2F_CHECK(std::abs(fd->GetArray(a::PartSectionMm)->GetComponent(4, 0) - 30.0) < 1e-3);
  M2F_CHECK(std::abs(fd->GetArray(a::PartSectionMm)->GetComponent(4, 1) - 600.0) < 1e-3);
  M2F_CHECK(fd->GetArray(a::ContactInterference) &&
    fd->GetArray(a::ContactInterference)->GetNumberOfTuples() == 4);
  // The input's own arrays are kept.
  M2F_CHECK(fd->GetArray(a::ContactPair) && fd->GetAbstractArray(a::PartName));

  // The top grown by half about its centre (0, 0, 0.715): shape and box fail.
  vtkSmartPointer<vtkPolyData> grown = mesh2fab_test::FiveBoxTable();
  vtkNew<vtkPolyData> top;
  {
    vtkNew<vtkTransform> scale;
    scale->Translate(0.0, 0.0, 0.715);
    scale->Scale(1.5, 1.5, 1.0);
    scale->Translate(0.0, 0.0, -0.715);
    vtkNew<vtkTransformPolyDataFilter> apply;
    apply->SetInputData(mesh2fab_test::Box(-0.5, -0.3, 0.7, 0.5, 0.3, 0.73, 4));
    apply->SetTransform(scale);
    apply->Update();
    top->DeepCopy(apply->GetOutput());
  }
  vtkNew<vtkAppendPolyData> scaled;
  vtkIdType id = 0;
  for (double x : { -0.425, 0.425 })
  {
    for (double y : { -0.225, 0.225 })
    {
      scaled->AddInputData(mesh2fab_test::Box(x - 0.025, y - 0.025, 0.0, x + 0.025, y + 0.025, 0.7, id++));
    }
  }
  scaled->AddInputData(top);
  vtkNew<vtkMesh2FabPartAnalysis> changed;
  changed->SetInputConnection(scaled->GetOutputPort());
  check->SetInputConnection(changed->GetOutputPort());
  M2F_CHECK(mesh2fab_test::Run(check, &warnings) == 0);
  M2F_CHECK(warnings == 2); // shape and box
  M2F_CHECK(!check->GetPassed());
  M2F_CHECK(std::abs(check->GetBoxRatio()[0] - 1.5) < 1e-9);
  M2F_CHECK(std::abs(check->GetBoxRatio()[2] - 1.0) < 1e-9);
  fd = check->GetOutput()->GetFieldData();
  auto* names = vtkStringArray::SafeDownCast(fd->GetAbstractArray(a::DesignChecks));
  vtkDataArray* passed = fd->GetArray(a::DesignCheckPassed);
  M2F_CHECK(names && passed && names->GetNumberOfValues() == 8);
  for (vtkIdType k = 0; k < names->GetNumberOfValues(); ++k)
  {
    const bool shouldFail = names->GetValue(k) == "shape" || names->GetValue(k) == "box";
    M2F_CHECK((passed->GetComponent(k, 0) == 0) == shouldFail);
  }

  // Bad input: no original; an original without analysis; a missing stock table.
  vtkNew<vtkMesh2FabDesignCheck> bad;
  bad->SetInputConnection(same->GetOutputPort());
  vtkNew<mesh2fab_test::MessageObserver> quiet;
  quiet->Watch(bad);
  bad->Update(); // the pipeline refuses: input 1 is required
  M2F_CHECK(!bad->GetPassed());
  M2F_CHECK(bad->GetOutput()->GetFieldData()->GetArray(a::DesignPassed) == nullptr);
  bad->SetInputData(1, mesh2fab_test::FiveBoxTable());
  M2F_CHECK(mesh2fab_test::Run(bad) == 1);
  bad->SetOriginalConnection(original->GetOutputPort());
  bad->SetStockFile("/nonexistent/stock.json");
  std::string error;
  M2F_CHECK(mesh2fab_test::Run(bad, nullptr, &error) == 1);
  M2F_CHECK(error.find("stock") != std::string::npos);
  bad->SetStockFile(nullptr);
  M2F_CHECK(mesh2fab_test::Run(bad) == 0);
  return EXIT_SUCCESS;
}
