#include "Model.h"

#include <algorithm>
#include <cctype>
#include <cstdio>

namespace mesh2fab
{

const char* materialName(Material material)
{
  switch (material)
  {
    case Material::Wood:
      return "wood";
    case Material::Metal:
      return "metal";
    case Material::Unknown:
      break;
  }
  return "unknown";
}

bool parseMaterial(const std::string& text, Material& material)
{
  std::string lower(text);
  std::transform(lower.begin(),
    lower.end(),
    lower.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower == "wood")
  {
    material = Material::Wood;
    return true;
  }
  if (lower == "metal")
  {
    material = Material::Metal;
    return true;
  }
  if (lower == "unknown")
  {
    material = Material::Unknown;
    return true;
  }
  return false;
}

const char* shapeClassName(ShapeClass shapeClass)
{
  switch (shapeClass)
  {
    case ShapeClass::Linear:
      return "linear";
    case ShapeClass::Curvilinear:
      return "curvilinear";
    case ShapeClass::Planar:
      return "planar";
    case ShapeClass::Other:
      break;
  }
  return "other";
}

std::size_t Model::numberOfTriangles() const
{
  std::size_t n = 0;
  for (const auto& part : this->parts)
  {
    n += static_cast<std::size_t>(part.faces.rows());
  }
  return n;
}

std::string decimals(double v, int digits)
{
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", digits, v);
  return text;
}

} // namespace mesh2fab
