#include "vtkMesh2FabJointInference.h"

#include "vtkMesh2FabDatabase.h"
#include "vtkMesh2FabModel.h"

#include "JointInference.h"

#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkMesh2FabJointInference);

//------------------------------------------------------------------------------
vtkMesh2FabJointInference::vtkMesh2FabJointInference()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
}

//------------------------------------------------------------------------------
vtkMesh2FabJointInference::~vtkMesh2FabJointInference()
{
  this->SetCacheDirectory(nullptr);
}

//------------------------------------------------------------------------------
int vtkMesh2FabJointInference::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

//------------------------------------------------------------------------------
int vtkMesh2FabJointInference::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkDataObject* databaseInput = vtkDataObject::GetData(inputVector[1]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* graph = vtkPolyData::GetData(outputVector, 1);
  mesh2fab::PolyDataModel read;
  std::string error;
  if (!mesh2fab::ReadModel(input, read, error))
  {
    vtkErrorMacro(<< "Cannot infer joints: " << error << ".");
    return 0;
  }
  if (!read.model.analysed)
  {
    vtkErrorMacro(<< "Cannot infer joints: the input has no part analysis arrays; run Mesh2Fab "
                     "Part Analysis first.");
    return 0;
  }
  this->UpdateProgress(0.05);
  mesh2fab::Warnings warnings;
  mesh2fab::DatabaseHandle database;
  if (!mesh2fab::DatabaseFor(databaseInput,
        this->CacheDirectory ? this->CacheDirectory : "",
        mesh2fab::DatabaseSubset(),
        database,
        error,
        warnings))
  {
    vtkErrorMacro(<< "Cannot infer joints: " << error << ".");
    return 0;
  }
  mesh2fab::JointInferenceOptions options;
  options.neighbours = this->Neighbours;
  options.ambiguityRatio = this->AmbiguityRatio;
  options.similarity.sigmaObb = this->SigmaObb;
  options.similarity.sigmaDistance = this->SigmaDistance;
  options.similarity.sigmaAxisAngles = this->SigmaAxisAngles;
  const mesh2fab::Status status = mesh2fab::inferJoints(read.model,
    *database.trained,
    options,
    warnings,
    [this](double f)
    {
      this->UpdateProgress(0.1 + 0.9 * f);
      return !this->GetAbortExecute();
    });
  if (status.wasAborted())
  {
    return 1;
  }
  if (!status)
  {
    vtkErrorMacro(<< "Joint inference failed: " << status.message() << ".");
    return 0;
  }
  for (const auto& w : warnings)
  {
    vtkWarningMacro(<< w << ".");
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
}
