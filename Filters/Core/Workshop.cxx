#include "Workshop.h"

#include "AngleOptimization.h"
#include "Stock.h"
#include "WorkshopDefault.h"

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <numeric>
#include <sstream>

namespace mesh2fab
{

namespace
{

constexpr double gravity = 9.81; // m/s2
constexpr double pi = 3.14159265358979323846;

std::string formatNumber(double v)
{
  std::ostringstream s;
  if (std::abs(v - std::round(v)) < 1e-6)
  {
    s << static_cast<long long>(std::llround(v));
  }
  else
  {
    s.precision(3);
    s << std::defaultfloat << v;
  }
  return s.str();
}

int materialIndex(Material m)
{
  return std::clamp(static_cast<int>(m), 0, 2);
}

} // namespace

const char* profileName(Profile profile)
{
  switch (profile)
  {
    case Profile::Rectangle:
      return "rectangle";
    case Profile::Round:
      return "round";
    case Profile::RoundTube:
      return "round tube";
    case Profile::RectangularTube:
      return "rectangular tube";
  }
  return "rectangle";
}

const char* stockKindName(StockKind kind)
{
  switch (kind)
  {
    case StockKind::Sheet:
      return "sheet";
    case StockKind::Length:
      return "length";
    case StockKind::Block:
      return "block";
    case StockKind::None:
      return "none";
  }
  return "none";
}

double CatalogueLength::sectionArea(const CatalogueSection& s) const
{
  switch (this->profile)
  {
    case Profile::Rectangle:
      return s.t * s.w;
    case Profile::Round:
      return pi * 0.25 * s.t * s.t;
    case Profile::RoundTube:
    {
      const double inner = std::max(0.0, s.t - 2.0 * s.wall);
      return pi * 0.25 * (s.t * s.t - inner * inner);
    }
    case Profile::RectangularTube:
    {
      const double it = std::max(0.0, s.t - 2.0 * s.wall), iw = std::max(0.0, s.w - 2.0 * s.wall);
      return s.t * s.w - it * iw;
    }
  }
  return s.t * s.w;
}

//------------------------------------------------------------------------------
// The catalogue
Status parseCatalogue(const std::string& jsonText, const std::string& fileName, Catalogue& catalogue)
{
  nlohmann::json j;
  try
  {
    j = nlohmann::json::parse(jsonText);
  }
  catch (const std::exception& e)
  {
    return Status::error("the catalogue '" + fileName + "' is not JSON: " + e.what());
  }
  Catalogue c;
  auto bad = [&](const std::string& what)
  { return Status::error("the catalogue '" + fileName + "': " + what); };
  if (!j.is_object() || !j.contains("sheets") || !j.contains("lengths") || !j["sheets"].is_array() ||
    !j["lengths"].is_array())
  {
    return bad("it needs the arrays \"sheets\" and \"lengths\"");
  }
  try
  {
    c.currency = j.value("currency", std::string("EUR"));
    for (const char* key : { "kerf", "trim" })
    {
      if (!j.contains(key))
      {
        continue;
      }
      if (!j[key].is_object())
      {
        return bad(std::string("\"") + key + "\" is not an object of materials");
      }
      for (auto it = j[key].begin(); it != j[key].end(); ++it)
      {
        Material m;
        if (!parseMaterial(it.key(), m) || m == Material::Unknown || !it.value().is_number() ||
          !(it.value().get<double>() >= 0.0))
        {
          return bad(std::string("\"") + key + "\" has a bad entry '" + it.key() + "'");
        }
        (std::string(key) == "kerf" ? c.kerf : c.trim)[materialIndex(m)] = it.value().get<double>();
      }
    }
    auto readPrice = [&](const nlohmann::json& e, const std::string& name, double& density,
                       double& perM3, double& perKg) -> Status
    {
      density = e.value("density", 0.0);
      perM3 = e.value("price_per_m3", 0.0);
      perKg = e.value("price_per_kg", 0.0);
      if (!(density > 0.0) || !std::isfinite(density))
      {
        return bad("'" + name + "' needs a density (kg/m3) above 0");
      }
      if (!(perM3 >= 0.0) || !(perKg >= 0.0) || (perM3 > 0.0 && perKg > 0.0))
      {
        return bad("'" + name + "' needs one price: price_per_m3 or price_per_kg, not negative");
      }
      return Status::success();
    };
    auto readMaterial = [&](const nlohmann::json& e, const std::string& name, Material& m) -> Status
    {
      if (!e.contains("material") || !e["material"].is_string() ||
        !parseMaterial(e["material"].get<std::string>(), m) || m == Material::Unknown)
      {
        return bad("'" + name + "' needs a material, wood or metal");
      }
      return Status::success();
    };
    for (const auto& e : j["sheets"])
    {
      CatalogueSheet s;
      s.name = e.value("name", std::string());
      if (s.name.empty())
      {
        return bad("a sheet has no name");
      }
      if (Status st = readMaterial(e, s.name, s.material); !st)
      {
        return st;
      }
      if (Status st = readPrice(e, s.name, s.density, s.pricePerM3, s.pricePerKg); !st)
      {
        return st;
      }
      s.isDefault = e.value("default", false);
      s.grain = e.value("grain", false);
      for (const auto& size : e.at("sizes"))
      {
        if (!size.is_array() || size.size() != 2 || !(size[0].get<double>() > 0.0) ||
          !(size[1].get<double>() > 0.0))
        {
          return bad("'" + s.name + "' has a size that is not [length, width] above 0");
        }
        const double a = size[0].get<double>(), b = size[1].get<double>();
        s.sizes.emplace_back(std::max(a, b), std::min(a, b));
      }
      for (const auto& t : e.at("thicknesses"))
      {
        if (!(t.get<double>() > 0.0))
        {
          return bad("'" + s.name + "' has a thickness that is not above 0");
        }
        s.thicknesses.push_back(t.get<double>());
      }
      if (s.sizes.empty() || s.thicknesses.empty())
      {
        return bad("'" + s.name + "' needs sizes and thicknesses");
      }
      std::sort(s.thicknesses.begin(), s.thicknesses.end());
      c.sheets.push_back(std::move(s));
    }
    for (const auto& e : j["lengths"])
    {
      CatalogueLength l;
      l.name = e.value("name", std::string());
      if (l.name.empty())
      {
        return bad("a length has no name");
      }
      if (Status st = readMaterial(e, l.name, l.material); !st)
      {
        return st;
      }
      if (Status st = readPrice(e, l.name, l.density, l.pricePerM3, l.pricePerKg); !st)
      {
        return st;
      }
      l.isDefault = e.value("default", false);
      const std::string profile = e.value("profile", std::string("rectangle"));
      std::size_t want = 0;
      if (profile == "rectangle")
      {
        l.profile = Profile::Rectangle;
        want = 2;
      }
      else if (profile == "round")
      {
        l.profile = Profile::Round;
        want = 1;
      }
      else if (profile == "round tube")
      {
        l.profile = Profile::RoundTube;
        want = 2;
      }
      else if (profile == "rectangular tube")
      {
        l.profile = Profile::RectangularTube;
        want = 3;
      }
      else
      {
        return bad("'" + l.name + "' has the unknown profile '" + profile +
          "' (rectangle, round, round tube, rectangular tube)");
      }
      for (const auto& v : e.at("lengths"))
      {
        if (!(v.get<double>() > 0.0))
        {
          return bad("'" + l.name + "' has a stock length that is not above 0");
        }
        l.lengths.push_back(v.get<double>());
      }
      for (const auto& v : e.at("sections"))
      {
        if (!v.is_array() || v.size() != want)
        {
          return bad("'" + l.name + "' has a section without the " + std::to_string(want) +
            " sizes of a " + profile);
        }
        std::vector<double> n;
        for (const auto& x : v)
        {
          n.push_back(x.get<double>());
          if (!(n.back() > 0.0))
          {
            return bad("'" + l.name + "' has a section size that is not above 0");
          }
        }
        CatalogueSection s;
        switch (l.profile)
        {
          case Profile::Rectangle:
            s.t = std::min(n[0], n[1]);
            s.w = std::max(n[0], n[1]);
            break;
          case Profile::Round:
            s.t = s.w = n[0];
            break;
          case Profile::RoundTube:
            s.t = s.w = n[0];
            s.wall = n[1];
            break;
          case Profile::RectangularTube:
            s.t = std::min(n[0], n[1]);
            s.w = std::max(n[0], n[1]);
            s.wall = n[2];
            break;
        }
        if (s.wall > 0.0 && 2.0 * s.wall >= s.t)
        {
          return bad("'" + l.name + "' has a tube whose wall fills it");
        }
        l.sections.push_back(s);
      }
      if (l.lengths.empty() || l.sections.empty())
      {
        return bad("'" + l.name + "' needs lengths and sections");
      }
      std::sort(l.lengths.begin(), l.lengths.end());
      c.lengths.push_back(std::move(l));
    }
  }
  catch (const std::exception& e)
  {
    return bad(std::string("a value has the wrong type (") + e.what() + ")");
  }
  catalogue = std::move(c);
  return Status::success();
}

Status readCatalogue(const std::string& path, Catalogue& catalogue)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    return Status::error("cannot read the catalogue '" + path + "'");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parseCatalogue(text.str(), path, catalogue);
}

const Catalogue& defaultCatalogue()
{
  static const Catalogue catalogue = []
  {
    Catalogue c;
    const Status status = parseCatalogue(defaultCatalogueJson, "Data/workshop.json", c);
    (void)status; // the compiled-in catalogue is checked by the unit tests
    return c;
  }();
  return catalogue;
}

//------------------------------------------------------------------------------
void meshVolumeAndCentroid(const Part& part, double& volume, Eigen::Vector3d& centroid)
{
  volume = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (Eigen::Index f = 0; f < part.faces.rows(); ++f)
  {
    const Eigen::Vector3d a = part.vertices.row(part.faces(f, 0)).transpose();
    const Eigen::Vector3d b = part.vertices.row(part.faces(f, 1)).transpose();
    const Eigen::Vector3d c = part.vertices.row(part.faces(f, 2)).transpose();
    const double v = a.dot(b.cross(c)) / 6.0; // the tetrahedron with the origin
    volume += v;
    moment += v * (a + b + c) / 4.0;
  }
  centroid = std::abs(volume) > 0.0 ? Eigen::Vector3d(moment / volume) : part.box.center;
}

//------------------------------------------------------------------------------
// One-dimensional bin packing
int packBins(const std::vector<double>& items, double capacity, int nodeLimit,
  std::vector<std::vector<int>>& bins, bool& optimal)
{
  bins.clear();
  optimal = true;
  const int n = static_cast<int>(items.size());
  if (n == 0)
  {
    return 0;
  }
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return items[a] > items[b]; });
  const double eps = 1e-9 * capacity;
  // First-fit decreasing: the bound to beat.
  std::vector<double> room;
  std::vector<int> assignFfd(n, -1);
  for (int k = 0; k < n; ++k)
  {
    const double s = items[order[k]];
    int b = 0;
    while (b < static_cast<int>(room.size()) && room[b] + eps < s)
    {
      ++b;
    }
    if (b == static_cast<int>(room.size()))
    {
      room.push_back(capacity);
    }
    room[b] -= s;
    assignFfd[k] = b;
  }
  int best = static_cast<int>(room.size());
  std::vector<int> bestAssign = assignFfd;
  // Lower bounds: the total over the capacity, and the items above half of it.
  const double total = std::accumulate(items.begin(), items.end(), 0.0);
  int lower = static_cast<int>(std::ceil(total / capacity - 1e-9));
  lower = std::max(lower, static_cast<int>(std::count_if(
                            items.begin(), items.end(), [&](double s) { return s > 0.5 * capacity + eps; })));
  if (best > lower)
  {
    // Depth-first search over the items in decreasing order: each into an
    // open bin it fits (bins of equal room tried once) or a new one.
    std::vector<double> suffix(n + 1, 0.0);
    for (int k = n - 1; k >= 0; --k)
    {
      suffix[k] = suffix[k + 1] + items[order[k]];
    }
    std::vector<double> open;
    std::vector<int> assign(n, -1);
    long nodes = 0;
    bool exhausted = false;
    std::function<void(int)> search = [&](int k)
    {
      if (best == lower || exhausted)
      {
        return;
      }
      if (++nodes > nodeLimit)
      {
        exhausted = true;
        return;
      }
      if (k == n)
      {
        if (static_cast<int>(open.size()) < best)
        {
          best = static_cast<int>(open.size());
          bestAssign = assign;
        }
        return;
      }
      double freeRoom = 0.0;
      for (double r : open)
      {
        freeRoom += r;
      }
      const int need = static_cast<int>(open.size()) +
        std::max(0, static_cast<int>(std::ceil((suffix[k] - freeRoom) / capacity - 1e-9)));
      if (need >= best)
      {
        return;
      }
      const double s = items[order[k]];
      std::vector<double> tried;
      for (std::size_t b = 0; b < open.size(); ++b)
      {
        if (open[b] + eps < s ||
          std::any_of(tried.begin(), tried.end(), [&](double r) { return std::abs(r - open[b]) <= eps; }))
        {
          continue;
        }
        tried.push_back(open[b]);
        open[b] -= s;
        assign[k] = static_cast<int>(b);
        search(k + 1);
        open[b] += s;
      }
      if (static_cast<int>(open.size()) + 1 < best)
      {
        open.push_back(capacity - s);
        assign[k] = static_cast<int>(open.size()) - 1;
        search(k + 1);
        open.pop_back();
      }
    };
    search(0);
    optimal = best == lower || !exhausted;
  }
  bins.assign(best, {});
  for (int k = 0; k < n; ++k)
  {
    bins[bestAssign[k]].push_back(order[k]);
  }
  return best;
}

namespace
{

//------------------------------------------------------------------------------
// Guillotine packing of rectangles on sheets
struct Rect
{
  double x, y, w, h;
};

struct Placed
{
  int sheet = -1;
  double x = 0.0, y = 0.0;
  bool rotated = false;
};

// Packs pieces (w along the sheet's length, h across) with the given order,
// split rule and rotation allowance on sheets of usable size W x H; returns
// the number of sheets, or -1 when a piece fits no sheet.
int guillotinePack(const std::vector<Eigen::Vector2d>& pieces, const std::vector<int>& order, double W,
  double H, bool rotate, int splitRule, std::vector<Placed>& placed)
{
  placed.assign(pieces.size(), Placed());
  std::vector<std::vector<Rect>> free;
  const double eps = 1e-9 * std::max(W, H);
  for (int index : order)
  {
    const double pw = pieces[index][0], ph = pieces[index][1];
    int bestSheet = -1, bestFree = -1;
    bool bestRot = false;
    double bestScore = std::numeric_limits<double>::infinity();
    auto consider = [&](std::size_t s, std::size_t f, double w, double h, bool rot)
    {
      const Rect& r = free[s][f];
      if (w <= r.w + eps && h <= r.h + eps)
      {
        // Best area fit, then best short side.
        const double score = (r.w * r.h - w * h) + 1e-6 * std::min(r.w - w, r.h - h);
        if (score < bestScore)
        {
          bestScore = score;
          bestSheet = static_cast<int>(s);
          bestFree = static_cast<int>(f);
          bestRot = rot;
        }
      }
    };
    for (std::size_t s = 0; s < free.size(); ++s)
    {
      for (std::size_t f = 0; f < free[s].size(); ++f)
      {
        consider(s, f, pw, ph, false);
        if (rotate)
        {
          consider(s, f, ph, pw, true);
        }
      }
    }
    if (bestSheet < 0)
    {
      const bool fits = pw <= W + eps && ph <= H + eps;
      const bool fitsTurned = rotate && ph <= W + eps && pw <= H + eps;
      if (!fits && !fitsTurned)
      {
        return -1;
      }
      free.push_back({ Rect{ 0.0, 0.0, W, H } });
      bestSheet = static_cast<int>(free.size()) - 1;
      bestFree = 0;
      bestRot = !fits;
    }
    const Rect r = free[bestSheet][bestFree];
    const double w = bestRot ? ph : pw, h = bestRot ? pw : ph;
    placed[index] = Placed{ bestSheet, r.x, r.y, bestRot };
    free[bestSheet].erase(free[bestSheet].begin() + bestFree);
    const double leftW = r.w - w, leftH = r.h - h;
    bool horizontal; // the cut runs along the length: the strip above spans the whole free width
    switch (splitRule)
    {
      case 0: // shorter leftover axis
        horizontal = leftW <= leftH;
        break;
      case 1: // longer leftover axis
        horizontal = leftW > leftH;
        break;
      default: // the larger of the two leftover rectangles as big as it can be
        horizontal = leftH * r.w > leftW * r.h;
        break;
    }
    Rect right, top;
    if (horizontal)
    {
      right = Rect{ r.x + w, r.y, leftW, h };
      top = Rect{ r.x, r.y + h, r.w, leftH };
    }
    else
    {
      right = Rect{ r.x + w, r.y, leftW, r.h };
      top = Rect{ r.x, r.y + h, w, leftH };
    }
    for (const Rect& n : { right, top })
    {
      if (n.w > eps && n.h > eps)
      {
        free[bestSheet].push_back(n);
      }
    }
  }
  return static_cast<int>(free.size());
}

// The best of several orders and split rules: the fewest sheets, then the
// most room left on the last sheet.
int packSheets(const std::vector<Eigen::Vector2d>& pieces, double W, double H, bool rotate,
  std::vector<Placed>& best)
{
  const int n = static_cast<int>(pieces.size());
  std::vector<std::function<bool(int, int)>> orders = {
    [&](int a, int b) { return pieces[a].prod() > pieces[b].prod(); },
    [&](int a, int b) { return pieces[a].maxCoeff() > pieces[b].maxCoeff(); },
    [&](int a, int b) { return pieces[a].minCoeff() > pieces[b].minCoeff(); },
    [&](int a, int b) { return pieces[a].sum() > pieces[b].sum(); },
    [&](int a, int b) { return pieces[a][0] > pieces[b][0]; },
    [&](int a, int b) { return pieces[a][1] > pieces[b][1]; },
  };
  int bestCount = -1;
  double bestLast = -1.0;
  for (const auto& less : orders)
  {
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), less);
    for (int rule = 0; rule < 3; ++rule)
    {
      std::vector<Placed> placed;
      const int count = guillotinePack(pieces, order, W, H, rotate, rule, placed);
      if (count < 0)
      {
        return -1;
      }
      double last = 0.0; // area of parts on the last sheet (less is better)
      for (int i = 0; i < n; ++i)
      {
        if (placed[i].sheet == count - 1)
        {
          last += pieces[i].prod();
        }
      }
      if (bestCount < 0 || count < bestCount || (count == bestCount && last < bestLast))
      {
        bestCount = count;
        bestLast = last;
        best = placed;
      }
    }
  }
  return bestCount;
}

//------------------------------------------------------------------------------
// Stock for one part
bool isRound(const Part& part)
{
  // Round when no vertex lies much beyond the section's inscribed circle: a
  // rectangle's corners reach 0.71 of its width from the axis.
  if (part.vertices.rows() == 0)
  {
    return false;
  }
  const Eigen::Vector3d axis = part.box.axes.col(0);
  double rmax = 0.0;
  for (Eigen::Index v = 0; v < part.vertices.rows(); ++v)
  {
    const Eigen::Vector3d d = part.vertices.row(v).transpose() - part.box.center;
    rmax = std::max(rmax, (d - d.dot(axis) * axis).norm());
  }
  return part.box.extent[2] > 0.8 * part.box.extent[1] && rmax < 0.6 * part.box.extent[1];
}

std::string sectionText(const CatalogueLength& l, const CatalogueSection& s)
{
  switch (l.profile)
  {
    case Profile::Rectangle:
      return formatNumber(s.t) + " x " + formatNumber(s.w);
    case Profile::Round:
      return "diameter " + formatNumber(s.t);
    case Profile::RoundTube:
      return "diameter " + formatNumber(s.t) + " x " + formatNumber(s.wall);
    case Profile::RectangularTube:
      return formatNumber(s.t) + " x " + formatNumber(s.w) + " x " + formatNumber(s.wall);
  }
  return "";
}

// The length item of a material and profile, the default first.
int lengthItem(const Catalogue& c, Material m, Profile p)
{
  int found = -1;
  for (std::size_t i = 0; i < c.lengths.size(); ++i)
  {
    if (c.lengths[i].material == m && c.lengths[i].profile == p &&
      (found < 0 || (c.lengths[i].isDefault && !c.lengths[found].isDefault)))
    {
      found = static_cast<int>(i);
    }
  }
  return found;
}

// The smallest section of an item that covers (t, w) within `slack` (a
// fraction); -1 when none does.
int coveringSection(const CatalogueLength& l, double t, double w, double slack)
{
  int best = -1;
  double bestArea = std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s < l.sections.size(); ++s)
  {
    const CatalogueSection& cs = l.sections[s];
    if (cs.t >= t * (1.0 - slack) && cs.w >= w * (1.0 - slack) && cs.t * cs.w < bestArea)
    {
      bestArea = cs.t * cs.w;
      best = static_cast<int>(s);
    }
  }
  return best;
}

// The tube of the nearest outside size (in logs), then the nearest wall.
int nearestTube(const CatalogueLength& l, double t, double w, double wall)
{
  int best = -1;
  double bestCost = std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s < l.sections.size(); ++s)
  {
    const CatalogueSection& cs = l.sections[s];
    const double cost = std::abs(std::log(cs.t / t)) + std::abs(std::log(cs.w / w)) +
      0.01 * (wall > 0.0 ? std::abs(std::log(cs.wall / wall)) : 0.0);
    if (cost < bestCost)
    {
      bestCost = cost;
      best = static_cast<int>(s);
    }
  }
  return best;
}

// The sheet good and thickness of a board: among the material's sheets, the
// nearest thickness, the default sheet winning within a millimetre.
void sheetFor(const Catalogue& c, Material m, double t, int& item, int& thickness)
{
  item = thickness = -1;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < c.sheets.size(); ++i)
  {
    if (c.sheets[i].material != m)
    {
      continue;
    }
    for (std::size_t k = 0; k < c.sheets[i].thicknesses.size(); ++k)
    {
      const double d = std::abs(c.sheets[i].thicknesses[k] - t) - (c.sheets[i].isDefault ? 1.0 : 0.0);
      if (d < best)
      {
        best = d;
        item = static_cast<int>(i);
        thickness = static_cast<int>(k);
      }
    }
  }
}

std::string splitJoint(Material m, StockKind kind)
{
  if (m == Material::Metal)
  {
    return kind == StockKind::Sheet ? "a welded seam" : "a welded butt joint or a sleeve";
  }
  return kind == StockKind::Sheet ? "a splined or biscuit joint across it" : "a scarf joint";
}

void assignStock(const Part& part, const Catalogue& c, const WorkshopOptions& options, double mm, WorkshopPart& wp)
{
  double t = 0.0, w = 0.0;
  partSection(part, mm, t, w);
  const double L = part.box.extent[0] * mm;
  const Material m = part.material;
  wp.length = L;
  wp.width = w;
  wp.thickness = t;
  if (m == Material::Unknown || !(t > 0.0))
  {
    wp.kind = StockKind::None;
    wp.stock = m == Material::Unknown ? "no material" : "no section";
    return;
  }
  const bool planar = part.shapeClass == ShapeClass::Planar;
  const bool bent = part.shapeClass == ShapeClass::Curvilinear;
  // Boards (and wide flat parts) come from sheets.
  double maxSheet = 0.0;
  for (const CatalogueSheet& s : c.sheets)
  {
    if (s.material == m)
    {
      maxSheet = std::max(maxSheet, s.thicknesses.back());
    }
  }
  const bool wide = w > 150.0 && t < 0.25 * w;
  if ((planar || wide) && !bent && t <= 1.25 * maxSheet)
  {
    sheetFor(c, m, t, wp.item, wp.section);
    if (wp.item >= 0)
    {
      const CatalogueSheet& s = c.sheets[wp.item];
      wp.kind = StockKind::Sheet;
      wp.thickness = s.thicknesses[wp.section];
      wp.stock = s.name + " " + formatNumber(wp.thickness) + " mm";
      return;
    }
  }
  // Bars, posts, tubes and rods come from stock lengths.
  const bool round = isRound(part) || (bent && std::abs(t - w) < 1e-9);
  const double partWall = part.thickness * mm;
  // A mesh with a wall (its voted thickness well under its section) is drawn
  // hollow; a metal member thicker than solid bar is made of tube even when
  // drawn solid.
  const bool drawnHollow = partWall > 0.0 && partWall < 0.35 * t;
  const bool hollow = m == Material::Metal && (drawnHollow || t > options.solidBarLimit);
  Profile profile = Profile::Rectangle;
  if (m == Material::Metal)
  {
    profile = hollow ? (round ? Profile::RoundTube : Profile::RectangularTube)
                     : (round ? Profile::Round : Profile::Rectangle);
  }
  else
  {
    profile = round ? Profile::Round : Profile::Rectangle;
  }
  int item = lengthItem(c, m, profile);
  if (item < 0 && profile == Profile::Round)
  {
    item = lengthItem(c, m, Profile::Rectangle);
  }
  int section = -1;
  if (item >= 0)
  {
    const CatalogueLength& l = c.lengths[item];
    section = (l.profile == Profile::RoundTube || l.profile == Profile::RectangularTube)
      ? nearestTube(l, t, w, drawnHollow ? partWall : 0.0)
      : coveringSection(l, t, w, 0.03);
  }
  if (item >= 0 && section >= 0)
  {
    const CatalogueLength& l = c.lengths[item];
    const CatalogueSection& s = l.sections[section];
    wp.kind = StockKind::Length;
    wp.item = item;
    wp.section = section;
    wp.bent = bent;
    wp.stock = l.name + " " + sectionText(l, s);
    if (bent)
    {
      // Developed length: the solid's volume over the section it is drawn with.
      const double inner = drawnHollow ? std::max(0.0, t - 2.0 * partWall) : 0.0;
      const double drawn = round ? 0.25 * 3.14159265358979323846 * (t * t - inner * inner)
                                 : t * w - (drawnHollow ? (t - 2.0 * partWall) * (w - 2.0 * partWall) : 0.0);
      const double developed = drawn > 0.0 ? wp.volume * 1e9 / drawn : L;
      wp.length = std::max(L, developed);
    }
    wp.thickness = s.t;
    wp.width = s.w;
    return;
  }
  // Glued up (wood) or cut from plate (metal).
  wp.kind = StockKind::Block;
  int sheet = -1, k = -1;
  sheetFor(c, m, t, sheet, k);
  wp.item = sheet;
  wp.stock = m == Material::Wood ? "glued up from boards" : "cut from plate";
  if (sheet >= 0)
  {
    wp.stock += " (" + c.sheets[sheet].name + ")";
  }
}

//------------------------------------------------------------------------------
// Stability
std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> p)
{
  std::sort(p.begin(), p.end(),
    [](const Eigen::Vector2d& a, const Eigen::Vector2d& b)
    { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3)
  {
    return p;
  }
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b)
  { return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x(); };
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0)
    {
      --k;
    }
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i)
  {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0)
    {
      --k;
    }
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

std::string directionName(const Eigen::Vector3d& d)
{
  int axis = 0;
  d.cwiseAbs().maxCoeff(&axis);
  const char* names[3] = { "X", "Y", "Z" };
  return std::string("towards ") + (d[axis] >= 0 ? "+" : "-") + names[axis];
}

bool lowerString(const std::string& text, const char* word)
{
  std::string t = text;
  std::transform(t.begin(), t.end(), t.begin(), [](unsigned char ch) { return std::tolower(ch); });
  return t.find(word) != std::string::npos;
}

void computeStability(const Model& model, const std::vector<WorkshopPart>& parts,
  const std::vector<Eigen::Vector3d>& centroids, const WorkshopOptions& options, double mm,
  Stability& st, Warnings& warnings)
{
  Eigen::Vector3d up = options.up;
  if (!(up.norm() > 0.0))
  {
    up = model.up;
  }
  if (!(up.norm() > 0.0))
  {
    up = detectUpDirection(model);
  }
  up.normalize();
  st.up = up;
  Eigen::Vector3d e1 = std::abs(up.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  e1 = (e1 - e1.dot(up) * up).normalized();
  const Eigen::Vector3d e2 = up.cross(e1);
  double floor = std::numeric_limits<double>::infinity(), roof = -floor;
  for (const Part& p : model.parts)
  {
    for (Eigen::Index v = 0; v < p.vertices.rows(); ++v)
    {
      const double h = p.vertices.row(v).dot(up);
      floor = std::min(floor, h);
      roof = std::max(roof, h);
    }
  }
  st.mass = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < parts.size(); ++i)
  {
    st.mass += parts[i].mass;
    moment += parts[i].mass * centroids[i];
  }
  if (!std::isfinite(floor) || !(st.mass > 0.0))
  {
    st.known = false;
    st.reason = "no parts with mass";
    return;
  }
  st.centreOfMass = moment / st.mass;
  st.height = (st.centreOfMass.dot(up) - floor) * mm;
  const Eigen::Vector2d c(st.centreOfMass.dot(e1) * mm, st.centreOfMass.dot(e2) * mm);
  // The points on the ground, within `tolerance` of the floor, and the parts they are of.
  auto groundHull = [&](double tolerance, std::vector<bool>& touching)
  {
    std::vector<Eigen::Vector2d> ground;
    touching.assign(model.parts.size(), false);
    for (std::size_t i = 0; i < model.parts.size(); ++i)
    {
      const Part& p = model.parts[i];
      for (Eigen::Index v = 0; v < p.vertices.rows(); ++v)
      {
        const Eigen::Vector3d x = p.vertices.row(v).transpose();
        if (x.dot(up) - floor <= tolerance)
        {
          ground.emplace_back(x.dot(e1) * mm, x.dot(e2) * mm);
          touching[i] = true;
        }
      }
    }
    return convexHull(ground);
  };
  auto contains = [&](const std::vector<Eigen::Vector2d>& h, const Eigen::Vector2d& p)
  {
    if (h.size() < 3)
    {
      return false;
    }
    for (std::size_t i = 0; i < h.size(); ++i)
    {
      const Eigen::Vector2d a = h[i], b = h[(i + 1) % h.size()];
      if ((b - a).x() * (p - a).y() - (b - a).y() * (p - a).x() < 0.0)
      {
        return false;
      }
    }
    return true;
  };
  std::vector<bool> touching;
  std::vector<Eigen::Vector2d> hull = groundHull(options.groundTolerance * (roof - floor), touching);
  if (!contains(hull, c))
  {
    // A foot a little short of the floor: the piece rocks onto it rather
    // than tipping over. Said, and the polygon with it taken.
    std::vector<bool> rocking;
    std::vector<Eigen::Vector2d> wider = groundHull(options.rockingTolerance * (roof - floor), rocking);
    if (contains(wider, c))
    {
      std::string shortParts;
      for (std::size_t i = 0; i < model.parts.size(); ++i)
      {
        if (rocking[i] && !touching[i])
        {
          double lowest = std::numeric_limits<double>::infinity();
          for (Eigen::Index v = 0; v < model.parts[i].vertices.rows(); ++v)
          {
            lowest = std::min(lowest, model.parts[i].vertices.row(v).dot(up));
          }
          std::ostringstream s;
          s.precision(3);
          s << "'" << model.parts[i].name << "' (" << (lowest - floor) * mm << " mm)";
          shortParts += (shortParts.empty() ? "" : ", ") + s.str();
        }
      }
      warnings.push_back("The model rocks: its centre of mass is outside the feet on the floor, and "
                         "these stand short of it: " + shortParts);
      st.rocks = true;
      hull = wider;
    }
  }
  double area = 0.0;
  for (std::size_t i = 0; i < hull.size(); ++i)
  {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d& b = hull[(i + 1) % hull.size()];
    area += 0.5 * (a.x() * b.y() - a.y() * b.x());
  }
  st.known = true;
  for (const Eigen::Vector2d& q : hull)
  {
    st.support.push_back((q.x() * e1 + q.y() * e2) / mm + floor * up);
  }
  if (hull.size() < 3 || area < 1.0) // under a square millimetre
  {
    st.stable = false;
    st.tippingAngle = 0.0;
    st.tippingDirection = "any way: it stands on a point or a line";
    warnings.push_back("The model stands on a point or a line of the floor: it tips");
    return;
  }
  auto insideDistance = [&](std::size_t edge, const Eigen::Vector2d& p, Eigen::Vector2d& outward)
  {
    const Eigen::Vector2d& a = hull[edge];
    const Eigen::Vector2d& b = hull[(edge + 1) % hull.size()];
    const Eigen::Vector2d d = (b - a).normalized();
    outward = Eigen::Vector2d(d.y(), -d.x()); // counter-clockwise hull: the right is outside
    return outward.dot(a - p);
  };
  auto world = [&](const Eigen::Vector2d& v) -> Eigen::Vector3d { return v.x() * e1 + v.y() * e2; };
  const double weight = st.mass * gravity;
  const double top = (roof - floor) * mm;
  st.tippingAngle = std::numeric_limits<double>::infinity();
  st.tippingForce = std::numeric_limits<double>::infinity();
  for (std::size_t e = 0; e < hull.size(); ++e)
  {
    Eigen::Vector2d out;
    const double d = insideDistance(e, c, out);
    const double angle = std::atan2(d, std::max(st.height, 1e-9)) * 180.0 / pi;
    if (angle < st.tippingAngle)
    {
      st.tippingAngle = angle;
      st.tippingDirection = directionName(world(out));
    }
    st.tippingForce = std::min(st.tippingForce, std::max(0.0, weight * d / std::max(top, 1e-9)));
  }
  // Load cases: a sitter on a seat's centre, a load on the edges of a top.
  const bool seating = model.category.empty() || lowerString(model.category, "chair") ||
    lowerString(model.category, "bench") || lowerString(model.category, "stool") ||
    lowerString(model.category, "sofa");
  const double modelHeight = (roof - floor) * mm;
  std::vector<int> horizontal;
  double largest = 0.0;
  for (std::size_t i = 0; i < model.parts.size(); ++i)
  {
    const Part& p = model.parts[i];
    const double h = (p.box.center.dot(up) + 0.5 * p.box.extent[2] - floor) * mm;
    if (p.shapeClass == ShapeClass::Planar && std::abs(p.box.axes.col(2).dot(up)) >= 0.9 &&
      h >= options.seatHeightFraction * modelHeight)
    {
      horizontal.push_back(static_cast<int>(i));
      largest = std::max(largest, p.box.extent[0] * p.box.extent[1]);
    }
  }
  int seat = -1, topBoard = -1;
  double seatArea = 0.0, topHeight = -std::numeric_limits<double>::infinity();
  for (int i : horizontal)
  {
    const Part& p = model.parts[static_cast<std::size_t>(i)];
    const double h = p.box.center.dot(up) + 0.5 * p.box.extent[2];
    const double a = p.box.extent[0] * p.box.extent[1];
    if (seating && a > seatArea)
    {
      seat = i;
      seatArea = a;
    }
    if (h > topHeight && a >= 0.25 * largest)
    {
      topHeight = h;
      topBoard = i;
    }
  }
  auto loadCase = [&](const std::string& name, const Eigen::Vector3d& point, double force)
  {
    LoadCase lc;
    lc.name = name;
    lc.point = point;
    lc.force = force;
    const Eigen::Vector2d p(point.dot(e1) * mm, point.dot(e2) * mm);
    lc.margin = std::numeric_limits<double>::infinity();
    for (std::size_t e = 0; e < hull.size(); ++e)
    {
      Eigen::Vector2d out;
      const double dc = insideDistance(e, c, out);
      const double dp = insideDistance(e, p, out);
      const double m = (weight * dc + force * dp) / (weight + force);
      if (m < lc.margin)
      {
        lc.margin = m;
        lc.direction = directionName(world(out));
      }
    }
    lc.tips = lc.margin < 0.0;
    return lc;
  };
  if (seat >= 0)
  {
    const Part& p = model.parts[seat];
    const Eigen::Vector3d point = p.box.center + 0.5 * p.box.extent[2] * up;
    st.loads.push_back(loadCase(
      formatNumber(options.sitterForce) + " N sitter on the centre of '" + p.name + "'", point,
      options.sitterForce));
  }
  if (topBoard >= 0)
  {
    // The worst of the edge midpoints and corners of the top face.
    const Part& p = model.parts[topBoard];
    const Eigen::Vector3d a0 = 0.5 * p.box.extent[0] * p.box.axes.col(0);
    const Eigen::Vector3d a1 = 0.5 * p.box.extent[1] * p.box.axes.col(1);
    const Eigen::Vector3d face = p.box.center + 0.5 * p.box.extent[2] * up;
    LoadCase worst;
    bool any = false;
    for (int i = -1; i <= 1; ++i)
    {
      for (int j = -1; j <= 1; ++j)
      {
        if (i == 0 && j == 0)
        {
          continue;
        }
        LoadCase lc = loadCase(formatNumber(options.topEdgeForce) + " N on the edge of '" + p.name + "'",
          face + i * a0 + j * a1, options.topEdgeForce);
        if (!any || lc.margin < worst.margin)
        {
          worst = lc;
          any = true;
        }
      }
    }
    st.loads.push_back(worst);
  }
  st.stable = st.tippingAngle >= options.minimumTippingAngle;
  if (!st.stable)
  {
    std::ostringstream s;
    s.precision(3);
    s << "The model tips " << st.tippingDirection << " when tilted by " << st.tippingAngle
      << " degrees (under " << options.minimumTippingAngle << "); a push of " << st.tippingForce
      << " N at its top tips it";
    warnings.push_back(s.str());
  }
  for (const LoadCase& lc : st.loads)
  {
    if (lc.tips)
    {
      st.stable = false;
      warnings.push_back("The model tips " + lc.direction + " under a " + lc.name);
    }
  }
}

} // namespace

//------------------------------------------------------------------------------
Status planWorkshop(const Model& model, const Catalogue& catalogue, const WorkshopOptions& options,
  WorkshopPlan& plan, Warnings& warnings, const ProgressCallback& progress)
{
  plan = WorkshopPlan();
  plan.currency = catalogue.currency;
  const ProgressRange range(progress);
  if (model.parts.empty())
  {
    return Status::error("the model has no parts");
  }
  if (!model.analysed)
  {
    return Status::error("the model is not analysed (run part analysis first)");
  }
  double mm = options.millimetresPerUnit;
  if (!(mm > 0.0))
  {
    mm = detectMillimetresPerUnit(model.scale);
  }
  if (!std::isfinite(mm))
  {
    return Status::error("the millimetres per model unit are not finite");
  }
  const double mm3ToM3 = 1e-9;
  std::vector<Eigen::Vector3d> centroids(model.parts.size());
  std::vector<std::string> unplanned; // parts without a material or a section
  for (std::size_t i = 0; i < model.parts.size(); ++i)
  {
    const Part& part = model.parts[i];
    WorkshopPart wp;
    wp.part = static_cast<int>(i);
    double v = 0.0;
    meshVolumeAndCentroid(part, v, centroids[i]);
    v = std::abs(v);
    if (!(v > 0.0) || !std::isfinite(v) || v > 1.5 * part.box.volume())
    {
      v = part.box.volume(); // not closed: its box
      centroids[i] = part.box.center;
    }
    wp.volume = v * mm * mm * mm * mm3ToM3;
    assignStock(part, catalogue, options, mm, wp);
    double density = 0.0, price = 0.0;
    if (wp.kind == StockKind::Sheet || (wp.kind == StockKind::Block && wp.item >= 0 && part.material == Material::Metal))
    {
      const CatalogueSheet& s = catalogue.sheets[wp.item];
      density = s.density;
      price = s.pricePerM3Equivalent();
    }
    else if (wp.kind == StockKind::Length)
    {
      const CatalogueLength& l = catalogue.lengths[wp.item];
      density = l.density;
      price = l.pricePerM3Equivalent();
    }
    else if (wp.kind == StockKind::Block)
    {
      const int timber = lengthItem(catalogue, part.material, Profile::Rectangle);
      if (timber >= 0)
      {
        density = catalogue.lengths[timber].density;
        price = catalogue.lengths[timber].pricePerM3Equivalent();
      }
      else if (wp.item >= 0)
      {
        density = catalogue.sheets[wp.item].density;
        price = catalogue.sheets[wp.item].pricePerM3Equivalent();
      }
    }
    if (wp.kind == StockKind::None)
    {
      unplanned.push_back("'" + part.name + "'");
    }
    if (wp.kind == StockKind::Length)
    {
      // A member weighs what its stock section does over its length (a tube
      // drawn as a solid rod is hollow when made).
      const CatalogueLength& l = catalogue.lengths[wp.item];
      wp.volume = std::min(wp.volume, wp.length * l.sectionArea(l.sections[wp.section]) * mm3ToM3);
    }
    wp.mass = wp.volume * density;
    // The part's share: the stock piece it is cut from (its box in sheet or
    // section), at the stock's price.
    double pieceVolume = wp.volume;
    if (wp.kind == StockKind::Sheet)
    {
      pieceVolume = wp.length * wp.width * wp.thickness * mm3ToM3;
    }
    else if (wp.kind == StockKind::Length)
    {
      const CatalogueLength& l = catalogue.lengths[wp.item];
      pieceVolume = wp.length * l.sectionArea(l.sections[wp.section]) * mm3ToM3;
    }
    else if (wp.kind == StockKind::Block)
    {
      pieceVolume = part.box.volume() * mm * mm * mm * mm3ToM3;
    }
    wp.cost = pieceVolume * price;
    plan.mass += wp.mass;
    plan.partsCost += wp.cost;
    plan.parts.push_back(wp);
    if (!range.report(0.3 * static_cast<double>(i + 1) / static_cast<double>(model.parts.size())))
    {
      return Status::aborted();
    }
  }

  if (unplanned.size() == model.parts.size())
  {
    warnings.push_back("No part has a material and a section: nothing to plan; run Mesh2Fab "
                       "Material Suggestion or Reform first");
  }
  else if (!unplanned.empty())
  {
    std::string list;
    for (const std::string& name : unplanned)
    {
      list += (list.empty() ? "" : ", ") + name;
    }
    warnings.push_back("Parts without a material or a section are left out of the plan: " + list);
  }

  // Sheets: by sheet good and thickness.
  double boughtArea = 0.0, usedArea = 0.0;
  std::vector<std::pair<int, int>> sheetGroups;
  for (const WorkshopPart& wp : plan.parts)
  {
    if (wp.kind == StockKind::Sheet &&
      std::find(sheetGroups.begin(), sheetGroups.end(), std::make_pair(wp.item, wp.section)) == sheetGroups.end())
    {
      sheetGroups.emplace_back(wp.item, wp.section);
    }
  }
  for (const auto& [item, thickness] : sheetGroups)
  {
    const CatalogueSheet& s = catalogue.sheets[item];
    const double kerf = catalogue.kerf[materialIndex(s.material)];
    const double trim = catalogue.trim[materialIndex(s.material)];
    std::vector<int> members;
    std::vector<Eigen::Vector2d> pieces;
    for (std::size_t i = 0; i < plan.parts.size(); ++i)
    {
      WorkshopPart& wp = plan.parts[i];
      if (wp.kind != StockKind::Sheet || wp.item != item || wp.section != thickness)
      {
        continue;
      }
      // Over-size: fits no sheet size of its good in an allowed orientation.
      bool fits = false;
      for (const Eigen::Vector2d& size : s.sizes)
      {
        const double W = size[0] - 2.0 * trim, H = size[1] - 2.0 * trim;
        fits = fits || (wp.length <= W && wp.width <= H) || (!s.grain && wp.width <= W && wp.length <= H);
      }
      if (!fits)
      {
        wp.oversize = true;
        wp.oversizeReason = "larger than any sheet of " + s.name + ": make it of two pieces joined by " +
          splitJoint(s.material, StockKind::Sheet);
        continue;
      }
      members.push_back(static_cast<int>(i));
      pieces.emplace_back(wp.length + kerf, wp.width + kerf);
    }
    if (members.empty())
    {
      continue;
    }
    int bestSize = -1, bestCount = 0;
    std::vector<Placed> bestPlaced;
    for (std::size_t z = 0; z < s.sizes.size(); ++z)
    {
      const double W = s.sizes[z][0] - 2.0 * trim + kerf, H = s.sizes[z][1] - 2.0 * trim + kerf;
      std::vector<Placed> placed;
      const int count = packSheets(pieces, W, H, !s.grain, placed);
      if (count < 0)
      {
        continue;
      }
      const double bought = count * s.sizes[z].prod();
      if (bestSize < 0 || bought < bestCount * s.sizes[bestSize].prod() - 1e-6)
      {
        bestSize = static_cast<int>(z);
        bestCount = count;
        bestPlaced = placed;
      }
    }
    if (bestSize < 0)
    {
      continue; // cannot happen: every member fits some size
    }
    const std::size_t first = plan.sheets.size();
    for (int k = 0; k < bestCount; ++k)
    {
      SheetLayout layout;
      layout.item = item;
      layout.thickness = s.thicknesses[thickness];
      layout.size = s.sizes[bestSize];
      layout.trim = trim;
      layout.kerf = kerf;
      plan.sheets.push_back(layout);
    }
    double used = 0.0;
    for (std::size_t m = 0; m < members.size(); ++m)
    {
      WorkshopPart& wp = plan.parts[members[m]];
      const Placed& p = bestPlaced[m];
      wp.layout = static_cast<int>(first) + p.sheet;
      wp.x = trim + p.x;
      wp.y = trim + p.y;
      wp.rotated = p.rotated;
      SheetLayout& layout = plan.sheets[wp.layout];
      layout.pieces.push_back(members[m]);
      layout.usedArea += wp.length * wp.width;
      used += wp.length * wp.width;
    }
    // Optimal when the count meets the area bound.
    const double sheetArea = s.sizes[bestSize].prod();
    Purchase purchase;
    purchase.item = s.name + " " + formatNumber(s.thicknesses[thickness]) + " mm";
    purchase.size = formatNumber(s.sizes[bestSize][0]) + " x " + formatNumber(s.sizes[bestSize][1]);
    purchase.count = bestCount;
    purchase.cost = bestCount * sheetArea * s.thicknesses[thickness] * mm3ToM3 * s.pricePerM3Equivalent();
    purchase.used = used / (bestCount * sheetArea);
    const double usable = (s.sizes[bestSize][0] - 2.0 * trim) * (s.sizes[bestSize][1] - 2.0 * trim);
    double kerfed = 0.0;
    for (const Eigen::Vector2d& piece : pieces)
    {
      kerfed += piece.prod();
    }
    purchase.optimal = bestCount <= static_cast<int>(std::ceil(kerfed / (usable + 1e-9) - 1e-9)) || bestCount == 1;
    plan.purchases.push_back(purchase);
    boughtArea += bestCount * sheetArea;
    usedArea += used;
  }
  if (!range.report(0.5))
  {
    return Status::aborted();
  }

  // Lengths: by item and section.
  double boughtLength = 0.0, usedLength = 0.0;
  std::vector<std::pair<int, int>> barGroups;
  for (const WorkshopPart& wp : plan.parts)
  {
    if (wp.kind == StockKind::Length &&
      std::find(barGroups.begin(), barGroups.end(), std::make_pair(wp.item, wp.section)) == barGroups.end())
    {
      barGroups.emplace_back(wp.item, wp.section);
    }
  }
  for (const auto& [item, section] : barGroups)
  {
    const CatalogueLength& l = catalogue.lengths[item];
    const double kerf = catalogue.kerf[materialIndex(l.material)];
    std::vector<int> members;
    std::vector<double> pieces;
    for (std::size_t i = 0; i < plan.parts.size(); ++i)
    {
      WorkshopPart& wp = plan.parts[i];
      if (wp.kind != StockKind::Length || wp.item != item || wp.section != section)
      {
        continue;
      }
      if (wp.length > l.lengths.back())
      {
        wp.oversize = true;
        wp.oversizeReason = "longer than the longest " + l.name + " (" + formatNumber(l.lengths.back()) +
          " mm): make it of two lengths joined by " + splitJoint(l.material, StockKind::Length);
        continue;
      }
      members.push_back(static_cast<int>(i));
      pieces.push_back(wp.length + kerf);
    }
    if (members.empty())
    {
      continue;
    }
    const double longest = *std::max_element(pieces.begin(), pieces.end()) - kerf;
    int bestLength = -1, bestCount = 0;
    bool bestOptimal = false;
    std::vector<std::vector<int>> bestBins;
    for (std::size_t k = 0; k < l.lengths.size(); ++k)
    {
      if (l.lengths[k] < longest)
      {
        continue;
      }
      std::vector<std::vector<int>> bins;
      bool optimal = false;
      const int count = packBins(pieces, l.lengths[k] + kerf, options.packingNodes, bins, optimal);
      if (bestLength < 0 || count * l.lengths[k] < bestCount * l.lengths[bestLength] - 1e-6)
      {
        bestLength = static_cast<int>(k);
        bestCount = count;
        bestBins = bins;
        bestOptimal = optimal;
      }
    }
    const double area = l.sectionArea(l.sections[section]);
    double used = 0.0;
    for (const std::vector<int>& bin : bestBins)
    {
      BarLayout bar;
      bar.item = item;
      bar.section = section;
      bar.stockLength = l.lengths[bestLength];
      bar.kerf = kerf;
      double x = 0.0;
      for (int b : bin)
      {
        WorkshopPart& wp = plan.parts[members[b]];
        wp.layout = static_cast<int>(plan.bars.size());
        wp.x = x;
        wp.y = 0.0;
        x += wp.length + kerf;
        bar.pieces.push_back(members[b]);
        bar.usedLength += wp.length;
      }
      used += bar.usedLength;
      plan.bars.push_back(bar);
    }
    Purchase purchase;
    purchase.item = l.name + " " + sectionText(l, l.sections[section]);
    purchase.size = formatNumber(l.lengths[bestLength]);
    purchase.count = bestCount;
    purchase.cost = bestCount * l.lengths[bestLength] * area * mm3ToM3 * l.pricePerM3Equivalent();
    purchase.used = used / (bestCount * l.lengths[bestLength]);
    purchase.optimal = bestOptimal;
    plan.purchases.push_back(purchase);
    boughtLength += bestCount * l.lengths[bestLength];
    usedLength += used;
  }
  if (!range.report(0.8))
  {
    return Status::aborted();
  }
  for (const WorkshopPart& wp : plan.parts)
  {
    if (wp.oversize)
    {
      ++plan.oversize;
      warnings.push_back("Part '" + model.parts[wp.part].name + "' is " + wp.oversizeReason);
    }
    else if (wp.kind == StockKind::Block)
    {
      plan.boughtCost += wp.cost; // bought as the block it is
    }
  }
  for (const Purchase& p : plan.purchases)
  {
    plan.boughtCost += p.cost;
  }
  plan.sheetUsed = boughtArea > 0.0 ? usedArea / boughtArea : 0.0;
  plan.lengthUsed = boughtLength > 0.0 ? usedLength / boughtLength : 0.0;

  computeStability(model, plan.parts, centroids, options, mm, plan.stability, warnings);
  if (options.assembly)
  {
    AssemblyOptions assembly;
    assembly.millimetresPerUnit = mm;
    const ProgressCallback assemblyProgress = [&](double f) { return range.report(0.85 + 0.15 * f); };
    if (const Status status = planAssembly(model, assembly, plan.assembly, warnings, assemblyProgress);
        !status)
    {
      return status;
    }
  }
  range.report(1.0);
  return Status::success();
}

} // namespace mesh2fab
