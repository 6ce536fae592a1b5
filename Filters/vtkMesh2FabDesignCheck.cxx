#include "vtkMesh2FabDesignCheck.h"

#include "vtkMesh2FabArrayNames.h"
#include "vtkMesh2FabStage.h"

#include "DesignCheck.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <cmath>
#include <utility>

vtkStandardNewMacro(vtkMesh2FabDesignCheck);

//------------------------------------------------------------------------------
vtkMesh2FabDesignCheck::vtkMesh2FabDesignCheck()
{
  this->SetNumberOfInputPorts(2);
}

//------------------------------------------------------------------------------
vtkMesh2FabDesignCheck::~vtkMesh2FabDesignCheck()
{
  this->SetStockFile(nullptr);
}

//------------------------------------------------------------------------------
int vtkMesh2FabDesignCheck::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  (void)port; // both inputs are required
  return 1;
}

namespace
{
void addScalar(vtkFieldData* fd, const char* name, double value)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}
} // namespace

//------------------------------------------------------------------------------
int vtkMesh2FabDesignCheck::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  this->Passed = false;
  vtkPolyData* stageOutput = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* original = vtkPolyData::GetData(inputVector[1]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  mesh2fab::StageRun run(this, "check the design");
  if (!original)
  {
    return run.fail("Cannot check the design: connect the original model to input 1");
  }
  mesh2fab::PolyDataModel result, given;
  if (!run.readAnalysed(stageOutput, result, "Mesh2Fab Part Analysis (or any stage)") ||
    !run.readAnalysed(original, given, "Mesh2Fab Part Analysis on the original model"))
  {
    return 0;
  }
  mesh2fab::DesignCheckOptions options;
  options.samples = this->Samples;
  options.hd95Limit = this->HD95Limit;
  options.boxTolerance = this->BoxTolerance;
  options.floorTolerance = this->FloorTolerance;
  options.interferenceLimit = this->InterferenceLimit;
  options.interference = this->Interference;
  options.millimetresPerUnit = this->MillimetresPerUnit;
  mesh2fab::StockTable stock;
  if (!run.stockTable(this->StockFile, stock, options.stock))
  {
    return 0;
  }
  mesh2fab::DesignCheckResult figures;
  mesh2fab::Warnings warnings;
  const mesh2fab::Status status = mesh2fab::checkDesign(
    given.model, result.model, options, figures, warnings, run.progress(0.05, 0.95));
  bool write = false;
  const int code = run.finish(status, "The design check failed", warnings, write);
  if (!write)
  {
    return code;
  }
  output->ShallowCopy(stageOutput);
  vtkFieldData* fd = output->GetFieldData();
  addScalar(fd, mesh2fab::arrays::DesignHD95, figures.hd95);
  vtkNew<vtkDoubleArray> box;
  box->SetName(mesh2fab::arrays::DesignBoxRatio);
  box->SetNumberOfComponents(3);
  box->InsertNextTuple(figures.boxRatio.data());
  fd->AddArray(box);
  addScalar(fd, mesh2fab::arrays::DesignFloorDepth, figures.floorDepth);
  addScalar(fd, mesh2fab::arrays::DesignFeetLift, figures.feetLift);
  addScalar(fd, mesh2fab::arrays::DesignLiftedFeet, static_cast<double>(figures.liftedFeet.size()));
  addScalar(fd, mesh2fab::arrays::DesignFloatingParts, static_cast<double>(figures.floating.size()));
  addScalar(fd, mesh2fab::arrays::DesignInputFloatingParts, figures.floatingInput);
  addScalar(fd, mesh2fab::arrays::DesignMaxInterference, figures.maxInterference);
  addScalar(fd, mesh2fab::arrays::DesignCollidingPairs, static_cast<double>(figures.collisions.size()));
  addScalar(fd, mesh2fab::arrays::DesignOpenParts, static_cast<double>(figures.open.size()));
  addScalar(fd, mesh2fab::arrays::DesignOffStockParts, static_cast<double>(figures.offStock.size()));
  addScalar(fd, mesh2fab::arrays::DesignMillimetresPerUnit, figures.millimetresPerUnit);
  vtkNew<vtkStringArray> names;
  names->SetName(mesh2fab::arrays::DesignChecks);
  vtkNew<vtkIntArray> passed;
  passed->SetName(mesh2fab::arrays::DesignCheckPassed);
  const std::pair<const char*, bool> checks[] = { { "shape", figures.shapeKept },
    { "box", figures.boxKept }, { "floor", figures.floorKept }, { "floating", figures.noFloating },
    { "interference", figures.noInterference }, { "collision", figures.noCollision },
    { "closed", figures.closed },
    { "stock", figures.inStock } };
  for (const auto& check : checks)
  {
    names->InsertNextValue(check.first);
    passed->InsertNextValue(check.second ? 1 : 0);
  }
  fd->AddArray(names);
  fd->AddArray(passed);
  vtkNew<vtkIntArray> all;
  all->SetName(mesh2fab::arrays::DesignPassed);
  all->InsertNextValue(figures.passed() ? 1 : 0);
  fd->AddArray(all);

  const auto n = static_cast<vtkIdType>(result.model.parts.size());
  vtkNew<vtkDoubleArray> section;
  section->SetName(mesh2fab::arrays::PartSectionMm);
  section->SetNumberOfComponents(2);
  vtkNew<vtkStringArray> form;
  form->SetName(mesh2fab::arrays::PartStockForm);
  vtkNew<vtkIntArray> closed, floating;
  closed->SetName(mesh2fab::arrays::PartClosed);
  floating->SetName(mesh2fab::arrays::PartFloating);
  closed->SetNumberOfValues(n);
  closed->FillValue(1);
  floating->SetNumberOfValues(n);
  floating->FillValue(0);
  for (vtkIdType p = 0; p < n; ++p)
  {
    section->InsertNextTuple(figures.sections[static_cast<std::size_t>(p)].data());
    form->InsertNextValue(figures.stockForms[static_cast<std::size_t>(p)]);
  }
  for (int p : figures.open)
  {
    closed->SetValue(p, 0);
  }
  for (int p : figures.floating)
  {
    floating->SetValue(p, 1);
  }
  fd->AddArray(section);
  fd->AddArray(form);
  fd->AddArray(closed);
  fd->AddArray(floating);
  vtkNew<vtkDoubleArray> interference;
  interference->SetName(mesh2fab::arrays::ContactInterference);
  interference->SetNumberOfValues(static_cast<vtkIdType>(result.model.contacts.size()));
  interference->Fill(std::nan(""));
  for (std::size_t c = 0, f = 0; c < result.model.contacts.size() && f < figures.interference.size(); ++c)
  {
    if (figures.interference[f].parts == result.model.contacts[c].parts)
    {
      interference->SetValue(static_cast<vtkIdType>(c), figures.interference[f++].ratio);
    }
  }
  fd->AddArray(interference);

  this->HD95 = figures.hd95;
  for (int k = 0; k < 3; ++k)
  {
    this->BoxRatio[k] = figures.boxRatio[k];
  }
  this->FloorDepth = figures.floorDepth;
  this->FeetLift = figures.feetLift;
  this->LiftedFeet = static_cast<int>(figures.liftedFeet.size());
  this->FloatingParts = static_cast<int>(figures.floating.size());
  this->MaxInterference = figures.maxInterference;
  this->CollidingPairs = static_cast<int>(figures.collisions.size());
  this->OpenParts = static_cast<int>(figures.open.size());
  this->OffStockParts = static_cast<int>(figures.offStock.size());
  this->Passed = figures.passed();
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMesh2FabDesignCheck::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "HD95Limit: " << this->HD95Limit << "\n";
  os << indent << "BoxTolerance: " << this->BoxTolerance << "\n";
  os << indent << "FloorTolerance: " << this->FloorTolerance << "\n";
  os << indent << "InterferenceLimit: " << this->InterferenceLimit << "\n";
  os << indent << "Interference: " << this->Interference << "\n";
  os << indent << "Samples: " << this->Samples << "\n";
  os << indent << "MillimetresPerUnit: " << this->MillimetresPerUnit << "\n";
  os << indent << "StockFile: " << (this->StockFile ? this->StockFile : "") << "\n";
}
