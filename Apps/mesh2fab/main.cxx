// mesh2fab: the command line of Mesh2Fab.
//
//   mesh2fab analyze INPUT [--out DIR] [--overwrite] [--up x|y|z|auto]
//
// Exit codes: 0 success, 1 internal failure, 2 bad usage or bad input.
#include "Picture.h"

#include "vtkMesh2FabArrayNames.h"
#include "vtkMesh2FabPartAnalysis.h"
#include "vtkMesh2FabPartReader.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkXMLPolyDataWriter.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <vtksys/Directory.hxx>
#include <vtksys/SystemTools.hxx>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace
{

constexpr int ExitSuccess = 0;
constexpr int ExitInternal = 1;
constexpr int ExitBadInput = 2;

// Collects a filter's errors and warnings, and shows its progress on a terminal.
struct Listener
{
  std::vector<std::string> errors;
  std::vector<std::string> warnings;
  std::string stage;
  bool terminal = isatty(STDERR_FILENO) != 0;

  static void onEvent(vtkObject*, unsigned long event, void* clientData, void* callData)
  {
    auto* self = static_cast<Listener*>(clientData);
    if (event == vtkCommand::ProgressEvent)
    {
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
    const std::string message = cut == std::string::npos ? text : text.substr(cut + 3);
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
  }

  void endStage()
  {
    if (this->terminal && !this->stage.empty())
    {
      std::cerr << "\r" << this->stage << " done\n";
    }
  }
};

std::string csvQuote(const std::string& text)
{
  if (text.find_first_of(",\"\n") == std::string::npos)
  {
    return text;
  }
  std::string out = "\"";
  for (char c : text)
  {
    out += (c == '"') ? std::string("\"\"") : std::string(1, c);
  }
  return out + "\"";
}

// Prepares the output folder; refuses a non-empty one unless overwriting is asked.
bool prepareOutput(const std::string& folder, bool overwrite, std::string& error)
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
  const std::string probe = folder + "/.mesh2fab-write-test";
  std::ofstream test(probe);
  if (!test)
  {
    error = "cannot write in the output folder '" + folder + "'";
    return false;
  }
  test.close();
  vtksys::SystemTools::RemoveFile(probe);
  return true;
}

int upAxisFor(const std::string& choice, const std::string& input)
{
  if (choice == "x")
  {
    return 0;
  }
  if (choice == "y")
  {
    return 1;
  }
  if (choice == "z")
  {
    return 2;
  }
  // OBJ files (and folders of them) are Y up by convention; VTK data Z up.
  const std::string ext =
    vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameLastExtension(input));
  if (ext == ".obj" || vtksys::SystemTools::FileIsDirectory(input))
  {
    return 1;
  }
  return 2;
}

bool writeVtp(vtkPolyData* data, const std::string& file)
{
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(data);
  writer->SetFileName(file.c_str());
  writer->SetDataModeToBinary();
  return writer->Write() == 1;
}

void writePartsCsv(vtkPolyData* model, const std::string& file)
{
  std::ofstream out(file);
  vtkFieldData* fd = model->GetFieldData();
  auto* names = vtkStringArray::SafeDownCast(fd->GetAbstractArray(mesh2fab::arrays::PartName));
  vtkDataArray* extent = fd->GetArray(mesh2fab::arrays::PartOBBExtent);
  vtkDataArray* thickness = fd->GetArray(mesh2fab::arrays::PartThickness);
  vtkDataArray* ratio = fd->GetArray(mesh2fab::arrays::PartAreaRatio);
  vtkDataArray* shape = fd->GetArray(mesh2fab::arrays::PartShapeClass);
  vtkDataArray* material = fd->GetArray(mesh2fab::arrays::PartMaterial);
  const char* shapes[] = { "linear", "curvilinear", "planar", "other" };
  const char* materials[] = { "unknown", "wood", "metal" };
  out << "part,name,material,length,width,height,thickness,area_ratio,shape_class\n";
  const vtkIdType n = names ? names->GetNumberOfValues() : 0;
  for (vtkIdType p = 0; p < n; ++p)
  {
    const int s = static_cast<int>(shape->GetComponent(p, 0));
    const int m = static_cast<int>(material->GetComponent(p, 0));
    out << p << "," << csvQuote(names->GetValue(p)) << "," << materials[(m >= 0 && m <= 2) ? m : 0]
        << "," << extent->GetComponent(p, 0) << "," << extent->GetComponent(p, 1) << ","
        << extent->GetComponent(p, 2) << "," << thickness->GetComponent(p, 0) << ","
        << ratio->GetComponent(p, 0) << "," << shapes[(s >= 0 && s <= 3) ? s : 3] << "\n";
  }
}

void writeContactsCsv(vtkPolyData* model, const std::string& file)
{
  std::ofstream out(file);
  vtkFieldData* fd = model->GetFieldData();
  vtkDataArray* pair = fd->GetArray(mesh2fab::arrays::ContactPair);
  vtkDataArray* point = fd->GetArray(mesh2fab::arrays::ContactPoint);
  vtkDataArray* angle = fd->GetArray(mesh2fab::arrays::ContactAngle);
  vtkDataArray* distance = fd->GetArray(mesh2fab::arrays::ContactDistance);
  auto* names = vtkStringArray::SafeDownCast(fd->GetAbstractArray(mesh2fab::arrays::PartName));
  out << "contact,part_a,part_b,name_a,name_b,x,y,z,distance,angle_degrees\n";
  const vtkIdType e = pair ? pair->GetNumberOfTuples() : 0;
  for (vtkIdType c = 0; c < e; ++c)
  {
    const auto a = static_cast<vtkIdType>(pair->GetComponent(c, 0));
    const auto b = static_cast<vtkIdType>(pair->GetComponent(c, 1));
    const double value = angle->GetComponent(c, 0);
    out << c << "," << a << "," << b << "," << csvQuote(names->GetValue(a)) << ","
        << csvQuote(names->GetValue(b)) << "," << point->GetComponent(c, 0) << ","
        << point->GetComponent(c, 1) << "," << point->GetComponent(c, 2) << ","
        << distance->GetComponent(c, 0) << "," << (std::isnan(value) ? std::string("N/A")
                                                                     : std::to_string(value))
        << "\n";
  }
}

struct CommonOptions
{
  std::string input;
  std::string out = "mesh2fab-out";
  bool overwrite = false;
  std::string up = "auto";
  bool picture = true;
};

int runAnalyze(const CommonOptions& options)
{
  using Clock = std::chrono::steady_clock;
  nlohmann::json report;
  report["command"] = "analyze";
  report["input"] = options.input;
  report["version"] = "0.1.0";
  std::string error;
  if (!vtksys::SystemTools::FileExists(options.input))
  {
    std::cerr << "mesh2fab: '" << options.input << "' does not exist\n";
    return ExitBadInput;
  }
  if (!prepareOutput(options.out, options.overwrite, error))
  {
    std::cerr << "mesh2fab: " << error << "\n";
    return ExitBadInput;
  }

  Listener listener;
  vtkNew<vtkMesh2FabPartReader> reader;
  reader->SetFileName(options.input.c_str());
  listener.watch(reader);
  listener.stage = "reading";
  auto start = Clock::now();
  reader->Update();
  listener.endStage();
  report["stages"]["read"]["seconds"] =
    std::chrono::duration<double>(Clock::now() - start).count();
  if (!listener.errors.empty())
  {
    for (const auto& e : listener.errors)
    {
      std::cerr << "mesh2fab: " << e << "\n";
    }
    return ExitBadInput;
  }

  vtkNew<vtkMesh2FabPartAnalysis> analysis;
  analysis->SetInputConnection(reader->GetOutputPort());
  listener.watch(analysis);
  listener.stage = "part analysis";
  start = Clock::now();
  analysis->Update();
  listener.endStage();
  report["stages"]["analyze"]["seconds"] =
    std::chrono::duration<double>(Clock::now() - start).count();
  report["warnings"] = listener.warnings;
  for (const auto& w : listener.warnings)
  {
    std::cerr << "mesh2fab: warning: " << w << "\n";
  }
  if (!listener.errors.empty())
  {
    for (const auto& e : listener.errors)
    {
      std::cerr << "mesh2fab: " << e << "\n";
    }
    return ExitBadInput;
  }

  vtkPolyData* model = analysis->GetOutput();
  vtkPolyData* graph = vtkPolyData::SafeDownCast(analysis->GetOutputDataObject(1));
  const std::string base = options.out + "/";
  if (!writeVtp(model, base + "model.vtp") || !writeVtp(graph, base + "graph.vtp"))
  {
    std::cerr << "mesh2fab: cannot write the model to '" << options.out << "'\n";
    return ExitInternal;
  }
  writePartsCsv(model, base + "parts.csv");
  writeContactsCsv(model, base + "contacts.csv");
  vtkFieldData* fd = model->GetFieldData();
  report["parts"] = fd->GetAbstractArray(mesh2fab::arrays::PartName)->GetNumberOfTuples();
  report["contacts"] = fd->GetArray(mesh2fab::arrays::ContactPair)->GetNumberOfTuples();
  report["repetitions"] = fd->GetArray(mesh2fab::arrays::RepetitionPair)->GetNumberOfTuples();
  report["model_scale"] = fd->GetArray(mesh2fab::arrays::ModelScale)->GetComponent(0, 0);
  report["parameters"] = { { "contact_distance", analysis->GetContactDistance() },
    { "thickness_samples", analysis->GetThicknessSamples() },
    { "thickness_bin_width", analysis->GetThicknessBinWidth() },
    { "repetition_tolerance", analysis->GetRepetitionTolerance() },
    { "seed", analysis->GetSeed() } };

  std::vector<std::string> written = { "model.vtp", "graph.vtp", "parts.csv", "contacts.csv" };
  if (options.picture)
  {
    mesh2fab::PictureOptions picture;
    picture.upAxis = upAxisFor(options.up, options.input);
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
  written.push_back("report.json");
  report["outputs"] = written;
  std::ofstream(base + "report.json") << std::setw(2) << report << "\n";
  std::cout << "mesh2fab: analysed " << report["parts"] << " parts, " << report["contacts"]
            << " contacts, " << report["repetitions"] << " repetitions; wrote";
  for (const auto& w : written)
  {
    std::cout << " " << w;
  }
  std::cout << " to " << options.out << "\n";
  return ExitSuccess;
}

} // namespace

int main(int argc, char* argv[])
{
  CLI::App app{ "Mesh2Fab: reform multi-part furniture models for wood or metal fabrication" };
  app.require_subcommand(1);
  CommonOptions options;

  CLI::App* analyze = app.add_subcommand("analyze",
    "Stage 1 alone: part boxes, thickness, contact and repetition graphs; writes model.vtp, "
    "graph.vtp, parts.csv, contacts.csv, model.png and report.json");
  analyze->add_option("input", options.input,
           "an OBJ file (o/g groups are parts), a folder of per-part mesh files, or a PLY/STL/VTP mesh")
    ->required();
  analyze->add_option("--out,-o", options.out, "output folder (created; must be empty)")
    ->capture_default_str();
  analyze->add_flag("--overwrite", options.overwrite, "replace files in a non-empty output folder");
  analyze->add_option("--up", options.up, "the model's up axis for the picture: x, y, z or auto")
    ->check(CLI::IsMember({ "x", "y", "z", "auto" }))
    ->capture_default_str();
  analyze->add_flag("!--no-picture", options.picture, "do not render model.png");

  try
  {
    app.parse(argc, argv);
  }
  catch (const CLI::ParseError& e)
  {
    const int code = app.exit(e);
    return code == 0 ? ExitSuccess : ExitBadInput;
  }
  try
  {
    if (analyze->parsed())
    {
      return runAnalyze(options);
    }
  }
  catch (const std::exception& e)
  {
    std::cerr << "mesh2fab: internal error: " << e.what() << "\n";
    return ExitInternal;
  }
  return ExitBadInput;
}
