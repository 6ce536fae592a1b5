#include "BinaryFile.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include <utility>

#ifndef MAP_POPULATE
#define MAP_POPULATE 0 // pages read in as touched
#endif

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

CheckedFile::~CheckedFile()
{
  this->release();
}

void CheckedFile::release()
{
  if (this->mapped_)
  {
    munmap(this->mapped_, this->mappedSize_);
  }
  this->mapped_ = nullptr;
  this->mappedSize_ = 0;
  this->read_.clear();
  this->payload_ = nullptr;
  this->size_ = 0;
}

Status CheckedFile::open(const std::string& fileName, const char (&tag)[8], const char* what)
{
  this->release();
  const int descriptor = ::open(fileName.c_str(), O_RDONLY | O_CLOEXEC);
  if (descriptor < 0)
  {
    return Status::error("cannot open '" + fileName + "'");
  }
  struct stat info;
  if (fstat(descriptor, &info) != 0 || !S_ISREG(info.st_mode) || info.st_size < 0)
  {
    ::close(descriptor);
    return Status::error("cannot read '" + fileName + "'");
  }
  const auto size = static_cast<std::size_t>(info.st_size);
  const char* bytes = nullptr;
  if (size > 0)
  {
    void* map = mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, descriptor, 0);
    if (map != MAP_FAILED)
    {
      this->mapped_ = map;
      this->mappedSize_ = size;
      bytes = static_cast<const char*>(map);
    }
  }
  ::close(descriptor);
  if (!bytes)
  {
    // Not mappable (an empty file, a file system without mappings): read
    // in one read of the file's size (a stream iterator reads a character
    // at a time: a tenth of a second for the default database's models).
    std::ifstream file(fileName, std::ios::binary);
    this->read_.resize(size);
    if (!file || (size > 0 && !file.read(&this->read_[0], static_cast<std::streamsize>(size))))
    {
      this->release();
      return Status::error("cannot read '" + fileName + "'");
    }
    bytes = this->read_.data();
  }
  std::uint64_t stored = 0;
  if (size < sizeof tag + sizeof stored || std::memcmp(bytes, tag, sizeof tag) != 0)
  {
    this->release();
    return Status::error("'" + fileName + "' is not " + what + " of this version");
  }
  const std::size_t payloadSize = size - sizeof tag - sizeof stored;
  std::memcpy(&stored, bytes + sizeof tag + payloadSize, sizeof stored);
  Hasher h;
  h.bytes(bytes + sizeof tag, payloadSize);
  if (h.value != stored)
  {
    this->release();
    return Status::error("'" + fileName + "' fails its checksum (damaged or changed)");
  }
  this->payload_ = bytes + sizeof tag;
  this->size_ = payloadSize;
  return Status::success();
}

} // namespace mesh2fab
