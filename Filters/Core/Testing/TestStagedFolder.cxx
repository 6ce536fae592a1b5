// A package written as a whole: nothing of a failed run lands, a new package
// replaces its predecessor's files only, and links are never written through.
#include "StagedFolder.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace mesh2fab
{
namespace
{

namespace fs = std::filesystem;

std::string read(const fs::path& path)
{
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void write(const fs::path& path, const std::string& text)
{
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

fs::path temporaryFolder()
{
  std::string pattern = (fs::temp_directory_path() / "mesh2fab-staged-XXXXXX").string();
  return fs::path(mkdtemp(&pattern[0]));
}

// The target's entries, the staging folders aside.
int entries(const fs::path& folder)
{
  int n = 0;
  for (const auto& entry : fs::directory_iterator(folder))
  {
    n += entry.path().filename().string().rfind(StagedFolder::stagingPrefix, 0) == 0 ? 0 : 1;
  }
  return n;
}

TEST(StagedFolder, APackageReplacesItsPredecessorsFilesOnly)
{
  const fs::path target = temporaryFolder();
  write(target / "notes.txt", "the user's");
  {
    StagedFolder package;
    ASSERT_TRUE(package.begin(target.string()).ok());
    write(fs::path(package.path()) / "report.json", "first");
    write(fs::path(package.path()) / "parts" / "00_leg.stl", "a");
    write(fs::path(package.path()) / "parts" / "01_rail.stl", "b");
    // Nothing is in place before the commit.
    EXPECT_FALSE(fs::exists(target / "report.json"));
    ASSERT_TRUE(package.commit().ok());
    EXPECT_EQ(package.files(),
      (std::vector<std::string>{ "parts/00_leg.stl", "parts/01_rail.stl", "report.json" }));
  }
  EXPECT_EQ(read(target / "report.json"), "first");
  EXPECT_EQ(read(target / "parts" / "01_rail.stl"), "b");
  write(target / "parts" / "mine.stl", "the user's too");
  {
    StagedFolder package;
    ASSERT_TRUE(package.begin(target.string()).ok());
    write(fs::path(package.path()) / "report.json", "second");
    write(fs::path(package.path()) / "parts" / "00_seat.stl", "c");
    ASSERT_TRUE(package.commit().ok());
  }
  EXPECT_EQ(read(target / "report.json"), "second");
  EXPECT_TRUE(fs::exists(target / "parts" / "00_seat.stl"));
  // The previous package's parts are gone, the user's files stay.
  EXPECT_FALSE(fs::exists(target / "parts" / "00_leg.stl"));
  EXPECT_FALSE(fs::exists(target / "parts" / "01_rail.stl"));
  EXPECT_EQ(read(target / "parts" / "mine.stl"), "the user's too");
  EXPECT_EQ(read(target / "notes.txt"), "the user's");
  EXPECT_EQ(read(target / StagedFolder::manifestName), "parts/00_seat.stl\nreport.json\n");
  fs::remove_all(target);
}

TEST(StagedFolder, AFailedRunLeavesThePreviousPackage)
{
  const fs::path target = temporaryFolder();
  {
    StagedFolder package;
    ASSERT_TRUE(package.begin(target.string()).ok());
    write(fs::path(package.path()) / "report.json", "whole");
    ASSERT_TRUE(package.commit().ok());
  }
  std::string staging;
  {
    StagedFolder package;
    ASSERT_TRUE(package.begin(target.string()).ok());
    staging = package.path();
    write(fs::path(package.path()) / "report.json", "half");
    write(fs::path(package.path()) / "cutlist.csv", "half");
    // No commit: the run failed.
  }
  EXPECT_FALSE(fs::exists(staging));
  EXPECT_EQ(read(target / "report.json"), "whole");
  EXPECT_FALSE(fs::exists(target / "cutlist.csv"));
  EXPECT_EQ(entries(target), 2); // report.json and the manifest
  fs::remove_all(target);
}

TEST(StagedFolder, LinksAreReplacedNeverWrittenThrough)
{
  const fs::path target = temporaryFolder();
  const fs::path elsewhere = temporaryFolder();
  write(elsewhere / "precious.csv", "precious");
  fs::create_symlink(elsewhere / "precious.csv", target / "parts.csv");
  {
    StagedFolder package;
    ASSERT_TRUE(package.begin(target.string()).ok());
    write(fs::path(package.path()) / "parts.csv", "new");
    ASSERT_TRUE(package.commit().ok());
  }
  EXPECT_FALSE(fs::is_symlink(fs::symlink_status(target / "parts.csv")));
  EXPECT_EQ(read(target / "parts.csv"), "new");
  EXPECT_EQ(read(elsewhere / "precious.csv"), "precious");
  // A folder of the package that is a link in the target: refused, nothing
  // moved, the link's target untouched.
  fs::create_directory(elsewhere / "stl");
  fs::create_directory_symlink(elsewhere / "stl", target / "parts");
  {
    StagedFolder package;
    ASSERT_TRUE(package.begin(target.string()).ok());
    write(fs::path(package.path()) / "parts.csv", "newer");
    write(fs::path(package.path()) / "parts" / "00_leg.stl", "a");
    const Status status = package.commit();
    EXPECT_FALSE(status.ok());
    EXPECT_NE(status.message().find("link"), std::string::npos) << status.message();
  }
  EXPECT_EQ(read(target / "parts.csv"), "new");
  EXPECT_TRUE(fs::is_empty(elsewhere / "stl"));
  // A staging folder left by a run that died long ago is removed.
  const fs::path stale = target / (std::string(StagedFolder::stagingPrefix) + "dead00");
  fs::create_directory(stale);
  write(stale / "model.vtp", "half");
  fs::last_write_time(stale, fs::file_time_type::clock::now() - std::chrono::hours(2));
  {
    StagedFolder package;
    ASSERT_TRUE(package.begin(target.string()).ok());
  }
  EXPECT_FALSE(fs::exists(stale));
  fs::remove_all(target);
  fs::remove_all(elsewhere);
}

TEST(StagedFolder, AFolderThatCannotBeWrittenIsRefused)
{
  StagedFolder package;
  EXPECT_FALSE(package.begin("/proc/mesh2fab-no-such-folder").ok());
  EXPECT_FALSE(package.begin("/proc").ok());
  EXPECT_FALSE(package.commit().ok());
}

} // namespace
} // namespace mesh2fab
