// The fabrication package of the five-box table: files, millimetres, model
// units, a formed chair's markers, a folder that is not empty, bad input.
#include "Mesh2FabTestUtilities.h"

#include "vtkMesh2FabFabricationWriter.h"
#include "vtkMesh2FabFurnitureSource.h"
#include "vtkMesh2FabJointForming.h"
#include "vtkMesh2FabJointInference.h"
#include "vtkMesh2FabPartAnalysis.h"

#include "vtkSTLReader.h"
#include "vtkXMLPolyDataReader.h"

#include <vtksys/Directory.hxx>
#include <vtksys/SystemTools.hxx>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace
{
using mesh2fab_test::Run;

std::string Text(const std::string& file)
{
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The extents of an STL file's bounding box.
std::array<double, 3> Extent(const std::string& file)
{
  vtkNew<vtkSTLReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  double b[6];
  reader->GetOutput()->GetBounds(b);
  return { { b[1] - b[0], b[3] - b[2], b[5] - b[4] } };
}

bool Near(double a, double b, double tolerance)
{
  return std::abs(a - b) <= tolerance;
}

int FileCount(const std::string& folder)
{
  vtksys::Directory directory;
  directory.Load(folder);
  int count = 0;
  for (unsigned long k = 0; k < directory.GetNumberOfFiles(); ++k)
  {
    const std::string name = directory.GetFile(k);
    count += (name != "." && name != "..") ? 1 : 0;
  }
  return count;
}
} // namespace

int TestMesh2FabFabricationWriter(int, char*[])
{
  char pattern[] = "/tmp/mesh2fab-package-XXXXXX";
  const std::string work = mkdtemp(pattern);

  // The five-box table in metres: legs 0.05 x 0.05 x 0.7, a 1.0 x 0.6 x 0.03 top.
  vtkNew<vtkMesh2FabPartAnalysis> analysis;
  analysis->SetInputData(mesh2fab_test::FiveBoxTable());
  const std::string package = work + "/table"; // made by the writer
  vtkNew<vtkMesh2FabFabricationWriter> writer;
  writer->SetInputConnection(analysis->GetOutputPort());
  writer->SetFileName(package.c_str());
  std::size_t warnings = 0;
  M2F_CHECK(Run(writer, &warnings) == 0);
  // The model has no joints yet, and no materials for the workshop to plan.
  M2F_CHECK(warnings == 2);
  M2F_CHECK((writer->GetWrittenFiles() ==
    std::vector<std::string>{ "cutlist.csv", "joints.csv", "workshop/purchases.csv", "workshop/parts.csv",
      "workshop/stability.csv", "workshop/assembly.csv", "workshop/drawings.pdf", "workshop/drawings/",
      "model.obj", "parts/", "package.json" }));
  M2F_CHECK(writer->GetUsedMillimetresPerUnit() == 1000.0); // a table of 0.73: metres
  M2F_CHECK(FileCount(package + "/parts") == 5);
  M2F_CHECK(FileCount(package) == 7); // and the manifest of the package
  // In millimetres, the unit named in the files.
  const auto leg = Extent(package + "/parts/00_part_0.stl");
  M2F_CHECK(Near(leg[0], 50.0, 1e-3) && Near(leg[1], 50.0, 1e-3) && Near(leg[2], 700.0, 1e-3));
  const auto top = Extent(package + "/parts/04_part_4.stl");
  M2F_CHECK(Near(top[0], 1000.0, 1e-3) && Near(top[1], 600.0, 1e-3) && Near(top[2], 30.0, 1e-3));
  M2F_CHECK(Text(package + "/parts/00_part_0.stl").rfind("Mesh2Fab, millimetres, part part_0", 0) == 0);
  M2F_CHECK(Text(package + "/model.obj").rfind("# Mesh2Fab model: one object per part, lengths in millimetres", 0) == 0);
  const std::string json = Text(package + "/package.json");
  M2F_CHECK(json.find("\"unit\": \"mm\"") != std::string::npos);
  M2F_CHECK(json.find("\"file\": \"parts/04_part_4.stl\"") != std::string::npos);
  M2F_CHECK(Text(package + "/cutlist.csv").find("length_mm") != std::string::npos);
  M2F_CHECK(writer->GetCutList()->GetNumberOfRows() == 2);

  // Written again: the folder is not empty, so it is refused and left as it was.
  std::ofstream(package + "/notes.txt") << "the user's own file\n";
  writer->SetLengthUnit(vtkMesh2FabFabricationWriter::MODEL_UNITS);
  std::string error;
  M2F_CHECK(Run(writer, nullptr, &error) == 1);
  M2F_CHECK(error.find("not empty") != std::string::npos);
  M2F_CHECK(Near(Extent(package + "/parts/00_part_0.stl")[2], 700.0, 1e-3));
  // With Overwrite, the package is replaced (in model units now) and the
  // user's file kept.
  writer->OverwriteOn();
  M2F_CHECK(Run(writer) == 0);
  M2F_CHECK(Near(Extent(package + "/parts/00_part_0.stl")[2], 0.7, 1e-6));
  M2F_CHECK(Text(package + "/package.json").find("\"unit\": \"model\"") != std::string::npos);
  M2F_CHECK(Text(package + "/notes.txt") == "the user's own file\n");
  // Centimetres given: 0.7 cm is 7 mm.
  writer->SetLengthUnit(vtkMesh2FabFabricationWriter::MILLIMETRES);
  writer->SetMillimetresPerUnit(10.0);
  M2F_CHECK(Run(writer) == 0);
  M2F_CHECK(Near(Extent(package + "/parts/00_part_0.stl")[2], 7.0, 1e-4));

  // A formed wooden chair: every part a file, the markers written in millimetres.
  vtkSmartPointer<vtkMesh2FabJointForming> forming =
    mesh2fab_test::FormedChair(vtkMesh2FabFurnitureSource::WOOD, 41);
  vtkNew<vtkMesh2FabFabricationWriter> chairWriter;
  chairWriter->SetInputConnection(forming->GetOutputPort());
  chairWriter->SetInputConnection(1, forming->GetOutputPort(2));
  const std::string chairPackage = work + "/chair";
  chairWriter->SetFileName(chairPackage.c_str());
  M2F_CHECK(Run(chairWriter) == 0);
  const vtkIdType parts = forming->GetOutput()
                            ->GetFieldData()
                            ->GetAbstractArray(mesh2fab::arrays::PartName)
                            ->GetNumberOfTuples();
  M2F_CHECK(FileCount(chairPackage + "/parts") == parts);
  vtkNew<vtkXMLPolyDataReader> markers;
  markers->SetFileName((chairPackage + "/markers.vtp").c_str());
  markers->Update();
  vtkPolyData* formedMarkers = vtkPolyData::SafeDownCast(forming->GetOutputDataObject(2));
  M2F_CHECK(markers->GetOutput()->GetNumberOfPoints() == formedMarkers->GetNumberOfPoints());
  if (formedMarkers->GetNumberOfPoints() > 0)
  {
    const double mm = chairWriter->GetUsedMillimetresPerUnit();
    M2F_CHECK(Near(markers->GetOutput()->GetLength(), mm * formedMarkers->GetLength(),
      1e-6 * mm * formedMarkers->GetLength()));
  }

  // The chair's workshop: what to buy, the diagrams, the totals in package.json.
  for (const char* file : { "purchases.csv", "parts.csv", "stability.csv", "assembly.csv", "cutting.svg",
         "cutting.pdf", "cutting.png", "drawings.pdf" })
  {
    M2F_CHECK(vtksys::SystemTools::FileExists(chairPackage + "/workshop/" + file));
  }
  M2F_CHECK(Text(chairPackage + "/workshop/purchases.csv").rfind("item,size_mm,count,cost,used,optimal", 0) == 0);
  M2F_CHECK(Text(chairPackage + "/package.json").find("\"tipping_angle\"") != std::string::npos);
  M2F_CHECK(chairWriter->GetWorkshopSummary().find("\"mass_kg\"") != std::string::npos);
  // Without it, no workshop folder; a catalogue that cannot be read is an error.
  chairWriter->WorkshopOff();
  chairWriter->OverwriteOn();
  M2F_CHECK(Run(chairWriter) == 0);
  M2F_CHECK(!vtksys::SystemTools::FileExists(chairPackage + "/workshop/purchases.csv"));
  M2F_CHECK(chairWriter->GetWorkshopSummary().empty());
  chairWriter->WorkshopOn();
  chairWriter->SetCatalogueFile((work + "/no_catalogue.json").c_str());
  M2F_CHECK(Run(chairWriter, nullptr, &error) == 1);
  M2F_CHECK(error.find("CatalogueFile: cannot read the catalogue") != std::string::npos);

  // Bad input: no folder named, a file named, a model not analysed.
  {
    vtkNew<vtkMesh2FabFabricationWriter> bad;
    bad->SetInputConnection(analysis->GetOutputPort());
    M2F_CHECK(Run(bad, nullptr, &error) == 1);
    M2F_CHECK(error.find("FileName") != std::string::npos);
    const std::string file = work + "/a_file";
    std::ofstream(file) << "x";
    bad->SetFileName(file.c_str());
    M2F_CHECK(Run(bad, nullptr, &error) == 1);
    M2F_CHECK(error.find("is a file") != std::string::npos);
    M2F_CHECK(Text(file) == "x");
    bad->SetInputData(mesh2fab_test::FiveBoxTable());
    bad->SetFileName((work + "/raw").c_str());
    M2F_CHECK(Run(bad, nullptr, &error) == 1);
    M2F_CHECK(error.find("not an analysed") != std::string::npos);
    M2F_CHECK(!vtksys::SystemTools::FileExists(work + "/raw")); // nothing left behind
  }
  vtksys::SystemTools::RemoveADirectory(work);
  return EXIT_SUCCESS;
}
