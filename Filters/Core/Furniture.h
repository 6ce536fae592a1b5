// A procedural source of tagged furniture: the example database of Mesh2Fab.
//
// Models are built the way furniture is built (DESIGN.md, "Furniture facts"):
// wooden parts are straight boards, legs, rails and panels of real stock
// sizes meeting at right angles and joined by mortise and tenon, dowels,
// dovetails, half laps or screws; metal parts are thin round tubes, rods,
// bent frames and sheet, meeting at free angles, welded, riveted or bolted;
// wood meets metal with screws, bolts or brackets. Dimensions are drawn from
// real ranges by the seed, in metres, z up, the front of the piece towards -y.
//
// Every part is a closed, outward-oriented triangle mesh with its material;
// every pair of parts that touch is listed as a contact with its joint tag
// (Joints.h), and parts that do not touch are kept well apart, so that part
// analysis recovers exactly the tagged contact graph.
#pragma once

#include "Model.h"
#include "Status.h"

#include <cstdint>
#include <string>
#include <vector>

namespace mesh2fab
{

enum class FurnitureCategory : int
{
  Chair = 0,
  Table,
  Bed,
  Cabinet,
};

enum class FurnitureStyle : int
{
  Wood = 0, // all wooden parts
  Metal,    // all metal parts
  Mixed,    // a metal frame with wooden seats, tops, boards or slats
};

// "chair", "table", "bed", "cabinet"; "wood", "metal", "mixed".
const char* categoryName(FurnitureCategory category);
const char* styleName(FurnitureStyle style);
bool parseCategory(const std::string& text, FurnitureCategory& category);
bool parseStyle(const std::string& text, FurnitureStyle& style);

struct FurnitureOptions
{
  FurnitureCategory category = FurnitureCategory::Chair;
  FurnitureStyle style = FurnitureStyle::Wood;
  // Chooses the design within the category and style, and every dimension.
  std::uint64_t seed = 1;
  // Sides around a round tube or rod; arcs of a bend get as many segments
  // as make each about 15 degrees.
  int tubeSegments = 20;
};

// Builds one tagged model (parts with names, materials and meshes; contacts with
// joint tags; the category). Its `analysed` flag is false: run part analysis.
Status generateFurniture(const FurnitureOptions& options, Model& model);

// One entry of a database recipe.
struct FurnitureRecipe
{
  FurnitureCategory category;
  FurnitureStyle style;
  std::uint64_t seed;
};

// The paper's mix (section 5): 83 chairs, 32 tables, 19 beds and 18 cabinets,
// wooden, metal and mixed, each seeded from `seed`. `scale` multiplies every
// count (10 and 100 for the scale benchmarks).
std::vector<FurnitureRecipe> defaultDatabaseRecipe(std::uint64_t seed = 2014, int scale = 1);

} // namespace mesh2fab
