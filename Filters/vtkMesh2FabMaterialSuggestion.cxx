#include "vtkMesh2FabMaterialSuggestion.h"

#include "vtkMesh2FabStage.h"

#include "MaterialSuggestion.h"

#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkMesh2FabMaterialSuggestion);

//------------------------------------------------------------------------------
vtkMesh2FabMaterialSuggestion::vtkMesh2FabMaterialSuggestion() {}

//------------------------------------------------------------------------------
vtkMesh2FabMaterialSuggestion::~vtkMesh2FabMaterialSuggestion()
{
  this->SetFixedMaterials(nullptr);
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

  mesh2fab::StageRun run(this, "suggest materials");
  mesh2fab::PolyDataModel read;
  if (!run.readAnalysed(input, read, "Mesh2Fab Part Analysis"))
  {
    return 0;
  }
  std::string error;
  std::vector<mesh2fab::Material> fixed;
  if (!mesh2fab::ParsePartMaterials(
        this->FixedMaterials ? this->FixedMaterials : "", read.model, fixed, error))
  {
    return run.fail("FixedMaterials: " + error);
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
  if (!run.database(
        databaseInput, this->CacheDirectory, mesh2fab::DatabaseSubset(), database, warnings))
  {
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
  const mesh2fab::Status status = mesh2fab::suggestMaterials(
    read.model, *database.trained, fixed, options, warnings, run.progress(0.1, 1.0));
  bool write = false;
  const int result = run.finish(status, "Material suggestion failed", warnings, write);
  if (!write)
  {
    return result;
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
