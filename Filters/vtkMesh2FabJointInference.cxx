#include "vtkMesh2FabJointInference.h"

#include "vtkMesh2FabStage.h"

#include "JointInference.h"

#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkMesh2FabJointInference);

//------------------------------------------------------------------------------
vtkMesh2FabJointInference::vtkMesh2FabJointInference() {}

//------------------------------------------------------------------------------
vtkMesh2FabJointInference::~vtkMesh2FabJointInference() {}

//------------------------------------------------------------------------------
int vtkMesh2FabJointInference::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkDataObject* databaseInput = vtkDataObject::GetData(inputVector[1]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* graph = vtkPolyData::GetData(outputVector, 1);
  mesh2fab::StageRun run(this, "infer joints");
  mesh2fab::PolyDataModel read;
  if (!run.readAnalysed(input, read, "Mesh2Fab Part Analysis"))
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
  mesh2fab::JointInferenceOptions options;
  options.neighbours = this->Neighbours;
  options.ambiguityRatio = this->AmbiguityRatio;
  options.similarity.sigmaObb = this->SigmaObb;
  options.similarity.sigmaDistance = this->SigmaDistance;
  options.similarity.sigmaAxisAngles = this->SigmaAxisAngles;
  options.sigmaEndness = this->SigmaEndness;
  const mesh2fab::Status status =
    mesh2fab::inferJoints(read.model, *database.trained, options, warnings, run.progress(0.1, 1.0));
  bool write = false;
  const int result = run.finish(status, "Joint inference failed", warnings, write);
  if (!write)
  {
    return result;
  }
  mesh2fab::WriteStageOutputs(read, output, graph);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMesh2FabJointInference::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Neighbours: " << this->Neighbours << "\n";
  os << indent << "AmbiguityRatio: " << this->AmbiguityRatio << "\n";
  os << indent << "SigmaObb: " << this->SigmaObb << "\n";
  os << indent << "SigmaDistance: " << this->SigmaDistance << "\n";
  os << indent << "SigmaAxisAngles: " << this->SigmaAxisAngles << "\n";
  os << indent << "SigmaEndness: " << this->SigmaEndness << "\n";
}
