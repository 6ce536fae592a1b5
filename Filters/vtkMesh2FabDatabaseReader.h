/**
 * @class   vtkMesh2FabDatabaseReader
 * @brief   reads a tagged Mesh2Fab database (the default one when no file is named)
 *
 * Reads the `.vtpc` database that the data-driven stages learn from (see
 * vtkMesh2FabDatabase.h), checks that every model in it is a Mesh2Fab model,
 * and outputs it as a vtkPartitionedDataSetCollection. With no FileName it
 * reads the default database (`$MESH2FAB_DATABASE`, or the one installed with
 * the plugin).
 */
#ifndef vtkMesh2FabDatabaseReader_h
#define vtkMesh2FabDatabaseReader_h

#include "mesh2fabFiltersModule.h" // For export macro
#include "vtkPartitionedDataSetCollectionAlgorithm.h"

class MESH2FABFILTERS_EXPORT vtkMesh2FabDatabaseReader
  : public vtkPartitionedDataSetCollectionAlgorithm
{
public:
  static vtkMesh2FabDatabaseReader* New();
  vtkTypeMacro(vtkMesh2FabDatabaseReader, vtkPartitionedDataSetCollectionAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The `.vtpc` database; empty (the default) for the default database. */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /** The file the default database is read from (empty when there is none). */
  static std::string GetDefaultDatabasePath();

protected:
  vtkMesh2FabDatabaseReader();
  ~vtkMesh2FabDatabaseReader() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;

private:
  vtkMesh2FabDatabaseReader(const vtkMesh2FabDatabaseReader&) = delete;
  void operator=(const vtkMesh2FabDatabaseReader&) = delete;
};

#endif
