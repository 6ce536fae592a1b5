// Material-aware angle optimization: section 4.4 of the paper.
//
// The contact angles of a model are compared with the database's histograms of
// wood-wood and metal-metal contact angles (fig:angle_hist). A contact whose
// feasibility is below a threshold is infeasible and gets as target the nearest
// feasible angle. Elongated (linear) parts are abstracted by the segments
// between the ends of their OBB's longest axis, and the infeasible contacts are
// relaxed one of three ways, each enumerated:
//   - slide: the moving part's end slides along the other part's segment,
//     t in [0, 1] (the contact point changes);
//   - rotate: the moving part turns about the contact point, its length kept by
//     the w_l term;
//   - release: delta_ij = 0 in equ:angle_formulation, the contact may break.
//   - turn (beyond the paper, which moves only a part that meets the contact
//     at one of its ends): a part met in the middle of its span (a leg that a
//     rail meets, one of the bars of an X brace) turns about the contact
//     point, its ends kept on their other contacts and on the ground.
// Linear parts that touch a moving part follow it (beyond the paper).
// Before the solve, and after it, wooden linear parts that meet end to end at
// a gentle infeasible kink, in one plane, are made one part sawn from a board
// to their outline (beyond the paper: sawnKinkAngle).
// Every other contact of a moving part is kept: an end on a linear part slides
// along it, an end on a board slides over the board's face, an end on any
// other part stays where it is, an end on the ground slides over the ground
// (and the part is set back on it), and a part resting on the middle of a
// moving one keeps lying on its segment. For each assignment
// equ:angle_opt is solved with Ceres (bounded t, w_l, the repulsion w_r with
// sigma between parts that slide on the same pair), the resulting contacts are
// evaluated on the segments, and the assignment with the lowest value of
// equ:angle_formulation that leaves no part hanging (every part keeps at least
// two distinct contact points, counting the ground) is applied to the meshes.
// The model is analysed again, so broken and new contacts appear.
//
// As the paper says, parts with no contact at one of their ends are fixed (the
// ground counts as a contact, as in the paper's hanging test), and so are parts
// whose symmetric partners (repetition graph) have no angle problem. Contacts
// related by the repetition graph share one assignment, so the enumeration
// runs over classes of symmetric contacts. A group of interacting classes with
// more assignments than the bound is searched locally instead (beyond the
// paper, whose enumeration grows as a product over the classes).
#pragma once

#include "Model.h"
#include "PartAnalysis.h"
#include "Status.h"
#include "Training.h"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace mesh2fab
{

struct AngleOptimizationOptions
{
  // A contact is infeasible when the histogram value of its angle is below this.
  double feasibilityThreshold = 0.2;
  // Up direction of the model (the ground is below it), zero for: the model's
  // own (Model::up) where it says, else detected (detectUpDirection).
  Eigen::Vector3d up = Eigen::Vector3d::Zero();
  // A contact within this fraction of a part's length of one of its ends is at
  // that end.
  double endFraction = 0.2;
  // Weights of equ:angle_opt (w_l, w_r, sigma as a fraction of ModelScale).
  double lengthWeight = 1.0;
  double repulsionWeight = 0.1;
  double repulsionSigma = 0.05;
  // Weight of the contact constraints (kept by a penalty), and of a small pull
  // of every moving end to where it was (so that free directions stay put).
  double constraintWeight = 1000.0;
  double anchorWeight = 1e-3;
  // The pull of the ends of a following or turning part to where they were:
  // firmer, so that a follower moves only as far as the part it follows takes
  // it, and a turning part's ends, free to slide over boards and the ground,
  // do not drift.
  double followerAnchorWeight = 0.3;
  // The pull of a turning part's foot on the ground to where it stood: the
  // part pivots about its foot, and the piece keeps its footprint.
  double footAnchorWeight = 1.0;
  // The most a turning part's length may change, a fraction of it (a leg
  // stood upright from a 15 degree splay shortens by 3.4%); solutions beyond
  // it are rejected.
  double maxTurnStretch = 0.05;
  // Beyond the paper, which keeps the solution of least angle objective only:
  // solutions are ranked by that objective (radians squared) plus these weights
  // times the contacts they break (leaving the ground counts) and the distance
  // their segment ends move (in ModelScale), so that of two solutions with
  // equally good angles the one that changes the model less wins.
  double brokenContactWeight = 1e-4;
  double movementWeight = 1e-3;
  // Beyond the paper: the chosen solution, applied and the model analysed
  // again, is undone where it leaves no fewer contacts infeasible than there
  // were, since it would change the design without making it any more
  // buildable (it only brings angles nearer their feasible ranges). Off: the
  // paper's least objective is kept, whatever it makes feasible.
  bool feasibleGainOnly = true;
  // Parts that stand on the ground stay (their feet then never move). Off by
  // default: the paper counts the ground as one more contact, and a splayed
  // wooden leg can only be stood upright if it may turn on its foot.
  bool fixGrounded = false;
  // Parts met by an infeasible contact in the middle of their span may turn
  // about it (the relaxation `turn`); off, only a part that meets the contact
  // at one of its ends moves, as in the paper.
  bool turnMidSpan = true;
  // Linear parts that touch a moving part follow it where their contacts would
  // otherwise hold it still (a stretcher between two legs that turn upright
  // slides along them), their other contacts kept; off, only the parts of the
  // infeasible contacts move, as in the paper.
  bool followNeighbours = true;
  // A part is kept still where one of its congruent partners has no angle
  // problem (the paper's rule); off, only where more of them have none than
  // have one, since after reform unrelated parts are often congruent.
  bool paperSymmetry = false;
  // Beyond the paper, which asks an infeasible contact for the centre of the
  // nearest feasible bin and every other contact of a moving part for the
  // angle it has: each contact is asked to lie within a range of feasible
  // angles (the run of feasible bins it is in, or the nearest one, this many
  // degrees inside its inner edges; a feasible contact's range reaches its own
  // angle), and is free within it. So a member turned to make one contact
  // feasible may change the angles of its other contacts as long as they stay
  // feasible, and an infeasible angle is moved just inside the feasible range,
  // not to a bin's centre. Off (0 and paperTargets), the paper's targets.
  bool paperTargets = false;
  double feasibleMargin = 2.0;
  // The solve's answer is a compromise, and a contact may end just short of
  // its range. Where contacts are left infeasible, the stage is run again
  // from the model given with this margin instead, and its answer kept where
  // it leaves fewer contacts infeasible, lifts no foot the first answer
  // stood on and goes no deeper below the floor than the first answer or the
  // design check's tolerance (the design check's floor test against the
  // model given, with half its foot radius, since reform has moved the feet
  // a little already); a second run that fails leaves the first answer. At most feasibleMargin (or with
  // paperTargets): no second run.
  double retryMargin = 6.0;
  // Beyond the paper: wooden linear parts that meet end to end (within
  // half of endFraction of an end of each) at an infeasible kink of at most
  // this many degrees (a bent back leg split into
  // its members, a post that carries a leg on at an angle) and lie in one
  // plane are made one part before the solve, sawn from one board to their
  // outline, as a joiner makes a kinked leg; the grain then runs along each
  // within this angle (a sharper kink would leave short grain across it).
  // Kinks the solve leaves this gentle are sawn after it. 0: off, as in the
  // paper (the solve turns them or leaves them).
  double sawnKinkAngle = 20.0;
  // They lie in one plane where the box of them all is at most this many
  // times as deep as the deepest of them.
  double sawnDepthFactor = 1.25;
  // Beyond the paper, whose histogram judges the angle of every contact
  // between linear parts: a lap (isLapContact: parts that meet along their
  // sides, a slat on a rail, the bars of an X brace, a post beside a leg) is
  // feasible at any angle, is no target of the solve and keeps no angle term
  // in it. On: every contact is judged, as in the paper.
  bool judgeLaps = false;

  // Assignments solved at most per group of interacting contacts. A group of
  // no more is enumerated whole (the paper's search); a larger one is
  // searched locally (beyond the paper): sweeps of single-class changes from
  // the best so far, starting from the model as it is, while they gain and
  // the bound allows; the group is reported as cut.
  int maxAssignments = 512;
  int maxSolverIterations = 200;
  // Analysis of the optimized model (its contacts are found anew).
  PartAnalysisOptions analysis;
};

// One way an infeasible contact (or a class of symmetric ones) is relaxed.
enum class AngleRelaxation : int
{
  Keep = 0, // nothing moves for it (no part may)
  Slide = 1,
  Rotate = 2,
  Release = 3,
  Turn = 4, // the part met mid-span turns about the contact
};
// (A kink sawn through, AngleOptimizationOptions::sawnKinkAngle, is no
// relaxation of the solve: it is counted in AngleOptimizationReport::sawnContacts.)
const char* angleRelaxationName(AngleRelaxation relaxation);

struct AngleOptimizationReport
{
  Eigen::Vector3d up = Eigen::Vector3d::Zero();
  bool upDetected = false;      // the up direction was detected, not given
  int infeasibleBefore = 0;     // contacts with a feasibility below the threshold, before
  int infeasibleAfter = 0;      // after (of the contacts found anew)
  int contactClasses = 0;       // classes of symmetric infeasible contacts enumerated
  int independentGroups = 0;    // groups of classes that do not interact, each enumerated alone
  double assignmentsTotal = 0;  // size of the enumeration (summed over the groups)
  int assignmentsSolved = 0;    // assignments solved
  bool truncated = false;       // a group had more assignments than maxAssignments (searched locally)
  int rejectedHanging = 0;      // solutions that left a part hanging
  int rejectedStretched = 0;    // solutions whose turning part changed length beyond maxTurnStretch
  double objectiveBefore = 0.0; // equ:angle_formulation (radians squared) before
  double objective = 0.0;       // of the chosen solution
  std::vector<int> movedParts;
  // Per infeasible contact the stage could act on (at least one of its parts
  // linear; index into the contacts before): how it was relaxed and which part
  // moved (-1 where none).
  std::vector<int> infeasibleContacts;
  std::vector<AngleRelaxation> relaxations;
  std::vector<int> movers;
  int brokenContacts = 0;
  int newContacts = 0;
  bool revertedNoGain = false; // the solution was undone (feasibleGainOnly)
  // The solution was undone because it left a part touching nothing, or
  // carried one further than half the model's size (the solve's penalties
  // gave way); a warning says which part.
  bool revertedDetached = false;
  bool retried = false;         // run again with retryMargin
  bool retryKept = false;       // and that answer kept
  // Contacts sawn through (sawnKinkAngle): their parts became one, before
  // the solve or, for a kink the solve made gentle enough, after it.
  // infeasibleContacts index the contacts of the model the solve starts
  // from (after the first sawing; the model given where none is sawn),
  // movedParts and movers the parts after the stage, and partMap gives, per
  // part given, the part it is in after the stage.
  int sawnContacts = 0;
  std::vector<int> sawnParts; // the parts, after the stage, sawn from one board
  std::vector<int> partMap;
  double seconds = 0.0;
};

// The target angle of an infeasible angle: a point of the nearest bin of the
// histogram whose value is at least `threshold` (0 or 90 for the first and last
// bins, the centre otherwise). Returns `angle` itself when it is feasible or
// N/A, or when no bin is feasible.
double targetAngle(const TrainedDatabase& database,
  Material material,
  double angle,
  double threshold);

// The range of angles [lo, hi] (degrees) a contact of `material` at `angle`
// is asked to lie in (AngleOptimizationOptions::paperTargets off): the run of
// contiguous bins whose histogram value is at least `threshold` that holds the
// angle, or else the nearest such run, `margin` degrees inside its edges other
// than 0 and 90 (a run narrower than twice the margin: its centre; the first
// or the last bin alone, which hold exact parallels and right angles: 0 or
// 90); a
// feasible angle's range reaches the angle itself. [angle, angle] where the
// material's histogram does not judge it, or no bin is feasible.
std::array<double, 2> feasibleRange(const TrainedDatabase& database,
  Material material,
  double angle,
  double threshold,
  double margin);

// Whether a contact between two linear parts is a lap: it lies on the sides
// of both, within neither's end face (the face of its OBB across its longest
// axis, where a rail butts against a leg), and face on face: the side face of
// each that the contact is nearest lies across the other's axis, to 15
// degrees, so that the two lie in parallel planes, one over the other. A slat
// lying on a rail, the bars of an X brace where they cross and a post bolted
// over a leg's face meet so; such parts are screwed, bolted or halved
// together at whatever angle lies between them, in the plane where they
// meet. The joints whose angle a joiner has to cut (a rail's end in a leg, a
// tenon, a dowelled butt, a mitre, a brace's side against a leg in one plane)
// are no laps. A contact with a part of another shape class is no lap.
bool isLapContact(const Model& model, const Contact& contact);

// The material whose histogram judges a contact: that of both parts when they
// agree (wood or metal), Unknown otherwise (mixed contacts are not judged),
// and Unknown for a lap (isLapContact) unless `judgeLaps` (the paper's
// histogram judges every contact between linear parts).
Material contactMaterial(const Model& model, const Contact& contact, bool judgeLaps);

// Fills every contact's feasibility from the histograms (laps as
// contactMaterial says).
void computeFeasibility(Model& model, const TrainedDatabase& database, bool judgeLaps);

// The up direction of a model that does not say: of the six axis directions,
// the one below which the most parts stand on small feet (ends touching the
// lowest plane over less than a quarter of the model's width); ties go to +Z,
// then +Y.
Eigen::Vector3d detectUpDirection(const Model& model);

// Runs the stage on an analysed model with wood or metal parts. On success
// the parts are moved, the model analysed again and the contacts' angleBefore,
// feasibility and isNew fields and Model::brokenContacts filled.
Status optimizeAngles(Model& model,
  const TrainedDatabase& database,
  const AngleOptimizationOptions& options,
  AngleOptimizationReport& report,
  Warnings& warnings,
  const ProgressCallback& progress = ProgressCallback());

} // namespace mesh2fab
