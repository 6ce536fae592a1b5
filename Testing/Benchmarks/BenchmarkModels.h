// Models for the benchmarks, with a controlled triangle count.
#pragma once

#include "Model.h"

#include <cstddef>
#include <vector>

namespace mesh2fab
{
namespace benchmark
{

// The models of the default database (defaultDatabaseRecipe(2014, scale)),
// generated and analysed; the first `limit` only when limit > 0.
std::vector<Model> defaultDatabaseModels(int scale = 1, std::size_t limit = 0);

// A 27-part armchair (z up, metres): seat, 4 round legs, 4 aprons, 4 round
// stretchers, 2 round back posts, top and bottom back rails, 6 back slats, 2 arm
// posts and 2 arm rests. Round parts have `segments` sides; every part is then
// subdivided `levels` times (boxes enough more that all parts have about as many
// triangles).
// With armLean > 0 the arm posts lean back by that many degrees (they then
// meet the arm rests at 90 - armLean degrees).
Model makeArmchair(int segments, int levels, double armLean = 0.0);

// A chair of 12 boxes, z up, front towards -y, shifted by `offset` along x:
// four legs, four seat rails on them, a seat board, and two back posts
// `postLength` long standing on the side rails, leaning back so that they meet
// them at `postAngle` degrees, joined at the top by a rail. Parts, in order:
// leg_0..3, left_rail, right_rail, front_rail, back_rail, seat, left_post,
// right_post, top_rail. Appended to `model`; materials are left unknown.
void addLeaningChair(Model& model, double postAngle, double postLength = 0.5, double offset = 0.0);

} // namespace benchmark
} // namespace mesh2fab
