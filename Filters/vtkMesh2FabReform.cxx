#include "vtkMesh2FabReform.h"

#include "vtkMesh2FabDatabase.h"
#include "vtkMesh2FabModel.h"

#include "Reform.h"

#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkMesh2FabReform);

//------------------------------------------------------------------------------
vtkMesh2FabReform::vtkMesh2FabReform()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
}

//------------------------------------------------------------------------------
vtkMesh2FabReform::~vtkMesh2FabReform()
{
  this->SetPartTargets(nullptr);
  this->SetCategories(nullptr);
  this->SetCacheDirectory(nullptr);
}

//------------------------------------------------------------------------------
int vtkMesh2FabReform::FillInputPortInformation(int port, vtkInformation* info)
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
int vtkMesh2FabReform::RequestData(vtkInformation* vtkNotUsed(request),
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
    vtkErrorMacro(<< "Cannot reform: " << error << ".");
    return 0;
  }
  if (!read.model.analysed)
  {
    vtkErrorMacro(<< "Cannot reform: the input has no part analysis arrays; run Mesh2Fab Part "
                     "Analysis (and Material Suggestion) first.");
    return 0;
  }
  mesh2fab::Model& model = read.model;
  std::vector<mesh2fab::Material> listed;
  if (!mesh2fab::ParsePartMaterials(
        this->PartTargets ? this->PartTargets : "", model, listed, error))
  {
    vtkErrorMacro(<< "PartTargets: " << error << ".");
    return 0;
  }
  std::vector<mesh2fab::Material> targets(model.parts.size(), mesh2fab::Material::Unknown);
  for (std::size_t p = 0; p < model.parts.size(); ++p)
  {
    const mesh2fab::Material own = model.parts[p].material;
    switch (this->Target)
    {
      case TO_WOOD:
        targets[p] = mesh2fab::Material::Wood;
        break;
      case TO_METAL:
        targets[p] = mesh2fab::Material::Metal;
        break;
      case FLIP:
        if (own == mesh2fab::Material::Unknown && listed[p] == mesh2fab::Material::Unknown)
        {
          vtkErrorMacro(<< "Cannot flip part '" << model.parts[p].name
                        << "': it has no material. Run Mesh2Fab Material Suggestion first, or give "
                           "it a target in PartTargets.");
          return 0;
        }
        targets[p] =
          own == mesh2fab::Material::Wood ? mesh2fab::Material::Metal : mesh2fab::Material::Wood;
        break;
      default:
        targets[p] = own;
        break;
    }
    if (listed[p] != mesh2fab::Material::Unknown)
    {
      targets[p] = listed[p];
    }
  }
  this->UpdateProgress(0.02);
  mesh2fab::Warnings warnings;
  mesh2fab::DatabaseSubset subset;
  subset.categories = this->Categories ? this->Categories : "";
  subset.models = this->SubsetSize;
  subset.seed = this->SubsetSeed;
  mesh2fab::DatabaseHandle database;
  if (!mesh2fab::DatabaseFor(databaseInput,
        this->CacheDirectory ? this->CacheDirectory : "",
        subset,
        database,
        error,
        warnings))
  {
    vtkErrorMacro(<< "Cannot reform: " << error << ".");
    return 0;
  }
  if (this->GetAbortExecute())
  {
    return 1;
  }
  mesh2fab::ReformOptions options;
  options.alpha = this->Alpha;
  options.beta = this->Beta;
  options.similarity.sigmaObb = this->SigmaObb;
  options.similarity.sigmaAreaRatio = this->SigmaAreaRatio;
  options.compact = this->Compact;
  options.useAllParts = this->UseAllParts;
  options.restoreIterations = this->RestoreIterations;
  options.stretchToContacts = this->StretchToContacts;
  options.propagation.maxIterations = this->MaxIterations;
  options.propagation.damping = this->Damping;
  mesh2fab::ReformReport report;
  const mesh2fab::Status status = mesh2fab::reformModel(model,
    targets,
    *database.models,
    *database.trained,
    options,
    report,
    warnings,
    [this](double f)
    {
      this->UpdateProgress(0.05 + 0.95 * f);
      return !this->GetAbortExecute();
    });
  if (status.wasAborted())
  {
    return 1;
  }
  if (!status)
  {
    vtkErrorMacro(<< "Reform failed: " << status.message() << ".");
    return 0;
  }
  for (const auto& w : warnings)
  {
    vtkWarningMacro(<< w << ".");
  }
  // New geometry: the output is built from the reformed model (the input's own
  // point and cell arrays belonged to the old parts).
  output->ShallowCopy(mesh2fab::ToPolyData(model));
  graph->ShallowCopy(mesh2fab::ToGraph(model));
  return 1;
}

//------------------------------------------------------------------------------
void vtkMesh2FabReform::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Target: " << this->Target << "\n";
  os << indent << "PartTargets: " << (this->PartTargets ? this->PartTargets : "") << "\n";
  os << indent << "UseAllParts: " << this->UseAllParts << "\n";
  os << indent << "Compact: " << this->Compact << "\n";
  os << indent << "SubsetSize: " << this->SubsetSize << "\n";
  os << indent << "SubsetSeed: " << this->SubsetSeed << "\n";
  os << indent << "Categories: " << (this->Categories ? this->Categories : "") << "\n";
  os << indent << "Alpha: " << this->Alpha << "\n" << indent << "Beta: " << this->Beta << "\n";
  os << indent << "SigmaObb: " << this->SigmaObb << "\n";
  os << indent << "SigmaAreaRatio: " << this->SigmaAreaRatio << "\n";
  os << indent << "RestoreIterations: " << this->RestoreIterations << "\n";
  os << indent << "StretchToContacts: " << this->StretchToContacts << "\n";
  os << indent << "MaxIterations: " << this->MaxIterations << "\n";
  os << indent << "Damping: " << this->Damping << "\n";
}
