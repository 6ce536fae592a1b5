#include "Stock.h"

#include "StockDefault.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>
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

void partSection(const Part& part, double millimetresPerUnit, double& t, double& w)
{
  if (part.shapeClass == ShapeClass::Curvilinear)
  {
    // A frame bent in one plane: its depth is the tube's diameter. Bent in
    // space: the voted thickness (of a solid rod; a hollow tube votes its wall).
    const double d = part.box.extent[2] <= 0.25 * part.box.extent[1] || !(part.thickness > 0.0)
      ? part.box.extent[2]
      : part.thickness;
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
