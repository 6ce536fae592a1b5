#include "vtkMesh2FabStage.h"

#include "vtkObject.h"
#include "vtkSetGet.h"

namespace mesh2fab
{

bool StageRun::readAnalysed(vtkPolyData* input, PolyDataModel& read, const char* before)
{
  std::string error;
  if (!ReadModel(input, read, error))
  {
    vtkErrorWithObjectMacro(this->Filter, << "Cannot " << this->Action << ": " << error << ".");
    return false;
  }
  if (!read.model.analysed)
  {
    vtkErrorWithObjectMacro(this->Filter,
      << "Cannot " << this->Action << ": the input has no part analysis arrays; run " << before
      << " first.");
    return false;
  }
  return true;
}

bool StageRun::database(vtkDataObject* input,
  const char* cacheDirectory,
  const DatabaseSubset& subset,
  DatabaseHandle& handle,
  Warnings& warnings)
{
  std::string error;
  if (!DatabaseFor(input, cacheDirectory ? cacheDirectory : "", subset, handle, error, warnings))
  {
    vtkErrorWithObjectMacro(this->Filter, << "Cannot " << this->Action << ": " << error << ".");
    return false;
  }
  return true;
}

ProgressCallback StageRun::progress(double begin, double end) const
{
  vtkAlgorithm* filter = this->Filter;
  return [filter, begin, end](double f)
  {
    filter->UpdateProgress(begin + (end - begin) * f);
    return !filter->GetAbortExecute();
  };
}

int StageRun::finish(const Status& status,
  const char* failure,
  const Warnings& warnings,
  bool& write)
{
  write = false;
  if (status.wasAborted())
  {
    return 1;
  }
  if (!status)
  {
    vtkErrorWithObjectMacro(this->Filter, << failure << ": " << status.message() << ".");
    return 0;
  }
  for (const auto& w : warnings)
  {
    vtkWarningWithObjectMacro(this->Filter, << w << ".");
  }
  write = true;
  return 1;
}

bool StageRun::stockTable(const char* file, StockTable& table, const StockTable*& use)
{
  use = nullptr;
  if (!file || !*file)
  {
    return true;
  }
  const Status read = readStockTable(file, table);
  if (!read)
  {
    vtkErrorWithObjectMacro(this->Filter, << "Cannot " << this->Action << ": StockFile: " << read.message() << ".");
    return false;
  }
  use = &table;
  return true;
}

int StageRun::fail(const std::string& message)
{
  vtkErrorWithObjectMacro(this->Filter, << message << ".");
  return 0;
}

} // namespace mesh2fab
