#include "vtkMesh2FabDatabaseStage.h"

#include "vtkDataObject.h"
#include "vtkInformation.h"

//------------------------------------------------------------------------------
vtkMesh2FabDatabaseStage::vtkMesh2FabDatabaseStage()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
}

//------------------------------------------------------------------------------
vtkMesh2FabDatabaseStage::~vtkMesh2FabDatabaseStage()
{
  this->SetCacheDirectory(nullptr);
}

//------------------------------------------------------------------------------
int vtkMesh2FabDatabaseStage::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

//------------------------------------------------------------------------------
void vtkMesh2FabDatabaseStage::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CacheDirectory: " << (this->CacheDirectory ? this->CacheDirectory : "(default)")
     << "\n";
}
