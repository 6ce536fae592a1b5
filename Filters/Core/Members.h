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

// Whether a flat part's plan (its faces seen along `box`'s thinnest axis, the
// larger of the two sides) covers at least 90% of its convex hull and every
// corner lies on that hull: a board, a lone triangle, never a frame of
// members (which leaves holes or notches between them, whose corners lie
// inside the hull). Cheap, so that many small parts need no raster.
bool convexPlan(const Part& part, const OrientedBox& box);

// The members of a frame that is not flat, drawn as one connected mesh (a
// table's legs and aprons, a chair's legs, rails and seat board, a bench's
// trestles and stretchers), found from the chords of its solid. The part is
// voxelised (cells of a quarter of its thickness, 160 to 480 along its
// length; the outside flooded, the rest solid) and each cell is told by the chords through it in 49 directions: a
// bar cell has one chord far longer than every chord across it, a plate cell
// two long crossing chords and a long diagonal between them, a blob none;
// where two bars meet, the cell goes to the longer. Cells of one kind and
// direction that touch are a piece; touching pieces along one line (or in
// one plane) are one member. Bars at least three times as long as wide and
// plates at least three times as wide as thick are members; the rest of the
// solid goes to the nearest member, and every face to its cell's member.
//
// Returns the members' face lists, or an empty list when the part is flat
// (skeletonFrameMembers' domain), convex (convexSolid, to a millionth of its
// box's diagonal: a block, a prism, a turned leg), has fewer than two or more than 24
// members, or when less than 60% of its solid lies in members or more than
// 15% in blobs (a cushion, a moulded shell, a carving), or when its members
// do not meet at an angle (bars side by side along one way are the layers of
// one curved piece).
std::vector<std::vector<int>> solidFrameMembers(const Part& part);

// Whether every vertex of the part lies at most `tolerance` above the plane
// of every face, the faces turned outward from the centre of the surface (a
// convex solid). The answer of testing every vertex against every plane,
// found by testing each plane against the boxes of a tree over the
// vertices, so that a convex part costs about its faces times the log of
// its vertices. False for a part without area or with a vertex not finite.
bool convexSolid(const Part& part, double tolerance);

// The members of a frame, flat or not: skeletonFrameMembers, else
// solidFrameMembers; empty when the part is no frame.
std::vector<std::vector<int>> frameMembers(const Part& part);
} // namespace mesh2fab

#endif
