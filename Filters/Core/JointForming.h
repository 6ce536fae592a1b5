// Joint forming: the geometric modification of section 4.5. For every
// mortise-and-tenon joint the tenon is made on the tenon part and cut out of
// the mortise part, by constructive solid geometry on the parts' closed
// meshes (CGAL's Polygon Mesh Processing corefinement, exact constructions).
//
// The tenon stands on the end face of the tenon part's OBB that meets the
// mortise part: its cross-section is tenonThicknessFraction of the part's
// thickness by tenonWidthFraction of its width (the woodworker's rule of
// thirds), centred on the face, and it enters the mortise part by
// tenonDepthFraction of that part's depth along the tenon. The tenon part
// gains the tenon (union); the mortise part loses the tenon grown by the fit
// clearance on every side but the shoulder (difference), so that the two do
// not interfere.
//
// A part whose mesh is not closed, not manifold, self-intersecting or does not
// bound a volume (after merging coincident vertices) is not formed; the joint
// is reported with the reason. Joints of other types are not cut (dowels,
// screws, welds, ... are listed by the fabrication specification).
#pragma once

#include "Fabrication.h"
#include "Model.h"
#include "Status.h"

#include <string>
#include <vector>

namespace mesh2fab
{

struct JointFormingOptions
{
  FabricationOptions sizes; // the tenon's proportions
  // Fit clearance between tenon and mortise, in millimetres, and the model's
  // millimetres per unit.
  double clearanceMm = 0.2;
  double millimetresPerUnit = 1000.0;
};

struct JointFormingReport
{
  int formed = 0; // joints cut
  // Joints not cut, with the reason ("mortise part 'seat' is not closed").
  std::vector<int> skippedContacts;
  std::vector<std::string> skippedReasons;
  int otherTypes = 0;           // joints of types that are not cut
  std::vector<int> formedParts; // parts whose mesh changed
  double seconds = 0.0;
};

// Cuts every mortise-and-tenon joint of `model` (joints inferred or tagged).
Status formJoints(Model& model,
  const JointFormingOptions& options,
  JointFormingReport& report,
  Warnings& warnings,
  const ProgressCallback& progress = ProgressCallback());

// Checks that a mesh is closed, manifold, free of self-intersections and
// bounds a volume; the reason otherwise. Coincident vertices are merged first.
bool isSolid(const Part& part, std::string& reason);

// The volume enclosed by a closed mesh (absolute), and the volume of the
// intersection of two closed meshes (0 where they do not overlap).
double solidVolume(const Part& part);
double intersectionVolume(const Part& a, const Part& b);

} // namespace mesh2fab
