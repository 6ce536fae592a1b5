#include "vtkMesh2FabJointForming.h"

#include "vtkMesh2FabArrayNames.h"
#include "vtkMesh2FabStage.h"

#include "JointForming.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

vtkStandardNewMacro(vtkMesh2FabJointForming);

//------------------------------------------------------------------------------
vtkMesh2FabJointForming::vtkMesh2FabJointForming()
{
  this->SetNumberOfOutputPorts(3);
}

//------------------------------------------------------------------------------
int vtkMesh2FabJointForming::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  this->FormedJoints = this->SkippedJoints = this->RefinedParts = this->AddedParts = 0;
  this->TrimmedParts = this->OverlappingPairs = this->CutsAhead = 0;
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* graph = vtkPolyData::GetData(outputVector, 1);
  vtkPolyData* markers = vtkPolyData::GetData(outputVector, 2);
  mesh2fab::StageRun run(this, "form joints");
  mesh2fab::PolyDataModel read;
  if (!run.readAnalysed(input, read, "Mesh2Fab Part Analysis and Joint Inference"))
  {
    return 0;
  }
  mesh2fab::JointFormingOptions options;
  options.clearanceMm = this->Clearance;
  options.millimetresPerUnit = this->MillimetresPerUnit;
  options.sizes.tenonThicknessFraction = this->TenonThicknessFraction;
  options.sizes.tenonWidthFraction = this->TenonWidthFraction;
  options.sizes.tenonDepthFraction = this->TenonDepthFraction;
  options.refine = this->RefineParts;
  options.refinement.wallFraction = this->WallFraction;
  options.trimOverlaps = this->TrimOverlaps;
  mesh2fab::JointFormingReport report;
  mesh2fab::Warnings warnings;
  const mesh2fab::Status status =
    mesh2fab::formJoints(read.model, options, report, warnings, run.progress(0.05, 0.95));
  bool write = false;
  const int result = run.finish(status, "Joint forming failed", warnings, write);
  if (!write)
  {
    return result;
  }
  int formedCount = 0;
  for (const auto& entry : report.formedByType)
  {
    formedCount += entry.second;
  }
  this->FormedJoints = formedCount;
  this->SkippedJoints = static_cast<int>(report.skippedContacts.size());
  this->RefinedParts = static_cast<int>(report.refinement.refinedParts.size());
  this->AddedParts = static_cast<int>(report.addedParts.size());
  this->TrimmedParts = static_cast<int>(report.trimmedParts.size());
  this->OverlappingPairs = static_cast<int>(report.overlappingContacts.size());
  this->MovedParts = static_cast<int>(report.movedParts.size());
  this->CutsAhead = report.cutsAhead;
  if (report.formedParts.empty() && report.addedParts.empty())
  {
    mesh2fab::WriteStageOutputs(read, output, graph);
  }
  else
  {
    output->ShallowCopy(mesh2fab::ToPolyData(read.model));
    graph->ShallowCopy(mesh2fab::ToGraph(read.model));
  }
  vtkNew<vtkIntArray> formed;
  formed->SetName(mesh2fab::arrays::PartFormed);
  formed->SetNumberOfValues(static_cast<vtkIdType>(read.model.parts.size()));
  formed->FillValue(0);
  for (int p : report.formedParts)
  {
    formed->SetValue(p, 1);
  }
  for (int p : report.addedParts)
  {
    formed->SetValue(p, 2);
  }
  output->GetFieldData()->AddArray(formed);
  vtkNew<vtkStringArray> jointStatus, jointNote;
  jointStatus->SetName(mesh2fab::arrays::JointStatus);
  jointNote->SetName(mesh2fab::arrays::JointNote);
  for (std::size_t c = 0; c < report.status.size(); ++c)
  {
    jointStatus->InsertNextValue(report.status[c]);
    jointNote->InsertNextValue(report.notes[c]);
  }
  output->GetFieldData()->AddArray(jointStatus);
  output->GetFieldData()->AddArray(jointNote);

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIdTypeArray> contact;
  contact->SetName(mesh2fab::arrays::MarkerContact);
  vtkNew<vtkStringArray> type;
  type->SetName(mesh2fab::arrays::JointType);
  for (const mesh2fab::JointMarker& marker : report.markers)
  {
    const vtkIdType first = points->GetNumberOfPoints();
    const auto count = static_cast<vtkIdType>(marker.points.size());
    for (const Eigen::Vector3d& p : marker.points)
    {
      points->InsertNextPoint(p.data());
    }
    lines->InsertNextCell(count + (marker.closed ? 1 : 0));
    for (vtkIdType k = 0; k < count; ++k)
    {
      lines->InsertCellPoint(first + k);
    }
    if (marker.closed)
    {
      lines->InsertCellPoint(first);
    }
    contact->InsertNextValue(marker.contact);
    type->InsertNextValue(marker.type);
  }
  markers->SetPoints(points);
  markers->SetLines(lines);
  markers->GetCellData()->AddArray(contact);
  markers->GetCellData()->AddArray(type);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMesh2FabJointForming::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Clearance: " << this->Clearance << " mm\n";
  os << indent << "MillimetresPerUnit: " << this->MillimetresPerUnit << "\n";
  os << indent << "TenonThicknessFraction: " << this->TenonThicknessFraction << "\n";
  os << indent << "TenonWidthFraction: " << this->TenonWidthFraction << "\n";
  os << indent << "TenonDepthFraction: " << this->TenonDepthFraction << "\n";
  os << indent << "RefineParts: " << this->RefineParts << "\n";
  os << indent << "WallFraction: " << this->WallFraction << "\n";
  os << indent << "TrimOverlaps: " << this->TrimOverlaps << "\n";
}
