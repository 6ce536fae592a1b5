#include "ModelFile.h"

#include "BinaryFile.h"

#include <cmath>
#include <sstream>

namespace mesh2fab
{

namespace
{
constexpr char tag[8] = { 'M', '2', 'F', 'M', 'O', 'D', '0', '1' };

// One routine per type serves both ways: `Stream` is a BinaryWriter or a
// BinaryReader.
template <class Stream, class Box>
void box(Stream& s, Box& b)
{
  s.pod(b.center);
  s.pod(b.axes);
  s.pod(b.extent);
}

template <class Stream, class C>
void contact(Stream& s, C& c)
{
  s.pod(c.parts);
  s.pod(c.point);
  s.pod(c.distance);
  s.pod(c.angle);
  s.text(c.jointType);
  s.pod(c.tenonPart);
  s.pod(c.mortisePart);
  s.pod(c.jointConfidence);
  s.pod(c.jointAmbiguous);
  s.pod(c.angleBefore);
  s.pod(c.feasibility);
  s.pod(c.isNew);
}

template <class Stream, class P>
void part(Stream& s, P& p)
{
  s.text(p.name);
  s.matrix(p.vertices);
  s.matrix(p.faces);
  s.pod(p.material);
  s.pod(p.materialConfidence);
  box(s, p.box);
  s.pod(p.area);
  s.pod(p.areaRatio);
  s.pod(p.thickness);
  s.pod(p.shapeClass);
  s.pod(p.sourceModel);
  s.pod(p.sourcePart);
}

// A count written before a list; reading refuses an implausible one.
template <class Stream>
bool count(Stream& s, std::uint64_t& n, std::uint64_t largest)
{
  s.pod(n);
  return n <= largest;
}

template <class Stream, class M>
bool model(Stream& s, M& m)
{
  std::uint64_t n = m.parts.size();
  if (!count(s, n, 1u << 24))
  {
    return false;
  }
  m.parts.resize(static_cast<std::size_t>(n));
  for (auto& p : m.parts)
  {
    part(s, p);
  }
  for (auto* list : { &m.contacts, &m.brokenContacts })
  {
    n = list->size();
    if (!count(s, n, 1u << 26))
    {
      return false;
    }
    list->resize(static_cast<std::size_t>(n));
    for (auto& c : *list)
    {
      contact(s, c);
    }
  }
  n = m.repetitions.size();
  if (!count(s, n, 1u << 26))
  {
    return false;
  }
  m.repetitions.resize(static_cast<std::size_t>(n));
  for (auto& r : m.repetitions)
  {
    s.pod(r);
  }
  s.pod(m.scale);
  s.text(m.category);
  s.pod(m.analysed);
  s.pod(m.jointsInferred);
  s.pod(m.anglesOptimized);
  s.pod(m.up);
  return true;
}

// Every index in range and every figure finite where it must be.
bool plausible(const Model& m)
{
  const int n = m.numberOfParts();
  for (const Part& p : m.parts)
  {
    if (!p.vertices.allFinite() || (p.faces.size() > 0 &&
      (p.faces.minCoeff() < 0 || p.faces.maxCoeff() >= p.vertices.rows())))
    {
      return false;
    }
  }
  for (const auto* list : { &m.contacts, &m.brokenContacts })
  {
    for (const Contact& c : *list)
    {
      if (c.parts[0] < 0 || c.parts[0] >= n || c.parts[1] < 0 || c.parts[1] >= n)
      {
        return false;
      }
    }
  }
  for (const auto& r : m.repetitions)
  {
    if (r[0] < 0 || r[0] >= n || r[1] < 0 || r[1] >= n)
    {
      return false;
    }
  }
  return std::isfinite(m.scale);
}
} // namespace

Status saveModels(const std::vector<Model>& models, const std::string& key, const std::string& fileName)
{
  std::ostringstream out(std::ios::binary);
  BinaryWriter w{ out };
  w.text(key);
  w.pod(static_cast<std::uint64_t>(models.size()));
  for (const Model& m : models)
  {
    // model() serves both ways; writing, its resizes keep every size.
    model(w, const_cast<Model&>(m));
  }
  return writeCheckedFile(fileName, tag, out.str());
}

Status loadModels(const std::string& fileName, const std::string& key, std::vector<Model>& models)
{
  models.clear();
  CheckedFile file;
  const Status read = file.open(fileName, tag, "a file of database models");
  if (!read)
  {
    return read;
  }
  BinaryReader r{ file.payload(), file.size() };
  std::string stored;
  r.text(stored);
  if (r.ok && stored != key)
  {
    return Status::error("'" + fileName + "' holds the models of another database");
  }
  std::uint64_t n = 0;
  r.pod(n);
  if (!r.ok || n > (1u << 24))
  {
    return Status::error("'" + fileName + "' is truncated or damaged");
  }
  models.resize(static_cast<std::size_t>(n));
  for (Model& m : models)
  {
    if (!model(r, m) || !r.ok || !plausible(m))
    {
      models.clear();
      return Status::error("'" + fileName + "' is truncated or damaged");
    }
  }
  if (r.at != r.size)
  {
    models.clear();
    return Status::error("'" + fileName + "' is truncated or damaged");
  }
  return Status::success();
}

} // namespace mesh2fab
