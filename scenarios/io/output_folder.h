#pragma once
/// @file
/// A run's output folder as one set of files. A folder that holds the file
/// INCOMPLETE is not a finished set (the run is going on, or was killed);
/// a finished run removes it last. A run also removes, before it writes
/// anything, every file that an earlier run in the same folder wrote (their
/// names are kept in `.golfdrive_files`), so that a run that writes fewer
/// files (a miss: no flight.csv, no flight plots) leaves none of the
/// previous run's beside its own.

#include <string>
#include <vector>

namespace golfdrive::scenarios {

/// The INCOMPLETE mark alone, for a resumable command (optimize) whose
/// folder keeps its checkpoints across runs: set when it starts, removed
/// when its last file is written.
void markFolderIncomplete(const std::string& dir, const std::string& command);
void markFolderComplete(const std::string& dir);

class OutputFolder {
public:
  /// Creates `dir` (InputError if it cannot), removes the earlier runs'
  /// files and marks the folder incomplete; `command` is named in the mark.
  OutputFolder(std::string dir, const std::string& command);

  const std::string& dir() const { return m_dir; }
  /// The full path of `name` (relative to the folder), recorded as this
  /// run's before the caller writes it.
  std::string path(const std::string& name);
  /// Writes `name` atomically (writeFileAtomically), recorded.
  void write(const std::string& name, const std::string& content);
  /// Records files the caller wrote by full path (inside the folder).
  void record(const std::vector<std::string>& full_paths);
  /// Removes the INCOMPLETE mark: every file of the run is in place.
  void finish();

  static constexpr const char* kIncompleteMark = "INCOMPLETE";
  static constexpr const char* kFileList = ".golfdrive_files";

private:
  std::string m_dir;
};

}  // namespace golfdrive::scenarios
