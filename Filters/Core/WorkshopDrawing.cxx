// The cutting diagrams of a workshop plan, drawn with cairo.
#include "Workshop.h"

#include "Fabrication.h"
#include "ObjParts.h"

#include <Eigen/Geometry>

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <functional>
#include <map>
#include <sstream>
#include <utility>

namespace mesh2fab
{

namespace
{

std::string number(double v)
{
  std::ostringstream s;
  s << static_cast<long long>(std::llround(v));
  return s.str();
}

std::string percent(double f)
{
  return number(100.0 * f) + "%";
}

std::string partLabel(int part, const std::vector<std::string>& names)
{
  // As the part's file is named: parts/NN_name.stl.
  std::string label = (part < 10 ? "0" : "") + std::to_string(part);
  if (part >= 0 && part < static_cast<int>(names.size()) && !names[part].empty())
  {
    label += "_" + fileSafeName(names[part]);
  }
  return label;
}

// Text centred at (x, y), shrunk to `width` (down to 4 pt, else left out).
void centredText(cairo_t* cr, const std::string& text, double x, double y, double width, double size)
{
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  if (e.width > width && e.width > 0.0)
  {
    size *= width / e.width;
    if (size < 4.0)
    {
      return;
    }
    cairo_set_font_size(cr, size);
    cairo_text_extents(cr, text.c_str(), &e);
  }
  cairo_move_to(cr, x - 0.5 * e.width - e.x_bearing, y - 0.5 * e.height - e.y_bearing);
  cairo_show_text(cr, text.c_str());
}

// A filled rectangle with its outline.
void box(cairo_t* cr, double x, double y, double w, double h, const double fill[3], const double line[3],
  double width)
{
  cairo_set_source_rgb(cr, fill[0], fill[1], fill[2]);
  cairo_rectangle(cr, x, y, w, h);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, line[0], line[1], line[2]);
  cairo_set_line_width(cr, width);
  cairo_stroke(cr);
}

constexpr double offcutFill[3] = { 0.86, 0.86, 0.86 }, offcutLine[3] = { 0.2, 0.2, 0.2 };

void title(cairo_t* cr, const std::string& text, double x, double y)
{
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_set_font_size(cr, 11.0);
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, text.c_str());
}

// A sheet with its parts, its length across the page, scaled by `s` (pt per
// mm), its top left corner at (x0, y0).
void drawSheet(cairo_t* cr, const WorkshopPlan& plan, const SheetLayout& sheet, int index,
  const std::vector<std::string>& names, const std::string& good, double x0, double y0, double s)
{
  const int count = static_cast<int>(plan.sheets.size());
  title(cr,
    "Sheet " + std::to_string(index + 1) + " of " + std::to_string(count) + ": " + good + ", " +
      number(sheet.size[0]) + " x " + number(sheet.size[1]) + " mm, " +
      percent(sheet.usedArea / sheet.size.prod()) + " used",
    x0, y0 - 6.0);
  // The offcut: the whole sheet hatched grey, the parts drawn over it.
  box(cr, x0, y0, sheet.size[0] * s, sheet.size[1] * s, offcutFill, offcutLine, 0.8);
  for (int p : sheet.pieces)
  {
    const WorkshopPart& wp = plan.parts[p];
    const double w = (wp.rotated ? wp.width : wp.length) * s;
    const double h = (wp.rotated ? wp.length : wp.width) * s;
    const double x = x0 + wp.x * s, y = y0 + wp.y * s;
    constexpr double fill[3] = { 0.98, 0.9, 0.72 }, line[3] = { 0.45, 0.3, 0.1 };
    box(cr, x, y, w, h, fill, line, 0.6);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    const double size = std::min(9.0, 0.3 * std::min(w, h));
    centredText(cr, partLabel(wp.part, names), x + 0.5 * w, y + 0.5 * h - 0.6 * size, 0.92 * w, size);
    centredText(cr, number(wp.length) + " x " + number(wp.width), x + 0.5 * w, y + 0.5 * h + 0.6 * size,
      0.92 * w, 0.85 * size);
  }
}

void drawBar(cairo_t* cr, const WorkshopPlan& plan, const BarLayout& bar,
  const std::vector<std::string>& names, const std::string& stock, double x0, double y0, double s,
  double height)
{
  title(cr,
    stock + ", " + number(bar.stockLength) + " mm, " + percent(bar.usedLength / bar.stockLength) + " used",
    x0, y0 - 4.0);
  box(cr, x0, y0, bar.stockLength * s, height, offcutFill, offcutLine, 0.8);
  for (int p : bar.pieces)
  {
    const WorkshopPart& wp = plan.parts[p];
    const double x = x0 + wp.x * s, w = wp.length * s;
    constexpr double fill[3] = { 0.78, 0.86, 0.95 }, line[3] = { 0.15, 0.25, 0.45 };
    box(cr, x, y0, w, height, fill, line, 0.6);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    centredText(cr, partLabel(wp.part, names) + " (" + number(wp.length) + ")", x + 0.5 * w,
      y0 + 0.5 * height, 0.95 * w, 8.0);
  }
}

struct Drawer
{
  const WorkshopPlan& plan;
  const std::vector<std::string>& names;
  std::vector<std::string> sheetGoods, barStocks;
};

constexpr double pageWidth = 842.0, pageHeight = 595.0, margin = 36.0; // A4 landscape, pt
constexpr double barHeight = 18.0, barGap = 34.0;

// Draws everything on one tall surface (SVG, PNG) of width pageWidth; returns its height.
double drawAll(cairo_t* cr, const Drawer& d, bool measure)
{
  double maxSheet = 1.0, maxBar = 1.0;
  for (const SheetLayout& s : d.plan.sheets)
  {
    maxSheet = std::max(maxSheet, s.size[0]);
  }
  for (const BarLayout& b : d.plan.bars)
  {
    maxBar = std::max(maxBar, b.stockLength);
  }
  const double width = pageWidth - 2.0 * margin;
  double y = margin + 14.0;
  const double sheetScale = width / maxSheet;
  for (std::size_t i = 0; i < d.plan.sheets.size(); ++i)
  {
    if (!measure)
    {
      drawSheet(cr, d.plan, d.plan.sheets[i], static_cast<int>(i), d.names, d.sheetGoods[i], margin, y, sheetScale);
    }
    y += d.plan.sheets[i].size[1] * sheetScale + 34.0;
  }
  const double barScale = width / maxBar;
  for (std::size_t i = 0; i < d.plan.bars.size(); ++i)
  {
    if (!measure)
    {
      drawBar(cr, d.plan, d.plan.bars[i], d.names, d.barStocks[i], margin, y, barScale, barHeight);
    }
    y += barHeight + barGap;
  }
  return y + margin;
}

Status finish(cairo_surface_t* surface, cairo_t* cr, const std::string& path)
{
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  const cairo_status_t status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS)
  {
    return Status::error("cannot write '" + path + "': " + cairo_status_to_string(status));
  }
  return Status::success();
}

// A PDF surface of A4 landscape pages, titled, with no creation date (the
// same plan gives the same file).
cairo_surface_t* pdfSurface(const std::string& path, const std::string& title)
{
  cairo_surface_t* surface = cairo_pdf_surface_create(path.c_str(), pageWidth, pageHeight);
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATE_DATE, "");
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_TITLE, title.c_str());
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATOR, "Mesh2Fab");
  return surface;
}

// Paints a white page of width x height points by `draw` into a PNG at 1.5
// pixels per point.
Status writePng(const std::string& path, double width, double height, const std::function<void(cairo_t*)>& draw)
{
  const double zoom = 1.5;
  cairo_surface_t* surface = cairo_image_surface_create(
    CAIRO_FORMAT_RGB24, static_cast<int>(width * zoom), static_cast<int>(std::ceil(height * zoom)));
  cairo_t* cr = cairo_create(surface);
  cairo_scale(cr, zoom, zoom);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  draw(cr);
  cairo_surface_flush(surface);
  const cairo_status_t written = cairo_surface_write_to_png(surface, path.c_str());
  cairo_destroy(cr);
  cairo_surface_destroy(surface);
  if (written != CAIRO_STATUS_SUCCESS)
  {
    return Status::error("cannot write '" + path + "': " + cairo_status_to_string(written));
  }
  return Status::success();
}

} // namespace

Status drawCuttingDiagrams(const WorkshopPlan& plan, const std::vector<std::string>& names,
  const std::string& svgPath, const std::string& pdfPath, const std::string& pngPath)
{
  Drawer d{ plan, names, {}, {} };
  for (const SheetLayout& s : plan.sheets)
  {
    // The good's name with its thickness, as on the purchase list.
    std::string good;
    if (!s.pieces.empty())
    {
      good = plan.parts[s.pieces.front()].stock;
    }
    d.sheetGoods.push_back(good);
  }
  for (const BarLayout& b : plan.bars)
  {
    d.barStocks.push_back(b.pieces.empty() ? std::string() : plan.parts[b.pieces.front()].stock);
  }
  if (plan.sheets.empty() && plan.bars.empty())
  {
    return Status::error("the plan has no sheets or lengths to draw");
  }
  // One tall page for SVG and PNG.
  cairo_surface_t* probe = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
  cairo_t* pcr = cairo_create(probe);
  const double height = drawAll(pcr, d, true);
  cairo_destroy(pcr);
  cairo_surface_destroy(probe);
  auto paint = [&](cairo_t* cr)
  {
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    drawAll(cr, d, false);
  };
  if (!svgPath.empty())
  {
    cairo_surface_t* surface = cairo_svg_surface_create(svgPath.c_str(), pageWidth, height);
    cairo_t* cr = cairo_create(surface);
    paint(cr);
    if (Status st = finish(surface, cr, svgPath); !st)
    {
      return st;
    }
  }
  if (!pngPath.empty())
  {
    if (Status st = writePng(pngPath, pageWidth, height, [&](cairo_t* cr) { drawAll(cr, d, false); }); !st)
    {
      return st;
    }
  }
  if (!pdfPath.empty())
  {
    // A page per sheet, then as many bars as fit a page.
    cairo_surface_t* surface = pdfSurface(pdfPath, "Cutting diagrams");
    cairo_t* cr = cairo_create(surface);
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    const double width = pageWidth - 2.0 * margin;
    for (std::size_t i = 0; i < plan.sheets.size(); ++i)
    {
      const SheetLayout& s = plan.sheets[i];
      const double scale = std::min(width / s.size[0], (pageHeight - 2.0 * margin - 20.0) / s.size[1]);
      drawSheet(cr, plan, s, static_cast<int>(i), names, d.sheetGoods[i], margin, margin + 20.0, scale);
      cairo_show_page(cr);
    }
    double maxBar = 1.0;
    for (const BarLayout& b : plan.bars)
    {
      maxBar = std::max(maxBar, b.stockLength);
    }
    double y = margin + 14.0;
    for (std::size_t i = 0; i < plan.bars.size(); ++i)
    {
      if (y + barHeight > pageHeight - margin)
      {
        cairo_show_page(cr);
        y = margin + 14.0;
      }
      drawBar(cr, plan, plan.bars[i], names, d.barStocks[i], margin, y, width / maxBar, barHeight);
      y += barHeight + barGap;
    }
    if (!plan.bars.empty())
    {
      cairo_show_page(cr);
    }
    if (Status st = finish(surface, cr, pdfPath); !st)
    {
      return st;
    }
  }
  return Status::success();
}

namespace
{
// Lines of `text` no wider than `width` at the current font.
std::vector<std::string> wrapped(cairo_t* cr, const std::string& text, double width)
{
  std::vector<std::string> lines;
  std::istringstream words(text);
  std::string word, line;
  while (words >> word)
  {
    const std::string candidate = line.empty() ? word : line + " " + word;
    cairo_text_extents_t e;
    cairo_text_extents(cr, candidate.c_str(), &e);
    if (e.x_advance > width && !line.empty())
    {
      lines.push_back(line);
      line = word;
    }
    else
    {
      line = candidate;
    }
  }
  if (!line.empty())
  {
    lines.push_back(line);
  }
  return lines;
}

// A PNG scaled into the box (x, y, w, h), centred; false when it cannot be read.
bool image(cairo_t* cr, const std::string& png, double x, double y, double w, double h)
{
  cairo_surface_t* picture = cairo_image_surface_create_from_png(png.c_str());
  if (cairo_surface_status(picture) != CAIRO_STATUS_SUCCESS)
  {
    cairo_surface_destroy(picture);
    return false;
  }
  const double pw = cairo_image_surface_get_width(picture), ph = cairo_image_surface_get_height(picture);
  const double scale = std::min(w / pw, h / ph);
  cairo_save(cr);
  cairo_translate(cr, x + 0.5 * (w - scale * pw), y + 0.5 * (h - scale * ph));
  cairo_scale(cr, scale, scale);
  cairo_set_source_surface(cr, picture, 0.0, 0.0);
  cairo_paint(cr);
  cairo_restore(cr);
  cairo_surface_destroy(picture);
  return true;
}
} // namespace

Status drawAssemblyInstructions(const std::string& title, const std::string& explodedPng,
  const std::vector<std::string>& stepTexts, const std::vector<std::string>& stepPngs,
  const std::string& pdfPath)
{
  cairo_surface_t* surface = pdfSurface(pdfPath, title);
  cairo_t* cr = cairo_create(surface);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  auto heading = [&](const std::string& text)
  {
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_set_font_size(cr, 16.0);
    cairo_move_to(cr, margin, margin + 12.0);
    cairo_show_text(cr, text.c_str());
  };
  heading(title);
  if (!explodedPng.empty() && !image(cr, explodedPng, margin, margin + 24.0, pageWidth - 2.0 * margin,
                                 pageHeight - 2.0 * margin - 24.0))
  {
    cairo_destroy(cr);
    cairo_surface_destroy(surface);
    return Status::error("cannot read the picture '" + explodedPng + "'");
  }
  cairo_show_page(cr);
  for (std::size_t s = 0; s < stepTexts.size(); ++s)
  {
    heading("Step " + std::to_string(s + 1) + " of " + std::to_string(stepTexts.size()));
    cairo_set_font_size(cr, 11.0);
    double y = margin + 34.0;
    for (const std::string& line : wrapped(cr, stepTexts[s], pageWidth - 2.0 * margin))
    {
      cairo_move_to(cr, margin, y);
      cairo_show_text(cr, line.c_str());
      y += 14.0;
    }
    if (s < stepPngs.size() && !stepPngs[s].empty() &&
      !image(cr, stepPngs[s], margin, y + 4.0, pageWidth - 2.0 * margin, pageHeight - margin - y - 4.0))
    {
      cairo_destroy(cr);
      cairo_surface_destroy(surface);
      return Status::error("cannot read the picture '" + stepPngs[s] + "'");
    }
    cairo_show_page(cr);
  }
  return finish(surface, cr, pdfPath);
}

namespace
{

// A feature of a part drawing: a joint's box in the part's frame (mm, from
// the reference corner), what it is, and its label.
struct DrawnFeature
{
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
  std::string text;
};

// The feature edges of a mesh (faces meeting at more than `angle` degrees,
// or an edge with one face), as pairs of vertex positions.
std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> featureEdges(const Part& part, double angle)
{
  std::map<std::pair<int, int>, std::vector<int>> faces;
  for (Eigen::Index f = 0; f < part.faces.rows(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int a = part.faces(f, k), b = part.faces(f, (k + 1) % 3);
      faces[{ std::min(a, b), std::max(a, b) }].push_back(static_cast<int>(f));
    }
  }
  auto normal = [&](int f)
  {
    const Eigen::Vector3d a = part.vertices.row(part.faces(f, 0)).transpose();
    const Eigen::Vector3d b = part.vertices.row(part.faces(f, 1)).transpose();
    const Eigen::Vector3d c = part.vertices.row(part.faces(f, 2)).transpose();
    const Eigen::Vector3d n = (b - a).cross(c - a);
    return n.norm() > 0.0 ? Eigen::Vector3d(n.normalized()) : n;
  };
  const double cosine = std::cos(angle * 3.14159265358979323846 / 180.0);
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> edges;
  for (const auto& [edge, adjacent] : faces)
  {
    const bool sharp = adjacent.size() != 2 || normal(adjacent[0]).dot(normal(adjacent[1])) < cosine;
    if (sharp)
    {
      edges.emplace_back(part.vertices.row(edge.first).transpose(), part.vertices.row(edge.second).transpose());
    }
  }
  return edges;
}

void dimension(cairo_t* cr, double x0, double y0, double x1, double y1, double offset, const std::string& text)
{
  // A dimension line parallel to (x0, y0)-(x1, y1), `offset` away, with ticks and its text.
  const double dx = x1 - x0, dy = y1 - y0, length = std::hypot(dx, dy);
  if (!(length > 0.0))
  {
    return;
  }
  const double nx = -dy / length * offset, ny = dx / length * offset;
  cairo_set_source_rgb(cr, 0.1, 0.3, 0.6);
  cairo_set_line_width(cr, 0.5);
  cairo_move_to(cr, x0 + nx, y0 + ny);
  cairo_line_to(cr, x1 + nx, y1 + ny);
  for (const auto& [x, y] : { std::pair{ x0, y0 }, std::pair{ x1, y1 } })
  {
    cairo_move_to(cr, x + 0.2 * nx, y + 0.2 * ny);
    cairo_line_to(cr, x + 1.2 * nx, y + 1.2 * ny);
  }
  cairo_stroke(cr);
  cairo_set_font_size(cr, 8.0);
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  cairo_save(cr);
  cairo_translate(cr, 0.5 * (x0 + x1) + 1.6 * nx, 0.5 * (y0 + y1) + 1.6 * ny);
  cairo_rotate(cr, std::atan2(dy, dx));
  cairo_move_to(cr, -0.5 * e.width - e.x_bearing, 0.5 * e.height);
  cairo_show_text(cr, text.c_str());
  cairo_restore(cr);
}

// One page: the views of part `p` (its frame `frame`, the box's corner `corner`).
void drawPartPage(cairo_t* cr, const Model& model, int p, int count, double mm, double width, double height)
{
  const Part& part = model.parts[static_cast<std::size_t>(p)];
  const Eigen::Matrix3d frame = part.box.axes; // columns: length, width, thickness
  const Eigen::Vector3d corner = part.box.center - frame * (0.5 * part.box.extent);
  auto local = [&](const Eigen::Vector3d& x) -> Eigen::Vector3d { return frame.transpose() * (x - corner) * mm; };
  const Eigen::Vector3d size = part.box.extent * mm;

  // The joints on the part, in its frame.
  std::vector<DrawnFeature> features;
  auto name = [&](int q) { return "'" + model.parts[static_cast<std::size_t>(q)].name + "'"; };
  for (std::size_t c = 0; c < model.contacts.size(); ++c)
  {
    const Contact& k = model.contacts[c];
    if (k.parts[0] != p && k.parts[1] != p)
    {
      continue;
    }
    const int other = k.parts[0] == p ? k.parts[1] : k.parts[0];
    OrientedBox block;
    DrawnFeature f;
    if ((k.tenonPart == p || k.mortisePart == p) && tenonBlock(model, k, FabricationOptions(), block))
    {
      f.lo = f.hi = local(block.center);
      for (int corner8 = 0; corner8 < 8; ++corner8)
      {
        Eigen::Vector3d offset;
        for (int j = 0; j < 3; ++j)
        {
          offset[j] = ((corner8 >> j) & 1 ? 0.5 : -0.5) * block.extent[j];
        }
        const Eigen::Vector3d x = local(block.center + block.axes * offset);
        f.lo = f.lo.cwiseMin(x);
        f.hi = f.hi.cwiseMax(x);
      }
      const Eigen::Vector3d centre = 0.5 * (f.lo + f.hi), dims = f.hi - f.lo;
      std::ostringstream s;
      s << "J" << c << " " << (k.tenonPart == p ? "tenon into " : "mortise for ") << name(other) << " ("
        << k.jointType << "): " << number(dims.x()) << " x " << number(dims.y()) << " x " << number(dims.z())
        << ", centre at " << number(centre.x()) << ", " << number(centre.y()) << ", " << number(centre.z());
      f.text = s.str();
    }
    else
    {
      f.lo = f.hi = local(k.point);
      std::ostringstream s;
      s << "J" << c << " " << (k.jointType.empty() ? "contact" : k.jointType) << " with " << name(other)
        << " at " << number(f.lo.x()) << ", " << number(f.lo.y()) << ", " << number(f.lo.z());
      f.text = s.str();
    }
    features.push_back(f);
  }
  // Dowels (parts joint forming added) whose box meets the part's.
  for (std::size_t q = 0; q < model.parts.size(); ++q)
  {
    const Part& d = model.parts[q];
    if (static_cast<int>(q) == p || d.name.rfind("dowel", 0) != 0)
    {
      continue;
    }
    const Eigen::Vector3d c = local(d.box.center);
    const Eigen::Vector3d reach = Eigen::Vector3d::Constant(0.5 * d.box.extent[0] * mm);
    if ((c.array() + reach.array() >= 0.0).all() && (c.array() - reach.array() <= size.array()).all())
    {
      DrawnFeature f;
      f.lo = c - Eigen::Vector3d::Constant(0.5 * d.box.extent[1] * mm);
      f.hi = c + Eigen::Vector3d::Constant(0.5 * d.box.extent[1] * mm);
      f.text = "hole for " + name(static_cast<int>(q)) + " (diameter " + number(d.box.extent[1] * mm) +
        "), centre at " + number(c.x()) + ", " + number(c.y()) + ", " + number(c.z());
      features.push_back(f);
    }
  }

  // Layout: top view (x, y) at the top left, side view (x, z) under it, end
  // view (z, y) to the right of the top view; a common scale.
  const double gap = 40.0, top = margin + 40.0, listHeight = 12.0 * std::min<std::size_t>(features.size(), 12) + 20.0;
  // Room under the side view for its dimension line and text.
  const double availableW = width - 2.0 * margin - gap, availableH = height - top - margin - gap - listHeight - 26.0;
  const double scale = std::min(availableW / (size.x() + size.z()), availableH / (size.y() + size.z()));
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_set_font_size(cr, 14.0);
  cairo_move_to(cr, margin, margin + 12.0);
  const std::string heading = std::string(p < 10 ? "0" : "") + std::to_string(p) + "_" + fileSafeName(part.name) +
    (count > 1 ? "  (" + std::to_string(count) + " off)" : "") + "  " + materialName(part.material) + ", " +
    number(size.x()) + " x " + number(size.y()) + " x " + number(size.z()) + " mm";
  cairo_show_text(cr, heading.c_str());
  cairo_set_font_size(cr, 8.0);
  cairo_move_to(cr, margin, margin + 26.0);
  const std::string note = "Positions from the reference corner: x along the length, y across the width, z "
                           "through the thickness. Scale 1:" +
    number(1.0 / (scale * 0.352778)) + " on A4.";
  cairo_show_text(cr, note.c_str());
  const auto edges = featureEdges(part, 20.0);
  struct View
  {
    int u, v;        // the frame axes drawn across and down
    double x0, y0;   // the page position of the view's origin
  };
  const View views[3] = { { 0, 1, margin, top }, { 0, 2, margin, top + size.y() * scale + gap },
    { 2, 1, margin + size.x() * scale + gap, top } };
  const char* names[3] = { "top", "side", "end" };
  for (int k = 0; k < 3; ++k)
  {
    const View& view = views[k];
    auto at = [&](const Eigen::Vector3d& x) { return std::pair{ view.x0 + x[view.u] * scale, view.y0 + x[view.v] * scale }; };
    cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
    cairo_set_line_width(cr, 0.4);
    for (const auto& [a, b] : edges)
    {
      const auto [ax, ay] = at(local(a));
      const auto [bx, by] = at(local(b));
      cairo_move_to(cr, ax, ay);
      cairo_line_to(cr, bx, by);
    }
    cairo_stroke(cr);
    // The joints: dashed boxes, numbered.
    const double dash[2] = { 2.0, 1.5 };
    cairo_set_dash(cr, dash, 2, 0.0);
    cairo_set_source_rgb(cr, 0.8, 0.3, 0.0);
    for (std::size_t f = 0; f < features.size(); ++f)
    {
      const auto [x0, y0] = at(features[f].lo);
      const auto [x1, y1] = at(features[f].hi);
      cairo_rectangle(cr, std::min(x0, x1) - 1.0, std::min(y0, y1) - 1.0, std::abs(x1 - x0) + 2.0, std::abs(y1 - y0) + 2.0);
    }
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
    const double su = size[view.u] * scale, sv = size[view.v] * scale;
    dimension(cr, view.x0, view.y0 + sv, view.x0 + su, view.y0 + sv, 10.0, number(size[view.u]));
    dimension(cr, view.x0, view.y0, view.x0, view.y0 + sv, 10.0, number(size[view.v]));
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
    cairo_set_font_size(cr, 8.0);
    cairo_move_to(cr, view.x0, view.y0 - 4.0);
    cairo_show_text(cr, names[k]);
  }
  // The joint list.
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_set_font_size(cr, 8.0);
  double y = height - margin - listHeight + 14.0;
  for (std::size_t f = 0; f < features.size() && f < 12; ++f)
  {
    cairo_move_to(cr, margin, y);
    cairo_show_text(cr, features[f].text.c_str());
    y += 12.0;
  }
  if (features.size() > 12)
  {
    cairo_move_to(cr, margin, y);
    cairo_show_text(cr, ("and " + std::to_string(features.size() - 12) + " more: see joints.csv").c_str());
  }
}

} // namespace

Status drawPartDrawings(const Model& model, double millimetresPerUnit, const std::string& pdfPath,
  const std::string& svgFolder, std::vector<std::string>& svgFiles, const std::string& pngFolder)
{
  svgFiles.clear();
  if (!model.analysed || model.parts.empty())
  {
    return Status::error("the model is not analysed or has no parts");
  }
  if (!(millimetresPerUnit > 0.0))
  {
    return Status::error("the millimetres per model unit must be above 0");
  }
  const std::vector<CutListRow> rows = cutList(model);
  cairo_surface_t* pdf = pdfSurface(pdfPath, "Part drawings");
  cairo_t* cr = cairo_create(pdf);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  for (const CutListRow& row : rows)
  {
    const int p = row.parts.front();
    const int count = static_cast<int>(row.parts.size());
    drawPartPage(cr, model, p, count, millimetresPerUnit, pageWidth, pageHeight);
    cairo_show_page(cr);
    if (!svgFolder.empty())
    {
      const std::string file = std::string(p < 10 ? "0" : "") + std::to_string(p) + "_" +
        fileSafeName(model.parts[static_cast<std::size_t>(p)].name) + ".svg";
      cairo_surface_t* svg = cairo_svg_surface_create((svgFolder + "/" + file).c_str(), pageWidth, pageHeight);
      cairo_t* scr = cairo_create(svg);
      cairo_set_source_rgb(scr, 1, 1, 1);
      cairo_paint(scr);
      cairo_select_font_face(scr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
      drawPartPage(scr, model, p, count, millimetresPerUnit, pageWidth, pageHeight);
      if (Status st = finish(svg, scr, svgFolder + "/" + file); !st)
      {
        cairo_destroy(cr);
        cairo_surface_destroy(pdf);
        return st;
      }
      svgFiles.push_back(file);
    }
    if (!pngFolder.empty())
    {
      const std::string file = pngFolder + "/" + std::string(p < 10 ? "0" : "") + std::to_string(p) + "_" +
        fileSafeName(model.parts[static_cast<std::size_t>(p)].name) + ".png";
      if (Status st = writePng(file, pageWidth, pageHeight,
            [&](cairo_t* pcr) { drawPartPage(pcr, model, p, count, millimetresPerUnit, pageWidth, pageHeight); });
          !st)
      {
        cairo_destroy(cr);
        cairo_surface_destroy(pdf);
        return st;
      }
    }
  }
  return finish(pdf, cr, pdfPath);
}

} // namespace mesh2fab
