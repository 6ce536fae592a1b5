// Generates a wooden chair, analyses it and reforms it to metal with the
// installed default database: every part metal.
#include "vtkMesh2FabArrayNames.h"
#include "vtkMesh2FabFurnitureSource.h"
#include "vtkMesh2FabReform.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <cstdio>
#include <cstdlib>

int main()
{
  vtkNew<vtkMesh2FabFurnitureSource> chair;
  chair->SetStyle(vtkMesh2FabFurnitureSource::WOOD);
  vtkNew<vtkMesh2FabReform> reform;
  reform->SetInputConnection(chair->GetOutputPort());
  reform->SetTarget(vtkMesh2FabReform::TO_METAL);
  reform->Update();
  vtkDataArray* materials =
    reform->GetOutput()->GetFieldData()->GetArray(mesh2fab::arrays::PartMaterial);
  if (!materials || materials->GetNumberOfTuples() == 0 || materials->GetRange()[0] != 2)
  {
    std::fprintf(stderr, "downstream: the reform did not give metal parts\n");
    return EXIT_FAILURE;
  }
  std::printf("downstream: %lld metal parts, database %s\n",
    static_cast<long long>(materials->GetNumberOfTuples()), MESH2FAB_DATABASE);
  return EXIT_SUCCESS;
}
