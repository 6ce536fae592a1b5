#include "Assembly.h"

#include "Fabrication.h"
#include "Geometry.h"
#include "MeshIndex.h"

#include <Eigen/Geometry>

#include <algorithm>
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

  // Whether `point` lies deeper than the tolerance inside part q.
  bool deepInside(int q, const Eigen::Vector3d& point) const
  {
    return boxes[q].contains(point) && index[q]->squaredDistance(point) > tolerance * tolerance &&
      index[q]->contains(point);
  }

  // Whether part p can leave the parts `rest` along unit d; the part it
  // would enter where not.
  bool free(int p, const Eigen::Vector3d& d, const std::vector<int>& rest, int& blocker) const
  {
    blocker = -1;
    // The parts near the path: their boxes meet the box swept by p until p's
    // box is past theirs along d.
    const AlignedBox& bp = boxes[p];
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
        continue; // behind the part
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
    }
    if (near.empty())
    {
      return true;
    }
    // Steps under half of the thinner part's thickness.
    double thinnest = thickness[p];
    for (int q : near)
    {
      thinnest = std::min(thinnest, thickness[q]);
    }
    const int steps =
      std::clamp(static_cast<int>(std::ceil(travel / std::max(0.45 * thinnest, 1e-12))), 1, maximumSteps);
    // Points already inside another part at the start (an overlap left by
    // forming, a tenon's end against its mortise's floor) do not count.
    std::vector<std::vector<char>> startInside(near.size());
    std::vector<std::vector<char>> startInsideP(near.size());
    for (std::size_t k = 0; k < near.size(); ++k)
    {
      const int q = near[k];
      startInside[k].resize(samples[p].size());
      for (std::size_t s = 0; s < samples[p].size(); ++s)
      {
        startInside[k][s] = deepInside(q, samples[p][s]);
      }
      startInsideP[k].resize(samples[q].size());
      for (std::size_t s = 0; s < samples[q].size(); ++s)
      {
        startInsideP[k][s] = deepInside(p, samples[q][s]);
      }
    }
    for (int step = 1; step <= steps; ++step)
    {
      const Eigen::Vector3d offset = (travel * step / steps) * d;
      for (std::size_t k = 0; k < near.size(); ++k)
      {
        const int q = near[k];
        for (std::size_t s = 0; s < samples[p].size(); ++s)
        {
          if (!startInside[k][s] && deepInside(q, samples[p][s] + offset))
          {
            blocker = q;
            return false;
          }
        }
        // The other way round: q's points inside the moved p (a thin part
        // passing between p's samples).
        for (std::size_t s = 0; s < samples[q].size(); ++s)
        {
          if (!startInsideP[k][s] && deepInside(p, samples[q][s] - offset))
          {
            blocker = q;
            return false;
          }
        }
      }
    }
    return true;
  }
};

// Directions to try for part p, the likeliest first, without repeats.
std::vector<Eigen::Vector3d> candidateDirections(const Model& model, int p, const std::vector<char>& present)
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
  const Part& part = model.parts[p];
  for (const Contact& c : model.contacts)
  {
    const int other = c.parts[0] == p ? c.parts[1] : (c.parts[1] == p ? c.parts[0] : -1);
    if (other < 0 || !present[other])
    {
      continue;
    }
    OrientedBox block;
    if ((c.tenonPart == p || c.mortisePart == p) && tenonBlock(model, c, FabricationOptions(), block))
    {
      add(c.tenonPart == p ? Eigen::Vector3d(-block.axes.col(0)) : Eigen::Vector3d(block.axes.col(0)));
    }
  }
  for (const Contact& c : model.contacts)
  {
    const int other = c.parts[0] == p ? c.parts[1] : (c.parts[1] == p ? c.parts[0] : -1);
    if (other >= 0 && present[other])
    {
      add(part.box.center - c.point);
    }
  }
  for (int k = 0; k < 3; ++k)
  {
    add(part.box.axes.col(k));
    add(-part.box.axes.col(k));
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
    options.samplesPerPart < 1 || options.maximumSteps < 1)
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
    options.penetrationTolerance / options.millimetresPerUnit, options.maximumSteps };

  // Take it apart, the smallest parts first.
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
    [&](int a, int b) { return model.parts[a].box.volume() < model.parts[b].box.volume(); });
  std::vector<char> present(n, 1);
  std::vector<std::pair<int, Eigen::Vector3d>> removed; // part, its way out
  int left = n;
  while (left > 1)
  {
    if (!range.report(0.95 * static_cast<double>(n - left) / n))
    {
      return Status::aborted();
    }
    std::vector<int> rest;
    for (int q = 0; q < n; ++q)
    {
      if (present[q])
      {
        rest.push_back(q);
      }
    }
    bool found = false;
    int bestPart = -1, bestBlocker = -1;
    for (int p : order)
    {
      if (!present[p])
      {
        continue;
      }
      std::vector<int> others;
      for (int q : rest)
      {
        if (q != p)
        {
          others.push_back(q);
        }
      }
      for (const Eigen::Vector3d& d : candidateDirections(model, p, present))
      {
        int blocker = -1;
        if (sweep.free(p, d, others, blocker))
        {
          removed.emplace_back(p, d);
          present[p] = 0;
          --left;
          found = true;
          break;
        }
        if (bestPart < 0)
        {
          bestPart = p;
          bestBlocker = blocker;
        }
      }
      if (found)
      {
        break;
      }
    }
    if (!found)
    {
      for (int q : rest)
      {
        plan.blocked.push_back(q);
      }
      std::string names;
      for (int q : rest)
      {
        names += (names.empty() ? "" : ", ") + quoted(model, q);
      }
      plan.reason = "no part of " + names + " can be moved out along a straight line";
      if (bestPart >= 0 && bestBlocker >= 0)
      {
        std::string joint;
        for (const Contact& c : model.contacts)
        {
          if ((c.parts[0] == bestPart && c.parts[1] == bestBlocker) ||
            (c.parts[1] == bestPart && c.parts[0] == bestBlocker))
          {
            joint = c.jointType;
          }
        }
        plan.reason += "; " + quoted(model, bestPart) + " is held by " + quoted(model, bestBlocker) +
          (joint.empty() ? std::string() : " (" + joint + ")");
      }
      warnings.push_back("No assembly order: " + plan.reason +
        "; put them together as one glued or welded block, or change a joint");
      break;
    }
  }
  // The base: the part left, or the first of a block left.
  int base = -1;
  for (int q = 0; q < n && base < 0; ++q)
  {
    if (present[q])
    {
      base = q;
    }
  }
  std::vector<char> placed(n, 0);
  auto contactsWithPlaced = [&](int p)
  {
    std::vector<int> list;
    for (std::size_t c = 0; c < model.contacts.size(); ++c)
    {
      const Contact& k = model.contacts[c];
      const int other = k.parts[0] == p ? k.parts[1] : (k.parts[1] == p ? k.parts[0] : -1);
      if (other >= 0 && placed[other])
      {
        list.push_back(static_cast<int>(c));
      }
    }
    return list;
  };
  auto describe = [&](AssemblyStep& step)
  {
    std::map<std::string, int> types;
    std::vector<int> onto;
    for (int c : step.contacts)
    {
      const Contact& k = model.contacts[c];
      ++types[k.jointType.empty() ? std::string("none") : k.jointType];
      const int other = k.parts[0] == step.part ? k.parts[1] : k.parts[0];
      if (std::find(onto.begin(), onto.end(), other) == onto.end())
      {
        onto.push_back(other);
      }
    }
    std::ostringstream s;
    if (step.direction.norm() == 0.0)
    {
      s << "Lay " << quoted(model, step.part) << " down: the base.";
    }
    else
    {
      s << "Move " << quoted(model, step.part) << " along " << axisName(step.direction);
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
  if (base >= 0)
  {
    AssemblyStep first;
    first.part = base;
    placed[base] = 1;
    describe(first);
    plan.steps.push_back(first);
  }
  // The block left, if any, goes together as it stands, after the base.
  for (int q = 0; q < n; ++q)
  {
    if (present[q] && q != base)
    {
      AssemblyStep step;
      step.part = q;
      step.contacts = contactsWithPlaced(q);
      placed[q] = 1;
      describe(step);
      step.text += " (with the block: no straight way in)";
      plan.steps.push_back(step);
    }
  }
  for (auto it = removed.rbegin(); it != removed.rend(); ++it)
  {
    AssemblyStep step;
    step.part = it->first;
    step.direction = -it->second;
    step.contacts = contactsWithPlaced(it->first);
    placed[it->first] = 1;
    describe(step);
    plan.steps.push_back(step);
  }
  plan.complete = plan.blocked.empty();
  range.report(1.0);
  return Status::success();
}

std::vector<Eigen::Vector3d> explodedOffsets(const Model& model, const AssemblyPlan& plan, double fraction)
{
  const int n = model.numberOfParts();
  std::vector<Eigen::Vector3d> offsets(n, Eigen::Vector3d::Zero());
  std::vector<int> rank(n, -1);
  for (std::size_t s = 0; s < plan.steps.size(); ++s)
  {
    rank[plan.steps[s].part] = static_cast<int>(s);
  }
  const double size = model.scale > 0.0 ? model.scale : 1.0;
  for (const AssemblyStep& step : plan.steps)
  {
    // It follows the part placed last among those it is put onto.
    int parent = -1;
    for (int c : step.contacts)
    {
      const Contact& k = model.contacts[c];
      const int other = k.parts[0] == step.part ? k.parts[1] : k.parts[0];
      if (rank[other] < rank[step.part] && (parent < 0 || rank[other] > rank[parent]))
      {
        parent = other;
      }
    }
    offsets[step.part] = (parent >= 0 ? offsets[parent] : Eigen::Vector3d::Zero()) -
      fraction * size * step.direction;
  }
  return offsets;
}

} // namespace mesh2fab
