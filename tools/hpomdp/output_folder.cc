#include "tools/hpomdp/output_folder.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <regex>
#include <stdexcept>
#include <system_error>

namespace hpomdp {

namespace {

std::filesystem::path TemporaryPath(const std::filesystem::path& path) {
  return path.parent_path() / ("." + path.filename().string() + ".tmp");
}

std::string Quoted(const std::filesystem::path& path) { return "'" + path.string() + "'"; }

}  // namespace

void WriteFileAtomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path temporary = TemporaryPath(path);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) {
      throw std::runtime_error("could not write " + Quoted(temporary) + ": " +
                               std::strerror(errno));
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    throw std::runtime_error("could not rename " + Quoted(temporary) + " to " + Quoted(path) +
                             ": " + error.message());
  }
}

bool IsRunOutputName(const std::string& name) {
  static const std::regex output(
      R"((summary\.json|[A-Za-z0-9_-]+_run[0-9]+\.csv|[A-Za-z0-9_-]+\.svg))");
  static const std::regex temporary(R"(\.(.*)\.tmp)");
  std::smatch match;
  if (std::regex_match(name, match, temporary)) return std::regex_match(match[1].str(), output);
  return std::regex_match(name, output);
}

std::vector<std::filesystem::path> RunOutputFiles(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(dir, error)) {
    if (entry.is_regular_file() && IsRunOutputName(entry.path().filename().string())) {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

namespace {

// The refusal of a folder that holds earlier outputs, naming the folder and a few of the files.
std::invalid_argument EarlierOutputs(const std::filesystem::path& dir,
                                     const std::vector<std::filesystem::path>& files) {
  std::string names;
  for (std::size_t i = 0; i < files.size() && i < 3; ++i) {
    names += (i ? ", " : "") + files[i].filename().string();
  }
  if (files.size() > 3) names += ", ...";
  return std::invalid_argument("--out: " + Quoted(dir) + " holds " + std::to_string(files.size()) +
                               " files of an earlier run (" + names +
                               "); pass --overwrite to replace them, or choose another --out");
}

}  // namespace

void PrepareOutputFolder(const std::filesystem::path& dir, bool overwrite) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error || !std::filesystem::is_directory(dir)) {
    throw std::invalid_argument("--out: cannot use " + Quoted(dir) + " as the output folder: " +
                                (error ? error.message() : std::string("not a directory")));
  }
  const std::vector<std::filesystem::path> earlier = RunOutputFiles(dir);
  if (!earlier.empty() && !overwrite) throw EarlierOutputs(dir, earlier);
  for (const auto& file : earlier) {
    std::filesystem::remove(file, error);
    if (error) {
      throw std::invalid_argument("--out: cannot remove the earlier output " + Quoted(file) + ": " +
                                  error.message());
    }
  }
  // A probe, so that a read-only folder is bad input now rather than a failure after the runs.
  const std::filesystem::path probe = dir / ".hpomdp-write-test.tmp";
  {
    std::ofstream out(probe);
    if (!out) {
      throw std::invalid_argument("--out: cannot write in " + Quoted(dir) + ": " +
                                  std::strerror(errno));
    }
  }
  std::filesystem::remove(probe, error);
}

}  // namespace hpomdp
