#include "vtkMesh2FabJointForming.h"

#include "vtkMesh2FabArrayNames.h"
#include "vtkMesh2FabStage.h"

#include "JointForming.h"

#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkMesh2FabJointForming);

//------------------------------------------------------------------------------
vtkMesh2FabJointForming::vtkMesh2FabJointForming()
{
  this->SetNumberOfOutputPorts(2);
}

//------------------------------------------------------------------------------
int vtkMesh2FabJointForming::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  this->FormedJoints = this->SkippedJoints = 0;
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* graph = vtkPolyData::GetData(outputVector, 1);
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
  this->FormedJoints = report.formed;
  this->SkippedJoints = static_cast<int>(report.skippedContacts.size());
  if (report.formedParts.empty())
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
  output->GetFieldData()->AddArray(formed);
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
}
