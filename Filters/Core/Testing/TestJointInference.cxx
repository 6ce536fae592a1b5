// Joint inference on generated models left out of the database.
#include "JointInference.h"
#include "Joints.h"
#include "TestShapes.h"
#include "Training.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mesh2fab
{
namespace
{

const TrainedDatabase& database()
{
  static TrainedDatabase trained = []
  {
    TrainedDatabase t;
    Warnings warnings;
    EXPECT_TRUE(
      trainDatabase(testing::generatedModels(4000, 4), TrainingOptions(), t, warnings).ok());
    return t;
  }();
  return trained;
}

int partNamed(const Model& model, const std::string& name)
{
  for (int p = 0; p < model.numberOfParts(); ++p)
  {
    if (model.parts[static_cast<std::size_t>(p)].name == name)
    {
      return p;
    }
  }
  return -1;
}

TEST(JointInference, LegsAndApronsAreMortiseAndTenonWithTheLegAsMortise)
{
  int checked = 0, tenons = 0;
  for (std::uint64_t seed : { 8101u, 8102u, 8103u, 8104u, 8105u })
  {
    for (auto category : { FurnitureCategory::Table, FurnitureCategory::Chair })
    {
      Model model = testing::generatedModels(seed, 1, { category }, { FurnitureStyle::Wood })[0];
      if (partNamed(model, "front_apron") < 0)
      {
        continue; // a trestle table, or a chair of factory-assembled frames
      }
      const Model tagged = model;
      Warnings warnings;
      ASSERT_TRUE(inferJoints(model, database(), JointInferenceOptions(), warnings).ok());
      EXPECT_TRUE(model.jointsInferred);
      const int apron = partNamed(model, "front_apron");
      for (std::size_t c = 0; c < model.contacts.size(); ++c)
      {
        const Contact& contact = model.contacts[c];
        if (contact.parts[0] != apron && contact.parts[1] != apron)
        {
          continue;
        }
        const int other = contact.parts[0] == apron ? contact.parts[1] : contact.parts[0];
        if (model.parts[static_cast<std::size_t>(other)].name.find("leg") == std::string::npos ||
          tagged.contacts[c].jointType != "mortise_and_tenon")
        {
          continue; // (a table on bolted legs)
        }
        ++checked;
        // The database also bolts rails to legs (factory-assembled frames)
        // and dowels them (a chair's legs and aprons, one time in five), as
        // makers do: a few such contacts are taken for those.
        if (contact.jointType != "mortise_and_tenon")
        {
          EXPECT_TRUE(contact.jointType == "bolt" || contact.jointType == "dowel")
            << contact.jointType << ", " << categoryName(category) << " seed " << seed;
          continue;
        }
        ++tenons;
        EXPECT_EQ(contact.tenonPart, apron);
        EXPECT_EQ(contact.mortisePart, other);
        EXPECT_GT(contact.jointConfidence, 0.5);
      }
    }
  }
  EXPECT_GE(checked, 8);
  EXPECT_GE(tenons, 0.75 * checked) << tenons << " of " << checked;
}

TEST(JointInference, MetalToMetalContactsAreWelded)
{
  // Every contact the generator welded (tube to tube) is inferred a weld.
  int welds = 0, tagged = 0;
  for (std::uint64_t seed : { 8201u, 8202u, 8203u })
  {
    for (auto category :
      { FurnitureCategory::Chair, FurnitureCategory::Table, FurnitureCategory::Bed })
    {
      Model model = testing::generatedModels(seed, 1, { category }, { FurnitureStyle::Metal })[0];
      const Model truth = model;
      Warnings warnings;
      ASSERT_TRUE(inferJoints(model, database(), JointInferenceOptions(), warnings).ok());
      for (std::size_t c = 0; c < model.contacts.size(); ++c)
      {
        JointKind kind;
        ASSERT_TRUE(parseJointTag(model.contacts[c].jointType, kind));
        const JointInfo& info = jointVocabulary()[static_cast<std::size_t>(kind)];
        EXPECT_TRUE(info.metalMetal)
          << "a joint metal cannot take: " << model.contacts[c].jointType;
        if (truth.contacts[c].jointType == "weld")
        {
          ++tagged;
          welds += model.contacts[c].jointType == "weld";
        }
      }
    }
  }
  ASSERT_GT(tagged, 20);
  EXPECT_GE(welds, 0.9 * tagged) << welds << " of " << tagged;
}

// A 0.06 x 0.04 post and a rail of section 0.04 x 0.025 along x (sections
// of unequal sides, so that their boxes' axes are each one way) that meet at
// the post's middle with the rail's end (a butt) or, higher up, with the
// rail's middle against the post's side (a lap).
Model postAndRail(bool butt, double railLength, const std::string& type)
{
  using testing::boxPart;
  Part post = boxPart("post", { 0.0, 0.0, 0.0 }, { 0.06, 0.04, 1.0 });
  if (butt)
  {
    return testing::joined(std::move(post),
      boxPart("rail", { 0.06, 0.0, 0.4875 }, { 0.06 + railLength, 0.04, 0.5125 }),
      type);
  }
  // Its barycentre 0.28 from the post's, as the butt's with a 0.5 rail.
  const double z = 0.5 + std::sqrt(0.28 * 0.28 - 0.04 * 0.04);
  return testing::joined(std::move(post),
    boxPart("rail",
      { 0.03 - 0.5 * railLength, 0.04, z - 0.0125 },
      { 0.03 + 0.5 * railLength, 0.08, z + 0.0125 }),
    type);
}

TEST(JointInference, AButtIsToldFromALapByWhereTheContactLies)
{
  // The database: a butt of a 0.6 rail, screwed, and a lap whose boxes and
  // barycentre distance are those of a butt of a 0.5 rail, halved.
  TrainedDatabase trained;
  Warnings warnings;
  ASSERT_TRUE(trainDatabase({ postAndRail(true, 0.6, "screw"), postAndRail(false, 0.5, "half_lap") },
    TrainingOptions(), trained, warnings)
                .ok());
  ASSERT_EQ(trained.contacts.size(), 2u);
  // Where the contact lies along the post and along the rail.
  EXPECT_NEAR(trained.contacts[0].endness[0], 0.0, 0.05);
  EXPECT_NEAR(trained.contacts[0].endness[1], 1.0, 0.05);
  EXPECT_NEAR(trained.contacts[1].endness[0], 0.55, 0.05);
  EXPECT_NEAR(trained.contacts[1].endness[1], 0.0, 0.05);

  for (bool butt : { true, false })
  {
    Model query = postAndRail(butt, 0.5, "");
    ASSERT_TRUE(inferJoints(query, trained, JointInferenceOptions(), warnings).ok());
    EXPECT_EQ(query.contacts[0].jointType, butt ? "screw" : "half_lap") << (butt ? "the butt" : "the lap");
    // The paper's potential sees only the boxes and the distance: the butt
    // of a 0.5 rail is nearer the lap than the butt of a 0.6 one.
    Model paper = postAndRail(butt, 0.5, "");
    JointInferenceOptions options;
    options.sigmaEndness = 0.0;
    ASSERT_TRUE(inferJoints(paper, trained, options, warnings).ok());
    EXPECT_EQ(paper.contacts[0].jointType, "half_lap") << (butt ? "the butt" : "the lap");
  }
}

TEST(JointInference, BadInput)
{
  Model model =
    testing::generatedModels(8301, 1, { FurnitureCategory::Chair }, { FurnitureStyle::Wood })[0];
  Warnings warnings;
  Model unknown = model;
  unknown.parts[0].material = Material::Unknown;
  EXPECT_FALSE(inferJoints(unknown, database(), JointInferenceOptions(), warnings).ok());
  Model raw = testing::makeFiveBoxTable();
  EXPECT_FALSE(inferJoints(raw, database(), JointInferenceOptions(), warnings).ok());
  TrainedDatabase untagged = database();
  for (auto& c : untagged.contacts)
  {
    c.jointType.clear();
  }
  EXPECT_FALSE(inferJoints(model, untagged, JointInferenceOptions(), warnings).ok());
}

} // namespace
} // namespace mesh2fab
