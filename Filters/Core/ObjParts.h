// Wavefront OBJ text to parts: every `o` or `g` statement starts a part named
// by it; faces before any of them go to a part named after the file (or
// "part"). Polygons are split into triangle fans; texture and normal indices
// are ignored; negative (relative) indices are supported. Groups that have no
// face are dropped, and a group name used twice continues the same part.
#pragma once

#include "Model.h"
#include "Status.h"

#include <istream>
#include <string>
#include <vector>

namespace mesh2fab
{

// Parses OBJ text into parts (names and meshes only; vertices are the ones each
// part uses, renumbered). `defaultName` names faces outside any group.
Status parseObjParts(std::istream& input,
  const std::string& defaultName,
  std::vector<Part>& parts,
  Warnings& warnings);

// Reads an OBJ file into parts; fails with a message naming the file and line.
Status readObjParts(const std::string& fileName, std::vector<Part>& parts, Warnings& warnings);

} // namespace mesh2fab
