#include "BinaryFile.h"

#include <cerrno>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>
#include <utility>

namespace mesh2fab
{

Status writeCheckedFile(const std::string& fileName, const char (&tag)[8], const std::string& payload)
{
  Hasher h;
  h.bytes(payload.data(), payload.size());
  std::string temporary = fileName + ".XXXXXX";
  const int descriptor = mkstemp(&temporary[0]);
  if (descriptor < 0)
  {
    return Status::error("cannot write '" + fileName + "': " + std::strerror(errno));
  }
  close(descriptor);
  {
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    file.write(tag, sizeof tag);
    file.write(payload.data(), static_cast<std::streamsize>(payload.size()));
    file.write(reinterpret_cast<const char*>(&h.value), sizeof h.value);
    file.flush();
    if (!file)
    {
      file.close();
      std::remove(temporary.c_str());
      return Status::error("cannot write '" + temporary + "'");
    }
  }
  chmod(temporary.c_str(), 0644);
  if (std::rename(temporary.c_str(), fileName.c_str()) != 0)
  {
    std::remove(temporary.c_str());
    return Status::error("cannot move the cache file to '" + fileName + "'");
  }
  return Status::success();
}

bool makeDirectories(const std::string& path)
{
  std::string partial;
  std::stringstream parts(path);
  std::string piece;
  if (!path.empty() && path[0] == '/')
  {
    partial = "/";
  }
  while (std::getline(parts, piece, '/'))
  {
    if (piece.empty())
    {
      continue;
    }
    partial += piece + "/";
    struct stat info;
    if (stat(partial.c_str(), &info) != 0 && mkdir(partial.c_str(), 0755) != 0)
    {
      return false;
    }
  }
  return true;
}

Status readCheckedFile(const std::string& fileName,
  const char (&tag)[8],
  const char* what,
  std::string& payload)
{
  payload.clear();
  std::string bytes;
  {
    std::ifstream file(fileName, std::ios::binary);
    if (!file)
    {
      return Status::error("cannot open '" + fileName + "'");
    }
    // In one read of the file's size (a stream iterator reads a character
    // at a time: a tenth of a second for the default database's models).
    file.seekg(0, std::ios::end);
    const std::streamoff size = file.tellg();
    file.seekg(0, std::ios::beg);
    if (size < 0 || !file)
    {
      return Status::error("cannot read '" + fileName + "'");
    }
    bytes.resize(static_cast<std::size_t>(size));
    if (size > 0 && !file.read(&bytes[0], size))
    {
      return Status::error("cannot read '" + fileName + "'");
    }
  }
  std::uint64_t stored = 0;
  if (bytes.size() < sizeof tag + sizeof stored || std::memcmp(bytes.data(), tag, sizeof tag) != 0)
  {
    return Status::error("'" + fileName + "' is not " + what + " of this version");
  }
  const std::size_t payloadSize = bytes.size() - sizeof tag - sizeof stored;
  std::memcpy(&stored, bytes.data() + sizeof tag + payloadSize, sizeof stored);
  Hasher h;
  h.bytes(bytes.data() + sizeof tag, payloadSize);
  if (h.value != stored)
  {
    return Status::error("'" + fileName + "' fails its checksum (damaged or changed)");
  }
  bytes.resize(sizeof tag + payloadSize);
  bytes.erase(0, sizeof tag);
  payload = std::move(bytes);
  return Status::success();
}

} // namespace mesh2fab
