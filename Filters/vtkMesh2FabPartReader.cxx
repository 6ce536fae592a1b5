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
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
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

// What VTK's PLY reader trusts, checked first (it crashes on a face index
// beyond the vertices, and aborts on a header that declares more than the
// file holds): the header's counts against the file's size, and every face
// index against the vertex count. Empty when the file is sound.
std::string checkPly(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    return "cannot be opened";
  }
  in.seekg(0, std::ios::end);
  const auto size = static_cast<std::uint64_t>(in.tellg());
  in.seekg(0);
  struct Property
  {
    int size = 0;      // bytes of a scalar, or of a list's items
    int countSize = 0; // bytes of a list's count, 0 for a scalar
    bool integral = true;
    bool indices = false; // a face's vertex indices
  };
  struct Element
  {
    std::string name;
    std::uint64_t count = 0;
    std::vector<Property> properties;
  };
  auto typeSize = [](const std::string& t, bool& integral)
  {
    integral = !(t == "float" || t == "float32" || t == "double" || t == "float64");
    if (t == "char" || t == "uchar" || t == "int8" || t == "uint8")
      return 1;
    if (t == "short" || t == "ushort" || t == "int16" || t == "uint16")
      return 2;
    if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" ||
      t == "float32")
      return 4;
    if (t == "double" || t == "float64")
      return 8;
    return 0;
  };
  std::vector<Element> elements;
  std::string line, format;
  std::getline(in, line);
  if (line.rfind("ply", 0) != 0)
  {
    return "is not a PLY file (no 'ply' first line)";
  }
  while (std::getline(in, line))
  {
    if (!line.empty() && line.back() == '\r')
    {
      line.pop_back();
    }
    std::istringstream words(line);
    std::string word;
    words >> word;
    if (word == "end_header")
    {
      break;
    }
    if (word == "format")
    {
      words >> format;
    }
    else if (word == "element")
    {
      Element element;
      words >> element.name >> element.count;
      if (!words)
      {
        return "has a malformed element line: '" + line + "'";
      }
      elements.push_back(element);
    }
    else if (word == "property" && !elements.empty())
    {
      std::string type;
      words >> type;
      Property property;
      if (type == "list")
      {
        std::string countType, itemType, name;
        words >> countType >> itemType >> name;
        bool countIntegral = true;
        property.countSize = typeSize(countType, countIntegral);
        property.size = typeSize(itemType, property.integral);
        property.indices = name == "vertex_indices" || name == "vertex_index";
        if (property.countSize == 0 || !countIntegral || property.size == 0)
        {
          return "has a list property of unknown types: '" + line + "'";
        }
      }
      else
      {
        property.size = typeSize(type, property.integral);
        if (property.size == 0)
        {
          return "has a property of unknown type: '" + line + "'";
        }
      }
      elements.back().properties.push_back(property);
    }
  }
  if (!in)
  {
    return "has no 'end_header' line";
  }
  const bool ascii = format == "ascii";
  const bool big = format == "binary_big_endian";
  if (!ascii && !big && format != "binary_little_endian")
  {
    return "has an unknown format '" + format + "'";
  }
  const auto headerEnd = static_cast<std::uint64_t>(in.tellg());
  // Every item takes at least a byte per scalar (two in ASCII: a digit and a
  // separator): a count beyond that is not in the file.
  std::uint64_t least = 0;
  for (const Element& element : elements)
  {
    std::uint64_t item = 0;
    for (const Property& property : element.properties)
    {
      item += ascii ? 2 : static_cast<std::uint64_t>(property.countSize ? property.countSize : property.size);
    }
    if (item > 0 && element.count > (size - headerEnd) / item)
    {
      return "declares " + std::to_string(element.count) + " " + element.name +
        " element(s), more than its " + std::to_string(size) + " bytes can hold";
    }
    least += element.count * item;
  }
  if (least > size - headerEnd)
  {
    return "declares more data than its " + std::to_string(size) + " bytes hold";
  }
  std::uint64_t vertices = 0;
  for (const Element& element : elements)
  {
    if (element.name == "vertex")
    {
      vertices = element.count;
    }
  }
  // Read the elements in order; check the face indices.
  auto readValue = [&](int bytes, bool integral, double& value) -> bool
  {
    if (ascii)
    {
      return static_cast<bool>(in >> value);
    }
    unsigned char raw[8] = { 0 };
    if (!in.read(reinterpret_cast<char*>(raw), bytes))
    {
      return false;
    }
    if (big)
    {
      std::reverse(raw, raw + bytes);
    }
    if (!integral)
    {
      value = 0.0;
      return true;
    }
    std::int64_t v = 0;
    if (bytes == 1)
      v = static_cast<std::int8_t>(raw[0]);
    else if (bytes == 2)
    {
      std::int16_t x;
      std::memcpy(&x, raw, 2);
      v = x;
    }
    else
    {
      std::int32_t x;
      std::memcpy(&x, raw, 4);
      v = x;
    }
    value = static_cast<double>(v);
    return true;
  };
  for (const Element& element : elements)
  {
    for (std::uint64_t i = 0; i < element.count; ++i)
    {
      for (const Property& property : element.properties)
      {
        double value = 0.0;
        if (property.countSize == 0)
        {
          if (!readValue(property.size, property.integral, value))
          {
            return "ends inside its " + element.name + " elements";
          }
          continue;
        }
        double count = 0.0;
        if (!readValue(property.countSize, true, count) || count < 0)
        {
          return "ends inside its " + element.name + " elements";
        }
        for (int k = 0; k < static_cast<int>(count); ++k)
        {
          if (!readValue(property.size, property.integral, value))
          {
            return "ends inside its " + element.name + " elements";
          }
          if (property.indices && element.name == "face" &&
            (value < 0 || value >= static_cast<double>(vertices)))
          {
            return "has face " + std::to_string(i) + " naming vertex " +
              std::to_string(static_cast<long long>(value)) + " of " + std::to_string(vertices);
          }
        }
      }
    }
  }
  return std::string();
}

// Reads a PLY, STL or VTP file; nullptr when it cannot be read (with the
// reason in `error` where it is known).
vtkSmartPointer<vtkPolyData> readMeshFile(const std::string& path, std::string& error)
{
  const std::string ext = lowerExtension(path);
  vtkSmartPointer<vtkAlgorithm> reader;
  if (ext == ".ply")
  {
    error = checkPly(path);
    if (!error.empty())
    {
      error = "'" + path + "' " + error;
      return nullptr;
    }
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
    std::string readError;
    vtkSmartPointer<vtkPolyData> mesh = readMeshFile(file, readError);
    if (!mesh || mesh->GetNumberOfCells() == 0)
    {
      error = readError.empty() ? "'" + file + "' could not be read or has no cells" : readError;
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
    std::string readError;
    vtkSmartPointer<vtkPolyData> mesh = readMeshFile(path, readError);
    if (!mesh || mesh->GetNumberOfCells() == 0)
    {
      if (readError.empty())
      {
        vtkErrorMacro(<< "'" << path << "' could not be read or has no cells.");
      }
      else
      {
        vtkErrorMacro(<< readError << ".");
      }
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
  mesh2fab::cleanPartNames(model.parts, warnings);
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
