// The fabrication specification (section 4.5, "Generating Fabrication
// Specifications"): what a maker needs to build the model.
//
// The cut list has one row per group of identical parts (a class of the
// repetition graph with one material): the parts' names, how many, the
// material, and length x width x thickness (the OBB sides, longest first) in
// the model's units and in millimetres, with the stock thickness d* (a board's
// thickness, a tube's wall), in the model's units (the caller converts). The
// joint list has one row per contact: the two parts, the joint type, the tenon
// and mortise parts, and for joints with a tenon the tenon's size as
// woodworkers size it.
#pragma once

#include "Model.h"

#include <array>
#include <string>
#include <vector>

namespace mesh2fab
{

struct FabricationOptions
{
  // A tenon is this fraction of its part's thickness and of its width (the
  // woodworker's rule of thirds)...
  double tenonThicknessFraction = 1.0 / 3.0;
  double tenonWidthFraction = 2.0 / 3.0;
  // ...and enters the mortise part this fraction of the mortise part's depth
  // along the tenon's axis (chordAlong).
  double tenonDepthFraction = 2.0 / 3.0;
  // ...but no longer than this many times its part's width: a bulky mortise
  // part (a frame drawn as one block) does not take a tenon half a metre long.
  double tenonLengthLimit = 1.5;
};

struct CutListRow
{
  std::vector<int> parts; // the identical parts
  std::string names;      // their names, comma separated
  Material material = Material::Unknown;
  ShapeClass shapeClass = ShapeClass::Other;      // bar, bent tube or rod, board, block
  double length = 0.0, width = 0.0, height = 0.0; // OBB sides, model units, longest first
  double stockThickness = 0.0;                    // d*, model units
};

struct JointListRow
{
  int contact = -1;
  std::array<int, 2> parts{ { -1, -1 } };
  std::string type;
  int tenon = -1;
  int mortise = -1;
  bool ambiguous = false;
  double confidence = 0.0;
  // Tenon thickness x width x depth (model units), zero where there is no tenon.
  double tenonThickness = 0.0, tenonWidth = 0.0, tenonLength = 0.0;
};

// The cut list of an analysed model, groups in order of their first part.
std::vector<CutListRow> cutList(const Model& model);

// Fails (an empty list and false) when options are out of range.
bool validFabricationOptions(const FabricationOptions& options);

// The tenon of a tenon joint (contact.tenonPart and mortisePart set), before
// any clearance: it stands on the end face of the tenon part's OBB nearer the
// contact point. `block.axes` column 0 runs along the tenon into the mortise
// part, column 1 along the tenon part's width, column 2 along its thickness;
// `block.extent` holds the full sizes along them (length, width, thickness:
// not sorted). Returns false when the contact has no tenon.
bool tenonBlock(const Model& model,
  const Contact& contact,
  const FabricationOptions& sizes,
  OrientedBox& block);

// How near a point lies to an end of the part's longest axis: 0 at the
// middle, 1 at (or beyond) an end.
double endness(const Part& part, const Eigen::Vector3d& point);

// The part of a contact whose end meets the other (the larger endness; the
// tenon part where one is set) and the part it meets.
void endAndFaceParts(const Model& model, const Contact& contact, int& end, int& face);

// The size of a box along a unit direction: sum_k |axis_k . u| extent_k (the
// extent of its shadow on the line).
double sizeAlong(const OrientedBox& box, const Eigen::Vector3d& u);

// The length inside a box of the line through its centre along unit u:
// min_k extent_k / |axis_k . u|, the depth a tenon entering along u finds;
// `axis`, where given, receives the side k that bounds it.
double chordAlong(const OrientedBox& box, const Eigen::Vector3d& u, int* axis = nullptr);

// Whether a point lies in a box (grown by `margin` on every side).
bool insideBox(const OrientedBox& box, const Eigen::Vector3d& point, double margin = 0.0);

// Whether a tenon joint's tenon (tenonBlock) stands in its mortise part: its
// shoulder, the tenon part's end face centre, in the mortise part's box or
// within a quarter of the tenon's thickness of it. A tenon part whose end face
// is off the mortise part (a diagonal brace touching it with a corner) has none.
bool tenonInMortise(const Model& model, const Contact& contact, const FabricationOptions& sizes);

// The joint list of an analysed model (with joints inferred or tagged).
std::vector<JointListRow> jointList(const Model& model, const FabricationOptions& options);

} // namespace mesh2fab
