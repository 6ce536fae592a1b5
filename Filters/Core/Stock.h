// Stock: the sections of wood and metal a maker can buy, and the units a
// model is drawn in.
//
// A stock table lists, per material, forms (board, post, rail; sheet, flat bar,
// tube or rod, rectangular tube) each with a range of thickness t and width w
// in millimetres. A part's section is (t, w): the two smaller sides of its box,
// t <= w (for a tube bent in one plane, t = w = the depth of its box, the
// tube's diameter; bent in space, the diameter of its rod or tube, from its
// voted thickness, volume and area, and for a hollow tube (which votes its
// wall) from lines across it; for a shell whose
// voted thickness is under half its box's depth, t is that thickness).
// A section is within stock when some form of the material admits it. The
// project's table is Data/stock.json (compiled in as the default); a user may
// give their own file of the same form.
#pragma once

#include "Model.h"
#include "Status.h"

#include <limits>
#include <string>
#include <vector>

namespace mesh2fab
{

struct StockForm
{
  Material material = Material::Unknown;
  std::string name;
  double thickness[2] = { 0.0, 0.0 }; // mm, [min, max]
  double width[2] = { 0.0, 0.0 };     // mm, [min, max]
  // False for stock that holds parts together but carries no load as a
  // member (dowels): reform does not give a replaced member its section.
  bool structural = true;
  // False for stock a solid part of its size is made of but no replaced
  // member is given (steel plate, glued laminated blocks: a board reformed to
  // metal becomes sheet, not a slab): reform does not choose its section.
  bool reform = true;
  // The largest width over thickness the form comes in (a round tube is
  // round; hollow sections stop at some 6 to 1), or infinity.
  double maximumAspect = std::numeric_limits<double>::infinity();

  bool admits(double t, double w) const
  {
    // A part placed at a range's end measures it within rounding.
    constexpr double slack = 1e-9;
    return t >= this->thickness[0] * (1.0 - slack) && t <= this->thickness[1] * (1.0 + slack) &&
      w >= this->width[0] * (1.0 - slack) && w <= this->width[1] * (1.0 + slack) &&
      w <= this->maximumAspect * t * (1.0 + slack);
  }
};

struct StockTable
{
  std::vector<StockForm> forms;

  // The first form of `material` that admits the section (t <= w, mm), or
  // null; only the forms reform may choose (structural, and for replaced
  // members) when asked.
  const StockForm* formFor(Material material, double t, double w, bool chosen = false) const;
  // The admissible section of a form reform may choose of `material` closest to
  // (t, w) in relative terms (log ratios), with its form; (t, w) itself when
  // it is within stock.
  // With `solid`, the forms of solid parts (plate, glued blocks) too.
  void nearest(Material material, double t, double w, double& nt, double& nw,
    const StockForm** form = nullptr, bool solid = false) const;
};

// Parses a stock table (the form of Data/stock.json); `fileName` names it in errors.
Status parseStockTable(const std::string& jsonText, const std::string& fileName, StockTable& table);
// Reads a stock table file.
Status readStockTable(const std::string& path, StockTable& table);
// The project's table (Data/stock.json, compiled in).
const StockTable& defaultStockTable();

// The thinnest flat steel sheet, in millimetres, that carries a sitter
// (1000 N at its centre, the workshop's load case) across a span of `spanMm`
// millimetres, held at its edges, sagging at most a hundredth of the span:
// the square plate simply supported on its edges under a central load,
// w = 0.0116 P a^2 / D with D = E t^3 / (12 (1 - nu^2)), E = 200 GPa and
// nu = 0.3 (Timoshenko and Woinowsky-Krieger, table 23), rounded up to half
// a millimetre. 3.5 mm across a 450 mm seat; 0 for no span.
double sheetForSpan(double spanMm);

// A part's section in millimetres (t <= w), as defined above.
void partSection(const Part& part, double millimetresPerUnit, double& t, double& w);

// Millimetres per model unit guessed from the size of a furniture model: its
// box diagonal (in model units) is some 0.3 to 4 m, so a diagonal up to 15 is
// taken for metres (1000), up to 600 for centimetres (10), beyond for
// millimetres (1). Inches cannot be told from centimetres by size: give them.
double detectMillimetresPerUnit(double modelDiagonal);
// Parses "m", "cm", "mm", "in" or "auto" (0: detect) into millimetres per unit.
bool parseUnits(const std::string& text, double& millimetresPerUnit);

} // namespace mesh2fab
