#include "vtkMesh2FabWorkshop.h"

#include "vtkMesh2FabArrayNames.h"
#include "vtkMesh2FabModel.h"

#include "Stock.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

namespace mesh2fab
{

double ModelMillimetresPerUnit(vtkPolyData* model)
{
  vtkFieldData* fd = model->GetFieldData();
  if (vtkDataArray* given = fd->GetArray(arrays::DesignMillimetresPerUnit))
  {
    if (given->GetNumberOfTuples() > 0 && given->GetComponent(0, 0) > 0.0)
    {
      return given->GetComponent(0, 0);
    }
  }
  if (vtkDataArray* scale = fd->GetArray(arrays::ModelScale))
  {
    if (scale->GetNumberOfTuples() > 0 && scale->GetComponent(0, 0) > 0.0)
    {
      return detectMillimetresPerUnit(scale->GetComponent(0, 0));
    }
  }
  return 0.0;
}

bool WorkshopCatalogue(const char* file, Catalogue& storage, const Catalogue*& use, std::string& error)
{
  use = &defaultCatalogue();
  if (!file || !*file)
  {
    return true;
  }
  if (Status status = readCatalogue(file, storage); !status)
  {
    error = status.message();
    return false;
  }
  use = &storage;
  return true;
}

vtkSmartPointer<vtkTable> PurchaseTable(const WorkshopPlan& plan)
{
  auto table = vtkSmartPointer<vtkTable>::New();
  auto* item = AddColumn<vtkStringArray>(table, "Item");
  auto* size = AddColumn<vtkStringArray>(table, "SizeMm");
  auto* count = AddColumn<vtkIntArray>(table, "Count");
  auto* cost = AddColumn<vtkDoubleArray>(table, "Cost");
  auto* used = AddColumn<vtkDoubleArray>(table, "Used");
  auto* optimal = AddColumn<vtkIntArray>(table, "Optimal");
  for (const Purchase& p : plan.purchases)
  {
    item->InsertNextValue(p.item);
    size->InsertNextValue(p.size);
    count->InsertNextValue(p.count);
    cost->InsertNextValue(p.cost);
    used->InsertNextValue(p.used);
    optimal->InsertNextValue(p.optimal ? 1 : 0);
  }
  return table;
}

vtkSmartPointer<vtkTable> WorkshopPartTable(const WorkshopPlan& plan, const Model& model)
{
  auto table = vtkSmartPointer<vtkTable>::New();
  auto* part = AddColumn<vtkIntArray>(table, "Part");
  auto* name = AddColumn<vtkStringArray>(table, "Name");
  auto* material = AddColumn<vtkStringArray>(table, "Material");
  auto* kind = AddColumn<vtkStringArray>(table, "Kind");
  auto* stock = AddColumn<vtkStringArray>(table, "Stock");
  auto* length = AddColumn<vtkDoubleArray>(table, "LengthMm");
  auto* width = AddColumn<vtkDoubleArray>(table, "WidthMm");
  auto* thickness = AddColumn<vtkDoubleArray>(table, "ThicknessMm");
  auto* mass = AddColumn<vtkDoubleArray>(table, "MassKg");
  auto* cost = AddColumn<vtkDoubleArray>(table, "Cost");
  auto* oversize = AddColumn<vtkIntArray>(table, "Oversize");
  auto* reason = AddColumn<vtkStringArray>(table, "OversizeReason");
  auto* layout = AddColumn<vtkStringArray>(table, "Layout");
  auto* x = AddColumn<vtkDoubleArray>(table, "XMm");
  auto* y = AddColumn<vtkDoubleArray>(table, "YMm");
  auto* rotated = AddColumn<vtkIntArray>(table, "Rotated");
  for (const WorkshopPart& wp : plan.parts)
  {
    const Part& p = model.parts[static_cast<std::size_t>(wp.part)];
    part->InsertNextValue(wp.part);
    name->InsertNextValue(p.name);
    material->InsertNextValue(materialName(p.material));
    kind->InsertNextValue(stockKindName(wp.kind));
    stock->InsertNextValue(wp.stock);
    length->InsertNextValue(wp.length);
    width->InsertNextValue(wp.width);
    thickness->InsertNextValue(wp.thickness);
    mass->InsertNextValue(wp.mass);
    cost->InsertNextValue(wp.cost);
    oversize->InsertNextValue(wp.oversize ? 1 : 0);
    reason->InsertNextValue(wp.oversizeReason);
    std::string where;
    if (wp.layout >= 0)
    {
      where = (wp.kind == StockKind::Sheet ? "sheet " : "length ") + std::to_string(wp.layout + 1);
    }
    layout->InsertNextValue(where);
    x->InsertNextValue(wp.x);
    y->InsertNextValue(wp.y);
    rotated->InsertNextValue(wp.rotated ? 1 : 0);
  }
  return table;
}

vtkSmartPointer<vtkTable> StabilityTable(const WorkshopPlan& plan)
{
  const Stability& st = plan.stability;
  auto table = vtkSmartPointer<vtkTable>::New();
  auto* name = AddColumn<vtkStringArray>(table, "Case");
  auto* force = AddColumn<vtkDoubleArray>(table, "ForceN");
  auto* tips = AddColumn<vtkIntArray>(table, "Tips");
  auto* margin = AddColumn<vtkDoubleArray>(table, "MarginMm");
  auto* direction = AddColumn<vtkStringArray>(table, "Direction");
  if (st.known)
  {
    name->InsertNextValue("tilted by " + std::to_string(st.tippingAngle) + " degrees");
    force->InsertNextValue(0.0);
    tips->InsertNextValue(st.support.size() < 3 ? 1 : 0);
    margin->InsertNextValue(std::tan(st.tippingAngle * 3.14159265358979323846 / 180.0) * st.height);
    direction->InsertNextValue(st.tippingDirection);
    for (const LoadCase& lc : st.loads)
    {
      name->InsertNextValue(lc.name);
      force->InsertNextValue(lc.force);
      tips->InsertNextValue(lc.tips ? 1 : 0);
      margin->InsertNextValue(lc.margin);
      direction->InsertNextValue(lc.direction);
    }
  }
  vtkFieldData* fd = table->GetFieldData();
  auto scalar = [&](const char* n, double v)
  {
    vtkNew<vtkDoubleArray> a;
    a->SetName(n);
    a->InsertNextValue(v);
    fd->AddArray(a);
  };
  scalar("MassKg", st.mass);
  scalar("CentreOfMassHeightMm", st.height);
  scalar("TippingAngle", st.tippingAngle);
  scalar("TippingForceN", st.tippingForce);
  scalar("Stable", st.known && st.stable ? 1.0 : 0.0);
  vtkNew<vtkDoubleArray> com;
  com->SetName("CentreOfMass");
  com->SetNumberOfComponents(3);
  com->InsertNextTuple(st.centreOfMass.data());
  fd->AddArray(com);
  vtkNew<vtkDoubleArray> support;
  support->SetName("SupportPolygon");
  support->SetNumberOfComponents(3);
  for (const Eigen::Vector3d& q : st.support)
  {
    support->InsertNextTuple(q.data());
  }
  fd->AddArray(support);
  return table;
}

vtkSmartPointer<vtkTable> AssemblyTable(const WorkshopPlan& plan, const Model& model)
{
  auto table = vtkSmartPointer<vtkTable>::New();
  auto* step = AddColumn<vtkIntArray>(table, "Step");
  auto* part = AddColumn<vtkIntArray>(table, "Part");
  auto* name = AddColumn<vtkStringArray>(table, "Name");
  auto* moving = AddColumn<vtkStringArray>(table, "Parts");
  auto* direction = AddColumn<vtkStringArray>(table, "Direction");
  auto* dx = AddColumn<vtkDoubleArray>(table, "DirectionX");
  auto* dy = AddColumn<vtkDoubleArray>(table, "DirectionY");
  auto* dz = AddColumn<vtkDoubleArray>(table, "DirectionZ");
  auto* contacts = AddColumn<vtkIntArray>(table, "Contacts");
  auto* text = AddColumn<vtkStringArray>(table, "Instruction");
  for (std::size_t s = 0; s < plan.assembly.steps.size(); ++s)
  {
    const AssemblyStep& a = plan.assembly.steps[s];
    step->InsertNextValue(static_cast<int>(s) + 1);
    part->InsertNextValue(a.part);
    name->InsertNextValue(model.parts[static_cast<std::size_t>(a.part)].name);
    std::string parts;
    for (int p : a.parts)
    {
      parts += (parts.empty() ? "" : " ") + std::to_string(p);
    }
    moving->InsertNextValue(parts);
    direction->InsertNextValue(a.direction.norm() > 0.0 ? axisName(a.direction) : std::string("base"));
    dx->InsertNextValue(a.direction.x());
    dy->InsertNextValue(a.direction.y());
    dz->InsertNextValue(a.direction.z());
    contacts->InsertNextValue(static_cast<int>(a.contacts.size()));
    text->InsertNextValue(a.text);
  }
  vtkNew<vtkIntArray> complete;
  complete->SetName("Complete");
  complete->InsertNextValue(plan.assembly.complete ? 1 : 0);
  table->GetFieldData()->AddArray(complete);
  if (!plan.assembly.complete)
  {
    vtkNew<vtkStringArray> reason;
    reason->SetName("BlockedReason");
    reason->InsertNextValue(plan.assembly.reason);
    table->GetFieldData()->AddArray(reason);
  }
  return table;
}

vtkSmartPointer<vtkPolyData> ExplodedView(const WorkshopPlan& plan, const Model& model)
{
  Model exploded = model;
  const std::vector<Eigen::Vector3d> offsets = explodedOffsets(model, plan.assembly);
  for (std::size_t p = 0; p < exploded.parts.size(); ++p)
  {
    exploded.parts[p].vertices.rowwise() += offsets[p].transpose();
  }
  vtkSmartPointer<vtkPolyData> out = ToPolyData(exploded);
  vtkNew<vtkIntArray> step;
  step->SetName("AssemblyStep");
  step->SetNumberOfValues(static_cast<vtkIdType>(model.parts.size()));
  step->FillValue(0);
  for (std::size_t s = 0; s < plan.assembly.steps.size(); ++s)
  {
    step->SetValue(plan.assembly.steps[s].part, static_cast<int>(s) + 1);
  }
  out->GetFieldData()->AddArray(step);
  return out;
}

vtkSmartPointer<vtkPolyData> CuttingLayout(const WorkshopPlan& plan)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> quads;
  vtkNew<vtkIdTypeArray> partIndex;
  vtkNew<vtkIntArray> layoutIndex, kind;
  partIndex->SetName(arrays::PartId);
  layoutIndex->SetName("Layout");
  kind->SetName("Kind");
  auto quad = [&](double x, double y, double w, double h, int part, int layout, int k)
  {
    const vtkIdType first = points->GetNumberOfPoints();
    points->InsertNextPoint(x, y, 0.0);
    points->InsertNextPoint(x + w, y, 0.0);
    points->InsertNextPoint(x + w, y + h, 0.0);
    points->InsertNextPoint(x, y + h, 0.0);
    const vtkIdType ids[4] = { first, first + 1, first + 2, first + 3 };
    quads->InsertNextCell(4, ids);
    partIndex->InsertNextValue(part);
    layoutIndex->InsertNextValue(layout);
    kind->InsertNextValue(k);
  };
  // Sheets one above the other (y down the page as in the diagrams: here up),
  // 200 mm apart; then the bars, 100 mm apart, their drawn height 40 mm.
  double y0 = 0.0;
  int layout = 1;
  for (const SheetLayout& sheet : plan.sheets)
  {
    quad(0.0, y0, sheet.size[0], sheet.size[1], -1, layout, 0);
    for (int p : sheet.pieces)
    {
      const WorkshopPart& wp = plan.parts[static_cast<std::size_t>(p)];
      const double w = wp.rotated ? wp.width : wp.length, h = wp.rotated ? wp.length : wp.width;
      quad(wp.x, y0 + wp.y, w, h, wp.part, layout, 1);
    }
    y0 += sheet.size[1] + 200.0;
    ++layout;
  }
  for (const BarLayout& bar : plan.bars)
  {
    quad(0.0, y0, bar.stockLength, 40.0, -1, layout, 0);
    for (int p : bar.pieces)
    {
      const WorkshopPart& wp = plan.parts[static_cast<std::size_t>(p)];
      quad(wp.x, y0, wp.length, 40.0, wp.part, layout, 1);
    }
    y0 += 140.0;
    ++layout;
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(points);
  out->SetPolys(quads);
  out->GetCellData()->AddArray(partIndex);
  out->GetCellData()->AddArray(layoutIndex);
  out->GetCellData()->AddArray(kind);
  return out;
}

} // namespace mesh2fab
