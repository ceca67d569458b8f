#pragma once

#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

namespace hpomdp {

/// Writes `text` to `path` so that no reader ever sees a partial file: to a temporary file beside
/// it (".<name>.tmp"), flushed, then renamed over `path` (a rename within a folder is atomic).
/// Throws std::runtime_error naming the path when a write fails.
void WriteFileAtomically(const std::filesystem::path& path, const std::string& text);

/// True for the names of the files `hpomdp run` writes into its output folder: summary.json,
/// <planner>_run<N>.csv, <planner>.svg, and the temporary ".<name>.tmp" of any of them. Such a
/// name is one plain file name: no separator, never "." or "..".
bool IsRunOutputName(const std::string& name);

/// The output folder of `hpomdp run` (docs/outputs.md, "Reusing an output folder"): every file the
/// tool writes or deletes is one of IsRunOutputName's names directly inside it, and it deletes
/// only in a folder that holds its marker file (kMarkerName), which it writes into every folder it
/// uses. Write may be called from several threads.
class OutputFolder {
 public:
  /// The marker of a folder that `hpomdp run` wrote its outputs into.
  static constexpr const char* kMarkerName = ".hpomdp-output";

  /// Makes `dir` ready for the outputs of a run: creates it with its parents and writes the
  /// marker into it (which shows that a file can be written there). When it holds files of an
  /// earlier run (EarlierOutputs), throws unless `overwrite`; with `overwrite`, removes them
  /// first, but only when the folder holds the marker and they are regular files (other files
  /// are left alone). Throws std::invalid_argument naming the folder and the reason (cannot be
  /// created, not writable, earlier outputs present, not a folder hpomdp made).
  static OutputFolder Prepare(const std::filesystem::path& dir, bool overwrite);

  /// The entries of `dir` that IsRunOutputName names, of any type, sorted (none when `dir` does
  /// not exist).
  static std::vector<std::filesystem::path> EarlierOutputs(const std::filesystem::path& dir);

  OutputFolder(OutputFolder&& other) noexcept;

  const std::filesystem::path& path() const { return dir_; }

  /// Writes the output `name` (an IsRunOutputName name other than a temporary one:
  /// std::logic_error otherwise, before any file is touched) atomically (WriteFileAtomically)
  /// and records it.
  void Write(const std::string& name, const std::string& text);

  /// The names written so far, in the order they were first written.
  std::vector<std::string> written() const;

 private:
  explicit OutputFolder(std::filesystem::path dir) : dir_(std::move(dir)) {}

  std::filesystem::path dir_;
  mutable std::mutex mutex_;
  std::vector<std::string> written_;
};

}  // namespace hpomdp
