// A run folder on disk, crash-consistent: one run at a time holds it (an exclusive lock), every
// write is checked, and a reader can always tell a finished run from one that is still going,
// failed, was interrupted or was killed.
//
// Life of a folder: Acquire() takes `DIR/.inhand.lock` (flock, with the holder's pid, host and
// command line inside, padded with a space reserve), refuses a folder that already holds a run
// unless told to replace it, then the run writes manifest.json with "status": "running" first
// and rewrites it last ("complete", "failed" or "interrupted"). A SIGKILLed run leaves its
// "running" manifest and a lock file nobody holds: ReadRunFolder() reports it as killed.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace inhand::app {

// a file-system fault while writing (disk full, I/O error): the run fails, exit 1.
// what() is "PATH: what: the system's message".
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// the folder cannot be used for this run (another run holds it, it holds a finished run, it
// is not a directory): refused before anything is written, exit 2
class RunFolderRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// writes `text` to PATH.tmp, checks every call (fwrite, fflush, fsync, fclose), then renames it
// to PATH; on failure removes the temporary and throws IoError
void WriteFileAtomically(const std::filesystem::path& path, const std::string& text);

// the name of the lock file inside a run folder
inline constexpr const char* kLockFile = ".inhand.lock";

class RunFolder {
 public:
  // creates `dir` if needed and takes its lock. Throws RunFolderRefused if another process
  // holds it (naming that process) or if it holds a previous run's outputs and `replace` is
  // false; with `replace`, those outputs are removed. `holder` says who runs (one line).
  RunFolder(const std::filesystem::path& dir, const std::string& holder, bool replace);
  ~RunFolder();  // releases the lock and removes the lock file
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  const std::filesystem::path& dir() const { return dir_; }
  // writes manifest.json atomically; the last call may use the space reserve
  void WriteManifest(const std::string& json, bool last);
  // every file this run has left in the folder (relative, sorted), except the manifest and
  // the lock: what a manifest's "files" must list
  std::vector<std::string> Files() const;

 private:
  std::filesystem::path dir_;
  int fd_ = -1;
  size_t holder_bytes_ = 0;
  std::vector<std::string> preexisting_;  // top-level entries that were there before the run
};

// what a reader finds in a run folder
struct RunFolderState {
  bool has_manifest = false;
  std::string status;        // "complete", "failed", "interrupted", "running"; "" without manifest
  bool in_progress = false;  // "running" and a live process holds the lock
  std::string holder;        // the lock file's first line, when there is one
  std::string error;         // a failed run's reason
  double simulated_seconds = -1;  // time reached, where the manifest says
  double duration = -1;           // the scenario's duration, where the manifest says
  std::string signal;             // an interrupted run's signal
  std::string name;               // the scenario's name, where the manifest says
  std::filesystem::path trace;    // trace.csv, or trace.partial.csv when only that exists

  bool complete() const { return status == "complete"; }
  // "interrupted by SIGINT at t=1.23 s of 5 s", "failed: ...", "killed or crashed (...)", ...
  std::string Describe() const;
};

// reads a run folder's manifest, lock and trace names; never throws for a missing manifest
RunFolderState ReadRunFolder(const std::filesystem::path& dir);

// does `dir` hold the outputs of a run (a manifest, a trace, metrics, a video, figures)?
bool HoldsRunOutputs(const std::filesystem::path& dir);

// a trace to read, for a command that takes a run folder or a trace file. For a folder, says
// on stderr (a warning) when the run is not complete and picks trace.partial.csv where that is
// all there is. `partial` is set when the trace may end in a cut row (an incomplete run or a
// *.partial.csv file); `what` describes the run for figure titles ("" when complete).
struct TraceToRead {
  std::string path;
  bool partial = false;
  std::string what;
};
TraceToRead LocateTrace(const std::string& run_or_trace, const std::string& command);

// current UTC time as ISO 8601, "2026-01-31T12:00:00Z"
std::string UtcNow();

}  // namespace inhand::app
