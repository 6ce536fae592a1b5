#include "ObjParts.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <unordered_map>

namespace mesh2fab
{

namespace
{
struct Group
{
  std::string name;
  std::vector<std::array<long long, 3>> triangles; // global vertex indices
};

// Parses the vertex index of a face token "v", "v/vt", "v//vn" or "v/vt/vn".
bool parseIndex(const std::string& token, long long vertexCount, long long& index)
{
  const std::string head = token.substr(0, token.find('/'));
  if (head.empty())
  {
    return false;
  }
  errno = 0;
  char* end = nullptr;
  const long long value = std::strtoll(head.c_str(), &end, 10);
  if (errno != 0 || end == head.c_str() || *end != '\0' || value == 0)
  {
    return false;
  }
  index = value > 0 ? value - 1 : vertexCount + value;
  return true;
}

std::string trimmed(const std::string& s)
{
  const auto begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos)
  {
    return std::string();
  }
  const auto end = s.find_last_not_of(" \t\r");
  return s.substr(begin, end - begin + 1);
}
} // namespace

namespace
{
// `text` cut to at most `size` bytes without splitting a UTF-8 sequence.
std::string cutAtCharacter(const std::string& text, std::size_t size)
{
  if (text.size() <= size)
  {
    return text;
  }
  std::size_t end = size;
  while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80)
  {
    --end;
  }
  return text.substr(0, end);
}

// A name for a warning: printable, and short.
std::string shown(const std::string& name)
{
  return "'" + cutAtCharacter(name, 40) + (name.size() > 40 ? "...'" : "'");
}
} // namespace

Status parseObjParts(std::istream& input,
  const std::string& defaultName,
  std::vector<Part>& parts,
  Warnings& warnings)
{
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Group> groups;
  std::map<std::string, std::size_t> groupByName;
  std::size_t current = 0;
  bool haveCurrent = false;
  std::set<std::string> reopened;
  auto openGroup = [&](const std::string& name)
  {
    auto it = groupByName.find(name);
    if (it == groupByName.end())
    {
      it = groupByName.emplace(name, groups.size()).first;
      groups.push_back({ name, {} });
    }
    else if (haveCurrent && it->second != current)
    {
      reopened.insert(name);
    }
    current = it->second;
    haveCurrent = true;
  };

  std::string line;
  long long lineNumber = 0;
  std::size_t skippedFaces = 0;
  while (std::getline(input, line))
  {
    ++lineNumber;
    std::istringstream words(line);
    std::string keyword;
    if (!(words >> keyword) || keyword[0] == '#')
    {
      continue;
    }
    if (keyword == "v")
    {
      double xyz[3];
      for (double& c : xyz)
      {
        std::string token;
        if (!(words >> token))
        {
          return Status::error(
            "line " + std::to_string(lineNumber) + ": a vertex needs 3 coordinates");
        }
        char* end = nullptr;
        c = std::strtod(token.c_str(), &end);
        if (end == token.c_str() || *end != '\0')
        {
          return Status::error(
            "line " + std::to_string(lineNumber) + ": '" + token + "' is not a number");
        }
      }
      vertices.emplace_back(xyz[0], xyz[1], xyz[2]);
    }
    else if (keyword == "o" || keyword == "g")
    {
      std::string rest;
      std::getline(words, rest);
      rest = trimmed(rest);
      openGroup(rest.empty() ? defaultName : rest);
    }
    else if (keyword == "f")
    {
      std::vector<long long> polygon;
      std::string token;
      bool valid = true;
      while (words >> token)
      {
        long long index = 0;
        if (!parseIndex(token, static_cast<long long>(vertices.size()), index) || index < 0 ||
          index >= static_cast<long long>(vertices.size()))
        {
          valid = false;
          break;
        }
        polygon.push_back(index);
      }
      if (!valid)
      {
        return Status::error("line " + std::to_string(lineNumber) +
          ": a face refers to a vertex that does not exist ('" + token + "')");
      }
      if (polygon.size() < 3)
      {
        ++skippedFaces;
        continue;
      }
      if (!haveCurrent)
      {
        openGroup(defaultName);
      }
      for (std::size_t k = 1; k + 1 < polygon.size(); ++k)
      {
        groups[current].triangles.push_back({ { polygon[0], polygon[k], polygon[k + 1] } });
      }
    }
    // Other statements (vt, vn, usemtl, mtllib, s, l, p...) carry nothing a part needs.
  }
  if (input.bad())
  {
    return Status::error("the input could not be read");
  }
  if (skippedFaces > 0)
  {
    warnings.push_back(
      std::to_string(skippedFaces) + " faces with fewer than 3 vertices were skipped");
  }
  if (!reopened.empty())
  {
    warnings.push_back(std::to_string(reopened.size()) +
      " group names appear more than once with other groups between (" + shown(*reopened.begin()) +
      (reopened.size() > 1 ? ", ..." : "") +
      "); as OBJ defines, the faces of each name are read as one part");
  }
  parts.clear();
  for (const auto& group : groups)
  {
    if (group.triangles.empty())
    {
      continue;
    }
    Part part;
    part.name = group.name;
    std::unordered_map<long long, int> local;
    std::vector<Eigen::Vector3d> used;
    part.faces.resize(static_cast<Eigen::Index>(group.triangles.size()), 3);
    for (std::size_t t = 0; t < group.triangles.size(); ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        const long long global = group.triangles[t][static_cast<std::size_t>(k)];
        auto it = local.find(global);
        if (it == local.end())
        {
          it = local.emplace(global, static_cast<int>(used.size())).first;
          used.push_back(vertices[static_cast<std::size_t>(global)]);
        }
        part.faces(static_cast<Eigen::Index>(t), k) = it->second;
      }
    }
    part.vertices.resize(static_cast<Eigen::Index>(used.size()), 3);
    for (std::size_t v = 0; v < used.size(); ++v)
    {
      part.vertices.row(static_cast<Eigen::Index>(v)) = used[v].transpose();
    }
    parts.push_back(std::move(part));
  }
  if (parts.empty())
  {
    return Status::error("no faces were found");
  }
  return Status::success();
}

Status readObjParts(const std::string& fileName, std::vector<Part>& parts, Warnings& warnings)
{
  std::ifstream file(fileName);
  if (!file)
  {
    return Status::error("cannot open '" + fileName + "'");
  }
  std::string stem = fileName.substr(fileName.find_last_of("/\\") + 1);
  stem = stem.substr(0, stem.find_last_of('.'));
  const Status status = parseObjParts(file, stem.empty() ? "part" : stem, parts, warnings);
  if (!status)
  {
    return Status::error("'" + fileName + "': " + status.message());
  }
  return status;
}

std::string fileSafeName(const std::string& name)
{
  std::string safe = name.empty() ? std::string("part") : name;
  for (char& c : safe)
  {
    const bool keep =
      std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.';
    c = keep ? c : '_';
  }
  if (safe.size() > maximumPartNameLength)
  {
    safe.resize(maximumPartNameLength);
  }
  return safe;
}


void cleanPartNames(std::vector<Part>& parts, Warnings& warnings)
{
  std::size_t controlled = 0, cut = 0, renamed = 0;
  std::string firstRenamed;
  std::set<std::string> used;
  for (std::size_t p = 0; p < parts.size(); ++p)
  {
    std::string name = parts[p].name;
    bool control = false;
    for (char& c : name)
    {
      const auto u = static_cast<unsigned char>(c);
      if (u < 0x20 || u == 0x7F)
      {
        c = '_';
        control = true;
      }
    }
    controlled += control ? 1 : 0;
    if (name.size() > maximumPartNameLength)
    {
      name = cutAtCharacter(name, maximumPartNameLength);
      ++cut;
    }
    if (name.empty())
    {
      name = "part_" + std::to_string(p);
    }
    if (used.count(name))
    {
      const std::string base = cutAtCharacter(name, maximumPartNameLength - 8);
      std::string unique;
      for (int k = 2;; ++k)
      {
        unique = base + "_" + std::to_string(k);
        if (!used.count(unique))
        {
          break;
        }
      }
      if (renamed == 0)
      {
        firstRenamed = shown(name) + " is now " + shown(unique);
      }
      ++renamed;
      name = unique;
    }
    used.insert(name);
    parts[p].name = name;
  }
  if (controlled > 0)
  {
    warnings.push_back(std::to_string(controlled) +
      " part names held control or escape characters; they are written as '_'");
  }
  if (cut > 0)
  {
    warnings.push_back(std::to_string(cut) + " part names were longer than " +
      std::to_string(maximumPartNameLength) + " bytes and were cut");
  }
  if (renamed > 0)
  {
    warnings.push_back(std::to_string(renamed) +
      " parts had the name of an earlier part and were given a number (" + firstRenamed + ")");
  }
}

Status writeObjParts(
  const std::string& fileName, const std::vector<Part>& parts, const std::string& unit)
{
  std::ofstream out(fileName);
  if (!out)
  {
    return Status::error("cannot write '" + fileName + "'");
  }
  out.precision(9);
  out << "# Mesh2Fab model: one object per part" << (unit.empty() ? "" : ", lengths in " + unit)
      << "\n";
  long offset = 1;
  for (const Part& part : parts)
  {
    std::string name = part.name.empty() ? std::string("part") : part.name;
    for (char& c : name)
    {
      c = std::isspace(static_cast<unsigned char>(c)) ? '_' : c;
    }
    out << "o " << name << "\n";
    for (Eigen::Index v = 0; v < part.vertices.rows(); ++v)
    {
      out << "v " << part.vertices(v, 0) << " " << part.vertices(v, 1) << " " << part.vertices(v, 2)
          << "\n";
    }
    for (Eigen::Index f = 0; f < part.faces.rows(); ++f)
    {
      out << "f " << offset + part.faces(f, 0) << " " << offset + part.faces(f, 1) << " "
          << offset + part.faces(f, 2) << "\n";
    }
    offset += static_cast<long>(part.vertices.rows());
  }
  return out ? Status::success() : Status::error("cannot write '" + fileName + "'");
}

Status writeStlPart(const std::string& fileName, const Part& part, const std::string& unit)
{
  std::ofstream out(fileName, std::ios::binary);
  if (!out)
  {
    return Status::error("cannot write '" + fileName + "'");
  }
  char header[80] = {};
  // The unit first, so that a long name does not cut it off.
  const std::string title =
    unit.empty() ? "Mesh2Fab part " + part.name : "Mesh2Fab, " + unit + ", part " + part.name;
  std::copy_n(title.begin(), std::min<std::size_t>(title.size(), sizeof header), header);
  out.write(header, sizeof header);
  const auto count = static_cast<std::uint32_t>(part.faces.rows());
  out.write(reinterpret_cast<const char*>(&count), sizeof count);
  for (Eigen::Index f = 0; f < part.faces.rows(); ++f)
  {
    const Eigen::Vector3d a = part.vertices.row(part.faces(f, 0)).transpose();
    const Eigen::Vector3d b = part.vertices.row(part.faces(f, 1)).transpose();
    const Eigen::Vector3d c = part.vertices.row(part.faces(f, 2)).transpose();
    Eigen::Vector3d n = (b - a).cross(c - a);
    n = n.norm() > 0.0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::Zero();
    float values[12];
    for (int k = 0; k < 3; ++k)
    {
      values[k] = static_cast<float>(n[k]);
      values[3 + k] = static_cast<float>(a[k]);
      values[6 + k] = static_cast<float>(b[k]);
      values[9 + k] = static_cast<float>(c[k]);
    }
    out.write(reinterpret_cast<const char*>(values), sizeof values);
    const std::uint16_t attribute = 0;
    out.write(reinterpret_cast<const char*>(&attribute), sizeof attribute);
  }
  return out ? Status::success() : Status::error("cannot write '" + fileName + "'");
}

} // namespace mesh2fab
