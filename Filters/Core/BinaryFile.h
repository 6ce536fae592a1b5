// The binary files of the disk cache (trained databases, database models):
// an 8-byte tag naming the kind and its version, a payload, and the payload's
// FNV-1a checksum. Written to a temporary of the writer's own and moved into
// place in one step, so processes that write the same file at once never
// share one, and a reader sees a whole file or none.
#pragma once

#include "Status.h"

#include <Eigen/Core>

#include <cstdint>
#include <cstring>
#include <ostream>
#include <string>

namespace mesh2fab
{

// FNV-1a over 8-byte words (then the bytes left over): a checksum and a
// key, not a cryptographic hash, at several bytes per cycle.
struct Hasher
{
  std::uint64_t value = 1469598103934665603ull;
  void bytes(const void* data, std::size_t size)
  {
    const auto* p = static_cast<const unsigned char*>(data);
    std::size_t i = 0;
    for (; i + 8 <= size; i += 8)
    {
      std::uint64_t word;
      std::memcpy(&word, p + i, 8);
      value = (value ^ word) * 1099511628211ull;
    }
    for (; i < size; ++i)
    {
      value = (value ^ p[i]) * 1099511628211ull;
    }
  }
  template <class T>
  void pod(const T& v)
  {
    bytes(&v, sizeof v);
  }
  void text(const std::string& s)
  {
    pod(s.size());
    bytes(s.data(), s.size());
  }
};

struct BinaryWriter
{
  std::ostream& out;
  template <class T>
  void pod(const T& v)
  {
    out.write(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void raw(const void* data, std::size_t size)
  {
    out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  void text(const std::string& s)
  {
    pod(static_cast<std::uint64_t>(s.size()));
    raw(s.data(), s.size());
  }
  // Any Eigen matrix of plain scalars, column-major with its shape.
  template <class Matrix>
  void matrix(const Matrix& m)
  {
    pod(static_cast<std::int64_t>(m.rows()));
    pod(static_cast<std::int64_t>(m.cols()));
    raw(m.data(), sizeof(typename Matrix::Scalar) * static_cast<std::size_t>(m.size()));
  }
};

// Reads from memory; `ok` turns false at the first read past the end or of
// an implausible size, and stays false.
struct BinaryReader
{
  const char* data = nullptr;
  std::size_t size = 0;
  std::size_t at = 0;
  bool ok = true;

  bool raw(void* into, std::size_t n)
  {
    ok = ok && n <= size - at;
    if (ok)
    {
      std::memcpy(into, data + at, n);
      at += n;
    }
    return ok;
  }
  template <class T>
  void pod(T& v)
  {
    raw(&v, sizeof v);
  }
  void text(std::string& s)
  {
    std::uint64_t n = 0;
    pod(n);
    if (!ok || n > (1u << 20) || n > size - at)
    {
      ok = false;
      return;
    }
    s.assign(data + at, static_cast<std::size_t>(n));
    at += static_cast<std::size_t>(n);
  }
  // A matrix written by BinaryWriter::matrix; a fixed dimension of the
  // matrix type must match the file's.
  template <class Matrix>
  void matrix(Matrix& m, std::int64_t largest = (1 << 26))
  {
    std::int64_t rows = 0, cols = 0;
    pod(rows);
    pod(cols);
    if (!ok || rows < 0 || cols < 0 || rows * cols > largest ||
      (Matrix::RowsAtCompileTime != Eigen::Dynamic && rows != Matrix::RowsAtCompileTime) ||
      (Matrix::ColsAtCompileTime != Eigen::Dynamic && cols != Matrix::ColsAtCompileTime))
    {
      ok = false;
      return;
    }
    m.resize(rows, cols);
    raw(m.data(), sizeof(typename Matrix::Scalar) * static_cast<std::size_t>(m.size()));
  }
};

// Writes tag, payload and checksum to `fileName` through a temporary of its
// own (mode 0644).
Status writeCheckedFile(const std::string& fileName, const char (&tag)[8], const std::string& payload);

// A file written by writeCheckedFile, mapped into memory read-only with its
// pages read in at once (read into memory where it cannot be mapped), its tag
// and checksum verified: payload() views it without them, for as long as the
// object lives. Mapping spares the copy into a buffer of the file's size,
// whose fresh pages cost more to fault in than the reading (8.7 MB of
// database models: 0.05 s read, a few milliseconds mapped). Writers replace
// a cache file by renaming a new one over it (writeCheckedFile), never in
// place, so a mapping keeps the file it opened.
class CheckedFile
{
public:
  CheckedFile() = default;
  ~CheckedFile();
  CheckedFile(const CheckedFile&) = delete;
  CheckedFile& operator=(const CheckedFile&) = delete;

  // `what` names the kind in the messages ("a trained database").
  Status open(const std::string& fileName, const char (&tag)[8], const char* what);
  const char* payload() const { return this->payload_; }
  std::size_t size() const { return this->size_; }

private:
  void release();

  void* mapped_ = nullptr;
  std::size_t mappedSize_ = 0;
  std::string read_; // the file's bytes where it is not mapped
  const char* payload_ = nullptr;
  std::size_t size_ = 0;
};

// mkdir -p; false when the folder cannot be made.
bool makeDirectories(const std::string& path);

} // namespace mesh2fab
