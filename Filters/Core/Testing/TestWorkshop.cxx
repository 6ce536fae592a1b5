// The workshop plan: stock, cutting layouts, mass, cost and stability of
// models with known answers.
#include "PartAnalysis.h"
#include "TestShapes.h"
#include "Workshop.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

namespace mesh2fab
{
namespace
{

Model analysed(Model model, Material material, const std::string& category = std::string())
{
  for (Part& part : model.parts)
  {
    part.material = material;
  }
  model.category = category;
  Warnings warnings;
  EXPECT_TRUE(analyzeModel(model, PartAnalysisOptions(), warnings).ok());
  return model;
}

Part boxPart(const std::string& name, const Eigen::Vector3d& size, const Eigen::Vector3d& center)
{
  return testing::makePart(name, transformed(makeBox(size), Eigen::Affine3d(Eigen::Translation3d(center))));
}

WorkshopPlan plan(const Model& model, Warnings& warnings, double mm = 1000.0)
{
  WorkshopOptions options;
  options.millimetresPerUnit = mm;
  WorkshopPlan result;
  EXPECT_TRUE(planWorkshop(model, defaultCatalogue(), options, result, warnings).ok());
  return result;
}

// No two pieces of a sheet overlap (the kerf between them kept), and each
// lies within the sheet's trimmed edges.
void expectDisjointOnSheets(const WorkshopPlan& p)
{
  for (std::size_t s = 0; s < p.sheets.size(); ++s)
  {
    const SheetLayout& sheet = p.sheets[s];
    auto rect = [&](int piece)
    {
      const WorkshopPart& wp = p.parts[piece];
      const double w = wp.rotated ? wp.width : wp.length, h = wp.rotated ? wp.length : wp.width;
      return Eigen::Vector4d(wp.x, wp.y, wp.x + w, wp.y + h);
    };
    for (std::size_t a = 0; a < sheet.pieces.size(); ++a)
    {
      const Eigen::Vector4d ra = rect(sheet.pieces[a]);
      EXPECT_GE(ra[0], sheet.trim - 1e-6);
      EXPECT_GE(ra[1], sheet.trim - 1e-6);
      EXPECT_LE(ra[2], sheet.size[0] - sheet.trim + 1e-6);
      EXPECT_LE(ra[3], sheet.size[1] - sheet.trim + 1e-6);
      EXPECT_EQ(p.parts[sheet.pieces[a]].layout, static_cast<int>(s));
      for (std::size_t b = a + 1; b < sheet.pieces.size(); ++b)
      {
        const Eigen::Vector4d rb = rect(sheet.pieces[b]);
        const bool apart = ra[2] + sheet.kerf <= rb[0] + 1e-6 || rb[2] + sheet.kerf <= ra[0] + 1e-6 ||
          ra[3] + sheet.kerf <= rb[1] + 1e-6 || rb[3] + sheet.kerf <= ra[1] + 1e-6;
        EXPECT_TRUE(apart) << "pieces " << sheet.pieces[a] << " and " << sheet.pieces[b] << " on sheet " << s;
      }
    }
  }
}

TEST(Workshop, TheCompiledInCatalogueParses)
{
  Catalogue c;
  std::ifstream in(std::string(MESH2FAB_SOURCE_DIR) + "/Data/workshop.json");
  std::stringstream text;
  text << in.rdbuf();
  ASSERT_TRUE(parseCatalogue(text.str(), "workshop.json", c).ok());
  EXPECT_EQ(c.sheets.size(), defaultCatalogue().sheets.size());
  EXPECT_EQ(c.lengths.size(), defaultCatalogue().lengths.size());
  EXPECT_EQ(defaultCatalogue().currency, "EUR");
  EXPECT_DOUBLE_EQ(defaultCatalogue().kerf[1], 3.2);
  EXPECT_EQ(defaultCatalogue().sheets[0].sizes[0], Eigen::Vector2d(2440, 1220));
}

TEST(Workshop, ABadCatalogueIsNamedWithItsFault)
{
  Catalogue c;
  EXPECT_NE(parseCatalogue("{", "x.json", c).message().find("not JSON"), std::string::npos);
  EXPECT_NE(parseCatalogue("{}", "x.json", c).message().find("\"sheets\""), std::string::npos);
  const std::string noDensity =
    R"({"sheets": [{"name": "ply", "material": "wood", "sizes": [[2440, 1220]], "thicknesses": [18]}], "lengths": []})";
  EXPECT_NE(parseCatalogue(noDensity, "x.json", c).message().find("'ply' needs a density"), std::string::npos);
  const std::string badProfile =
    R"({"sheets": [], "lengths": [{"name": "oak", "material": "wood", "density": 700, "profile": "hexagon", "lengths": [2000], "sections": [[20, 40]]}]})";
  EXPECT_NE(parseCatalogue(badProfile, "x.json", c).message().find("unknown profile 'hexagon'"), std::string::npos);
  const std::string badMaterial =
    R"({"sheets": [{"name": "glass", "material": "glass", "density": 2500, "sizes": [[1, 1]], "thicknesses": [4]}], "lengths": []})";
  EXPECT_NE(parseCatalogue(badMaterial, "x.json", c).message().find("wood or metal"), std::string::npos);
  EXPECT_FALSE(readCatalogue("/nonexistent/catalogue.json", c).ok());
}

TEST(Workshop, BinPackingIsExactOnSmallCases)
{
  // Against the least count found by a search over all subsets.
  std::mt19937 random(7);
  std::uniform_real_distribution<double> size(0.1, 0.7);
  for (int trial = 0; trial < 40; ++trial)
  {
    const int n = 9;
    std::vector<double> items(n);
    for (double& s : items)
    {
      s = size(random);
    }
    const int full = (1 << n) - 1;
    std::vector<int> least(full + 1, 1 << 20);
    least[0] = 0;
    for (int mask = 1; mask <= full; ++mask)
    {
      const int low = mask & -mask;
      for (int sub = mask; sub; sub = (sub - 1) & mask)
      {
        if (!(sub & low))
        {
          continue;
        }
        double total = 0.0;
        for (int i = 0; i < n; ++i)
        {
          total += (sub >> i & 1) ? items[i] : 0.0;
        }
        if (total <= 1.0)
        {
          least[mask] = std::min(least[mask], least[mask ^ sub] + 1);
        }
      }
    }
    std::vector<std::vector<int>> bins;
    bool optimal = false;
    EXPECT_EQ(packBins(items, 1.0, 1000000, bins, optimal), least[full]) << "trial " << trial;
    EXPECT_TRUE(optimal);
    std::vector<int> seen(n, 0);
    for (const std::vector<int>& bin : bins)
    {
      double total = 0.0;
      for (int i : bin)
      {
        total += items[i];
        ++seen[i];
      }
      EXPECT_LE(total, 1.0 + 1e-9);
    }
    EXPECT_EQ(seen, std::vector<int>(n, 1));
  }
}

TEST(Workshop, AFiveBoxTableIsOneSheetAndOneLength)
{
  Warnings warnings;
  const Model table = analysed(testing::makeFiveBoxTable(), Material::Wood, "Table");
  const WorkshopPlan p = plan(table, warnings);
  ASSERT_EQ(p.parts.size(), 5u);
  for (int leg = 0; leg < 4; ++leg)
  {
    // A 50 x 50 leg is planed from the smallest section that covers it.
    EXPECT_EQ(p.parts[leg].kind, StockKind::Length);
    EXPECT_EQ(p.parts[leg].stock, "planed pine (PAR) 58 x 58");
    EXPECT_NEAR(p.parts[leg].length, 700.0, 1e-6);
    // 50 x 50 x 700 mm of pine at 500 kg/m3.
    EXPECT_NEAR(p.parts[leg].mass, 0.05 * 0.05 * 0.7 * 500.0, 1e-6);
  }
  EXPECT_EQ(p.parts[4].kind, StockKind::Sheet);
  EXPECT_EQ(p.parts[4].stock, "birch plywood 30 mm");
  ASSERT_EQ(p.sheets.size(), 1u);
  ASSERT_EQ(p.bars.size(), 1u);
  // Four legs of 700 and their kerfs fit one 3000 length (two of 2400 would be more).
  EXPECT_DOUBLE_EQ(p.bars[0].stockLength, 3000.0);
  EXPECT_EQ(p.bars[0].pieces.size(), 4u);
  ASSERT_EQ(p.purchases.size(), 2u);
  EXPECT_EQ(p.purchases[0].item, "birch plywood 30 mm");
  EXPECT_EQ(p.purchases[0].size, "2440 x 1220");
  EXPECT_EQ(p.purchases[0].count, 1);
  EXPECT_NEAR(p.purchases[0].used, 1000.0 * 600.0 / (2440.0 * 1220.0), 1e-9);
  EXPECT_EQ(p.purchases[1].item, "planed pine (PAR) 58 x 58");
  EXPECT_EQ(p.purchases[1].size, "3000");
  EXPECT_EQ(p.purchases[1].count, 1);
  EXPECT_TRUE(p.purchases[1].optimal);
  EXPECT_NEAR(p.lengthUsed, 2800.0 / 3000.0, 1e-9);
  // The sheet at 1700 per m3, the length of 58 x 58 at 900.
  EXPECT_NEAR(p.purchases[0].cost, 2.44 * 1.22 * 0.03 * 1700.0, 1e-6);
  EXPECT_NEAR(p.purchases[1].cost, 3.0 * 0.058 * 0.058 * 900.0, 1e-6);
  EXPECT_NEAR(p.mass, 4 * 0.05 * 0.05 * 0.7 * 500.0 + 1.0 * 0.6 * 0.03 * 680.0, 1e-6);
  EXPECT_EQ(p.oversize, 0);
  expectDisjointOnSheets(p);

  // Stands: the centre of mass over the legs' square, 250 mm from its long edges.
  const Stability& st = p.stability;
  ASSERT_TRUE(st.known);
  const double legMass = 4 * 0.05 * 0.05 * 0.7 * 500.0, topMass = 1.0 * 0.6 * 0.03 * 680.0;
  const double height = (legMass * 350.0 + topMass * 715.0) / (legMass + topMass);
  EXPECT_NEAR(st.height, height, 1e-6);
  EXPECT_EQ(st.support.size(), 4u);
  EXPECT_NEAR(st.tippingAngle, std::atan2(250.0, height) * 180.0 / M_PI, 1e-6);
  EXPECT_TRUE(st.tippingDirection == "towards +Y" || st.tippingDirection == "towards -Y");
  // 500 N on a corner of the top, 50 mm beyond the legs: the weight still wins.
  ASSERT_EQ(st.loads.size(), 1u);
  const double weight = (legMass + topMass) * 9.81;
  EXPECT_NEAR(st.loads[0].margin, (weight * 250.0 - 500.0 * 50.0) / (weight + 500.0), 1e-6);
  EXPECT_FALSE(st.loads[0].tips);
  EXPECT_TRUE(st.stable);
  EXPECT_TRUE(warnings.empty());
}

TEST(Workshop, ABoardLongerThanAnySheetIsFlagged)
{
  Model model;
  model.parts.push_back(boxPart("shelf", Eigen::Vector3d(3.0, 0.4, 0.018), Eigen::Vector3d(0, 0, 0.5)));
  model.parts.push_back(boxPart("side", Eigen::Vector3d(0.018, 0.4, 0.5), Eigen::Vector3d(1.491, 0, 0.25)));
  model.parts.push_back(boxPart("side2", Eigen::Vector3d(0.018, 0.4, 0.5), Eigen::Vector3d(-1.491, 0, 0.25)));
  Warnings warnings;
  const WorkshopPlan p = plan(analysed(model, Material::Wood, "Shelf"), warnings);
  EXPECT_TRUE(p.parts[0].oversize);
  EXPECT_NE(p.parts[0].oversizeReason.find("larger than any sheet of birch plywood"), std::string::npos);
  EXPECT_NE(p.parts[0].oversizeReason.find("splined or biscuit joint"), std::string::npos);
  EXPECT_EQ(p.parts[0].layout, -1);
  EXPECT_FALSE(p.parts[1].oversize);
  EXPECT_EQ(p.oversize, 1);
  bool named = false;
  for (const std::string& w : warnings)
  {
    named = named || w.find("Part 'shelf' is larger than any sheet") != std::string::npos;
  }
  EXPECT_TRUE(named);
}

TEST(Workshop, ATallNarrowCabinetTipsAndIsReported)
{
  // 400 wide, 300 deep, 2000 tall, of 18 mm boards.
  Model model;
  const double t = 0.018, w = 0.4, d = 0.3, h = 2.0;
  model.parts.push_back(boxPart("left", Eigen::Vector3d(t, d, h), Eigen::Vector3d(-0.5 * (w - t), 0, 0.5 * h)));
  model.parts.push_back(boxPart("right", Eigen::Vector3d(t, d, h), Eigen::Vector3d(0.5 * (w - t), 0, 0.5 * h)));
  model.parts.push_back(boxPart("bottom", Eigen::Vector3d(w - 2 * t, d, t), Eigen::Vector3d(0, 0, 0.5 * t)));
  model.parts.push_back(boxPart("top", Eigen::Vector3d(w - 2 * t, d, t), Eigen::Vector3d(0, 0, h - 0.5 * t)));
  // A box has no feet to tell its up direction by: the model says it.
  model.up = Eigen::Vector3d::UnitZ();
  Warnings warnings;
  const WorkshopPlan p = plan(analysed(model, Material::Wood, "Cabinet"), warnings);
  const Stability& st = p.stability;
  ASSERT_TRUE(st.known);
  // The centre of mass is 1000 mm up and 150 mm from the front and back edges.
  EXPECT_NEAR(st.height, 1000.0, 1e-6);
  EXPECT_NEAR(st.tippingAngle, std::atan2(150.0, 1000.0) * 180.0 / M_PI, 1e-6);
  EXPECT_TRUE(st.tippingDirection == "towards +Y" || st.tippingDirection == "towards -Y");
  EXPECT_NEAR(st.tippingForce, p.mass * 9.81 * 150.0 / 2000.0, 1e-6);
  EXPECT_FALSE(st.stable);
  bool reported = false;
  for (const std::string& warning : warnings)
  {
    reported = reported || warning.find("The model tips towards ") != std::string::npos;
  }
  EXPECT_TRUE(reported);
  // Four boards of 18 mm birch plywood on one sheet, no two overlapping.
  // Two 2000 x 300 sides along the grain, the 364 x 300 boards beside them: one sheet.
  ASSERT_EQ(p.sheets.size(), 1u);
  expectDisjointOnSheets(p);
}

TEST(Workshop, ASitterOnTheFrontOfAStoolWithShortLegsTipsIt)
{
  // A stool whose seat is set off its legs: a 1000 N sitter on the seat's
  // centre, 130 mm beyond the legs, tips it.
  Model model;
  const double leg = 0.04, height = 0.45;
  for (int sx : { -1, 1 })
  {
    for (int sy : { -1, 1 })
    {
      model.parts.push_back(boxPart("leg", Eigen::Vector3d(leg, leg, height),
        Eigen::Vector3d(sx * 0.05, sy * 0.05, 0.5 * height)));
    }
  }
  model.parts.push_back(boxPart("seat", Eigen::Vector3d(0.4, 0.4, 0.02), Eigen::Vector3d(0.2, 0.0, height + 0.01)));
  Warnings warnings;
  const WorkshopPlan p = plan(analysed(model, Material::Wood, "Chair"), warnings);
  const Stability& st = p.stability;
  ASSERT_TRUE(st.known);
  ASSERT_GE(st.loads.size(), 1u);
  EXPECT_NE(st.loads[0].name.find("sitter on the centre of 'seat'"), std::string::npos);
  EXPECT_TRUE(st.loads[0].tips);
  EXPECT_EQ(st.loads[0].direction, "towards +X");
  // The legs' outer faces are at x = 0.07; the seat's centre at 0.2.
  const double weight = p.mass * 9.81;
  const double cx = st.centreOfMass.x() * 1000.0;
  EXPECT_NEAR(st.loads[0].margin, (weight * (70.0 - cx) + 1000.0 * (70.0 - 200.0)) / (weight + 1000.0), 1e-6);
  EXPECT_FALSE(st.stable);
}

TEST(Workshop, ATableWithAShortLegRocksOntoItAndSaysWhich)
{
  // Leg 0 (at -x, -y) 10 mm short of the floor, the top moved 80 mm towards
  // it along x and y: the centre of mass leaves the other three feet.
  Model table = testing::makeFiveBoxTable();
  for (Eigen::Index v = 0; v < table.parts[0].vertices.rows(); ++v)
  {
    if (table.parts[0].vertices(v, 2) < 0.35)
    {
      table.parts[0].vertices(v, 2) += 0.01;
    }
  }
  table.parts[4].vertices.rowwise() += Eigen::RowVector3d(-0.08, -0.08, 0.0);
  table.up = Eigen::Vector3d::UnitZ();
  Warnings warnings;
  const WorkshopPlan p = plan(analysed(table, Material::Wood, "Table"), warnings);
  const Stability& st = p.stability;
  ASSERT_TRUE(st.known);
  EXPECT_TRUE(st.rocks);
  EXPECT_EQ(st.support.size(), 4u); // the four feet, the short one with them
  EXPECT_GT(st.tippingAngle, 0.0);
  bool said = false;
  for (const std::string& w : warnings)
  {
    said = said || (w.find("The model rocks") != std::string::npos && w.find("'leg0' (10 mm)") != std::string::npos);
  }
  EXPECT_TRUE(said);
}

TEST(Workshop, ASteelTubeIsCutFromTubeOfItsDiameterAndWall)
{
  Model model;
  for (int k = 0; k < 3; ++k)
  {
    model.parts.push_back(testing::makePart("rail" + std::to_string(k),
      transformed(makeTube(0.0125, 0.011, 2.5, 48), Eigen::Affine3d(Eigen::Translation3d(0.1 * k, 0, 0)))));
  }
  Warnings warnings;
  const WorkshopPlan p = plan(analysed(model, Material::Metal), warnings);
  for (const WorkshopPart& wp : p.parts)
  {
    EXPECT_EQ(wp.kind, StockKind::Length);
    EXPECT_EQ(wp.stock, "steel round tube diameter 25 x 1.5");
    // The wall ring's volume at 7850 kg/m3.
    EXPECT_NEAR(wp.mass, M_PI * (0.0125 * 0.0125 - 0.011 * 0.011) * 2.5 * 7850.0, 0.02 * wp.mass);
  }
  // Three of 2500 need two 6 m lengths.
  ASSERT_EQ(p.purchases.size(), 1u);
  EXPECT_EQ(p.purchases[0].count, 2);
  EXPECT_TRUE(p.purchases[0].optimal);
}

TEST(Workshop, GeneratedFurnitureIsPlacedWithoutOverlapsAndDrawn)
{
  const std::vector<Model> models = testing::generatedModels(11, 1);
  int placed = 0;
  for (const Model& model : models)
  {
    Warnings warnings;
    const WorkshopPlan p = plan(model, warnings, 1000.0);
    expectDisjointOnSheets(p);
    for (const WorkshopPart& wp : p.parts)
    {
      if (wp.kind == StockKind::Sheet || wp.kind == StockKind::Length)
      {
        EXPECT_TRUE(wp.oversize || wp.layout >= 0) << model.parts[wp.part].name;
        placed += wp.layout >= 0;
      }
    }
    for (const BarLayout& bar : p.bars)
    {
      EXPECT_LE(bar.usedLength + bar.kerf * (bar.pieces.size() - 1), bar.stockLength + 1e-6);
    }
    EXPECT_GT(p.mass, 0.0);
    EXPECT_TRUE(p.stability.known);
  }
  EXPECT_GT(placed, 50);
  // The diagrams of the last model, in all three forms.
  Warnings warnings;
  const WorkshopPlan p = plan(models.back(), warnings, 1000.0);
  std::vector<std::string> names;
  for (const Part& part : models.back().parts)
  {
    names.push_back(part.name);
  }
  const std::string base = ::testing::TempDir() + "mesh2fab_cutting";
  ASSERT_TRUE(drawCuttingDiagrams(p, names, base + ".svg", base + ".pdf", base + ".png").ok());
  std::ifstream svg(base + ".svg");
  std::stringstream text;
  text << svg.rdbuf();
  EXPECT_NE(text.str().find("<svg"), std::string::npos);
  std::ifstream pdf(base + ".pdf");
  std::string head(4, ' ');
  pdf.read(&head[0], 4);
  EXPECT_EQ(head, "%PDF");
  for (const char* ext : { ".svg", ".pdf", ".png" })
  {
    std::remove((base + ext).c_str());
  }
}

} // namespace
} // namespace mesh2fab
