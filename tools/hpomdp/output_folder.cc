#include "tools/hpomdp/output_folder.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <regex>
#include <stdexcept>
#include <system_error>

namespace hpomdp {

namespace fs = std::filesystem;

namespace {

fs::path TemporaryPath(const fs::path& path) {
  return path.parent_path() / ("." + path.filename().string() + ".tmp");
}

std::string Quoted(const fs::path& path) { return "'" + path.string() + "'"; }

// What the marker says to a person who finds it.
constexpr const char* kMarkerText =
    "hpomdp run wrote its outputs into this folder (docs/outputs.md). hpomdp run --overwrite\n"
    "removes earlier outputs (summary.json, <planner>_run<i>.csv, <planner>.svg) only in a folder\n"
    "that holds this file.\n";

}  // namespace

void WriteFileAtomically(const fs::path& path, const std::string& text) {
  const fs::path temporary = TemporaryPath(path);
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
  fs::rename(temporary, path, error);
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

std::vector<fs::path> OutputFolder::EarlierOutputs(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(dir, error)) {
    if (IsRunOutputName(entry.path().filename().string())) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

namespace {

// A few of `files`' names, for a message.
std::string SomeNames(const std::vector<fs::path>& files) {
  std::string names;
  for (std::size_t i = 0; i < files.size() && i < 3; ++i) {
    names += (i ? ", " : "") + files[i].filename().string();
  }
  return files.size() > 3 ? names + ", ..." : names;
}

// The refusal of a folder that holds earlier outputs without --overwrite.
std::invalid_argument EarlierRun(const fs::path& dir, const std::vector<fs::path>& files) {
  return std::invalid_argument("--out: " + Quoted(dir) + " holds " + std::to_string(files.size()) +
                               " files of an earlier run (" + SomeNames(files) +
                               "); pass --overwrite to replace them, or choose another --out");
}

// --overwrite removes files only where the tool wrote before, and only regular files.
void RemoveEarlierOutputs(const fs::path& dir, const std::vector<fs::path>& files) {
  std::error_code error;
  if (!fs::is_regular_file(fs::symlink_status(dir / OutputFolder::kMarkerName, error))) {
    throw std::invalid_argument(
        "--out: " + Quoted(dir) + " holds " + std::to_string(files.size()) +
        " files named like the outputs of a run (" + SomeNames(files) + ") but no " +
        OutputFolder::kMarkerName +
        " file: hpomdp run did not make it, and --overwrite deletes only in folders it made; "
        "remove the files yourself or choose another --out");
  }
  for (const fs::path& file : files) {
    if (!fs::is_regular_file(fs::symlink_status(file, error))) {
      throw std::invalid_argument("--out: " + Quoted(file) +
                                  " is not a regular file; --overwrite removes only the files "
                                  "hpomdp run wrote (remove it yourself)");
    }
  }
  for (const fs::path& file : files) {
    fs::remove(file, error);
    if (error) {
      throw std::invalid_argument("--out: cannot remove the earlier output " + Quoted(file) + ": " +
                                  error.message());
    }
  }
}

}  // namespace

OutputFolder OutputFolder::Prepare(const fs::path& dir, bool overwrite) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (error || !fs::is_directory(dir)) {
    throw std::invalid_argument("--out: cannot use " + Quoted(dir) + " as the output folder: " +
                                (error ? error.message() : std::string("not a directory")));
  }
  const std::vector<fs::path> earlier = EarlierOutputs(dir);
  if (!earlier.empty() && !overwrite) throw EarlierRun(dir, earlier);
  if (!earlier.empty()) RemoveEarlierOutputs(dir, earlier);
  // Written before any planning, so that a read-only folder is bad input now rather than a
  // failure after the runs.
  const fs::path marker = dir / kMarkerName;
  if (fs::is_symlink(marker, error)) {
    throw std::invalid_argument("--out: " + Quoted(marker) + " is a symbolic link, not hpomdp's");
  }
  std::ofstream out(marker, std::ios::binary | std::ios::trunc);
  out << kMarkerText;
  out.flush();
  if (!out) {
    throw std::invalid_argument("--out: cannot write in " + Quoted(dir) + ": " +
                                std::strerror(errno));
  }
  return OutputFolder(dir);
}

OutputFolder::OutputFolder(OutputFolder&& other) noexcept
    : dir_(std::move(other.dir_)), written_(std::move(other.written_)) {}

void OutputFolder::Write(const std::string& name, const std::string& text) {
  // Never a path: a name that could leave the folder is the tool's own bug, not bad input.
  if (name.empty() || name[0] == '.' || !IsRunOutputName(name) ||
      fs::path(name).filename() != fs::path(name)) {
    throw std::logic_error("OutputFolder: '" + name + "' is not the name of an output of a run");
  }
  WriteFileAtomically(dir_ / name, text);
  const std::lock_guard<std::mutex> lock(mutex_);
  if (std::find(written_.begin(), written_.end(), name) == written_.end()) {
    written_.push_back(name);
  }
}

std::vector<std::string> OutputFolder::written() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return written_;
}

}  // namespace hpomdp
