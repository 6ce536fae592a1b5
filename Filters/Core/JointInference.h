// Joint type inference: section 4.5 of the paper, "Fabrication type inference".
//
// For a contact (i, j) and a tagged database contact (u, v), the potential
//   phi_ij;uv = rho_mat(M_i, M_u) rho_mat(M_j, M_v) rho_obb(P_i, P_u) rho_obb(P_j, P_v)
//               rho_pr(d_ij, d_uv) rho_oa(a_ij, a_uv)
// compares materials, part boxes, barycentre distances and the 9-D vector of
// angles between the two parts' principal directions (both orders of (u, v)
// are tried). Beyond the paper, where one part at least is wooden, a factor
//   rho_end = exp(-((s(e_i) - s(e_u))^2 + (s(e_j) - s(e_v))^2) / sigma_e^2)
// compares whether the contact lies at each part's end or along it (e, the
// endness: 0 at the middle of the part's longest axis, 1 at an end; s(e) is
// 0 to e = 0.5 and rises smoothly to 1 at the end), which tells a butt (an end
// against a side: a rail bolted into a frame, a leg screwed under a top) from
// a lap (side on side) and from ends meeting: a woodworker chooses the joint
// by just that. Between two metal parts the joint follows their sections (a
// sheet is riveted, tubes are welded wherever they meet), so the paper's
// potential stands there. The joint type is voted by the k database joints of highest
// potential, each weighted by it; a joint is ambiguous (the paper's dashed
// joints) when the runner-up type's vote comes close to the winner's. For
// joints with a tenon (mortise and tenon, dovetail), the tenon is the part
// whose end meets the other part: the contact point lies nearer the end of its
// longest axis.
#pragma once

#include "Model.h"
#include "Similarity.h"
#include "Status.h"
#include "Training.h"

namespace mesh2fab
{

struct JointInferenceOptions
{
  int neighbours = 5; // k of the k-nearest-neighbour vote
  // A joint is ambiguous when the second type's vote is at least this share of the first's.
  double ambiguityRatio = 0.6;
  SimilarityOptions similarity; // sigma_b, sigma_pr, sigma_oa (360 degrees)
  // sigma_e of rho_end; 0 leaves the factor out (the paper's potential).
  double sigmaEndness = 0.3;
};

// Infers a joint for every contact of an analysed model whose parts have
// materials. Sets each contact's jointType, tenonPart, mortisePart,
// jointConfidence and jointAmbiguous. Contacts whose material pair the database
// never joins get "none", confidence 0, ambiguous, and a warning.
Status inferJoints(Model& model,
  const TrainedDatabase& database,
  const JointInferenceOptions& options,
  Warnings& warnings,
  const ProgressCallback& progress = ProgressCallback());

} // namespace mesh2fab
