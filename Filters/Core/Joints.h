// The joint vocabulary: every JointType tag that Mesh2Fab writes or reads.
//
// Tags are lower-case words joined by underscores. A database may use only
// these; the furniture generator chooses among them the way a furniture maker
// would (DESIGN.md, "Joints used in practice").
//
// clang-format off
// | tag               | materials   | what it is                                                |
// |-------------------|-------------|-----------------------------------------------------------|
// | mortise_and_tenon | wood-wood   | a tongue on one part's end glued into a hole in the other |
// | dowel             | wood-wood   | round pins glued into holes in both parts                 |
// | dovetail          | wood-wood   | interlocking flared tails and pins (carcass corners)      |
// | finger_joint      | wood-wood   | interlocking square fingers (box corners)                 |
// | half_lap          | wood-wood   | each part cut to half depth where they cross              |
// | cam_lock          | wood-wood   | knock-down cam and bolt fitting (flat-pack carcasses)     |
// | screw             | any         | wood screws, through or pocket (tops, backs, seats)       |
// | hinge             | any         | a door on its carcass                                     |
// | bracket           | any         | a metal angle or plate screwed or bolted to both parts    |
// | bolt              | any         | a through bolt with nut or insert (bed rails, knock-down) |
// | weld              | metal-metal | fused metal (tube frames)                                 |
// | rivet             | wood-metal, metal-metal | rivets through overlapping sheet or flat bar  |
// | none              | any         | the parts touch but are not fastened (a door on a frame)  |
// clang-format on
#pragma once

#include <string>
#include <vector>

namespace mesh2fab
{

enum class JointKind : int
{
  MortiseAndTenon = 0,
  Dowel,
  Dovetail,
  FingerJoint,
  HalfLap,
  CamLock,
  Screw,
  Hinge,
  Bracket,
  Bolt,
  Weld,
  Rivet,
  None,
};

struct JointInfo
{
  JointKind kind;
  const char* tag;
  // Which material pairs it joins.
  bool woodWood;
  bool woodMetal;
  bool metalMetal;
  // Whether one part (the tenon) enters the other (the mortise).
  bool hasTenon;
  // Whether forming it cuts the parts (wood joinery) rather than adding a marker.
  bool cutsParts;
};

// Every joint of the vocabulary, in JointKind order.
const std::vector<JointInfo>& jointVocabulary();

// The tag of a joint kind.
const char* jointTag(JointKind kind);

// Parses a tag; returns false for a word outside the vocabulary.
bool parseJointTag(const std::string& tag, JointKind& kind);

// The tags, comma separated, for error messages.
std::string jointTagList();

// The joints to try, in order, when forming `kind`: `kind` itself, then what a
// joiner uses where it cannot be made (a tenon with nowhere to go becomes
// dowels, dowels that do not fit a screw, a weld without a seam a bolt).
std::vector<JointKind> jointAlternatives(JointKind kind);

} // namespace mesh2fab
