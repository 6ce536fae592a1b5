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
  vtkSmartPointer<vtkPartitionedDataSetCollection>& database, std::string& error);

// Writes a database; false with a message when it cannot.
bool WriteDatabaseFile(
  vtkPartitionedDataSetCollection* database, const std::string& fileName, std::string& error);

// The models of a database (any composite of vtkPolyData models, or one model).
// Models that are not analysed are analysed here (with a warning).
bool ModelsFromDatabase(vtkDataObject* database, std::vector<Model>& models, std::string& error,
  Warnings& warnings);

// A database of the given models, each partition named by `names` (when given).
vtkSmartPointer<vtkPartitionedDataSetCollection> DatabaseFromModels(
  const std::vector<Model>& models, const std::vector<std::string>& names = {});

} // namespace mesh2fab

#endif
