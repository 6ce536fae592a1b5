// A package of files written as a whole into a folder: the files are written
// into a staging folder inside the target, then moved into place together. A
// run that fails or is interrupted leaves the target's previous package as it
// was; a new package replaces the files the previous one wrote (listed in the
// target's manifest, .mesh2fab-manifest) and no other file of the folder.
#pragma once

#include "Status.h"

#include <string>
#include <vector>

namespace mesh2fab
{

class StagedFolder
{
public:
  static constexpr const char* manifestName = ".mesh2fab-manifest";
  static constexpr const char* stagingPrefix = ".mesh2fab-staging-";

  StagedFolder() = default;
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;
  // Removes the staging folder unless the package was committed.
  ~StagedFolder();

  // Makes the staging folder inside `target` (an existing folder); fails when
  // the folder cannot be written. Staging folders of runs that died over an
  // hour ago are removed.
  Status begin(const std::string& target);

  // Where the package is written until commit().
  const std::string& path() const { return this->Staging; }

  // Moves every file of the staging folder into the target, replacing
  // entries of the same name (a link is replaced, never written through),
  // removes the files of the previous manifest that the new package lacks,
  // and writes the new manifest. Fails, before anything is moved, when a
  // folder of the package is a link or a file in the target.
  Status commit();

  // The files of the committed package, relative to the target, sorted.
  const std::vector<std::string>& files() const { return this->Files; }

private:
  std::string Target;
  std::string Staging;
  std::vector<std::string> Files;
  bool Committed = false;
};

} // namespace mesh2fab
