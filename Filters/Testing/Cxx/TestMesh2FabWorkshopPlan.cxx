// The workshop plan filter: the five-box table of wood (one sheet, one
// length, stable), a formed chair's layout, bad input.
#include "Mesh2FabTestUtilities.h"

#include "vtkMesh2FabFurnitureSource.h"
#include "vtkMesh2FabJointForming.h"
#include "vtkMesh2FabJointInference.h"
#include "vtkMesh2FabPartAnalysis.h"
#include "vtkMesh2FabWorkshopPlan.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <cmath>
#include <cstdlib>
#include <set>

namespace
{
using mesh2fab_test::Run;
}

int TestMesh2FabWorkshopPlan(int, char*[])
{
  // The five-box table, all of wood, in metres.
  vtkSmartPointer<vtkPolyData> table = mesh2fab_test::FiveBoxTable();
  vtkNew<vtkIntArray> materials;
  materials->SetName(mesh2fab::arrays::PartMaterial);
  for (int p = 0; p < 5; ++p)
  {
    materials->InsertNextValue(1);
  }
  table->GetFieldData()->AddArray(materials);
  vtkNew<vtkMesh2FabPartAnalysis> analysis;
  analysis->SetInputData(table);
  vtkNew<vtkMesh2FabWorkshopPlan> plan;
  plan->SetInputConnection(analysis->GetOutputPort());
  std::size_t warnings = 0;
  M2F_CHECK(Run(plan, &warnings) == 0);
  M2F_CHECK(warnings == 0);
  vtkTable* purchases = plan->GetPurchases();
  M2F_CHECK(purchases->GetNumberOfRows() == 2);
  M2F_CHECK(purchases->GetValueByName(0, "Item").ToString() == "birch plywood 30 mm");
  M2F_CHECK(purchases->GetValueByName(0, "Count").ToInt() == 1);
  M2F_CHECK(purchases->GetValueByName(1, "Item").ToString() == "planed pine (PAR) 58 x 58");
  M2F_CHECK(purchases->GetValueByName(1, "SizeMm").ToString() == "3000");
  M2F_CHECK(purchases->GetValueByName(1, "Count").ToInt() == 1);
  vtkTable* parts = plan->GetParts();
  M2F_CHECK(parts->GetNumberOfRows() == 5);
  M2F_CHECK(parts->GetValueByName(4, "Kind").ToString() == "sheet");
  M2F_CHECK(parts->GetValueByName(4, "Layout").ToString() == "sheet 1");
  M2F_CHECK(std::abs(parts->GetValueByName(0, "MassKg").ToDouble() - 0.05 * 0.05 * 0.7 * 500.0) < 1e-6);
  vtkTable* stability = plan->GetStability();
  // Tilting, a sitter on the top (a model of no category may be sat on) and
  // 500 N on the top's edge.
  M2F_CHECK(stability->GetNumberOfRows() == 3);
  M2F_CHECK(stability->GetValueByName(1, "Case").ToString() == "1000 N sitter on the centre of 'part_4'");
  M2F_CHECK(stability->GetValueByName(1, "Tips").ToInt() == 0);
  M2F_CHECK(stability->GetFieldData()->GetArray("Stable")->GetComponent(0, 0) == 1.0);
  M2F_CHECK(stability->GetFieldData()->GetArray("SupportPolygon")->GetNumberOfTuples() == 4);
  // The layout: one sheet and one length, and a quad for each of the five parts on them.
  vtkPolyData* layout = plan->GetCuttingLayout();
  M2F_CHECK(layout->GetNumberOfCells() == 7);
  vtkDataArray* partId = layout->GetCellData()->GetArray(mesh2fab::arrays::PartId);
  M2F_CHECK(partId != nullptr);
  std::set<int> placed;
  for (vtkIdType c = 0; c < layout->GetNumberOfCells(); ++c)
  {
    placed.insert(static_cast<int>(partId->GetComponent(c, 0)));
  }
  M2F_CHECK((placed == std::set<int>{ -1, 0, 1, 2, 3, 4 }));

  // The assembly: the top is the base, the legs go up into it; exploded,
  // the legs hang below.
  vtkTable* assembly = plan->GetAssembly();
  M2F_CHECK(assembly->GetNumberOfRows() == 5);
  M2F_CHECK(assembly->GetValueByName(0, "Name").ToString() == "part_4");
  M2F_CHECK(assembly->GetValueByName(0, "Direction").ToString() == "base");
  M2F_CHECK(assembly->GetValueByName(1, "Direction").ToString() == "+Z");
  M2F_CHECK(assembly->GetFieldData()->GetArray("Complete")->GetComponent(0, 0) == 1.0);
  double bounds[6];
  plan->GetExplodedView()->GetBounds(bounds);
  M2F_CHECK(bounds[4] < -0.1); // below the floor: the legs moved down
  M2F_CHECK(plan->GetExplodedView()->GetFieldData()->GetArray("AssemblyStep")->GetNumberOfTuples() == 5);

  // A formed wooden chair: every part it plans is laid out, nothing left unplaced.
  vtkSmartPointer<vtkMesh2FabJointForming> forming =
    mesh2fab_test::FormedChair(vtkMesh2FabFurnitureSource::WOOD, 41);
  plan->SetInputConnection(forming->GetOutputPort());
  M2F_CHECK(Run(plan) == 0);
  parts = plan->GetParts();
  M2F_CHECK(parts->GetNumberOfRows() > 5);
  for (vtkIdType r = 0; r < parts->GetNumberOfRows(); ++r)
  {
    const std::string kind = parts->GetValueByName(r, "Kind").ToString();
    if (kind == "sheet" || kind == "length")
    {
      M2F_CHECK(!parts->GetValueByName(r, "Layout").ToString().empty() ||
        parts->GetValueByName(r, "Oversize").ToInt() == 1);
    }
  }
  M2F_CHECK(plan->GetStability()->GetNumberOfRows() >= 2); // tilting and the sitter
  // It goes together as a woodworker would: the front frame (legs, apron,
  // stretcher) glued up on its own, then slid onto the side aprons' tenons.
  assembly = plan->GetAssembly();
  M2F_CHECK(assembly->GetFieldData()->GetArray("Complete")->GetComponent(0, 0) == 1.0);
  M2F_CHECK(assembly->GetNumberOfRows() == parts->GetNumberOfRows() + 1); // and the subassembly's move
  bool frame = false;
  for (vtkIdType r = 0; r < assembly->GetNumberOfRows(); ++r)
  {
    const std::string text = assembly->GetValueByName(r, "Instruction").ToString();
    frame = frame || (text.rfind("Subassembly 1 in place: Move the subassembly of ", 0) == 0 &&
                       text.find("'front_apron'") != std::string::npos);
  }
  M2F_CHECK(frame);

  // Bad input: a catalogue that cannot be read, a model not analysed.
  std::string error;
  plan->SetCatalogueFile("/nonexistent/catalogue.json");
  M2F_CHECK(Run(plan, nullptr, &error) == 1);
  M2F_CHECK(error.find("CatalogueFile: cannot read the catalogue '/nonexistent/catalogue.json'") !=
    std::string::npos);
  plan->SetCatalogueFile(nullptr);
  plan->SetInputData(mesh2fab_test::FiveBoxTable());
  M2F_CHECK(Run(plan, nullptr, &error) == 1);
  M2F_CHECK(error.find("Part Analysis") != std::string::npos);
  return EXIT_SUCCESS;
}
