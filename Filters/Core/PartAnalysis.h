// Part analysis: stage 1 of Mesh2Fab (section 4.1, plus the contact angle of 4.2).
//
// For every part: its oriented bounding box, area, area ratio A_P / A_obb,
// voted thickness d* and shape class. For the model: ModelScale (the OBB
// diagonal used for the uniform scaling of section 4.1), the contact graph G_c
// with contact points c_ij and contact angles, and the repetition graph G_r.
//
// All lengths in the options that end in "Fraction" are fractions of
// ModelScale, so the analysis is the same whatever the user's units; the
// results are stored in the user's units.
#pragma once

#include "Model.h"
#include "OrientedBoxFit.h"
#include "Status.h"

#include <cstdint>

namespace mesh2fab
{

struct PartAnalysisOptions
{
  OrientedBoxOptions box;

  // Thickness (section 4.1): rays are shot from this many surface samples.
  int thicknessSamples = 1000;
  // Width of a vote bin, as a fraction of ModelScale. d* is the mean of the
  // distances in the bin with the most votes.
  double thicknessBinFraction = 0.001;

  // d_c (section 4.1): parts closer than this are in contact, as a fraction of ModelScale.
  double contactDistanceFraction = 0.01;
  // Spacing of the dense samples near a possible contact, as a fraction of d_c.
  double contactSampleSpacing = 0.5;
  // At most this many dense samples per part and candidate contact.
  int maxContactSamples = 100000;

  // Repetition (section 4.1): two parts are congruent when, after aligning their
  // OBBs, the RMS distance of one to the other is below this fraction of ModelScale.
  double repetitionToleranceFraction = 0.005;
  // OBB extents must agree within this fraction of the larger part's longest extent.
  double repetitionExtentTolerance = 0.02;
  // Surface samples used for the RMS distance.
  int repetitionSamples = 200;
  // Mirror images (left and right arms) count as repetitions.
  bool mirroredRepetitions = true;
  // The members of a class of congruent parts are all joined in G_r when the
  // class has at most this many; a larger class (the slats of a bed, a box of
  // screws) is joined as a star around its first member, so that G_r stays
  // linear in the number of parts.
  int repetitionCliqueLimit = 12;

  // Shape classes for the contact angle (section 4.2). A part is linear when its
  // longest OBB side is at least `elongationRatio` times the second and its area
  // ratio is at least `linearAreaRatio`.
  double elongationRatio = 3.0;
  double linearAreaRatio = 0.6;
  // A part whose area ratio is below `linearAreaRatio` and whose thickness is
  // below `curvilinearThicknessRatio` times its middle OBB side is curvilinear
  // (a bent tube, rod or arc); its direction at a contact is the dominant
  // principal direction of its samples within `angleNeighborhoodFraction`
  // (of ModelScale) of the contact point.
  double curvilinearThicknessRatio = 0.35;
  double angleNeighborhoodFraction = 0.05;
  // A part whose smallest OBB side is below this fraction of its middle one is
  // planar (a board or panel); parts that fit no class are "other".
  double planarFlatness = 0.35;

  // Keep the thickness a part already has (when > 0) instead of voting again:
  // reform knows it, since its replacements keep their source's thickness.
  bool keepThickness = false;

  // Threads for the per-part and per-pair work (0: one per core). The result
  // does not depend on it.
  int threads = 0;

  bool computeContacts = true;
  bool computeRepetitions = true;

  // Seed of every random sampling: the analysis is deterministic for a seed.
  std::uint64_t seed = 20140101;
};

// The largest coordinate magnitude the analysis accepts: beyond it squared
// distances overflow.
constexpr double maxCoordinate = 1e100;

// Checks that the model can be analysed: at least one part, every part with
// triangles, indices in range, finite coordinates within maxCoordinate.
Status validateModel(const Model& model);

// Runs the whole analysis and fills every analysis field of `model`
// (parts' boxes, areas, thickness, classes; contacts; repetitions; scale).
// Contacts are found anew; a joint tag of an earlier contact between the same
// two parts is kept on the new one.
// Warnings (open flat sheets, isolated parts, one part only) go to `warnings`.
Status analyzeModel(Model& model,
  const PartAnalysisOptions& options,
  Warnings& warnings,
  const ProgressCallback& progress = ProgressCallback());

// The map of congruence (section 4.1) from analysed part `a` onto analysed
// part `b`: a rotation, or a reflection where they are mirror images, taking
// a's box onto b's about their centres (p in a to b.center + map (p -
// a.center)), as the repetition test of analyzeModel finds it for a model of
// ModelScale `modelScale`. False where the two are not congruent.
bool congruenceMap(const Part& a,
  const Part& b,
  double modelScale,
  const PartAnalysisOptions& options,
  Eigen::Matrix3d& map);

// OBB diagonal of all the model's vertices.
double computeModelScale(const Model& model, const OrientedBoxOptions& options);

// The shape class of an analysed part by the rule of section 4.2.
ShapeClass classifyShape(const Part& part, const PartAnalysisOptions& options);

} // namespace mesh2fab
