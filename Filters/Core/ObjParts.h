// Wavefront OBJ text to parts, and parts to OBJ and STL files.
//
// Reading: every `o` or `g` statement starts a part named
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

// Writes the parts as one OBJ, each an `o` group named by the part (spaces
// made underscores), so that parseObjParts reads the same parts back. With a
// `unit` ("millimetres"), the first comment names the unit of its lengths.
Status writeObjParts(
  const std::string& fileName, const std::vector<Part>& parts, const std::string& unit = "");

// Writes one part as a binary STL (facet normals from the vertex order); the
// 80-byte header names the part, and the unit of its lengths where given.
Status writeStlPart(const std::string& fileName, const Part& part, const std::string& unit = "");

// A part name made safe as a file name: letters, digits, '-', '_' and '.' kept,
// anything else '_', and no longer than maximumPartNameLength bytes (a file
// name may not exceed 255).
std::string fileSafeName(const std::string& name);

// Part names as the outputs (OBJ groups, CSV files, the terminal) can carry
// them: control and escape bytes become '_', a name is cut to
// maximumPartNameLength bytes (at a character boundary), an empty name becomes
// part_N, and names that repeat get _2, _3... Each change is a warning.
constexpr std::size_t maximumPartNameLength = 100;
void cleanPartNames(std::vector<Part>& parts, Warnings& warnings);

} // namespace mesh2fab
