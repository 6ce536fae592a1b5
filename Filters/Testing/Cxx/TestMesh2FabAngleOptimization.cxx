// The angle optimization filter on a chair built for the test, with the
// default database's histograms; bad input.
#include "Mesh2FabTestUtilities.h"

#include "vtkMesh2FabAngleOptimization.h"
#include "vtkMesh2FabPartAnalysis.h"

#include "vtkFieldData.h"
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
