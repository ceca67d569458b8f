// The output folder of `hpomdp run` (issue 26, point 1): every file the tool writes or deletes is
// one plain output name directly inside the folder, and --overwrite deletes only in a folder that
// holds the tool's marker, and only regular files.
#include "tools/hpomdp/output_folder.h"

#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

namespace hpomdp {
namespace {

namespace fs = std::filesystem;

fs::path FreshFolder(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("hpomdp_folder_test_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::set<std::string> FileNames(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.insert(entry.path().filename());
  return names;
}

TEST(OutputFolderTest, OutputNamesAreOnePlainFileName) {
  for (const char* name :
       {"summary.json", "direct_run0.csv", "hierarchical.svg", ".direct_run3.csv.tmp"}) {
    EXPECT_TRUE(IsRunOutputName(name)) << name;
  }
  for (const char* name : {"../summary.json", "a/direct_run0.csv", "..", ".", "", "/etc/x.svg",
                           "x y.svg", "notes.txt", ".hpomdp-output", "..svg.tmp"}) {
    EXPECT_FALSE(IsRunOutputName(name)) << name;
  }
}

TEST(OutputFolderTest, PrepareMarksTheFolderAndWriteStaysInIt) {
  const fs::path dir = FreshFolder("folder_write") / "a" / "b";
  OutputFolder folder = OutputFolder::Prepare(dir, false);
  EXPECT_TRUE(fs::is_regular_file(dir / OutputFolder::kMarkerName));
  folder.Write("direct_run0.csv", "x\n");
  folder.Write("summary.json", "{}\n");
  folder.Write("direct_run0.csv", "y\n");
  EXPECT_EQ(folder.written(), (std::vector<std::string>{"direct_run0.csv", "summary.json"}));
  for (const char* name : {"../direct_run1.csv", "sub/summary.json", ".direct_run1.csv.tmp",
                           "notes.txt", ".hpomdp-output", "/tmp/direct.svg"}) {
    EXPECT_THROW(folder.Write(name, "z\n"), std::logic_error) << name;
  }
  EXPECT_EQ(FileNames(dir),
            (std::set<std::string>{".hpomdp-output", "direct_run0.csv", "summary.json"}));
  EXPECT_EQ(FileNames(dir.parent_path()), (std::set<std::string>{"b"}));
  EXPECT_EQ(ReadText(dir / "direct_run0.csv"), "y\n");
}

TEST(OutputFolderTest, OverwriteDeletesOnlyInAMarkedFolder) {
  const fs::path dir = FreshFolder("folder_unmarked");
  std::ofstream(dir / "summary.json") << "theirs\n";
  std::ofstream(dir / "notes.txt") << "theirs\n";
  EXPECT_THROW(OutputFolder::Prepare(dir, false), std::invalid_argument);
  try {
    OutputFolder::Prepare(dir, true);
    ADD_FAILURE() << "an unmarked folder was overwritten";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no .hpomdp-output file"), std::string::npos) << e.what();
  }
  EXPECT_EQ(FileNames(dir), (std::set<std::string>{"notes.txt", "summary.json"}));

  std::ofstream(dir / OutputFolder::kMarkerName) << "earlier\n";
  OutputFolder::Prepare(dir, true);
  EXPECT_EQ(FileNames(dir), (std::set<std::string>{".hpomdp-output", "notes.txt"}));
}

// A symbolic link named like an output may point anywhere: --overwrite neither follows nor
// removes it, and the file it points to is untouched.
TEST(OutputFolderTest, OverwriteRefusesALinkNamedLikeAnOutput) {
  const fs::path root = FreshFolder("folder_link");
  const fs::path dir = root / "out";
  fs::create_directories(dir);
  std::ofstream(root / "precious.txt") << "keep\n";
  std::ofstream(dir / OutputFolder::kMarkerName) << "earlier\n";
  fs::create_symlink(root / "precious.txt", dir / "direct_run0.csv");
  EXPECT_THROW(OutputFolder::Prepare(dir, true), std::invalid_argument);
  EXPECT_TRUE(fs::is_symlink(dir / "direct_run0.csv"));
  EXPECT_EQ(ReadText(root / "precious.txt"), "keep\n");

  fs::remove(dir / OutputFolder::kMarkerName);
  fs::create_symlink(root / "precious.txt", dir / OutputFolder::kMarkerName);
  fs::remove(dir / "direct_run0.csv");
  EXPECT_THROW(OutputFolder::Prepare(dir, false), std::invalid_argument);
  EXPECT_EQ(ReadText(root / "precious.txt"), "keep\n");
}

}  // namespace
}  // namespace hpomdp
