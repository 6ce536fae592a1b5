#include "Joints.h"

namespace mesh2fab
{

const std::vector<JointInfo>& jointVocabulary()
{
  static const std::vector<JointInfo> vocabulary{
    { JointKind::MortiseAndTenon, "mortise_and_tenon", true, false, false, true, true },
    { JointKind::Dowel, "dowel", true, false, false, false, true },
    { JointKind::Dovetail, "dovetail", true, false, false, true, true },
    { JointKind::FingerJoint, "finger_joint", true, false, false, false, true },
    { JointKind::HalfLap, "half_lap", true, false, false, false, true },
    { JointKind::CamLock, "cam_lock", true, false, false, false, true },
    { JointKind::Screw, "screw", true, true, true, false, false },
    { JointKind::Hinge, "hinge", true, true, true, false, false },
    { JointKind::Bracket, "bracket", true, true, true, false, false },
    { JointKind::Bolt, "bolt", true, true, true, false, false },
    { JointKind::Weld, "weld", false, false, true, false, false },
    { JointKind::Rivet, "rivet", false, true, true, false, false },
    { JointKind::None, "none", true, true, true, false, false },
  };
  return vocabulary;
}

const char* jointTag(JointKind kind)
{
  return jointVocabulary()[static_cast<std::size_t>(kind)].tag;
}

bool parseJointTag(const std::string& tag, JointKind& kind)
{
  for (const auto& joint : jointVocabulary())
  {
    if (tag == joint.tag)
    {
      kind = joint.kind;
      return true;
    }
  }
  return false;
}

std::vector<JointKind> jointAlternatives(JointKind kind)
{
  switch (kind)
  {
    case JointKind::MortiseAndTenon:
    case JointKind::Dovetail:
      return { kind, JointKind::Dowel, JointKind::Screw };
    case JointKind::Dowel:
    case JointKind::HalfLap:
      return { kind, JointKind::Screw };
    case JointKind::Weld:
      return { kind, JointKind::Bolt };
    default:
      return { kind };
  }
}

std::string jointTagList()
{
  std::string list;
  for (const auto& joint : jointVocabulary())
  {
    list += (list.empty() ? "" : ", ") + std::string(joint.tag);
  }
  return list;
}

} // namespace mesh2fab
