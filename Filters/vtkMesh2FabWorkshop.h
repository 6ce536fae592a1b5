// The workshop plan (Filters/Core/Workshop.h) as VTK data: the tables of
// vtkMesh2FabWorkshopPlan, which the fabrication package writes too, and the
// cutting layout as polygons. Private to the module.
#ifndef vtkMesh2FabWorkshop_h
#define vtkMesh2FabWorkshop_h

#include "Workshop.h"

#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"

#include <string>

class vtkPolyData;

namespace mesh2fab
{

// A new column of `table`.
template <typename Array>
Array* AddColumn(vtkTable* table, const char* name)
{
  vtkNew<Array> column;
  column->SetName(name);
  table->AddColumn(column);
  return column;
}

// The model's own figure of millimetres per unit (DesignMillimetresPerUnit of
// Mesh2Fab Design Check, else guessed from ModelScale), or 0.
double ModelMillimetresPerUnit(vtkPolyData* model);

// The catalogue of a CatalogueFile property: `storage` read from `file` and
// `use` pointing at it, or `use` the project's when `file` is empty; false
// with `error` when it cannot be read.
bool WorkshopCatalogue(const char* file, Catalogue& storage, const Catalogue*& use, std::string& error);

// What to buy: Item, Size, Count, Cost, Used (a fraction), Optimal.
vtkSmartPointer<vtkTable> PurchaseTable(const WorkshopPlan& plan);
// Per part: Part (its index), Name, Material, Kind (sheet, length, block,
// none), Stock, LengthMm, WidthMm, ThicknessMm, MassKg, Cost, Oversize,
// OversizeReason, Layout (the sheet or bar, from 1, as in the diagrams; 0
// where not placed), XMm, YMm, Rotated.
vtkSmartPointer<vtkTable> WorkshopPartTable(const WorkshopPlan& plan, const Model& model);
// One row for tilting and one per load case: Case, ForceN, Tips, MarginMm
// (the tilt's row: the tipping angle in TippingAngle), Direction; the field
// data holds MassKg, CentreOfMass (model units), CentreOfMassHeightMm,
// TippingAngle, TippingForceN, Stable and the SupportPolygon's points.
vtkSmartPointer<vtkTable> StabilityTable(const WorkshopPlan& plan);
// The assembly order: Step (from 1), Part, Name, Parts (the indices of every
// part that moves, space separated: the part, or a subassembly), Direction (e.g. "+Z", the
// way it moves into place) and DirectionX, -Y, -Z, Contacts (with parts already in place) and
// Instruction; the field data holds Complete (1 or 0) and, where not,
// BlockedReason.
vtkSmartPointer<vtkTable> AssemblyTable(const WorkshopPlan& plan, const Model& model);
// The model with every part moved to its place in the exploded view
// (explodedOffsets), with the arrays of a Mesh2Fab model and AssemblyStep (per part, from 1).
vtkSmartPointer<vtkPolyData> ExplodedView(const WorkshopPlan& plan, const Model& model);
// The sheets and bars laid out in the plane z = 0 in millimetres, sheets one
// above the other, then the bars: a quad per sheet or bar (PartId -1) and
// per part cut from it (PartId its index), with the cell arrays PartId,
// Layout and Kind (0 stock, 1 part).
vtkSmartPointer<vtkPolyData> CuttingLayout(const WorkshopPlan& plan);

} // namespace mesh2fab

#endif
