#include "vtkMesh2FabFabricationSpecification.h"

#include "vtkMesh2FabArrayNames.h"
#include "vtkMesh2FabStage.h"
#include "vtkMesh2FabWorkshop.h"

#include "Fabrication.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <algorithm>

vtkStandardNewMacro(vtkMesh2FabFabricationSpecification);

namespace
{
const char* stockShape(mesh2fab::ShapeClass shape)
{
  switch (shape)
  {
    case mesh2fab::ShapeClass::Linear:
      return "bar";
    case mesh2fab::ShapeClass::Curvilinear:
      return "bent";
    case mesh2fab::ShapeClass::Planar:
      return "board";
    default:
      break;
  }
  return "block";
}

} // namespace

//------------------------------------------------------------------------------
vtkMesh2FabFabricationSpecification::vtkMesh2FabFabricationSpecification()
{
  this->SetNumberOfOutputPorts(2);
}

//------------------------------------------------------------------------------
int vtkMesh2FabFabricationSpecification::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkMesh2FabFabricationSpecification::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkTable* cuts = vtkTable::GetData(outputVector, 0);
  vtkTable* joints = vtkTable::GetData(outputVector, 1);
  mesh2fab::StageRun run(this, "list the parts and joints");
  mesh2fab::PolyDataModel read;
  if (!run.readAnalysed(input, read, "Mesh2Fab Part Analysis (and Joint Inference)"))
  {
    return 0;
  }
  const mesh2fab::Model& model = read.model;
  mesh2fab::FabricationOptions options;
  options.tenonThicknessFraction = this->TenonThicknessFraction;
  options.tenonWidthFraction = this->TenonWidthFraction;
  options.tenonDepthFraction = this->TenonDepthFraction;
  const double mm = this->MillimetresPerUnit;
  this->UpdateProgress(0.3);

  auto* names = mesh2fab::AddColumn<vtkStringArray>(cuts, "Parts");
  auto* count = mesh2fab::AddColumn<vtkIntArray>(cuts, "Count");
  auto* material = mesh2fab::AddColumn<vtkStringArray>(cuts, "Material");
  auto* shape = mesh2fab::AddColumn<vtkStringArray>(cuts, "Shape");
  auto* length = mesh2fab::AddColumn<vtkDoubleArray>(cuts, "Length");
  auto* width = mesh2fab::AddColumn<vtkDoubleArray>(cuts, "Width");
  auto* thickness = mesh2fab::AddColumn<vtkDoubleArray>(cuts, "Thickness");
  auto* stock = mesh2fab::AddColumn<vtkDoubleArray>(cuts, "StockThickness");
  auto* lengthMm = mesh2fab::AddColumn<vtkDoubleArray>(cuts, "LengthMm");
  auto* widthMm = mesh2fab::AddColumn<vtkDoubleArray>(cuts, "WidthMm");
  auto* thicknessMm = mesh2fab::AddColumn<vtkDoubleArray>(cuts, "ThicknessMm");
  auto* stockMm = mesh2fab::AddColumn<vtkDoubleArray>(cuts, "StockThicknessMm");
  for (const mesh2fab::CutListRow& row : mesh2fab::cutList(model))
  {
    names->InsertNextValue(row.names);
    count->InsertNextValue(static_cast<int>(row.parts.size()));
    material->InsertNextValue(mesh2fab::materialName(row.material));
    shape->InsertNextValue(stockShape(row.shapeClass));
    length->InsertNextValue(row.length);
    width->InsertNextValue(row.width);
    thickness->InsertNextValue(row.height);
    stock->InsertNextValue(row.stockThickness);
    lengthMm->InsertNextValue(row.length * mm);
    widthMm->InsertNextValue(row.width * mm);
    thicknessMm->InsertNextValue(row.height * mm);
    stockMm->InsertNextValue(row.stockThickness * mm);
  }
  this->UpdateProgress(0.6);
  if (this->GetAbortExecute())
  {
    return 1;
  }

  auto partName = [&](int p)
  { return p >= 0 ? model.parts[static_cast<std::size_t>(p)].name : std::string(); };
  auto* contact = mesh2fab::AddColumn<vtkIntArray>(joints, "Contact");
  auto* partA = mesh2fab::AddColumn<vtkStringArray>(joints, "PartA");
  auto* partB = mesh2fab::AddColumn<vtkStringArray>(joints, "PartB");
  auto* type = mesh2fab::AddColumn<vtkStringArray>(joints, "JointType");
  auto* tenon = mesh2fab::AddColumn<vtkStringArray>(joints, "Tenon");
  auto* mortise = mesh2fab::AddColumn<vtkStringArray>(joints, "Mortise");
  auto* confidence = mesh2fab::AddColumn<vtkDoubleArray>(joints, "Confidence");
  auto* ambiguous = mesh2fab::AddColumn<vtkIntArray>(joints, "Ambiguous");
  auto* angle = mesh2fab::AddColumn<vtkDoubleArray>(joints, "Angle");
  auto* tenonThickness = mesh2fab::AddColumn<vtkDoubleArray>(joints, "TenonThicknessMm");
  auto* tenonWidth = mesh2fab::AddColumn<vtkDoubleArray>(joints, "TenonWidthMm");
  auto* tenonLength = mesh2fab::AddColumn<vtkDoubleArray>(joints, "TenonLengthMm");
  // How joint forming made each joint, where it ran.
  auto* jointStatus = vtkStringArray::SafeDownCast(
    input->GetFieldData()->GetAbstractArray(mesh2fab::arrays::JointStatus));
  auto* jointNote = vtkStringArray::SafeDownCast(
    input->GetFieldData()->GetAbstractArray(mesh2fab::arrays::JointNote));
  const auto contacts = static_cast<vtkIdType>(model.contacts.size());
  if (!jointStatus || !jointNote || jointStatus->GetNumberOfValues() != contacts ||
    jointNote->GetNumberOfValues() != contacts)
  {
    jointStatus = jointNote = nullptr;
  }
  vtkStringArray* status = jointStatus ? mesh2fab::AddColumn<vtkStringArray>(joints, "Status") : nullptr;
  vtkStringArray* note = jointStatus ? mesh2fab::AddColumn<vtkStringArray>(joints, "Note") : nullptr;
  for (const mesh2fab::JointListRow& row : mesh2fab::jointList(model, options))
  {
    contact->InsertNextValue(row.contact);
    partA->InsertNextValue(partName(row.parts[0]));
    partB->InsertNextValue(partName(row.parts[1]));
    type->InsertNextValue(row.type);
    tenon->InsertNextValue(partName(row.tenon));
    mortise->InsertNextValue(partName(row.mortise));
    confidence->InsertNextValue(row.confidence);
    ambiguous->InsertNextValue(row.ambiguous ? 1 : 0);
    angle->InsertNextValue(model.contacts[static_cast<std::size_t>(row.contact)].angle);
    tenonThickness->InsertNextValue(row.tenonThickness * mm);
    tenonWidth->InsertNextValue(row.tenonWidth * mm);
    tenonLength->InsertNextValue(row.tenonLength * mm);
    if (status)
    {
      status->InsertNextValue(jointStatus->GetValue(row.contact));
      note->InsertNextValue(jointNote->GetValue(row.contact));
    }
  }
  if (!model.jointsInferred &&
    std::all_of(model.contacts.begin(),
      model.contacts.end(),
      [](const mesh2fab::Contact& c) { return c.jointType.empty(); }))
  {
    vtkWarningMacro(<< "The model has no joints: the joint list names the contacts only; run "
                       "Mesh2Fab Joint Inference first.");
  }
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMesh2FabFabricationSpecification::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MillimetresPerUnit: " << this->MillimetresPerUnit << "\n";
  os << indent << "TenonThicknessFraction: " << this->TenonThicknessFraction << "\n";
  os << indent << "TenonWidthFraction: " << this->TenonWidthFraction << "\n";
  os << indent << "TenonDepthFraction: " << this->TenonDepthFraction << "\n";
}
