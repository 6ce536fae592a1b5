#ifndef mesh2fab_Members_h
#define mesh2fab_Members_h

#include "Model.h"

#include <vector>

namespace mesh2fab
{
// The members of a flat frame drawn as one connected mesh (a chair's side
// frame of a raked back leg, a front leg and a rail; an A-frame trestle; a
// table's U-frame of two legs and a top rail), found from the skeleton of its
// plan. The part's surface is projected on its plane and rasterised at a
// quarter of the frame's thickness or finer; the plan is thinned to its
// skeleton (Zhang and Suen 1984), and the skeleton's branches become members:
// branches that continue each other straight through a junction are one
// member (two junctions closer than they are wide are one junction, as where
// the diagonals of an X brace cross), a branch is cut where it bends by more
// than 30 degrees (the corners of a bent tube or of a loop), and spurs
// shorter than the member they leave are dropped. Where members meet, the one
// that runs through (or the longest one, at a corner) keeps the junction, and
// the others end at its surface.
// Every face goes to the member nearest it inside the plan.
//
// Returns the members' face lists (indices into part.faces), or an empty list
// when the part is not a frame of elongated members: not flat, its plan fills
// most of its box (a board), fewer than two of its members are at least
// three times as long as they are wide, or more than sixteen are (a lattice or a
// grille, made as one piece), or the part is less deep than a tenth of its
// members' width (a frame-shaped sheet).
std::vector<std::vector<int>> skeletonFrameMembers(const Part& part);
} // namespace mesh2fab

#endif
