// Joint type inference: section 4.5 of the paper, "Fabrication type inference".
//
// For a contact (i, j) and a tagged database contact (u, v), the potential
//   phi_ij;uv = rho_mat(M_i, M_u) rho_mat(M_j, M_v) rho_obb(P_i, P_u) rho_obb(P_j, P_v)
//               rho_pr(d_ij, d_uv) rho_oa(a_ij, a_uv)
// compares materials, part boxes, barycentre distances and the 9-D vector of
// angles between the two parts' principal directions (both orders of (u, v)
// are tried). The joint type is voted by the k database joints of highest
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
