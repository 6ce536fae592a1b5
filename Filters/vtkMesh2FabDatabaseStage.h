/**
 * @class   vtkMesh2FabDatabaseStage
 * @brief   base of the Mesh2Fab stages that learn from the tagged database
 *
 * Input 0 is the model; input 1 (optional) the database, a
 * vtkPartitionedDataSetCollection of tagged models (Mesh2Fab Database), the
 * default database when it is not connected. Output 0 is the model, output 1
 * its contact and repetition graph. The training of a database is cached on
 * disk in CacheDirectory (empty: the default, ~/.cache/mesh2fab).
 *
 * @sa vtkMesh2FabMaterialSuggestion vtkMesh2FabReform vtkMesh2FabAngleOptimization
 * vtkMesh2FabJointInference
 */
#ifndef vtkMesh2FabDatabaseStage_h
#define vtkMesh2FabDatabaseStage_h

#include "mesh2fabFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class MESH2FABFILTERS_EXPORT vtkMesh2FabDatabaseStage : public vtkPolyDataAlgorithm
{
public:
  vtkTypeMacro(vtkMesh2FabDatabaseStage, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Connects the database (a vtkPartitionedDataSetCollection of tagged models). */
  void SetDatabaseConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  ///@{
  /** Folder of the training cache; empty for the default. */
  vtkSetStringMacro(CacheDirectory);
  vtkGetStringMacro(CacheDirectory);
  ///@}

protected:
  vtkMesh2FabDatabaseStage();
  ~vtkMesh2FabDatabaseStage() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;

  char* CacheDirectory = nullptr;

private:
  vtkMesh2FabDatabaseStage(const vtkMesh2FabDatabaseStage&) = delete;
  void operator=(const vtkMesh2FabDatabaseStage&) = delete;
};

#endif
