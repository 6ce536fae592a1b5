// Material suggestion: appendix A of the paper.
//
// Each part n gets a material M_n in {wood, metal} maximising
//   F(M) = prod_n phi(M_n) prod_(i,j) in E_c psi_c(M_i, M_j)^alpha
//          prod_(i,j) in E_r psi_r(M_i, M_j)^beta            (equ:mat_all)
// with phi the shape similarity to every training part of that material
// (equ:mat_part), psi_c the similarity of the contacting pair to every
// training contact of those materials, by shape, barycentre distance and
// contact angle (equ:mat_contact), and psi_r = rho_mat forcing congruent
// parts to share a material (equ:mat_congruent); solved by loopy belief
// propagation, each part taking its largest belief.
#pragma once

#include "BeliefPropagation.h"
#include "Model.h"
#include "Similarity.h"
#include "Status.h"
#include "Training.h"

#include <vector>

namespace mesh2fab
{

struct MaterialSuggestionOptions
{
  double alpha = 0.1; // exponent of the contact term (equ:mat_all)
  double beta = 20.0; // exponent of the repetition term (equ:mat_all)
  SimilarityOptions similarity;
  BeliefPropagationOptions propagation;
  // Ablations (the paper's fig:material_assignment): without the pairwise
  // contact term, or without the contact-angle factor rho_ca in it.
  bool useContactTerm = true;
  bool useAngleTerm = true;
  bool useRepetitionTerm = true;
};

// Suggests a material for every part of an analysed model. `fixed` holds one
// entry per part: Material::Unknown for a free part, wood or metal for a part
// whose material the user fixed (it keeps it and acts as evidence); empty
// means all free. Sets each part's material and materialConfidence (its
// normalised belief). Warns when congruent parts are fixed to different
// materials (their repetition edge is dropped) or when the database lacks a
// material.
Status suggestMaterials(Model& model,
  const TrainedDatabase& database,
  const std::vector<Material>& fixed,
  const MaterialSuggestionOptions& options,
  Warnings& warnings,
  const ProgressCallback& progress = ProgressCallback());

} // namespace mesh2fab
