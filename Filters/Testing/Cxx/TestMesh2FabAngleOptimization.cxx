// The angle optimization filter on a chair built for the test, with the
// default database's histograms; bad input.
#include "Mesh2FabTestUtilities.h"

#include "vtkMesh2FabAngleOptimization.h"
#include "vtkMesh2FabPartAnalysis.h"

#include "vtkAppendPolyData.h"
#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkStringArray.h"
#include "vtkPointData.h"

#include <cmath>
#include <cstdlib>

namespace
{
using mesh2fab_test::Run;

// The contact between parts a and b, -1 where there is none.
vtkIdType ContactBetween(vtkFieldData* fd, vtkIdType a, vtkIdType b)
{
  vtkDataArray* pairs = fd->GetArray(mesh2fab::arrays::ContactPair);
  for (vtkIdType c = 0; c < pairs->GetNumberOfTuples(); ++c)
  {
    const auto p = static_cast<vtkIdType>(pairs->GetComponent(c, 0));
    const auto q = static_cast<vtkIdType>(pairs->GetComponent(c, 1));
    if ((p == a && q == b) || (p == b && q == a))
    {
      return c;
    }
  }
  return -1;
}
} // namespace

int TestMesh2FabAngleOptimization(int, char*[])
{
  namespace a = mesh2fab::arrays;
  const vtkIdType leftPost = 9, rightPost = 10, leftRail = 4, rightRail = 5, topRail = 11;

  // Wood: the posts meet the side rails at 70 degrees; the database's wooden
  // contacts meet at right angles or at splays of up to 15 degrees (75 to 90),
  // so the posts are stood up to the nearest angle wood is built at.
  vtkNew<vtkMesh2FabPartAnalysis> analysis;
  analysis->SetInputData(mesh2fab_test::LeaningChair(70.0, 1));
  vtkNew<vtkMesh2FabAngleOptimization> angles;
  angles->SetInputConnection(analysis->GetOutputPort());
  M2F_CHECK(Run(angles) == 0);
  M2F_CHECK(angles->GetInfeasibleBefore() == 2);
  M2F_CHECK(angles->GetInfeasibleAfter() == 0);
  M2F_CHECK(!angles->GetTruncated());
  vtkFieldData* fd = angles->GetOutput()->GetFieldData();
  vtkDataArray* angle = fd->GetArray(a::ContactAngle);
  vtkDataArray* before = fd->GetArray(a::ContactAngleBefore);
  vtkDataArray* feasibility = fd->GetArray(a::ContactAngleFeasibility);
  vtkDataArray* isNew = fd->GetArray(a::ContactIsNew);
  M2F_CHECK(angle && before && feasibility && isNew);
  for (auto [post, rail] : { std::pair{ leftPost, leftRail }, std::pair{ rightPost, rightRail } })
  {
    const vtkIdType c = ContactBetween(fd, post, rail);
    M2F_CHECK(c >= 0);
    M2F_CHECK(angle->GetComponent(c, 0) >= 75.0 && angle->GetComponent(c, 0) <= 80.0);
    M2F_CHECK(std::abs(before->GetComponent(c, 0) - 70.0) < 1.0);
    M2F_CHECK(feasibility->GetComponent(c, 0) >= 0.2);
    M2F_CHECK(isNew->GetComponent(c, 0) == 0);
    M2F_CHECK(ContactBetween(fd, post, topRail) >= 0);
  }
  vtkDataArray* up = fd->GetArray(a::ModelUpAxis);
  M2F_CHECK(up && up->GetComponent(0, 2) == 1.0); // detected from the four feet
  vtkDataArray* broken = fd->GetArray(a::BrokenContactPair);
  M2F_CHECK(broken && broken->GetNumberOfTuples() == 0);
  // The graph carries the feasibility.
  auto* graph = vtkPolyData::SafeDownCast(angles->GetOutputDataObject(1));
  M2F_CHECK(graph && graph->GetCellData()->GetArray(a::ContactAngleFeasibility));

  // Metal: free angles, nothing moves; the input's triangles go through.
  vtkNew<vtkMesh2FabPartAnalysis> metal;
  metal->SetInputData(mesh2fab_test::LeaningChair(70.0, 2));
  vtkNew<vtkMesh2FabAngleOptimization> free;
  free->SetInputConnection(metal->GetOutputPort());
  M2F_CHECK(Run(free) == 0);
  M2F_CHECK(free->GetInfeasibleBefore() == 0);
  M2F_CHECK(free->GetOutput()->GetNumberOfPoints() == metal->GetOutput()->GetNumberOfPoints());
  for (vtkIdType p = 0; p < metal->GetOutput()->GetNumberOfPoints(); ++p)
  {
    double x[3], y[3];
    metal->GetOutput()->GetPoint(p, x);
    free->GetOutput()->GetPoint(p, y);
    M2F_CHECK(x[0] == y[0] && x[1] == y[1] && x[2] == y[2]);
  }

  // A wooden back leg drawn as two members, its post raked back 10 degrees
  // on the leg's top (a kink wood is not joined at), a front leg and a rail
  // between them: the two members are sawn as one part from one board, named
  // as the part they came from; off (0, the paper), they stay apart.
  for (const double sawn : { 20.0, 0.0 })
  {
    vtkNew<vtkAppendPolyData> append;
    const double legSize[3] = { 0.04, 0.04, 0.45 }, legAt[3] = { 0.0, 0.0, 0.225 };
    const double postSize[3] = { 0.04, 0.04, 0.25 };
    const double postAt[3] = { 0.0, 0.125 * std::sin(10.0 * M_PI / 180.0), 0.448 + 0.125 * std::cos(10.0 * M_PI / 180.0) };
    const double frontAt[3] = { 0.0, -0.4, 0.225 };
    const double railSize[3] = { 0.02, 0.364, 0.04 }, railAt[3] = { 0.0, -0.2, 0.2 };
    append->AddInputData(mesh2fab_test::TurnedBox(legSize, legAt, 0.0, 0));
    append->AddInputData(mesh2fab_test::TurnedBox(postSize, postAt, -10.0, 1));
    append->AddInputData(mesh2fab_test::TurnedBox(legSize, frontAt, 0.0, 2));
    append->AddInputData(mesh2fab_test::TurnedBox(railSize, railAt, 0.0, 3));
    append->Update();
    vtkNew<vtkPolyData> kinked;
    kinked->ShallowCopy(append->GetOutput());
    vtkNew<vtkStringArray> names;
    names->SetName(a::PartName);
    vtkNew<vtkIntArray> materials;
    materials->SetName(a::PartMaterial);
    for (const char* name : { "back.1", "back.2", "front", "rail" })
    {
      names->InsertNextValue(name);
      materials->InsertNextValue(1);
    }
    kinked->GetFieldData()->AddArray(names);
    kinked->GetFieldData()->AddArray(materials);
    vtkNew<vtkMesh2FabPartAnalysis> parts;
    parts->SetInputData(kinked);
    vtkNew<vtkMesh2FabAngleOptimization> saw;
    saw->SetInputConnection(parts->GetOutputPort());
    saw->SetSawnKinkAngle(sawn);
    M2F_CHECK(Run(saw) == 0);
    M2F_CHECK(saw->GetInfeasibleBefore() == 1);
    auto* out = vtkStringArray::SafeDownCast(saw->GetOutput()->GetFieldData()->GetAbstractArray(a::PartName));
    M2F_CHECK(out);
    if (sawn > 0.0)
    {
      M2F_CHECK(saw->GetSawnContacts() == 1 && saw->GetSawnParts() == 1);
      M2F_CHECK(saw->GetInfeasibleAfter() == 0);
      M2F_CHECK(out->GetNumberOfValues() == 3 && out->GetValue(0) == "back" && out->GetValue(2) == "rail");
      // Every point belongs to one of the three parts.
      vtkDataArray* ids = saw->GetOutput()->GetCellData()->GetArray(a::PartId);
      M2F_CHECK(ids && ids->GetRange()[0] == 0.0 && ids->GetRange()[1] == 2.0);
    }
    else
    {
      M2F_CHECK(saw->GetSawnContacts() == 0 && saw->GetSawnParts() == 0);
      M2F_CHECK(out->GetNumberOfValues() == 4);
    }
  }

  // Bad input: not analysed, empty, an unreadable database.
  vtkNew<vtkMesh2FabAngleOptimization> raw;
  raw->SetInputData(mesh2fab_test::LeaningChair(70.0, 1));
  M2F_CHECK(Run(raw) == 1);
  vtkNew<vtkPolyData> empty;
  raw->SetInputData(empty);
  M2F_CHECK(Run(raw) == 1);
  vtkNew<vtkPolyData> notADatabase;
  vtkNew<vtkMesh2FabAngleOptimization> badDatabase;
  badDatabase->SetInputConnection(analysis->GetOutputPort());
  badDatabase->SetInputData(1, notADatabase);
  M2F_CHECK(Run(badDatabase) == 1);
  return EXIT_SUCCESS;
}
