#include "vtkMesh2FabFabricationWriter.h"

#include "vtkMesh2FabArrayNames.h"
#include "vtkMesh2FabFabricationSpecification.h"
#include "vtkMesh2FabModel.h"
#include "vtkMesh2FabPackage.h"
#include "vtkMesh2FabWorkshop.h"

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
// The workshop plan of a model into `base`/workshop/: its tables, its
// cutting diagrams, and its totals in `summary`.
bool writeWorkshop(const std::string& base, const mesh2fab::PolyDataModel& read, const char* catalogueFile,
  double mm, nlohmann::json& summary, std::vector<std::string>& written, mesh2fab::Warnings& warnings,
  vtkSmartPointer<vtkTable>& assemblyTable, vtkSmartPointer<vtkPolyData>& exploded, std::string& error)
{
  mesh2fab::Catalogue storage;
  const mesh2fab::Catalogue* catalogue = nullptr;
  if (!mesh2fab::WorkshopCatalogue(catalogueFile, storage, catalogue, error))
  {
    error = "CatalogueFile: " + error;
    return false;
  }
  mesh2fab::WorkshopOptions options;
  options.millimetresPerUnit = mm;
  mesh2fab::WorkshopPlan plan;
  if (const mesh2fab::Status status =
        mesh2fab::planWorkshop(read.model, *catalogue, options, plan, warnings);
      !status)
  {
    error = "Cannot plan the workshop: " + status.message() + ".";
    return false;
  }
  const std::string folder = base + "workshop";
  if (!vtksys::SystemTools::MakeDirectory(folder))
  {
    error = "Cannot make the folder '" + folder + "'.";
    return false;
  }
  const std::pair<const char*, vtkSmartPointer<vtkTable>> tables[] = {
    { "workshop/purchases.csv", mesh2fab::PurchaseTable(plan) },
    { "workshop/parts.csv", mesh2fab::WorkshopPartTable(plan, read.model) },
    { "workshop/stability.csv", mesh2fab::StabilityTable(plan) },
    { "workshop/assembly.csv", mesh2fab::AssemblyTable(plan, read.model) },
  };
  assemblyTable = tables[3].second;
  exploded = mesh2fab::ExplodedView(plan, read.model);
  for (const auto& [file, table] : tables)
  {
    if (!mesh2fab::writeTableCsv(table, base + file))
    {
      error = "Cannot write '" + base + file + "'.";
      return false;
    }
    written.emplace_back(file);
  }
  std::vector<std::string> names;
  for (const mesh2fab::Part& part : read.model.parts)
  {
    names.push_back(part.name);
  }
  if (!plan.sheets.empty() || !plan.bars.empty())
  {
    if (const mesh2fab::Status drawn = mesh2fab::drawCuttingDiagrams(
          plan, names, base + "workshop/cutting.svg", base + "workshop/cutting.pdf",
          base + "workshop/cutting.png");
        !drawn)
    {
      error = "Cannot draw the cutting diagrams: " + drawn.message() + ".";
      return false;
    }
    written.emplace_back("workshop/cutting.svg");
    written.emplace_back("workshop/cutting.pdf");
    written.emplace_back("workshop/cutting.png");
  }
  // A drawing per distinct part.
  const std::string drawings = base + "workshop/drawings";
  std::vector<std::string> svgs;
  if (!vtksys::SystemTools::MakeDirectory(drawings))
  {
    error = "Cannot make the folder '" + drawings + "'.";
    return false;
  }
  if (const mesh2fab::Status drawn =
        mesh2fab::drawPartDrawings(read.model, mm, base + "workshop/drawings.pdf", drawings, svgs, drawings);
      !drawn)
  {
    error = "Cannot draw the parts: " + drawn.message() + ".";
    return false;
  }
  written.emplace_back("workshop/drawings.pdf");
  written.emplace_back("workshop/drawings/");
  nlohmann::json purchases = nlohmann::json::array();
  for (const mesh2fab::Purchase& p : plan.purchases)
  {
    purchases.push_back({ { "item", p.item }, { "size_mm", p.size }, { "count", p.count },
      { "cost", p.cost }, { "used", p.used }, { "optimal", p.optimal } });
  }
  const mesh2fab::Stability& st = plan.stability;
  nlohmann::json support = nlohmann::json::array();
  for (const Eigen::Vector3d& q : st.support)
  {
    support.push_back({ q.x(), q.y(), q.z() });
  }
  nlohmann::json loads = nlohmann::json::array();
  for (const mesh2fab::LoadCase& lc : st.loads)
  {
    loads.push_back({ { "case", lc.name }, { "force_n", lc.force }, { "tips", lc.tips },
      { "margin_mm", lc.margin }, { "direction", lc.direction } });
  }
  // Parts cut from stock but on no sheet or length and not flagged (none
  // expected), and parts without stock (no material).
  int unplaced = 0, unplanned = 0;
  for (const mesh2fab::WorkshopPart& wp : plan.parts)
  {
    const bool cut = wp.kind == mesh2fab::StockKind::Sheet || wp.kind == mesh2fab::StockKind::Length;
    unplaced += cut && wp.layout < 0 && !wp.oversize ? 1 : 0;
    unplanned += wp.kind == mesh2fab::StockKind::None ? 1 : 0;
  }
  nlohmann::json steps = nlohmann::json::array();
  for (const mesh2fab::AssemblyStep& a : plan.assembly.steps)
  {
    steps.push_back(a.text);
  }
  nlohmann::json assembly = { { "complete", plan.assembly.complete }, { "steps", steps },
    { "moves_tried", plan.assembly.moves }, { "search_bounded", plan.assembly.bounded } };
  if (!plan.assembly.complete)
  {
    assembly["blocked_reason"] = plan.assembly.reason;
  }
  summary = { { "currency", plan.currency }, { "unplaced", unplaced }, { "unplanned", unplanned },
    { "assembly", assembly }, { "mass_kg", plan.mass }, { "parts_cost", plan.partsCost },
    { "bought_cost", plan.boughtCost }, { "sheet_used", plan.sheetUsed }, { "length_used", plan.lengthUsed },
    { "sheets", plan.sheets.size() }, { "lengths", plan.bars.size() }, { "oversize", plan.oversize },
    { "purchases", purchases },
    { "stability",
      { { "known", st.known }, { "stable", st.known && st.stable }, { "rocks", st.rocks },
        { "up", { st.up.x(), st.up.y(), st.up.z() } },
        { "centre_of_mass", { st.centreOfMass.x(), st.centreOfMass.y(), st.centreOfMass.z() } },
        { "support_polygon", support },
        { "centre_of_mass_height_mm", st.height }, { "tipping_angle", st.tippingAngle },
        { "tipping_direction", st.tippingDirection }, { "tipping_force_n", st.tippingForce },
        { "loads", loads } } } };
  return true;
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
  this->SetCatalogueFile(nullptr);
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
  this->WorkshopSummary.clear();
  this->Assembly = nullptr;
  this->ExplodedView = nullptr;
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
    this->MillimetresPerUnit > 0.0 ? this->MillimetresPerUnit : mesh2fab::ModelMillimetresPerUnit(input);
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

  // The workshop plan, before the meshes are scaled to the package's unit.
  nlohmann::json workshop;
  if (this->Workshop)
  {
    mesh2fab::Warnings warnings;
    if (!writeWorkshop(base, read, this->CatalogueFile, mm, workshop, this->WrittenFiles, warnings,
          this->Assembly, this->ExplodedView, error))
    {
      return false;
    }
    for (const std::string& warning : warnings)
    {
      vtkWarningMacro(<< warning << ".");
    }
  }
  this->UpdateProgress(0.3);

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
  if (this->Workshop)
  {
    package["workshop"] = workshop;
    this->WorkshopSummary = workshop.dump();
  }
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
  os << indent << "Workshop: " << this->Workshop << "\n";
  os << indent << "CatalogueFile: " << (this->CatalogueFile ? this->CatalogueFile : "(the project's)") << "\n";
}
