// Reform: section 4.3 of the paper. Each part of a model is replaced by a part
// of the tagged database, chosen for its target material, and the
// replacements are moved back into contact.
//
// Part replacement: every part n takes the database candidate (label) with
// the largest marginal of
//   F(P^t) = prod_n phibar(P_n^t) prod_(i,j) in E_c psibar_c(P_i^t, P_j^t)^alpha
//            prod_(i,j) in E_r psibar_r(P_i^t, P_j^t)^beta     (equ:reform_all)
// with phibar = rho_mat(target, candidate) rho_obb (times rho_area for compact
// models, equ:reform_part), psibar_c the database's contact pairs compared with
// the candidate pair (equ:reform_contact, precomputed at training), and
// psibar_r = delta forcing congruent parts to take one candidate
// (equ:reform_congurent); by sum-product loopy belief propagation.
//
// Contact restoration: each replacement's OBB is aligned to the original part's
// (axis signs fixed by the third moments of both parts, so that asymmetric
// shapes such as a bent frame keep their way round), scaled along its longest
// axis only to the original length (its thickness is kept), then the parts are
// translated by the least-squares solution of equ:contact, the part with most
// contacts fixed, by a sparse Cholesky solve. The paper solves once; the foot
// points can be recomputed and the solve repeated (`restoreIterations`).
#pragma once

#include "BeliefPropagation.h"
#include "Model.h"
#include "PartAnalysis.h"
#include "Similarity.h"
#include "Status.h"
#include "Training.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace mesh2fab
{

struct ReformOptions
{
  double alpha = 0.1; // exponent of the contact term (equ:reform_all)
  double beta = 20.0; // exponent of the repetition term (equ:reform_all)
  SimilarityOptions similarity;
  // Add rho_area to the shape term: parts keep their compactness (cabinets).
  bool compact = false;
  // Labels: every congruence representative of the database instead of the
  // clustered candidates (slower, more variety).
  bool useAllParts = false;
  BeliefPropagationOptions propagation;
  // Least-squares solves of equ:contact, each with the foot points recomputed;
  // stops early once every contact gap is below `contactTolerance` (a fraction
  // of ModelScale).
  int restoreIterations = 5;
  double contactTolerance = 0.002;
  // Beyond the paper: let each replacement also stretch along its longest axis
  // in the contact solve (still linear least squares), so that a bar between
  // two thinner or thicker neighbours reaches both; the stretch is kept small by
  // a penalty of this weight on the change of length.
  bool stretchToContacts = true;
  double stretchWeight = 0.1;
  // Largest change of length of a part in one solve, as a fraction.
  double maxStretch = 0.15;
  // Analysis of the reformed model (its contacts are found anew).
  PartAnalysisOptions analysis;
};

// The parts a reform chose and how the contacts came out.
struct ReformReport
{
  std::vector<int> chosen;    // database part index (TrainedDatabase::parts) per part
  std::vector<double> belief; // marginal of the chosen label
  int fixedPart = -1;         // the part with most contacts, not translated
  double largestGap = 0.0;    // after restoration, over the original contacts
  int solves = 0;
};

// Reforms `model` (analysed, every part with a known material or a target) for
// `targets` (one per part; Material::Unknown keeps the part's own material),
// with the database's models (`databaseModels`, for geometry) and their
// training. On success `model` holds the replacement geometry, materials set to
// the targets, PartSourceModel and PartSourcePart filled, and a fresh analysis.
Status reformModel(Model& model,
  const std::vector<Material>& targets,
  const std::vector<Model>& databaseModels,
  const TrainedDatabase& database,
  const ReformOptions& options,
  ReformReport& report,
  Warnings& warnings,
  const ProgressCallback& progress = ProgressCallback());

// equ:contact: translations t (#parts by 3) minimising
//   sum over contacts (i, j) of |(p_i + t_i) - (p_j + t_j)|^2
// with t = 0 for the parts in `fixed`, given the foot points of each contact on
// both parts (feet[c][0] on contacts[c][0], feet[c][1] on contacts[c][1]).
// Solved by sparse Cholesky (one system for all three coordinates). Parts in no
// contact keep t = 0. Fails when a connected group of parts has no fixed part.
Status solveContactTranslations(int parts,
  const std::vector<std::array<int, 2>>& contacts,
  const std::vector<std::array<Eigen::Vector3d, 2>>& feet,
  const std::vector<int>& fixed,
  Eigen::MatrixX3d& translations);

// equ:contact with a stretch per part: part i moves by t_i and stretches by
// (1 + s_i) along the unit axis axes[i] about centers[i], so a point p of it
// goes to p + t_i + s_i ((p - c_i) . a_i) a_i; minimises the contact residuals
// plus sum_i (weight * lengths[i]^2) s_i^2. Fixed parts do not translate but may
// stretch. Sparse Cholesky on the normal equations.
Status solveContactMotions(int parts,
  const std::vector<std::array<int, 2>>& contacts,
  const std::vector<std::array<Eigen::Vector3d, 2>>& feet,
  const std::vector<int>& fixed,
  const std::vector<Eigen::Vector3d>& centers,
  const std::vector<Eigen::Vector3d>& axes,
  const std::vector<double>& lengths,
  double weight,
  Eigen::MatrixX3d& translations,
  Eigen::VectorXd& stretches);

// The part's OBB with axis signs chosen so that the third central moment of
// its surface along each axis is non-negative (right-handed kept): the same
// shape in two poses gets matching frames.
OrientedBox skewOrientedBox(const Part& part);

} // namespace mesh2fab
