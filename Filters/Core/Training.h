// The one-time training of a tagged database (section 5, paragraph
// "Performance"), shared by material suggestion, reform, angle optimization
// and joint inference.
//
// From analysed, tagged models: every part's scale-free features; congruent
// parts filtered (one instance of each repetition class kept as a candidate
// source); k-means into `clusters` groups on the 5-D feature with the part
// nearest each centre as a candidate; the contact-angle histograms of
// wood-wood and metal-metal contacts (fig:angle_hist); the candidate-pair
// tables of equ:reform_contact for each pair of target materials, which do
// not depend on the query; and the tagged joints, grouped by type.
//
// Training is cached in memory and on disk, keyed by the database's content
// and the training options, so a session trains a database once.
#pragma once

#include "Model.h"
#include "Similarity.h"
#include "Status.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace mesh2fab
{

struct TrainingOptions
{
  int clusters = 80;            // k of the k-means (section 5)
  int kmeansIterations = 100;   // Lloyd iterations at most
  std::uint64_t seed = 80;      // k-means++ seeding
  double angleBinWidth = 5.0;   // degrees, histogram bins over [0, 90]
  SimilarityOptions similarity; // rho_obb (and rho_area) for the pair tables
};

struct DatabasePart
{
  int model = -1;
  int part = -1;
  Material material = Material::Unknown;
  ShapeClass shapeClass = ShapeClass::Other;
  PartFeatures features;
  OrientedBox box; // in the model's units
  Eigen::Vector3d barycenter = Eigen::Vector3d::Zero();
  bool representative = true; // first of its repetition class in its model
  // Its surface is closed (every edge, vertices welded by position, bounds
  // two faces): only such parts are replacement candidates, since an open
  // mesh (a real model's surface as its author left it) makes no solid part;
  // open parts still teach materials, contacts and joints (a database of
  // open parts only gives them all as candidates, with a warning).
  bool closed = true;
};

struct DatabaseContact
{
  std::array<int, 2> parts{ { -1, -1 } }; // indices into TrainedDatabase::parts
  double distance = 0.0;                  // barycentre distance / ModelScale
  double angle = notApplicable;           // contact angle, degrees
  Eigen::Matrix<double, 9, 1> axisAngles = Eigen::Matrix<double, 9, 1>::Zero();
  std::string jointType; // empty when untagged
  // How near the contact point lies to each part's end along its longest
  // axis: 0 at its middle, 1 at an end (endness, Fabrication.h).
  std::array<double, 2> endness{ { 0.0, 0.0 } };
};

struct TrainedDatabase
{
  std::string key; // content key of the database and the options
  int numberOfModels = 0;
  std::vector<std::string> categories; // ModelCategory per model
  std::vector<DatabasePart> parts;
  std::vector<DatabaseContact> contacts;
  std::vector<int> candidates; // part indices, nearest to each k-means centre
  // Contact-angle histograms as feasibility, log(1 + n) / log(1 + n_max) of the
  // counts n per bin (the highest bin is 1, an empty bin 0), index 0 wood-wood,
  // 1 metal-metal.
  std::array<std::vector<double>, 2> angleHistograms;
  double angleBinWidth = 5.0;
  // equ:reform_contact for candidates (a, b) and target materials (Mi, Mj):
  // pairTables[Mi - 1][Mj - 1](a, b); with rho_area too in compactPairTables.
  std::array<std::array<Eigen::MatrixXd, 2>, 2> pairTables;
  std::array<std::array<Eigen::MatrixXd, 2>, 2> compactPairTables;
  // The similarity the pair tables were computed with (TrainingOptions).
  SimilarityOptions tableSimilarity;
  // Tagged contacts grouped by joint type (indices into contacts).
  std::map<std::string, std::vector<int>> jointClusters;

  // Feasibility in [0, 1] of a contact angle between two parts of `material`
  // (wood or metal) from the histogram; NaN angles are feasible (1).
  double feasibility(Material material, double angle) const;
};

// equ:reform_contact for the database parts `labels` (indices into parts) as
// the labels of two touching parts of target materials a and b: psi(l, m) =
// sum over the database's contacts (u, v), both orders, with M_u = a and
// M_v = b, of rho(l, u) rho(m, v), that is R W R^T; rho is rho_obb, times
// rho_area when `withArea` (reform's compact form). The trained pairTables
// are this for the candidates with the training's similarity.
Eigen::MatrixXd contactPairTable(const TrainedDatabase& database,
  const std::vector<int>& labels,
  Material a,
  Material b,
  const SimilarityOptions& similarity,
  bool withArea);

// A key that changes whenever the models' geometry, tags or analysis change.
std::string databaseKey(const std::vector<Model>& models, const TrainingOptions& options);

// Trains from analysed models. Fails when there is no model, no part with a
// known material, or a model is not analysed.
Status trainDatabase(const std::vector<Model>& models,
  const TrainingOptions& options,
  TrainedDatabase& trained,
  Warnings& warnings);

// Binary form of a trained database, for the disk cache: a version tag, the
// content and its checksum. Loading refuses a file of another version, one
// whose checksum fails (damaged, or edited by hand) and one whose tables do not
// fit its candidates. Saving writes a temporary of the writer's own and moves
// it into place, so processes that train at once never share a file.
Status saveTrainedDatabase(const TrainedDatabase& trained, const std::string& fileName);
Status loadTrainedDatabase(const std::string& fileName, TrainedDatabase& trained);

// Where the disk cache lives: $MESH2FAB_CACHE_DIR, else $XDG_CACHE_HOME/mesh2fab,
// else $HOME/.cache/mesh2fab (empty when none is set).
std::string defaultCacheDirectory();

// The trained database for `models`: from the memory cache, else from the disk
// cache in `cacheDirectory` (empty: no disk cache), else trained now and
// stored in both. `trainedNow` tells which happened. A disk cache file that
// cannot be used (damaged, another version, another database under its name)
// is reported in `warnings`, trained again and rewritten.
Status cachedTraining(const std::vector<Model>& models,
  const TrainingOptions& options,
  const std::string& cacheDirectory,
  std::shared_ptr<const TrainedDatabase>& trained,
  bool& trainedNow,
  Warnings& warnings);

// The disk cache keeps the `keep` most recently used trained databases
// (each is a few megabytes) and as many files of database models
// (ModelFile.h, the size of the database's meshes), and removes the rest,
// and writers' temporaries left for over an hour. cachedTraining prunes to
// maximumCacheFiles after each write, and so does the models' cache.
constexpr int maximumCacheFiles = 8;
void pruneTrainingCache(const std::string& cacheDirectory, int keep);

// Empties the memory cache (tests, and long sessions that load many databases).
void clearTrainingCache();

// Lloyd's k-means with k-means++ seeding; returns the centre index of each
// point (#points by D rows). Deterministic for a seed.
std::vector<int> kmeans(const Eigen::MatrixXd& points,
  int k,
  int iterations,
  std::uint64_t seed,
  Eigen::MatrixXd& centers);

} // namespace mesh2fab
