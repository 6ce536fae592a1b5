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
#include <map>
#include <set>
#include <string>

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
  table->SetSeed(8102);
  vtkNew<vtkMesh2FabJointInference> inference;
  inference->SetInputConnection(table->GetOutputPort());
  vtkNew<vtkMesh2FabJointForming> forming;
  forming->SetInputConnection(inference->GetOutputPort());
  std::size_t warnings = 0;
  M2F_CHECK(Run(forming, &warnings) == 0);
  M2F_CHECK(warnings == 0);
  // The trestle table of seed 8102 (feet, posts, bearers, a stretcher): every
  // inferred joint formed. Tenons are cut into the posts and stretcher,
  // dowels added as parts of their own (flag 2), screws and bolts marked by
  // their axes and rings.
  auto* inferred = vtkStringArray::SafeDownCast(
    inference->GetOutput()->GetFieldData()->GetAbstractArray(mesh2fab::arrays::JointType));
  M2F_CHECK(inferred && inferred->GetNumberOfValues() == 8);
  std::map<std::string, int> kinds;
  for (vtkIdType c = 0; c < inferred->GetNumberOfValues(); ++c)
  {
    ++kinds[inferred->GetValue(c)];
  }
  M2F_CHECK(kinds["mortise_and_tenon"] >= 2);
  const int fastened = kinds["screw"] + kinds["bolt"];
  M2F_CHECK(fastened >= 2); // the top to the bearers at least
  M2F_CHECK(forming->GetFormedJoints() == 8);
  M2F_CHECK(forming->GetSkippedJoints() == 0);
  M2F_CHECK((forming->GetAddedParts() > 0) == (kinds["dowel"] > 0));
  M2F_CHECK(forming->GetAddedParts() >= kinds["dowel"]);
  M2F_CHECK(forming->GetRefinedParts() == 0);
  vtkPolyData* formed = forming->GetOutput();
  vtkDataArray* flag = formed->GetFieldData()->GetArray(mesh2fab::arrays::PartFormed);
  M2F_CHECK(flag);
  const vtkIdType inputParts =
    inference->GetOutput()->GetFieldData()->GetArray(mesh2fab::arrays::PartMaterial)->GetNumberOfTuples();
  M2F_CHECK(flag->GetNumberOfTuples() == inputParts + forming->GetAddedParts());
  int cut = 0;
  for (vtkIdType p = 0; p < flag->GetNumberOfTuples(); ++p)
  {
    if (flag->GetComponent(p, 0) != 0)
    {
      M2F_CHECK(OpenEdges(formed, p) == 0);
    }
    M2F_CHECK((flag->GetComponent(p, 0) == 2) == (p >= inputParts));
    cut += p < inputParts && flag->GetComponent(p, 0) == 1 ? 1 : 0;
  }
  M2F_CHECK(cut >= 3); // two mortised posts at least, and the rails tenoned into them
  M2F_CHECK(formed->GetNumberOfCells() > inference->GetOutput()->GetNumberOfCells());
  // The fasteners' axes and rings, each on a screwed or bolted contact of its type.
  auto* markers = vtkPolyData::SafeDownCast(forming->GetOutputDataObject(2));
  M2F_CHECK(markers && markers->GetNumberOfLines() >= fastened);
  auto* types = vtkStringArray::SafeDownCast(
    markers->GetCellData()->GetAbstractArray(mesh2fab::arrays::JointType));
  auto* contacts =
    vtkIdTypeArray::SafeDownCast(markers->GetCellData()->GetArray(mesh2fab::arrays::MarkerContact));
  auto* jointTypes = vtkStringArray::SafeDownCast(
    formed->GetFieldData()->GetAbstractArray(mesh2fab::arrays::JointType));
  M2F_CHECK(types && contacts && jointTypes);
  std::set<vtkIdType> marked;
  for (vtkIdType m = 0; m < types->GetNumberOfValues(); ++m)
  {
    M2F_CHECK(types->GetValue(m) == "screw" || types->GetValue(m) == "bolt");
    M2F_CHECK(jointTypes->GetValue(contacts->GetValue(m)) == types->GetValue(m));
    marked.insert(contacts->GetValue(m));
  }
  M2F_CHECK(static_cast<int>(marked.size()) == fastened);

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
