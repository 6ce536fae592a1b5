// Models built for the tests, with known answers.
#pragma once

#include "Furniture.h"
#include "Model.h"
#include "Primitives.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <string>
#include <vector>

namespace mesh2fab
{
namespace testing
{

// A part named `name` with the given mesh.
Part makePart(const std::string& name, const TriangleMesh& mesh);

// An axis-aligned box part from `lo` to `hi` of `material`.
Part boxPart(const std::string& name,
  const Eigen::Vector3d& lo,
  const Eigen::Vector3d& hi,
  Material material = Material::Wood);

// Two parts analysed, their one contact tagged `type`.
Model joined(Part a, Part b, const std::string& type);

// A random rotation from the given seed (uniform over rotations).
Eigen::Matrix3d randomRotation(unsigned seed);

// A table of five boxes: a 1.0 x 0.6 x 0.03 top whose underside is at z = 0.7,
// and four 0.05 x 0.05 x 0.7 legs under its corners, inset by 0.05.
// Parts 0..3 are the legs, part 4 the top.
Model makeFiveBoxTable();

// Analysed generated models: `perKind` of each category and style listed,
// seeds counting up from firstSeed.
std::vector<Model> generatedModels(std::uint64_t firstSeed,
  int perKind,
  const std::vector<FurnitureCategory>& categories = { FurnitureCategory::Chair,
    FurnitureCategory::Table,
    FurnitureCategory::Bed,
    FurnitureCategory::Cabinet },
  const std::vector<FurnitureStyle>& styles = { FurnitureStyle::Wood,
    FurnitureStyle::Metal,
    FurnitureStyle::Mixed });

} // namespace testing
} // namespace mesh2fab
