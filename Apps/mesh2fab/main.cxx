// mesh2fab: the command line of Mesh2Fab.
//
//   mesh2fab analyze INPUT [--out DIR] [--overwrite] [--up x|y|z|auto]
//   mesh2fab suggest INPUT [--database FILE.vtpc] [--fixed name=material,...] [--out DIR]
//   mesh2fab reform INPUT --to wood|metal|flip [--parts name=material,...] [--database FILE.vtpc]
//   mesh2fab generate --category C --style S --seed N [--out DIR]
//   mesh2fab database build --out FILE.vtpc [--default] [--scale N] [--tags-root DIR] [MODEL_FOLDER...]
//   mesh2fab database info [FILE.vtpc]
//
// Exit codes: 0 success, 1 internal failure, 2 bad usage or bad input.
#include "Picture.h"

#include "vtkMesh2FabAngleOptimization.h"
#include "vtkMesh2FabArrayNames.h"
#include "vtkMesh2FabDatabase.h"
#include "vtkMesh2FabDesignCheck.h"
#include "vtkMesh2FabFabricationWriter.h"
#include "Workshop.h"
#include "vtkMesh2FabFurnitureSource.h"
#include "vtkMesh2FabJointForming.h"
#include "vtkMesh2FabJointInference.h"
#include "vtkMesh2FabMaterialSuggestion.h"
#include "vtkMesh2FabModel.h"
#include "vtkMesh2FabPackage.h"
#include "vtkMesh2FabPartAnalysis.h"
#include "vtkMesh2FabPartReader.h"
#include "vtkMesh2FabReform.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkVariant.h"
#include "vtkXMLPolyDataWriter.h"

#include "AngleOptimization.h"
#include "Furniture.h"
#include "Joints.h"
#include "ObjParts.h"
#include "StagedFolder.h"
#include "PartAnalysis.h"
#include "Stock.h"
#include "TagFile.h"
#include "Training.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <vtksys/Directory.hxx>

#if defined(__GLIBC__)
#include <malloc.h>
#endif
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <iomanip>
#include <iostream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

using mesh2fab::csvQuote;
using mesh2fab::writeContactsCsv;
using mesh2fab::writePartsCsv;
using mesh2fab::writeTableCsv;
using mesh2fab::writeVtp;

namespace
{

constexpr int ExitSuccess = 0;
constexpr int ExitInternal = 1;
constexpr int ExitBadInput = 2;

// A stop asked for (SIGINT, SIGTERM, SIGHUP): the running stage is aborted
// at its next progress report, nothing more is written, the staging folder is
// removed and the previous package is left as it was; the exit status is
// 128 + the signal's number. A second signal stops the program at once.
volatile std::sig_atomic_t interruptedBy = 0;

extern "C" void onInterrupt(int signal)
{
  interruptedBy = signal;
  std::signal(signal, SIG_DFL);
}

bool interrupted()
{
  if (interruptedBy != 0)
  {
    std::cerr << "\nmesh2fab: interrupted; nothing written\n";
    return true;
  }
  return false;
}

// Collects a filter's errors and warnings, and shows its progress on a terminal.
struct Listener
{
  std::vector<std::string> errors;
  std::vector<std::string> warnings;
  std::size_t reported = 0; // warnings run() has printed and put in the report
  std::string stage;
  bool terminal = isatty(STDERR_FILENO) != 0;

  static void onEvent(vtkObject* caller, unsigned long event, void* clientData, void* callData)
  {
    auto* self = static_cast<Listener*>(clientData);
    if (event == vtkCommand::ProgressEvent)
    {
      if (interruptedBy != 0)
      {
        if (auto* algorithm = vtkAlgorithm::SafeDownCast(caller))
        {
          algorithm->SetAbortExecute(1);
        }
        return;
      }
      if (self->terminal)
      {
        const double f = *static_cast<double*>(callData);
        std::cerr << "\r" << self->stage << " " << std::setw(3) << static_cast<int>(100 * f) << "%"
                  << std::flush;
      }
      return;
    }
    const std::string text = callData ? static_cast<const char*>(callData) : "";
    // VTK's messages start with the class and address: keep what follows.
    const auto cut = text.find("): ");
    std::string message = cut == std::string::npos ? text : text.substr(cut + 3);
    message.erase(message.find_last_not_of(" \n\r\t") + 1);
    (event == vtkCommand::ErrorEvent ? self->errors : self->warnings).push_back(message);
  }

  void watch(vtkObject* object)
  {
    vtkNew<vtkCallbackCommand> command;
    command->SetCallback(&Listener::onEvent);
    command->SetClientData(this);
    object->AddObserver(vtkCommand::ErrorEvent, command);
    object->AddObserver(vtkCommand::WarningEvent, command);
    object->AddObserver(vtkCommand::ProgressEvent, command);
    // The executive's "returned failure for request" repeats the filter's own
    // error, which is printed as a message of ours: not VTK's dump of it.
    if (auto* algorithm = vtkAlgorithm::SafeDownCast(object))
    {
      algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, vtkNew<vtkCallbackCommand>());
    }
  }

  void endStage()
  {
    if (this->terminal && !this->stage.empty())
    {
      std::cerr << "\r" << this->stage << " done\n";
    }
  }

  // Runs one stage: watches and updates `algorithm`, records its seconds in
  // report["stages"][key]; returns false, the errors printed, when it failed.
  bool run(vtkAlgorithm* algorithm, const char* label, const char* key, nlohmann::json& report)
  {
    this->watch(algorithm);
    this->stage = label;
    const auto start = std::chrono::steady_clock::now();
    algorithm->Update();
    if (interrupted())
    {
      return false;
    }
    this->endStage();
    report["stages"][key]["seconds"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (; this->reported < this->warnings.size(); ++this->reported)
    {
      std::cerr << "mesh2fab: warning: " << this->warnings[this->reported] << "\n";
      report["warnings"].push_back(this->warnings[this->reported]);
    }
    for (const auto& e : this->errors)
    {
      std::cerr << "mesh2fab: " << e << "\n";
    }
    return this->errors.empty();
  }
};

// The output folder a run made: removed again, when the run ends, if it is
// still empty (a run that failed or was stopped leaves no trace of itself;
// a folder the user gave is never removed).
struct MadeFolder
{
  std::string path;
  ~MadeFolder()
  {
    if (!this->path.empty())
    {
      std::error_code ec;
      if (std::filesystem::is_directory(this->path, ec) && std::filesystem::is_empty(this->path, ec) && !ec)
      {
        std::filesystem::remove(this->path, ec);
      }
    }
  }
};

// Prepares the output folder; refuses a non-empty one unless overwriting is asked.
bool prepareOutput(const std::string& folder, bool overwrite, std::string& error, MadeFolder& made)
{
  if (vtksys::SystemTools::FileExists(folder))
  {
    if (!vtksys::SystemTools::FileIsDirectory(folder))
    {
      error = "'" + folder + "' exists and is not a folder";
      return false;
    }
    vtksys::Directory dir;
    dir.Load(folder);
    if (dir.GetNumberOfFiles() > 2 && !overwrite)
    {
      error = "the output folder '" + folder +
        "' exists and is not empty; pass --overwrite to replace its files";
      return false;
    }
  }
  else if (!vtksys::SystemTools::MakeDirectory(folder))
  {
    error = "cannot create the output folder '" + folder + "'";
    return false;
  }
  else
  {
    made.path = folder;
  }
  // Whether it can be written is found by making the staging folder of the
  // package (mesh2fab::StagedFolder), a new name that follows no link.
  return true;
}

// Begins the package in the prepared output folder: `staged` is `options`
// with the staging folder as its output.
template <class Options>
bool beginPackage(const Options& options,
  mesh2fab::StagedFolder& package,
  Options& staged,
  std::string& error)
{
  const mesh2fab::Status status = package.begin(options.out);
  if (!status)
  {
    error = status.message();
    return false;
  }
  staged = options;
  staged.out = package.path();
  return true;
}

// The picture's up axis: the one asked for, else the model's own
// (ModelUpAxis: the reader's for OBJ input, the angle stage's), else Z.
int upAxisFor(const std::string& choice, vtkPolyData* model)
{
  if (choice == "x" || choice == "y" || choice == "z")
  {
    return choice[0] - 'x';
  }
  if (vtkDataArray* up = model->GetFieldData()->GetArray(mesh2fab::arrays::ModelUpAxis))
  {
    if (up->GetNumberOfTuples() > 0 && up->GetNumberOfComponents() == 3)
    {
      int axis = 0;
      for (int k = 1; k < 3; ++k)
      {
        axis = std::abs(up->GetComponent(0, k)) > std::abs(up->GetComponent(0, axis)) ? k : axis;
      }
      if (up->GetComponent(0, axis) != 0.0)
      {
        return axis;
      }
    }
  }
  return 2;
}

// The design check's figures and verdicts for report.json.
nlohmann::json designCheckSummary(vtkMesh2FabDesignCheck* check)
{
  nlohmann::json checks;
  vtkPolyData* out = check->GetOutput();
  vtkFieldData* fd = out->GetFieldData();
  const double* box = check->GetBoxRatio();
  checks["hd95"] = check->GetHD95();
  checks["box_ratio"] = { box[0], box[1], box[2] };
  checks["floor_depth"] = check->GetFloorDepth();
  checks["feet_lift"] = check->GetFeetLift();
  checks["lifted_feet"] = check->GetLiftedFeet();
  checks["floating_parts"] = check->GetFloatingParts();
  checks["input_floating_parts"] =
    fd->GetArray(mesh2fab::arrays::DesignInputFloatingParts)->GetComponent(0, 0);
  checks["max_interference"] = check->GetMaxInterference();
  checks["colliding_pairs"] = check->GetCollidingPairs();
  checks["open_parts"] = check->GetOpenParts();
  checks["off_stock_parts"] = check->GetOffStockParts();
  auto* names = vtkStringArray::SafeDownCast(fd->GetAbstractArray(mesh2fab::arrays::DesignChecks));
  vtkDataArray* passed = fd->GetArray(mesh2fab::arrays::DesignCheckPassed);
  nlohmann::json verdicts = nlohmann::json::object();
  for (vtkIdType k = 0; names && passed && k < names->GetNumberOfValues(); ++k)
  {
    verdicts[names->GetValue(k)] = passed->GetComponent(k, 0) != 0.0;
  }
  checks["passed"] = verdicts;
  checks["all_passed"] = check->GetPassed();
  checks["thresholds"] = { { "hd95", check->GetHD95Limit() },
    { "box", check->GetBoxTolerance() }, { "floor", check->GetFloorTolerance() },
    { "interference", check->GetInterferenceLimit() } };
  return checks;
}

struct CommonOptions
{
  std::string input;
  std::string database;
  std::string fixed;
  std::string to = "flip";
  std::string partTargets;
  std::string out = "mesh2fab-out";
  bool overwrite = false;
  std::string up = "auto";
  bool picture = true;
  bool tags = true;
  bool angles = true;
  double angleThreshold = 0.0; // the filter's default (main)
  bool paperAngles = false;
  bool paperJoints = false;
  double sawnKinkAngle = 20.0;
  double millimetresPerUnit = 0.0; // 0: from --units
  std::string units = "auto";
  std::string fit = "design";
  bool check = true;
  std::string stock;
  bool forming = true;
  bool refine = true;
  bool outlines = true;
  bool splitMembers = true;
  bool contactNormals = true;
  bool mouldedShells = true;
  bool keepFloor = true;
  double footAnchor = 0.25;
  double clearanceMm = 0.0; // the filter's default (main)
  std::string meshUnits = "mm";
  bool workshop = true;
  std::string catalogue;
};

// Writes model.vtp, graph.vtp, parts.csv, contacts.csv, model.png and report.json.
int writeModelOutputs(vtkPolyData* model,
  vtkPolyData* graph,
  const CommonOptions& options,
  const mesh2fab::PictureOptions& picture,
  nlohmann::json& report,
  const std::vector<std::string>& alreadyWritten = {})
{
  const std::string base = options.out + "/";
  if (!writeVtp(model, base + "model.vtp") || !writeVtp(graph, base + "graph.vtp"))
  {
    std::cerr << "mesh2fab: cannot write the model to '" << options.out << "'\n";
    return ExitInternal;
  }
  for (const auto& [file, ok] :
    { std::pair{ "parts.csv", writePartsCsv(model, base + "parts.csv") },
      std::pair{ "contacts.csv", writeContactsCsv(model, base + "contacts.csv") } })
  {
    if (!ok)
    {
      std::cerr << "mesh2fab: cannot write '" << base + file << "'\n";
      return ExitInternal;
    }
  }
  vtkFieldData* fd = model->GetFieldData();
  report["parts"] = fd->GetAbstractArray(mesh2fab::arrays::PartName)->GetNumberOfTuples();
  report["contacts"] = fd->GetArray(mesh2fab::arrays::ContactPair)->GetNumberOfTuples();
  report["repetitions"] = fd->GetArray(mesh2fab::arrays::RepetitionPair)->GetNumberOfTuples();
  report["model_scale"] = fd->GetArray(mesh2fab::arrays::ModelScale)->GetComponent(0, 0);
  std::vector<std::string> written = { "model.vtp", "graph.vtp", "parts.csv", "contacts.csv" };
  if (options.picture)
  {
    std::string error;
    if (mesh2fab::WritePicture(model, graph, picture, base + "model.png", error))
    {
      written.push_back("model.png");
    }
    else
    {
      std::cerr << "mesh2fab: no picture: " << error << "\n";
      report["warnings"].push_back("no picture: " + error);
    }
  }
  written.insert(written.end(), alreadyWritten.begin(), alreadyWritten.end());
  written.push_back("report.json");
  report["outputs"] = written;
  std::ofstream out(base + "report.json");
  out << std::setw(2) << report << "\n";
  out.flush();
  if (!out)
  {
    std::cerr << "mesh2fab: cannot write '" << base << "report.json'\n";
    return ExitInternal;
  }
  return ExitSuccess;
}

enum class Stage
{
  Analyze,
  Suggest,
  Reform,
};

int runAnalyze(const CommonOptions& given, Stage stage)
{
  CommonOptions options = given;
  // Reform to one material gives every part its target: no suggestion is needed.
  const bool suggest =
    stage == Stage::Suggest || (stage == Stage::Reform && options.to != "wood" && options.to != "metal");
  nlohmann::json report;
  report["command"] = stage == Stage::Reform ? "reform" : (stage == Stage::Suggest ? "suggest" : "analyze");
  report["input"] = options.input;
  report["version"] = "0.1.0";
  std::string error;
  if (!vtksys::SystemTools::FileExists(options.input))
  {
    std::cerr << "mesh2fab: '" << options.input << "' does not exist\n";
    return ExitBadInput;
  }
  // Written into a staging folder and moved into place when whole: a run
  // that fails or is stopped leaves the folder's previous package as it was.
  MadeFolder made; // declared first: removed (if empty) after the staging folder
  mesh2fab::StagedFolder package;
  if (!prepareOutput(given.out, given.overwrite, error, made) ||
    !beginPackage(given, package, options, error))
  {
    std::cerr << "mesh2fab: " << error << "\n";
    return ExitBadInput;
  }

  report["warnings"] = nlohmann::json::array(); // every stage's, in order
  Listener listener;
  vtkNew<vtkMesh2FabPartReader> reader;
  reader->SetFileName(options.input.c_str());
  reader->SetReadTags(options.tags);
  if (!listener.run(reader, "reading", "read", report))
  {
    return ExitBadInput;
  }

  vtkNew<vtkMesh2FabPartAnalysis> analysis;
  analysis->SetInputConnection(reader->GetOutputPort());
  const bool analysed = listener.run(analysis, "part analysis", "analyze", report);
  if (!analysed)
  {
    return ExitBadInput;
  }

  vtkPolyData* model = analysis->GetOutput();
  vtkPolyData* graph = vtkPolyData::SafeDownCast(analysis->GetOutputDataObject(1));
  // Millimetres per unit: given, or from --units, or detected from the model's size.
  double millimetresPerUnit = options.millimetresPerUnit;
  if (!(millimetresPerUnit > 0.0))
  {
    mesh2fab::parseUnits(options.units, millimetresPerUnit);
  }
  if (!(millimetresPerUnit > 0.0))
  {
    millimetresPerUnit = mesh2fab::detectMillimetresPerUnit(
      model->GetFieldData()->GetArray(mesh2fab::arrays::ModelScale)->GetComponent(0, 0));
  }
  report["millimetres_per_unit"] = millimetresPerUnit;
  // A database named here is found as the default one is, so that its
  // models come from the disk cache where an earlier run converted them
  // (its errors are the stages': missing, damaged, not a database).
  if (!options.database.empty())
  {
    setenv("MESH2FAB_DATABASE", vtksys::SystemTools::CollapseFullPath(options.database).c_str(), 1);
    options.database.clear();
  }
  vtkNew<vtkMesh2FabMaterialSuggestion> suggestion;
  if (suggest)
  {
    suggestion->SetInputConnection(analysis->GetOutputPort());
    suggestion->SetFixedMaterials(options.fixed.c_str());
    // A tagged input keeps its materials; the others are suggested.
    suggestion->SetUseInputMaterials(stage == Stage::Reform);
    if (!listener.run(suggestion, "material suggestion", "suggest", report))
    {
      return ExitBadInput;
    }
    model = suggestion->GetOutput();
    graph = vtkPolyData::SafeDownCast(suggestion->GetOutputDataObject(1));
  }
  vtkNew<vtkMesh2FabReform> reform;
  if (stage == Stage::Reform)
  {
    reform->SetInputConnection(suggest ? suggestion->GetOutputPort() : analysis->GetOutputPort());
    reform->SetTarget(options.to == "wood" ? vtkMesh2FabReform::TO_WOOD
        : options.to == "metal"            ? vtkMesh2FabReform::TO_METAL
                                           : vtkMesh2FabReform::FLIP);
    reform->SetPartTargets(options.partTargets.c_str());
    reform->SetFit(options.fit == "paper" ? vtkMesh2FabReform::FIT_PAPER : vtkMesh2FabReform::FIT_DESIGN);
    reform->SetMillimetresPerUnit(millimetresPerUnit);
    reform->SetCutOutlines(options.outlines);
    reform->SetSplitMembers(options.splitMembers);
    reform->SetContactNormals(options.contactNormals);
    if (!options.mouldedShells)
    {
      reform->SetMouldedShellDistance(0.0);
    }
    reform->SetKeepFloor(options.keepFloor);
    reform->SetFootAnchorWeight(options.footAnchor);
    reform->SetStockFile(options.stock.c_str());
    if (!listener.run(reform, "reform", "reform", report))
    {
      return ExitBadInput;
    }
    millimetresPerUnit = reform->GetUsedMillimetresPerUnit();
    report["fit"] = options.fit;
    report["reform_options"] = { { "split_members", options.splitMembers },
      { "cut_outlines", options.outlines },
      { "contact_normals", options.contactNormals },
      { "moulded_shells", options.mouldedShells },
      { "keep_floor", options.keepFloor },
      { "foot_anchor", options.footAnchor } };
    report["split_parts"] = reform->GetSplitParts();
    report["kept_sections"] = reform->GetKeptSections();
    report["moulded_parts"] = reform->GetMouldedParts();
    report["target"] = options.to;
    model = reform->GetOutput();
    graph = vtkPolyData::SafeDownCast(reform->GetOutputDataObject(1));
  }
  vtkNew<vtkMesh2FabAngleOptimization> angles;
  vtkAlgorithm* beforeJoints = reform;
  if (stage == Stage::Reform && options.angles)
  {
    angles->SetInputConnection(reform->GetOutputPort());
    angles->SetFeasibilityThreshold(options.angleThreshold);
    angles->SetPaperTargets(options.paperAngles);
    angles->SetFeasibleGainOnly(!options.paperAngles);
    angles->SetSawnKinkAngle(options.paperAngles ? 0.0 : options.sawnKinkAngle);
    angles->SetJudgeLaps(options.paperAngles);
    angles->SetUpAxis(options.up == "x" ? vtkMesh2FabAngleOptimization::UP_PLUS_X
        : options.up == "y"             ? vtkMesh2FabAngleOptimization::UP_PLUS_Y
        : options.up == "z"             ? vtkMesh2FabAngleOptimization::UP_PLUS_Z
                                        : vtkMesh2FabAngleOptimization::UP_AUTOMATIC);
    if (!listener.run(angles, "angle optimization", "angles", report))
    {
      return ExitInternal;
    }
    nlohmann::json summary;
    summary["infeasible_before"] = angles->GetInfeasibleBefore();
    summary["infeasible_after"] = angles->GetInfeasibleAfter();
    summary["assignments_solved"] = angles->GetAssignmentsSolved();
    summary["enumeration_cut"] = angles->GetTruncated();
    summary["threshold"] = options.angleThreshold;
    summary["paper_targets"] = options.paperAngles;
    summary["undone"] = angles->GetUndone();
    summary["undone_detached"] = angles->GetUndoneDetached();
    summary["sawn_contacts"] = angles->GetSawnContacts();
    summary["sawn_parts"] = angles->GetSawnParts();
    summary["sawn_kink_angle"] = options.paperAngles ? 0.0 : options.sawnKinkAngle;
    summary["laps_judged"] = options.paperAngles;
    summary["retried"] = angles->GetRetried();
    summary["retry_kept"] = angles->GetRetryKept();
    vtkFieldData* afd = angles->GetOutput()->GetFieldData();
    auto* partNames =
      vtkStringArray::SafeDownCast(afd->GetAbstractArray(mesh2fab::arrays::PartName));
    summary["broken"] = nlohmann::json::array();
    if (vtkDataArray* broken = afd->GetArray(mesh2fab::arrays::BrokenContactPair))
    {
      vtkDataArray* brokenAngle = afd->GetArray(mesh2fab::arrays::BrokenContactAngle);
      for (vtkIdType b = 0; b < broken->GetNumberOfTuples(); ++b)
      {
        const double angle = brokenAngle ? brokenAngle->GetComponent(b, 0) : std::nan("");
        summary["broken"].push_back(
          { partNames->GetValue(static_cast<vtkIdType>(broken->GetComponent(b, 0))),
            partNames->GetValue(static_cast<vtkIdType>(broken->GetComponent(b, 1))),
            std::isnan(angle) ? nlohmann::json() : nlohmann::json(angle) });
      }
    }
    if (vtkDataArray* up = afd->GetArray(mesh2fab::arrays::ModelUpAxis))
    {
      summary["up"] = { up->GetComponent(0, 0), up->GetComponent(0, 1), up->GetComponent(0, 2) };
    }
    report["angles"] = summary;
    beforeJoints = angles;
  }
  vtkNew<vtkMesh2FabJointInference> joints;
  vtkNew<vtkMesh2FabJointForming> forming; // outlives the stage: `model` may be its output
  std::vector<std::string> extraOutputs;
  if (stage == Stage::Reform)
  {
    joints->SetInputConnection(beforeJoints->GetOutputPort());
    if (options.paperJoints)
    {
      joints->SetSigmaEndness(0.0); // the paper's potential
    }
    if (!listener.run(joints, "joint inference", "joints", report))
    {
      return ExitInternal;
    }
    model = joints->GetOutput();
    graph = vtkPolyData::SafeDownCast(joints->GetOutputDataObject(1));
    report["joints"] =
      model->GetFieldData()->GetArray(mesh2fab::arrays::ContactPair)->GetNumberOfTuples();
    report["paper_joints"] = options.paperJoints;
    if (options.forming)
    {
      forming->SetInputConnection(joints->GetOutputPort());
      forming->SetClearance(options.clearanceMm);
      forming->SetMillimetresPerUnit(millimetresPerUnit);
      forming->SetRefineParts(options.refine);
      if (!listener.run(forming, "joint forming", "forming", report))
      {
        return ExitInternal;
      }
      report["formed_joints"] = forming->GetFormedJoints();
      report["unformed_joints"] = forming->GetSkippedJoints();
      report["refined_parts"] = forming->GetRefinedParts();
      report["added_parts"] = forming->GetAddedParts();
      report["trimmed_parts"] = forming->GetTrimmedParts();
      report["overlapping_pairs"] = forming->GetOverlappingPairs();
      report["moved_parts"] = forming->GetMovedParts();
      report["cuts_ahead"] = forming->GetCutsAhead();
      // How every contact is joined (cut, marked, fitted), or why it is not.
      nlohmann::json statuses = nlohmann::json::object();
      if (auto* status = vtkStringArray::SafeDownCast(
            forming->GetOutput()->GetFieldData()->GetAbstractArray(mesh2fab::arrays::JointStatus)))
      {
        for (vtkIdType c = 0; c < status->GetNumberOfValues(); ++c)
        {
          const std::string key = status->GetValue(c);
          statuses[key] = statuses.value(key, 0) + 1;
        }
      }
      report["joint_status"] = statuses;
      model = forming->GetOutput();
      graph = vtkPolyData::SafeDownCast(forming->GetOutputDataObject(1));
    }
    // The fabrication package: the parts as meshes to cut or print (in
    // millimetres), the cut list, the joint list and the markers.
    vtkNew<vtkMesh2FabFabricationWriter> writer;
    writer->SetInputData(model);
    if (options.forming)
    {
      writer->SetInputConnection(1, forming->GetOutputPort(2));
    }
    writer->SetFileName(options.out.c_str());
    writer->SetMillimetresPerUnit(millimetresPerUnit);
    writer->SetLengthUnit(options.meshUnits == "model"
        ? vtkMesh2FabFabricationWriter::MODEL_UNITS
        : vtkMesh2FabFabricationWriter::MILLIMETRES);
    writer->SetWorkshop(options.workshop);
    writer->SetCatalogueFile(options.catalogue.c_str());
    writer->WriteInPlaceOn(); // the whole folder is staged
    if (!listener.run(writer, "fabrication package", "specification", report))
    {
      return ExitInternal;
    }
    report["cut_list_rows"] = writer->GetCutList()->GetNumberOfRows();
    if (!writer->GetWorkshopSummary().empty())
    {
      report["workshop"] = nlohmann::json::parse(writer->GetWorkshopSummary());
      // The assembly, pictured: the exploded view, a picture per step, and
      // the instructions as a PDF.
      if (options.picture && writer->GetAssembly() && writer->GetExplodedView())
      {
        mesh2fab::PictureOptions look;
        look.upAxis = upAxisFor(options.up, model);
        std::vector<std::string> pictures;
        std::string error;
        const std::string folder = options.out + "/workshop";
        if (mesh2fab::WriteAssemblyPictures(
              model, writer->GetExplodedView(), writer->GetAssembly(), look, folder, pictures, error))
        {
          vtkTable* steps = writer->GetAssembly();
          std::vector<std::string> texts, pngs;
          for (vtkIdType r = 0; r < steps->GetNumberOfRows(); ++r)
          {
            texts.push_back(steps->GetValueByName(r, "Instruction").ToString());
            pngs.push_back(folder + "/" + pictures[static_cast<std::size_t>(r) + 1]);
          }
          const bool complete = report["workshop"]["assembly"].value("complete", false);
          const std::string title = "Assembly of " + std::to_string(texts.size()) + " parts" +
            (complete ? std::string() : " (no complete order: see the last steps)");
          for (const std::string& file : pictures)
          {
            extraOutputs.push_back("workshop/" + file);
          }
          if (const mesh2fab::Status drawn = mesh2fab::drawAssemblyInstructions(
                title, folder + "/exploded.png", texts, pngs, folder + "/assembly.pdf");
              drawn)
          {
            extraOutputs.push_back("workshop/assembly.pdf");
          }
          else
          {
            std::cerr << "mesh2fab: no assembly instructions: " << drawn.message() << "\n";
          }
        }
        else
        {
          std::cerr << "mesh2fab: no assembly pictures: " << error << "\n";
        }
      }
    }
    for (const std::string& file : writer->GetWrittenFiles())
    {
      extraOutputs.push_back(file);
    }
    report["database"] = mesh2fab::DefaultDatabasePath();
    // The design check: the result against the model given.
    if (options.check)
    {
      vtkNew<vtkMesh2FabDesignCheck> check;
      check->SetInputData(0, model);
      check->SetInputConnection(1, analysis->GetOutputPort());
      check->SetMillimetresPerUnit(millimetresPerUnit);
      check->SetStockFile(options.stock.c_str());
      if (!listener.run(check, "design check", "check", report))
      {
        return ExitInternal;
      }
      report["checks"] = designCheckSummary(check);
    }
  }
  report["parameters"] = { { "contact_distance", analysis->GetContactDistance() },
    { "thickness_samples", analysis->GetThicknessSamples() },
    { "thickness_bin_width", analysis->GetThicknessBinWidth() },
    { "repetition_tolerance", analysis->GetRepetitionTolerance() },
    { "seed", analysis->GetSeed() } };
  mesh2fab::PictureOptions picture;
  picture.upAxis = upAxisFor(options.up, model);
  if (stage == Stage::Reform && options.forming)
  {
    picture.markers = vtkPolyData::SafeDownCast(forming->GetOutputDataObject(2));
  }
  if (stage != Stage::Analyze)
  {
    picture.colorBy = mesh2fab::ColorBy::Material;
  }
  // The reformed model as a maker sees it: parts and joint markers; its graph
  // is in graph.vtp.
  picture.drawGraph = stage != Stage::Reform;
  const int code = writeModelOutputs(model, graph, options, picture, report, extraOutputs);
  if (code == ExitSuccess)
  {
    if (interrupted())
    {
      return ExitInternal;
    }
    if (const mesh2fab::Status moved = package.commit(); !moved)
    {
      std::cerr << "mesh2fab: " << moved.message() << "\n";
      return ExitInternal;
    }
    const char* done = stage == Stage::Reform ? "reformed "
      : suggest                               ? "suggested materials for "
                                              : "analysed ";
    std::cout << "mesh2fab: " << done << report["parts"] << " parts, " << report["contacts"]
              << " contacts, " << report["repetitions"] << " repetitions; wrote "
              << report["outputs"].size() << " files to " << given.out << "\n";
  }
  return code;
}

} // namespace

namespace
{

struct GenerateOptions
{
  std::string category = "chair";
  std::string style = "wood";
  int seed = 1;
};

int runGenerate(const CommonOptions& given, const GenerateOptions& generate)
{
  CommonOptions options = given;
  mesh2fab::FurnitureCategory category;
  mesh2fab::FurnitureStyle style;
  if (!mesh2fab::parseCategory(generate.category, category) ||
    !mesh2fab::parseStyle(generate.style, style))
  {
    std::cerr << "mesh2fab: unknown category or style\n";
    return ExitBadInput;
  }
  std::string error;
  MadeFolder made; // declared first: removed (if empty) after the staging folder
  mesh2fab::StagedFolder package;
  if (!prepareOutput(given.out, given.overwrite, error, made) ||
    !beginPackage(given, package, options, error))
  {
    std::cerr << "mesh2fab: " << error << "\n";
    return ExitBadInput;
  }
  Listener listener;
  vtkNew<vtkMesh2FabFurnitureSource> source;
  source->SetCategory(static_cast<int>(category));
  source->SetStyle(static_cast<int>(style));
  source->SetSeed(generate.seed);
  listener.watch(source);
  listener.stage = "generating";
  source->Update();
  listener.endStage();
  if (!listener.errors.empty())
  {
    std::cerr << "mesh2fab: " << listener.errors.front() << "\n";
    return ExitInternal;
  }
  nlohmann::json report;
  report["command"] = "generate";
  report["category"] = generate.category;
  report["style"] = generate.style;
  report["seed"] = generate.seed;
  report["warnings"] = listener.warnings;
  mesh2fab::PictureOptions picture;
  picture.colorBy = mesh2fab::ColorBy::Material;
  picture.upAxis = 2;
  const int code = writeModelOutputs(source->GetOutput(),
    vtkPolyData::SafeDownCast(source->GetOutputDataObject(1)),
    options,
    picture,
    report);
  if (code == ExitSuccess)
  {
    if (interrupted())
    {
      return ExitInternal;
    }
    if (const mesh2fab::Status moved = package.commit(); !moved)
    {
      std::cerr << "mesh2fab: " << moved.message() << "\n";
      return ExitInternal;
    }
    std::cout << "mesh2fab: generated a " << generate.style << " " << generate.category << " of "
              << report["parts"] << " parts and " << report["contacts"] << " tagged contacts in "
              << given.out << "\n";
  }
  return code;
}

struct DatabaseOptions
{
  std::string out;
  std::string file;
  bool includeDefault = false;
  int scale = 1;
  int seed = 2014;
  bool overwrite = false;
  std::string tagsRoot;
  std::vector<std::string> folders;
  std::string picture; // database info: the angle histograms as a PNG
};

int runDatabaseBuild(const DatabaseOptions& options)
{
  if (!options.includeDefault && options.folders.empty())
  {
    std::cerr << "mesh2fab: nothing to put in the database: give --default and/or model folders\n";
    return ExitBadInput;
  }
  {
    // Refused before any model is made (WriteDatabaseFile checks again).
    const std::string pieces =
      vtksys::SystemTools::GetFilenamePath(vtksys::SystemTools::CollapseFullPath(options.out)) + "/" +
      vtksys::SystemTools::GetFilenameWithoutLastExtension(options.out);
    for (const std::string& path : { options.out, pieces })
    {
      if (vtksys::SystemTools::PathExists(path) && !options.overwrite)
      {
        std::cerr << "mesh2fab: '" << path << "' exists; pass --overwrite to replace the database\n";
        return ExitBadInput;
      }
    }
  }
  std::vector<mesh2fab::Model> models;
  std::vector<std::string> names;
  const bool terminal = isatty(STDERR_FILENO) != 0;
  // Progress on a terminal; a stop asked for ends the run.
  auto showing = [terminal](const char* what)
  {
    return [terminal, what](double f)
    {
      if (terminal)
      {
        std::cerr << "\r" << what << " " << std::setw(3) << static_cast<int>(100 * f) << "%"
                  << (f >= 1.0 ? "\n" : "") << std::flush;
      }
      return !interrupted();
    };
  };
  std::string error;
  if (options.includeDefault &&
    !mesh2fab::GenerateDefaultModels(static_cast<std::uint64_t>(options.seed),
      options.scale,
      models,
      names,
      error,
      showing("generating")))
  {
    std::cerr << "mesh2fab: " << error << "\n";
    return ExitInternal;
  }
  if (!options.folders.empty() &&
    !mesh2fab::ReadTaggedModels(
      options.folders, options.tagsRoot, models, names, error, showing("reading")))
  {
    std::cerr << "mesh2fab: " << error << "\n";
    return interrupted() ? ExitInternal : ExitBadInput;
  }
  if (interrupted())
  {
    return ExitInternal;
  }
  if (!mesh2fab::WriteDatabaseFile(
        mesh2fab::DatabaseFromModels(models, names), options.out, error, options.overwrite))
  {
    std::cerr << "mesh2fab: " << error << "\n";
    return ExitBadInput;
  }
  std::size_t parts = 0;
  for (const auto& m : models)
  {
    parts += m.parts.size();
  }
  std::cout << "mesh2fab: wrote " << models.size() << " models (" << parts << " parts) to "
            << options.out << "\n";
  return ExitSuccess;
}

int runDatabaseInfo(const DatabaseOptions& options)
{
  using Clock = std::chrono::steady_clock;
  const std::string path = options.file.empty() ? mesh2fab::DefaultDatabasePath() : options.file;
  vtkSmartPointer<vtkPartitionedDataSetCollection> database;
  std::string error;
  auto start = Clock::now();
  if (!mesh2fab::ReadDatabaseFile(path, database, error))
  {
    std::cerr << "mesh2fab: " << error << "\n";
    return ExitBadInput;
  }
  std::vector<mesh2fab::Model> models;
  mesh2fab::Warnings warnings;
  if (!mesh2fab::ModelsFromDatabase(database, models, error, warnings))
  {
    std::cerr << "mesh2fab: '" << path << "': " << error << "\n";
    return ExitBadInput;
  }
  const double readSeconds = std::chrono::duration<double>(Clock::now() - start).count();
  std::map<std::string, int> categories;
  std::map<std::string, int> joints;
  std::size_t parts = 0, wood = 0, metal = 0, contacts = 0;
  for (const auto& m : models)
  {
    ++categories[m.category.empty() ? "(none)" : m.category];
    parts += m.parts.size();
    for (const auto& p : m.parts)
    {
      wood += p.material == mesh2fab::Material::Wood;
      metal += p.material == mesh2fab::Material::Metal;
    }
    contacts += m.contacts.size();
    for (const auto& c : m.contacts)
    {
      ++joints[c.jointType.empty() ? "(untagged)" : c.jointType];
    }
  }
  std::cout << "database " << path << "\n"
            << models.size() << " models, " << parts << " parts (" << wood << " wood, " << metal
            << " metal), " << contacts << " contacts\n";
  for (const auto& [name, count] : categories)
  {
    std::cout << "  " << name << ": " << count << "\n";
  }
  std::cout << "joints:\n";
  for (const auto& [name, count] : joints)
  {
    std::cout << "  " << name << ": " << count << "\n";
  }
  start = Clock::now();
  std::shared_ptr<const mesh2fab::TrainedDatabase> trained;
  bool trainedNow = false;
  const mesh2fab::Status status = mesh2fab::cachedTraining(models,
    mesh2fab::TrainingOptions(),
    mesh2fab::defaultCacheDirectory(),
    trained,
    trainedNow,
    warnings);
  if (!status)
  {
    std::cerr << "mesh2fab: training failed: " << status.message() << "\n";
    return ExitBadInput;
  }
  const double trainSeconds = std::chrono::duration<double>(Clock::now() - start).count();
  for (const auto& w : warnings)
  {
    std::cerr << "mesh2fab: warning: " << w << "\n";
  }
  std::cout << "read in " << readSeconds << " s; "
            << (trainedNow ? "trained" : "training from cache") << " in " << trainSeconds
            << " s: " << trained->candidates.size() << " candidates (of "
            << std::count_if(trained->parts.begin(), trained->parts.end(),
                 [](const mesh2fab::DatabasePart& p) { return p.closed; })
            << " closed parts), key " << trained->key << "\n";
  for (int h = 0; h < 2; ++h)
  {
    std::cout << (h == 0 ? "wood-wood" : "metal-metal") << " contact angles (feasibility per "
              << trained->angleBinWidth << " degrees):";
    for (double v : trained->angleHistograms[static_cast<std::size_t>(h)])
    {
      std::cout << " " << std::setprecision(2) << v;
    }
    std::cout << "\n";
  }
  if (!options.picture.empty())
  {
    std::string error;
    const std::string name = options.file.empty()
      ? std::string("the default database")
      : vtksys::SystemTools::GetFilenameName(options.file);
    if (!mesh2fab::WriteAngleHistograms(trained->angleHistograms,
          trained->angleBinWidth,
          mesh2fab::AngleOptimizationOptions().feasibilityThreshold,
          "Contact angles learned from " + name + " (" + std::to_string(models.size()) +
            " models)",
          options.picture,
          error))
    {
      std::cerr << "mesh2fab: " << error << "\n";
      return ExitInternal;
    }
    std::cout << "angle histograms drawn in " << options.picture << "\n";
  }
  return ExitSuccess;
}

} // namespace

int main(int argc, char* argv[])
{
#if defined(__GLIBC__)
  // A run is short, and allocates and frees blocks of megabytes again and
  // again (voxel grids, exact solids, sample sets). Freed memory is kept for
  // the next block instead of handed back to the system, whose fresh pages
  // cost more to fault in than much of the work done in them (on a virtual
  // machine, about 15 microseconds a page): the STEFAN chair's reform to
  // metal takes 9,000 page faults instead of 11,400, 0.89 s instead of 0.92.
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif
  for (int signal : { SIGINT, SIGTERM, SIGHUP })
  {
    std::signal(signal, onInterrupt);
  }
  // CLI11's ranges let NaN through (every comparison with it is false).
  const CLI::Validator finiteNumber(
    [](std::string& text)
    {
      char* end = nullptr;
      const double value = std::strtod(text.c_str(), &end);
      return (end && *end == '\0' && std::isfinite(value))
        ? std::string()
        : "must be a finite number, not '" + text + "'";
    },
    "FINITE");
  CLI::App app{ "Mesh2Fab: reform multi-part furniture models for wood or metal fabrication" };
  app.require_subcommand(1);
  CommonOptions options;
  // The stages' own defaults, so that the command line and ParaView agree.
  options.angleThreshold = vtkNew<vtkMesh2FabAngleOptimization>()->GetFeasibilityThreshold();
  options.clearanceMm = vtkNew<vtkMesh2FabJointForming>()->GetClearance();

  CLI::App* analyze = app.add_subcommand("analyze",
    "Stage 1 alone: part boxes, thickness, contact and repetition graphs; writes model.vtp, "
    "graph.vtp, parts.csv, contacts.csv, model.png and report.json");
  analyze
    ->add_option("input",
      options.input,
      "an OBJ file (o/g groups are parts), a folder of per-part mesh files, or a PLY/STL/VTP mesh")
    ->required();
  analyze->add_option("--out,-o", options.out, "output folder (created; must be empty)")
    ->capture_default_str();
  analyze->add_flag("--overwrite", options.overwrite, "replace files in a non-empty output folder");
  analyze->add_option("--up", options.up, "the model's up axis for the picture: x, y, z or auto")
    ->check(CLI::IsMember({ "x", "y", "z", "auto" }))
    ->capture_default_str();
  analyze->add_flag("!--no-picture", options.picture, "do not render model.png");
  analyze->add_flag("!--no-tags",
    options.tags,
    "ignore the mesh2fab-tags.json sidecar of a folder of part files (its materials, category and "
    "joints)");

  CLI::App* suggestCommand = app.add_subcommand("suggest",
    "Stages 1 and 2: part analysis, then a material for every part learnt from a tagged database "
    "(appendix A); writes what analyze writes, the picture coloured by material");
  suggestCommand->add_option("input", options.input, "the model (as for analyze)")->required();
  suggestCommand->add_option(
    "--database", options.database, "a .vtpc database (default: the installed one)");
  suggestCommand->add_option("--fixed",
    options.fixed,
    "parts whose material you fix: name=wood,name=metal (names or part ids)");
  suggestCommand->add_option("--out,-o", options.out, "output folder (created; must be empty)")
    ->capture_default_str();
  suggestCommand->add_flag(
    "--overwrite", options.overwrite, "replace files in a non-empty output folder");
  suggestCommand
    ->add_option("--up", options.up, "the model's up axis for the picture: x, y, z or auto")
    ->check(CLI::IsMember({ "x", "y", "z", "auto" }))
    ->capture_default_str();
  suggestCommand->add_flag("!--no-picture", options.picture, "do not render model.png");
  suggestCommand->add_flag("!--no-tags",
    options.tags,
    "ignore the mesh2fab-tags.json sidecar of a folder of part files (its materials, category and "
    "joints)");

  CLI::App* reformCommand = app.add_subcommand("reform",
    "Stages 1 to 3: analysis, materials (kept where the input has them, suggested elsewhere), and "
    "reform: every part replaced from the database for its target material and put back in "
    "contact");
  reformCommand->add_option("input", options.input, "the model (as for analyze, or a tagged VTP)")
    ->required();
  reformCommand
    ->add_option(
      "--to", options.to, "target material: wood, metal, or flip (wood to metal and back)")
    ->check(CLI::IsMember({ "wood", "metal", "flip" }))
    ->capture_default_str();
  reformCommand->add_option("--parts",
    options.partTargets,
    "per-part targets that override --to: name=wood,name=metal (names or part ids)");
  reformCommand->add_option(
    "--database", options.database, "a .vtpc database (default: the installed one)");
  reformCommand->add_option(
    "--fixed", options.fixed, "materials you know for the input's parts: name=wood,name=metal");
  reformCommand->add_option("--out,-o", options.out, "output folder (created; must be empty)")
    ->capture_default_str();
  reformCommand->add_flag(
    "--overwrite", options.overwrite, "replace files in a non-empty output folder");
  reformCommand
    ->add_option("--up", options.up, "the model's up axis for the picture: x, y, z or auto")
    ->check(CLI::IsMember({ "x", "y", "z", "auto" }))
    ->capture_default_str();
  reformCommand->add_flag("!--no-picture", options.picture, "do not render model.png");
  reformCommand->add_flag("!--no-tags",
    options.tags,
    "ignore the mesh2fab-tags.json sidecar of a folder of part files (its materials, category and "
    "joints)");
  reformCommand->add_flag("!--no-angles",
    options.angles,
    "skip the angle optimization (contact angles made feasible for the material)");
  reformCommand->add_flag("--paper-angles",
    options.paperAngles,
    "the paper's angle stage: infeasible angles asked for the nearest feasible bin's centre, the "
    "others held, the least objective kept even where it makes no contact feasible, no kink "
    "sawn through, and the angle of laps judged too");
  reformCommand->add_flag("--paper-joints",
    options.paperJoints,
    "the paper's joint potential: joint types learnt from the parts' boxes, distance and axis "
    "angles, not also from where the contact lies along each part");
  reformCommand
    ->add_option("--sawn-kink-angle",
      options.sawnKinkAngle,
      "wooden bars meeting end to end at an infeasible kink of at most this many degrees, in one "
      "plane, become one part sawn from one board to their outline (0: off)")
    ->check(finiteNumber)
    ->check(CLI::Range(0.0, 45.0))
    ->capture_default_str();
  reformCommand
    ->add_option("--angle-threshold",
      options.angleThreshold,
      "contacts whose angle's histogram value is below this are infeasible")
    ->check(finiteNumber)
    ->check(CLI::Range(0.0, 1.0))
    ->capture_default_str();
  reformCommand
    ->add_option("--mm-per-unit",
      options.millimetresPerUnit,
      "millimetres per model unit (1000: metres, 10: centimetres, 25.4: inches); overrides --units")
    ->check(finiteNumber)
    ->check(CLI::PositiveNumber);
  reformCommand
    ->add_option("--units", options.units, "the model's units: m, cm, mm, in, or auto (from its size)")
    ->check(CLI::IsMember({ "auto", "m", "cm", "mm", "in" }))
    ->capture_default_str();
  reformCommand
    ->add_option("--fit",
      options.fit,
      "design: replacements fitted to the original parts (the material's sections kept); paper: "
      "scaled along the longest axis only, as the paper's section 4.3")
    ->check(CLI::IsMember({ "design", "paper" }))
    ->capture_default_str();
  reformCommand
    ->add_option("--mesh-units",
      options.meshUnits,
      "lengths of parts/*.stl, model.obj and markers.vtp: mm, or model (the input's own units)")
    ->check(CLI::IsMember({ "mm", "model" }))
    ->capture_default_str();
  reformCommand->add_flag("!--no-workshop",
    options.workshop,
    "do not write workshop/ (what to buy, cutting diagrams, mass, cost, stability)");
  reformCommand->add_option("--catalogue",
    options.catalogue,
    "the stock to buy, with sizes, densities and prices (JSON, the form of Data/workshop.json)");
  reformCommand->add_option(
    "--stock", options.stock, "a stock table (JSON, the form of Data/stock.json) for fit and check");
  reformCommand->add_flag("!--no-outlines",
    options.outlines,
    "boards and sheets replacing flat parts are the database's rectangles, not cut to the parts' "
    "outlines (round tops squared)");
  reformCommand->add_flag("!--no-split-members",
    options.splitMembers,
    "reform a part made of several members in one mesh (a side frame) whole, not member by member");
  reformCommand->add_flag("!--no-contact-normals",
    options.contactNormals,
    "restore contacts on a board's face between the parts' nearest points, as the paper, not "
    "between the surfaces that face each other across the contact");
  reformCommand->add_flag("!--no-moulded-shells",
    options.mouldedShells,
    "replace a shell (a moulded seat) that no database part fits, instead of keeping its form");
  reformCommand->add_flag("!--no-floor",
    options.keepFloor,
    "restore the contacts only, as the paper, not keeping the parts that stand on the floor there");
  reformCommand
    ->add_option("--foot-anchor",
      options.footAnchor,
      "weight (1 for a contact) keeping a standing leg's foot where it stood across the floor; 0: free")
    ->check(finiteNumber)
    ->check(CLI::Range(0.0, 1000.0))
    ->capture_default_str();
  reformCommand->add_flag(
    "!--no-check", options.check, "skip the design check of the result against the input");
  reformCommand->add_flag(
    "!--no-forming", options.forming, "do not cut or mark the joints in the meshes");
  reformCommand->add_flag("!--no-refine",
    options.refine,
    "do not resize parts that cannot hold their tenon joints before cutting");
  reformCommand
    ->add_option(
      "--clearance", options.clearanceMm, "fit clearance between tenon and mortise, in millimetres")
    ->check(finiteNumber)
    ->check(CLI::Range(0.0, 100.0))
    ->capture_default_str();

  GenerateOptions generate;
  CLI::App* generateCommand = app.add_subcommand("generate",
    "Build one tagged piece of procedural furniture (the models of the example database) and "
    "write it as analyze does, coloured by material");
  generateCommand->add_option("--category", generate.category, "chair, table, bed or cabinet")
    ->check(CLI::IsMember({ "chair", "table", "bed", "cabinet" }))
    ->capture_default_str();
  generateCommand->add_option("--style", generate.style, "wood, metal or mixed")
    ->check(CLI::IsMember({ "wood", "metal", "mixed" }))
    ->capture_default_str();
  generateCommand->add_option("--seed", generate.seed, "chooses the design and its dimensions")
    ->capture_default_str();
  generateCommand->add_option("--out,-o", options.out, "output folder (created; must be empty)")
    ->capture_default_str();
  generateCommand->add_flag(
    "--overwrite", options.overwrite, "replace files in a non-empty output folder");
  generateCommand->add_flag("!--no-picture", options.picture, "do not render model.png");

  DatabaseOptions database;
  CLI::App* databaseCommand = app.add_subcommand("database", "Build or describe a tagged database");
  databaseCommand->require_subcommand(1);
  CLI::App* build = databaseCommand->add_subcommand("build",
    "Write a .vtpc database of the generated default mix and/or of tagged model folders "
    "(each a folder of part files with a mesh2fab-tags.json sidecar)");
  build->add_option("--out,-o", database.out, "the .vtpc file to write")->required();
  build->add_flag("--default",
    database.includeDefault,
    "include the generated mix of the paper: 83 chairs, 32 tables, 19 beds, 18 cabinets");
  build->add_option("--scale", database.scale, "multiply the default mix (10, 100 for benchmarks)")
    ->check(CLI::Range(1, 1000))
    ->capture_default_str();
  build->add_option("--seed", database.seed, "first seed of the default mix")
    ->capture_default_str();
  build->add_flag("--overwrite", database.overwrite, "replace an existing file");
  build->add_option("--tags-root", database.tagsRoot,
      "tag files kept apart from the models: each DIR/<path>/mesh2fab-tags.json tags the model "
      "folder <folder>/<path> (the folders given are then collections of models)")
    ->check(CLI::ExistingDirectory);
  build->add_option("folders", database.folders, "tagged model folders to add")
    ->check(CLI::ExistingDirectory);
  CLI::App* info = databaseCommand->add_subcommand(
    "info", "Describe a database (the default one when no file is named) and train it (cached)");
  info->add_option("file", database.file, "the .vtpc database");
  info->add_option("--picture",
    database.picture,
    "also draw the wood-wood and metal-metal contact angle histograms (feasibility per bin, the "
    "angle stage's threshold as a line) into this PNG");

  try
  {
    app.parse(argc, argv);
  }
  catch (const CLI::ParseError& e)
  {
    const int code = app.exit(e);
    return code == 0 ? ExitSuccess : ExitBadInput;
  }
  // The exit status of an interrupted run is the shell's: 128 + the signal.
  auto finish = [](int code)
  { return code != ExitSuccess && interruptedBy != 0 ? 128 + interruptedBy : code; };
  try
  {
    if (analyze->parsed())
    {
      return finish(runAnalyze(options, Stage::Analyze));
    }
    if (suggestCommand->parsed())
    {
      return finish(runAnalyze(options, Stage::Suggest));
    }
    if (reformCommand->parsed())
    {
      return finish(runAnalyze(options, Stage::Reform));
    }
    if (generateCommand->parsed())
    {
      return finish(runGenerate(options, generate));
    }
    if (build->parsed())
    {
      return finish(runDatabaseBuild(database));
    }
    if (info->parsed())
    {
      return finish(runDatabaseInfo(database));
    }
  }
  catch (const std::exception& e)
  {
    std::cerr << "mesh2fab: internal error: " << e.what() << "\n";
    return ExitInternal;
  }
  return ExitBadInput;
}
