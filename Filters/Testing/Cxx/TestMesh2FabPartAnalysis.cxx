// The part analysis filter on a model with known answers, and on bad input.
#include "Mesh2FabTestUtilities.h"

#include "vtkMesh2FabPartAnalysis.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkPoints.h"
#include "vtkStringArray.h"

#include <cmath>
#include <cstdlib>

namespace
{
using mesh2fab_test::MessageObserver;

// Runs the filter on `input`; returns the number of errors it reported.
std::size_t Errors(vtkPolyData* input, std::string* first = nullptr)
{
  vtkNew<vtkMesh2FabPartAnalysis> analysis;
  vtkNew<MessageObserver> messages;
  messages->Watch(analysis);
  analysis->SetInputData(input);
  analysis->Update();
  if (first && !messages->Errors.empty())
  {
    *first = messages->Errors.front();
  }
  return messages->Errors.size();
}
} // namespace

int TestMesh2FabPartAnalysis(int, char*[])
{
  namespace a = mesh2fab::arrays;
  vtkSmartPointer<vtkPolyData> table = mesh2fab_test::FiveBoxTable();
  const vtkIdType inputCells = table->GetNumberOfCells();

  vtkNew<vtkMesh2FabPartAnalysis> analysis;
  vtkNew<MessageObserver> messages;
  messages->Watch(analysis);
  analysis->SetInputData(table);
  analysis->Update();
  M2F_CHECK(messages->Errors.empty());
  M2F_CHECK(messages->Warnings.empty());
  vtkPolyData* model = analysis->GetOutput();
  vtkFieldData* fd = model->GetFieldData();
  M2F_CHECK(model->GetNumberOfCells() == 2 * inputCells);     // quads triangulated
  M2F_CHECK(table->GetFieldData()->GetNumberOfArrays() == 0); // the input is untouched

  // Per part: the legs are 0.7 x 0.05 x 0.05 and linear, the top a 0.03 board.
  vtkDataArray* extent = fd->GetArray(a::PartOBBExtent);
  vtkDataArray* thickness = fd->GetArray(a::PartThickness);
  vtkDataArray* shape = fd->GetArray(a::PartShapeClass);
  M2F_CHECK(extent && extent->GetNumberOfTuples() == 5);
  for (int leg = 0; leg < 4; ++leg)
  {
    M2F_CHECK(std::abs(extent->GetComponent(leg, 0) - 0.7) < 1e-6);
    M2F_CHECK(std::abs(extent->GetComponent(leg, 1) - 0.05) < 1e-6);
    M2F_CHECK(std::abs(thickness->GetComponent(leg, 0) - 0.05) < 0.001);
    M2F_CHECK(shape->GetComponent(leg, 0) == 0);
  }
  M2F_CHECK(std::abs(extent->GetComponent(4, 0) - 1.0) < 1e-6);
  M2F_CHECK(std::abs(thickness->GetComponent(4, 0) - 0.03) < 0.0006);
  M2F_CHECK(shape->GetComponent(4, 0) == 2);
  M2F_CHECK(fd->GetArray(a::ModelScale)->GetComponent(0, 0) > 1.0);

  // Exactly four contacts, legs to top, at the leg tops; six repetition edges.
  vtkDataArray* pairs = fd->GetArray(a::ContactPair);
  vtkDataArray* points = fd->GetArray(a::ContactPoint);
  M2F_CHECK(pairs && pairs->GetNumberOfTuples() == 4);
  for (vtkIdType c = 0; c < 4; ++c)
  {
    M2F_CHECK(pairs->GetComponent(c, 1) == 4);
    M2F_CHECK(std::abs(points->GetComponent(c, 2) - 0.7) < 0.01);
    M2F_CHECK(std::abs(std::abs(points->GetComponent(c, 0)) - 0.425) < 0.005);
    M2F_CHECK(std::abs(std::abs(points->GetComponent(c, 1)) - 0.225) < 0.005);
  }
  M2F_CHECK(fd->GetArray(a::RepetitionPair)->GetNumberOfTuples() == 6);

  // The graph output: 5 centres + 4 contact points; 4 contact polylines + 6 repetition lines.
  auto* graph = vtkPolyData::SafeDownCast(analysis->GetOutputDataObject(1));
  M2F_CHECK(graph->GetNumberOfPoints() == 9);
  M2F_CHECK(graph->GetNumberOfLines() == 10);

  // Bad input: an error each, no crash.
  vtkNew<vtkPolyData> empty;
  M2F_CHECK(Errors(empty) == 1);

  vtkNew<vtkPolyData> linesOnly;
  vtkNew<vtkPoints> p;
  p->InsertNextPoint(0, 0, 0);
  p->InsertNextPoint(1, 0, 0);
  linesOnly->SetPoints(p);
  vtkNew<vtkCellArray> lines;
  const vtkIdType line[2] = { 0, 1 };
  lines->InsertNextCell(2, line);
  linesOnly->SetLines(lines);
  M2F_CHECK(Errors(linesOnly) == 1);

  vtkSmartPointer<vtkPolyData> nan = mesh2fab_test::FiveBoxTable();
  nan->GetPoints()->SetPoint(3, std::nan(""), 0, 0);
  std::string message;
  M2F_CHECK(Errors(nan, &message) == 1);
  M2F_CHECK(message.find("NaN") != std::string::npos);

  vtkSmartPointer<vtkPolyData> wrongType = mesh2fab_test::FiveBoxTable();
  vtkNew<vtkDoubleArray> doubleIds;
  doubleIds->SetName(a::PartId);
  doubleIds->SetNumberOfValues(wrongType->GetNumberOfCells());
  doubleIds->FillValue(0.0);
  wrongType->GetCellData()->AddArray(doubleIds);
  M2F_CHECK(Errors(wrongType) == 1);

  vtkSmartPointer<vtkPolyData> wrongLength = mesh2fab_test::FiveBoxTable();
  vtkNew<vtkIdTypeArray> shortIds;
  shortIds->SetName(a::PartId);
  shortIds->SetNumberOfValues(3);
  shortIds->FillValue(0);
  wrongLength->GetCellData()->AddArray(shortIds);
  M2F_CHECK(Errors(wrongLength) == 1);

  vtkSmartPointer<vtkPolyData> badNames = mesh2fab_test::FiveBoxTable();
  vtkNew<vtkStringArray> names;
  names->SetName(a::PartName);
  names->InsertNextValue("only one");
  badNames->GetFieldData()->AddArray(names);
  M2F_CHECK(Errors(badNames) == 1);

  // One part: analysed, with a warning; no PartId: parts by connectivity.
  vtkSmartPointer<vtkPolyData> one = mesh2fab_test::Box(0, 0, 0, 0.4, 0.05, 0.02, 0);
  vtkNew<vtkMesh2FabPartAnalysis> single;
  vtkNew<MessageObserver> singleMessages;
  singleMessages->Watch(single);
  single->SetInputData(one);
  single->Update();
  M2F_CHECK(singleMessages->Errors.empty() && singleMessages->Warnings.size() == 1);

  vtkSmartPointer<vtkPolyData> unlabelled = mesh2fab_test::FiveBoxTable();
  unlabelled->GetCellData()->RemoveArray(a::PartId);
  vtkNew<vtkMesh2FabPartAnalysis> connectivity;
  connectivity->SetInputData(unlabelled);
  connectivity->Update();
  M2F_CHECK(
    connectivity->GetOutput()->GetFieldData()->GetArray(a::ContactPair)->GetNumberOfTuples() == 4);
  M2F_CHECK(
    connectivity->GetOutput()->GetFieldData()->GetArray(a::PartOBBExtent)->GetNumberOfTuples() ==
    5);
  return EXIT_SUCCESS;
}
