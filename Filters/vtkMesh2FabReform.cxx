#include "vtkMesh2FabReform.h"

#include "vtkMesh2FabStage.h"

#include "Reform.h"

#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <exception>
#include <string>
#include <thread>

vtkStandardNewMacro(vtkMesh2FabReform);

//------------------------------------------------------------------------------
vtkMesh2FabReform::vtkMesh2FabReform() {}

//------------------------------------------------------------------------------
vtkMesh2FabReform::~vtkMesh2FabReform()
{
  this->SetPartTargets(nullptr);
  this->SetCategories(nullptr);
  this->SetStockFile(nullptr);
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

  mesh2fab::StageRun run(this, "reform");
  // The figures of this request only (none where it fails).
  this->SplitParts = 0;
  this->KeptSections = 0;
  this->MouldedParts = 0;
  mesh2fab::PolyDataModel read;
  if (!run.readAnalysed(input, read, "Mesh2Fab Part Analysis (and Material Suggestion)"))
  {
    return 0;
  }
  std::string error;
  mesh2fab::Model& model = read.model;
  std::vector<mesh2fab::Material> listed;
  if (!mesh2fab::ParsePartMaterials(
        this->PartTargets ? this->PartTargets : "", model, listed, error))
  {
    return run.fail("PartTargets: " + error);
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
  options.fit = this->Fit == FIT_PAPER ? mesh2fab::ReformFit::Paper : mesh2fab::ReformFit::Design;
  options.millimetresPerUnit = this->MillimetresPerUnit;
  options.splitMembers = this->SplitMembers;
  options.cutOutlines = this->CutOutlines;
  options.mouldedShellDistance = this->MouldedShellDistance;
  options.contactNormals = this->ContactNormals;
  options.normalWeight = this->NormalWeight;
  options.keepFloor = this->KeepFloor;
  options.footAnchorWeight = this->FootAnchorWeight;
  mesh2fab::StockTable stock;
  if (!run.stockTable(this->StockFile, stock, options.stock))
  {
    return 0;
  }
  // The database loads on a thread of its own while the parts of several
  // members are split and the members analysed (the first step of reform,
  // which needs no database; reform's own progress from 5% skips it): on a
  // cold start the two take about as long.
  mesh2fab::Warnings warnings;
  mesh2fab::DatabaseSubset subset;
  subset.categories = this->Categories ? this->Categories : "";
  subset.models = this->SubsetSize;
  subset.seed = this->SubsetSeed;
  mesh2fab::DatabaseHandle database;
  std::string databaseError;
  bool loaded = false;
  const std::string cache = this->CacheDirectory ? this->CacheDirectory : "";
  // An exception on the thread (memory exhausted reading a huge database)
  // becomes the stage's error, not the end of the process.
  std::thread loading(
    [&]
    {
      try
      {
        loaded = mesh2fab::DatabaseFor(databaseInput, cache, subset, database, databaseError, warnings);
      }
      catch (const std::exception& e)
      {
        loaded = false;
        databaseError = std::string("the database could not be read (") + e.what() + ")";
      }
    });
  mesh2fab::ReformMembers members;
  const mesh2fab::Status split = mesh2fab::splitReformMembers(model, options, members, run.progress(0.02, 0.05 + 0.95 * 0.15));
  loading.join();
  if (!loaded)
  {
    return run.fail("Cannot reform: " + databaseError);
  }
  if (this->GetAbortExecute())
  {
    return 1;
  }
  mesh2fab::ReformReport report;
  mesh2fab::Status status = split;
  if (status)
  {
    status = mesh2fab::reformModel(model,
      targets,
      *database.models,
      *database.trained,
      options,
      report,
      warnings,
      run.progress(0.05, 1.0),
      &members);
  }
  bool write = false;
  const int result = run.finish(status, "Reform failed", warnings, write);
  if (!write)
  {
    return result;
  }
  this->SplitParts = report.splitParts;
  this->KeptSections = report.keptSections;
  this->MouldedParts = static_cast<int>(report.mouldedParts.size());
  this->UsedMillimetresPerUnit = report.millimetresPerUnit;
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
  os << indent << "Fit: " << (this->Fit == FIT_PAPER ? "paper" : "design") << "\n";
  os << indent << "MillimetresPerUnit: " << this->MillimetresPerUnit << "\n";
  os << indent << "SplitMembers: " << this->SplitMembers << "\n";
  os << indent << "CutOutlines: " << this->CutOutlines << "\n";
  os << indent << "MouldedShellDistance: " << this->MouldedShellDistance << "\n";
  os << indent << "ContactNormals: " << this->ContactNormals << "\n";
  os << indent << "NormalWeight: " << this->NormalWeight << "\n";
  os << indent << "KeepFloor: " << this->KeepFloor << "\n";
  os << indent << "FootAnchorWeight: " << this->FootAnchorWeight << "\n";
  os << indent << "StockFile: " << (this->StockFile ? this->StockFile : "") << "\n";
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
