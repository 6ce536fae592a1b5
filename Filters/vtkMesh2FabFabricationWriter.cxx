#include "vtkMesh2FabFabricationWriter.h"

#include "vtkMesh2FabArrayNames.h"
#include "vtkMesh2FabFabricationSpecification.h"
#include "vtkMesh2FabModel.h"
#include "vtkMesh2FabPackage.h"

#include "ObjParts.h"
#include "StagedFolder.h"
#include "Stock.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <nlohmann/json.hpp>
#include <vtksys/Directory.hxx>
#include <vtksys/SystemTools.hxx>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>

vtkStandardNewMacro(vtkMesh2FabFabricationWriter);

namespace
{
// The model's own figure of millimetres per unit, or 0.
double modelMillimetresPerUnit(vtkPolyData* model)
{
  vtkFieldData* fd = model->GetFieldData();
  if (vtkDataArray* given = fd->GetArray(mesh2fab::arrays::DesignMillimetresPerUnit))
  {
    if (given->GetNumberOfTuples() > 0 && given->GetComponent(0, 0) > 0.0)
    {
      return given->GetComponent(0, 0);
    }
  }
  if (vtkDataArray* scale = fd->GetArray(mesh2fab::arrays::ModelScale))
  {
    if (scale->GetNumberOfTuples() > 0 && scale->GetComponent(0, 0) > 0.0)
    {
      return mesh2fab::detectMillimetresPerUnit(scale->GetComponent(0, 0));
    }
  }
  return 0.0;
}

// Whether a folder holds anything.
bool emptyFolder(const std::string& folder)
{
  vtksys::Directory directory;
  if (!directory.Load(folder))
  {
    return false;
  }
  for (unsigned long k = 0; k < directory.GetNumberOfFiles(); ++k)
  {
    const std::string name = directory.GetFile(k);
    if (name != "." && name != "..")
    {
      return false;
    }
  }
  return true;
}
} // namespace

//------------------------------------------------------------------------------
vtkMesh2FabFabricationWriter::vtkMesh2FabFabricationWriter()
{
  this->SetNumberOfInputPorts(2);
}

//------------------------------------------------------------------------------
vtkMesh2FabFabricationWriter::~vtkMesh2FabFabricationWriter()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
int vtkMesh2FabFabricationWriter::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkMesh2FabFabricationWriter::WriteData()
{
  this->WrittenFiles.clear();
  this->UsedMillimetresPerUnit = 0.0;
  this->CutList = nullptr;
  this->JointList = nullptr;
  auto fail = [this](const std::string& message, unsigned long code = vtkErrorCode::UserError)
  {
    vtkErrorMacro(<< message);
    this->SetErrorCode(code);
  };
  if (!this->FileName || !*this->FileName)
  {
    fail("No FileName: name the folder of the fabrication package.", vtkErrorCode::NoFileNameError);
    return;
  }
  // The model first: a bad one leaves no folder behind.
  vtkPolyData* input = vtkPolyData::SafeDownCast(this->GetInput(0));
  mesh2fab::PolyDataModel read;
  std::string error;
  if (!input || !mesh2fab::ReadModel(input, read, error))
  {
    fail("Cannot write the fabrication package: " +
      (error.empty() ? std::string("no input model") : error));
    return;
  }
  if (!read.analysed)
  {
    fail("Cannot write the fabrication package: the input is not an analysed Mesh2Fab model; "
         "run Mesh2Fab Part Analysis (and, for a package to build from, Reform, Joint Inference "
         "and Joint Forming) first.");
    return;
  }
  const double mm =
    this->MillimetresPerUnit > 0.0 ? this->MillimetresPerUnit : modelMillimetresPerUnit(input);
  if (!(mm > 0.0) || !std::isfinite(mm))
  {
    fail("Cannot write the fabrication package: the model's units are unknown; set "
         "MillimetresPerUnit.");
    return;
  }
  this->UsedMillimetresPerUnit = mm;
  const std::string folder = this->FileName;
  if (vtksys::SystemTools::FileExists(folder) && !vtksys::SystemTools::FileIsDirectory(folder))
  {
    fail("'" + folder + "' is a file: the fabrication package is a folder; name another.");
    return;
  }
  // A folder the writer made goes again if nothing could be written to it.
  struct MadeFolder
  {
    std::string path;
    bool keep = false;
    ~MadeFolder()
    {
      if (!this->path.empty() && !this->keep && emptyFolder(this->path))
      {
        vtksys::SystemTools::RemoveADirectory(this->path);
      }
    }
  } made;
  if (!vtksys::SystemTools::FileIsDirectory(folder))
  {
    if (!vtksys::SystemTools::MakeDirectory(folder))
    {
      fail("Cannot make the folder '" + folder + "'.", vtkErrorCode::CannotOpenFileError);
      return;
    }
    made.path = folder;
  }
  else if (!this->WriteInPlace && !this->Overwrite && !emptyFolder(folder))
  {
    fail("The folder '" + folder +
      "' is not empty; turn Overwrite on to replace the package in it (files of other programs "
      "are kept).");
    return;
  }
  if (this->WriteInPlace)
  {
    // An abort leaves no error to report (the error is empty then).
    if (!this->WritePackage(folder, read, error) && !error.empty())
    {
      fail(error, vtkErrorCode::CannotOpenFileError);
    }
    return;
  }
  mesh2fab::StagedFolder staged;
  if (const mesh2fab::Status begun = staged.begin(folder); !begun)
  {
    fail(begun.message(), vtkErrorCode::CannotOpenFileError);
    return;
  }
  if (!this->WritePackage(staged.path(), read, error))
  {
    // The staging folder goes with `staged`; the previous package stays.
    if (!error.empty())
    {
      fail(error, vtkErrorCode::CannotOpenFileError);
    }
    this->WrittenFiles.clear();
    return;
  }
  if (const mesh2fab::Status moved = staged.commit(); !moved)
  {
    fail(moved.message(), vtkErrorCode::CannotOpenFileError);
    this->WrittenFiles.clear();
    return;
  }
  made.keep = true;
}

//------------------------------------------------------------------------------
bool vtkMesh2FabFabricationWriter::WritePackage(
  const std::string& folder, mesh2fab::PolyDataModel& read, std::string& error)
{
  vtkPolyData* input = vtkPolyData::SafeDownCast(this->GetInput(0));
  vtkPolyData* markers = this->GetNumberOfInputConnections(1) > 0
    ? vtkPolyData::SafeDownCast(this->GetInputDataObject(1, 0))
    : nullptr;
  const double mm = this->UsedMillimetresPerUnit;
  const bool millimetres = this->LengthUnit == MILLIMETRES;
  const double factor = millimetres ? mm : 1.0;
  const std::string unit = millimetres ? "millimetres" : "model units";
  this->UpdateProgress(0.05);

  // The cut list and the joint list, their errors passed on.
  vtkNew<vtkMesh2FabFabricationSpecification> specification;
  vtkNew<vtkPolyData> copy;
  copy->ShallowCopy(input);
  specification->SetInputData(copy);
  specification->SetMillimetresPerUnit(mm);
  // Its errors and warnings, passed on as the writer's.
  struct Messages
  {
    std::string error;
    std::vector<std::string> warnings;
  } messages;
  vtkNew<vtkCallbackCommand> listen;
  listen->SetClientData(&messages);
  listen->SetCallback(
    [](vtkObject*, unsigned long event, void* client, void* call)
    {
      auto* m = static_cast<Messages*>(client);
      const std::string text = call ? static_cast<const char*>(call) : "";
      if (event == vtkCommand::ErrorEvent)
      {
        m->error = text;
      }
      else
      {
        m->warnings.push_back(text);
      }
    });
  specification->AddObserver(vtkCommand::ErrorEvent, listen);
  specification->AddObserver(vtkCommand::WarningEvent, listen);
  specification->Update();
  for (const std::string& warning : messages.warnings)
  {
    vtkWarningMacro(<< warning);
  }
  auto* cuts = vtkTable::SafeDownCast(specification->GetOutputDataObject(0));
  auto* joints = vtkTable::SafeDownCast(specification->GetOutputDataObject(1));
  if (!messages.error.empty() || !cuts || !joints)
  {
    error = "Cannot list the parts and joints: " + messages.error;
    return false;
  }
  this->CutList = cuts;
  this->JointList = joints;
  this->UpdateProgress(0.2);

  auto written = [&](const std::string& file) { this->WrittenFiles.push_back(file); };
  const std::string base = folder + "/";
  if (!mesh2fab::writeTableCsv(cuts, base + "cutlist.csv"))
  {
    error = "Cannot write '" + base + "cutlist.csv'.";
    return false;
  }
  written("cutlist.csv");
  if (!mesh2fab::writeTableCsv(joints, base + "joints.csv"))
  {
    error = "Cannot write '" + base + "joints.csv'.";
    return false;
  }
  written("joints.csv");

  // The meshes, in the package's unit.
  std::vector<mesh2fab::Part>& parts = read.model.parts;
  for (mesh2fab::Part& part : parts)
  {
    part.vertices *= factor;
  }
  if (mesh2fab::Status status = mesh2fab::writeObjParts(base + "model.obj", parts, unit); !status)
  {
    error = status.message();
    return false;
  }
  written("model.obj");
  const std::string partFolder = base + "parts";
  if (!vtksys::SystemTools::MakeDirectory(partFolder))
  {
    error = "Cannot make the folder '" + partFolder + "'.";
    return false;
  }
  nlohmann::json partList = nlohmann::json::array();
  for (std::size_t p = 0; p < parts.size(); ++p)
  {
    if (this->GetAbortExecute())
    {
      error.clear();
      return false;
    }
    this->UpdateProgress(0.3 + 0.6 * static_cast<double>(p) / static_cast<double>(parts.size()));
    const std::string file = "parts/" + std::string(p < 10 ? "0" : "") + std::to_string(p) + "_" +
      mesh2fab::fileSafeName(parts[p].name) + ".stl";
    if (mesh2fab::Status status = mesh2fab::writeStlPart(base + file, parts[p], unit); !status)
    {
      error = status.message();
      return false;
    }
    partList.push_back({ { "name", parts[p].name },
      { "material", mesh2fab::materialName(parts[p].material) }, { "file", file } });
  }
  written("parts/");

  if (markers)
  {
    vtkNew<vtkPolyData> scaled;
    scaled->DeepCopy(markers);
    if (vtkPoints* points = scaled->GetPoints())
    {
      for (vtkIdType k = 0; k < points->GetNumberOfPoints(); ++k)
      {
        double x[3];
        points->GetPoint(k, x);
        points->SetPoint(k, factor * x[0], factor * x[1], factor * x[2]);
      }
    }
    if (!mesh2fab::writeVtp(scaled, base + "markers.vtp"))
    {
      error = "Cannot write '" + base + "markers.vtp'.";
      return false;
    }
    written("markers.vtp");
  }

  // What the package holds.
  std::map<std::string, int> statuses;
  if (auto* status = vtkStringArray::SafeDownCast(
        input->GetFieldData()->GetAbstractArray(mesh2fab::arrays::JointStatus)))
  {
    for (vtkIdType c = 0; c < status->GetNumberOfValues(); ++c)
    {
      ++statuses[status->GetValue(c)];
    }
  }
  written("package.json");
  nlohmann::json package;
  package["unit"] = millimetres ? "mm" : "model";
  package["millimetres_per_unit"] = mm;
  package["parts"] = partList;
  package["cut_list_rows"] = cuts->GetNumberOfRows();
  package["joints"] = joints->GetNumberOfRows();
  package["joint_status"] = statuses;
  package["files"] = this->WrittenFiles;
  std::ofstream out(base + "package.json");
  out << std::setw(2) << package << "\n";
  out.flush();
  if (!out)
  {
    error = "Cannot write '" + base + "package.json'.";
    return false;
  }
  this->UpdateProgress(1.0);
  return true;
}

//------------------------------------------------------------------------------
void vtkMesh2FabFabricationWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Overwrite: " << this->Overwrite << "\n";
  os << indent << "LengthUnit: " << (this->LengthUnit == MILLIMETRES ? "millimetres" : "model units")
     << "\n";
  os << indent << "MillimetresPerUnit: " << this->MillimetresPerUnit << "\n";
  os << indent << "WriteInPlace: " << this->WriteInPlace << "\n";
}
