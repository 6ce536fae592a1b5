#include "vtkMesh2FabAngleOptimization.h"

#include "vtkMesh2FabStage.h"

#include "AngleOptimization.h"

#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkMesh2FabAngleOptimization);

//------------------------------------------------------------------------------
vtkMesh2FabAngleOptimization::vtkMesh2FabAngleOptimization() {}

//------------------------------------------------------------------------------
vtkMesh2FabAngleOptimization::~vtkMesh2FabAngleOptimization() {}

//------------------------------------------------------------------------------
int vtkMesh2FabAngleOptimization::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  this->InfeasibleBefore = this->InfeasibleAfter = this->AssignmentsSolved = 0;
  this->Truncated = false;
  this->Undone = false;
  this->UndoneDetached = false;
  this->SawnContacts = this->SawnParts = 0;
  this->Retried = this->RetryKept = false;
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkDataObject* databaseInput = vtkDataObject::GetData(inputVector[1]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* graph = vtkPolyData::GetData(outputVector, 1);
  mesh2fab::StageRun run(this, "optimize angles");
  mesh2fab::PolyDataModel read;
  if (!run.readAnalysed(input, read, "Mesh2Fab Part Analysis and Material Suggestion"))
  {
    return 0;
  }
  this->UpdateProgress(0.05);
  mesh2fab::Warnings warnings;
  mesh2fab::DatabaseHandle database;
  if (!run.database(
        databaseInput, this->CacheDirectory, mesh2fab::DatabaseSubset(), database, warnings))
  {
    return 0;
  }
  if (this->GetAbortExecute())
  {
    return 1;
  }
  mesh2fab::AngleOptimizationOptions options;
  options.feasibilityThreshold = this->FeasibilityThreshold;
  options.maxAssignments = this->MaxAssignments;
  options.lengthWeight = this->LengthWeight;
  options.repulsionWeight = this->RepulsionWeight;
  options.repulsionSigma = this->RepulsionSigma;
  options.fixGrounded = this->FixGrounded;
  options.turnMidSpan = this->TurnMidSpan;
  options.paperTargets = this->PaperTargets;
  options.feasibleMargin = this->FeasibleMargin;
  options.feasibleGainOnly = this->FeasibleGainOnly;
  options.sawnKinkAngle = this->SawnKinkAngle;
  options.judgeLaps = this->JudgeLaps;
  options.retryMargin = this->RetryMargin;
  if (this->UpAxis != UP_AUTOMATIC)
  {
    const int axis = (this->UpAxis - 1) % 3;
    options.up = Eigen::Vector3d::Zero();
    options.up[axis] = this->UpAxis <= UP_PLUS_Z ? 1.0 : -1.0;
  }
  mesh2fab::AngleOptimizationReport report;
  const mesh2fab::Status status = mesh2fab::optimizeAngles(
    read.model, *database.trained, options, report, warnings, run.progress(0.1, 1.0));
  bool write = false;
  const int result = run.finish(status, "Angle optimization failed", warnings, write);
  if (!write)
  {
    return result;
  }
  this->InfeasibleBefore = report.infeasibleBefore;
  this->InfeasibleAfter = report.infeasibleAfter;
  this->AssignmentsSolved = report.assignmentsSolved;
  this->Truncated = report.truncated;
  this->Undone = report.revertedNoGain;
  this->UndoneDetached = report.revertedDetached;
  this->SawnContacts = report.sawnContacts;
  this->SawnParts = static_cast<int>(report.sawnParts.size());
  this->Retried = report.retried;
  this->RetryKept = report.retryKept;
  if (report.movedParts.empty() && report.sawnParts.empty())
  {
    mesh2fab::WriteStageOutputs(read, output, graph);
  }
  else
  {
    // Parts moved or sawn as one: the output is built from the model (the
    // input's own point arrays belonged to the old parts).
    output->ShallowCopy(mesh2fab::ToPolyData(read.model));
    graph->ShallowCopy(mesh2fab::ToGraph(read.model));
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkMesh2FabAngleOptimization::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FeasibilityThreshold: " << this->FeasibilityThreshold << "\n";
  os << indent << "UpAxis: " << this->UpAxis << "\n";
  os << indent << "MaxAssignments: " << this->MaxAssignments << "\n";
  os << indent << "LengthWeight: " << this->LengthWeight << "\n";
  os << indent << "RepulsionWeight: " << this->RepulsionWeight << "\n";
  os << indent << "RepulsionSigma: " << this->RepulsionSigma << "\n";
  os << indent << "FixGrounded: " << this->FixGrounded << "\n";
  os << indent << "TurnMidSpan: " << this->TurnMidSpan << "\n";
  os << indent << "PaperTargets: " << this->PaperTargets << "\n";
  os << indent << "FeasibleMargin: " << this->FeasibleMargin << "\n";
  os << indent << "FeasibleGainOnly: " << this->FeasibleGainOnly << "\n";
  os << indent << "SawnKinkAngle: " << this->SawnKinkAngle << "\n";
  os << indent << "RetryMargin: " << this->RetryMargin << "\n";
}
