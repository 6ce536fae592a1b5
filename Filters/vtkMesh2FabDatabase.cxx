#include "vtkMesh2FabDatabase.h"

#include "vtkMesh2FabModel.h"
#include "vtkMesh2FabPartReader.h"

#include "BinaryFile.h"
#include "Furniture.h"
#include "ModelFile.h"
#include "PartAnalysis.h"
#include "TagFile.h"
#include "Training.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataObjectTree.h"
#include "vtkDataObjectTreeIterator.h"
#include "vtkExecutive.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPolyData.h"
#include "vtkXMLPartitionedDataSetCollectionReader.h"
#include "vtkXMLPartitionedDataSetCollectionWriter.h"

#include <vtksys/SystemTools.hxx>

#include <dlfcn.h>
#include <filesystem>
#include <stdlib.h>
#include <sys/stat.h>
#include <utime.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>
#include <random>
#include <sstream>

namespace mesh2fab
{

namespace
{
// The largest index (.vtpc) file read: VTK allocates up to its entries' indices.
constexpr long long largestDatabaseIndex = 64ll << 20;

// Collects the messages a VTK object reports.
class Messages : public vtkCommand
{
public:
  static Messages* New() { return new Messages; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    const std::string text = data ? static_cast<const char*>(data) : "";
    const auto cut = text.find("): ");
    this->Text +=
      (this->Text.empty() ? "" : "; ") + (cut == std::string::npos ? text : text.substr(cut + 3));
    while (!this->Text.empty() && (this->Text.back() == '\n' || this->Text.back() == ' '))
    {
      this->Text.pop_back();
    }
  }
  std::string Text;
};

std::string libraryFolder()
{
  Dl_info info;
  if (dladdr(reinterpret_cast<void*>(&DefaultDatabasePath), &info) && info.dli_fname)
  {
    return vtksys::SystemTools::GetFilenamePath(
      vtksys::SystemTools::CollapseFullPath(info.dli_fname));
  }
  return std::string();
}
} // namespace

std::string DefaultDatabasePath()
{
  if (const char* env = std::getenv("MESH2FAB_DATABASE"))
  {
    if (*env)
    {
      return env;
    }
  }
  const std::string lib = libraryFolder();
  if (!lib.empty())
  {
    for (const char* relative :
      { "/../share/mesh2fab/database.vtpc", "/../../share/mesh2fab/database.vtpc" })
    {
      const std::string candidate = vtksys::SystemTools::CollapseFullPath(lib + relative);
      if (vtksys::SystemTools::FileExists(candidate, true))
      {
        return candidate;
      }
    }
  }
#ifdef MESH2FAB_BUILD_DATABASE
  if (vtksys::SystemTools::FileExists(MESH2FAB_BUILD_DATABASE, true))
  {
    return MESH2FAB_BUILD_DATABASE;
  }
#endif
  return std::string();
}

bool ReadDatabaseFile(const std::string& fileName,
  vtkSmartPointer<vtkPartitionedDataSetCollection>& database,
  std::string& error)
{
  if (fileName.empty())
  {
    error = "no database file was given and no default database was found "
            "(set MESH2FAB_DATABASE, or build the project to generate it)";
    return false;
  }
  if (!vtksys::SystemTools::FileExists(fileName, true))
  {
    error = "the database '" + fileName + "' does not exist";
    return false;
  }
  // Check the index file before VTK parses it, so that a damaged database gets
  // one clear message: a regular file of bounded size (not a device such as
  // /dev/zero), a complete XML file of the right type whose pieces exist, and
  // whose indices count its own entries (VTK allocates up to the largest).
  {
    struct stat info;
    if (stat(fileName.c_str(), &info) != 0 || !S_ISREG(info.st_mode))
    {
      error = "the database '" + fileName + "' is not a regular file";
      return false;
    }
    if (static_cast<long long>(info.st_size) > largestDatabaseIndex)
    {
      error = "the database '" + fileName + "' is " + std::to_string(info.st_size) +
        " bytes, more than an index file can be (" + std::to_string(largestDatabaseIndex) + ")";
      return false;
    }
    std::ifstream in(fileName);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (text.find("<VTKFile") == std::string::npos ||
      text.find("type=\"vtkPartitionedDataSetCollection\"") == std::string::npos)
    {
      error = "'" + fileName + "' is not a database (.vtpc) file";
      return false;
    }
    if (text.find("</VTKFile>") == std::string::npos)
    {
      error = "the database '" + fileName + "' is truncated";
      return false;
    }
    std::size_t entries = 0;
    for (std::size_t at = text.find("index=\""); at != std::string::npos;
         at = text.find("index=\"", at + 1))
    {
      ++entries;
    }
    for (std::size_t at = text.find("index=\""); at != std::string::npos;
         at = text.find("index=\"", at + 1))
    {
      const std::size_t begin = at + 7;
      const std::size_t end = text.find('"', begin);
      const std::string value = text.substr(begin, end == std::string::npos ? 0 : end - begin);
      char* stop = nullptr;
      const long long index = std::strtoll(value.c_str(), &stop, 10);
      if (value.empty() || *stop != '\0' || index < 0 ||
        static_cast<unsigned long long>(index) >= entries)
      {
        error = "the database '" + fileName + "' is damaged: index \"" + value.substr(0, 40) +
          "\" where it has " + std::to_string(entries) + " entries";
        return false;
      }
    }
    // The folder of a bare file name is the working folder.
    std::string folder = vtksys::SystemTools::GetFilenamePath(fileName);
    if (folder.empty())
    {
      folder = ".";
    }
    for (std::size_t at = text.find("file=\""); at != std::string::npos;
         at = text.find("file=\"", at + 1))
    {
      const std::size_t begin = at + 6;
      const std::size_t end = text.find('"', begin);
      const std::string piece = text.substr(begin, end - begin);
      const std::string path =
        vtksys::SystemTools::FileIsFullPath(piece) ? piece : folder + "/" + piece;
      if (!vtksys::SystemTools::FileExists(path, true))
      {
        error = "the database '" + fileName + "' lacks its piece '" + piece + "'";
        return false;
      }
    }
  }
  vtkNew<vtkXMLPartitionedDataSetCollectionReader> reader;
  vtkNew<Messages> messages;
  reader->AddObserver(vtkCommand::ErrorEvent, messages);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, messages);
  reader->SetFileName(fileName.c_str());
  reader->Update();
  auto* output = vtkPartitionedDataSetCollection::SafeDownCast(reader->GetOutputDataObject(0));
  if (!messages->Text.empty() || !output || output->GetNumberOfPartitionedDataSets() == 0)
  {
    error = "the database '" + fileName + "' cannot be read" +
      (messages->Text.empty() ? std::string(": it holds no model") : ": " + messages->Text);
    return false;
  }
  database = vtkSmartPointer<vtkPartitionedDataSetCollection>::New();
  database->ShallowCopy(output);
  return true;
}

bool WriteDatabaseFile(vtkPartitionedDataSetCollection* database,
  const std::string& fileName,
  std::string& error,
  bool overwrite)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path file = fs::absolute(fileName, ec);
  const fs::path folder = file.parent_path();
  const std::string stem = file.stem().string();
  const fs::path pieces = folder / stem; // where VTK's writer puts the pieces
  auto present = [&](const fs::path& p) { return fs::exists(fs::symlink_status(p, ec)); };
  if (!overwrite && (present(file) || present(pieces)))
  {
    error = "'" + (present(file) ? file : pieces).string() +
      "' exists; pass --overwrite to replace the database";
    return false;
  }
  // The pieces folder is replaced as a whole: only when it holds nothing but
  // pieces of a database of this name.
  if (present(pieces))
  {
    if (fs::is_symlink(fs::symlink_status(pieces, ec)) || !fs::is_directory(pieces, ec))
    {
      error = "'" + pieces.string() + "' is a link or a file, not the database's own folder";
      return false;
    }
    for (fs::directory_iterator it(pieces, ec), end; !ec && it != end; it.increment(ec))
    {
      const std::string name = it->path().filename().string();
      if (name.rfind(stem + "_", 0) != 0 || it->path().extension() != ".vtp" ||
        !it->is_regular_file(ec))
      {
        error = "'" + pieces.string() + "' holds '" + name +
          "', which is not a piece of the database: it is not replaced";
        return false;
      }
    }
  }
  fs::create_directories(folder, ec);
  std::string pattern = (folder / ".mesh2fab-staging-XXXXXX").string();
  if (!mkdtemp(&pattern[0]))
  {
    error = "cannot write in '" + folder.string() + "'";
    return false;
  }
  const fs::path staging(pattern);
  struct Cleanup
  {
    fs::path path;
    ~Cleanup()
    {
      std::error_code ignored;
      fs::remove_all(path, ignored);
    }
  } cleanup{ staging };

  vtkNew<vtkXMLPartitionedDataSetCollectionWriter> writer;
  vtkNew<Messages> messages;
  writer->AddObserver(vtkCommand::ErrorEvent, messages);
  writer->SetInputData(database);
  writer->SetFileName((staging / file.filename()).string().c_str());
  if (writer->Write() != 1 || !messages->Text.empty())
  {
    error = "cannot write the database '" + fileName + "'" +
      (messages->Text.empty() ? std::string() : ": " + messages->Text);
    return false;
  }
  // Into place: the old pieces aside, the new pieces and the index moved in
  // (each a rename within one folder), the old pieces removed with the rest.
  if (present(pieces))
  {
    fs::rename(pieces, staging / ".previous-pieces", ec);
    if (ec)
    {
      error = "cannot replace '" + pieces.string() + "': " + ec.message();
      return false;
    }
  }
  if (present(staging / stem))
  {
    fs::rename(staging / stem, pieces, ec);
  }
  if (!ec)
  {
    fs::rename(staging / file.filename(), file, ec);
  }
  if (ec)
  {
    error = "cannot move the database into '" + file.string() + "': " + ec.message();
    return false;
  }
  return true;
}

bool ModelsFromDatabase(vtkDataObject* database,
  std::vector<Model>& models,
  std::string& error,
  Warnings& warnings)
{
  models.clear();
  std::vector<vtkPolyData*> leaves;
  if (auto* poly = vtkPolyData::SafeDownCast(database))
  {
    leaves.push_back(poly);
  }
  else if (auto* tree = vtkDataObjectTree::SafeDownCast(database))
  {
    vtkSmartPointer<vtkDataObjectTreeIterator> it;
    it.TakeReference(tree->NewTreeIterator());
    it->VisitOnlyLeavesOn();
    it->SkipEmptyNodesOn();
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      if (auto* leaf = vtkPolyData::SafeDownCast(it->GetCurrentDataObject()))
      {
        leaves.push_back(leaf);
      }
    }
  }
  else
  {
    error = "a database must be a collection of Mesh2Fab models (vtkPolyData)";
    return false;
  }
  if (leaves.empty())
  {
    error = "the database holds no model";
    return false;
  }
  for (std::size_t i = 0; i < leaves.size(); ++i)
  {
    PolyDataModel read;
    std::string problem;
    if (!ReadModel(leaves[i], read, problem))
    {
      error = "database model " + std::to_string(i) + ": " + problem;
      return false;
    }
    if (!read.model.analysed)
    {
      Warnings ignored;
      const Status status = analyzeModel(read.model, PartAnalysisOptions(), ignored);
      if (!status)
      {
        error = "database model " + std::to_string(i) + ": " + status.message();
        return false;
      }
      warnings.push_back("database model " + std::to_string(i) + " was not analysed: analysed now");
    }
    models.push_back(std::move(read.model));
  }
  return true;
}

vtkSmartPointer<vtkPartitionedDataSetCollection> DatabaseFromModels(
  const std::vector<Model>& models,
  const std::vector<std::string>& names)
{
  auto database = vtkSmartPointer<vtkPartitionedDataSetCollection>::New();
  database->SetNumberOfPartitionedDataSets(static_cast<unsigned int>(models.size()));
  for (std::size_t m = 0; m < models.size(); ++m)
  {
    vtkNew<vtkPartitionedDataSet> partitioned;
    partitioned->SetPartition(0, ToPolyData(models[m]));
    database->SetPartitionedDataSet(static_cast<unsigned int>(m), partitioned);
    if (m < names.size())
    {
      database->GetMetaData(static_cast<unsigned int>(m))
        ->Set(vtkCompositeDataSet::NAME(), names[m].c_str());
    }
  }
  return database;
}

namespace
{
std::mutex modelsMutex;
std::map<std::string, std::shared_ptr<const std::vector<Model>>>& modelsByIdentity()
{
  static std::map<std::string, std::shared_ptr<const std::vector<Model>>> cache;
  return cache;
}

// What a database file's converted models are cached under: its path, the
// size and modification time (to the nanosecond) of the index and of every
// piece it names, and the version of the conversion. Empty where the index
// cannot be read (the file is then read as it is, and its errors reported).
std::string databaseFileKey(const std::string& path)
{
  const std::string full = vtksys::SystemTools::CollapseFullPath(path);
  struct stat index;
  if (stat(full.c_str(), &index) != 0 || !S_ISREG(index.st_mode) || index.st_size > largestDatabaseIndex)
  {
    return std::string(); // not an index file: ReadDatabaseFile says why
  }
  std::ifstream in(full);
  if (!in)
  {
    return std::string();
  }
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ostringstream key;
  key << "models 1|" << full;
  auto stamp = [&key](const std::string& file) {
    struct stat info;
    if (stat(file.c_str(), &info) != 0)
    {
      return false;
    }
    key << "|" << info.st_size << ":" << info.st_mtim.tv_sec << "." << info.st_mtim.tv_nsec;
    return true;
  };
  if (!stamp(full))
  {
    return std::string();
  }
  const std::string folder = vtksys::SystemTools::GetFilenamePath(full);
  for (std::size_t at = text.find("file=\""); at != std::string::npos; at = text.find("file=\"", at + 1))
  {
    const std::size_t begin = at + 6;
    const std::size_t end = text.find('"', begin);
    if (end == std::string::npos)
    {
      return std::string();
    }
    const std::string piece = text.substr(begin, end - begin);
    if (!stamp(vtksys::SystemTools::FileIsFullPath(piece) ? piece : folder + "/" + piece))
    {
      return std::string();
    }
  }
  return key.str();
}

// The models of a database file: from the binary cache in `cacheDirectory`
// where it holds them for this very file, else read and converted, and
// cached for the next process.
bool ModelsOfDatabaseFile(const std::string& path,
  const std::string& cacheDirectory,
  std::vector<Model>& models,
  std::string& error,
  Warnings& warnings)
{
  const std::string key = cacheDirectory.empty() ? std::string() : databaseFileKey(path);
  std::string cached;
  if (!key.empty())
  {
    Hasher h;
    h.text(key);
    std::ostringstream name;
    name << cacheDirectory << "/models-" << std::hex << h.value << ".bin";
    cached = name.str();
    struct stat info;
    if (stat(cached.c_str(), &info) == 0)
    {
      const Status status = loadModels(cached, key, models);
      if (status)
      {
        utime(cached.c_str(), nullptr); // pruning keeps the most recently used
        return true;
      }
      warnings.push_back("database cache refused: " + status.message() + "; read again and rewritten");
    }
  }
  vtkSmartPointer<vtkPartitionedDataSetCollection> file;
  if (!ReadDatabaseFile(path, file, error) || !ModelsFromDatabase(file, models, error, warnings))
  {
    return false;
  }
  if (!cached.empty())
  {
    if (!makeDirectories(cacheDirectory) || !saveModels(models, key, cached).ok())
    {
      warnings.push_back("cannot write the database cache in '" + cacheDirectory +
        "': the database will be read again in the next session");
    }
    else
    {
      pruneTrainingCache(cacheDirectory, maximumCacheFiles);
    }
  }
  return true;
}

std::string trim(const std::string& s)
{
  const auto begin = s.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos)
  {
    return std::string();
  }
  return s.substr(begin, s.find_last_not_of(" \t\r\n") - begin + 1);
}
} // namespace

bool DatabaseFor(vtkDataObject* connected,
  const std::string& cacheDirectory,
  const DatabaseSubset& subset,
  DatabaseHandle& handle,
  std::string& error,
  Warnings& warnings)
{
  std::string identity;
  std::string path;
  if (connected)
  {
    std::ostringstream id;
    id << "object:" << static_cast<const void*>(connected) << ":" << connected->GetMTime();
    identity = id.str();
  }
  else
  {
    path = DefaultDatabasePath();
    if (path.empty())
    {
      error = "no database is connected and no default database was found "
              "(set MESH2FAB_DATABASE, or build the project to generate it)";
      return false;
    }
    std::ostringstream id;
    id << "file:" << path << ":" << vtksys::SystemTools::FileLength(path) << ":"
       << vtksys::SystemTools::ModifiedTime(path);
    identity = id.str();
  }
  std::shared_ptr<const std::vector<Model>> all;
  {
    std::lock_guard<std::mutex> lock(modelsMutex);
    const auto it = modelsByIdentity().find(identity);
    if (it != modelsByIdentity().end())
    {
      all = it->second;
    }
  }
  if (!all)
  {
    auto models = std::make_shared<std::vector<Model>>();
    if (connected ? !ModelsFromDatabase(connected, *models, error, warnings)
                  : !ModelsOfDatabaseFile(path,
                      cacheDirectory.empty() ? defaultCacheDirectory() : cacheDirectory,
                      *models,
                      error,
                      warnings))
    {
      return false;
    }
    all = models;
    std::lock_guard<std::mutex> lock(modelsMutex);
    modelsByIdentity()[identity] = all;
  }
  // The subset: by category, then a random choice of models.
  std::shared_ptr<const std::vector<Model>> chosen = all;
  if (!trim(subset.categories).empty() || subset.models > 0)
  {
    std::vector<std::string> wanted;
    std::stringstream list(subset.categories);
    std::string item;
    while (std::getline(list, item, ','))
    {
      if (!trim(item).empty())
      {
        wanted.push_back(trim(item));
      }
    }
    std::vector<const Model*> pool;
    for (const auto& model : *all)
    {
      if (wanted.empty() || std::find(wanted.begin(), wanted.end(), model.category) != wanted.end())
      {
        pool.push_back(&model);
      }
    }
    if (pool.empty())
    {
      error = "the database has no model of the categories '" + subset.categories + "'";
      return false;
    }
    if (subset.models > 0 && static_cast<std::size_t>(subset.models) < pool.size())
    {
      std::mt19937 random(static_cast<unsigned>(subset.seed));
      std::shuffle(pool.begin(), pool.end(), random);
      pool.resize(static_cast<std::size_t>(subset.models));
    }
    auto models = std::make_shared<std::vector<Model>>();
    for (const Model* m : pool)
    {
      models->push_back(*m);
    }
    chosen = models;
  }
  bool trainedNow = false;
  std::shared_ptr<const TrainedDatabase> trained;
  const Status status = cachedTraining(*chosen,
    TrainingOptions(),
    cacheDirectory.empty() ? defaultCacheDirectory() : cacheDirectory,
    trained,
    trainedNow,
    warnings);
  if (!status)
  {
    error = "the database cannot be trained: " + status.message();
    return false;
  }
  handle.models = chosen;
  handle.trained = trained;
  return true;
}

bool ParsePartMaterials(const std::string& text,
  const Model& model,
  std::vector<Material>& materials,
  std::string& error)
{
  materials.assign(model.parts.size(), Material::Unknown);
  std::stringstream entries(text);
  std::string entry;
  while (std::getline(entries, entry, ','))
  {
    entry = trim(entry);
    if (entry.empty())
    {
      continue;
    }
    const auto equal = entry.find('=');
    if (equal == std::string::npos)
    {
      error = "'" + entry + "' is not part=material";
      return false;
    }
    const std::string name = trim(entry.substr(0, equal));
    const std::string value = trim(entry.substr(equal + 1));
    Material material;
    if (!parseMaterial(value, material) || material == Material::Unknown)
    {
      error = "'" + value + "' is not a material: use wood or metal";
      return false;
    }
    int index = -1;
    for (std::size_t p = 0; p < model.parts.size(); ++p)
    {
      if (model.parts[p].name == name)
      {
        index = static_cast<int>(p);
        break;
      }
    }
    if (index < 0 && !name.empty() && name.find_first_not_of("0123456789") == std::string::npos)
    {
      const long id = std::strtol(name.c_str(), nullptr, 10);
      index = (id >= 0 && id < static_cast<long>(model.parts.size())) ? static_cast<int>(id) : -1;
    }
    if (index < 0)
    {
      error = "there is no part named or numbered '" + name + "'";
      return false;
    }
    materials[static_cast<std::size_t>(index)] = material;
  }
  return true;
}

bool GenerateDefaultModels(std::uint64_t seed,
  int scale,
  std::vector<Model>& models,
  std::vector<std::string>& names,
  std::string& error,
  const ProgressCallback& progress)
{
  const auto recipe = defaultDatabaseRecipe(seed, scale);
  for (std::size_t i = 0; i < recipe.size(); ++i)
  {
    FurnitureOptions furniture;
    furniture.category = recipe[i].category;
    furniture.style = recipe[i].style;
    furniture.seed = recipe[i].seed;
    Model model;
    Status status = generateFurniture(furniture, model);
    Warnings warnings;
    if (status)
    {
      status = analyzeModel(model, PartAnalysisOptions(), warnings);
    }
    if (!status)
    {
      error = "generating model " + std::to_string(i) + ": " + status.message();
      return false;
    }
    names.push_back(std::string(categoryName(recipe[i].category)) + "_" +
      styleName(recipe[i].style) + "_" + std::to_string(recipe[i].seed));
    models.push_back(std::move(model));
    if (progress && !progress(static_cast<double>(i + 1) / static_cast<double>(recipe.size())))
    {
      error = "stopped";
      return false;
    }
  }
  return true;
}

bool ReadTaggedModels(const std::vector<std::string>& folders,
  const std::string& tagsRoot,
  std::vector<Model>& models,
  std::vector<std::string>& names,
  std::string& error,
  const ProgressCallback& progress)
{
  // (folder, tag file, name) of every model.
  std::vector<std::array<std::string, 3>> tagged;
  for (const auto& folder : folders)
  {
    if (tagsRoot.empty())
    {
      tagged.push_back({ folder, folder + "/" + tagFileName,
        vtksys::SystemTools::GetFilenameName(vtksys::SystemTools::CollapseFullPath(folder)) });
      continue;
    }
    std::vector<std::filesystem::path> files;
    std::error_code failed;
    for (auto entry = std::filesystem::recursive_directory_iterator(tagsRoot, failed);
         !failed && entry != std::filesystem::recursive_directory_iterator();
         entry.increment(failed))
    {
      if (entry->is_regular_file() && entry->path().filename() == tagFileName)
      {
        files.push_back(entry->path());
      }
    }
    if (failed)
    {
      error = "cannot read the tag folder '" + tagsRoot + "': " + failed.message();
      return false;
    }
    std::sort(files.begin(), files.end());
    for (const auto& file : files)
    {
      const std::filesystem::path relative =
        std::filesystem::relative(file.parent_path(), tagsRoot);
      std::string name = relative.generic_string();
      std::transform(name.begin(),
        name.end(),
        name.begin(),
        [](unsigned char c) { return c == '/' ? '_' : static_cast<char>(std::tolower(c)); });
      tagged.push_back({ (std::filesystem::path(folder) / relative).string(), file.string(), name });
    }
  }
  if (!tagsRoot.empty() && tagged.empty())
  {
    error = std::string("no ") + tagFileName + " under '" + tagsRoot + "'";
    return false;
  }
  for (std::size_t i = 0; i < tagged.size(); ++i)
  {
    const auto& [folder, tagFile, name] = tagged[i];
    if (!vtksys::SystemTools::FileIsDirectory(folder))
    {
      error = tagsRoot.empty() ? "'" + folder + "' is no folder of part files"
                               : "'" + tagFile + "' tags '" + folder + "', which is no folder";
      return false;
    }
    if (!vtksys::SystemTools::FileExists(tagFile))
    {
      error = "'" + folder + "' has no " + tagFileName + " tag file";
      return false;
    }
    vtkNew<vtkMesh2FabPartReader> reader;
    reader->SetFileName(folder.c_str());
    reader->SetTagFileName(tagFile.c_str());
    std::string readerError;
    vtkNew<vtkCallbackCommand> onError;
    onError->SetClientData(&readerError);
    onError->SetCallback(
      [](vtkObject*, unsigned long, void* client, void* call)
      {
        auto* message = static_cast<std::string*>(client);
        if (message->empty() && call)
        {
          // VTK's messages start with the class and address: keep what follows.
          const std::string text = static_cast<const char*>(call);
          const auto cut = text.find("): ");
          *message = cut == std::string::npos ? text : text.substr(cut + 3);
          message->erase(message->find_last_not_of(" \n\r\t") + 1);
        }
      });
    reader->AddObserver(vtkCommand::ErrorEvent, onError);
    reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, vtkNew<vtkCallbackCommand>());
    reader->Update();
    PolyDataModel read;
    if (!readerError.empty())
    {
      error = readerError;
      return false;
    }
    if (!ReadModel(reader->GetOutput(), read, error))
    {
      error = "'" + folder + "': " + error;
      return false;
    }
    names.push_back(name);
    models.push_back(std::move(read.model));
    if (progress && !progress(static_cast<double>(i + 1) / static_cast<double>(tagged.size())))
    {
      error = "stopped";
      return false;
    }
  }
  return true;
}

} // namespace mesh2fab
