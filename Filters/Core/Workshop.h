// The workshop plan of a formed model: what to buy, how to cut it, what it
// weighs and costs, and whether it stands.
//
// - Stock: every part is given the stock a maker buys for it, from a
//   catalogue (Data/workshop.json, compiled in; a user may give their own):
//   a board the sheet of its material's default sheet good with the nearest
//   thickness, a bar or post the smallest catalogue section that covers its
//   section (it is planed or ripped down from it), a tube the catalogue tube
//   of the nearest diameter and wall, a solid part that fits no length or
//   sheet a glued-up block. A part longer or wider than any stock is flagged
//   over-size, with the joint that would split it.
// - Cutting: boards are packed on sheets by a guillotine packer (every cut
//   runs right across the piece it is made in, as on a panel or table saw),
//   the saw kerf between parts and a trim strip on every sheet edge, a
//   part's length along the sheet's grain where the sheet has one; bars and
//   tubes are cut from stock lengths by an exact one-dimensional bin packing
//   (first-fit decreasing, then a depth-first search with a node bound, its
//   optimum proven by the lower bound where it meets it). The stock length
//   and the sheet size are chosen per group (a stock item and section) for
//   the least material bought.
// - Mass and cost: a part's volume is that of its formed solid (the
//   divergence theorem over its mesh), its density and price per m3 or per
//   kg the catalogue's for its stock; the cost of a part is its share of
//   material, the cost to buy the whole sheets and lengths.
// - Stability: the centre of mass of the parts, the support polygon (the
//   convex hull of the points on the ground), the angle it may be tilted by
//   before it tips and the horizontal push at its top that tips it, and
//   load cases (a 1000 N sitter on a seat's centre, 500 N on the edges and
//   corners of a top): a
//   case tips when the load and the weight together have their centre
//   outside the support polygon; the direction it tips is named.
// - Assembly: the order in which the parts go together, each along a
//   straight line (Assembly.h).
#pragma once

#include "Assembly.h"
#include "Model.h"
#include "Status.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace mesh2fab
{

struct CatalogueSheet
{
  std::string name;
  Material material = Material::Unknown;
  bool isDefault = false;
  bool grain = false;
  double density = 0.0;    // kg/m3
  double pricePerM3 = 0.0; // currency per m3 (0 where priced per kg)
  double pricePerKg = 0.0; // currency per kg (0 where priced per m3)
  std::vector<Eigen::Vector2d> sizes; // length x width, mm
  std::vector<double> thicknesses;    // mm, ascending
  double pricePerM3Equivalent() const { return this->pricePerM3 > 0.0 ? this->pricePerM3 : this->pricePerKg * this->density; }
};

enum class Profile
{
  Rectangle,       // sections (t, w)
  Round,           // sections (d)
  RoundTube,       // sections (d, wall)
  RectangularTube, // sections (t, w, wall)
};
const char* profileName(Profile profile);

struct CatalogueSection
{
  double t = 0.0, w = 0.0, wall = 0.0; // mm; w = t for round profiles; wall 0 for solid ones
};

struct CatalogueLength
{
  std::string name;
  Material material = Material::Unknown;
  Profile profile = Profile::Rectangle;
  bool isDefault = false;
  double density = 0.0;
  double pricePerM3 = 0.0;
  double pricePerKg = 0.0;
  std::vector<double> lengths; // stock lengths, mm, ascending
  std::vector<CatalogueSection> sections;
  double pricePerM3Equivalent() const { return this->pricePerM3 > 0.0 ? this->pricePerM3 : this->pricePerKg * this->density; }
  // The area of a section, mm2 (a tube's wall ring).
  double sectionArea(const CatalogueSection& s) const;
};

struct Catalogue
{
  std::string currency = "EUR";
  double kerf[3] = { 0.0, 3.2, 2.0 }; // mm, by Material
  double trim[3] = { 0.0, 10.0, 5.0 }; // mm, by Material
  std::vector<CatalogueSheet> sheets;
  std::vector<CatalogueLength> lengths;
};

// Parses a catalogue (the form of Data/workshop.json); `fileName` names it in errors.
Status parseCatalogue(const std::string& jsonText, const std::string& fileName, Catalogue& catalogue);
Status readCatalogue(const std::string& path, Catalogue& catalogue);
// The project's catalogue (Data/workshop.json, compiled in).
const Catalogue& defaultCatalogue();

enum class StockKind
{
  Sheet,  // cut from a sheet
  Length, // cut from a stock length
  Block,  // glued up from boards or cut from plate: no layout
  None,   // no material or no stock in the catalogue
};
const char* stockKindName(StockKind kind);

struct WorkshopPart
{
  int part = -1;
  StockKind kind = StockKind::None;
  int item = -1;    // index into the catalogue's sheets (Sheet) or lengths (Length, Block of timber)
  int section = -1; // index into the item's sections (Length), thickness index (Sheet)
  std::string stock;   // e.g. "birch plywood 18 mm", "planed pine (PAR) 27 x 44"
  double length = 0.0, width = 0.0, thickness = 0.0; // the piece to cut, mm (developed length of a bent part)
  bool bent = false;   // a bent tube, rod or laminated part: its length is developed
  bool oversize = false;
  std::string oversizeReason; // and the joint that would split it
  double volume = 0.0; // m3: of the formed solid; of its stock section over its length for a member
  double mass = 0.0;   // kg
  double cost = 0.0;   // the part's share of material
  // Where it is cut: the layout (index into sheets or bars of the plan) and
  // its place on it (mm, from the layout's origin corner: x along the
  // sheet's length or the bar); rotated when its length runs across the sheet.
  int layout = -1;
  double x = 0.0, y = 0.0;
  bool rotated = false;
};

struct SheetLayout
{
  int item = -1;
  double thickness = 0.0;
  Eigen::Vector2d size = Eigen::Vector2d::Zero(); // length x width, mm
  double trim = 0.0, kerf = 0.0;
  std::vector<int> pieces; // indices into WorkshopPlan::parts
  double usedArea = 0.0;   // mm2 of parts
};

struct BarLayout
{
  int item = -1;
  int section = -1;
  double stockLength = 0.0, kerf = 0.0; // mm
  std::vector<int> pieces; // indices into WorkshopPlan::parts, in cutting order
  double usedLength = 0.0; // mm of parts
};

// One line of what to buy.
struct Purchase
{
  std::string item;     // the catalogue item with its thickness or section
  std::string size;     // "2440 x 1220", "6000"
  int count = 0;
  double cost = 0.0;
  double used = 0.0;    // fraction of the bought material in parts
  bool optimal = false; // the count is proven least (a lower bound meets it)
};

struct LoadCase
{
  std::string name;                            // "sitter on 'seat'", "500 N on an edge of 'top'"
  Eigen::Vector3d point = Eigen::Vector3d::Zero(); // where the load acts, model units
  double force = 0.0;                          // N, downwards
  bool tips = false;
  double margin = 0.0;                         // mm from the support polygon's worst edge (negative: it tips)
  std::string direction;                       // the way it tips (or is nearest to tipping)
};

struct Stability
{
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ(); // the up direction used
  bool known = false; // there are ground points and mass
  std::string reason; // why not, where not known
  double mass = 0.0;  // kg
  Eigen::Vector3d centreOfMass = Eigen::Vector3d::Zero(); // model units
  double height = 0.0;                                  // of the centre of mass over the floor, mm
  std::vector<Eigen::Vector3d> support;                 // the support polygon, model units, counter-clockwise
  double tippingAngle = 0.0;                            // degrees, the least tilt that tips it
  std::string tippingDirection;                         // the way it tips at that angle
  double tippingForce = 0.0;                            // N, the least horizontal push at its top that tips it
  std::vector<LoadCase> loads;
  bool rocks = false;  // it stands on fewer feet than it has and rocks onto a short one
  bool stable = false; // stands, tilts by more than the least angle and no load case tips it
};

struct WorkshopPlan
{
  std::vector<WorkshopPart> parts; // in part order
  std::vector<SheetLayout> sheets;
  std::vector<BarLayout> bars;
  std::vector<Purchase> purchases;
  std::string currency;
  double mass = 0.0;        // kg
  double partsCost = 0.0;   // the parts' share of material
  double boughtCost = 0.0;  // the whole sheets and lengths
  double sheetUsed = 0.0;   // fraction of the bought sheet area in parts
  double lengthUsed = 0.0;  // fraction of the bought lengths in parts
  int oversize = 0;
  Stability stability;
  AssemblyPlan assembly; // Assembly.h
};

struct WorkshopOptions
{
  double millimetresPerUnit = 0.0; // 0: detected from the model's size
  Eigen::Vector3d up = Eigen::Vector3d::Zero(); // zero: the model's, else detected
  // Points within this fraction of the model's height of its lowest point
  // are on the ground (the design check's floor tolerance): feet a few
  // millimetres short of the floor still stand on it.
  double groundTolerance = 0.01;
  // Where the centre of mass is outside those feet, points within this
  // fraction are taken (the piece rocks onto a short foot), and said.
  double rockingTolerance = 0.05;
  // A piece that tilts by less than this (degrees) before it tips is unstable.
  double minimumTippingAngle = 10.0;
  double sitterForce = 1000.0; // N, on the seat's centre
  double topEdgeForce = 500.0; // N, on the midpoints and corners of a top's edges
  // A seat (of a chair, bench, stool or sofa, or a model of no category) is
  // the largest horizontal board whose top lies above this fraction of the
  // model's height; a top the highest horizontal board of at least a quarter
  // of the largest one's area.
  double seatHeightFraction = 0.25;
  // A metal member thicker than this (mm) is made of tube, not solid bar,
  // even where it is drawn solid.
  double solidBarLimit = 16.0;
  // Plan the assembly order too (Assembly.h).
  bool assembly = true;
  // Nodes the exact bar packing may visit per group before it keeps the best found.
  int packingNodes = 200000;
};

// Plans an analysed, formed model (its parts' materials set). Warnings name
// over-size parts, parts without stock and load cases that tip it.
Status planWorkshop(const Model& model,
  const Catalogue& catalogue,
  const WorkshopOptions& options,
  WorkshopPlan& plan,
  Warnings& warnings,
  const ProgressCallback& progress = ProgressCallback());

// The least number of bins of `capacity` that hold `items` (each at most the
// capacity), and the bins (item indices); `optimal` when proven least.
// Exposed for tests.
int packBins(const std::vector<double>& items, double capacity, int nodeLimit,
  std::vector<std::vector<int>>& bins, bool& optimal);

// Volume and centroid of a closed triangle mesh (divergence theorem), model
// units; the volume's sign follows the faces' orientation.
void meshVolumeAndCentroid(const Part& part, double& volume, Eigen::Vector3d& centroid);

// The cutting diagrams of a plan as SVG (one file: every sheet, then every
// bar), PDF (a page per sheet, then the bars) and PNG (as the SVG), each
// part labelled NN_name as its file in the package's parts/ folder. Either path
// may be empty. `names` are the parts' names.
Status drawCuttingDiagrams(const WorkshopPlan& plan,
  const std::vector<std::string>& names,
  const std::string& svgPath,
  const std::string& pdfPath,
  const std::string& pngPath = std::string());

// The assembly instructions as a PDF: a first page with `title` and the
// exploded view (a PNG, where given), then a page per step with its picture
// (a PNG, where given) and its text.
Status drawAssemblyInstructions(const std::string& title,
  const std::string& explodedPng,
  const std::vector<std::string>& stepTexts,
  const std::vector<std::string>& stepPngs,
  const std::string& pdfPath);

// Part drawings: a page per distinct part (a row of the cut list: identical
// parts drawn once, their count said), in the part's own frame (its length
// along x, its width along y, its thickness along z, from the corner of its
// box: the reference faces): the top view (length by width), the side view
// (length by thickness) and the end view (thickness by width), each the
// part's feature edges (where its faces meet at more than 20 degrees: the
// outline, the mortises, holes and tenons cut into it) projected, with the
// overall dimensions, and every joint on the part marked and listed with
// its position from the reference faces (a tenon's or mortise's centre and
// size, a dowel hole's centre). In millimetres (`millimetresPerUnit`). PDF
// (a page per part) and, where `svgFolder` is given, one SVG per part there
// (NN_name.svg, NN the first part's number), and one PNG per part in
// `pngFolder` where given; the SVG files written go to `svgFiles`.
Status drawPartDrawings(const Model& model,
  double millimetresPerUnit,
  const std::string& pdfPath,
  const std::string& svgFolder,
  std::vector<std::string>& svgFiles,
  const std::string& pngFolder = std::string());

} // namespace mesh2fab
