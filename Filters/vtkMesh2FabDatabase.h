/**
 * @file   vtkMesh2FabDatabase.h
 * @brief  Tagged databases on disk and on the pipeline.
 *
 * A Mesh2Fab database is a vtkPartitionedDataSetCollection: one partitioned
 * dataset per model, each holding one vtkPolyData, an analysed and tagged
 * Mesh2Fab model (PartMaterial on every part, JointType on the contacts,
 * ModelCategory). On disk it is the `.vtpc` file of VTK's XML format (a small
 * index file and a folder of `.vtp` pieces beside it), which ParaView opens as
 * it is. The default database is generated at build time and installed in
 * `share/mesh2fab/database.vtpc`.
 */
#ifndef vtkMesh2FabDatabase_h
#define vtkMesh2FabDatabase_h

#include "Model.h"
#include "Status.h"
#include "Training.h"

#include <cstdint>
#include <memory>

#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkDataObject;
class vtkPartitionedDataSetCollection;

namespace mesh2fab
{

// The default database: $MESH2FAB_DATABASE when set, else share/mesh2fab/database.vtpc
// beside the installed library, else the one of the build tree. Empty when none exists.
std::string DefaultDatabasePath();

// Reads a `.vtpc` database; false with a message when it is missing or unreadable.
bool ReadDatabaseFile(const std::string& fileName,
  vtkSmartPointer<vtkPartitionedDataSetCollection>& database,
  std::string& error);

// Writes a database (FILE.vtpc and its pieces in FILE/) whole: into a staging
// folder beside it, then moved into place, replacing the pieces folder as a
// whole so that no stale piece stays. Without `overwrite` an existing file or
// pieces folder is refused; a pieces folder holding anything but pieces of
// that name is never replaced. False with a message when it cannot.
bool WriteDatabaseFile(vtkPartitionedDataSetCollection* database,
  const std::string& fileName,
  std::string& error,
  bool overwrite = false);

// The models of a database (any composite of vtkPolyData models, or one model).
// Models that are not analysed are analysed here (with a warning).
bool ModelsFromDatabase(vtkDataObject* database,
  std::vector<Model>& models,
  std::string& error,
  Warnings& warnings);

// A database of the given models, each partition named by `names` (when given).
vtkSmartPointer<vtkPartitionedDataSetCollection> DatabaseFromModels(
  const std::vector<Model>& models,
  const std::vector<std::string>& names = {});

// The models of the generated database (Furniture.h: defaultDatabaseRecipe of
// `seed` and `scale`), analysed, named "<category>_<style>_<seed>".
// `progress` gets the fraction done; false from it stops (an error "stopped").
bool GenerateDefaultModels(std::uint64_t seed,
  int scale,
  std::vector<Model>& models,
  std::vector<std::string>& names,
  std::string& error,
  const ProgressCallback& progress = ProgressCallback());

// Tagged models from folders of part files, read by vtkMesh2FabPartReader with
// their tags applied. Without `tagsRoot` each folder is one model with its own
// mesh2fab-tags.json (required), named by the folder. With it, each folder is
// a collection: every tagsRoot/<path>/mesh2fab-tags.json tags the model in
// <folder>/<path>, named by <path> ('/' as '_', lower case). False with a
// message naming the folder or tag file at the first that cannot be read.
bool ReadTaggedModels(const std::vector<std::string>& folders,
  const std::string& tagsRoot,
  std::vector<Model>& models,
  std::vector<std::string>& names,
  std::string& error,
  const ProgressCallback& progress = ProgressCallback());

// Which models of a database a filter learns from (fig:subset and
// fig:change_database of the paper: variations from other example sets).
struct DatabaseSubset
{
  std::string categories; // comma-separated ModelCategory values; empty: all
  int models = 0;         // a random subset of this many models; 0: all
  int seed = 0;           // of the random subset
};

// A database as the data-driven filters use it: its models (for geometry) and
// their training.
struct DatabaseHandle
{
  std::shared_ptr<const std::vector<Model>> models;
  std::shared_ptr<const TrainedDatabase> trained;
};

// The database a data-driven filter uses: the one connected to its database
// input, or the default database when `connected` is null, restricted to
// `subset`. Reading happens once per input (cached by the input's identity and
// modification time, or the default file's path, size and time), and the
// default file's models, once converted, are kept on disk in
// `cacheDirectory` (empty for defaultCacheDirectory()) for the next process,
// under the sizes and times of its index and pieces; training once per
// content (in memory, and on disk in the same folder).
bool DatabaseFor(vtkDataObject* connected,
  const std::string& cacheDirectory,
  const DatabaseSubset& subset,
  DatabaseHandle& handle,
  std::string& error,
  Warnings& warnings);

// Parses "name=material,name=material" (part names or ids; materials wood or
// metal) into one entry per part (Material::Unknown where not listed).
bool ParsePartMaterials(const std::string& text,
  const Model& model,
  std::vector<Material>& materials,
  std::string& error);

} // namespace mesh2fab

#endif
