#include "vtkMesh2FabPartAnalysis.h"

#include "vtkMesh2FabModel.h"

#include "PartAnalysis.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkMesh2FabPartAnalysis);

//------------------------------------------------------------------------------
vtkMesh2FabPartAnalysis::vtkMesh2FabPartAnalysis()
{
  this->SetNumberOfOutputPorts(2);
}

//------------------------------------------------------------------------------
int vtkMesh2FabPartAnalysis::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* graph = vtkPolyData::GetData(outputVector, 1);

  mesh2fab::PolyDataModel read;
  std::string error;
  if (!mesh2fab::ReadModel(input, read, error))
  {
    vtkErrorMacro(<< "Cannot analyse the input: " << error << ".");
    return 0;
  }
  mesh2fab::PartAnalysisOptions options;
  options.contactDistanceFraction = this->ContactDistance;
  options.thicknessSamples = this->ThicknessSamples;
  options.thicknessBinFraction = this->ThicknessBinWidth;
  options.repetitionToleranceFraction = this->RepetitionTolerance;
  options.mirroredRepetitions = this->MirroredRepetitions;
  options.elongationRatio = this->ElongationRatio;
  options.angleNeighborhoodFraction = this->AngleNeighborhood;
  options.seed = static_cast<std::uint64_t>(this->Seed);

  mesh2fab::Warnings warnings;
  const mesh2fab::Status status = mesh2fab::analyzeModel(read.model,
    options,
    warnings,
    [this](double f)
    {
      this->UpdateProgress(f);
      return !this->GetAbortExecute();
    });
  if (status.wasAborted())
  {
    return 1; // the user cancelled: an empty output, no error
  }
  if (!status)
  {
    vtkErrorMacro(<< "Part analysis failed: " << status.message() << ".");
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
void vtkMesh2FabPartAnalysis::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ContactDistance: " << this->ContactDistance << "\n";
  os << indent << "ThicknessSamples: " << this->ThicknessSamples << "\n";
  os << indent << "ThicknessBinWidth: " << this->ThicknessBinWidth << "\n";
  os << indent << "RepetitionTolerance: " << this->RepetitionTolerance << "\n";
  os << indent << "MirroredRepetitions: " << this->MirroredRepetitions << "\n";
  os << indent << "ElongationRatio: " << this->ElongationRatio << "\n";
  os << indent << "AngleNeighborhood: " << this->AngleNeighborhood << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
}
