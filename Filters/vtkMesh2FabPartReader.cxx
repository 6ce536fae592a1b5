#include "vtkMesh2FabPartReader.h"

#include "vtkMesh2FabArrayNames.h"
#include "vtkMesh2FabModel.h"

#include "ObjParts.h"
#include "PartAnalysis.h"
#include "TagFile.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSTLReader.h"
#include "vtkXMLPolyDataReader.h"

#include <vtksys/Directory.hxx>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <cmath>
#include <cstdlib>
#include <limits>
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

// Opens `path` for binary reading at its start, with its size in bytes.
bool openSized(const std::string& path, std::ifstream& in, std::uint64_t& size)
{
  in.open(path, std::ios::binary);
  if (!in)
  {
    return false;
  }
  in.seekg(0, std::ios::end);
  size = static_cast<std::uint64_t>(std::max<std::streamoff>(0, in.tellg()));
  in.seekg(0);
  return true;
}

// Reads a PLY file (ASCII, binary little or big endian) into points and
// polygons: the vertices' x, y and z, the faces' vertex_indices; other
// properties are read past. Our own reader, strict where VTK's trusts the
// file (VTK's crashed on a face index beyond the vertices, on a line short of
// its values, on a face element without vertex_indices, on an empty header
// line, and aborted on a header declaring more than the file holds). Empty
// when it was read; else why not.
std::string readPly(const std::string& path, vtkSmartPointer<vtkPolyData>& mesh)
{
  std::ifstream in;
  std::uint64_t size = 0;
  if (!openSized(path, in, size))
  {
    return "cannot be opened";
  }
  struct Property
  {
    std::string name;
    int size = 0;      // bytes of a scalar, or of a list's items
    int countSize = 0; // bytes of a list's count, 0 for a scalar
    bool integral = true;
    bool isSigned = true;
    bool countSigned = false;
  };
  struct Element
  {
    std::string name;
    std::uint64_t count = 0;
    std::vector<Property> properties;
  };
  auto typeSize = [](const std::string& t, bool& integral, bool& isSigned)
  {
    integral = !(t == "float" || t == "float32" || t == "double" || t == "float64");
    isSigned = !(t == "uchar" || t == "uint8" || t == "ushort" || t == "uint16" || t == "uint" ||
      t == "uint32");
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
    auto spare = [&words]()
    {
      std::string more;
      return static_cast<bool>(words >> more);
    };
    if (word == "comment" || word == "obj_info")
    {
      continue;
    }
    if (word == "format")
    {
      words >> format;
    }
    else if (word == "element")
    {
      Element element;
      words >> element.name >> element.count;
      if (!words || spare())
      {
        return "has a malformed element line: '" + line.substr(0, 60) + "'";
      }
      elements.push_back(element);
    }
    else if (word == "property")
    {
      if (elements.empty())
      {
        return "has a property before any element";
      }
      std::string type;
      words >> type;
      Property property;
      if (type == "list")
      {
        std::string countType, itemType;
        words >> countType >> itemType >> property.name;
        bool countIntegral = true;
        property.countSize = typeSize(countType, countIntegral, property.countSigned);
        property.size = typeSize(itemType, property.integral, property.isSigned);
        if (!words || spare() || property.countSize == 0 || !countIntegral || property.size == 0)
        {
          return "has a malformed list property: '" + line.substr(0, 60) + "'";
        }
      }
      else
      {
        property.size = typeSize(type, property.integral, property.isSigned);
        words >> property.name;
        if (!words || spare() || property.size == 0)
        {
          return "has a malformed property: '" + line.substr(0, 60) + "'";
        }
      }
      elements.back().properties.push_back(property);
    }
    else
    {
      return "has a header line that is not PLY: '" + line.substr(0, 60) + "'";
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
  for (const Element& element : elements)
  {
    std::uint64_t item = 0;
    for (const Property& property : element.properties)
    {
      item += ascii ? 2 : static_cast<std::uint64_t>(property.countSize ? property.countSize : property.size);
    }
    if (item == 0 && element.count > 0)
    {
      return "declares " + std::to_string(element.count) + " " + element.name +
        " element(s) with no properties";
    }
    if (item > 0 && element.count > (size - headerEnd) / item)
    {
      return "declares " + std::to_string(element.count) + " " + element.name +
        " element(s), more than its " + std::to_string(size) + " bytes can hold";
    }
  }
  std::uint64_t vertexCount = 0;
  for (const Element& element : elements)
  {
    if (element.name == "vertex")
    {
      vertexCount = element.count;
      for (const char* axis : { "x", "y", "z" })
      {
        if (std::none_of(element.properties.begin(), element.properties.end(),
              [&](const Property& p) { return p.name == axis && p.countSize == 0; }))
        {
          return "has vertices without an " + std::string(axis) + " property";
        }
      }
    }
  }
  for (const Element& element : elements)
  {
    if (element.name == "face" &&
      std::none_of(element.properties.begin(), element.properties.end(),
        [](const Property& p) { return p.name == "vertex_indices" && p.countSize != 0; }))
    {
      return "has faces without a vertex_indices list";
    }
  }
  std::istringstream words; // the current line, in ASCII
  auto readValue = [&](int bytes, bool integral, bool isSigned, double& value) -> bool
  {
    if (ascii)
    {
      std::string word;
      if (!(words >> word))
      {
        return false;
      }
      char* end = nullptr;
      value = std::strtod(word.c_str(), &end);
      return end != word.c_str() && *end == '\0';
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
      if (bytes == 4)
      {
        float f;
        std::memcpy(&f, raw, 4);
        value = f;
      }
      else
      {
        double d;
        std::memcpy(&d, raw, 8);
        value = d;
      }
      return true;
    }
    std::uint64_t u = 0;
    std::memcpy(&u, raw, static_cast<std::size_t>(bytes)); // little endian host
    if (isSigned && bytes < 8 && (u >> (8 * bytes - 1)) != 0)
    {
      value = static_cast<double>(static_cast<std::int64_t>(u) - (std::int64_t(1) << (8 * bytes)));
    }
    else
    {
      value = static_cast<double>(u);
    }
    return true;
  };
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  std::vector<vtkIdType> polygon;
  for (const Element& element : elements)
  {
    const bool vertex = element.name == "vertex", face = element.name == "face";
    if (vertex)
    {
      points->SetNumberOfPoints(static_cast<vtkIdType>(element.count));
    }
    for (std::uint64_t i = 0; i < element.count; ++i)
    {
      if (ascii)
      {
        if (!std::getline(in, line))
        {
          return "ends inside its " + element.name + " elements";
        }
        words.clear();
        words.str(line);
      }
      double xyz[3] = { 0.0, 0.0, 0.0 };
      for (const Property& property : element.properties)
      {
        double value = 0.0;
        if (property.countSize == 0)
        {
          if (!readValue(property.size, property.integral, property.isSigned, value))
          {
            return ascii ? "has " + element.name + " " + std::to_string(i) +
                " on a line without all its values"
                         : "ends inside its " + element.name + " elements";
          }
          if (vertex && property.name.size() == 1 && property.name[0] >= 'x' &&
            property.name[0] <= 'z')
          {
            xyz[property.name[0] - 'x'] = value;
          }
          continue;
        }
        double count = 0.0;
        if (!readValue(property.countSize, true, property.countSigned, count) || !(count >= 0.0) ||
          count > 1e6)
        {
          return ascii ? "has " + element.name + " " + std::to_string(i) +
              " on a line without all its values"
                       : "ends inside its " + element.name + " elements";
        }
        const bool indices = face && property.name == "vertex_indices";
        polygon.clear();
        for (int k = 0; k < static_cast<int>(count); ++k)
        {
          if (!readValue(property.size, property.integral, property.isSigned, value))
          {
            return ascii ? "has " + element.name + " " + std::to_string(i) +
                " on a line without all its values"
                         : "ends inside its " + element.name + " elements";
          }
          if (indices)
          {
            if (!(value >= 0.0 && value < static_cast<double>(vertexCount)))
            {
              return "has face " + std::to_string(i) + " naming vertex " +
                std::to_string(static_cast<long long>(value)) + " of " +
                std::to_string(vertexCount);
            }
            polygon.push_back(static_cast<vtkIdType>(value));
          }
        }
        if (indices && polygon.size() >= 3)
        {
          polys->InsertNextCell(static_cast<vtkIdType>(polygon.size()), polygon.data());
        }
      }
      if (vertex)
      {
        points->SetPoint(static_cast<vtkIdType>(i), xyz);
      }
    }
  }
  mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  return std::string();
}

// A binary STL's triangle count against the file's size, before VTK's reader
// allocates for it (a damaged count aborted it). VTK takes a file for binary
// when a byte of its first 256 is beyond ASCII. Empty when it may be read.
std::string checkStl(const std::string& path)
{
  std::ifstream in;
  std::uint64_t size = 0;
  if (!openSized(path, in, size))
  {
    return "cannot be opened";
  }
  unsigned char head[256] = { 0 };
  in.read(reinterpret_cast<char*>(head), sizeof head);
  const auto got = static_cast<std::size_t>(in.gcount());
  const bool binary = std::any_of(head, head + got, [](unsigned char c) { return c > 127; });
  if (!binary)
  {
    return std::string();
  }
  if (size < 84)
  {
    return "is a binary STL of " + std::to_string(size) + " bytes, shorter than its header";
  }
  std::uint32_t count = 0;
  std::memcpy(&count, head + 80, sizeof count);
  if (84 + 50 * static_cast<std::uint64_t>(count) > size)
  {
    return "declares " + std::to_string(count) + " triangles, more than its " +
      std::to_string(size) + " bytes hold";
  }
  return std::string();
}

// The values of every `key` (an attribute with its '="') in `xml`, each with
// its number (NaN where it is not one).
std::vector<std::pair<std::string, long double>> attributeValues(const std::string& xml,
  const std::string& key)
{
  std::vector<std::pair<std::string, long double>> values;
  for (std::size_t at = xml.find(key); at != std::string::npos; at = xml.find(key, at + 1))
  {
    const std::size_t begin = at + key.size();
    const std::size_t end = xml.find('"', begin);
    const std::string value = xml.substr(begin, end == std::string::npos ? 0 : end - begin);
    char* stop = nullptr;
    const long double number = std::strtold(value.c_str(), &stop);
    values.emplace_back(value,
      value.empty() || *stop != '\0' ? std::numeric_limits<long double>::quiet_NaN() : number);
  }
  return values;
}

// What a VTP file's pieces declare, checked against the file's size before
// VTK's reader allocates for it (a header declaring 2e9 points aborted it):
// the data declared, at 12 bytes a point and 8 a cell at the least, can be at
// most twice the file's size, or 1100 times where it is compressed (zlib's
// limit is about 1032). Empty when it may be read; else why not.
std::string checkVtp(const std::string& path)
{
  std::ifstream in;
  std::uint64_t size = 0;
  if (!openSized(path, in, size))
  {
    return "cannot be opened";
  }
  // The XML before the appended data holds every piece's counts.
  std::string head(static_cast<std::size_t>(std::min<std::uint64_t>(size, 16u << 20)), '\0');
  in.read(&head[0], static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  const std::size_t appended = head.find("<AppendedData");
  if (appended != std::string::npos)
  {
    head.resize(appended);
  }
  const bool compressed = head.find("compressor=\"vtk") != std::string::npos;
  long double declared = 0.0L;
  for (const char* attribute : { "NumberOfPoints=\"", "NumberOfVerts=\"", "NumberOfLines=\"",
         "NumberOfStrips=\"", "NumberOfPolys=\"" })
  {
    const std::string key(attribute);
    for (const auto& [value, count] : attributeValues(head, key))
    {
      if (!(count >= 0.0L) || count != std::floor(count))
      {
        return "declares " + key.substr(0, key.size() - 2) + " \"" + value.substr(0, 30) + "\"";
      }
      declared += count * (key == "NumberOfPoints=\"" ? 12.0L : 8.0L);
    }
  }
  // Each array's components and tuples, as VTK's reader sizes its arrays by
  // them (NumberOfComponents="-1e300" threw out of it).
  for (const std::string key : { "NumberOfComponents=\"", "NumberOfTuples=\"" })
  {
    for (const auto& [value, count] : attributeValues(head, key))
    {
      const bool components = key == "NumberOfComponents=\"";
      if (count != std::floor(count) || !(count >= (components ? 1.0L : 0.0L)) ||
        (components && count > 1024.0L))
      {
        return "declares " + key.substr(0, key.size() - 2) + " \"" + value.substr(0, 30) + "\"";
      }
      if (!components)
      {
        declared += count;
      }
    }
  }
  const long double factor = compressed ? 1100.0L : 2.0L;
  if (declared > factor * static_cast<long double>(size) + 4096.0L)
  {
    return "declares more points and cells than its " + std::to_string(size) +
      " bytes can hold";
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
    vtkSmartPointer<vtkPolyData> mesh;
    error = readPly(path, mesh);
    if (!error.empty())
    {
      error = "'" + path + "' " + error;
      return nullptr;
    }
    return mesh;
  }
  else if (ext == ".stl")
  {
    error = checkStl(path);
    if (!error.empty())
    {
      error = "'" + path + "' " + error;
      return nullptr;
    }
    auto r = vtkSmartPointer<vtkSTLReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (ext == ".vtp")
  {
    error = checkVtp(path);
    if (!error.empty())
    {
      error = "'" + path + "' " + error;
      return nullptr;
    }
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
  this->SetTagFileName(nullptr);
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
  this->Tagged = false;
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
      // Per-part field arrays are of the one part; the parts are named below.
      single->GetFieldData()->Initialize();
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
  // The tag sidecar of a folder (or the one named): analysed for the
  // contacts its joints are on, then tagged.
  std::string tagPath = this->TagFileName ? this->TagFileName : "";
  if (tagPath.empty() && vtksys::SystemTools::FileIsDirectory(path))
  {
    const std::string own = path + "/" + mesh2fab::tagFileName;
    tagPath = vtksys::SystemTools::FileExists(own) ? own : std::string();
  }
  if (this->ReadTags && !tagPath.empty())
  {
    std::ifstream tagFile(tagPath);
    if (!tagFile)
    {
      vtkErrorMacro(<< "Cannot read the tag file '" << tagPath << "'.");
      return 0;
    }
    const std::string text(
      (std::istreambuf_iterator<char>(tagFile)), std::istreambuf_iterator<char>());
    mesh2fab::Warnings analysisWarnings;
    const mesh2fab::Status analysed = mesh2fab::analyzeModel(model,
      mesh2fab::PartAnalysisOptions(),
      analysisWarnings,
      [this](double f)
      {
        this->UpdateProgress(0.8 + 0.2 * f);
        return !this->GetAbortExecute();
      });
    if (analysed.wasAborted())
    {
      return 1;
    }
    if (!analysed)
    {
      vtkErrorMacro(<< "'" << path << "': " << analysed.message() << ".");
      return 0;
    }
    if (const mesh2fab::Status tagged = mesh2fab::applyTags(text, tagPath, model); !tagged)
    {
      vtkErrorMacro(<< tagged.message() << ".");
      return 0;
    }
    this->Tagged = true;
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
  os << indent << "ReadTags: " << this->ReadTags << "\n";
  os << indent << "TagFileName: " << (this->TagFileName ? this->TagFileName : "(none)") << "\n";
}
