#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace hpomdp {

/// Writes `text` to `path` so that no reader ever sees a partial file: to a temporary file beside
/// it (".<name>.tmp"), flushed, then renamed over `path` (a rename within a folder is atomic).
/// Throws std::runtime_error naming the path when a write fails.
void WriteFileAtomically(const std::filesystem::path& path, const std::string& text);

/// True for the names of the files `hpomdp run` writes into its output folder: summary.json,
/// <planner>_run<N>.csv, <planner>.svg, and the temporary ".<name>.tmp" of any of them.
bool IsRunOutputName(const std::string& name);

/// The files of `dir` that IsRunOutputName names, sorted (none when `dir` does not exist).
std::vector<std::filesystem::path> RunOutputFiles(const std::filesystem::path& dir);

/// Makes `dir` ready for the outputs of a run: creates it with its parents and checks that a file
/// can be written in it. When it holds files of an earlier run (RunOutputFiles), throws unless
/// `overwrite`, in which case it removes them first (other files are left alone). Throws
/// std::invalid_argument naming the folder and the reason (cannot be created, not writable,
/// earlier outputs present).
void PrepareOutputFolder(const std::filesystem::path& dir, bool overwrite);

}  // namespace hpomdp
