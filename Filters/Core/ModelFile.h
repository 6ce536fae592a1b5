// Models in the binary form of the disk cache (BinaryFile.h): what a
// database's models are once read and converted, so that a process loads
// them in milliseconds instead of parsing and inflating the database's XML
// pieces. A file carries the key of what it was made from (the caller's:
// a database file's path, sizes and times), and loading refuses another.
#pragma once

#include "Model.h"
#include "Status.h"

#include <string>
#include <vector>

namespace mesh2fab
{

Status saveModels(const std::vector<Model>& models, const std::string& key, const std::string& fileName);

// Fails (and leaves `models` empty) for a file of another version or key, a
// damaged one, or one whose indices do not fit its parts.
Status loadModels(const std::string& fileName, const std::string& key, std::vector<Model>& models);

} // namespace mesh2fab
