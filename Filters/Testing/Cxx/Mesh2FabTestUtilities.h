// Helpers shared by the filter tests: models built from VTK sources and an
// observer that records the errors a filter reports.
#ifndef Mesh2FabTestUtilities_h
#define Mesh2FabTestUtilities_h

#include "vtkMesh2FabArrayNames.h"
#include "vtkMesh2FabFurnitureSource.h"
#include "vtkMesh2FabJointForming.h"
#include "vtkMesh2FabJointInference.h"

#include "vtkAlgorithm.h"
#include "vtkAppendPolyData.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkCubeSource.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace mesh2fab_test
{

// Records ErrorEvent and WarningEvent messages instead of printing them.
class MessageObserver : public vtkCommand
{
public:
  static MessageObserver* New() { return new MessageObserver; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    const std::string text = data ? static_cast<const char*>(data) : "";
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings).push_back(text);
  }
  // Listens to an algorithm and to its executive (which reports a failed request).
  void Watch(vtkAlgorithm* algorithm)
  {
    algorithm->AddObserver(vtkCommand::ErrorEvent, this);
    algorithm->AddObserver(vtkCommand::WarningEvent, this);
    algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this->Executive);
  }
  void Clear()
  {
    this->Errors.clear();
    this->Warnings.clear();
  }
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;

private:
  // Failed requests: expected whenever the filter reported an error.
  class Swallow : public vtkCommand
  {
  public:
    static Swallow* New() { return new Swallow; }
    void Execute(vtkObject*, unsigned long, void*) override {}
  };
  vtkNew<Swallow> Executive;
};

// Updates a filter (marked modified) and returns how many errors it reported;
// the warnings' count and the first error where asked.
inline std::size_t Run(vtkAlgorithm* filter,
  std::size_t* warnings = nullptr,
  std::string* firstError = nullptr)
{
  vtkNew<MessageObserver> messages;
  messages->Watch(filter);
  filter->Modified();
  filter->Update();
  if (warnings)
  {
    *warnings = messages->Warnings.size();
  }
  if (firstError && !messages->Errors.empty())
  {
    *firstError = messages->Errors.front();
  }
  return messages->Errors.size();
}

// An axis-aligned box (quads) from (x0, y0, z0) to (x1, y1, z1), all cells tagged `part`.
inline vtkSmartPointer<vtkPolyData>
Box(double x0, double y0, double z0, double x1, double y1, double z1, vtkIdType part)
{
  vtkNew<vtkCubeSource> cube;
  cube->SetBounds(x0, x1, y0, y1, z0, z1);
  cube->Update();
  auto box = vtkSmartPointer<vtkPolyData>::New();
  box->DeepCopy(cube->GetOutput());
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName(mesh2fab::arrays::PartId);
  ids->SetNumberOfValues(box->GetNumberOfCells());
  ids->FillValue(part);
  box->GetCellData()->AddArray(ids);
  return box;
}

// Table of five boxes: a 1.0 x 0.6 x 0.03 top on four 0.05 x 0.05 x 0.7 legs
// inset by 0.05 from its corners. Parts 0..3 legs, 4 the top.
inline vtkSmartPointer<vtkPolyData> FiveBoxTable()
{
  vtkNew<vtkAppendPolyData> append;
  vtkIdType id = 0;
  for (double x : { -0.425, 0.425 })
  {
    for (double y : { -0.225, 0.225 })
    {
      append->AddInputData(Box(x - 0.025, y - 0.025, 0.0, x + 0.025, y + 0.025, 0.7, id++));
    }
  }
  append->AddInputData(Box(-0.5, -0.3, 0.7, 0.5, 0.3, 0.73, 4));
  append->Update();
  auto table = vtkSmartPointer<vtkPolyData>::New();
  table->ShallowCopy(append->GetOutput());
  return table;
}

// A box of `size` centred at `centre`, turned by `angle` degrees about x, all
// cells tagged `part`.
inline vtkSmartPointer<vtkPolyData> TurnedBox(const double size[3],
  const double centre[3],
  double angle,
  vtkIdType part)
{
  auto box = Box(-0.5 * size[0],
    -0.5 * size[1],
    -0.5 * size[2],
    0.5 * size[0],
    0.5 * size[1],
    0.5 * size[2],
    part);
  vtkNew<vtkTransform> transform;
  transform->Translate(centre);
  transform->RotateX(angle);
  vtkNew<vtkTransformPolyDataFilter> move;
  move->SetInputData(box);
  move->SetTransform(transform);
  move->Update();
  auto moved = vtkSmartPointer<vtkPolyData>::New();
  moved->DeepCopy(move->GetOutput());
  return moved;
}

// A chair, z up, front towards -y, every part of `material` (1 wood, 2
// metal): four legs, four seat rails on them, a seat board, and two back posts
// standing on the side rails, leaning back so that they meet them at
// `postAngle` degrees, joined at the top by a rail. Parts: 0-3 legs,
// 4 left_rail, 5 right_rail, 6 front_rail, 7 back_rail, 8 seat, 9 left_post,
// 10 right_post, 11 top_rail. PartName and PartMaterial are set.
inline vtkSmartPointer<vtkPolyData> LeaningChair(double postAngle, int material)
{
  vtkNew<vtkAppendPolyData> append;
  std::vector<std::string> names;
  auto add = [&](const std::string& name,
               double sx,
               double sy,
               double sz,
               double cx,
               double cy,
               double cz,
               double angle = 0.0)
  {
    const double size[3] = { sx, sy, sz };
    const double centre[3] = { cx, cy, cz };
    append->AddInputData(TurnedBox(size, centre, angle, static_cast<vtkIdType>(names.size())));
    names.push_back(name);
  };
  const double leg = 0.45, rail = 0.04;
  for (int sx : { -1, 1 })
  {
    for (int sy : { -1, 1 })
    {
      add("leg_" + std::to_string(names.size()), 0.04, 0.04, leg, sx * 0.2, sy * 0.2, 0.5 * leg);
    }
  }
  add("left_rail", rail, 0.44, rail, -0.2, 0.0, leg + 0.5 * rail);
  add("right_rail", rail, 0.44, rail, 0.2, 0.0, leg + 0.5 * rail);
  add("front_rail", 0.36, rail, rail, 0.0, -0.2, leg + 0.5 * rail);
  add("back_rail", 0.36, rail, rail, 0.0, 0.2, leg + 0.5 * rail);
  add("seat", 0.32, 0.32, 0.02, 0.0, 0.0, leg + rail + 0.01);
  const double lean = (90.0 - postAngle) * M_PI / 180.0;
  const double length = 0.5, side = 0.03;
  const double bottom = leg + rail + 0.5 * side * std::sin(lean);
  // The posts lean back (towards +y): their axis is (0, sin, cos) of the lean.
  const double cy = 0.5 * length * std::sin(lean);
  const double cz = bottom + 0.5 * length * std::cos(lean);
  add("left_post", side, side, length, -0.2, cy, cz, -(90.0 - postAngle));
  add("right_post", side, side, length, 0.2, cy, cz, -(90.0 - postAngle));
  add("top_rail",
    0.4 - side,
    0.03,
    0.05,
    0.0,
    length * std::sin(lean),
    bottom + length * std::cos(lean) - 0.04);
  append->Update();
  auto chair = vtkSmartPointer<vtkPolyData>::New();
  chair->ShallowCopy(append->GetOutput());
  vtkNew<vtkStringArray> partNames;
  partNames->SetName(mesh2fab::arrays::PartName);
  vtkNew<vtkIntArray> materials;
  materials->SetName(mesh2fab::arrays::PartMaterial);
  for (const auto& name : names)
  {
    partNames->InsertNextValue(name);
    materials->InsertNextValue(material);
  }
  chair->GetFieldData()->AddArray(partNames);
  chair->GetFieldData()->AddArray(materials);
  return chair;
}

#define M2F_CHECK(condition)                                                                       \
  do                                                                                               \
  {                                                                                                \
    if (!(condition))                                                                              \
    {                                                                                              \
      std::cerr << __FILE__ << ":" << __LINE__ << ": check failed: " #condition "\n";              \
      return EXIT_FAILURE;                                                                         \
    }                                                                                              \
  } while (false)

// A generated chair of `style` (vtkMesh2FabFurnitureSource's) from `seed`,
// its joints inferred and formed: the joint forming filter, its pipeline
// held by its input connections.
inline vtkSmartPointer<vtkMesh2FabJointForming> FormedChair(int style, int seed)
{
  vtkNew<vtkMesh2FabFurnitureSource> chair;
  chair->SetStyle(style);
  chair->SetSeed(seed);
  vtkNew<vtkMesh2FabJointInference> inference;
  inference->SetInputConnection(chair->GetOutputPort());
  auto forming = vtkSmartPointer<vtkMesh2FabJointForming>::New();
  forming->SetInputConnection(inference->GetOutputPort());
  return forming;
}

} // namespace mesh2fab_test

#endif
