#include "vtkMesh2FabDatabaseReader.h"

#include "vtkMesh2FabDatabase.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPartitionedDataSetCollection.h"

vtkStandardNewMacro(vtkMesh2FabDatabaseReader);

//------------------------------------------------------------------------------
vtkMesh2FabDatabaseReader::vtkMesh2FabDatabaseReader()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkMesh2FabDatabaseReader::~vtkMesh2FabDatabaseReader()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
std::string vtkMesh2FabDatabaseReader::GetDefaultDatabasePath()
{
  return mesh2fab::DefaultDatabasePath();
}

//------------------------------------------------------------------------------
int vtkMesh2FabDatabaseReader::RequestData(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  auto* output = vtkPartitionedDataSetCollection::GetData(outputVector, 0);
  const std::string path = (this->FileName && *this->FileName) ? std::string(this->FileName)
                                                               : mesh2fab::DefaultDatabasePath();
  vtkSmartPointer<vtkPartitionedDataSetCollection> database;
  std::string error;
  if (!mesh2fab::ReadDatabaseFile(path, database, error))
  {
    vtkErrorMacro(<< error << ".");
    return 0;
  }
  this->UpdateProgress(0.5);
  std::vector<mesh2fab::Model> models;
  mesh2fab::Warnings warnings;
  if (!mesh2fab::ModelsFromDatabase(database, models, error, warnings))
  {
    vtkErrorMacro(<< "'" << path << "' is not a Mesh2Fab database: " << error << ".");
    return 0;
  }
  for (const auto& w : warnings)
  {
    vtkWarningMacro(<< w << ".");
  }
  output->ShallowCopy(database);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMesh2FabDatabaseReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(default)") << "\n";
}
