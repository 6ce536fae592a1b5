// Design check: does a stage's output keep the design of the model it was
// given, and could it be built? Beyond the paper, which judges its results by
// eye; a reform that loses the shape, sinks into the floor or leaves parts
// inside each other fails here, with the figure that says by how much.
//
// Figures (input: the model given to the pipeline; output: a stage's result):
// - hd95: the two-sided 95th-percentile surface distance, the larger of the
//   95th percentiles of input-to-output and output-to-input distances of
//   uniform surface samples, over the input's ModelScale (its OBB diagonal);
// - boxRatio: the output's axis-aligned box over the input's, per world axis;
// - floorDepth: how far the output reaches below the input's lowest point
//   along the up direction, over the input's height (0 when it does not);
// - floating: parts of the output not joined to its main group of touching
//   parts (by the output's contacts, and by distance for parts a stage added
//   without contacts, such as dowels); the input's own count beside it, since
//   a model may come with loose parts;
// - interference: for every contact of the output whose parts are both
//   closed solids, the exact volume of their intersection (CGAL corefinement)
//   over the smaller part's volume; pairs whose surface samples do not enter
//   each other (intersectionVolumes in JointForming.h) only touch and are not
//   corefined;
// - collisions: the same for pairs of closed parts that do not touch in the
//   design but whose boxes meet (two dowels crossing in a leg, two tenons
//   meeting in it, a tenon through a third part), after a quick test by
//   surface samples (JointForming.h) that skips pairs apart;
// - closed: every output part a closed, manifold, non-self-intersecting solid
//   bounding a volume;
// - stock: every output part's section (Stock.h) within a form of its
//   material in the stock table.
// Each check passes or fails against the thresholds of DesignCheckOptions.
#pragma once

#include "Model.h"
#include "Status.h"
#include "Stock.h"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace mesh2fab
{

struct DesignCheckOptions
{
  // Surface samples on each side for hd95.
  int samples = 4000;
  unsigned seed = 1;
  // Thresholds.
  double hd95Limit = 0.05;          // of the input's ModelScale
  double boxTolerance = 0.10;       // |ratio - 1| on every axis
  double floorTolerance = 0.01;     // of the input's height: below the floor, and feet above it
  // An output stands on an input's foot when it has points on its floor
  // within this fraction of ModelScale of where the foot stood.
  double footRadius = 0.05;
  double interferenceLimit = 0.005; // of the smaller part's volume
  // Parts this close (a fraction of ModelScale) touch, for the floating
  // check, whether or not a stage recorded their contact (the analysis's d_c).
  double touchFraction = 0.01;
  // Compute the interference volumes (CGAL corefinement per touching pair).
  bool interference = true;
  // Millimetres per model unit for the stock check; 0: detected from the size.
  double millimetresPerUnit = 0.0;
  // The stock table; the project's when null.
  const StockTable* stock = nullptr;
  // Threads for the per-part and per-pair work (0: one per core); the
  // figures are those of one thread.
  int threads = 0;
};

struct InterferenceFigure
{
  std::array<int, 2> parts{ { -1, -1 } };
  double volume = 0.0; // model units cubed
  double ratio = 0.0;  // over the smaller part's volume
};

struct DesignCheckResult
{
  double hd95 = 0.0;
  Eigen::Vector3d boxRatio = Eigen::Vector3d::Ones();
  double floorDepth = 0.0;
  // The feet of the input (its parts on its floor, by where they stand)
  // that the output does not stand on: nothing of it is on its floor there.
  // feetLift: the highest of them above the output's floor, over the
  // input's height (0 when every foot stands).
  std::vector<int> liftedFeet; // input parts
  double feetLift = 0.0;
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  int floatingInput = 0;
  std::vector<int> floating; // output parts
  double maxInterference = 0.0;
  std::vector<InterferenceFigure> interference; // every measured contact
  std::vector<int> open;                        // output parts that are not solids
  std::vector<std::string> openReasons;
  std::vector<int> offStock; // output parts whose section no stock form admits
  // Per output part: section (mm), the stock form that admits it ("" where none).
  std::vector<std::array<double, 2>> sections;
  std::vector<std::string> stockForms;
  double millimetresPerUnit = 1000.0;

  std::vector<InterferenceFigure> collisions; // pairs not in contact that overlap

  bool shapeKept = true, boxKept = true, floorKept = true, noFloating = true,
       noInterference = true, noCollision = true, closed = true, inStock = true;
  bool passed() const
  {
    return shapeKept && boxKept && floorKept && noFloating && noInterference && noCollision &&
      closed && inStock;
  }
};

// Measures `output` against `input` (both analysed: parts, boxes, contacts;
// the input's up direction where it says, else detected). One warning per
// failed check, naming the figure and the parts.
Status checkDesign(const Model& input,
  const Model& output,
  const DesignCheckOptions& options,
  DesignCheckResult& result,
  Warnings& warnings,
  const ProgressCallback& progress = ProgressCallback());

// The two-sided 95th-percentile surface distance between two models (model
// units), from `samples` samples of each; its two sides on up to two threads
// (`threads` 0: one per core).
double surfaceDistance95(const Model& a, const Model& b, int samples, unsigned seed, int threads = 0);

// Parts not in the main group (by surface area) of parts joined by the
// contacts or lying within touchFraction of ModelScale of each other.
std::vector<int> floatingParts(const Model& model, double touchFraction = 0.01);

} // namespace mesh2fab
