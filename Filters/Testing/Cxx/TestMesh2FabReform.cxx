// The reform filter: targets, per-part targets, bad input.
#include "Mesh2FabTestUtilities.h"

#include "vtkMesh2FabFurnitureSource.h"
#include "vtkMesh2FabMaterialSuggestion.h"
#include "vtkMesh2FabPartAnalysis.h"
#include "vtkMesh2FabReform.h"

#include "vtkAppendPolyData.h"
#include "vtkIntArray.h"

#include "vtkFieldData.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkStringArray.h"

#include <cstdlib>

namespace
{
using mesh2fab_test::MessageObserver;

std::size_t ErrorsFor(vtkMesh2FabReform* filter, std::string* first = nullptr)
{
  vtkNew<MessageObserver> messages;
  messages->Watch(filter);
  filter->Modified();
  filter->Update();
  if (first && !messages->Errors.empty())
  {
    *first = messages->Errors.front();
  }
  return messages->Errors.size();
}

// A metal tub 500 x 400 x 300 mm, walls 10 mm, drawn as five crossing boards
// in one part, on four 40 mm legs 450 mm tall (part 0 the tub).
vtkSmartPointer<vtkPolyData> TubOnLegs()
{
  using mesh2fab_test::Box;
  const double z = 0.45;
  vtkNew<vtkAppendPolyData> append;
  append->AddInputData(Box(-0.25, -0.2, z, 0.25, 0.2, z + 0.01, 0));
  for (const double s : { -1.0, 1.0 })
  {
    append->AddInputData(Box(-0.242, s * 0.19 - 0.005, z + 0.004, 0.242, s * 0.19 + 0.005, z + 0.3, 0));
    append->AddInputData(Box(s * 0.24 - 0.005, -0.198, z + 0.004, s * 0.24 + 0.005, 0.198, z + 0.3, 0));
  }
  vtkNew<vtkStringArray> names;
  names->SetName(mesh2fab::arrays::PartName);
  names->InsertNextValue("tub");
  vtkIdType id = 1;
  for (const double x : { -0.2, 0.2 })
  {
    for (const double y : { -0.15, 0.15 })
    {
      append->AddInputData(Box(x - 0.02, y - 0.02, 0.0, x + 0.02, y + 0.02, z, id++));
      names->InsertNextValue("leg");
    }
  }
  append->Update();
  auto tub = vtkSmartPointer<vtkPolyData>::New();
  tub->ShallowCopy(append->GetOutput());
  vtkNew<vtkIntArray> materials;
  materials->SetName(mesh2fab::arrays::PartMaterial);
  for (vtkIdType p = 0; p < id; ++p)
  {
    materials->InsertNextValue(2);
  }
  tub->GetFieldData()->AddArray(names);
  tub->GetFieldData()->AddArray(materials);
  return tub;
}
} // namespace

int TestMesh2FabReform(int, char*[])
{
  namespace a = mesh2fab::arrays;
  vtkNew<vtkMesh2FabFurnitureSource> chair;
  chair->SetStyle(vtkMesh2FabFurnitureSource::WOOD);
  chair->SetSeed(34);
  chair->Update();
  const vtkIdType parts =
    chair->GetOutput()->GetFieldData()->GetArray(a::PartMaterial)->GetNumberOfTuples();

  // Wood to metal with the default database: every part metal, from a database part.
  vtkNew<vtkMesh2FabReform> reform;
  reform->SetInputConnection(chair->GetOutputPort());
  reform->SetTarget(vtkMesh2FabReform::TO_METAL);
  M2F_CHECK(ErrorsFor(reform) == 0);
  vtkFieldData* fd = reform->GetOutput()->GetFieldData();
  vtkDataArray* material = fd->GetArray(a::PartMaterial);
  vtkDataArray* sourceModel = fd->GetArray(a::PartSourceModel);
  vtkDataArray* sourcePart = fd->GetArray(a::PartSourcePart);
  M2F_CHECK(material && material->GetNumberOfTuples() == parts);
  M2F_CHECK(material->GetRange()[0] == 2 && material->GetRange()[1] == 2);
  M2F_CHECK(
    sourceModel && sourcePart && sourceModel->GetRange()[0] >= 0 && sourcePart->GetRange()[0] >= 0);
  M2F_CHECK(fd->GetArray(a::ContactPair)->GetNumberOfTuples() > 0);
  M2F_CHECK(fd->GetArray(a::PartOBBExtent)->GetNumberOfTuples() == parts);
  auto* names = vtkStringArray::SafeDownCast(fd->GetAbstractArray(a::PartName));
  M2F_CHECK(names && names->GetValue(0) == "front_leg_left");

  // Flip, with one part kept wooden by PartTargets.
  reform->SetTarget(vtkMesh2FabReform::FLIP);
  reform->SetPartTargets("seat=wood");
  M2F_CHECK(ErrorsFor(reform) == 0);
  fd = reform->GetOutput()->GetFieldData();
  names = vtkStringArray::SafeDownCast(fd->GetAbstractArray(a::PartName));
  for (vtkIdType p = 0; p < parts; ++p)
  {
    M2F_CHECK(
      fd->GetArray(a::PartMaterial)->GetComponent(p, 0) == (names->GetValue(p) == "seat" ? 1 : 2));
  }

  // Bad input: no analysis; nothing to flip; an unknown material; a database without metal.
  std::string message;
  vtkNew<vtkMesh2FabReform> bad;
  bad->SetInputData(mesh2fab_test::FiveBoxTable());
  M2F_CHECK(ErrorsFor(bad) == 1);
  vtkNew<vtkPolyData> unknown;
  unknown->DeepCopy(chair->GetOutput());
  unknown->GetFieldData()->RemoveArray(a::PartMaterial);
  bad->SetInputData(unknown);
  M2F_CHECK(ErrorsFor(bad, &message) == 1);
  M2F_CHECK(message.find("Material Suggestion") != std::string::npos);
  bad->SetInputConnection(chair->GetOutputPort());
  bad->SetPartTargets("seat=plastic");
  M2F_CHECK(ErrorsFor(bad, &message) == 1);
  M2F_CHECK(message.find("wood or metal") != std::string::npos);
  bad->SetPartTargets("");
  bad->SetTarget(vtkMesh2FabReform::TO_METAL);
  vtkNew<vtkPartitionedDataSetCollection> woodOnly;
  woodOnly->SetNumberOfPartitionedDataSets(2);
  for (unsigned int m = 0; m < 2; ++m)
  {
    vtkNew<vtkMesh2FabFurnitureSource> example;
    example->SetSeed(static_cast<int>(m) + 50);
    example->Update();
    vtkNew<vtkPolyData> copy;
    copy->DeepCopy(example->GetOutput());
    vtkNew<vtkPartitionedDataSet> partitioned;
    partitioned->SetPartition(0, copy);
    woodOnly->SetPartitionedDataSet(m, partitioned);
  }
  bad->SetInputData(1, woodOnly);
  M2F_CHECK(ErrorsFor(bad, &message) == 1);
  M2F_CHECK(message.find("no metal part") != std::string::npos);
  bad->SetInputData(1, nullptr);
  bad->SetCategories("sofa");
  M2F_CHECK(ErrorsFor(bad, &message) == 1);
  M2F_CHECK(message.find("sofa") != std::string::npos);

  // A subset of the database (fig:subset): 20 chairs, another seed, another result.
  vtkNew<vtkMesh2FabReform> variation;
  variation->SetInputConnection(chair->GetOutputPort());
  variation->SetTarget(vtkMesh2FabReform::TO_METAL);
  variation->SetCategories("chair");
  variation->SetSubsetSize(20);
  variation->SetSubsetSeed(1);
  M2F_CHECK(ErrorsFor(variation) == 0);
  M2F_CHECK(variation->GetOutput()->GetFieldData()->GetArray(a::PartMaterial)->GetRange()[0] == 2);

  // Beyond the paper, each with its property: a moulded tub no database part
  // fits keeps its own form to wood (MouldedShellDistance), and is replaced
  // with it 0; the switches of the contact solve reach it. (Its five boards
  // are five members: split, it is a box of boards.)
  vtkNew<vtkMesh2FabPartAnalysis> tubAnalysis;
  tubAnalysis->SetInputData(TubOnLegs());
  vtkNew<vtkMesh2FabReform> tub;
  tub->SetInputConnection(tubAnalysis->GetOutputPort());
  tub->SetTarget(vtkMesh2FabReform::TO_WOOD);
  tub->SplitMembersOff();
  M2F_CHECK(tub->GetMouldedShellDistance() == 0.03 && tub->GetContactNormals() && tub->GetKeepFloor());
  M2F_CHECK(tub->GetNormalWeight() == 4.0 && tub->GetFootAnchorWeight() == 0.25);
  M2F_CHECK(ErrorsFor(tub) == 0);
  M2F_CHECK(tub->GetMouldedParts() == 1);
  fd = tub->GetOutput()->GetFieldData();
  M2F_CHECK(fd->GetArray(a::PartSourceModel)->GetComponent(0, 0) == -1);
  M2F_CHECK(fd->GetArray(a::PartMaterial)->GetComponent(0, 0) == 1);
  tub->SetMouldedShellDistance(0.0);
  M2F_CHECK(ErrorsFor(tub) == 0);
  M2F_CHECK(tub->GetMouldedParts() == 0);
  M2F_CHECK(tub->GetOutput()->GetFieldData()->GetArray(a::PartSourceModel)->GetComponent(0, 0) >= 0);
  tub->SetMouldedShellDistance(0.03);
  tub->ContactNormalsOff();
  tub->KeepFloorOff();
  tub->SetFootAnchorWeight(0.0);
  M2F_CHECK(ErrorsFor(tub) == 0);
  M2F_CHECK(tub->GetMouldedParts() == 1);
  return EXIT_SUCCESS;
}
