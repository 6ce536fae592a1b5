#include "vtkMesh2FabFurnitureSource.h"

#include "vtkMesh2FabModel.h"

#include "Furniture.h"
#include "PartAnalysis.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkMesh2FabFurnitureSource);

//------------------------------------------------------------------------------
vtkMesh2FabFurnitureSource::vtkMesh2FabFurnitureSource()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(2);
}

//------------------------------------------------------------------------------
int vtkMesh2FabFurnitureSource::RequestData(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* graph = vtkPolyData::GetData(outputVector, 1);
  mesh2fab::FurnitureOptions options;
  options.category = static_cast<mesh2fab::FurnitureCategory>(this->Category);
  options.style = static_cast<mesh2fab::FurnitureStyle>(this->Style);
  options.seed = static_cast<std::uint64_t>(static_cast<std::uint32_t>(this->Seed));
  options.tubeSegments = this->TubeSegments;
  mesh2fab::Model model;
  mesh2fab::Status status = mesh2fab::generateFurniture(options, model);
  if (!status)
  {
    vtkErrorMacro(<< "Cannot build the furniture: " << status.message() << ".");
    return 0;
  }
  this->UpdateProgress(0.2);
  mesh2fab::Warnings warnings;
  status = mesh2fab::analyzeModel(model,
    mesh2fab::PartAnalysisOptions(),
    warnings,
    [this](double f)
    {
      this->UpdateProgress(0.2 + 0.8 * f);
      return !this->GetAbortExecute();
    });
  if (status.wasAborted())
  {
    return 1;
  }
  if (!status)
  {
    vtkErrorMacro(<< "Part analysis of the generated model failed: " << status.message() << ".");
    return 0;
  }
  output->ShallowCopy(mesh2fab::ToPolyData(model));
  graph->ShallowCopy(mesh2fab::ToGraph(model));
  return 1;
}

//------------------------------------------------------------------------------
void vtkMesh2FabFurnitureSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Category: " << this->Category << "\n";
  os << indent << "Style: " << this->Style << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "TubeSegments: " << this->TubeSegments << "\n";
}
