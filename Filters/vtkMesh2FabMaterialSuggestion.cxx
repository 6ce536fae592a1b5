#include "vtkMesh2FabMaterialSuggestion.h"

#include "vtkMesh2FabDatabase.h"
#include "vtkMesh2FabModel.h"

#include "MaterialSuggestion.h"

#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkMesh2FabMaterialSuggestion);

//------------------------------------------------------------------------------
vtkMesh2FabMaterialSuggestion::vtkMesh2FabMaterialSuggestion()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
}

//------------------------------------------------------------------------------
vtkMesh2FabMaterialSuggestion::~vtkMesh2FabMaterialSuggestion()
{
  this->SetFixedMaterials(nullptr);
  this->SetCacheDirectory(nullptr);
}

//------------------------------------------------------------------------------
int vtkMesh2FabMaterialSuggestion::FillInputPortInformation(int port, vtkInformation* info)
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
int vtkMesh2FabMaterialSuggestion::RequestData(vtkInformation* vtkNotUsed(request),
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
    vtkErrorMacro(<< "Cannot suggest materials: " << error << ".");
    return 0;
  }
  if (!read.model.analysed)
  {
    vtkErrorMacro(<< "Cannot suggest materials: the input has no part analysis arrays; "
                     "run Mesh2Fab Part Analysis first.");
    return 0;
  }
  std::vector<mesh2fab::Material> fixed;
  if (!mesh2fab::ParsePartMaterials(
        this->FixedMaterials ? this->FixedMaterials : "", read.model, fixed, error))
  {
    vtkErrorMacro(<< "FixedMaterials: " << error << ".");
    return 0;
  }
  if (this->UseInputMaterials)
  {
    for (std::size_t p = 0; p < fixed.size(); ++p)
    {
      if (fixed[p] == mesh2fab::Material::Unknown)
      {
        fixed[p] = read.model.parts[p].material;
      }
    }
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
    vtkErrorMacro(<< "Cannot suggest materials: " << error << ".");
    return 0;
  }
  if (this->GetAbortExecute())
  {
    return 1;
  }
  mesh2fab::MaterialSuggestionOptions options;
  options.alpha = this->Alpha;
  options.beta = this->Beta;
  options.similarity.sigmaObb = this->SigmaObb;
  options.similarity.sigmaAreaRatio = this->SigmaAreaRatio;
  options.similarity.sigmaThickness = this->SigmaThickness;
  options.similarity.sigmaDistance = this->SigmaDistance;
  options.similarity.sigmaAngle = this->SigmaAngle;
  options.useContactTerm = this->UseContactTerm;
  options.useAngleTerm = this->UseAngleTerm;
  options.propagation.maxIterations = this->MaxIterations;
  options.propagation.damping = this->Damping;
  options.propagation.maxProduct = this->MaxProduct;
  const mesh2fab::Status status = mesh2fab::suggestMaterials(read.model,
    *database.trained,
    fixed,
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
    vtkErrorMacro(<< "Material suggestion failed: " << status.message() << ".");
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
void vtkMesh2FabMaterialSuggestion::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Alpha: " << this->Alpha << "\n" << indent << "Beta: " << this->Beta << "\n";
  os << indent << "SigmaObb: " << this->SigmaObb << "\n";
  os << indent << "SigmaAreaRatio: " << this->SigmaAreaRatio << "\n";
  os << indent << "SigmaThickness: " << this->SigmaThickness << "\n";
  os << indent << "SigmaDistance: " << this->SigmaDistance << "\n";
  os << indent << "SigmaAngle: " << this->SigmaAngle << "\n";
  os << indent << "UseContactTerm: " << this->UseContactTerm << "\n";
  os << indent << "UseAngleTerm: " << this->UseAngleTerm << "\n";
  os << indent << "FixedMaterials: " << (this->FixedMaterials ? this->FixedMaterials : "") << "\n";
  os << indent << "UseInputMaterials: " << this->UseInputMaterials << "\n";
  os << indent << "MaxIterations: " << this->MaxIterations << "\n";
  os << indent << "Damping: " << this->Damping << "\n";
  os << indent << "MaxProduct: " << this->MaxProduct << "\n";
}
