// The assembly of a formed model: an order in which its parts can be put
// together, each moved into place along a straight line without passing
// through the parts already there.
//
// Found by taking the model apart (assembly by disassembly): repeatedly, a
// part that can leave the rest along some direction without entering any
// other part is taken off, the smallest parts first. The directions tried
// for a part are, in order, those its joints allow (a tenon leaves its
// mortise along the tenon, -axis; the mortise part leaves the tenon along
// +axis), away from each of its contacts, its own box axes, and the six axes
// of the model. A move is checked for collisions by sampling: points of the
// moving part, and of the parts near its path, are swept along it in steps
// under half the thinner part's thickness, and a point deeper than the
// clearance inside another part is a collision. Dowels and other parts that
// joint forming added are parts like the others: a dowel in both parts holds
// them until one slides off it along its axis.
//
// Where no part can leave alone, the members split from one part of the
// design leave together, or a part and what holds it: for one direction at
// a time, the part grown by each part that blocks the group along it, up to
// a bound: a subassembly, such as a chair's front frame (its legs, apron and
// stretcher slide forward off the side aprons' tenons together).
// Its own order is found the same way, on its own.
//
// The assembly order is the reverse: the last part left is the base, and
// each step puts one part (or a subassembly, put together before) in place
// along the reverse of its way out, making its joints with the parts already
// there. Where nothing can leave, the parts left form a block that cannot be
// put together by straight moves; the plan names them and what holds the
// most promising one.
#pragma once

#include "Model.h"
#include "Status.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace mesh2fab
{

struct AssemblyStep
{
  int part = -1;          // the part put in place (the first of a subassembly)
  std::vector<int> parts; // every part that moves: the part, or a subassembly put together before
  // The way the part moves into place (unit, model axes); zero for the base.
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  // The contacts (indices into Model::contacts) with parts already in place.
  std::vector<int> contacts;
  std::string text; // "Slide 'apron' along -X onto 'leg_0', 'leg_1' (mortise_and_tenon x2)"
};

struct AssemblyPlan
{
  bool complete = false;
  int moves = 0;          // the moves tried
  bool bounded = false;   // the search stopped at maximumMoves
  std::vector<AssemblyStep> steps; // steps[0] places the base part
  // Where incomplete: the parts that could not be taken apart, and why.
  std::vector<int> blocked;
  std::string reason;
};

struct AssemblyOptions
{
  double millimetresPerUnit = 1000.0;
  // A point deeper than this inside another part (mm) is a collision: the
  // joints' fit clearance and the rounding of the meshes are below it.
  double penetrationTolerance = 1.0;
  // Sample points per part for the sweep.
  int samplesPerPart = 120;
  // The most sweep steps along one direction.
  int maximumSteps = 32;
  // The most moves tried in all (each a sweep): the search stops there and
  // names what it could not take apart, rather than run for minutes on a
  // large piece that has no order.
  int maximumMoves = 2500;
  // The most parts of a subassembly: where no part can leave alone, a part
  // and the parts that hold it leave together (a frame put together first),
  // up to this many.
  int maximumSubassembly = 10;
};

// Plans the assembly of an analysed (best: formed) model.
Status planAssembly(const Model& model,
  const AssemblyOptions& options,
  AssemblyPlan& plan,
  Warnings& warnings,
  const ProgressCallback& progress = ProgressCallback());

// Each part's offset in an exploded view (model units): along the reverse of
// the way it moves into place, by `fraction` of the model's size, and the
// offset of the part it was put onto added (of those, the one exploded
// least), so that a part follows what it sits on.
std::vector<Eigen::Vector3d> explodedOffsets(const Model& model, const AssemblyPlan& plan, double fraction = 0.25);

// "+X", "-Z", or the direction's components where it is not along an axis.
std::string axisName(const Eigen::Vector3d& direction);

} // namespace mesh2fab
