// The assembly order of models with known answers: tenons slide into their
// mortises, half laps drop onto each other, an apron slides off its dowels,
// a part shut in a box cannot come out.
#include "Assembly.h"
#include "JointForming.h"
#include "PartAnalysis.h"
#include "TestShapes.h"

#include <gtest/gtest.h>

namespace mesh2fab
{
namespace
{

Model formed(Model model)
{
  JointFormingReport report;
  Warnings warnings;
  EXPECT_TRUE(formJoints(model, JointFormingOptions(), report, warnings).ok());
  EXPECT_EQ(report.skippedContacts.size(), 0u);
  return model;
}

AssemblyPlan plan(const Model& model, Warnings& warnings)
{
  AssemblyPlan result;
  EXPECT_TRUE(planAssembly(model, AssemblyOptions(), result, warnings).ok());
  return result;
}

int stepOf(const AssemblyPlan& p, int part)
{
  for (std::size_t s = 0; s < p.steps.size(); ++s)
  {
    if (p.steps[s].part == part)
    {
      return static_cast<int>(s);
    }
  }
  return -1;
}

TEST(Assembly, TenonedLegsGoUpIntoTheTop)
{
  Model table = testing::makeFiveBoxTable();
  for (Part& part : table.parts)
  {
    part.material = Material::Wood;
  }
  Warnings warnings;
  ASSERT_TRUE(analyzeModel(table, PartAnalysisOptions(), warnings).ok());
  for (Contact& contact : table.contacts)
  {
    contact.jointType = "mortise_and_tenon";
    contact.tenonPart = std::min(contact.parts[0], contact.parts[1]);
    contact.mortisePart = 4;
  }
  table.jointsInferred = true;
  table = formed(table);
  const AssemblyPlan p = plan(table, warnings);
  ASSERT_TRUE(p.complete) << p.reason;
  ASSERT_EQ(p.steps.size(), 5u);
  // The top is the base; each leg moves up along its tenon into it.
  EXPECT_EQ(p.steps[0].part, 4);
  EXPECT_EQ(p.steps[0].direction, Eigen::Vector3d::Zero());
  for (std::size_t s = 1; s < 5; ++s)
  {
    EXPECT_LT(p.steps[s].part, 4);
    EXPECT_NEAR(p.steps[s].direction.z(), 1.0, 1e-9);
    EXPECT_EQ(p.steps[s].contacts.size(), 1u);
    EXPECT_NE(p.steps[s].text.find("along +Z onto 'top' (mortise_and_tenon)"), std::string::npos)
      << p.steps[s].text;
  }
  // Exploded, each leg hangs below its place.
  const std::vector<Eigen::Vector3d> offsets = explodedOffsets(table, p);
  EXPECT_EQ(offsets[4], Eigen::Vector3d::Zero());
  EXPECT_LT(offsets[0].z(), 0.0);
}

TEST(Assembly, HalfLapsGoTogetherAcrossTheirLength)
{
  Model model = formed(testing::joined(testing::boxPart("along_x", { -0.3, -0.02, 0.0 }, { 0.3, 0.02, 0.04 }),
    testing::boxPart("along_y", { -0.02, -0.3, 0.0 }, { 0.02, 0.3, 0.04 }), "half_lap"));
  Warnings warnings;
  const AssemblyPlan p = plan(model, warnings);
  ASSERT_TRUE(p.complete) << p.reason;
  ASSERT_EQ(p.steps.size(), 2u);
  // Only up or down: sideways, each notch holds the other.
  EXPECT_NEAR(std::abs(p.steps[1].direction.z()), 1.0, 1e-9);
}

TEST(Assembly, AnApronSlidesOntoItsDowelsAfterThemAlong)
{
  Model model = formed(testing::joined(testing::boxPart("leg", { 0.0, 0.0, 0.0 }, { 0.04, 0.04, 0.5 }),
    testing::boxPart("apron", { 0.04, 0.01, 0.38 }, { 0.34, 0.03, 0.46 }), "dowel"));
  ASSERT_EQ(model.parts.size(), 4u); // two dowels added
  Warnings warnings;
  const AssemblyPlan p = plan(model, warnings);
  ASSERT_TRUE(p.complete) << p.reason;
  // The dowels go into the leg before the apron goes onto them, along the
  // dowels (x): the leg is the base.
  EXPECT_EQ(p.steps[0].part, 0);
  const int apron = stepOf(p, 1);
  EXPECT_GT(apron, stepOf(p, 2));
  EXPECT_GT(apron, stepOf(p, 3));
  EXPECT_NEAR(p.steps[apron].direction.x(), -1.0, 1e-5);
  EXPECT_EQ(p.steps[apron].text, "Move 'apron' along -X onto 'leg' (dowel).");
}

TEST(Assembly, APartShutInABoxIsNamedAsBlocked)
{
  // A hollow box (its inside faces turned in) with a block inside it.
  const TriangleMesh outer = makeBox(Eigen::Vector3d(0.4, 0.4, 0.4));
  const TriangleMesh inner =
    transformed(makeBox(Eigen::Vector3d(0.36, 0.36, 0.36)), Eigen::Affine3d(Eigen::Scaling(-1.0, 1.0, 1.0)));
  Model model;
  model.parts.push_back(testing::makePart("box", merged(outer, inner)));
  model.parts.push_back(testing::makePart("block", makeBox(Eigen::Vector3d(0.2, 0.2, 0.2))));
  Warnings warnings;
  ASSERT_TRUE(analyzeModel(model, PartAnalysisOptions(), warnings).ok());
  warnings.clear();
  const AssemblyPlan p = plan(model, warnings);
  EXPECT_FALSE(p.complete);
  EXPECT_EQ(p.blocked, (std::vector<int>{ 0, 1 }));
  EXPECT_NE(p.reason.find("'block' is held by 'box'"), std::string::npos) << p.reason;
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("No assembly order"), std::string::npos);
}

TEST(Assembly, BadInputIsRefused)
{
  AssemblyPlan p;
  Warnings warnings;
  EXPECT_FALSE(planAssembly(Model(), AssemblyOptions(), p, warnings).ok());
  Model raw = testing::makeFiveBoxTable();
  EXPECT_NE(planAssembly(raw, AssemblyOptions(), p, warnings).message().find("not analysed"), std::string::npos);
}

} // namespace
} // namespace mesh2fab
