// The steps every stage filter's RequestData shares: reading the model from
// input 0, the database from input 1, mapping the core's progress to the
// filter's (with abort), and reporting the core's status and warnings.
// Private to the module.
#ifndef vtkMesh2FabStage_h
#define vtkMesh2FabStage_h

#include "vtkMesh2FabDatabase.h"
#include "vtkMesh2FabModel.h"

#include "Status.h"
#include "Stock.h"

#include "vtkAlgorithm.h"

#include <string>

namespace mesh2fab
{

class StageRun
{
public:
  // `action` completes "Cannot ...", e.g. "suggest materials".
  StageRun(vtkAlgorithm* filter, const char* action)
    : Filter(filter)
    , Action(action)
  {
  }

  // Reads an analysed model; reports an error and returns false otherwise.
  // `before` names what to run first when the analysis arrays are missing.
  bool readAnalysed(vtkPolyData* input, PolyDataModel& read, const char* before);

  // The database connected to `input` (the default one when null).
  bool database(vtkDataObject* input,
    const char* cacheDirectory,
    const DatabaseSubset& subset,
    DatabaseHandle& handle,
    Warnings& warnings);

  // Progress of the core in [begin, end] of the filter's; false asks to stop.
  ProgressCallback progress(double begin, double end) const;

  // Reports the outcome of the core: an error (returns 0), an abort (returns 1,
  // `write` false) or success with its warnings (returns 1, `write` true).
  int finish(const Status& status, const char* failure, const Warnings& warnings, bool& write);

  // The stock table of a filter's StockFile property: `table` read from
  // `file` and `use` pointing at it, or `use` null (the project's) when the
  // property is empty; reports an error and returns false when it cannot be read.
  bool stockTable(const char* file, StockTable& table, const StockTable*& use);
  // Reports an error of the filter's own ("PartTargets: ...") and returns 0.
  int fail(const std::string& message);

private:
  vtkAlgorithm* Filter;
  std::string Action;
};

} // namespace mesh2fab

#endif
