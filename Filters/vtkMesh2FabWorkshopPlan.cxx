#include "vtkMesh2FabWorkshopPlan.h"

#include "vtkMesh2FabStage.h"
#include "vtkMesh2FabWorkshop.h"

#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkTable.h"

vtkStandardNewMacro(vtkMesh2FabWorkshopPlan);

//------------------------------------------------------------------------------
vtkMesh2FabWorkshopPlan::vtkMesh2FabWorkshopPlan()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(6);
}

vtkMesh2FabWorkshopPlan::~vtkMesh2FabWorkshopPlan()
{
  this->SetCatalogueFile(nullptr);
}

int vtkMesh2FabWorkshopPlan::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkMesh2FabWorkshopPlan::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 || port == 5 ? "vtkPolyData" : "vtkTable");
  return 1;
}

vtkPolyData* vtkMesh2FabWorkshopPlan::GetCuttingLayout()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(0));
}
vtkTable* vtkMesh2FabWorkshopPlan::GetPurchases()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(1));
}
vtkTable* vtkMesh2FabWorkshopPlan::GetParts()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(2));
}
vtkTable* vtkMesh2FabWorkshopPlan::GetStability()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(3));
}
vtkTable* vtkMesh2FabWorkshopPlan::GetAssembly()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(4));
}
vtkPolyData* vtkMesh2FabWorkshopPlan::GetExplodedView()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(5));
}

//------------------------------------------------------------------------------
int vtkMesh2FabWorkshopPlan::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* layout = vtkPolyData::GetData(outputVector, 0);
  vtkTable* purchases = vtkTable::GetData(outputVector, 1);
  vtkTable* parts = vtkTable::GetData(outputVector, 2);
  vtkTable* stability = vtkTable::GetData(outputVector, 3);
  vtkTable* assembly = vtkTable::GetData(outputVector, 4);
  vtkPolyData* exploded = vtkPolyData::GetData(outputVector, 5);
  mesh2fab::StageRun run(this, "plan the workshop");
  mesh2fab::PolyDataModel read;
  if (!run.readAnalysed(input, read, "Mesh2Fab Part Analysis (best: the whole pipeline to Joint Forming)"))
  {
    return 0;
  }
  mesh2fab::Catalogue storage;
  const mesh2fab::Catalogue* catalogue = nullptr;
  std::string error;
  if (!mesh2fab::WorkshopCatalogue(this->CatalogueFile, storage, catalogue, error))
  {
    return run.fail("CatalogueFile: " + error);
  }
  mesh2fab::WorkshopOptions options;
  options.millimetresPerUnit =
    this->MillimetresPerUnit > 0.0 ? this->MillimetresPerUnit : mesh2fab::ModelMillimetresPerUnit(input);
  options.minimumTippingAngle = this->MinimumTippingAngle;
  options.sitterForce = this->SitterForce;
  options.topEdgeForce = this->TopEdgeForce;
  mesh2fab::WorkshopPlan plan;
  mesh2fab::Warnings warnings;
  const mesh2fab::Status status =
    mesh2fab::planWorkshop(read.model, *catalogue, options, plan, warnings, run.progress(0.05, 0.9));
  bool write = false;
  const int result = run.finish(status, "plan the workshop", warnings, write);
  if (!write)
  {
    return result;
  }
  layout->ShallowCopy(mesh2fab::CuttingLayout(plan));
  purchases->ShallowCopy(mesh2fab::PurchaseTable(plan));
  parts->ShallowCopy(mesh2fab::WorkshopPartTable(plan, read.model));
  stability->ShallowCopy(mesh2fab::StabilityTable(plan));
  assembly->ShallowCopy(mesh2fab::AssemblyTable(plan, read.model));
  exploded->ShallowCopy(mesh2fab::ExplodedView(plan, read.model));
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMesh2FabWorkshopPlan::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CatalogueFile: " << (this->CatalogueFile ? this->CatalogueFile : "(the project's)") << "\n";
  os << indent << "MillimetresPerUnit: " << this->MillimetresPerUnit << "\n";
  os << indent << "MinimumTippingAngle: " << this->MinimumTippingAngle << "\n";
  os << indent << "SitterForce: " << this->SitterForce << "\n";
  os << indent << "TopEdgeForce: " << this->TopEdgeForce << "\n";
}
