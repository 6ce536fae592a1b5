// Models for the benchmarks, with a controlled triangle count.
#pragma once

#include "Model.h"

namespace mesh2fab
{
namespace benchmark
{

// A 27-part armchair (z up, metres): seat, 4 round legs, 4 aprons, 4 round
// stretchers, 2 round back posts, top and bottom back rails, 6 back slats, 2 arm
// posts and 2 arm rests. Round parts have `segments` sides; every part is then
// subdivided `levels` times (boxes enough more that all parts have about as many
// triangles).
Model makeArmchair(int segments, int levels);

} // namespace benchmark
} // namespace mesh2fab
