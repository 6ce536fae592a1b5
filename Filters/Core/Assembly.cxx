#include "Assembly.h"

#include "Fabrication.h"
#include "Geometry.h"
#include "MeshIndex.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <map>
#include <memory>
#include <numeric>
#include <sstream>

namespace mesh2fab
{

std::string axisName(const Eigen::Vector3d& d)
{
  const char* names[3] = { "X", "Y", "Z" };
  int axis = 0;
  const double largest = d.cwiseAbs().maxCoeff(&axis);
  if (largest >= 0.985 * d.norm() && d.norm() > 0.0)
  {
    return std::string(d[axis] >= 0.0 ? "+" : "-") + names[axis];
  }
  std::ostringstream s;
  s.precision(2);
  s << std::fixed << "(" << d.x() << ", " << d.y() << ", " << d.z() << ")";
  return s.str();
}

namespace
{

struct Sweep
{
  const Model& model;
  const std::vector<std::unique_ptr<MeshIndex>>& index;
  const std::vector<AlignedBox>& boxes;
  const std::vector<std::vector<Eigen::Vector3d>>& samples;
  const std::vector<double>& thickness;
  double tolerance; // model units
  int maximumSteps;
  int maximumMoves;
  mutable int moves = 0;

  bool exhausted() const { return this->moves >= this->maximumMoves; }

  // Whether `point` lies deeper than the tolerance inside part q.
  bool deepInside(int q, const Eigen::Vector3d& point) const
  {
    return boxes[q].contains(point) && index[q]->squaredDistance(point) > tolerance * tolerance &&
      index[q]->contains(point);
  }

  // Whether the parts `group` can leave the parts `rest` together along
  // unit d; the part they would enter where not.
  bool free(const std::vector<int>& group, const Eigen::Vector3d& d, const std::vector<int>& rest,
    int& blocker) const
  {
    blocker = -1;
    ++this->moves;
    // The parts near the path: their boxes meet the box swept by the group
    // until its box is past theirs along d.
    AlignedBox bp;
    double thinnest = std::numeric_limits<double>::infinity();
    for (int p : group)
    {
      bp.extend(boxes[p].min);
      bp.extend(boxes[p].max);
      thinnest = std::min(thinnest, thickness[p]);
    }
    auto extent = [&](const AlignedBox& b, double& lo, double& hi)
    {
      lo = std::numeric_limits<double>::infinity();
      hi = -lo;
      for (int corner = 0; corner < 8; ++corner)
      {
        const Eigen::Vector3d c((corner & 1) ? b.max.x() : b.min.x(), (corner & 2) ? b.max.y() : b.min.y(),
          (corner & 4) ? b.max.z() : b.min.z());
        lo = std::min(lo, c.dot(d));
        hi = std::max(hi, c.dot(d));
      }
    };
    double plo, phi;
    extent(bp, plo, phi);
    double travel = 0.0;
    std::vector<int> near;
    for (int q : rest)
    {
      double qlo, qhi;
      extent(boxes[q], qlo, qhi);
      if (qhi <= plo)
      {
        continue; // behind the group
      }
      const double needed = qhi - plo;
      AlignedBox swept = bp;
      swept.extend(bp.min + needed * d);
      swept.extend(bp.max + needed * d);
      if (!swept.inflated(tolerance).intersects(boxes[q]))
      {
        continue;
      }
      near.push_back(q);
      travel = std::max(travel, needed);
      thinnest = std::min(thinnest, thickness[q]);
    }
    if (near.empty())
    {
      return true;
    }
    // Steps under half of the thinnest part's thickness.
    const int steps =
      std::clamp(static_cast<int>(std::ceil(travel / std::max(0.45 * thinnest, 1e-12))), 1, maximumSteps);
    // Pairs of a moving part and a part near, with the points of each that
    // start inside the other (an overlap left by forming, a tenon's end
    // against its mortise's floor), which do not count.
    struct Pair
    {
      int moving, near;
      std::vector<char> movingInside, nearInside;
    };
    std::vector<Pair> pairs;
    for (int p : group)
    {
      for (int q : near)
      {
        AlignedBox swept = boxes[p];
        swept.extend(boxes[p].min + travel * d);
        swept.extend(boxes[p].max + travel * d);
        if (!swept.inflated(tolerance).intersects(boxes[q]))
        {
          continue;
        }
        Pair pair{ p, q, std::vector<char>(samples[p].size()), std::vector<char>(samples[q].size()) };
        for (std::size_t s = 0; s < samples[p].size(); ++s)
        {
          pair.movingInside[s] = deepInside(q, samples[p][s]);
        }
        for (std::size_t s = 0; s < samples[q].size(); ++s)
        {
          pair.nearInside[s] = deepInside(p, samples[q][s]);
        }
        pairs.push_back(std::move(pair));
      }
    }
    for (int step = 1; step <= steps; ++step)
    {
      const Eigen::Vector3d offset = (travel * step / steps) * d;
      for (const Pair& pair : pairs)
      {
        for (std::size_t s = 0; s < samples[pair.moving].size(); ++s)
        {
          if (!pair.movingInside[s] && deepInside(pair.near, samples[pair.moving][s] + offset))
          {
            blocker = pair.near;
            return false;
          }
        }
        // The other way round: the near part's points inside the moved one
        // (a thin part passing between the moving part's samples).
        for (std::size_t s = 0; s < samples[pair.near].size(); ++s)
        {
          if (!pair.nearInside[s] && deepInside(pair.moving, samples[pair.near][s] - offset))
          {
            blocker = pair.near;
            return false;
          }
        }
      }
    }
    return true;
  }
};

// Directions to try for the parts `group` leaving the parts marked in
// `rest`, the likeliest first, without repeats.
std::vector<Eigen::Vector3d> candidateDirections(
  const Model& model, const std::vector<int>& group, const std::vector<char>& rest)
{
  std::vector<Eigen::Vector3d> out;
  auto add = [&](Eigen::Vector3d d)
  {
    if (!(d.norm() > 1e-12))
    {
      return;
    }
    d.normalize();
    for (const Eigen::Vector3d& e : out)
    {
      if (e.dot(d) > 0.996) // within 5 degrees
      {
        return;
      }
    }
    out.push_back(d);
  };
  auto across = [&](const Contact& c, int p)
  {
    const int other = c.parts[0] == p ? c.parts[1] : (c.parts[1] == p ? c.parts[0] : -1);
    return other >= 0 && rest[other];
  };
  for (int p : group)
  {
    for (const Contact& c : model.contacts)
    {
      OrientedBox block;
      if (across(c, p) && (c.tenonPart == p || c.mortisePart == p) &&
        tenonBlock(model, c, FabricationOptions(), block))
      {
        add(c.tenonPart == p ? Eigen::Vector3d(-block.axes.col(0)) : Eigen::Vector3d(block.axes.col(0)));
      }
    }
  }
  for (int p : group)
  {
    for (const Contact& c : model.contacts)
    {
      if (across(c, p))
      {
        add(model.parts[p].box.center - c.point);
      }
    }
  }
  for (int p : group)
  {
    for (int k = 0; k < 3; ++k)
    {
      add(model.parts[p].box.axes.col(k));
      add(-model.parts[p].box.axes.col(k));
    }
  }
  for (int k = 0; k < 3; ++k)
  {
    add(Eigen::Vector3d::Unit(k));
    add(-Eigen::Vector3d::Unit(k));
  }
  return out;
}

std::vector<Eigen::Vector3d> sampleSurface(const Part& part, int count)
{
  std::vector<Eigen::Vector3d> points;
  const Eigen::Index faces = part.faces.rows();
  const Eigen::Index vertices = part.vertices.rows();
  const Eigen::Index total = faces + vertices;
  if (total == 0)
  {
    return points;
  }
  const double stride = std::max(1.0, static_cast<double>(total) / std::max(count, 1));
  for (double k = 0.0; k < static_cast<double>(total); k += stride)
  {
    const Eigen::Index i = static_cast<Eigen::Index>(k);
    if (i < vertices)
    {
      points.push_back(part.vertices.row(i).transpose());
    }
    else
    {
      const Eigen::Index f = i - vertices;
      points.push_back((part.vertices.row(part.faces(f, 0)) + part.vertices.row(part.faces(f, 1)) +
                         part.vertices.row(part.faces(f, 2)))
                         .transpose() /
        3.0);
    }
  }
  // Face centres of large faces are where a box's sides are: keep them all
  // for coarse meshes.
  if (faces <= count)
  {
    for (Eigen::Index f = 0; f < faces; ++f)
    {
      points.push_back((part.vertices.row(part.faces(f, 0)) + part.vertices.row(part.faces(f, 1)) +
                         part.vertices.row(part.faces(f, 2)))
                         .transpose() /
        3.0);
    }
  }
  return points;
}

std::string quoted(const Model& model, int p)
{
  return "'" + model.parts[static_cast<std::size_t>(p)].name + "'";
}

} // namespace

namespace
{

struct Removal
{
  std::vector<int> parts; // one part, or a subassembly
  Eigen::Vector3d direction = Eigen::Vector3d::Zero(); // its way out
};

// Takes apart the parts marked in `present` (cleared as they go); the
// removals in order; false with the parts left when some cannot be.
bool takeApart(const Model& model, const Sweep& sweep, const std::vector<int>& order, int maximumGroup,
  std::vector<char>& present, std::vector<Removal>& removed, std::vector<int>& heldGroup, int& heldBy,
  const ProgressRange& range, bool& aborted)
{
  const int n = model.numberOfParts();
  int left = static_cast<int>(std::count(present.begin(), present.end(), 1));
  const int all = left;
  heldGroup.clear();
  heldBy = -1;
  aborted = false;
  while (left > 1)
  {
    if (!range.report(static_cast<double>(all - left) / all))
    {
      aborted = true;
      return false;
    }
    // The group taken off along d.
    auto take = [&](const std::vector<int>& group, const Eigen::Vector3d& d)
    {
      removed.push_back(Removal{ group, d });
      for (int q : group)
      {
        present[q] = 0;
      }
      left -= static_cast<int>(group.size());
      return true;
    };
    // A group leaves when some direction is free; the first part that
    // blocks it otherwise.
    auto tryGroup = [&](const std::vector<int>& group, int& blocker)
    {
      std::vector<char> rest = present;
      for (int q : group)
      {
        rest[q] = 0;
      }
      std::vector<int> others;
      for (int q = 0; q < n; ++q)
      {
        if (rest[q])
        {
          others.push_back(q);
        }
      }
      blocker = -1;
      if (others.empty())
      {
        return false; // nothing to leave: the last group is the base
      }
      for (const Eigen::Vector3d& d : candidateDirections(model, group, rest))
      {
        if (sweep.exhausted())
        {
          return false;
        }
        int by = -1;
        if (sweep.free(group, d, others, by))
        {
          return take(group, d);
        }
        if (blocker < 0)
        {
          blocker = by;
        }
      }
      return false;
    };
    // A seed grown, for one direction at a time, by what blocks it along
    // that direction, until it is free or past the bound: the smallest
    // subassembly with the seed that can leave that way (a chair's front
    // frame: its apron, both legs and the stretcher slide forward off the
    // side aprons' tenons together).
    auto grow = [&](const std::vector<int>& seed)
    {
      std::vector<char> rest = present;
      for (int q : seed)
      {
        rest[q] = 0;
      }
      std::vector<Eigen::Vector3d> directions = candidateDirections(model, seed, rest);
      directions.resize(std::min<std::size_t>(directions.size(), 9));
      for (const Eigen::Vector3d& d : directions)
      {
        std::vector<int> group = seed;
        while (static_cast<int>(group.size()) <= maximumGroup && !sweep.exhausted())
        {
          std::vector<int> others;
          for (int q = 0; q < n; ++q)
          {
            if (present[q] && std::find(group.begin(), group.end(), q) == group.end())
            {
              others.push_back(q);
            }
          }
          if (others.empty())
          {
            break;
          }
          int blocker = -1;
          if (sweep.free(group, d, others, blocker))
          {
            return take(group, d);
          }
          if (blocker < 0)
          {
            break;
          }
          group.push_back(blocker);
        }
      }
      return false;
    };
    // One part at a time, the smallest first; then the members split from
    // one part of the design (named "04.1", "04.2": a frame) together; then
    // a part, or such a frame, with what holds it.
    bool found = false;
    heldGroup.clear();
    heldBy = -1;
    for (int p : order)
    {
      int blocker = -1;
      if (present[p] && tryGroup({ p }, blocker))
      {
        found = true;
        break;
      }
      if (present[p] && heldGroup.empty())
      {
        heldGroup = { p };
        heldBy = blocker;
      }
    }
    std::map<std::string, std::vector<int>> families;
    for (int p : order)
    {
      const std::string& name = model.parts[p].name;
      const std::size_t dot = name.rfind('.');
      if (present[p] && dot != std::string::npos && dot + 1 < name.size() &&
        std::all_of(name.begin() + static_cast<long>(dot) + 1, name.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
      {
        families[name.substr(0, dot)].push_back(p);
      }
    }
    for (auto it = families.begin(); !found && it != families.end(); ++it)
    {
      int blocker = -1;
      found = it->second.size() > 1 && static_cast<int>(it->second.size()) < left &&
        tryGroup(it->second, blocker);
      if (!found && it->second.size() > 1 && blocker >= 0 && (heldGroup.size() < 2 || heldBy < 0))
      {
        // What holds a frame says more than what holds its smallest part.
        heldGroup = it->second;
        heldBy = blocker;
      }
    }
    for (int p : order)
    {
      if (found)
      {
        break;
      }
      found = present[p] && grow({ p });
    }
    for (auto it = families.begin(); !found && it != families.end(); ++it)
    {
      found = it->second.size() > 1 && static_cast<int>(it->second.size()) < left && grow(it->second);
    }
    if (!found)
    {
      return false;
    }
  }
  return true;
}

} // namespace

Status planAssembly(const Model& model, const AssemblyOptions& options, AssemblyPlan& plan, Warnings& warnings,
  const ProgressCallback& progress)
{
  plan = AssemblyPlan();
  const ProgressRange range(progress);
  const int n = model.numberOfParts();
  if (n == 0)
  {
    return Status::error("the model has no parts");
  }
  if (!model.analysed)
  {
    return Status::error("the model is not analysed (run part analysis first)");
  }
  if (!(options.millimetresPerUnit > 0.0) || !(options.penetrationTolerance >= 0.0) ||
    options.samplesPerPart < 1 || options.maximumSteps < 1 || options.maximumSubassembly < 1 ||
    options.maximumMoves < 1)
  {
    return Status::error("the assembly options are out of range");
  }
  std::vector<std::unique_ptr<MeshIndex>> index;
  std::vector<AlignedBox> boxes;
  std::vector<std::vector<Eigen::Vector3d>> samples;
  std::vector<double> thickness;
  for (const Part& part : model.parts)
  {
    index.push_back(std::make_unique<MeshIndex>(part.vertices, part.faces));
    boxes.push_back(boundingBox(part.vertices));
    samples.push_back(sampleSurface(part, options.samplesPerPart));
    thickness.push_back(std::max(part.box.extent[2], 1e-9));
  }
  const Sweep sweep{ model, index, boxes, samples, thickness,
    options.penetrationTolerance / options.millimetresPerUnit, options.maximumSteps, options.maximumMoves };
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
    [&](int a, int b) { return model.parts[a].box.volume() < model.parts[b].box.volume(); });

  // Take the piece apart; then each subassembly taken off, on its own.
  std::vector<char> present(n, 1);
  std::vector<Removal> removed;
  std::vector<int> heldGroup;
  int heldBy = -1;
  bool aborted = false;
  const bool whole = takeApart(model, sweep, order, options.maximumSubassembly, present, removed, heldGroup,
    heldBy, range.sub(0.0, 0.9), aborted);
  if (aborted)
  {
    return Status::aborted();
  }
  if (!whole)
  {
    for (int q = 0; q < n; ++q)
    {
      if (present[q])
      {
        plan.blocked.push_back(q);
      }
    }
    std::string names;
    for (int q : plan.blocked)
    {
      names += (names.empty() ? "" : ", ") + quoted(model, q);
    }
    plan.bounded = sweep.exhausted();
    plan.reason = plan.bounded
      ? "after " + std::to_string(sweep.moves) + " moves tried, no order was found for " + names
      : "no part of " + names + ", nor a subassembly of up to " + std::to_string(options.maximumSubassembly) +
        " of them, can be moved out along a straight line";
    if (!heldGroup.empty() && heldBy >= 0)
    {
      // The joint that holds: between the group and its blocker, a tenon first.
      const Contact* holding = nullptr;
      for (const Contact& c : model.contacts)
      {
        for (int p : heldGroup)
        {
          if (((c.parts[0] == p && c.parts[1] == heldBy) || (c.parts[1] == p && c.parts[0] == heldBy)) &&
            (!holding || (holding->tenonPart < 0 && c.tenonPart >= 0)))
          {
            holding = &c;
          }
        }
      }
      std::string names;
      for (int p : heldGroup)
      {
        names += (names.empty() ? "" : ", ") + quoted(model, p);
      }
      plan.reason += "; " + names + (heldGroup.size() > 1 ? " are" : " is") + " held by " + quoted(model, heldBy);
      if (holding && !holding->jointType.empty())
      {
        plan.reason += " (" + holding->jointType +
          (holding->tenonPart >= 0 ? ", the tenon of " + quoted(model, holding->tenonPart) : std::string()) + ")";
      }
    }
    warnings.push_back("No assembly order: " + plan.reason +
      "; put them together as one glued or welded block, or change a joint");
  }

  std::vector<char> placed(n, 0);
  auto contactsWithPlaced = [&](const std::vector<int>& parts)
  {
    std::vector<int> list;
    for (std::size_t c = 0; c < model.contacts.size(); ++c)
    {
      const Contact& k = model.contacts[c];
      for (int p : parts)
      {
        const int other = k.parts[0] == p ? k.parts[1] : (k.parts[1] == p ? k.parts[0] : -1);
        if (other >= 0 && placed[other] &&
          std::find(parts.begin(), parts.end(), other) == parts.end())
        {
          list.push_back(static_cast<int>(c));
        }
      }
    }
    return list;
  };
  auto describe = [&](AssemblyStep& step, const std::string& prefix)
  {
    std::map<std::string, int> types;
    std::vector<int> onto;
    for (int c : step.contacts)
    {
      const Contact& k = model.contacts[c];
      ++types[k.jointType.empty() ? std::string("none") : k.jointType];
      const int other =
        std::find(step.parts.begin(), step.parts.end(), k.parts[0]) != step.parts.end() ? k.parts[1] : k.parts[0];
      if (std::find(onto.begin(), onto.end(), other) == onto.end())
      {
        onto.push_back(other);
      }
    }
    if (onto.empty() && step.direction.norm() > 0.0)
    {
      // A part with no contacts (a dowel joint forming added): into the
      // parts in place whose boxes meet its own.
      for (int q = 0; q < n; ++q)
      {
        if (placed[q] && std::find(step.parts.begin(), step.parts.end(), q) == step.parts.end())
        {
          for (int p : step.parts)
          {
            if (boxes[p].inflated(sweep.tolerance).intersects(boxes[q]) &&
              std::find(onto.begin(), onto.end(), q) == onto.end())
            {
              onto.push_back(q);
            }
          }
        }
      }
      if (!onto.empty())
      {
        types[step.parts.size() == 1 && model.parts[step.part].name.rfind("dowel", 0) == 0 ? "dowel hole"
                                                                                            : "resting"] = 1;
      }
    }
    std::ostringstream s;
    s << prefix;
    std::string what = quoted(model, step.part);
    if (step.parts.size() > 1)
    {
      what = "the subassembly of ";
      for (std::size_t k = 0; k < step.parts.size(); ++k)
      {
        what += (k ? ", " : "") + quoted(model, step.parts[k]);
      }
    }
    if (step.direction.norm() == 0.0)
    {
      s << "Lay " << what << " down: the base.";
    }
    else
    {
      s << "Move " << what << " along " << axisName(step.direction);
      if (!onto.empty())
      {
        s << " onto ";
        for (std::size_t k = 0; k < onto.size(); ++k)
        {
          s << (k ? ", " : "") << quoted(model, onto[k]);
        }
        s << " (";
        bool first = true;
        for (const auto& [type, count] : types)
        {
          s << (first ? "" : ", ") << type << (count > 1 ? " x" + std::to_string(count) : "");
          first = false;
        }
        s << ")";
      }
      s << ".";
    }
    step.text = s.str();
  };
  auto addStep = [&](const std::vector<int>& parts, const Eigen::Vector3d& direction, const std::string& prefix)
  {
    AssemblyStep step;
    step.part = parts.front();
    step.parts = parts;
    step.direction = direction;
    step.contacts = contactsWithPlaced(parts);
    for (int p : parts)
    {
      placed[p] = 1;
    }
    describe(step, prefix);
    plan.steps.push_back(step);
  };
  // The base: the last part left (or the block left, as it stands).
  std::vector<int> base;
  for (int q = 0; q < n; ++q)
  {
    if (present[q])
    {
      base.push_back(q);
    }
  }
  if (base.size() == 1)
  {
    addStep(base, Eigen::Vector3d::Zero(), "");
  }
  else if (!base.empty())
  {
    // The block that cannot be taken apart: one step, named as such.
    addStep(base, Eigen::Vector3d::Zero(), "");
    std::string names;
    for (int q : base)
    {
      names += (names.empty() ? "" : ", ") + quoted(model, q);
    }
    plan.steps.back().text = "Put together at once (no straight way in: glue, weld or clamp them, or change a "
                             "joint): " + names + ".";
  }
  int subassemblies = 0;
  for (auto it = removed.rbegin(); it != removed.rend(); ++it)
  {
    if (it->parts.size() == 1)
    {
      addStep(it->parts, -it->direction, "");
      continue;
    }
    // A subassembly: put together first, on its own, then moved in whole.
    ++subassemblies;
    const std::string name = "Subassembly " + std::to_string(subassemblies) + ": ";
    std::vector<char> inGroup(n, 0);
    for (int p : it->parts)
    {
      inGroup[p] = 1;
    }
    std::vector<Removal> inner;
    std::vector<int> innerOrder;
    for (int p : order)
    {
      if (inGroup[p])
      {
        innerOrder.push_back(p);
      }
    }
    std::vector<int> innerHeld;
    int innerBy = -1;
    const bool apart = takeApart(model, sweep, innerOrder, options.maximumSubassembly, inGroup, inner, innerHeld,
      innerBy, ProgressRange(ProgressCallback()), aborted);
    // Its own base and steps, placed apart from the piece (so not "onto" it).
    std::vector<char> before = placed;
    std::fill(placed.begin(), placed.end(), 0);
    std::vector<int> innerBase;
    for (int q = 0; q < n; ++q)
    {
      if (inGroup[q])
      {
        innerBase.push_back(q);
      }
    }
    for (int q : innerBase)
    {
      addStep({ q }, Eigen::Vector3d::Zero(), name);
      if (!apart && q != innerBase.front())
      {
        plan.steps.back().text += " (glued or welded to it: no straight way in)";
      }
    }
    for (auto jt = inner.rbegin(); jt != inner.rend(); ++jt)
    {
      addStep(jt->parts, -jt->direction, name);
    }
    for (int q = 0; q < n; ++q)
    {
      placed[q] = static_cast<char>(before[q] || placed[q]);
    }
    // Its steps moved nothing on the piece: the subassembly's move makes its joints with it.
    for (int p : it->parts)
    {
      placed[p] = 0;
    }
    std::vector<int> parts = it->parts;
    std::sort(parts.begin(), parts.end());
    addStep(parts, -it->direction, "");
    plan.steps.back().text.replace(0, 0, "Subassembly " + std::to_string(subassemblies) + " in place: ");
  }
  plan.complete = plan.blocked.empty();
  plan.moves = sweep.moves;
  range.report(1.0);
  return Status::success();
}

std::vector<Eigen::Vector3d> explodedOffsets(const Model& model, const AssemblyPlan& plan, double fraction)
{
  const int n = model.numberOfParts();
  std::vector<Eigen::Vector3d> offsets(n, Eigen::Vector3d::Zero());
  std::vector<int> rank(n, -1);
  const double size = model.scale > 0.0 ? model.scale : 1.0;
  for (std::size_t s = 0; s < plan.steps.size(); ++s)
  {
    const AssemblyStep& step = plan.steps[s];
    // It follows the part, among those it is put onto, that stays nearest
    // its place (the latest of them on a tie): a seat put onto the legs and
    // the aprons rises over the frame, not over whichever leg went in last.
    int parent = -1;
    for (int c : step.contacts)
    {
      const Contact& k = model.contacts[c];
      for (int other : { k.parts[0], k.parts[1] })
      {
        if (std::find(step.parts.begin(), step.parts.end(), other) != step.parts.end() || rank[other] < 0)
        {
          continue;
        }
        const double mine = offsets[other].norm();
        const double best = parent >= 0 ? offsets[parent].norm() : 0.0;
        if (parent < 0 || mine < best - 1e-9 * size || (mine <= best + 1e-9 * size && rank[other] > rank[parent]))
        {
          parent = other;
        }
      }
    }
    for (int p : step.parts)
    {
      offsets[p] = (parent >= 0 ? offsets[parent] : Eigen::Vector3d::Zero()) - fraction * size * step.direction;
      rank[p] = static_cast<int>(s);
    }
  }
  return offsets;
}

} // namespace mesh2fab
