#include "Fabrication.h"

#include "DisjointSets.h"
#include "Joints.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

namespace mesh2fab
{

std::vector<CutListRow> cutList(const Model& model)
{
  const int n = model.numberOfParts();
  // Classes of the repetition graph, split by material.
  DisjointSets classes(static_cast<std::size_t>(n));
  for (const auto& r : model.repetitions)
  {
    if (model.parts[static_cast<std::size_t>(r[0])].material ==
      model.parts[static_cast<std::size_t>(r[1])].material)
    {
      classes.unite(r[0], r[1]);
    }
  }
  std::map<int, std::size_t> rowOf;
  std::vector<CutListRow> rows;
  for (int p = 0; p < n; ++p)
  {
    const int root = classes.find(p);
    auto it = rowOf.find(root);
    if (it == rowOf.end())
    {
      it = rowOf.emplace(root, rows.size()).first;
      CutListRow row;
      const Part& part = model.parts[static_cast<std::size_t>(p)];
      row.material = part.material;
      row.shapeClass = part.shapeClass;
      row.length = part.box.extent[0];
      row.width = part.box.extent[1];
      row.height = part.box.extent[2];
      row.stockThickness = part.thickness;
      rows.push_back(row);
    }
    CutListRow& row = rows[it->second];
    row.parts.push_back(p);
    row.names += (row.names.empty() ? "" : ", ") + model.parts[static_cast<std::size_t>(p)].name;
  }
  return rows;
}

bool tenonBlock(const Model& model,
  const Contact& contact,
  const FabricationOptions& sizes,
  OrientedBox& block)
{
  const int n = model.numberOfParts();
  if (contact.tenonPart < 0 || contact.mortisePart < 0 || contact.tenonPart >= n ||
    contact.mortisePart >= n || contact.tenonPart == contact.mortisePart)
  {
    return false;
  }
  const OrientedBox& tenon = model.parts[static_cast<std::size_t>(contact.tenonPart)].box;
  const OrientedBox& mortise = model.parts[static_cast<std::size_t>(contact.mortisePart)].box;
  const double side = (contact.point - tenon.center).dot(tenon.axes.col(0)) >= 0.0 ? 1.0 : -1.0;
  const Eigen::Vector3d along = side * tenon.axes.col(0);
  const double depth = chordAlong(mortise, along); // of the mortise part along the tenon
  block.extent = Eigen::Vector3d(
    std::min(sizes.tenonDepthFraction * depth, sizes.tenonLengthLimit * tenon.extent[1]),
    sizes.tenonWidthFraction * tenon.extent[1],
    sizes.tenonThicknessFraction * tenon.extent[2]);
  block.axes.col(0) = along;
  block.axes.col(1) = tenon.axes.col(1);
  block.axes.col(2) = along.cross(tenon.axes.col(1));
  const Eigen::Vector3d face = tenon.center + 0.5 * tenon.extent[0] * along;
  block.center = face + 0.5 * block.extent[0] * along;
  return block.extent.minCoeff() > 0.0;
}

double endness(const Part& part, const Eigen::Vector3d& point)
{
  const double half = 0.5 * part.box.extent[0];
  if (!(half > 0.0))
  {
    return 0.0;
  }
  return std::min(1.0, std::abs((point - part.box.center).dot(part.box.axes.col(0))) / half);
}

void endAndFaceParts(const Model& model, const Contact& contact, int& end, int& face)
{
  const int n = model.numberOfParts();
  if (contact.tenonPart >= 0 && contact.mortisePart >= 0 && contact.tenonPart < n &&
    contact.mortisePart < n && contact.tenonPart != contact.mortisePart)
  {
    end = contact.tenonPart;
    face = contact.mortisePart;
    return;
  }
  const int i = contact.parts[0], j = contact.parts[1];
  const double ei = endness(model.parts[static_cast<std::size_t>(i)], contact.point);
  const double ej = endness(model.parts[static_cast<std::size_t>(j)], contact.point);
  end = ei >= ej ? i : j;
  face = ei >= ej ? j : i;
}

double sizeAlong(const OrientedBox& box, const Eigen::Vector3d& u)
{
  double size = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    size += box.extent[k] * std::abs(box.axes.col(k).dot(u));
  }
  return size;
}

double chordAlong(const OrientedBox& box, const Eigen::Vector3d& u, int* axis)
{
  double chord = std::numeric_limits<double>::infinity();
  int bound = 0;
  for (int k = 0; k < 3; ++k)
  {
    const double c = std::abs(box.axes.col(k).dot(u));
    if (c > 1e-12 && box.extent[k] / c < chord)
    {
      chord = box.extent[k] / c;
      bound = k;
    }
  }
  if (axis)
  {
    *axis = bound;
  }
  return std::isfinite(chord) ? chord : 0.0;
}

bool insideBox(const OrientedBox& box, const Eigen::Vector3d& point, double margin)
{
  const Eigen::Vector3d local = box.axes.transpose() * (point - box.center);
  return (local.array().abs() <= 0.5 * box.extent.array() + margin).all();
}

bool tenonInMortise(const Model& model, const Contact& contact, const FabricationOptions& sizes)
{
  OrientedBox block;
  if (!tenonBlock(model, contact, sizes, block))
  {
    return false;
  }
  // The tenon part meets the mortise part at its end, not in the middle of
  // its span (two members side by side, a leg laminated of two pieces): a
  // tenon from the end nearer such a contact would leave the part where
  // nothing receives it.
  if (endness(model.parts[static_cast<std::size_t>(contact.tenonPart)], contact.point) < 0.5)
  {
    return false;
  }
  // The shoulder (the tenon part's end face centre) in or at the mortise part.
  const Eigen::Vector3d shoulder = block.center - 0.5 * block.extent[0] * block.axes.col(0);
  return insideBox(model.parts[static_cast<std::size_t>(contact.mortisePart)].box,
    shoulder,
    0.25 * block.extent[2] + 1e-9 * model.scale);
}

bool validFabricationOptions(const FabricationOptions& options)
{
  auto fraction = [](double f) { return f > 0.0 && f <= 1.0; };
  return fraction(options.tenonThicknessFraction) && fraction(options.tenonWidthFraction) &&
    fraction(options.tenonDepthFraction);
}

std::vector<JointListRow> jointList(const Model& model, const FabricationOptions& options)
{
  std::vector<JointListRow> rows;
  for (std::size_t c = 0; c < model.contacts.size(); ++c)
  {
    const Contact& contact = model.contacts[c];
    JointListRow row;
    row.contact = static_cast<int>(c);
    row.parts = contact.parts;
    row.type = contact.jointType;
    row.tenon = contact.tenonPart;
    row.mortise = contact.mortisePart;
    row.ambiguous = contact.jointAmbiguous;
    row.confidence = std::isnan(contact.jointConfidence) ? 0.0 : contact.jointConfidence;
    OrientedBox block;
    if (tenonBlock(model, contact, options, block))
    {
      row.tenonLength = block.extent[0];
      row.tenonWidth = block.extent[1];
      row.tenonThickness = block.extent[2];
    }
    rows.push_back(row);
  }
  return rows;
}

} // namespace mesh2fab
