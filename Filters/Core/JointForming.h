// Joint forming: the geometric modification of section 4.5, by constructive
// solid geometry on the parts' closed meshes (CGAL's Polygon Mesh Processing
// corefinement, exact constructions).
//
// First the parts of tenon joints are made able to hold them (PartRefinement.h,
// a quadratic program). Then touching parts that enter each other are trimmed
// to butt: the end part minus the face part (the paper's first CSG step), or
// the face part notched where the end part passes through. Then every joint
// is formed by its type. A joint has an
// end part, whose end meets the other (the tenon part where one is set), and a
// face part. In the end part's frame, a runs along it into the face part, w
// along its width and n along its thickness.
//
// - mortise_and_tenon: the tenon stands on the end face of the end part's OBB:
//   tenonThicknessFraction of its thickness by tenonWidthFraction of its width
//   (the woodworker's rule of thirds), centred on the face, entering the face
//   part by tenonDepthFraction of that part's depth along a. The tenon part
//   gains it (union); the face part loses it grown by the clearance (difference).
// - dovetail: where the end part's face along n is flush with the face part's
//   end (a carcass corner), through dovetails: tails across the width, each
//   flaring 1:6 along a to the face part's far side, spanning the end part's
//   thickness, cut out of the face part (open along n, the way they go in). Elsewhere
//   (a shelf in a side) a sliding dovetail: one tongue across the whole width,
//   flaring 1:6 in the thickness, tenonDepthFraction deep.
// - dowel: round dowels of the stock diameter (4 to 25 mm) nearest
//   tenonThicknessFraction of the end part's thickness (at most half of it),
//   one for a narrow part, else one per 16 diameters of width (at least two),
//   entering each part by up to three diameters; holes (grown by the clearance)
//   drilled in both parts, and the dowels added to the model as wooden parts.
// - half_lap: where the two parts overlap as they cross, each loses the half
//   of the crossing on the other's side of the mid-plane (normal to both parts'
//   long axes), grown by the clearance across.
// - weld: no cut; a marker, the seam round the smaller member: the loop where
//   a plane just inside it, across its own axis (where its end meets the other
//   part) or parallel to the other part's face, cuts it; where neither cuts a
//   loop near the contact (members side by side), a bead along the member
//   through the contact point, as long as the two parts overlap along it.
// - bolt, screw, rivet: no cut; a marker, the fastener's axis through the face
//   part (normal to its face at the contact) into the end part by up to three
//   times the face part's wall, no longer than a stock fastener (screws to
//   120 mm, bolts to 200, rivets to 30; sunk into a counterbore where the face
//   part is thicker than that leaves), clipped to where it runs inside the
//   two parts, and a ring of its diameter where it enters.
// Other types (cam locks, hinges, brackets, finger joints) are counted, not cut.
//
// A part whose mesh is not closed, not manifold, self-intersecting or does not
// bound a volume (after merging coincident vertices) is not formed; the joint
// is reported with the reason. Every formed part is a closed solid, and formed
// parts do not interfere (their intersection is empty within the clearance).
#pragma once

#include "Fabrication.h"
#include "Model.h"
#include "PartRefinement.h"
#include "Status.h"

#include <array>
#include <map>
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
  // Parts that enter each other trimmed first so that they butt: pairs whose
  // intersection exceeds trimTolerance of the smaller part's volume; a part
  // is not trimmed by more than maxTrimmedFraction of its volume.
  // A joint that cannot be made as inferred is made as the next joint a
  // joiner would use (jointAlternatives in Joints.h); off, it is left unformed.
  bool alternatives = true;
  bool trimOverlaps = true;
  double trimTolerance = 1e-4;
  double maxTrimmedFraction = 0.5;
  // A part inside the other (neither trims to the other: a glass in a tray)
  // is housed: the other is pocketed to its outline from its nearer side.
  bool housings = true;
  // A piece left beyond the other part larger than this fraction of the
  // part means it passes through (the other part is notched instead);
  // smaller pieces are cut off with the trim.
  double maxOverhangFraction = 0.1;
  // A part that passes through the other where neither can be trimmed is
  // moved out of it, by at most this fraction of the model's size.
  double maxMoveFraction = 0.02;
  // The first cut of a later trim made ahead on a second thread, where no
  // earlier trim is expected to change its parts (the parts are the same
  // either way; off, every cut is made in turn on the calling thread).
  bool cutAhead = true;
  // Part refinement before the cuts (its `sizes` are taken from above).
  bool refine = true;
  PartRefinementOptions refinement;
};

// A mark in the output for a joint that is not cut: a weld seam (a closed
// loop) or a fastener (its axis, then its ring as a closed loop).
struct JointMarker
{
  int contact = -1;
  std::string type;                    // the joint's tag
  std::vector<Eigen::Vector3d> points; // a polyline
  bool closed = false;                 // the polyline is a loop
};

struct JointFormingReport
{
  int formed = 0; // joints cut
  // Contacts whose parts were trimmed to butt, and the part trimmed; the
  // volume taken (model units cubed); contacts left overlapping.
  std::vector<int> trimmedContacts;
  std::vector<int> trimmedParts;
  double trimmedVolume = 0.0;
  // Contacts whose parts passed through each other and were moved apart:
  // the part moved and how far (model units).
  std::vector<int> movedContacts;
  std::vector<int> movedParts;
  std::vector<double> movedDistances;
  std::vector<int> overlappingContacts;
  int cutsAhead = 0; // trims whose first cut, made ahead (cutAhead), was used
  // Per contact: "cut", "marked" (welds, fasteners), "fitted" (hardware such
  // as cam locks and hinges), "rests" (tagged none, and the two parts are
  // held together through other joints), "not formed" or "none" (no joint
  // type, or one this stage does not know); and a note (the reason where not
  // formed, the part trimmed to butt). A contact tagged none whose parts
  // nothing else holds together is given a joint (a screw between wooden
  // parts, a bolt where one is metal, a weld between metal ones).
  std::vector<std::string> status;
  std::vector<std::string> notes;
  // Joints not cut, with the reason ("mortise part 'seat' is not closed").
  std::vector<int> skippedContacts;
  std::vector<std::string> skippedReasons;
  int otherTypes = 0;                      // joints of types neither cut nor marked
  std::map<std::string, int> formedByType; // joints formed (cut or marked), by tag
  std::vector<int> formedParts;            // parts whose mesh changed (refined or cut)
  std::vector<int> addedParts;             // parts forming added (dowels), at the model's end
  std::vector<JointMarker> markers;
  PartRefinementReport refinement;
  double seconds = 0.0;
};

// Refines the parts, then forms every joint of `model` (inferred or tagged).
Status formJoints(Model& model,
  const JointFormingOptions& options,
  JointFormingReport& report,
  Warnings& warnings,
  const ProgressCallback& progress = ProgressCallback());

// Checks that a mesh is closed, manifold, free of self-intersections and
// bounds a volume; the reason otherwise. Coincident vertices are merged first.
bool isSolid(const Part& part, std::string& reason);

// A part made of closed pieces that enter each other (a moulded shell and
// the bosses on its underside, each a mesh of its own) as one solid: their
// union (CGAL corefinement). True and the part replaced where the pieces are
// solids and their union is one; false with the reason, the part untouched,
// otherwise (a part that is a solid already is left as it is, true).
bool unitePieces(Part& part, std::string& reason);

// The volume enclosed by a closed mesh (absolute), and the volume of the
// intersection of two closed meshes (0 where they do not overlap).
double solidVolume(const Part& part);
double intersectionVolume(const Part& a, const Part& b);
// The intersection volumes of many pairs of parts, each part converted once
// (0 for a pair with a part that is not a closed solid). Empty when the
// progress callback asks to stop. With `probeFirst`, pairs whose surface
// samples do not enter each other (by more than 1e-6 of their size) are taken
// as apart without the exact computation: for the many pairs that are
// expected apart. Parts and pairs are measured on up to `threads` threads
// (0: one per core), with the figures of one.
std::vector<double> intersectionVolumes(const std::vector<Part>& parts,
  const std::vector<std::array<int, 2>>& pairs,
  const ProgressCallback& progress = ProgressCallback(),
  bool probeFirst = false,
  int threads = 0);

} // namespace mesh2fab
