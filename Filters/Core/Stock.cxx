#include "Stock.h"

#include "StockDefault.h"

#include "Geometry.h"
#include "MeshIndex.h"

#include <Eigen/Geometry>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

namespace mesh2fab
{

const StockForm* StockTable::formFor(Material material, double t, double w, bool chosen) const
{
  for (const StockForm& form : this->forms)
  {
    if (form.material == material && ((form.structural && form.reform) || !chosen) && form.admits(t, w))
    {
      return &form;
    }
  }
  return nullptr;
}

void StockTable::nearest(
  Material material, double t, double w, double& nt, double& nw, const StockForm** chosen, bool solid) const
{
  nt = t;
  nw = w;
  if (chosen)
  {
    *chosen = nullptr;
  }
  double best = std::numeric_limits<double>::infinity();
  auto clamp = [](double v, const double range[2])
  { return std::max(range[0], std::min(range[1], v)); };
  for (const StockForm& form : this->forms)
  {
    if (form.material != material || !form.structural || !(form.reform || solid))
    {
      continue;
    }
    double ct = clamp(t, form.thickness), cw = clamp(w, form.width);
    if (cw > form.maximumAspect * ct)
    {
      // Meet the aspect halfway (in logs), then within the ranges again.
      const double excess = std::sqrt(cw / (form.maximumAspect * ct));
      ct = clamp(ct * excess, form.thickness);
      cw = std::max(form.width[0], std::min(cw / excess, form.maximumAspect * ct));
      ct = std::max(ct, std::min(form.thickness[1], cw / form.maximumAspect));
      if (!form.admits(std::min(ct, cw), std::max(ct, cw)))
      {
        continue; // no section of this form near
      }
    }
    const double a = ct > 0.0 && t > 0.0 ? std::log(ct / t) : 0.0;
    const double b = cw > 0.0 && w > 0.0 ? std::log(cw / w) : 0.0;
    const double cost = a * a + b * b;
    if (cost < best)
    {
      best = cost;
      nt = std::min(ct, cw);
      nw = std::max(ct, cw);
      if (chosen)
      {
        *chosen = &form;
      }
    }
  }
}

Status parseStockTable(const std::string& jsonText, const std::string& fileName, StockTable& table)
{
  auto fail = [&](const std::string& what)
  { return Status::error("stock table '" + fileName + "': " + what); };
  table = StockTable();
  nlohmann::json root;
  try
  {
    root = nlohmann::json::parse(jsonText, nullptr, true, false);
  }
  catch (const nlohmann::json::exception& e)
  {
    return fail(std::string("not valid JSON: ") + e.what());
  }
  if (!root.is_object() || !root.contains("materials") || !root["materials"].is_object())
  {
    return fail("needs an object \"materials\" from \"wood\" and \"metal\" to lists of forms");
  }
  if (root.contains("units") && root["units"] != "mm")
  {
    return fail("\"units\" must be \"mm\"");
  }
  for (const auto& [name, forms] : root["materials"].items())
  {
    Material material;
    if (!parseMaterial(name, material) || material == Material::Unknown)
    {
      return fail("unknown material '" + name + "' (wood or metal)");
    }
    if (!forms.is_array())
    {
      return fail("\"" + name + "\" must be a list of forms");
    }
    for (std::size_t k = 0; k < forms.size(); ++k)
    {
      const auto& f = forms[k];
      const std::string where = name + " form " + std::to_string(k + 1);
      if (!f.is_object() || !f.contains("form") || !f["form"].is_string())
      {
        return fail(where + ": needs a \"form\" name");
      }
      StockForm form;
      form.material = material;
      form.name = f["form"].get<std::string>();
      for (const char* key : { "thickness", "width" })
      {
        if (!f.contains(key) || !f[key].is_array() || f[key].size() != 2 || !f[key][0].is_number() ||
          !f[key][1].is_number())
        {
          return fail(where + " ('" + form.name + "'): \"" + key + "\" must be [min, max] in mm");
        }
        double* range = std::string(key) == "thickness" ? form.thickness : form.width;
        range[0] = f[key][0].get<double>();
        range[1] = f[key][1].get<double>();
        if (!std::isfinite(range[0]) || !std::isfinite(range[1]) || !(range[0] > 0.0) ||
          range[1] < range[0])
        {
          return fail(where + " ('" + form.name + "'): \"" + key +
            "\" must be 0 < min <= max, finite");
        }
      }
      for (const char* key : { "structural", "reform" })
      {
        if (f.contains(key))
        {
          if (!f[key].is_boolean())
          {
            return fail(where + " ('" + form.name + "'): \"" + key + "\" must be true or false");
          }
          (std::string(key) == "reform" ? form.reform : form.structural) = f[key].get<bool>();
        }
      }
      if (f.contains("maximum_aspect"))
      {
        if (!f["maximum_aspect"].is_number() || !(f["maximum_aspect"].get<double>() >= 1.0))
        {
          return fail(where + " ('" + form.name + "'): \"maximum_aspect\" must be a number of at least 1");
        }
        form.maximumAspect = f["maximum_aspect"].get<double>();
      }
      table.forms.push_back(form);
    }
  }
  for (Material m : { Material::Wood, Material::Metal })
  {
    if (std::none_of(
          table.forms.begin(), table.forms.end(), [m](const StockForm& f) { return f.material == m; }))
    {
      return fail(std::string("no form of ") + materialName(m));
    }
  }
  return Status::success();
}

Status readStockTable(const std::string& path, StockTable& table)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    return Status::error("cannot read the stock table '" + path + "'");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parseStockTable(text.str(), path, table);
}

const StockTable& defaultStockTable()
{
  static const StockTable table = []
  {
    StockTable t;
    const Status status = parseStockTable(defaultStockJson, "Data/stock.json", t);
    (void)status; // the compiled-in table is checked by the unit tests
    return t;
  }();
  return table;
}

namespace
{
// The diameter of a tube or rod bent in space. Its voted thickness t is a
// solid rod's diameter d (the volume V is then a quarter of the area A times
// t) or a hollow tube's wall w (V about half of A w). A vote far below what
// the volume implies (V over A t above 3/4: the rays met some thin feature)
// gives way to 4 V / A, a rod's diameter. For a hollow tube, a line along the
// normal through a point of the outer wall meets the tube again at w, d - w
// and d, through a point of the inner wall at w, d - 2w and d - w: the third
// hits of the outer points, the larger part of the surface, are the diameter.
double bentDiameter(const Part& part)
{
  const double wall = part.thickness;
  const double area = surfaceArea(part.vertices, part.faces);
  double volume = 0.0;
  for (Eigen::Index f = 0; f < part.faces.rows(); ++f)
  {
    volume += part.vertices.row(part.faces(f, 0))
                .dot(part.vertices.row(part.faces(f, 1)).cross(part.vertices.row(part.faces(f, 2))));
  }
  volume = std::abs(volume) / 6.0;
  if (!(wall > 0.0) || !(area > 0.0) || volume < 0.375 * area * wall)
  {
    return wall;
  }
  if (volume > 0.75 * area * wall)
  {
    return 4.0 * volume / area;
  }
  const MeshIndex index(part.vertices, part.faces);
  std::mt19937_64 generator(7);
  const auto samples = sampleSurface(part.vertices, part.faces, 160, generator);
  const double minimum = 0.25 * wall;
  std::vector<double> third;
  for (const auto& sample : samples)
  {
    const Eigen::Vector3d n = triangleNormal(part.vertices, part.faces, sample.face);
    if (n.squaredNorm() == 0.0)
    {
      continue;
    }
    double from = minimum, hit = 0.0;
    int hits = 0;
    for (; hits < 3 && index.nearestHitAlongLine(sample.position, n, sample.face, from, hit); ++hits)
    {
      from = hit + minimum;
    }
    if (hits == 3 && hit <= part.box.extent[1])
    {
      third.push_back(hit);
    }
  }
  if (third.size() < samples.size() / 4)
  {
    return wall;
  }
  const std::size_t k = (3 * third.size()) / 4;
  std::nth_element(third.begin(), third.begin() + static_cast<std::ptrdiff_t>(k), third.end());
  return third[k];
}
} // namespace

double sheetForSpan(double spanMm)
{
  if (!(spanMm > 0.0))
  {
    return 0.0;
  }
  constexpr double load = 1000.0;      // N
  constexpr double modulus = 200000.0; // N/mm2
  constexpr double poisson = 0.3;
  constexpr double alpha = 0.0116;
  constexpr double sagPerSpan = 0.01;
  // alpha P a^2 12 (1 - nu^2) / (E t^3) <= a / 100
  const double cube = alpha * load * spanMm * 12.0 * (1.0 - poisson * poisson) / (modulus * sagPerSpan);
  return std::ceil(2.0 * std::cbrt(cube)) / 2.0;
}

void partSection(const Part& part, double millimetresPerUnit, double& t, double& w)
{
  if (part.shapeClass == ShapeClass::Curvilinear)
  {
    // A frame bent in one plane: its depth is the tube's diameter. Bent in
    // space: the diameter of its rod or tube (bentDiameter).
    const double d = part.box.extent[2] > 0.25 * part.box.extent[1] && part.thickness > 0.0
      ? bentDiameter(part)
      : part.box.extent[2];
    t = w = d * millimetresPerUnit;
    return;
  }
  // A shell (a moulded seat, a bent plywood back) or a frame that is not
  // flat: its box is deep, the stock it is made of is as thick as its wall.
  const bool shell = part.shapeClass != ShapeClass::Linear && part.thickness > 0.0 &&
    part.thickness < 0.5 * part.box.extent[2];
  t = (shell ? part.thickness : part.box.extent[2]) * millimetresPerUnit;
  w = part.box.extent[1] * millimetresPerUnit;
}

double detectMillimetresPerUnit(double modelDiagonal)
{
  if (!(modelDiagonal > 0.0) || modelDiagonal <= 15.0)
  {
    return 1000.0;
  }
  return modelDiagonal <= 600.0 ? 10.0 : 1.0;
}

bool parseUnits(const std::string& text, double& millimetresPerUnit)
{
  std::string t = text;
  std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return std::tolower(c); });
  if (t == "auto" || t.empty())
  {
    millimetresPerUnit = 0.0;
  }
  else if (t == "m")
  {
    millimetresPerUnit = 1000.0;
  }
  else if (t == "cm")
  {
    millimetresPerUnit = 10.0;
  }
  else if (t == "mm")
  {
    millimetresPerUnit = 1.0;
  }
  else if (t == "in" || t == "inch")
  {
    millimetresPerUnit = 25.4;
  }
  else
  {
    return false;
  }
  return true;
}

} // namespace mesh2fab
