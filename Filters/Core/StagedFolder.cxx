#include "StagedFolder.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

#include <csignal>
#include <pthread.h>

namespace mesh2fab
{

namespace fs = std::filesystem;

namespace
{
bool isLink(const fs::path& path)
{
  std::error_code ec;
  return fs::is_symlink(fs::symlink_status(path, ec));
}

bool present(const fs::path& path)
{
  std::error_code ec;
  return fs::exists(fs::symlink_status(path, ec));
}

// Holds back the signals that stop a program (SIGINT, SIGTERM, SIGHUP,
// SIGQUIT) while the package moves into place: one arriving then is
// delivered when the move is done, so a stop never leaves half of one
// package beside half of another.
class SignalsHeld
{
public:
  SignalsHeld()
  {
    sigset_t held;
    sigemptyset(&held);
    for (int signal : { SIGINT, SIGTERM, SIGHUP, SIGQUIT })
    {
      sigaddset(&held, signal);
    }
    this->Held = pthread_sigmask(SIG_BLOCK, &held, &this->Previous) == 0;
  }
  ~SignalsHeld()
  {
    if (this->Held)
    {
      pthread_sigmask(SIG_SETMASK, &this->Previous, nullptr);
    }
  }
  SignalsHeld(const SignalsHeld&) = delete;
  SignalsHeld& operator=(const SignalsHeld&) = delete;

private:
  sigset_t Previous;
  bool Held = false;
};
} // namespace

StagedFolder::~StagedFolder()
{
  if (!this->Staging.empty())
  {
    std::error_code ec;
    fs::remove_all(this->Staging, ec);
  }
}

Status StagedFolder::begin(const std::string& target)
{
  this->Target = target;
  std::error_code ec;
  if (!fs::is_directory(target, ec))
  {
    return Status::error("the output folder '" + target + "' is not a folder");
  }
  // Staging folders of runs that died (killed, out of power) over an hour ago.
  const auto now = fs::file_time_type::clock::now();
  for (fs::directory_iterator it(target, ec), end; !ec && it != end; it.increment(ec))
  {
    const std::string name = it->path().filename().string();
    if (name.rfind(stagingPrefix, 0) == 0 && !isLink(it->path()) &&
      fs::is_directory(it->path(), ec))
    {
      const auto written = fs::last_write_time(it->path(), ec);
      if (!ec && now - written > std::chrono::hours(1))
      {
        std::error_code ignored;
        fs::remove_all(it->path(), ignored);
      }
    }
  }
  std::string pattern = (fs::path(target) / (std::string(stagingPrefix) + "XXXXXX")).string();
  if (!mkdtemp(&pattern[0]))
  {
    return Status::error("cannot write in the output folder '" + target + "'");
  }
  this->Staging = pattern;
  return Status::success();
}

Status StagedFolder::commit()
{
  if (this->Staging.empty() || this->Committed)
  {
    return Status::error("no package is being written");
  }
  const fs::path staging(this->Staging), target(this->Target);
  std::error_code ec;
  // What the package holds, folders first (shallow before deep).
  std::vector<fs::path> folders, files;
  for (fs::recursive_directory_iterator it(staging, ec), end; !ec && it != end; it.increment(ec))
  {
    const fs::path relative = fs::relative(it->path(), staging, ec);
    if (it->is_directory(ec) && !isLink(it->path()))
    {
      folders.push_back(relative);
    }
    else
    {
      files.push_back(relative);
    }
  }
  if (ec)
  {
    return Status::error("cannot list the package in '" + this->Staging + "': " + ec.message());
  }
  std::sort(folders.begin(), folders.end());
  std::sort(files.begin(), files.end());
  // Nothing is moved unless everything can be: no folder of the package may
  // be a link or a file in the target, no file a folder.
  for (const fs::path& folder : folders)
  {
    const fs::path there = target / folder;
    if (isLink(there) || (present(there) && !fs::is_directory(there, ec)))
    {
      return Status::error("'" + there.string() +
        "' is a link or a file where the package has a folder; it is not written through");
    }
  }
  for (const fs::path& file : files)
  {
    const fs::path there = target / file;
    if (!isLink(there) && fs::is_directory(there, ec))
    {
      return Status::error("'" + there.string() + "' is a folder where the package has a file");
    }
  }
  // The new manifest is written before anything moves: a disk that is full
  // fails the run here, with the previous package whole.
  std::set<std::string> written;
  for (const fs::path& file : files)
  {
    written.insert(file.generic_string());
  }
  const fs::path manifest = target / manifestName;
  const fs::path temporary = staging / manifestName; // not one of `files`
  {
    std::ofstream out(temporary, std::ios::trunc);
    for (const std::string& file : written)
    {
      out << file << "\n";
    }
    out.close();
    if (!out)
    {
      return Status::error("cannot write the manifest of '" + this->Target + "'");
    }
  }
  // The previous package's files, read before the new one replaces the manifest.
  std::vector<std::string> previous;
  {
    std::ifstream in(manifest);
    std::string line;
    while (in && std::getline(in, line))
    {
      previous.push_back(line);
    }
  }
  // From here on only renames and removals, with the stopping signals held.
  const SignalsHeld held;
  for (const fs::path& folder : folders)
  {
    fs::create_directory(target / folder, ec);
    if (ec)
    {
      return Status::error("cannot create '" + (target / folder).string() + "': " + ec.message());
    }
  }
  for (const fs::path& file : files)
  {
    // rename() replaces the entry itself: a link of that name is replaced,
    // its target left alone.
    fs::rename(staging / file, target / file, ec);
    if (ec)
    {
      return Status::error("cannot move '" + file.string() + "' into '" + this->Target +
        "': " + ec.message());
    }
  }
  // The previous package's files that this one does not have: they would
  // pass for parts of this model. Only those the manifest lists, never a
  // user's file, and a link is removed as a link.
  for (const std::string& line : previous)
  {
    const fs::path old(line);
    if (line.empty() || written.count(line) || old.is_absolute() ||
      line.find("..") != std::string::npos)
    {
      continue;
    }
    const fs::path there = target / old;
    if (isLink(there) || fs::is_regular_file(there, ec))
    {
      fs::remove(there, ec);
      // Its folder too, where that leaves it empty (a part folder).
      for (fs::path folder = old.parent_path(); !folder.empty(); folder = folder.parent_path())
      {
        if (isLink(target / folder) || !fs::is_empty(target / folder, ec) || ec)
        {
          break;
        }
        fs::remove(target / folder, ec);
      }
    }
  }
  fs::rename(temporary, manifest, ec);
  if (ec)
  {
    return Status::error("cannot write the manifest of '" + this->Target + "': " + ec.message());
  }
  fs::remove_all(staging, ec);
  this->Staging.clear();
  this->Files.assign(written.begin(), written.end());
  this->Committed = true;
  return Status::success();
}

} // namespace mesh2fab
