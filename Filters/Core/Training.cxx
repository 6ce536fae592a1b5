#include "Training.h"

#include "BinaryFile.h"
#include "Fabrication.h"
#include "Geometry.h"

#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <mutex>
#include <random>
#include <sstream>
#include <cerrno>
#include <ctime>
#include <functional>
#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>
#include <utime.h>

namespace mesh2fab
{

double TrainedDatabase::feasibility(Material material, double angle) const
{
  if (std::isnan(angle) || (material != Material::Wood && material != Material::Metal))
  {
    return 1.0;
  }
  const auto& histogram = this->angleHistograms[material == Material::Wood ? 0 : 1];
  if (histogram.empty())
  {
    return 1.0;
  }
  const int bins = static_cast<int>(histogram.size());
  const int bin = std::max(0, std::min(bins - 1, static_cast<int>(angle / this->angleBinWidth)));
  return histogram[static_cast<std::size_t>(bin)];
}


std::string databaseKey(const std::vector<Model>& models, const TrainingOptions& options)
{
  Hasher h;
  h.pod(std::uint32_t(4)); // format of the trained data
  h.pod(options.clusters);
  h.pod(options.kmeansIterations);
  h.pod(options.seed);
  h.pod(options.angleBinWidth);
  h.pod(options.similarity);
  h.pod(models.size());
  for (const auto& model : models)
  {
    h.text(model.category);
    h.pod(model.scale);
    h.pod(model.parts.size());
    for (const auto& part : model.parts)
    {
      h.pod(static_cast<int>(part.material));
      h.pod(part.vertices.rows());
      h.bytes(
        part.vertices.data(), sizeof(double) * static_cast<std::size_t>(part.vertices.size()));
      h.bytes(part.faces.data(), sizeof(int) * static_cast<std::size_t>(part.faces.size()));
      h.pod(part.box.extent);
      h.pod(part.areaRatio);
      h.pod(part.thickness);
    }
    h.pod(model.contacts.size());
    for (const auto& contact : model.contacts)
    {
      h.pod(contact.parts);
      h.pod(contact.angle);
      h.text(contact.jointType);
    }
    h.pod(model.repetitions.size());
    for (const auto& r : model.repetitions)
    {
      h.pod(r);
    }
  }
  std::ostringstream out;
  out << std::hex << h.value;
  return out.str();
}

std::vector<int> kmeans(const Eigen::MatrixXd& points,
  int k,
  int iterations,
  std::uint64_t seed,
  Eigen::MatrixXd& centers)
{
  const Eigen::Index n = points.rows();
  std::vector<int> label(static_cast<std::size_t>(n), 0);
  if (n == 0 || k <= 0)
  {
    centers.resize(0, points.cols());
    return label;
  }
  k = static_cast<int>(std::min<Eigen::Index>(k, n));
  std::mt19937_64 random(seed);
  // k-means++: each new centre drawn with probability ~ squared distance to the chosen ones.
  centers.resize(k, points.cols());
  centers.row(0) = points.row(std::uniform_int_distribution<Eigen::Index>(0, n - 1)(random));
  Eigen::VectorXd nearest = (points.rowwise() - centers.row(0)).rowwise().squaredNorm();
  for (int c = 1; c < k; ++c)
  {
    const double total = nearest.sum();
    Eigen::Index chosen = 0;
    if (total > 0.0)
    {
      double pick = std::uniform_real_distribution<double>(0.0, total)(random);
      for (chosen = 0; chosen < n - 1 && pick > nearest[chosen]; ++chosen)
      {
        pick -= nearest[chosen];
      }
    }
    else
    {
      chosen = c % n;
    }
    centers.row(c) = points.row(chosen);
    nearest = nearest.cwiseMin((points.rowwise() - centers.row(c)).rowwise().squaredNorm());
  }
  for (int iteration = 0; iteration < std::max(1, iterations); ++iteration)
  {
    bool changed = false;
    for (Eigen::Index i = 0; i < n; ++i)
    {
      Eigen::Index best = 0;
      (centers.rowwise() - points.row(i)).rowwise().squaredNorm().minCoeff(&best);
      if (label[static_cast<std::size_t>(i)] != static_cast<int>(best))
      {
        label[static_cast<std::size_t>(i)] = static_cast<int>(best);
        changed = true;
      }
    }
    Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(k, points.cols());
    Eigen::VectorXd counts = Eigen::VectorXd::Zero(k);
    for (Eigen::Index i = 0; i < n; ++i)
    {
      sums.row(label[static_cast<std::size_t>(i)]) += points.row(i);
      counts[label[static_cast<std::size_t>(i)]] += 1.0;
    }
    for (int c = 0; c < k; ++c)
    {
      if (counts[c] > 0.0)
      {
        centers.row(c) = sums.row(c) / counts[c];
      }
    }
    if (!changed && iteration > 0)
    {
      break;
    }
  }
  return label;
}

Eigen::MatrixXd contactPairTable(const TrainedDatabase& database,
  const std::vector<int>& labels,
  Material a,
  Material b,
  const SimilarityOptions& similarity,
  bool withArea)
{
  const auto k = static_cast<Eigen::Index>(labels.size());
  const auto parts = static_cast<Eigen::Index>(database.parts.size());
  Eigen::MatrixXd rho(k, parts);
  for (Eigen::Index l = 0; l < k; ++l)
  {
    const auto& label = database.parts[static_cast<std::size_t>(labels[static_cast<std::size_t>(l)])];
    for (Eigen::Index u = 0; u < parts; ++u)
    {
      const auto& other = database.parts[static_cast<std::size_t>(u)];
      double r = rhoObb(label.features, other.features, similarity);
      if (withArea)
      {
        r *= rhoArea(label.features, other.features, similarity);
      }
      rho(l, u) = r;
    }
  }
  std::vector<Eigen::Triplet<double>> entries;
  for (const auto& contact : database.contacts)
  {
    for (int order = 0; order < 2; ++order)
    {
      const int u = contact.parts[static_cast<std::size_t>(order)];
      const int v = contact.parts[static_cast<std::size_t>(1 - order)];
      if (database.parts[static_cast<std::size_t>(u)].material == a &&
        database.parts[static_cast<std::size_t>(v)].material == b)
      {
        entries.emplace_back(u, v, 1.0);
      }
    }
  }
  Eigen::SparseMatrix<double> w(parts, parts);
  w.setFromTriplets(entries.begin(), entries.end());
  return rho * (w * rho.transpose());
}

Status trainDatabase(const std::vector<Model>& models,
  const TrainingOptions& options,
  TrainedDatabase& trained,
  Warnings& warnings)
{
  trained = TrainedDatabase();
  if (models.empty())
  {
    return Status::error("the database has no models");
  }
  trained.numberOfModels = static_cast<int>(models.size());
  trained.angleBinWidth = options.angleBinWidth;
  std::vector<int> firstPart(models.size(), 0);
  for (std::size_t m = 0; m < models.size(); ++m)
  {
    const Model& model = models[m];
    if (!model.analysed || !(model.scale > 0.0))
    {
      return Status::error("database model " + std::to_string(m) + " is not analysed");
    }
    trained.categories.push_back(model.category);
    firstPart[m] = static_cast<int>(trained.parts.size());
    std::vector<char> repeated(model.parts.size(), 0);
    for (const auto& r : model.repetitions)
    {
      repeated[static_cast<std::size_t>(std::max(r[0], r[1]))] = 1;
    }
    for (std::size_t p = 0; p < model.parts.size(); ++p)
    {
      const Part& part = model.parts[p];
      DatabasePart entry;
      entry.model = static_cast<int>(m);
      entry.part = static_cast<int>(p);
      entry.material = part.material;
      entry.shapeClass = part.shapeClass;
      entry.features = partFeatures(part, model.scale);
      entry.box = part.box;
      entry.barycenter = surfaceBarycenter(part);
      entry.representative = !repeated[p];
      entry.closed = isClosedSurface(part.vertices, part.faces);
      trained.parts.push_back(entry);
    }
    for (const auto& contact : model.contacts)
    {
      DatabaseContact entry;
      entry.parts = { { firstPart[m] + contact.parts[0], firstPart[m] + contact.parts[1] } };
      const auto& a = trained.parts[static_cast<std::size_t>(entry.parts[0])];
      const auto& b = trained.parts[static_cast<std::size_t>(entry.parts[1])];
      entry.distance = (a.barycenter - b.barycenter).norm() / model.scale;
      entry.angle = contact.angle;
      entry.axisAngles = axisAngles(a.box, b.box);
      entry.jointType = contact.jointType;
      entry.endness = { { endness(model.parts[static_cast<std::size_t>(contact.parts[0])], contact.point),
        endness(model.parts[static_cast<std::size_t>(contact.parts[1])], contact.point) } };
      trained.contacts.push_back(entry);
    }
  }
  const bool anyMaterial = std::any_of(trained.parts.begin(),
    trained.parts.end(),
    [](const DatabasePart& p) { return p.material != Material::Unknown; });
  if (!anyMaterial)
  {
    return Status::error("no part of the database has a material tag");
  }
  for (Material m : { Material::Wood, Material::Metal })
  {
    const bool present = std::any_of(trained.parts.begin(),
      trained.parts.end(),
      [m](const DatabasePart& p) { return p.material == m; });
    if (!present)
    {
      warnings.push_back(std::string("the database has no ") + materialName(m) + " part");
    }
  }

  // Candidates: k-means over the closed representatives with a known material.
  // A database of open meshes only (a user's own models as their authors
  // left them) gives them all, and says so.
  std::vector<int> pool;
  for (bool closedOnly : { true, false })
  {
    for (std::size_t i = 0; i < trained.parts.size(); ++i)
    {
      if (trained.parts[i].representative && (trained.parts[i].closed || !closedOnly) &&
        trained.parts[i].material != Material::Unknown)
      {
        pool.push_back(static_cast<int>(i));
      }
    }
    if (!pool.empty())
    {
      if (!closedOnly)
      {
        warnings.push_back("no part of the database is a closed surface: its open parts are the "
                           "replacement candidates, and reformed parts will not be solid");
      }
      break;
    }
  }
  Eigen::MatrixXd features(static_cast<Eigen::Index>(pool.size()), 5);
  for (std::size_t i = 0; i < pool.size(); ++i)
  {
    features.row(static_cast<Eigen::Index>(i)) =
      trained.parts[static_cast<std::size_t>(pool[i])].features.vector().transpose();
  }
  Eigen::MatrixXd centers;
  const std::vector<int> label =
    kmeans(features, options.clusters, options.kmeansIterations, options.seed, centers);
  for (Eigen::Index c = 0; c < centers.rows(); ++c)
  {
    double best = std::numeric_limits<double>::infinity();
    int chosen = -1;
    for (std::size_t i = 0; i < pool.size(); ++i)
    {
      if (label[i] != static_cast<int>(c))
      {
        continue;
      }
      const double d = (features.row(static_cast<Eigen::Index>(i)) - centers.row(c)).squaredNorm();
      if (d < best)
      {
        best = d;
        chosen = pool[i];
      }
    }
    if (chosen >= 0)
    {
      trained.candidates.push_back(chosen);
    }
  }
  std::sort(trained.candidates.begin(), trained.candidates.end());
  trained.candidates.erase(
    std::unique(trained.candidates.begin(), trained.candidates.end()), trained.candidates.end());

  // Contact-angle histograms (fig:angle_hist).
  const int bins = std::max(1, static_cast<int>(std::ceil(90.0 / options.angleBinWidth)));
  for (auto& histogram : trained.angleHistograms)
  {
    histogram.assign(static_cast<std::size_t>(bins), 0.0);
  }
  for (const auto& contact : trained.contacts)
  {
    const Material a = trained.parts[static_cast<std::size_t>(contact.parts[0])].material;
    const Material b = trained.parts[static_cast<std::size_t>(contact.parts[1])].material;
    if (a != b || a == Material::Unknown || std::isnan(contact.angle))
    {
      continue;
    }
    const int bin =
      std::max(0, std::min(bins - 1, static_cast<int>(contact.angle / options.angleBinWidth)));
    trained.angleHistograms[a == Material::Wood ? 0 : 1][static_cast<std::size_t>(bin)] += 1.0;
  }
  // Feasibility on a logarithmic scale of the counts, log(1 + n) / log(1 + n_max):
  // what the histogram says is whether an angle is built at all ("the
  // possibility/difficulty of constructing different contact angles"), so a
  // bin with a few examples is possible even beside a peak of thousands at 90
  // degrees, and a bin with none is not.
  for (auto& histogram : trained.angleHistograms)
  {
    const double peak = *std::max_element(histogram.begin(), histogram.end());
    if (peak > 0.0)
    {
      for (double& v : histogram)
      {
        v = std::log1p(v) / std::log1p(peak);
      }
    }
  }

  // equ:reform_contact tables for the candidates.
  trained.tableSimilarity = options.similarity;
  for (int mi = 0; mi < 2; ++mi)
  {
    for (int mj = 0; mj < 2; ++mj)
    {
      const Material Mi = mi == 0 ? Material::Wood : Material::Metal;
      const Material Mj = mj == 0 ? Material::Wood : Material::Metal;
      trained.pairTables[mi][mj] =
        contactPairTable(trained, trained.candidates, Mi, Mj, options.similarity, false);
      trained.compactPairTables[mi][mj] =
        contactPairTable(trained, trained.candidates, Mi, Mj, options.similarity, true);
    }
  }

  for (std::size_t c = 0; c < trained.contacts.size(); ++c)
  {
    if (!trained.contacts[c].jointType.empty())
    {
      trained.jointClusters[trained.contacts[c].jointType].push_back(static_cast<int>(c));
    }
  }
  trained.key = databaseKey(models, options);
  return Status::success();
}

namespace
{
// The tag of the trained database's file (BinaryFile.h), with its version.
constexpr char magic[8] = { 'M', '2', 'F', 'T', 'R', 'N', '0', '5' };

} // namespace

Status saveTrainedDatabase(const TrainedDatabase& t, const std::string& fileName)
{
  std::ostringstream out(std::ios::binary);
  {
    BinaryWriter w{ out };
    w.text(t.key);
    w.pod(t.numberOfModels);
    w.pod(static_cast<std::uint64_t>(t.categories.size()));
    for (const auto& c : t.categories)
    {
      w.text(c);
    }
    w.pod(static_cast<std::uint64_t>(t.parts.size()));
    for (const auto& p : t.parts)
    {
      w.pod(p.model);
      w.pod(p.part);
      w.pod(p.material);
      w.pod(p.shapeClass);
      w.pod(p.features.extent);
      w.pod(p.features.areaRatio);
      w.pod(p.features.thickness);
      w.pod(p.box);
      w.pod(p.barycenter);
      w.pod(p.representative);
      w.pod(p.closed);
    }
    w.pod(static_cast<std::uint64_t>(t.contacts.size()));
    for (const auto& c : t.contacts)
    {
      w.pod(c.parts);
      w.pod(c.distance);
      w.pod(c.angle);
      w.pod(c.axisAngles);
      w.text(c.jointType);
      w.pod(c.endness);
    }
    w.pod(static_cast<std::uint64_t>(t.candidates.size()));
    for (int c : t.candidates)
    {
      w.pod(c);
    }
    w.pod(t.angleBinWidth);
    for (const auto& h : t.angleHistograms)
    {
      w.pod(static_cast<std::uint64_t>(h.size()));
      for (double v : h)
      {
        w.pod(v);
      }
    }
    for (int i = 0; i < 2; ++i)
    {
      for (int j = 0; j < 2; ++j)
      {
        w.matrix(t.pairTables[i][j]);
        w.matrix(t.compactPairTables[i][j]);
      }
    }
    w.pod(t.tableSimilarity);
  }
  return writeCheckedFile(fileName, magic, out.str());
}

Status loadTrainedDatabase(const std::string& fileName, TrainedDatabase& t)
{
  CheckedFile file;
  const Status read = file.open(fileName, magic, "a trained database");
  if (!read)
  {
    return read;
  }
  t = TrainedDatabase();
  BinaryReader r{ file.payload(), file.size() };
  r.text(t.key);
  r.pod(t.numberOfModels);
  std::uint64_t n = 0;
  r.pod(n);
  for (std::uint64_t i = 0; r.ok && i < n && i < (1u << 24); ++i)
  {
    std::string c;
    r.text(c);
    t.categories.push_back(c);
  }
  r.pod(n);
  for (std::uint64_t i = 0; r.ok && i < n && i < (1u << 26); ++i)
  {
    DatabasePart p;
    r.pod(p.model);
    r.pod(p.part);
    r.pod(p.material);
    r.pod(p.shapeClass);
    r.pod(p.features.extent);
    r.pod(p.features.areaRatio);
    r.pod(p.features.thickness);
    r.pod(p.box);
    r.pod(p.barycenter);
    r.pod(p.representative);
    r.pod(p.closed);
    t.parts.push_back(p);
  }
  r.pod(n);
  for (std::uint64_t i = 0; r.ok && i < n && i < (1u << 26); ++i)
  {
    DatabaseContact c;
    r.pod(c.parts);
    r.pod(c.distance);
    r.pod(c.angle);
    r.pod(c.axisAngles);
    r.text(c.jointType);
    r.pod(c.endness);
    t.contacts.push_back(c);
  }
  r.pod(n);
  for (std::uint64_t i = 0; r.ok && i < n && i < (1u << 20); ++i)
  {
    int c = 0;
    r.pod(c);
    t.candidates.push_back(c);
  }
  r.pod(t.angleBinWidth);
  for (auto& h : t.angleHistograms)
  {
    r.pod(n);
    for (std::uint64_t i = 0; r.ok && i < n && i < 4096; ++i)
    {
      double v = 0.0;
      r.pod(v);
      h.push_back(v);
    }
  }
  for (int i = 0; i < 2; ++i)
  {
    for (int j = 0; j < 2; ++j)
    {
      r.matrix(t.pairTables[i][j]);
      r.matrix(t.compactPairTables[i][j]);
    }
  }
  r.pod(t.tableSimilarity);
  const int partCount = static_cast<int>(t.parts.size());
  for (const auto& c : t.contacts)
  {
    r.ok = r.ok && c.parts[0] >= 0 && c.parts[0] < partCount && c.parts[1] >= 0 &&
      c.parts[1] < partCount;
  }
  for (int c : t.candidates)
  {
    r.ok = r.ok && c >= 0 && c < partCount;
  }
  // The shapes the stages index by: a table per material pair over the
  // candidates, a positive bin width, finite histograms in [0, 1].
  const Eigen::Index k = static_cast<Eigen::Index>(t.candidates.size());
  r.ok = r.ok && t.numberOfModels > 0 && partCount > 0 && k > 0 &&
    std::isfinite(t.angleBinWidth) && t.angleBinWidth > 0.0;
  for (int i = 0; i < 2; ++i)
  {
    for (int j = 0; j < 2; ++j)
    {
      for (const Eigen::MatrixXd* m : { &t.pairTables[i][j], &t.compactPairTables[i][j] })
      {
        r.ok = r.ok && m->rows() == k && m->cols() == k && m->allFinite();
      }
    }
  }
  for (const auto& histogram : t.angleHistograms)
  {
    for (double v : histogram)
    {
      r.ok = r.ok && std::isfinite(v) && v >= 0.0 && v <= 1.0;
    }
  }
  if (!r.ok)
  {
    t = TrainedDatabase();
    return Status::error("'" + fileName + "' is truncated or damaged");
  }
  for (std::size_t c = 0; c < t.contacts.size(); ++c)
  {
    if (!t.contacts[c].jointType.empty())
    {
      t.jointClusters[t.contacts[c].jointType].push_back(static_cast<int>(c));
    }
  }
  return Status::success();
}

std::string defaultCacheDirectory()
{
  if (const char* dir = std::getenv("MESH2FAB_CACHE_DIR"))
  {
    return dir;
  }
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"))
  {
    if (*xdg)
    {
      return std::string(xdg) + "/mesh2fab";
    }
  }
  if (const char* home = std::getenv("HOME"))
  {
    if (*home)
    {
      return std::string(home) + "/.cache/mesh2fab";
    }
  }
  return std::string();
}

namespace
{
std::mutex cacheMutex;
std::map<std::string, std::shared_ptr<const TrainedDatabase>>& memoryCache()
{
  static std::map<std::string, std::shared_ptr<const TrainedDatabase>> cache;
  return cache;
}

} // namespace

void pruneTrainingCache(const std::string& cacheDirectory, int keep)
{
  DIR* dir = opendir(cacheDirectory.c_str());
  if (!dir)
  {
    return;
  }
  // (modification time, name) of the cache's files; a writer's temporary
  // (trained-KEY.bin.XXXXXX, models-KEY.bin.XXXXXX) older than an hour is a crashed writer's.
  std::vector<std::pair<std::int64_t, std::string>> trainedFiles, modelFiles;
  const std::int64_t now = static_cast<std::int64_t>(std::time(nullptr));
  while (const dirent* entry = readdir(dir))
  {
    const std::string name = entry->d_name;
    const std::string kind = name.rfind("trained-", 0) == 0 ? "trained"
      : name.rfind("models-", 0) == 0                       ? "models"
                                                            : "";
    if (kind.empty())
    {
      continue;
    }
    const std::string path = cacheDirectory + "/" + name;
    struct stat info;
    if (stat(path.c_str(), &info) != 0 || !S_ISREG(info.st_mode))
    {
      continue;
    }
    const std::int64_t modified = static_cast<std::int64_t>(info.st_mtime);
    const bool complete = name.size() > 4 && name.compare(name.size() - 4, 4, ".bin") == 0;
    if (complete)
    {
      (kind == "trained" ? trainedFiles : modelFiles).emplace_back(modified, path);
    }
    else if (now - modified > 3600)
    {
      std::remove(path.c_str());
    }
  }
  closedir(dir);
  for (auto* files : { &trainedFiles, &modelFiles })
  {
    std::sort(files->begin(), files->end(), std::greater<>());
    for (std::size_t i = static_cast<std::size_t>(std::max(keep, 0)); i < files->size(); ++i)
    {
      std::remove((*files)[i].second.c_str());
    }
  }
}

Status cachedTraining(const std::vector<Model>& models,
  const TrainingOptions& options,
  const std::string& cacheDirectory,
  std::shared_ptr<const TrainedDatabase>& trained,
  bool& trainedNow,
  Warnings& warnings)
{
  trainedNow = false;
  const std::string key = databaseKey(models, options);
  {
    std::lock_guard<std::mutex> lock(cacheMutex);
    const auto it = memoryCache().find(key);
    if (it != memoryCache().end())
    {
      trained = it->second;
      return Status::success();
    }
  }
  const std::string file =
    cacheDirectory.empty() ? std::string() : cacheDirectory + "/trained-" + key + ".bin";
  auto fresh = std::make_shared<TrainedDatabase>();
  bool loaded = false;
  std::string refused;
  if (!file.empty())
  {
    struct stat info;
    if (stat(file.c_str(), &info) == 0)
    {
      const Status status = loadTrainedDatabase(file, *fresh);
      loaded = status.ok() && fresh->key == key;
      if (loaded)
      {
        utime(file.c_str(), nullptr); // pruning keeps the most recently used
      }
      else
      {
        refused = status.ok() ? "'" + file + "' was trained from another database"
                              : status.message();
      }
    }
  }
  if (!refused.empty())
  {
    warnings.push_back("training cache refused: " + refused + "; trained again and rewritten");
  }
  if (!loaded)
  {
    const Status status = trainDatabase(models, options, *fresh, warnings);
    if (!status)
    {
      return status;
    }
    trainedNow = true;
    if (!file.empty())
    {
      if (!makeDirectories(cacheDirectory) || !saveTrainedDatabase(*fresh, file).ok())
      {
        warnings.push_back("cannot write the training cache in '" + cacheDirectory +
          "': the database will be trained again in the next session");
      }
      else
      {
        pruneTrainingCache(cacheDirectory, maximumCacheFiles);
      }
    }
  }
  std::lock_guard<std::mutex> lock(cacheMutex);
  memoryCache()[key] = fresh;
  trained = fresh;
  return Status::success();
}

void clearTrainingCache()
{
  std::lock_guard<std::mutex> lock(cacheMutex);
  memoryCache().clear();
}

} // namespace mesh2fab
