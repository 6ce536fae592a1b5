#include "vtkMesh2FabPartReader.h"

#include "vtkMesh2FabArrayNames.h"
#include "vtkMesh2FabModel.h"

#include "ObjParts.h"

#include "vtkCellData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPLYReader.h"
#include "vtkPolyData.h"
#include "vtkSTLReader.h"
#include "vtkXMLPolyDataReader.h"

#include <vtksys/Directory.hxx>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMesh2FabPartReader);

namespace
{
std::string lowerExtension(const std::string& path)
{
  return vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameLastExtension(path));
}

bool isPartFile(const std::string& path)
{
  const std::string ext = lowerExtension(path);
  return ext == ".obj" || ext == ".ply" || ext == ".stl" || ext == ".vtp";
}

// Part files of a folder, sorted by name.
std::vector<std::string> partFiles(const std::string& folder)
{
  std::vector<std::string> files;
  vtksys::Directory directory;
  if (!directory.Load(folder))
  {
    return files;
  }
  for (unsigned long i = 0; i < directory.GetNumberOfFiles(); ++i)
  {
    const std::string name = directory.GetFile(i);
    const std::string path = folder + "/" + name;
    if (name[0] != '.' && isPartFile(name) && !vtksys::SystemTools::FileIsDirectory(path))
    {
      files.push_back(path);
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

// Reads a PLY, STL or VTP file; nullptr when it cannot be read.
vtkSmartPointer<vtkPolyData> readMeshFile(const std::string& path)
{
  const std::string ext = lowerExtension(path);
  vtkSmartPointer<vtkAlgorithm> reader;
  if (ext == ".ply")
  {
    auto r = vtkSmartPointer<vtkPLYReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (ext == ".stl")
  {
    auto r = vtkSmartPointer<vtkSTLReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (ext == ".vtp")
  {
    auto r = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else
  {
    return nullptr;
  }
  reader->Update();
  auto* read = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!read)
  {
    return nullptr;
  }
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->ShallowCopy(read);
  return output;
}

// Marks every cell of `mesh` as part 0.
void markOnePart(vtkPolyData* mesh)
{
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName(mesh2fab::arrays::PartId);
  ids->SetNumberOfValues(mesh->GetNumberOfCells());
  ids->FillValue(0);
  mesh->GetCellData()->AddArray(ids);
}

std::string stem(const std::string& path)
{
  return vtksys::SystemTools::GetFilenameWithoutLastExtension(path);
}
} // namespace

//------------------------------------------------------------------------------
vtkMesh2FabPartReader::vtkMesh2FabPartReader()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkMesh2FabPartReader::~vtkMesh2FabPartReader()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
int vtkMesh2FabPartReader::CanReadFile(const char* name)
{
  if (!name)
  {
    return 0;
  }
  const std::string path(name);
  if (vtksys::SystemTools::FileIsDirectory(path))
  {
    return partFiles(path).empty() ? 0 : 1;
  }
  return vtksys::SystemTools::FileExists(path) && isPartFile(path) ? 1 : 0;
}

//------------------------------------------------------------------------------
int vtkMesh2FabPartReader::RequestData(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "No file name was given.");
    return 0;
  }
  const std::string path(this->FileName);
  if (!vtksys::SystemTools::FileExists(path))
  {
    vtkErrorMacro(<< "'" << path << "' does not exist.");
    return 0;
  }

  mesh2fab::Model model;
  mesh2fab::Warnings warnings;
  std::string error;
  // One file read as one part named `name`; false on failure (error set).
  auto readOnePart = [&](const std::string& file, const std::string& name) -> bool
  {
    if (lowerExtension(file) == ".obj")
    {
      std::vector<mesh2fab::Part> groups;
      const mesh2fab::Status status = mesh2fab::readObjParts(file, groups, warnings);
      if (!status)
      {
        error = status.message();
        return false;
      }
      mesh2fab::Part part;
      part.name = name;
      for (const auto& g : groups)
      {
        const Eigen::Index v0 = part.vertices.rows();
        const Eigen::Index f0 = part.faces.rows();
        part.vertices.conservativeResize(v0 + g.vertices.rows(), 3);
        part.vertices.bottomRows(g.vertices.rows()) = g.vertices;
        part.faces.conservativeResize(f0 + g.faces.rows(), 3);
        part.faces.bottomRows(g.faces.rows()) = (g.faces.array() + static_cast<int>(v0)).matrix();
      }
      model.parts.push_back(std::move(part));
      return true;
    }
    vtkSmartPointer<vtkPolyData> mesh = readMeshFile(file);
    if (!mesh || mesh->GetNumberOfCells() == 0)
    {
      error = "'" + file + "' could not be read or has no cells";
      return false;
    }
    markOnePart(mesh);
    mesh2fab::PolyDataModel read;
    if (!mesh2fab::ReadModel(mesh, read, error))
    {
      error = "'" + file + "': " + error;
      return false;
    }
    read.model.parts[0].name = name;
    model.parts.push_back(std::move(read.model.parts[0]));
    return true;
  };

  if (vtksys::SystemTools::FileIsDirectory(path))
  {
    const std::vector<std::string> files = partFiles(path);
    if (files.empty())
    {
      vtkErrorMacro(<< "The folder '" << path << "' holds no part files (.obj, .ply, .stl, .vtp).");
      return 0;
    }
    for (std::size_t i = 0; i < files.size(); ++i)
    {
      if (!readOnePart(files[i], stem(files[i])))
      {
        vtkErrorMacro(<< error);
        return 0;
      }
      this->UpdateProgress(static_cast<double>(i + 1) / files.size());
      if (this->GetAbortExecute())
      {
        return 1;
      }
    }
  }
  else if (lowerExtension(path) == ".obj")
  {
    const mesh2fab::Status status = mesh2fab::readObjParts(path, model.parts, warnings);
    if (!status)
    {
      vtkErrorMacro(<< status.message());
      return 0;
    }
    if (model.parts.size() == 1 && this->SplitByConnectivity)
    {
      // No part structure: parts by face connectivity.
      auto single = mesh2fab::ToPolyData(model);
      single->GetCellData()->RemoveArray(mesh2fab::arrays::PartId);
      mesh2fab::PolyDataModel read;
      if (!mesh2fab::ReadModel(single, read, error))
      {
        vtkErrorMacro(<< "'" << path << "': " << error);
        return 0;
      }
      const std::string base = model.parts[0].name;
      model = std::move(read.model);
      for (std::size_t p = 0; p < model.parts.size(); ++p)
      {
        model.parts[p].name = model.parts.size() == 1 ? base : base + "_" + std::to_string(p);
      }
    }
  }
  else if (isPartFile(path))
  {
    vtkSmartPointer<vtkPolyData> mesh = readMeshFile(path);
    if (!mesh || mesh->GetNumberOfCells() == 0)
    {
      vtkErrorMacro(<< "'" << path << "' could not be read or has no cells.");
      return 0;
    }
    if (!this->SplitByConnectivity && !mesh->GetCellData()->GetArray(mesh2fab::arrays::PartId))
    {
      markOnePart(mesh);
    }
    mesh2fab::PolyDataModel read;
    if (!mesh2fab::ReadModel(mesh, read, error))
    {
      vtkErrorMacro(<< "'" << path << "': " << error);
      return 0;
    }
    model = std::move(read.model);
    if (!mesh->GetFieldData()->GetAbstractArray(mesh2fab::arrays::PartName))
    {
      for (std::size_t p = 0; p < model.parts.size(); ++p)
      {
        model.parts[p].name =
          model.parts.size() == 1 ? stem(path) : stem(path) + "_" + std::to_string(p);
      }
    }
  }
  else
  {
    vtkErrorMacro(
      << "'" << path
      << "' is not a file Mesh2Fab reads (.obj, .ply, .stl, .vtp, or a folder of them).");
    return 0;
  }
  for (const auto& w : warnings)
  {
    vtkWarningMacro(<< "'" << path << "': " << w);
  }
  // OBJ files are +Y up by convention (IKEA, PartNet, ShapeNet models); other
  // formats say nothing unless they carry ModelUpAxis.
  if (model.up.norm() == 0.0)
  {
    bool obj = lowerExtension(path) == ".obj";
    if (vtksys::SystemTools::FileIsDirectory(path))
    {
      const std::vector<std::string> files = partFiles(path);
      obj = !files.empty() &&
        std::all_of(files.begin(),
          files.end(),
          [](const std::string& f) { return lowerExtension(f) == ".obj"; });
    }
    if (obj)
    {
      model.up = Eigen::Vector3d::UnitY();
    }
  }
  output->ShallowCopy(mesh2fab::ToPolyData(model));
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMesh2FabPartReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "SplitByConnectivity: " << this->SplitByConnectivity << "\n";
}
