// Joint forming on a generated wooden table with inferred joints: tenons cut,
// every formed part a closed manifold; bad input.
#include "Mesh2FabTestUtilities.h"

#include "vtkMesh2FabFurnitureSource.h"
#include "vtkMesh2FabJointForming.h"
#include "vtkMesh2FabJointInference.h"

#include "vtkFeatureEdges.h"
#include "vtkFieldData.h"
#include "vtkGeometryFilter.h"
#include "vtkIdTypeArray.h"
#include "vtkThreshold.h"

#include <cstdlib>

namespace
{
using mesh2fab_test::Run;

// Boundary and non-manifold edges of one part of a model.
vtkIdType OpenEdges(vtkPolyData* model, vtkIdType part)
{
  vtkNew<vtkThreshold> select;
  select->SetInputData(model);
  select->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, mesh2fab::arrays::PartId);
  select->SetLowerThreshold(static_cast<double>(part));
  select->SetUpperThreshold(static_cast<double>(part));
  vtkNew<vtkGeometryFilter> surface;
  surface->SetInputConnection(select->GetOutputPort());
  vtkNew<vtkFeatureEdges> edges;
  edges->SetInputConnection(surface->GetOutputPort());
  edges->BoundaryEdgesOn();
  edges->NonManifoldEdgesOn();
  edges->FeatureEdgesOff();
  edges->ManifoldEdgesOff();
  edges->Update();
  return edges->GetOutput()->GetNumberOfCells();
}
} // namespace

int TestMesh2FabJointForming(int, char*[])
{
  vtkNew<vtkMesh2FabFurnitureSource> table;
  table->SetCategory(vtkMesh2FabFurnitureSource::TABLE);
  table->SetStyle(vtkMesh2FabFurnitureSource::WOOD);
  table->SetSeed(8101);
  vtkNew<vtkMesh2FabJointInference> inference;
  inference->SetInputConnection(table->GetOutputPort());
  vtkNew<vtkMesh2FabJointForming> forming;
  forming->SetInputConnection(inference->GetOutputPort());
  std::size_t warnings = 0;
  M2F_CHECK(Run(forming, &warnings) == 0);
  M2F_CHECK(warnings == 0);
  M2F_CHECK(forming->GetFormedJoints() >= 4); // the aprons into the legs
  M2F_CHECK(forming->GetSkippedJoints() == 0);
  vtkPolyData* formed = forming->GetOutput();
  vtkDataArray* flag = formed->GetFieldData()->GetArray(mesh2fab::arrays::PartFormed);
  M2F_CHECK(flag);
  int changed = 0;
  for (vtkIdType p = 0; p < flag->GetNumberOfTuples(); ++p)
  {
    if (flag->GetComponent(p, 0) != 0)
    {
      ++changed;
      M2F_CHECK(OpenEdges(formed, p) == 0);
    }
  }
  M2F_CHECK(changed >= 5);
  M2F_CHECK(formed->GetNumberOfCells() > inference->GetOutput()->GetNumberOfCells());

  // Bad input: not analysed.
  vtkNew<vtkMesh2FabJointForming> raw;
  raw->SetInputData(mesh2fab_test::FiveBoxTable());
  M2F_CHECK(Run(raw) == 1);
  return EXIT_SUCCESS;
}
