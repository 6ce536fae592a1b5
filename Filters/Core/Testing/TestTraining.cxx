// Training of a database: k-means, histograms, pair tables, and the cache
// (trained databases and database models).
#include "BinaryFile.h"
#include "Furniture.h"
#include "ModelFile.h"
#include "PartAnalysis.h"
#include "TestShapes.h"
#include "Training.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <thread>

#include <dirent.h>
#include <sys/stat.h>
#include <utime.h>

namespace mesh2fab
{
namespace
{

std::vector<Model> smallDatabase(int perKind = 2)
{
  return testing::generatedModels(100,
    perKind,
    { FurnitureCategory::Chair, FurnitureCategory::Table },
    { FurnitureStyle::Wood, FurnitureStyle::Metal });
}

TEST(KMeans, SeparatedClustersAreFound)
{
  std::mt19937 random(4);
  std::normal_distribution<double> noise(0.0, 0.01);
  const Eigen::Vector2d truth[3] = { { 0, 0 }, { 1, 0 }, { 0, 1 } };
  Eigen::MatrixXd points(300, 2);
  for (int i = 0; i < 300; ++i)
  {
    points.row(i) = (truth[i % 3] + Eigen::Vector2d(noise(random), noise(random))).transpose();
  }
  Eigen::MatrixXd centers;
  const auto label = kmeans(points, 3, 100, 7, centers);
  for (int i = 3; i < 300; ++i)
  {
    EXPECT_EQ(label[static_cast<std::size_t>(i)], label[static_cast<std::size_t>(i % 3)]);
  }
  for (const auto& t : truth)
  {
    double best = 1e9;
    for (int c = 0; c < 3; ++c)
    {
      best = std::min(best, (centers.row(c).transpose() - t).norm());
    }
    EXPECT_LT(best, 0.01);
  }
}

TEST(Training, HistogramsCandidatesAndPairTables)
{
  const std::vector<Model> models = smallDatabase();
  TrainingOptions options;
  options.clusters = 12;
  TrainedDatabase trained;
  Warnings warnings;
  ASSERT_TRUE(trainDatabase(models, options, trained, warnings).ok());
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(trained.numberOfModels, 8);
  EXPECT_EQ(trained.candidates.size(), 12u);
  for (int c : trained.candidates)
  {
    EXPECT_TRUE(trained.parts[static_cast<std::size_t>(c)].representative);
  }
  // Wood meets wood at right angles: the last bin (85-90 degrees) is the peak.
  ASSERT_EQ(trained.angleHistograms[0].size(), 18u);
  EXPECT_DOUBLE_EQ(trained.angleHistograms[0].back(), 1.0);
  EXPECT_DOUBLE_EQ(trained.feasibility(Material::Wood, 89.0), 1.0);
  EXPECT_LT(trained.feasibility(Material::Wood, 47.0), 0.2);
  // Joint clusters: every tagged contact is in the cluster of its type.
  std::size_t tagged = 0;
  for (const auto& [type, members] : trained.jointClusters)
  {
    for (int c : members)
    {
      EXPECT_EQ(trained.contacts[static_cast<std::size_t>(c)].jointType, type);
    }
    tagged += members.size();
  }
  EXPECT_EQ(tagged, trained.contacts.size());
  // The tables against the sum of equ:reform_contact written out.
  for (int mi = 0; mi < 2; ++mi)
  {
    for (int mj = 0; mj < 2; ++mj)
    {
      const Material Mi = mi ? Material::Metal : Material::Wood;
      const Material Mj = mj ? Material::Metal : Material::Wood;
      for (int a : { 0, 5 })
      {
        for (int bb : { 3, 11 })
        {
          const auto& pa =
            trained
              .parts[static_cast<std::size_t>(trained.candidates[static_cast<std::size_t>(a)])];
          const auto& pb =
            trained
              .parts[static_cast<std::size_t>(trained.candidates[static_cast<std::size_t>(bb)])];
          double sum = 0.0;
          for (const auto& contact : trained.contacts)
          {
            for (int order = 0; order < 2; ++order)
            {
              const auto& u =
                trained
                  .parts[static_cast<std::size_t>(contact.parts[static_cast<std::size_t>(order)])];
              const auto& v = trained.parts[static_cast<std::size_t>(
                contact.parts[static_cast<std::size_t>(1 - order)])];
              if (u.material == Mi && v.material == Mj)
              {
                sum += rhoObb(pa.features, u.features, options.similarity) *
                  rhoObb(pb.features, v.features, options.similarity);
              }
            }
          }
          EXPECT_NEAR(trained.pairTables[mi][mj](a, bb), sum, 1e-9 * std::max(1.0, sum));
        }
      }
      // The tables are contactPairTable of the candidates, with the sigmas
      // they were made with; another sigma_b gives another table (reform
      // computes it then instead of taking the trained one).
      EXPECT_TRUE(trained.pairTables[mi][mj].isApprox(
        contactPairTable(trained, trained.candidates, Mi, Mj, trained.tableSimilarity, false)));
      EXPECT_TRUE(trained.compactPairTables[mi][mj].isApprox(
        contactPairTable(trained, trained.candidates, Mi, Mj, trained.tableSimilarity, true)));
      SimilarityOptions wider = trained.tableSimilarity;
      wider.sigmaObb *= 2.0;
      const Eigen::MatrixXd other =
        contactPairTable(trained, trained.candidates, Mi, Mj, wider, false);
      if (trained.pairTables[mi][mj].norm() > 0.0)
      {
        EXPECT_FALSE(trained.pairTables[mi][mj].isApprox(other));
      }
    }
  }
  EXPECT_EQ(trained.tableSimilarity.sigmaObb, options.similarity.sigmaObb);
}

TEST(Training, BadDatabases)
{
  TrainedDatabase trained;
  Warnings warnings;
  EXPECT_FALSE(trainDatabase({}, TrainingOptions(), trained, warnings).ok());
  std::vector<Model> models = smallDatabase(1);
  models[0].analysed = false;
  EXPECT_FALSE(trainDatabase(models, TrainingOptions(), trained, warnings).ok());
  models = smallDatabase(1);
  for (auto& model : models)
  {
    for (auto& part : model.parts)
    {
      part.material = Material::Unknown;
    }
  }
  EXPECT_FALSE(trainDatabase(models, TrainingOptions(), trained, warnings).ok());
  // One material only: trained, with a warning.
  models = smallDatabase(1);
  std::vector<Model> woodOnly;
  for (auto& model : models)
  {
    if (std::all_of(model.parts.begin(),
          model.parts.end(),
          [](const Part& p) { return p.material == Material::Wood; }))
    {
      woodOnly.push_back(model);
    }
  }
  warnings.clear();
  EXPECT_TRUE(trainDatabase(woodOnly, TrainingOptions(), trained, warnings).ok());
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("metal"), std::string::npos);
}

TEST(Training, CacheTrainsOncePerContent)
{
  char pattern[] = "/tmp/mesh2fab-cache-XXXXXX";
  const std::string folder = std::string(mkdtemp(pattern)) + "/nested";
  clearTrainingCache();
  std::vector<Model> models = smallDatabase(1);
  TrainingOptions options;
  options.clusters = 6;
  std::shared_ptr<const TrainedDatabase> first, second, third, fourth;
  bool trainedNow = false;
  Warnings warnings;
  ASSERT_TRUE(cachedTraining(models, options, folder, first, trainedNow, warnings).ok());
  EXPECT_TRUE(trainedNow);
  ASSERT_TRUE(cachedTraining(models, options, folder, second, trainedNow, warnings).ok());
  EXPECT_FALSE(trainedNow);
  EXPECT_EQ(first.get(), second.get());
  // A new session: the disk cache answers, with the same content.
  clearTrainingCache();
  ASSERT_TRUE(cachedTraining(models, options, folder, third, trainedNow, warnings).ok());
  EXPECT_FALSE(trainedNow);
  EXPECT_EQ(third->key, first->key);
  EXPECT_EQ(third->candidates, first->candidates);
  EXPECT_EQ(third->parts.size(), first->parts.size());
  EXPECT_TRUE(third->pairTables[1][0].isApprox(first->pairTables[1][0]));
  EXPECT_EQ(third->tableSimilarity.sigmaObb, first->tableSimilarity.sigmaObb);
  EXPECT_EQ(third->tableSimilarity.sigmaAreaRatio, first->tableSimilarity.sigmaAreaRatio);
  // A changed database trains again.
  models[0].parts[0].material =
    models[0].parts[0].material == Material::Wood ? Material::Metal : Material::Wood;
  ASSERT_TRUE(cachedTraining(models, options, folder, fourth, trainedNow, warnings).ok());
  EXPECT_TRUE(trainedNow);
  EXPECT_NE(fourth->key, first->key);
  EXPECT_TRUE(warnings.empty());
  // A damaged cache file is refused.
  const std::string file = folder + "/trained-" + first->key + ".bin";
  std::ifstream in(file, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(file, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  TrainedDatabase damaged;
  EXPECT_FALSE(loadTrainedDatabase(file, damaged).ok());
  clearTrainingCache();
}

std::string readBytes(const std::string& file)
{
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void writeBytes(const std::string& file, const std::string& bytes)
{
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
}

TEST(Training, ADamagedOrEditedCacheIsRefusedRetrainedAndRepaired)
{
  char pattern[] = "/tmp/mesh2fab-cache-XXXXXX";
  const std::string folder = mkdtemp(pattern);
  clearTrainingCache();
  const std::vector<Model> models = smallDatabase(1);
  TrainingOptions options;
  options.clusters = 6;
  std::shared_ptr<const TrainedDatabase> original, again;
  bool trainedNow = false;
  Warnings warnings;
  ASSERT_TRUE(cachedTraining(models, options, folder, original, trainedNow, warnings).ok());
  const std::string file = folder + "/trained-" + original->key + ".bin";
  const std::string good = readBytes(file);
  ASSERT_GT(good.size(), 1000u);
  const std::size_t keyEnd = 8 + 8 + original->key.size();

  // Of the right size and header, the content after the key zeroed: refused
  // (it crashed reform when it was read as is), trained again, rewritten.
  std::string zeroed = good;
  std::fill(zeroed.begin() + static_cast<std::ptrdiff_t>(keyEnd), zeroed.end(), '\0');
  writeBytes(file, zeroed);
  TrainedDatabase probe;
  const Status refused = loadTrainedDatabase(file, probe);
  EXPECT_FALSE(refused.ok());
  EXPECT_NE(refused.message().find("checksum"), std::string::npos) << refused.message();
  clearTrainingCache();
  warnings.clear();
  ASSERT_TRUE(cachedTraining(models, options, folder, again, trainedNow, warnings).ok());
  EXPECT_TRUE(trainedNow);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("refused"), std::string::npos) << warnings[0];
  EXPECT_EQ(readBytes(file), good); // repaired
  EXPECT_TRUE(again->pairTables[0][1].isApprox(original->pairTables[0][1]));

  // One histogram value changed by hand: the checksum fails.
  std::string edited = good;
  const double* first = &original->angleHistograms[0][0];
  const std::string needle(reinterpret_cast<const char*>(first), sizeof(double));
  const std::size_t at = edited.find(needle, keyEnd);
  ASSERT_NE(at, std::string::npos);
  edited[at + 7] = static_cast<char>(edited[at + 7] ^ 0x01);
  writeBytes(file, edited);
  EXPECT_FALSE(loadTrainedDatabase(file, probe).ok());
  clearTrainingCache();
  warnings.clear();
  ASSERT_TRUE(cachedTraining(models, options, folder, again, trainedNow, warnings).ok());
  EXPECT_TRUE(trainedNow);
  EXPECT_EQ(readBytes(file), good);

  // An empty file, and one of another format version.
  writeBytes(file, "");
  EXPECT_FALSE(loadTrainedDatabase(file, probe).ok());
  std::string older = good;
  older[7] = '1';
  writeBytes(file, older);
  EXPECT_FALSE(loadTrainedDatabase(file, probe).ok());
  clearTrainingCache();
}

TEST(Training, WritersOfOneCacheFileAtOnceEachSucceed)
{
  char pattern[] = "/tmp/mesh2fab-cache-XXXXXX";
  const std::string folder = mkdtemp(pattern);
  clearTrainingCache();
  TrainingOptions options;
  options.clusters = 6;
  TrainedDatabase trained;
  Warnings warnings;
  ASSERT_TRUE(trainDatabase(smallDatabase(1), options, trained, warnings).ok());
  const std::string file = folder + "/trained-" + trained.key + ".bin";
  // Six writers at once (six processes used to share one temporary name, and
  // all but one failed to move it into place).
  std::vector<std::thread> writers;
  std::vector<int> ok(6, 0);
  for (int w = 0; w < 6; ++w)
  {
    writers.emplace_back([&, w]() {
      for (int round = 0; round < 5; ++round)
      {
        ok[static_cast<std::size_t>(w)] += saveTrainedDatabase(trained, file).ok() ? 1 : 0;
      }
    });
  }
  for (auto& t : writers)
  {
    t.join();
  }
  for (int count : ok)
  {
    EXPECT_EQ(count, 5);
  }
  TrainedDatabase loaded;
  ASSERT_TRUE(loadTrainedDatabase(file, loaded).ok());
  EXPECT_EQ(loaded.key, trained.key);
  // No temporary is left behind.
  int entries = 0;
  if (DIR* dir = opendir(folder.c_str()))
  {
    while (const dirent* e = readdir(dir))
    {
      entries += e->d_name[0] == '.' ? 0 : 1;
    }
    closedir(dir);
  }
  EXPECT_EQ(entries, 1);
}

TEST(Training, TheDiskCacheKeepsTheMostRecentlyUsedFiles)
{
  char pattern[] = "/tmp/mesh2fab-cache-XXXXXX";
  const std::string folder = mkdtemp(pattern);
  // Ten cache files written an hour apart, oldest first, and a writer's
  // temporary left two hours ago.
  const std::time_t now = std::time(nullptr);
  for (int i = 0; i < 10; ++i)
  {
    const std::string name = folder + "/trained-" + std::to_string(i) + ".bin";
    writeBytes(name, "x");
    utimbuf times{ now - (10 - i) * 3600, now - (10 - i) * 3600 };
    utime(name.c_str(), &times);
  }
  const std::string stale = folder + "/trained-9.bin.Ab12Cd";
  writeBytes(stale, "x");
  utimbuf old{ now - 7200, now - 7200 };
  utime(stale.c_str(), &old);
  const std::string fresh = folder + "/trained-9.bin.Xy34Zw";
  writeBytes(fresh, "x");
  const std::string other = folder + "/notes.txt";
  writeBytes(other, "x");
  pruneTrainingCache(folder, 4);
  auto exists = [](const std::string& path) {
    struct stat info;
    return stat(path.c_str(), &info) == 0;
  };
  for (int i = 0; i < 10; ++i)
  {
    EXPECT_EQ(exists(folder + "/trained-" + std::to_string(i) + ".bin"), i >= 6) << i;
  }
  EXPECT_FALSE(exists(stale));
  EXPECT_TRUE(exists(fresh)); // a writer may be at work on it
  EXPECT_TRUE(exists(other)); // not the cache's

  // Files of database models are kept by the same count, apart from the
  // trained ones: three more of them leave the four trained files be.
  for (int i = 0; i < 6; ++i)
  {
    const std::string name = folder + "/models-" + std::to_string(i) + ".bin";
    writeBytes(name, "x");
    utimbuf times{ now - (6 - i) * 60, now - (6 - i) * 60 };
    utime(name.c_str(), &times);
  }
  pruneTrainingCache(folder, 4);
  for (int i = 0; i < 10; ++i)
  {
    EXPECT_EQ(exists(folder + "/trained-" + std::to_string(i) + ".bin"), i >= 6) << i;
  }
  for (int i = 0; i < 6; ++i)
  {
    EXPECT_EQ(exists(folder + "/models-" + std::to_string(i) + ".bin"), i >= 2) << i;
  }
}

// Every field the stages read, equal after the binary round trip.
void expectSameModels(const std::vector<Model>& a, const std::vector<Model>& b)
{
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t m = 0; m < a.size(); ++m)
  {
    const Model &x = a[m], &y = b[m];
    ASSERT_EQ(x.parts.size(), y.parts.size());
    for (std::size_t p = 0; p < x.parts.size(); ++p)
    {
      const Part &u = x.parts[p], &v = y.parts[p];
      EXPECT_EQ(u.name, v.name);
      EXPECT_EQ(u.vertices, v.vertices);
      EXPECT_EQ(u.faces, v.faces);
      EXPECT_EQ(u.material, v.material);
      EXPECT_EQ(u.materialConfidence, v.materialConfidence);
      EXPECT_EQ(u.box.center, v.box.center);
      EXPECT_EQ(u.box.axes, v.box.axes);
      EXPECT_EQ(u.box.extent, v.box.extent);
      EXPECT_EQ(u.area, v.area);
      EXPECT_EQ(u.areaRatio, v.areaRatio);
      EXPECT_EQ(u.thickness, v.thickness);
      EXPECT_EQ(u.shapeClass, v.shapeClass);
      EXPECT_EQ(u.sourceModel, v.sourceModel);
      EXPECT_EQ(u.sourcePart, v.sourcePart);
    }
    ASSERT_EQ(x.contacts.size(), y.contacts.size());
    for (std::size_t c = 0; c < x.contacts.size(); ++c)
    {
      const Contact &u = x.contacts[c], &v = y.contacts[c];
      EXPECT_EQ(u.parts, v.parts);
      EXPECT_EQ(u.point, v.point);
      EXPECT_EQ(u.distance, v.distance);
      EXPECT_TRUE(u.angle == v.angle || (std::isnan(u.angle) && std::isnan(v.angle)));
      EXPECT_EQ(u.jointType, v.jointType);
      EXPECT_EQ(u.tenonPart, v.tenonPart);
      EXPECT_EQ(u.mortisePart, v.mortisePart);
    }
    EXPECT_EQ(x.repetitions, y.repetitions);
    EXPECT_EQ(x.brokenContacts.size(), y.brokenContacts.size());
    EXPECT_EQ(x.scale, y.scale);
    EXPECT_EQ(x.category, y.category);
    EXPECT_EQ(x.analysed, y.analysed);
    EXPECT_EQ(x.jointsInferred, y.jointsInferred);
    EXPECT_EQ(x.anglesOptimized, y.anglesOptimized);
    EXPECT_EQ(x.up, y.up);
  }
  EXPECT_EQ(databaseKey(a, TrainingOptions()), databaseKey(b, TrainingOptions()));
}

TEST(CheckedFile, APayloadComesBackAsWrittenAndABadFileIsRefusedWithItsReason)
{
  const char tag[8] = { 'M', '2', 'F', 'T', 'E', 'S', 'T', '1' };
  const std::string name = ::testing::TempDir() + "mesh2fab-checked-file.bin";
  // 100,000 bytes with zeros among them, so that nothing stops at a zero.
  std::string payload(100000, '\0');
  for (std::size_t i = 0; i < payload.size(); ++i)
  {
    payload[i] = static_cast<char>((i * 7919) % 251 * (i % 3 != 0));
  }
  ASSERT_TRUE(writeCheckedFile(name, tag, payload).ok());
  {
    CheckedFile file;
    ASSERT_TRUE(file.open(name, tag, "a test file").ok());
    ASSERT_EQ(file.size(), payload.size());
    EXPECT_EQ(std::string(file.payload(), file.size()), payload);
  }
  auto refusal = [&](const std::string& bytes)
  {
    {
      std::ofstream out(name, std::ios::binary | std::ios::trunc);
      out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    }
    CheckedFile file;
    const Status status = file.open(name, tag, "a test file");
    EXPECT_EQ(file.payload(), nullptr);
    EXPECT_EQ(file.size(), 0u);
    return status.ok() ? std::string("accepted") : status.message();
  };
  std::string whole;
  {
    std::ifstream in(name, std::ios::binary);
    whole.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  ASSERT_EQ(whole.size(), payload.size() + 16);
  std::string damaged = whole;
  damaged[5000] = static_cast<char>(damaged[5000] ^ 1);
  EXPECT_NE(refusal(damaged).find("fails its checksum"), std::string::npos);
  std::string foreign = whole;
  foreign[7] = '2';
  EXPECT_NE(refusal(foreign).find("is not a test file of this version"), std::string::npos);
  EXPECT_NE(refusal(whole.substr(0, 12)).find("is not a test file"), std::string::npos);
  EXPECT_NE(refusal(std::string()).find("is not a test file"), std::string::npos);
  std::remove(name.c_str());
  CheckedFile missing;
  const Status status = missing.open(name, tag, "a test file");
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("cannot open"), std::string::npos);
}

TEST(ModelFile, ModelsComeBackWholeAndADamagedOrForeignFileIsRefused)
{
  char pattern[] = "/tmp/mesh2fab-cache-XXXXXX";
  const std::string folder = mkdtemp(pattern);
  std::vector<Model> models = smallDatabase(1);
  models[0].contacts[0].jointType = "dowel";
  models[0].contacts[0].tenonPart = 1;
  models[0].brokenContacts.push_back(models[0].contacts[0]);
  models[1].up = Eigen::Vector3d::UnitY();
  const std::string file = folder + "/models-test.bin";
  ASSERT_TRUE(saveModels(models, "database A", file).ok());
  std::vector<Model> loaded;
  ASSERT_TRUE(loadModels(file, "database A", loaded).ok());
  expectSameModels(models, loaded);

  // Another database's file.
  const Status foreign = loadModels(file, "database B", loaded);
  EXPECT_FALSE(foreign.ok());
  EXPECT_NE(foreign.message().find("another database"), std::string::npos) << foreign.message();
  EXPECT_TRUE(loaded.empty());
  // One byte of a vertex changed: the checksum fails.
  const std::string good = readBytes(file);
  std::string edited = good;
  edited[good.size() / 2] = static_cast<char>(edited[good.size() / 2] ^ 0x10);
  writeBytes(file, edited);
  const Status damaged = loadModels(file, "database A", loaded);
  EXPECT_FALSE(damaged.ok());
  EXPECT_NE(damaged.message().find("checksum"), std::string::npos) << damaged.message();
  // Cut short, empty, or of another kind (a trained database's tag).
  writeBytes(file, good.substr(0, good.size() / 3));
  EXPECT_FALSE(loadModels(file, "database A", loaded).ok());
  writeBytes(file, "");
  EXPECT_FALSE(loadModels(file, "database A", loaded).ok());
  std::string other = good;
  other[3] = 'T';
  writeBytes(file, other);
  EXPECT_FALSE(loadModels(file, "database A", loaded).ok());
  EXPECT_FALSE(loadModels(folder + "/none.bin", "database A", loaded).ok());
}

} // namespace
} // namespace mesh2fab
