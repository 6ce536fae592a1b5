// Part analysis against models with known answers.
#include "PartAnalysis.h"
#include "Geometry.h"
#include "Primitives.h"
#include "TestShapes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <map>
#include <cmath>
#include <numeric>
#include <random>

namespace mesh2fab
{
namespace
{

using testing::makePart;

Model oneAndRotated(const TriangleMesh& mesh, unsigned seed, const std::string& name)
{
  Eigen::Affine3d pose = Eigen::Affine3d::Identity();
  pose.linear() = testing::randomRotation(seed);
  pose.translation() = Eigen::Vector3d(0.3, -0.1, 0.2);
  Model model;
  model.parts.push_back(makePart(name, transformed(mesh, pose)));
  return model;
}

TEST(PartAnalysis, RotatedBoardExtentsAndThickness)
{
  for (unsigned seed : { 1u, 7u, 19u })
  {
    Model model = oneAndRotated(makeBox(Eigen::Vector3d(0.40, 0.05, 0.02)), seed, "board");
    Warnings warnings;
    ASSERT_TRUE(analyzeModel(model, PartAnalysisOptions(), warnings).ok());
    const Part& part = model.parts[0];
    EXPECT_NEAR(part.box.extent[0], 0.40, 0.005 * 0.40);
    EXPECT_NEAR(part.box.extent[1], 0.05, 0.005 * 0.05);
    EXPECT_NEAR(part.box.extent[2], 0.02, 0.005 * 0.02);
    EXPECT_NEAR(part.thickness, 0.02, 0.02 * 0.02);
    EXPECT_NEAR(part.areaRatio, 1.0, 1e-9);
    EXPECT_NEAR(part.area, 2 * (0.4 * 0.05 + 0.4 * 0.02 + 0.05 * 0.02), 1e-12);
    EXPECT_EQ(part.shapeClass, ShapeClass::Linear);
    EXPECT_NEAR(model.scale, std::sqrt(0.16 + 0.0025 + 0.0004), 1e-3);
    // A single part is analysed, with a warning.
    EXPECT_EQ(warnings.size(), 1u);
  }
}

TEST(PartAnalysis, StrayTrianglesDoNotStretchTheBox)
{
  // A rail 1.5 m long along x, exported with a collapsed triangle and a small
  // real one of a rail 0.8 m away, and one collapsed onto a line inside it.
  TriangleMesh rail = makeBox(Eigen::Vector3d(1.5, 0.06, 0.04));
  const Eigen::Index v = rail.vertices.rows();
  rail.vertices.conservativeResize(v + 9, 3);
  rail.vertices.row(v + 0) << 0.2, 0.0, 0.8;
  rail.vertices.row(v + 1) << 0.2, 0.0, 0.8; // the same point twice
  rail.vertices.row(v + 2) << 0.3, 0.0, 0.8;
  rail.vertices.row(v + 3) << -0.2, 0.0, 0.80;
  rail.vertices.row(v + 4) << -0.2, 0.03, 0.80;
  rail.vertices.row(v + 5) << -0.19, 0.0, 0.81;
  rail.vertices.row(v + 6) << 0.0, 0.0, 0.0;
  rail.vertices.row(v + 7) << 0.1, 0.0, 0.0;
  rail.vertices.row(v + 8) << 0.2, 0.0, 0.0; // on one line
  const Eigen::Index f = rail.faces.rows();
  rail.faces.conservativeResize(f + 3, 3);
  rail.faces.row(f + 0) << static_cast<int>(v), static_cast<int>(v + 1), static_cast<int>(v + 2);
  rail.faces.row(f + 1) << static_cast<int>(v + 3), static_cast<int>(v + 4), static_cast<int>(v + 5);
  rail.faces.row(f + 2) << static_cast<int>(v + 6), static_cast<int>(v + 7), static_cast<int>(v + 8);
  EXPECT_EQ(uniqueFaces(rail.vertices, rail.faces).rows(), f + 1); // both collapsed triangles dropped
  EXPECT_EQ(withoutStrayPieces(rail.vertices, uniqueFaces(rail.vertices, rail.faces)).rows(), f);
  Model model;
  model.parts.push_back(makePart("rail", rail));
  model.parts.push_back(makePart("post", transformed(makeBox(Eigen::Vector3d(0.04, 0.04, 0.7)),
    Eigen::Affine3d(Eigen::Translation3d(0.0, 0.0, -0.37)))));
  Warnings warnings;
  ASSERT_TRUE(analyzeModel(model, PartAnalysisOptions(), warnings).ok());
  const Part& part = model.parts[0];
  EXPECT_NEAR(part.box.extent[0], 1.5, 1e-6);
  EXPECT_NEAR(part.box.extent[1], 0.06, 1e-6);
  EXPECT_NEAR(part.box.extent[2], 0.04, 1e-6);
  EXPECT_NEAR(part.box.center.norm(), 0.0, 1e-6);
  // The faces the user gave are all kept.
  EXPECT_EQ(part.faces.rows(), f + 3);
}

TEST(PartAnalysis, HollowTubeThicknessIsTheWall)
{
  Model model = oneAndRotated(makeTube(0.0125, 0.011, 0.6, 48), 5, "tube");
  Warnings warnings;
  ASSERT_TRUE(analyzeModel(model, PartAnalysisOptions(), warnings).ok());
  EXPECT_NEAR(model.parts[0].thickness, 0.0015, 0.05 * 0.0015);
}

TEST(PartAnalysis, SolidRodThicknessIsTheDiameter)
{
  Model model = oneAndRotated(makeCylinder(0.006, 0.5, 48), 11, "rod");
  Warnings warnings;
  ASSERT_TRUE(analyzeModel(model, PartAnalysisOptions(), warnings).ok());
  // Rays along the normals of a polygonal cylinder cross it through (near) its axis.
  EXPECT_NEAR(model.parts[0].thickness, 0.012, 0.02 * 0.012);
  EXPECT_EQ(model.parts[0].shapeClass, ShapeClass::Linear);
}

TEST(PartAnalysis, FiveBoxTableContactsAndRepetitions)
{
  Model model = testing::makeFiveBoxTable();
  Warnings warnings;
  ASSERT_TRUE(analyzeModel(model, PartAnalysisOptions(), warnings).ok());
  EXPECT_TRUE(warnings.empty());
  ASSERT_EQ(model.contacts.size(), 4u);
  for (const auto& contact : model.contacts)
  {
    // Leg k to the top (part 4), at the top of leg k.
    EXPECT_EQ(contact.parts[1], 4);
    const Part& leg = model.parts[static_cast<std::size_t>(contact.parts[0])];
    const Eigen::Vector3d legTop = leg.box.center + Eigen::Vector3d(0, 0, 0.35);
    EXPECT_LT((contact.point - legTop).norm(), 0.01);
    EXPECT_NEAR(contact.distance, 0.0, 1e-9);
    // The top is a board: angles with it are N/A.
    EXPECT_TRUE(std::isnan(contact.angle));
  }
  const std::vector<std::array<int, 2>> expected{
    { { 0, 1 } }, { { 0, 2 } }, { { 0, 3 } }, { { 1, 2 } }, { { 1, 3 } }, { { 2, 3 } }
  };
  EXPECT_EQ(model.repetitions, expected);
  EXPECT_EQ(model.parts[4].shapeClass, ShapeClass::Planar);
  EXPECT_EQ(model.parts[0].shapeClass, ShapeClass::Linear);
}

TEST(PartAnalysis, MeetingBoxPairsAreExactlyThoseThatMeet)
{
  // The sweep against every pair, on boxes scattered so that some meet, some
  // touch at a face and some only within the margin.
  std::mt19937_64 generator(11);
  std::uniform_real_distribution<double> at(0.0, 4.0), size(0.05, 0.6);
  std::vector<AlignedBox> boxes(300);
  for (auto& box : boxes)
  {
    box.min = Eigen::Vector3d(at(generator), at(generator), 0.25 * at(generator));
    box.max = box.min + Eigen::Vector3d(size(generator), size(generator), size(generator));
  }
  boxes[1].min = boxes[0].max; // meeting at a corner
  boxes[1].max = boxes[1].min + Eigen::Vector3d::Constant(0.1);
  boxes.push_back(AlignedBox()); // empty: meets nothing
  for (double margin : { 0.0, 0.05 })
  {
    std::vector<std::array<int, 2>> all;
    for (int i = 0; i < static_cast<int>(boxes.size()); ++i)
    {
      for (int j = i + 1; j < static_cast<int>(boxes.size()); ++j)
      {
        if (!boxes[i].empty() && !boxes[j].empty() && boxes[i].inflated(margin).intersects(boxes[j]))
        {
          all.push_back({ { i, j } });
        }
      }
    }
    EXPECT_EQ(meetingBoxPairs(boxes, margin), all) << "margin " << margin;
    EXPECT_GT(all.size(), 100u);
  }
}

TEST(PartAnalysis, TenRowsOfTwentyBlocksHaveTheirContactsAndOneClass)
{
  // 200 equal blocks in ten rows of twenty, each block against the next in
  // its row, the rows 0.1 apart: 190 contacts, each block's with the next in
  // its row only; one class of repetitions, joined as a star around the
  // first block (a class this large is not a clique).
  Model model;
  for (int row = 0; row < 10; ++row)
  {
    for (int k = 0; k < 20; ++k)
    {
      model.parts.push_back(makePart("block " + std::to_string(row) + "-" + std::to_string(k),
        transformed(makeBox(Eigen::Vector3d(0.05, 0.1, 0.08)),
          Eigen::Affine3d(Eigen::Translation3d(0.05 * k, 0.2 * row, 0.0)))));
    }
  }
  Warnings warnings;
  ASSERT_TRUE(analyzeModel(model, PartAnalysisOptions(), warnings).ok());
  std::vector<std::array<int, 2>> expected;
  for (int row = 0; row < 10; ++row)
  {
    for (int k = 0; k + 1 < 20; ++k)
    {
      expected.push_back({ { 20 * row + k, 20 * row + k + 1 } });
    }
  }
  std::vector<std::array<int, 2>> found;
  for (const auto& contact : model.contacts)
  {
    found.push_back(contact.parts);
  }
  EXPECT_EQ(found, expected);
  ASSERT_EQ(model.repetitions.size(), 199u);
  for (std::size_t r = 0; r < model.repetitions.size(); ++r)
  {
    EXPECT_EQ(model.repetitions[r][0], 0);
    EXPECT_EQ(model.repetitions[r][1], static_cast<int>(r) + 1);
  }
}

TEST(PartAnalysis, PartsThatTouchNothing)
{
  Model model;
  model.parts.push_back(makePart("a", makeBox(Eigen::Vector3d(0.1, 0.1, 0.1))));
  model.parts.push_back(makePart("b",
    transformed(makeBox(Eigen::Vector3d(0.1, 0.2, 0.1)),
      Eigen::Affine3d(Eigen::Translation3d(1.0, 0.0, 0.0)))));
  Warnings warnings;
  ASSERT_TRUE(analyzeModel(model, PartAnalysisOptions(), warnings).ok());
  EXPECT_TRUE(model.contacts.empty());
  EXPECT_TRUE(model.repetitions.empty());
  EXPECT_EQ(warnings.size(), 2u); // each part touches nothing
}

TEST(PartAnalysis, CrossingBeamsMeetAtRightAngle)
{
  // Two beams crossing: one along x, one along y resting on it. Neither has a
  // vertex near the crossing, so only dense sampling finds the contact.
  Model model;
  model.parts.push_back(makePart("x", makeBox(Eigen::Vector3d(1.0, 0.04, 0.04))));
  model.parts.push_back(makePart("y",
    transformed(makeBox(Eigen::Vector3d(0.04, 1.0, 0.04)),
      Eigen::Affine3d(Eigen::Translation3d(0.1, 0.0, 0.04)))));
  Warnings warnings;
  ASSERT_TRUE(analyzeModel(model, PartAnalysisOptions(), warnings).ok());
  ASSERT_EQ(model.contacts.size(), 1u);
  EXPECT_NEAR(model.contacts[0].angle, 90.0, 0.5);
  EXPECT_LT((model.contacts[0].point - Eigen::Vector3d(0.1, 0.0, 0.02)).norm(), 0.01);
  EXPECT_EQ(model.repetitions.size(), 1u); // the same beam turned
}

TEST(PartAnalysis, BadInputIsRejected)
{
  Warnings warnings;
  Model empty;
  EXPECT_FALSE(analyzeModel(empty, PartAnalysisOptions(), warnings).ok());

  Model nan;
  nan.parts.push_back(makePart("n", makeBox(Eigen::Vector3d(1, 1, 1))));
  nan.parts[0].vertices(2, 1) = std::nan("");
  const Status s = analyzeModel(nan, PartAnalysisOptions(), warnings);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("NaN"), std::string::npos);

  Model range;
  range.parts.push_back(makePart("r", makeBox(Eigen::Vector3d(1, 1, 1))));
  range.parts[0].faces(0, 0) = 99;
  EXPECT_FALSE(analyzeModel(range, PartAnalysisOptions(), warnings).ok());

  Model flat;
  flat.parts.push_back(makePart("f", makeBox(Eigen::Vector3d(1, 1, 1))));
  flat.parts[0].vertices.setZero();
  EXPECT_FALSE(analyzeModel(flat, PartAnalysisOptions(), warnings).ok());
}

TEST(PartAnalysis, AbortStopsTheAnalysis)
{
  Model model = testing::makeFiveBoxTable();
  Warnings warnings;
  int calls = 0;
  const Status s =
    analyzeModel(model, PartAnalysisOptions(), warnings, [&](double) { return ++calls < 3; });
  EXPECT_TRUE(s.wasAborted());
}

TEST(PartAnalysis, OpenFlatSheetGetsZeroThicknessAndAWarning)
{
  TriangleMesh sheet;
  sheet.vertices.resize(4, 3);
  sheet.vertices << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  sheet.faces.resize(2, 3);
  sheet.faces << 0, 1, 2, 0, 2, 3;
  Model model;
  model.parts.push_back(makePart("sheet", sheet));
  Warnings warnings;
  ASSERT_TRUE(analyzeModel(model, PartAnalysisOptions(), warnings).ok());
  EXPECT_EQ(model.parts[0].thickness, 0.0);
  bool named = false;
  for (const auto& w : warnings)
  {
    named = named || w.find("'sheet'") != std::string::npos;
  }
  EXPECT_TRUE(named);
}

TEST(Geometry, SamplesPickTheFacesAPlainSearchOverTheAreasPicks)
{
  // A fan of 3000 triangles whose areas differ by nine orders of magnitude,
  // with every fifth of zero area, and a face subset: each sample must lie
  // on the face a binary search over the cumulative areas picks for it.
  const int n = 3000;
  Eigen::MatrixX3d vertices(n + 2, 3);
  Eigen::MatrixX3i faces(n, 3);
  std::mt19937_64 sizes(3);
  std::uniform_real_distribution<double> exponent(-9.0, 0.0);
  vertices.row(0) << 0.0, 0.0, 0.0;
  double x = 0.0;
  for (int i = 0; i <= n; ++i)
  {
    x += (i % 5 == 0) ? 0.0 : std::pow(10.0, exponent(sizes));
    vertices.row(i + 1) << x, 1.0, 0.0;
  }
  for (int f = 0; f < n; ++f)
  {
    faces.row(f) << 0, f + 1, f + 2;
  }
  for (const bool subset : { false, true })
  {
    std::vector<int> chosen;
    if (subset)
    {
      for (int f = 7; f < n; f += 3)
      {
        chosen.push_back(f);
      }
    }
    std::vector<int> candidates = chosen;
    if (candidates.empty())
    {
      candidates.resize(static_cast<std::size_t>(n));
      std::iota(candidates.begin(), candidates.end(), 0);
    }
    std::vector<double> cumulative;
    double total = 0.0;
    for (int f : candidates)
    {
      total += triangleArea(vertices, faces, f);
      cumulative.push_back(total);
    }
    std::mt19937_64 drawn(11), replay(11);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    int checked = 0, wrong = 0;
    visitSurfaceSamples(vertices, faces, 200000, drawn,
      [&](const SurfaceSample& s)
      {
        auto it = std::upper_bound(cumulative.begin(), cumulative.end(), uniform(replay) * total);
        if (it == cumulative.end())
        {
          --it;
        }
        const int expected = candidates[static_cast<std::size_t>(it - cumulative.begin())];
        uniform(replay);
        uniform(replay);
        wrong += s.face != expected;
        ++checked;
        return true;
      },
      chosen);
    EXPECT_EQ(checked, 200000);
    EXPECT_EQ(wrong, 0);
    // A visit that stops after 1,000 samples has seen the first 1,000 of
    // the whole draw, and no more.
    std::mt19937_64 whole(5), stopped(5);
    const auto all = sampleSurface(vertices, faces, 3000, whole, chosen);
    std::vector<SurfaceSample> first;
    visitSurfaceSamples(vertices, faces, 3000, stopped,
      [&](const SurfaceSample& s)
      {
        first.push_back(s);
        return first.size() < 1000;
      },
      chosen);
    ASSERT_EQ(first.size(), 1000u);
    for (std::size_t k = 0; k < first.size(); ++k)
    {
      EXPECT_EQ(first[k].face, all[k].face);
      EXPECT_EQ(first[k].position, all[k].position);
    }
  }
}

TEST(Geometry, OffsettingAThinSheetThickensItEvenlyWhicheverWayItsFacesTurn)
{
  // A 100 x 50 x 0.4 mm sheet (metres) as a triangle soup (every face its own
  // three vertices, as a mesh split at its edges is), faces turned inward.
  const TriangleMesh box = makeBox(Eigen::Vector3d(0.1, 0.05, 0.0004));
  Eigen::MatrixX3d soup(3 * box.faces.rows(), 3);
  Eigen::MatrixX3i faces(box.faces.rows(), 3);
  for (Eigen::Index f = 0; f < box.faces.rows(); ++f)
  {
    for (int j = 0; j < 3; ++j)
    {
      soup.row(3 * f + j) = box.vertices.row(box.faces(f, 2 - j));
      faces(f, j) = static_cast<int>(3 * f + j);
    }
  }
  offsetSurface(soup, faces, 0.00005);
  const Eigen::Vector3d extent = soup.colwise().maxCoeff() - soup.colwise().minCoeff();
  // A corner moves along its averaged normal, so the sides grow by a little
  // less than twice the offset; the thin wall, whose faces dominate, by nearly that.
  EXPECT_NEAR(extent[2], 0.0005, 0.00001);
  EXPECT_GT(extent[0], 0.1);
  EXPECT_LT(extent[0], 0.1001 + 1e-9);
  // Still closed: copies of a vertex moved together.
  std::map<std::array<double, 3>, int> positions;
  for (Eigen::Index v = 0; v < soup.rows(); ++v)
  {
    ++positions[{ soup(v, 0), soup(v, 1), soup(v, 2) }];
  }
  EXPECT_EQ(positions.size(), static_cast<std::size_t>(box.vertices.rows()));
}

} // namespace
} // namespace mesh2fab
