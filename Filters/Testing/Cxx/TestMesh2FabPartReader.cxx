// The part reader: OBJ groups, folders of part files, single meshes, bad files.
#include "Mesh2FabTestUtilities.h"

#include "vtkMesh2FabPartReader.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkPLYWriter.h"
#include "vtkSTLWriter.h"
#include "vtkStringArray.h"
#include "vtkTriangleFilter.h"
#include "vtkXMLPolyDataWriter.h"

#include <vtksys/SystemTools.hxx>

#include <cstdlib>
#include <fstream>

namespace
{
using mesh2fab_test::MessageObserver;

std::vector<std::string> PartNames(vtkPolyData* model)
{
  std::vector<std::string> names;
  auto* array = vtkStringArray::SafeDownCast(
    model->GetFieldData()->GetAbstractArray(mesh2fab::arrays::PartName));
  for (vtkIdType i = 0; array && i < array->GetNumberOfValues(); ++i)
  {
    names.push_back(array->GetValue(i));
  }
  return names;
}

vtkIdType PartCount(vtkPolyData* model)
{
  vtkDataArray* ids = model->GetCellData()->GetArray(mesh2fab::arrays::PartId);
  return ids ? static_cast<vtkIdType>(ids->GetRange()[1]) + 1 : 0;
}

const char* ThreeGroups = R"(# three named groups, a quad and negative indices
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
o seat
f 1 2 3 4
v 0 0 1
v 1 0 1
v 0 1 1
g back_rest
f -3/1/1 -2/2/2 -1/3/3
o leg
f 1//1 2//1 5//1
)";
} // namespace

int TestMesh2FabPartReader(int, char*[])
{
  char pattern[] = "/tmp/mesh2fab-reader-XXXXXX";
  const std::string folder = mkdtemp(pattern);
  vtkNew<MessageObserver> messages;

  // An OBJ with three named groups gives three named parts, polygons triangulated.
  const std::string obj = folder + "/three.obj";
  std::ofstream(obj) << ThreeGroups;
  {
    vtkNew<vtkMesh2FabPartReader> reader;
    reader->SetFileName(obj.c_str());
    messages->Watch(reader);
    reader->Update();
    M2F_CHECK(messages->Errors.empty());
    vtkPolyData* model = reader->GetOutput();
    M2F_CHECK((PartNames(model) == std::vector<std::string>{ "seat", "back_rest", "leg" }));
    M2F_CHECK(model->GetNumberOfCells() == 4); // the quad became two triangles
    M2F_CHECK(PartCount(model) == 3);
    M2F_CHECK(vtkMesh2FabPartReader::CanReadFile(obj.c_str()) == 1);
  }

  // A folder of one OBJ, one STL, one PLY and one VTP file: one part per file, named by it.
  const std::string parts = folder + "/parts";
  vtksys::SystemTools::MakeDirectory(parts);
  {
    std::ofstream(parts + "/a_seat.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputData(mesh2fab_test::Box(0, 0, 0, 1, 1, 1, 0));
    triangles->Update();
    vtkNew<vtkSTLWriter> stl;
    stl->SetInputConnection(triangles->GetOutputPort());
    stl->SetFileName((parts + "/b_leg.stl").c_str());
    stl->Write();
    vtkNew<vtkPLYWriter> ply;
    ply->SetInputConnection(triangles->GetOutputPort());
    ply->SetFileName((parts + "/c_back.ply").c_str());
    ply->Write();
    vtkNew<vtkXMLPolyDataWriter> vtp;
    vtp->SetInputConnection(triangles->GetOutputPort());
    vtp->SetFileName((parts + "/d_rail.vtp").c_str());
    vtp->Write();
    std::ofstream(parts + "/notes.txt") << "not a part\n";
  }
  {
    vtkNew<vtkMesh2FabPartReader> reader;
    reader->SetFileName(parts.c_str());
    messages->Watch(reader);
    reader->Update();
    M2F_CHECK(messages->Errors.empty());
    M2F_CHECK((PartNames(reader->GetOutput()) ==
      std::vector<std::string>{ "a_seat", "b_leg", "c_back", "d_rail" }));
    M2F_CHECK(reader->GetOutput()->GetNumberOfCells() == 1 + 3 * 12);
    M2F_CHECK(vtkMesh2FabPartReader::CanReadFile(parts.c_str()) == 1);
  }

  // A folder with a tag sidecar: a 0.6 x 0.6 x 0.03 wooden top on a metal leg
  // 0.7 high, screwed. Read tagged (materials, category, the joint on the
  // contact analysis finds), or not with ReadTags off; a sidecar that names
  // a part the folder lacks is an error naming it.
  const std::string tagged = folder + "/tagged";
  vtksys::SystemTools::MakeDirectory(tagged);
  for (const auto& [name, box] :
    { std::pair{ "leg", mesh2fab_test::Box(-0.02, -0.02, 0, 0.02, 0.02, 0.7, 0) },
      std::pair{ "top", mesh2fab_test::Box(-0.3, -0.3, 0.7, 0.3, 0.3, 0.73, 0) } })
  {
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputData(box);
    vtkNew<vtkSTLWriter> stl;
    stl->SetInputConnection(triangles->GetOutputPort());
    stl->SetFileName((tagged + "/" + name + ".stl").c_str());
    stl->Write();
  }
  std::ofstream(tagged + "/mesh2fab-tags.json")
    << R"({"category": "table", "materials": {"leg": "metal", "top": "wood"},
           "joints": [{"parts": ["leg", "top"], "type": "screw"}]})";
  {
    vtkNew<vtkMesh2FabPartReader> reader;
    reader->SetFileName(tagged.c_str());
    messages->Clear();
    messages->Watch(reader);
    reader->Update();
    M2F_CHECK(messages->Errors.empty());
    M2F_CHECK(reader->GetTagged());
    vtkFieldData* fd = reader->GetOutput()->GetFieldData();
    vtkDataArray* material = fd->GetArray(mesh2fab::arrays::PartMaterial);
    M2F_CHECK(material && material->GetComponent(0, 0) == 2 && material->GetComponent(1, 0) == 1);
    auto* joints = vtkStringArray::SafeDownCast(fd->GetAbstractArray(mesh2fab::arrays::JointType));
    M2F_CHECK(joints && joints->GetNumberOfValues() == 1 && joints->GetValue(0) == "screw");
    auto* category =
      vtkStringArray::SafeDownCast(fd->GetAbstractArray(mesh2fab::arrays::ModelCategory));
    M2F_CHECK(category && category->GetValue(0) == "table");

    reader->ReadTagsOff();
    reader->Update();
    M2F_CHECK(!reader->GetTagged());
    material = reader->GetOutput()->GetFieldData()->GetArray(mesh2fab::arrays::PartMaterial);
    M2F_CHECK(material && material->GetComponent(0, 0) == 0 && material->GetComponent(1, 0) == 0);

    const std::string apart = folder + "/apart.json";
    std::ofstream(apart) << R"({"materials": {"leg": "metal", "top": "wood", "shelf": "wood"}})";
    reader->ReadTagsOn();
    reader->SetTagFileName(apart.c_str());
    messages->Clear();
    reader->Update();
    M2F_CHECK(messages->Errors.size() == 1 && messages->Errors[0].find("shelf") != std::string::npos);
    M2F_CHECK(reader->GetOutput()->GetNumberOfCells() == 0);
    messages->Clear();
  }

  // One STL mesh of two separate boxes: two parts by face connectivity (the
  // STL's duplicated vertices are merged), or one when splitting is off.
  {
    vtkNew<vtkAppendPolyData> two;
    two->AddInputData(mesh2fab_test::Box(0, 0, 0, 1, 1, 1, 0));
    two->AddInputData(mesh2fab_test::Box(3, 0, 0, 4, 1, 1, 0));
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputConnection(two->GetOutputPort());
    vtkNew<vtkSTLWriter> stl;
    stl->SetInputConnection(triangles->GetOutputPort());
    stl->SetFileName((folder + "/two.stl").c_str());
    stl->Write();
    vtkNew<vtkMesh2FabPartReader> reader;
    reader->SetFileName((folder + "/two.stl").c_str());
    messages->Watch(reader);
    reader->Update();
    M2F_CHECK(messages->Errors.empty());
    M2F_CHECK(PartCount(reader->GetOutput()) == 2);
    M2F_CHECK((PartNames(reader->GetOutput()) == std::vector<std::string>{ "two_0", "two_1" }));
    reader->SplitByConnectivityOff();
    reader->Update();
    M2F_CHECK(PartCount(reader->GetOutput()) == 1);
  }

  // Bad files: an error each, no crash.
  std::ofstream(folder + "/bad_index.obj") << "v 0 0 0\nv 1 0 0\nf 1 2 9\n";
  std::ofstream(folder + "/bad_number.obj") << "v 0 zero 0\n";
  std::ofstream(folder + "/empty.obj") << "# nothing\n";
  vtksys::SystemTools::MakeDirectory(folder + "/no_parts");
  for (const std::string bad : { folder + "/missing.obj",
         folder + "/bad_index.obj",
         folder + "/bad_number.obj",
         folder + "/empty.obj",
         folder + "/no_parts",
         parts + "/notes.txt" })
  {
    vtkNew<vtkMesh2FabPartReader> reader;
    reader->SetFileName(bad.c_str());
    messages->Clear();
    messages->Watch(reader);
    reader->Update();
    if (messages->Errors.size() != 1)
    {
      std::cerr << "expected one error for " << bad << ", got " << messages->Errors.size() << "\n";
      return EXIT_FAILURE;
    }
    M2F_CHECK(reader->GetOutput()->GetNumberOfCells() == 0);
  }
  vtksys::SystemTools::RemoveADirectory(folder);
  return EXIT_SUCCESS;
}
