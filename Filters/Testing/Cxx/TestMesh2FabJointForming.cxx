// Joint forming on a generated wooden table with inferred joints: tenons and
// dowels cut, every formed part a closed manifold, screws marked; welds marked
// on a metal chair; bad input.
#include "Mesh2FabTestUtilities.h"

#include "vtkMesh2FabFurnitureSource.h"
#include "vtkMesh2FabJointForming.h"
#include "vtkMesh2FabJointInference.h"

#include "vtkCellData.h"
#include "vtkFeatureEdges.h"
#include "vtkFieldData.h"
#include "vtkGeometryFilter.h"
#include "vtkIdTypeArray.h"
#include "vtkStringArray.h"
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
  // The trestle table of seed 8101: four mortise-and-tenon joints (posts into
  // bearers and stretcher), two dowelled feet (two dowels each), two screwed
  // bearers (marked).
  M2F_CHECK(forming->GetFormedJoints() == 8);
  M2F_CHECK(forming->GetSkippedJoints() == 0);
  M2F_CHECK(forming->GetAddedParts() == 4);
  M2F_CHECK(forming->GetRefinedParts() == 0);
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
  M2F_CHECK(changed == 11); // the 7 wooden parts cut, the 4 dowels added
  for (vtkIdType p = 8; p < 12; ++p)
  {
    M2F_CHECK(flag->GetComponent(p, 0) == 2);
  }
  M2F_CHECK(formed->GetNumberOfCells() > inference->GetOutput()->GetNumberOfCells());
  // The screws' axes and rings.
  auto* markers = vtkPolyData::SafeDownCast(forming->GetOutputDataObject(2));
  M2F_CHECK(markers && markers->GetNumberOfLines() == 4);
  auto* types = vtkStringArray::SafeDownCast(
    markers->GetCellData()->GetAbstractArray(mesh2fab::arrays::JointType));
  auto* contacts =
    vtkIdTypeArray::SafeDownCast(markers->GetCellData()->GetArray(mesh2fab::arrays::MarkerContact));
  auto* jointTypes = vtkStringArray::SafeDownCast(
    formed->GetFieldData()->GetAbstractArray(mesh2fab::arrays::JointType));
  M2F_CHECK(types && contacts && jointTypes);
  for (vtkIdType m = 0; m < 4; ++m)
  {
    M2F_CHECK(types->GetValue(m) == "screw");
    M2F_CHECK(jointTypes->GetValue(contacts->GetValue(m)) == "screw");
  }

  // A tube-steel chair: its welds marked by their seams, nothing cut.
  vtkNew<vtkMesh2FabFurnitureSource> chair;
  chair->SetCategory(vtkMesh2FabFurnitureSource::CHAIR);
  chair->SetStyle(vtkMesh2FabFurnitureSource::METAL);
  chair->SetSeed(3);
  vtkNew<vtkMesh2FabJointInference> chairJoints;
  chairJoints->SetInputConnection(chair->GetOutputPort());
  vtkNew<vtkMesh2FabJointForming> welding;
  welding->SetInputConnection(chairJoints->GetOutputPort());
  M2F_CHECK(Run(welding) == 0);
  auto* seams = vtkPolyData::SafeDownCast(welding->GetOutputDataObject(2));
  auto* seamTypes = vtkStringArray::SafeDownCast(
    seams->GetCellData()->GetAbstractArray(mesh2fab::arrays::JointType));
  vtkIdType welds = 0;
  for (vtkIdType m = 0; seamTypes && m < seamTypes->GetNumberOfValues(); ++m)
  {
    welds += seamTypes->GetValue(m) == "weld" ? 1 : 0;
  }
  M2F_CHECK(welds > 0);
  M2F_CHECK(welding->GetAddedParts() == 0);

  // Bad input: not analysed.
  vtkNew<vtkMesh2FabJointForming> raw;
  raw->SetInputData(mesh2fab_test::FiveBoxTable());
  M2F_CHECK(Run(raw) == 1);
  return EXIT_SUCCESS;
}
