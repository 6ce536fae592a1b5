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
// Placing a replacement (ReformFit):
// - Paper (section 4.3): the replacement's OBB is aligned to the original
//   part's (axes sorted by extent, signs fixed by the third moments of both
//   parts, so that asymmetric shapes such as a bent frame keep their way round)
//   and scaled along its longest axis only to the original length; its other
//   sides keep the database part's size relative to its model (the paper
//   normalises every model by its OBB diagonal, so a model in millimetres and
//   the same in metres reform alike).
// - Design (default): the replacement takes the original's size in every
//   dimension its material does not define. Its section is the material's:
//   a board's thickness, a bar's or tube's two section sides, a bent frame's
//   depth. That section is the original's where the target material's stock
//   (Stock.h) has it (a 36 mm square leg stays 36 mm square, in wood or in
//   steel tube), else the replacement's own, in real size (the model's units
//   detected or given), moved into stock. Of the 48 signed axis maps between
//   the two boxes, the one that puts the replacement closest to the original
//   surface (mean two-way distance of samples) is taken. Candidates of the
//   original's shape class are preferred (a seat board stays a sheet or a
//   board, not a tube ring), by a factor on the unary term.
// Parts made of several members in one mesh (a side frame of two legs and
// stretchers, a back of posts and slats: several connected pieces) are split
// into their members first (splitMembers, Design fitting only), and each
// member is reformed as a part of its own.
//
// Contact restoration: the placed replacements are
// translated by the least-squares solution of equ:contact, the part with most
// contacts fixed, by a sparse Cholesky solve. The paper solves once; the foot
// points can be recomputed and the solve repeated (`restoreIterations`).
#pragma once

#include "BeliefPropagation.h"
#include "Model.h"
#include "PartAnalysis.h"
#include "Similarity.h"
#include "Status.h"
#include "Stock.h"
#include "Training.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace mesh2fab
{

// How a replacement is sized and oriented (see above).
enum class ReformFit
{
  Paper = 0,  // section 4.3: aligned by sorted axes, scaled along the longest only
  Design = 1, // fitted to the original's box; the material's section kept
};

struct ReformOptions
{
  ReformFit fit = ReformFit::Design;
  // Millimetres per unit of the model (0: detected from its size) and of the
  // database's models (the generated database is in metres).
  double millimetresPerUnit = 0.0;
  double databaseMillimetresPerUnit = 1000.0;
  // The stock table for Design fitting; the project's when null.
  const StockTable* stock = nullptr;
  // Design fitting: a candidate of another shape class than the original's
  // has its unary term multiplied by this factor.
  double shapeClassMismatch = 1e-3;
  // Samples per part for choosing the axis map (Design fitting).
  int orientationSamples = 200;
  // Design fitting: split parts that are several members in one mesh.
  bool splitMembers = true;
  // Design fitting: a board or sheet replacement of a flat original is cut
  // to the original's outline (Outline.h: a round top stays round, a ring a
  // ring, a shaped back its shape) where that outline is not its box's
  // rectangle; off, it is the database part's (a rectangular board).
  bool cutOutlines = true;
  // Contact restoration keeps the parts that stand on the floor there: the
  // floor is one more contact of the solves that stretch (where the model
  // says which way is up). Off, as the paper: only the parts' contacts.
  bool keepFloor = true;
  // With keepFloor, the weight that keeps a standing leg's foot (a part
  // within 45 degrees of upright) where the original's stood, across the
  // floor, in the solves that stretch (the floor's own term holds its
  // height): the piece keeps its footprint, not a leg drawn 100 mm in by the
  // rails it meets. 0: free to slide.
  double footAnchorWeight = 0.25;
  // With keepFloor, a standing part running up and down that the solves
  // leave above the floor by at most this fraction of the model's height is
  // stretched down onto it (0: never).
  double reachFloorFraction = 0.10;
  // Design fitting: the labels belief propagation ranks highest and the
  // closest boxes, this many of each, are fitted and the closest to the
  // original surface taken (belief propagation's own choice unless another
  // lies more than 10% closer); 1 keeps belief propagation's choice.
  int fitCandidates = 8;
  // Design fitting, beyond the paper: a shell (a moulded seat: a wall
  // thinner than a quarter of its box's depth, neither a bar nor a bent
  // frame) that no candidate of its target material fits within this
  // fraction of the model's size keeps its own form, to be moulded in that
  // material (bent plywood, pressed steel) at the nearest stock wall, and is
  // said; the paper's replacement (a block as deep as the shell's box, or a
  // sheet bent the database's way) changes the design. 0: never.
  double mouldedShellDistance = 0.03;
  // The most parts (after splitting into members) reform takes: past it a
  // model is refused with its count, not left running for minutes (10,000
  // loose parts take about 40 s on two cores; BenchmarkManyParts).
  int maximumParts = 20000;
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
  // of ModelScale). Beyond the paper, while a part has no contact within half
  // the analysis's contact distance after them (it would be left touching
  // nothing), up to twice as many more.
  int restoreIterations = 5;
  double contactTolerance = 0.002;
  // Beyond the paper, whose foot points are the two parts' points nearest
  // the contact point: where a contact is on a board's face (a seat on its
  // rails, a top on its legs, boards edge to edge; between parts that were
  // not one part before splitting into members), the feet are the two
  // surfaces facing each other on the line through the contact point across
  // it, so that a replacement that has come into another (a rail that was
  // sunk into a thick seat, now a thin board) is pushed back out by its
  // depth, and one that has come apart is brought back by the gap; elsewhere,
  // off, and with the paper's fitting, the paper's.
  bool contactNormals = true;
  // With contactNormals, the factors of a contact's offset along its normal
  // and across it in the solves that stretch (1 for other contacts' offsets;
  // their squares weigh the least squares). Along: meeting a board's face
  // outweighs being carried along by a neighbour (a rail sunk into a seat
  // goes down to the seat's new underside even while the legs it butts
  // against stretch up to it). Across, below 1, parts slide over each other,
  // but a shelf then slides up its legs as readily: 1 keeps where along each
  // other parts meet, as drawn.
  double normalWeight = 4.0;
  double tangentWeight = 1.0;
  // Beyond the paper: let each replacement also stretch along its longest axis
  // in the contact solve (still linear least squares), so that a bar between
  // two thinner or thicker neighbours reaches both; the stretch is kept small by
  // a penalty of this weight on the change of length.
  bool stretchToContacts = true;
  double stretchWeight = 0.1;
  // Largest change of length of a part over all the solves, as a fraction.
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
  // The original contacts (as pairs of the result's parts) that the result's
  // analysis finds farther apart than the original by more than
  // contactTolerance, and that distance (infinite: no longer in contact).
  struct OpenContact
  {
    std::array<int, 2> parts{ { -1, -1 } };
    double gap = 0.0;
  };
  std::vector<OpenContact> openContacts;
  int solves = 0;
  double millimetresPerUnit = 1000.0; // of the model, as used
  int keptSections = 0;               // Design: parts that kept their own section
  std::vector<int> mouldedParts;      // Design: shells that kept their own form (mouldedShellDistance)
  int splitParts = 0;                 // parts split into members
  int members = 0;                    // the members they became
};

// The members of a part: its connected pieces (vertices welded by position),
// where at least two are substantial (each at least 2% of the part's area and
// a tenth of its box diagonal). Pieces whose boxes, grown by 5% of their
// diagonal, mostly overlap (the two skins of an open board, a shell inside
// another) stay one member; small pieces (a screw head, a plug) join the
// nearest member. With `frames`, a piece that is a frame of members is split
// too: a flat one (a front leg and its stretchers drawn as one mesh,
// straight, slanted or turned) at the skeleton of its plan, one that is not
// (a table's legs and aprons, a tube chair's frame) at the chords of its
// solid (frameMembers, Members.h).
// Returns the members' face lists, or one list (the whole part) when the part
// is one member.
std::vector<std::vector<int>> partMembers(const Part& part, bool frames = true);

// Splits every part of several members into parts of their own, named
// "<part>.<k>" (k from 1), keeping the material; `origin` gives, per new part,
// the index of the part it came from. Long triangles are bisected first, so
// that every face lies in one member (a face whose pieces all go to one
// member stays whole), and faces of no area are dropped. A bent tube frame,
// too, becomes straight members, to be welded; ReformOptions::splitMembers
// off keeps parts whole. Returns the number of parts split. The model must be
// analysed again afterwards. With `warnings`, a flat piece of no thickness
// far from every member of its part (a label, a stray sheet) is left out,
// and said; without, it becomes a member of its own.
int splitMembers(Model& model, std::vector<int>& origin, Warnings* warnings = nullptr);

// The members of analysed part `to`, congruent to analysed part `from`
// (congruenceMap, in a model of ModelScale `modelScale`), as `from` is split
// into `fromMembers`: each face of `to` (its long triangles cut first, as for
// the members' search) goes to the member of `from` nearest it under the map,
// so that member k of both is the same piece; `to` whole where `from` is one
// member. Empty where the two are not congruent under one map of the
// repetition test at its default tolerances (PartAnalysisOptions); a model
// analysed with looser ones may have twins this leaves as they were split.
// splitMembers makes congruent parts alike with it.
std::vector<Part> transferredMembers(const Part& from,
  const std::vector<Part>& fromMembers,
  const Part& to,
  double modelScale);

// Places `replacement` (a database part, in database units) on `original`
// (model units) by `options.fit`, for the target material; `databaseScale` is
// the ModelScale of the replacement's model and `modelScale` the original's.
// Returns the placed vertices and faces (faces reversed under a reflection)
// and whether the original's section was kept; `fitDistance`, where given,
// gets the mean two-way distance of the placed part to the original surface
// (Design; infinity for Paper). `up` is the model's up direction (zero where
// unknown): a metal sheet in place of a level board (within 30 degrees) is at
// least as thick as sheetForSpan asks for its box's shorter side.
bool placeReplacement(const Part& replacement,
  const Part& original,
  Material target,
  double databaseScale,
  double modelScale,
  const ReformOptions& options,
  double millimetresPerUnit,
  Eigen::MatrixX3d& vertices,
  Eigen::MatrixX3i& faces,
  double* fitDistance = nullptr,
  const Eigen::Vector3d& up = Eigen::Vector3d::Zero());

// The first step of reformModel, which needs no database: with the design
// fitting and member splitting on, the parts of several members (a side frame
// of a chair drawn as one mesh) split and the members analysed. A caller may
// run it while the database loads, and hand the result to reformModel.
struct ReformMembers
{
  bool prepared = false; // false: reformModel splits the model itself
  int split = 0;         // parts split into members (0: the parts as given)
  Model members;         // the members, analysed (where split > 0)
  std::vector<int> origin; // the part each member came from
  Warnings warnings;
};
Status splitReformMembers(const Model& model,
  const ReformOptions& options,
  ReformMembers& members,
  const ProgressCallback& progress = ProgressCallback());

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
  const ProgressCallback& progress = ProgressCallback(),
  const ReformMembers* members = nullptr); // from splitReformMembers on `model`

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

// Nothing of a part below the floor (the plane at `floorHeight` along the
// unit `up`): a part whose length (unit `axis`) is within 60 degrees of
// upright is trimmed level with the floor, every vertex below it slid up
// along the length onto it (a woodworker levels a leg); one lying across is
// lifted onto it. Returns how far its lowest point was below (0: untouched).
double levelOnFloor(Eigen::MatrixX3d& vertices, const Eigen::Vector3d& axis, const Eigen::Vector3d& up,
  double floorHeight);

// A part standing on the floor, for solveContactMotions: its point `foot`
// (its lowest) is to be at `height` along the up direction.
struct FloorFoot
{
  int part = -1;
  Eigen::Vector3d foot = Eigen::Vector3d::Zero();
  double height = 0.0;
  // The centre of its foot now, where on the floor that stood on the
  // original, and the weight that keeps it there across the floor (0: free
  // to slide).
  Eigen::Vector3d at = Eigen::Vector3d::Zero();
  Eigen::Vector3d stand = Eigen::Vector3d::Zero();
  double anchor = 0.0;
};

// equ:contact with a stretch per part: part i moves by t_i and stretches by
// (1 + s_i) along the unit axis axes[i] about centers[i], so a point p of it
// goes to p + t_i + s_i ((p - c_i) . a_i) a_i; minimises the contact residuals
// plus sum_i (weight * lengths[i]^2) s_i^2, and, for each of `floor`, the
// height of its foot along `up` less its height (the floor is one more
// contact: a leg whose top is pulled down stretches less, not through the
// floor), and its foot's offset across the floor from where it stood, times
// its anchor weight. Fixed parts do not translate but may stretch. Sparse Cholesky on
// the normal equations. Where `normals` (one per contact, or empty) gives a
// contact's direction, its residual is weighted `normalWeight` along it and
// `tangentWeight` across it (below 1: the parts may slide over each other).
Status solveContactMotions(int parts,
  const std::vector<std::array<int, 2>>& contacts,
  const std::vector<std::array<Eigen::Vector3d, 2>>& feet,
  const std::vector<int>& fixed,
  const std::vector<Eigen::Vector3d>& centers,
  const std::vector<Eigen::Vector3d>& axes,
  const std::vector<double>& lengths,
  double weight,
  Eigen::MatrixX3d& translations,
  Eigen::VectorXd& stretches,
  const std::vector<FloorFoot>& floor = {},
  const Eigen::Vector3d& up = Eigen::Vector3d::Zero(),
  const std::vector<Eigen::Vector3d>& normals = {},
  double normalWeight = 1.0,
  double tangentWeight = 1.0);

// The part's OBB with axis signs chosen so that the third central moment of
// its surface along each axis is non-negative (right-handed kept): the same
// shape in two poses gets matching frames.
OrientedBox skewOrientedBox(const Part& part);

} // namespace mesh2fab
