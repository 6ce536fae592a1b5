#include "vtkMesh2FabModel.h"

#include "ObjParts.h"

#include "vtkMesh2FabArrayNames.h"

#include "DisjointSets.h"
#include "PartAnalysis.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <sstream>
#include <unordered_map>

namespace mesh2fab
{

namespace
{

bool isIntegral(int type)
{
  switch (type)
  {
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
    case VTK_UNSIGNED_CHAR:
    case VTK_SHORT:
    case VTK_UNSIGNED_SHORT:
    case VTK_INT:
    case VTK_UNSIGNED_INT:
    case VTK_LONG:
    case VTK_UNSIGNED_LONG:
    case VTK_LONG_LONG:
    case VTK_UNSIGNED_LONG_LONG:
    case VTK_ID_TYPE:
      return true;
    default:
      return false;
  }
}

// A per-part field array, checked: nullptr when absent; error when its shape is wrong.
vtkDataArray* partArray(vtkFieldData* fd,
  const char* name,
  int components,
  vtkIdType minTuples,
  std::string& error)
{
  vtkAbstractArray* abstract = fd ? fd->GetAbstractArray(name) : nullptr;
  if (!abstract)
  {
    return nullptr;
  }
  auto* array = vtkDataArray::SafeDownCast(abstract);
  if (!array || array->GetNumberOfComponents() != components ||
    array->GetNumberOfTuples() < minTuples)
  {
    std::ostringstream out;
    out << "field array " << name << " must have " << components << " component(s) and at least "
        << minTuples << " tuples (one per part)";
    error = out.str();
    return nullptr;
  }
  return array;
}

struct PointKey
{
  double x, y, z;
  bool operator==(const PointKey& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct PointKeyHash
{
  std::size_t operator()(const PointKey& k) const
  {
    const std::hash<double> h;
    return h(k.x) ^ (h(k.y) * 31u) ^ (h(k.z) * 1031u);
  }
};

// Original part label (the PartId value) of each triangle: connected components
// of triangles sharing a vertex position.
std::vector<vtkIdType> connectivityLabels(vtkPolyData* triangles)
{
  const vtkIdType numberOfCells = triangles->GetNumberOfCells();
  std::unordered_map<PointKey, int, PointKeyHash> canonical;
  std::vector<int> pointClass(static_cast<std::size_t>(triangles->GetNumberOfPoints()), -1);
  DisjointSets sets(static_cast<std::size_t>(numberOfCells));
  std::vector<int> firstCellOfPoint;
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  vtkCellArray* polys = triangles->GetPolys();
  polys->InitTraversal();
  for (vtkIdType c = 0; polys->GetNextCell(npts, pts); ++c)
  {
    for (vtkIdType k = 0; k < npts; ++k)
    {
      int& cls = pointClass[static_cast<std::size_t>(pts[k])];
      if (cls < 0)
      {
        double p[3];
        triangles->GetPoint(pts[k], p);
        auto it =
          canonical.emplace(PointKey{ p[0], p[1], p[2] }, static_cast<int>(canonical.size()));
        cls = it.first->second;
        if (static_cast<std::size_t>(cls) >= firstCellOfPoint.size())
        {
          firstCellOfPoint.resize(static_cast<std::size_t>(cls) + 1, -1);
        }
      }
      int& first = firstCellOfPoint[static_cast<std::size_t>(cls)];
      if (first < 0)
      {
        first = static_cast<int>(c);
      }
      else
      {
        sets.unite(static_cast<int>(c), first);
      }
    }
  }
  std::vector<vtkIdType> labels(static_cast<std::size_t>(numberOfCells));
  std::map<int, vtkIdType> rootLabel;
  for (vtkIdType c = 0; c < numberOfCells; ++c)
  {
    const int root = sets.find(static_cast<int>(c));
    auto it = rootLabel.emplace(root, static_cast<vtkIdType>(rootLabel.size())).first;
    labels[static_cast<std::size_t>(c)] = it->second;
  }
  return labels;
}

template <class ArrayT>
vtkSmartPointer<ArrayT> makeArray(const char* name, int components, vtkIdType tuples)
{
  auto array = vtkSmartPointer<ArrayT>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(tuples);
  return array;
}

} // namespace

bool ReadModel(vtkPolyData* input, PolyDataModel& result, std::string& error)
{
  result = PolyDataModel();
  if (!input || input->GetNumberOfPoints() == 0)
  {
    error = "the input has no points";
    return false;
  }
  const vtkIdType surfaceCells = input->GetNumberOfPolys() + input->GetNumberOfStrips();
  if (surfaceCells == 0)
  {
    std::ostringstream out;
    out << "the input has no polygons (" << input->GetNumberOfLines() << " lines, "
        << input->GetNumberOfVerts() << " vertices): Mesh2Fab needs surface meshes";
    error = out.str();
    return false;
  }
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      std::ostringstream out;
      out << "point " << i << " has a NaN or infinite coordinate";
      error = out.str();
      return false;
    }
    if (std::max({ std::abs(p[0]), std::abs(p[1]), std::abs(p[2]) }) > maxCoordinate)
    {
      std::ostringstream out;
      out << "point " << i << " has a coordinate beyond 1e100 (rescale the model)";
      error = out.str();
      return false;
    }
  }
  // Every point id of the polygons and strips names a point of the input,
  // before anything reads the points through them.
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  vtkIdType cellIndex = input->GetNumberOfVerts() + input->GetNumberOfLines();
  for (vtkCellArray* cells : { input->GetPolys(), input->GetStrips() })
  {
    if (!cells)
    {
      continue;
    }
    auto iterator = vtk::TakeSmartPointer(cells->NewIterator());
    for (iterator->GoToFirstCell(); !iterator->IsDoneWithTraversal();
         iterator->GoToNextCell(), ++cellIndex)
    {
      vtkIdType npts = 0;
      const vtkIdType* pts = nullptr;
      iterator->GetCurrentCell(npts, pts);
      for (vtkIdType k = 0; k < npts; ++k)
      {
        if (pts[k] < 0 || pts[k] >= numberOfPoints)
        {
          std::ostringstream out;
          out << "cell " << cellIndex << " names point " << pts[k] << ", but the input has "
              << numberOfPoints << " points (ids 0 to " << numberOfPoints - 1 << ")";
          error = out.str();
          return false;
        }
      }
    }
  }
  // Check PartId on the input, before any filter copies it.
  vtkAbstractArray* inputPartId = input->GetCellData()->GetAbstractArray(arrays::PartId);
  if (inputPartId)
  {
    if (!vtkDataArray::SafeDownCast(inputPartId) || !isIntegral(inputPartId->GetDataType()) ||
      inputPartId->GetNumberOfComponents() != 1)
    {
      error = std::string("the PartId cell array must hold one integer per cell, not ") +
        inputPartId->GetDataTypeAsString() + " with " +
        std::to_string(inputPartId->GetNumberOfComponents()) + " component(s)";
      return false;
    }
    if (inputPartId->GetNumberOfTuples() != input->GetNumberOfCells())
    {
      error = "the PartId cell array has " + std::to_string(inputPartId->GetNumberOfTuples()) +
        " values for " + std::to_string(input->GetNumberOfCells()) + " cells";
      return false;
    }
  }

  // Triangles only: polygons and strips are triangulated, lines and vertices dropped.
  vtkNew<vtkPolyData> surface;
  surface->ShallowCopy(input);
  surface->SetVerts(nullptr);
  surface->SetLines(nullptr);
  if (input->GetNumberOfVerts() + input->GetNumberOfLines() > 0)
  {
    // Cell data must follow the dropped cells: rebuild it for polys and strips.
    vtkNew<vtkPolyData> polysOnly;
    polysOnly->SetPoints(input->GetPoints());
    polysOnly->GetPointData()->ShallowCopy(input->GetPointData());
    polysOnly->GetFieldData()->ShallowCopy(input->GetFieldData());
    polysOnly->SetPolys(input->GetPolys());
    polysOnly->SetStrips(input->GetStrips());
    const vtkIdType offset = input->GetNumberOfVerts() + input->GetNumberOfLines();
    vtkCellData* in = input->GetCellData();
    vtkCellData* out = polysOnly->GetCellData();
    out->CopyAllocate(in, surfaceCells);
    for (vtkIdType c = 0; c < surfaceCells; ++c)
    {
      out->CopyData(in, offset + c, c);
    }
    surface->ShallowCopy(polysOnly);
  }
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputData(surface);
  triangulate->PassVertsOff();
  triangulate->PassLinesOff();
  triangulate->Update();
  auto triangles = vtkSmartPointer<vtkPolyData>::New();
  triangles->ShallowCopy(triangulate->GetOutput());
  triangles->GetFieldData()->ShallowCopy(input->GetFieldData());
  const vtkIdType numberOfCells = triangles->GetNumberOfCells();
  if (numberOfCells == 0)
  {
    error = "the input's polygons are all degenerate: no triangle is left";
    return false;
  }

  // Original part label of each triangle.
  std::vector<vtkIdType> labels;
  if (vtkDataArray* ids = triangles->GetCellData()->GetArray(arrays::PartId))
  {
    labels.resize(static_cast<std::size_t>(numberOfCells));
    for (vtkIdType c = 0; c < numberOfCells; ++c)
    {
      const double v = ids->GetComponent(c, 0);
      if (v < 0)
      {
        error = "the PartId cell array has a negative value";
        return false;
      }
      labels[static_cast<std::size_t>(c)] = static_cast<vtkIdType>(v);
    }
  }
  else
  {
    labels = connectivityLabels(triangles);
  }
  std::vector<vtkIdType> distinct(labels);
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  std::unordered_map<vtkIdType, int> partOfLabel;
  for (std::size_t k = 0; k < distinct.size(); ++k)
  {
    partOfLabel[distinct[k]] = static_cast<int>(k);
  }
  const int numberOfParts = static_cast<int>(distinct.size());
  const vtkIdType labelCount = distinct.back() + 1;

  // Geometry of each part, vertices renumbered.
  Model& model = result.model;
  model.parts.resize(static_cast<std::size_t>(numberOfParts));
  result.cellPart.resize(static_cast<std::size_t>(numberOfCells));
  std::vector<std::vector<std::array<int, 3>>> partFaces(static_cast<std::size_t>(numberOfParts));
  std::vector<std::unordered_map<vtkIdType, int>> localIndex(
    static_cast<std::size_t>(numberOfParts));
  std::vector<std::vector<vtkIdType>> partPoints(static_cast<std::size_t>(numberOfParts));
  vtkCellArray* polys = triangles->GetPolys();
  polys->InitTraversal();
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  for (vtkIdType c = 0; polys->GetNextCell(npts, pts); ++c)
  {
    const int p = partOfLabel[labels[static_cast<std::size_t>(c)]];
    result.cellPart[static_cast<std::size_t>(c)] = p;
    std::array<int, 3> face{ { 0, 0, 0 } };
    for (int k = 0; k < 3 && k < npts; ++k)
    {
      auto& local = localIndex[static_cast<std::size_t>(p)];
      auto it = local.find(pts[k]);
      if (it == local.end())
      {
        it = local.emplace(pts[k], static_cast<int>(partPoints[static_cast<std::size_t>(p)].size()))
               .first;
        partPoints[static_cast<std::size_t>(p)].push_back(pts[k]);
      }
      face[static_cast<std::size_t>(k)] = it->second;
    }
    partFaces[static_cast<std::size_t>(p)].push_back(face);
  }
  for (int p = 0; p < numberOfParts; ++p)
  {
    Part& part = model.parts[static_cast<std::size_t>(p)];
    const auto& points = partPoints[static_cast<std::size_t>(p)];
    part.vertices.resize(static_cast<Eigen::Index>(points.size()), 3);
    for (std::size_t v = 0; v < points.size(); ++v)
    {
      double x[3];
      triangles->GetPoint(points[v], x);
      part.vertices.row(static_cast<Eigen::Index>(v)) << x[0], x[1], x[2];
    }
    const auto& faces = partFaces[static_cast<std::size_t>(p)];
    part.faces.resize(static_cast<Eigen::Index>(faces.size()), 3);
    for (std::size_t f = 0; f < faces.size(); ++f)
    {
      part.faces.row(static_cast<Eigen::Index>(f)) << faces[f][0], faces[f][1], faces[f][2];
    }
    part.name = "part_" + std::to_string(p);
  }

  // Per-part field arrays, indexed by the original PartId value.
  vtkFieldData* fd = input->GetFieldData();
  if (auto* names = vtkStringArray::SafeDownCast(fd->GetAbstractArray(arrays::PartName)))
  {
    if (names->GetNumberOfValues() >= labelCount)
    {
      for (int p = 0; p < numberOfParts; ++p)
      {
        const std::string name = names->GetValue(distinct[static_cast<std::size_t>(p)]);
        if (!name.empty())
        {
          model.parts[static_cast<std::size_t>(p)].name = name;
        }
      }
    }
    else
    {
      error = "the PartName array has fewer names than parts";
      return false;
    }
  }
  {
    // Names as every writer can carry them (no control bytes, bounded,
    // unique); the part reader reports each change, this conversion of a
    // pipeline's own data does it quietly.
    mesh2fab::Warnings quiet;
    mesh2fab::cleanPartNames(model.parts, quiet);
  }
  auto forEachPart = [&](vtkDataArray* array, auto&& assign)
  {
    if (!array)
    {
      return;
    }
    for (int p = 0; p < numberOfParts; ++p)
    {
      assign(
        model.parts[static_cast<std::size_t>(p)], array, distinct[static_cast<std::size_t>(p)]);
    }
  };
  error.clear();
  vtkDataArray* material = partArray(fd, arrays::PartMaterial, 1, labelCount, error);
  if (material)
  {
    for (vtkIdType t = 0; t < material->GetNumberOfTuples(); ++t)
    {
      const double value = material->GetComponent(t, 0);
      if (!(value == 0.0 || value == 1.0 || value == 2.0))
      {
        std::ostringstream text;
        text << value;
        error = "the PartMaterial array holds " + text.str() + " at tuple " + std::to_string(t) +
          ": materials are 0 (unknown), 1 (wood) or 2 (metal)";
        return false;
      }
    }
  }
  forEachPart(material,
    [](Part& part, vtkDataArray* a, vtkIdType t)
    {
      const int value = static_cast<int>(a->GetComponent(t, 0));
      part.material = (value == 1 || value == 2) ? static_cast<Material>(value) : Material::Unknown;
    });
  forEachPart(partArray(fd, arrays::PartMaterialConfidence, 1, labelCount, error),
    [](Part& part, vtkDataArray* a, vtkIdType t)
    { part.materialConfidence = a->GetComponent(t, 0); });
  vtkDataArray* center = partArray(fd, arrays::PartOBBCenter, 3, labelCount, error);
  vtkDataArray* axes = partArray(fd, arrays::PartOBBAxes, 9, labelCount, error);
  vtkDataArray* extent = partArray(fd, arrays::PartOBBExtent, 3, labelCount, error);
  if (center && axes && extent)
  {
    result.analysed = true;
    model.analysed = true;
    for (int p = 0; p < numberOfParts; ++p)
    {
      const vtkIdType t = distinct[static_cast<std::size_t>(p)];
      OrientedBox& box = model.parts[static_cast<std::size_t>(p)].box;
      for (int k = 0; k < 3; ++k)
      {
        box.center[k] = center->GetComponent(t, k);
        box.extent[k] = extent->GetComponent(t, k);
        for (int r = 0; r < 3; ++r)
        {
          box.axes(r, k) = axes->GetComponent(t, 3 * k + r);
        }
      }
    }
  }
  forEachPart(partArray(fd, arrays::PartArea, 1, labelCount, error),
    [](Part& part, vtkDataArray* a, vtkIdType t) { part.area = a->GetComponent(t, 0); });
  forEachPart(partArray(fd, arrays::PartAreaRatio, 1, labelCount, error),
    [](Part& part, vtkDataArray* a, vtkIdType t) { part.areaRatio = a->GetComponent(t, 0); });
  forEachPart(partArray(fd, arrays::PartThickness, 1, labelCount, error),
    [](Part& part, vtkDataArray* a, vtkIdType t) { part.thickness = a->GetComponent(t, 0); });
  forEachPart(partArray(fd, arrays::PartShapeClass, 1, labelCount, error),
    [](Part& part, vtkDataArray* a, vtkIdType t)
    {
      const int value = static_cast<int>(a->GetComponent(t, 0));
      part.shapeClass =
        (value >= 0 && value <= 3) ? static_cast<ShapeClass>(value) : ShapeClass::Other;
    });
  forEachPart(partArray(fd, arrays::PartSourceModel, 1, labelCount, error),
    [](Part& part, vtkDataArray* a, vtkIdType t)
    { part.sourceModel = static_cast<int>(a->GetComponent(t, 0)); });
  forEachPart(partArray(fd, arrays::PartSourcePart, 1, labelCount, error),
    [](Part& part, vtkDataArray* a, vtkIdType t)
    { part.sourcePart = static_cast<int>(a->GetComponent(t, 0)); });
  if (!error.empty())
  {
    return false;
  }

  // Contacts and repetitions, where present; edges to parts that are not in the
  // input (removed by an upstream filter) are dropped.
  auto mapPart = [&](double label) -> int
  {
    const auto it = partOfLabel.find(static_cast<vtkIdType>(label));
    return it == partOfLabel.end() ? -1 : it->second;
  };
  if (vtkDataArray* pairs = fd->GetArray(arrays::ContactPair))
  {
    if (pairs->GetNumberOfComponents() != 2)
    {
      error = "the ContactPair array must have 2 components";
      return false;
    }
    const vtkIdType e = pairs->GetNumberOfTuples();
    auto contactArray = [&](const char* name, int components) -> vtkDataArray*
    {
      vtkDataArray* a = fd->GetArray(name);
      return (a && a->GetNumberOfComponents() == components && a->GetNumberOfTuples() == e)
        ? a
        : nullptr;
    };
    vtkDataArray* point = contactArray(arrays::ContactPoint, 3);
    vtkDataArray* distance = contactArray(arrays::ContactDistance, 1);
    vtkDataArray* angle = contactArray(arrays::ContactAngle, 1);
    vtkDataArray* tenon = contactArray(arrays::JointTenonPart, 1);
    vtkDataArray* mortise = contactArray(arrays::JointMortisePart, 1);
    vtkDataArray* confidence = contactArray(arrays::JointConfidence, 1);
    vtkDataArray* ambiguous = contactArray(arrays::JointAmbiguous, 1);
    model.jointsInferred = tenon && mortise && confidence && ambiguous;
    vtkDataArray* feasibility = contactArray(arrays::ContactAngleFeasibility, 1);
    vtkDataArray* angleBefore = contactArray(arrays::ContactAngleBefore, 1);
    vtkDataArray* isNew = contactArray(arrays::ContactIsNew, 1);
    model.anglesOptimized = feasibility && angleBefore && isNew;
    auto* joint = vtkStringArray::SafeDownCast(fd->GetAbstractArray(arrays::JointType));
    if (joint && joint->GetNumberOfValues() != e)
    {
      joint = nullptr;
    }
    for (vtkIdType c = 0; c < e; ++c)
    {
      Contact contact;
      contact.parts = { { mapPart(pairs->GetComponent(c, 0)),
        mapPart(pairs->GetComponent(c, 1)) } };
      if (contact.parts[0] < 0 || contact.parts[1] < 0 || contact.parts[0] == contact.parts[1])
      {
        continue;
      }
      if (point)
      {
        contact.point = Eigen::Vector3d(
          point->GetComponent(c, 0), point->GetComponent(c, 1), point->GetComponent(c, 2));
      }
      contact.distance = distance ? distance->GetComponent(c, 0) : 0.0;
      contact.angle = angle ? angle->GetComponent(c, 0) : notApplicable;
      contact.jointType = joint ? joint->GetValue(c) : std::string();
      if (tenon && mortise && confidence && ambiguous)
      {
        contact.tenonPart = mapPart(tenon->GetComponent(c, 0));
        contact.mortisePart = mapPart(mortise->GetComponent(c, 0));
        contact.jointConfidence = confidence->GetComponent(c, 0);
        contact.jointAmbiguous = ambiguous->GetComponent(c, 0) != 0;
      }
      if (model.anglesOptimized)
      {
        contact.feasibility = feasibility->GetComponent(c, 0);
        contact.angleBefore = angleBefore->GetComponent(c, 0);
        contact.isNew = isNew->GetComponent(c, 0) != 0;
      }
      model.contacts.push_back(contact);
    }
  }
  if (vtkDataArray* pairs = fd->GetArray(arrays::RepetitionPair))
  {
    if (pairs->GetNumberOfComponents() == 2)
    {
      for (vtkIdType r = 0; r < pairs->GetNumberOfTuples(); ++r)
      {
        const int a = mapPart(pairs->GetComponent(r, 0));
        const int b = mapPart(pairs->GetComponent(r, 1));
        if (a >= 0 && b >= 0 && a != b)
        {
          model.repetitions.push_back({ { std::min(a, b), std::max(a, b) } });
        }
      }
    }
  }
  if (vtkDataArray* scale = fd->GetArray(arrays::ModelScale))
  {
    if (scale->GetNumberOfTuples() > 0)
    {
      model.scale = scale->GetComponent(0, 0);
    }
  }
  if (auto* category = vtkStringArray::SafeDownCast(fd->GetAbstractArray(arrays::ModelCategory)))
  {
    if (category->GetNumberOfValues() > 0)
    {
      model.category = category->GetValue(0);
    }
  }
  if (vtkDataArray* up = fd->GetArray(arrays::ModelUpAxis))
  {
    if (up->GetNumberOfComponents() == 3 && up->GetNumberOfTuples() > 0)
    {
      const Eigen::Vector3d u(
        up->GetComponent(0, 0), up->GetComponent(0, 1), up->GetComponent(0, 2));
      if (!u.allFinite() || !(u.norm() > 0.0))
      {
        error = "the ModelUpAxis array must hold a finite, non-zero direction";
        return false;
      }
      model.up = u.normalized();
    }
  }
  if (model.anglesOptimized)
  {
    vtkDataArray* pairs = fd->GetArray(arrays::BrokenContactPair);
    vtkDataArray* points = fd->GetArray(arrays::BrokenContactPoint);
    vtkDataArray* angles = fd->GetArray(arrays::BrokenContactAngle);
    if (pairs && points && angles && pairs->GetNumberOfComponents() == 2 &&
      points->GetNumberOfComponents() == 3 &&
      points->GetNumberOfTuples() == pairs->GetNumberOfTuples() &&
      angles->GetNumberOfTuples() == pairs->GetNumberOfTuples())
    {
      for (vtkIdType b = 0; b < pairs->GetNumberOfTuples(); ++b)
      {
        Contact contact;
        contact.parts = { { mapPart(pairs->GetComponent(b, 0)),
          mapPart(pairs->GetComponent(b, 1)) } };
        if (contact.parts[0] < 0 || contact.parts[1] < 0)
        {
          continue;
        }
        contact.point = Eigen::Vector3d(
          points->GetComponent(b, 0), points->GetComponent(b, 1), points->GetComponent(b, 2));
        contact.angle = angles->GetComponent(b, 0);
        model.brokenContacts.push_back(contact);
      }
    }
  }
  result.triangles = triangles;
  return true;
}

void WriteModelArrays(const Model& model, const std::vector<int>& cellPart, vtkPolyData* output)
{
  const vtkIdType n = static_cast<vtkIdType>(model.parts.size());
  const vtkIdType cells = static_cast<vtkIdType>(cellPart.size());

  auto partId = makeArray<vtkIdTypeArray>(arrays::PartId, 1, cells);
  auto cellMaterial = makeArray<vtkIntArray>(arrays::Material, 1, cells);
  for (vtkIdType c = 0; c < cells; ++c)
  {
    const int p = cellPart[static_cast<std::size_t>(c)];
    partId->SetValue(c, p);
    cellMaterial->SetValue(c, static_cast<int>(model.parts[static_cast<std::size_t>(p)].material));
  }
  output->GetCellData()->AddArray(partId);
  output->GetCellData()->AddArray(cellMaterial);
  output->GetCellData()->SetActiveScalars(arrays::Material);

  vtkFieldData* fd = output->GetFieldData();
  auto names = vtkSmartPointer<vtkStringArray>::New();
  names->SetName(arrays::PartName);
  names->SetNumberOfValues(n);
  auto material = makeArray<vtkIntArray>(arrays::PartMaterial, 1, n);
  auto confidence = makeArray<vtkDoubleArray>(arrays::PartMaterialConfidence, 1, n);
  auto center = makeArray<vtkDoubleArray>(arrays::PartOBBCenter, 3, n);
  auto axes = makeArray<vtkDoubleArray>(arrays::PartOBBAxes, 9, n);
  auto extent = makeArray<vtkDoubleArray>(arrays::PartOBBExtent, 3, n);
  auto area = makeArray<vtkDoubleArray>(arrays::PartArea, 1, n);
  auto ratio = makeArray<vtkDoubleArray>(arrays::PartAreaRatio, 1, n);
  auto thickness = makeArray<vtkDoubleArray>(arrays::PartThickness, 1, n);
  auto shape = makeArray<vtkIntArray>(arrays::PartShapeClass, 1, n);
  auto sourceModel = makeArray<vtkIntArray>(arrays::PartSourceModel, 1, n);
  auto sourcePart = makeArray<vtkIntArray>(arrays::PartSourcePart, 1, n);
  for (vtkIdType p = 0; p < n; ++p)
  {
    const Part& part = model.parts[static_cast<std::size_t>(p)];
    names->SetValue(p, part.name);
    material->SetValue(p, static_cast<int>(part.material));
    confidence->SetValue(p, part.materialConfidence);
    for (int k = 0; k < 3; ++k)
    {
      center->SetComponent(p, k, part.box.center[k]);
      extent->SetComponent(p, k, part.box.extent[k]);
      for (int r = 0; r < 3; ++r)
      {
        axes->SetComponent(p, 3 * k + r, part.box.axes(r, k));
      }
    }
    area->SetValue(p, part.area);
    ratio->SetValue(p, part.areaRatio);
    thickness->SetValue(p, part.thickness);
    shape->SetValue(p, static_cast<int>(part.shapeClass));
    sourceModel->SetValue(p, part.sourceModel);
    sourcePart->SetValue(p, part.sourcePart);
  }
  fd->AddArray(names);
  fd->AddArray(material);
  fd->AddArray(confidence);
  if (model.analysed)
  {
    for (vtkAbstractArray* a : std::initializer_list<vtkAbstractArray*>{
           center, axes, extent, area, ratio, thickness, shape })
    {
      fd->AddArray(a);
    }
  }
  const bool replaced = std::any_of(
    model.parts.begin(), model.parts.end(), [](const Part& part) { return part.sourceModel >= 0; });
  if (replaced)
  {
    fd->AddArray(sourceModel);
    fd->AddArray(sourcePart);
  }

  const vtkIdType e = static_cast<vtkIdType>(model.contacts.size());
  auto pair = makeArray<vtkIdTypeArray>(arrays::ContactPair, 2, e);
  auto point = makeArray<vtkDoubleArray>(arrays::ContactPoint, 3, e);
  auto distance = makeArray<vtkDoubleArray>(arrays::ContactDistance, 1, e);
  auto angle = makeArray<vtkDoubleArray>(arrays::ContactAngle, 1, e);
  auto joint = vtkSmartPointer<vtkStringArray>::New();
  joint->SetName(arrays::JointType);
  joint->SetNumberOfValues(e);
  bool anyJoint = false;
  for (vtkIdType c = 0; c < e; ++c)
  {
    const Contact& contact = model.contacts[static_cast<std::size_t>(c)];
    pair->SetComponent(c, 0, contact.parts[0]);
    pair->SetComponent(c, 1, contact.parts[1]);
    for (int k = 0; k < 3; ++k)
    {
      point->SetComponent(c, k, contact.point[k]);
    }
    distance->SetValue(c, contact.distance);
    angle->SetValue(c, contact.angle);
    joint->SetValue(c, contact.jointType);
    anyJoint = anyJoint || !contact.jointType.empty();
  }
  if (model.analysed || e > 0)
  {
    fd->AddArray(pair);
    fd->AddArray(point);
    fd->AddArray(distance);
    fd->AddArray(angle);
  }
  if (anyJoint)
  {
    fd->AddArray(joint);
  }
  else
  {
    fd->RemoveArray(arrays::JointType);
  }
  // Arrays of later stages describe contacts as they were: they go with them,
  // unless the model carries them.
  for (const char* stale : { arrays::ContactAngleFeasibility,
         arrays::ContactAngleBefore,
         arrays::ContactIsNew,
         arrays::BrokenContactPair,
         arrays::BrokenContactPoint,
         arrays::BrokenContactAngle,
         arrays::JointTenonPart,
         arrays::JointMortisePart,
         arrays::JointConfidence,
         arrays::JointAmbiguous })
  {
    fd->RemoveArray(stale);
  }
  if (model.anglesOptimized)
  {
    auto feasibility = makeArray<vtkDoubleArray>(arrays::ContactAngleFeasibility, 1, e);
    auto before = makeArray<vtkDoubleArray>(arrays::ContactAngleBefore, 1, e);
    auto isNew = makeArray<vtkIntArray>(arrays::ContactIsNew, 1, e);
    for (vtkIdType c = 0; c < e; ++c)
    {
      const Contact& contact = model.contacts[static_cast<std::size_t>(c)];
      feasibility->SetValue(c, contact.feasibility);
      before->SetValue(c, contact.angleBefore);
      isNew->SetValue(c, contact.isNew ? 1 : 0);
    }
    fd->AddArray(feasibility);
    fd->AddArray(before);
    fd->AddArray(isNew);
    const auto b = static_cast<vtkIdType>(model.brokenContacts.size());
    auto brokenPair = makeArray<vtkIdTypeArray>(arrays::BrokenContactPair, 2, b);
    auto brokenPoint = makeArray<vtkDoubleArray>(arrays::BrokenContactPoint, 3, b);
    auto brokenAngle = makeArray<vtkDoubleArray>(arrays::BrokenContactAngle, 1, b);
    for (vtkIdType k = 0; k < b; ++k)
    {
      const Contact& contact = model.brokenContacts[static_cast<std::size_t>(k)];
      brokenPair->SetComponent(k, 0, contact.parts[0]);
      brokenPair->SetComponent(k, 1, contact.parts[1]);
      for (int d = 0; d < 3; ++d)
      {
        brokenPoint->SetComponent(k, d, contact.point[d]);
      }
      brokenAngle->SetValue(k, contact.angle);
    }
    fd->AddArray(brokenPair);
    fd->AddArray(brokenPoint);
    fd->AddArray(brokenAngle);
  }
  if (model.jointsInferred)
  {
    auto tenon = makeArray<vtkIdTypeArray>(arrays::JointTenonPart, 1, e);
    auto mortise = makeArray<vtkIdTypeArray>(arrays::JointMortisePart, 1, e);
    auto confidence = makeArray<vtkDoubleArray>(arrays::JointConfidence, 1, e);
    auto ambiguous = makeArray<vtkIntArray>(arrays::JointAmbiguous, 1, e);
    for (vtkIdType c = 0; c < e; ++c)
    {
      const Contact& contact = model.contacts[static_cast<std::size_t>(c)];
      tenon->SetValue(c, contact.tenonPart);
      mortise->SetValue(c, contact.mortisePart);
      confidence->SetValue(c, contact.jointConfidence);
      ambiguous->SetValue(c, contact.jointAmbiguous ? 1 : 0);
    }
    fd->AddArray(tenon);
    fd->AddArray(mortise);
    fd->AddArray(confidence);
    fd->AddArray(ambiguous);
  }

  auto repetition = makeArray<vtkIdTypeArray>(
    arrays::RepetitionPair, 2, static_cast<vtkIdType>(model.repetitions.size()));
  for (std::size_t r = 0; r < model.repetitions.size(); ++r)
  {
    repetition->SetComponent(static_cast<vtkIdType>(r), 0, model.repetitions[r][0]);
    repetition->SetComponent(static_cast<vtkIdType>(r), 1, model.repetitions[r][1]);
  }
  if (model.analysed || !model.repetitions.empty())
  {
    fd->AddArray(repetition);
  }
  if (model.scale > 0.0)
  {
    auto scale = makeArray<vtkDoubleArray>(arrays::ModelScale, 1, 1);
    scale->SetValue(0, model.scale);
    fd->AddArray(scale);
  }
  if (model.up.norm() > 0.0)
  {
    auto up = makeArray<vtkDoubleArray>(arrays::ModelUpAxis, 3, 1);
    for (int d = 0; d < 3; ++d)
    {
      up->SetComponent(0, d, model.up[d]);
    }
    fd->AddArray(up);
  }
  if (!model.category.empty())
  {
    auto category = vtkSmartPointer<vtkStringArray>::New();
    category->SetName(arrays::ModelCategory);
    category->InsertNextValue(model.category);
    fd->AddArray(category);
  }
}

vtkSmartPointer<vtkPolyData> ToPolyData(const Model& model)
{
  auto output = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  std::vector<int> cellPart;
  vtkIdType offset = 0;
  for (std::size_t p = 0; p < model.parts.size(); ++p)
  {
    const Part& part = model.parts[p];
    for (Eigen::Index v = 0; v < part.vertices.rows(); ++v)
    {
      points->InsertNextPoint(part.vertices(v, 0), part.vertices(v, 1), part.vertices(v, 2));
    }
    for (Eigen::Index f = 0; f < part.faces.rows(); ++f)
    {
      const vtkIdType ids[3] = {
        offset + part.faces(f, 0), offset + part.faces(f, 1), offset + part.faces(f, 2)
      };
      polys->InsertNextCell(3, ids);
      cellPart.push_back(static_cast<int>(p));
    }
    offset += static_cast<vtkIdType>(part.vertices.rows());
  }
  output->SetPoints(points);
  output->SetPolys(polys);
  WriteModelArrays(model, cellPart, output);
  return output;
}

vtkSmartPointer<vtkPolyData> ToGraph(const Model& model)
{
  auto graph = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  auto pointPart = makeArray<vtkIdTypeArray>(arrays::PartId, 1, 0);
  for (const auto& part : model.parts)
  {
    points->InsertNextPoint(part.box.center.data());
    pointPart->InsertNextValue(static_cast<vtkIdType>(&part - model.parts.data()));
  }
  vtkNew<vtkCellArray> lines;
  auto kind = makeArray<vtkIntArray>(arrays::GraphEdgeKind, 1, 0);
  auto pair = makeArray<vtkIdTypeArray>(arrays::ContactPair, 2, 0);
  auto angle = makeArray<vtkDoubleArray>(arrays::ContactAngle, 1, 0);
  auto distance = makeArray<vtkDoubleArray>(arrays::ContactDistance, 1, 0);
  auto joint = vtkSmartPointer<vtkStringArray>::New();
  joint->SetName(arrays::JointType);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& contact : model.contacts)
  {
    const vtkIdType c = points->InsertNextPoint(contact.point.data());
    pointPart->InsertNextValue(-1);
    const vtkIdType ids[3] = { contact.parts[0], c, contact.parts[1] };
    lines->InsertNextCell(3, ids);
    kind->InsertNextValue(0);
    const double p[2] = { static_cast<double>(contact.parts[0]),
      static_cast<double>(contact.parts[1]) };
    pair->InsertNextTuple(p);
    angle->InsertNextValue(contact.angle);
    distance->InsertNextValue(contact.distance);
    joint->InsertNextValue(contact.jointType);
  }
  auto feasibility = makeArray<vtkDoubleArray>(arrays::ContactAngleFeasibility, 1, 0);
  for (const auto& contact : model.contacts)
  {
    feasibility->InsertNextValue(model.anglesOptimized ? contact.feasibility : nan);
  }
  // Contacts the angle stage broke, drawn as they were.
  for (const auto& contact : model.brokenContacts)
  {
    const vtkIdType c = points->InsertNextPoint(contact.point.data());
    pointPart->InsertNextValue(-1);
    const vtkIdType ids[3] = { contact.parts[0], c, contact.parts[1] };
    lines->InsertNextCell(3, ids);
    kind->InsertNextValue(2);
    const double p[2] = { static_cast<double>(contact.parts[0]),
      static_cast<double>(contact.parts[1]) };
    pair->InsertNextTuple(p);
    angle->InsertNextValue(contact.angle);
    distance->InsertNextValue(nan);
    joint->InsertNextValue("");
    feasibility->InsertNextValue(nan);
  }
  for (const auto& repetition : model.repetitions)
  {
    feasibility->InsertNextValue(nan);
    const vtkIdType ids[2] = { repetition[0], repetition[1] };
    lines->InsertNextCell(2, ids);
    kind->InsertNextValue(1);
    const double p[2] = { static_cast<double>(repetition[0]), static_cast<double>(repetition[1]) };
    pair->InsertNextTuple(p);
    angle->InsertNextValue(nan);
    distance->InsertNextValue(nan);
    joint->InsertNextValue("");
  }
  graph->SetPoints(points);
  graph->SetLines(lines);
  graph->GetPointData()->AddArray(pointPart);
  graph->GetCellData()->AddArray(kind);
  graph->GetCellData()->AddArray(pair);
  graph->GetCellData()->AddArray(angle);
  graph->GetCellData()->AddArray(distance);
  graph->GetCellData()->AddArray(joint);
  if (model.anglesOptimized)
  {
    graph->GetCellData()->AddArray(feasibility);
  }
  graph->GetCellData()->SetActiveScalars(arrays::GraphEdgeKind);
  return graph;
}

void WriteStageOutputs(const PolyDataModel& result, vtkPolyData* output, vtkPolyData* graph)
{
  output->ShallowCopy(result.triangles);
  WriteModelArrays(result.model, result.cellPart, output);
  graph->ShallowCopy(ToGraph(result.model));
}

} // namespace mesh2fab
