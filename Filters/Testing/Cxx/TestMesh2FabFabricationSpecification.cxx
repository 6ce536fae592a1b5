// The cut list and joint list of a known table and of a generated chair with
// inferred joints; bad input.
#include "Mesh2FabTestUtilities.h"

#include "vtkMesh2FabFabricationSpecification.h"
#include "vtkMesh2FabFurnitureSource.h"
#include "vtkMesh2FabJointInference.h"
#include "vtkMesh2FabPartAnalysis.h"

#include "vtkDoubleArray.h"
#include "vtkIntArray.h"
#include "vtkTable.h"

#include <cmath>
#include <cstdlib>
#include <set>

namespace
{
using mesh2fab_test::Run;

bool Near(double a, double b, double tolerance)
{
  return std::abs(a - b) <= tolerance;
}
} // namespace

int TestMesh2FabFabricationSpecification(int, char*[])
{
  // The five-box table: legs 0.05 x 0.05 x 0.7, a 1.0 x 0.6 x 0.03 top, in metres.
  vtkNew<vtkMesh2FabPartAnalysis> analysis;
  analysis->SetInputData(mesh2fab_test::FiveBoxTable());
  vtkNew<vtkMesh2FabFabricationSpecification> spec;
  spec->SetInputConnection(analysis->GetOutputPort());
  std::size_t warnings = 0;
  M2F_CHECK(Run(spec, &warnings) == 0);
  M2F_CHECK(warnings == 1); // no joints yet
  vtkTable* cuts = vtkTable::SafeDownCast(spec->GetOutputDataObject(0));
  M2F_CHECK(cuts && cuts->GetNumberOfRows() == 2);
  M2F_CHECK(cuts->GetValueByName(0, "Parts").ToString() == "part_0, part_1, part_2, part_3");
  M2F_CHECK(cuts->GetValueByName(0, "Count").ToInt() == 4);
  M2F_CHECK(cuts->GetValueByName(0, "Shape").ToString() == "bar");
  M2F_CHECK(Near(cuts->GetValueByName(0, "LengthMm").ToDouble(), 700.0, 1e-3));
  M2F_CHECK(Near(cuts->GetValueByName(0, "WidthMm").ToDouble(), 50.0, 1e-3));
  M2F_CHECK(Near(cuts->GetValueByName(0, "ThicknessMm").ToDouble(), 50.0, 1e-3));
  M2F_CHECK(cuts->GetValueByName(1, "Count").ToInt() == 1);
  M2F_CHECK(cuts->GetValueByName(1, "Shape").ToString() == "board");
  M2F_CHECK(Near(cuts->GetValueByName(1, "LengthMm").ToDouble(), 1000.0, 1e-3));
  M2F_CHECK(Near(cuts->GetValueByName(1, "ThicknessMm").ToDouble(), 30.0, 1e-3));
  vtkTable* joints = vtkTable::SafeDownCast(spec->GetOutputDataObject(1));
  M2F_CHECK(joints && joints->GetNumberOfRows() == 4);
  // A model in centimetres: 0.7 cm is 7 mm.
  spec->SetMillimetresPerUnit(10.0);
  M2F_CHECK(Run(spec) == 0);
  M2F_CHECK(Near(
    vtkTable::SafeDownCast(spec->GetOutputDataObject(0))->GetValueByName(0, "LengthMm").ToDouble(),
    7.0,
    1e-5));

  // A generated wooden chair with inferred joints: every contact a row with a
  // joint type; the tenon joints have tenons smaller than their parts.
  vtkNew<vtkMesh2FabFurnitureSource> chair;
  chair->SetStyle(vtkMesh2FabFurnitureSource::WOOD);
  chair->SetSeed(41);
  vtkNew<vtkMesh2FabJointInference> inference;
  inference->SetInputConnection(chair->GetOutputPort());
  vtkNew<vtkMesh2FabFabricationSpecification> chairSpec;
  chairSpec->SetInputConnection(inference->GetOutputPort());
  M2F_CHECK(Run(chairSpec, &warnings) == 0);
  M2F_CHECK(warnings == 0);
  vtkTable* chairJoints = vtkTable::SafeDownCast(chairSpec->GetOutputDataObject(1));
  const vtkIdType contacts = inference->GetOutput()
                               ->GetFieldData()
                               ->GetArray(mesh2fab::arrays::ContactPair)
                               ->GetNumberOfTuples();
  M2F_CHECK(chairJoints->GetNumberOfRows() == contacts);
  int tenons = 0;
  for (vtkIdType r = 0; r < chairJoints->GetNumberOfRows(); ++r)
  {
    M2F_CHECK(!chairJoints->GetValueByName(r, "JointType").ToString().empty());
    if (!chairJoints->GetValueByName(r, "Tenon").ToString().empty())
    {
      ++tenons;
      const double t = chairJoints->GetValueByName(r, "TenonThicknessMm").ToDouble();
      const double w = chairJoints->GetValueByName(r, "TenonWidthMm").ToDouble();
      const double l = chairJoints->GetValueByName(r, "TenonLengthMm").ToDouble();
      M2F_CHECK(t > 3.0 && t < 40.0 && w > t * 0.5 && l > 5.0 && l < 100.0);
    }
  }
  M2F_CHECK(tenons >= 4);
  // The four legs of the chair are one row of the cut list... or two (front
  // and back legs differ in a chair): every row's count is the number of
  // names it lists.
  vtkTable* chairCuts = vtkTable::SafeDownCast(chairSpec->GetOutputDataObject(0));
  int parts = 0;
  for (vtkIdType r = 0; r < chairCuts->GetNumberOfRows(); ++r)
  {
    const std::string names = chairCuts->GetValueByName(r, "Parts").ToString();
    const int count = chairCuts->GetValueByName(r, "Count").ToInt();
    M2F_CHECK(count == 1 + static_cast<int>(std::count(names.begin(), names.end(), ',')));
    parts += count;
  }
  M2F_CHECK(parts ==
    inference->GetOutput()
      ->GetFieldData()
      ->GetAbstractArray(mesh2fab::arrays::PartName)
      ->GetNumberOfTuples());

  // Bad input: not analysed, empty.
  vtkNew<vtkMesh2FabFabricationSpecification> raw;
  raw->SetInputData(mesh2fab_test::FiveBoxTable());
  M2F_CHECK(Run(raw) == 1);
  vtkNew<vtkPolyData> empty;
  raw->SetInputData(empty);
  M2F_CHECK(Run(raw) == 1);
  return EXIT_SUCCESS;
}
