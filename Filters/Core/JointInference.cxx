#include "JointInference.h"

#include "Fabrication.h"
#include "Joints.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace mesh2fab
{

namespace
{
// An endness (0 at a part's middle, 1 at its end) as "at its end": 0 up to
// half way, 1 at the end, smooth between (a smoothstep). A rail that meets a
// post anywhere along it is the same butt, and the contact point of a part's
// end face lies a little short of its end where the other part is thick.
double atEnd(double endness)
{
  const double t = std::clamp((endness - 0.5) / 0.5, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}
} // namespace


Status inferJoints(Model& model,
  const TrainedDatabase& database,
  const JointInferenceOptions& options,
  Warnings& warnings,
  const ProgressCallback& progress)
{
  if (!model.analysed || !(model.scale > 0.0))
  {
    return Status::error("the model is not analysed: run part analysis first");
  }
  for (const auto& part : model.parts)
  {
    if (part.material == Material::Unknown)
    {
      return Status::error(
        "part '" + part.name + "' has no material: suggest or tag the materials (or reform) first");
    }
  }
  std::vector<int> tagged;
  for (std::size_t c = 0; c < database.contacts.size(); ++c)
  {
    JointKind kind;
    if (parseJointTag(database.contacts[c].jointType, kind))
    {
      tagged.push_back(static_cast<int>(c));
    }
  }
  if (tagged.empty())
  {
    return Status::error("the database has no tagged joint to learn from");
  }
  const ProgressRange range(progress);
  const SimilarityOptions& s = options.similarity;
  const int n = model.numberOfParts();
  std::vector<PartFeatures> features(static_cast<std::size_t>(n));
  std::vector<Eigen::Vector3d> barycenters(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
  {
    features[static_cast<std::size_t>(i)] =
      partFeatures(model.parts[static_cast<std::size_t>(i)], model.scale);
    barycenters[static_cast<std::size_t>(i)] =
      surfaceBarycenter(model.parts[static_cast<std::size_t>(i)]);
  }
  // log rho_obb of every query part against every database part.
  const std::size_t K = database.parts.size();
  Eigen::MatrixXd logObb(n, static_cast<Eigen::Index>(K));
  for (int i = 0; i < n; ++i)
  {
    for (std::size_t k = 0; k < K; ++k)
    {
      logObb(i, static_cast<Eigen::Index>(k)) =
        logRhoObb(features[static_cast<std::size_t>(i)], database.parts[k].features, s);
    }
  }
  int unmatched = 0;
  for (std::size_t c = 0; c < model.contacts.size(); ++c)
  {
    Contact& contact = model.contacts[c];
    const int i = contact.parts[0], j = contact.parts[1];
    const Material mi = model.parts[static_cast<std::size_t>(i)].material;
    const Material mj = model.parts[static_cast<std::size_t>(j)].material;
    const double dij =
      (barycenters[static_cast<std::size_t>(i)] - barycenters[static_cast<std::size_t>(j)]).norm() /
      model.scale;
    const Eigen::Matrix<double, 9, 1> aij = axisAngles(
      model.parts[static_cast<std::size_t>(i)].box, model.parts[static_cast<std::size_t>(j)].box);
    const Eigen::Matrix<double, 9, 1> aji = axisAngles(
      model.parts[static_cast<std::size_t>(j)].box, model.parts[static_cast<std::size_t>(i)].box);
    // Where the contact lies along each part, as "at its end" (1) or "along
    // it" (0); only between parts of which one at least is wooden.
    const bool compareEnds =
      options.sigmaEndness > 0.0 && (mi == Material::Wood || mj == Material::Wood);
    const double endI =
      compareEnds ? atEnd(endness(model.parts[static_cast<std::size_t>(i)], contact.point)) : 0.0;
    const double endJ =
      compareEnds ? atEnd(endness(model.parts[static_cast<std::size_t>(j)], contact.point)) : 0.0;
    // log rho_end of the query's parts taken as (u, v) with ends (a, b).
    auto logEnd = [&options, compareEnds](double a, double b, const DatabaseContact& example)
    {
      if (!compareEnds)
      {
        return 0.0;
      }
      return logGaussian(a - atEnd(example.endness[0]), options.sigmaEndness) +
        logGaussian(b - atEnd(example.endness[1]), options.sigmaEndness);
    };
    // (log potential, database contact) of the neighbours.
    std::vector<std::pair<double, int>> scored;
    scored.reserve(tagged.size());
    for (int t : tagged)
    {
      const DatabaseContact& example = database.contacts[static_cast<std::size_t>(t)];
      const int u = example.parts[0], v = example.parts[1];
      const Material mu = database.parts[static_cast<std::size_t>(u)].material;
      const Material mv = database.parts[static_cast<std::size_t>(v)].material;
      const double pr = logGaussian(dij - example.distance, s.sigmaDistance);
      double best = -std::numeric_limits<double>::infinity();
      if (mi == mu && mj == mv)
      {
        best = std::max(best,
          logObb(i, u) + logObb(j, v) + pr + logEnd(endI, endJ, example) -
            (aij - example.axisAngles).squaredNorm() / (s.sigmaAxisAngles * s.sigmaAxisAngles));
      }
      if (mi == mv && mj == mu)
      {
        best = std::max(best,
          logObb(i, v) + logObb(j, u) + pr + logEnd(endJ, endI, example) -
            (aji - example.axisAngles).squaredNorm() / (s.sigmaAxisAngles * s.sigmaAxisAngles));
      }
      if (std::isfinite(best))
      {
        scored.emplace_back(best, t);
      }
    }
    contact.tenonPart = -1;
    contact.mortisePart = -1;
    if (scored.empty())
    {
      // No database joint joins these materials: the joint a maker would
      // choose for them without one (glued dowels between wooden parts, a
      // weld between metal ones, a bolt between wood and metal), marked as a
      // guess (confidence 0, ambiguous).
      const JointKind guess = mi == Material::Wood && mj == Material::Wood ? JointKind::Dowel
        : mi == Material::Metal && mj == Material::Metal                   ? JointKind::Weld
                                                                           : JointKind::Bolt;
      contact.jointType = jointTag(guess);
      contact.jointConfidence = 0.0;
      contact.jointAmbiguous = true;
      ++unmatched;
      continue;
    }
    const std::size_t k = std::min<std::size_t>(std::max(1, options.neighbours), scored.size());
    std::partial_sort(scored.begin(),
      scored.begin() + static_cast<long>(k),
      scored.end(),
      [](const auto& a, const auto& b) { return a.first > b.first; });
    // Votes weighted by the potential (relative to the nearest, for range).
    std::map<std::string, double> votes;
    double total = 0.0;
    for (std::size_t q = 0; q < k; ++q)
    {
      const double w = std::exp(scored[q].first - scored[0].first);
      votes[database.contacts[static_cast<std::size_t>(scored[q].second)].jointType] += w;
      total += w;
    }
    std::vector<std::pair<double, std::string>> ranking;
    for (const auto& [type, vote] : votes)
    {
      ranking.emplace_back(vote, type);
    }
    std::sort(ranking.rbegin(), ranking.rend());
    contact.jointType = ranking[0].second;
    contact.jointConfidence = ranking[0].first / total;
    contact.jointAmbiguous =
      ranking.size() > 1 && ranking[1].first >= options.ambiguityRatio * ranking[0].first;
    JointKind kind;
    if (parseJointTag(contact.jointType, kind) &&
      jointVocabulary()[static_cast<std::size_t>(kind)].hasTenon)
    {
      const double ei = endness(model.parts[static_cast<std::size_t>(i)], contact.point);
      const double ej = endness(model.parts[static_cast<std::size_t>(j)], contact.point);
      contact.tenonPart = ei >= ej ? i : j;
      contact.mortisePart = ei >= ej ? j : i;
    }
    if (c % 16 == 0 && !range.report(static_cast<double>(c + 1) / model.contacts.size()))
    {
      return Status::aborted();
    }
  }
  if (unmatched > 0)
  {
    warnings.push_back(std::to_string(unmatched) +
      " contacts join materials that no database joint joins: given the usual joint for their "
      "materials (dowel, weld or bolt), marked ambiguous with confidence 0");
  }
  model.jointsInferred = true;
  range.report(1.0);
  return Status::success();
}

} // namespace mesh2fab
