#include "app/run_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/log.h"

namespace inhand::app {
namespace fs = std::filesystem;
namespace {

constexpr size_t kSpaceReserve = 64 * 1024;  // frees room for the last manifest on a full disk
constexpr const char* kManifest = "manifest.json";

std::string SystemError(const fs::path& path, const std::string& what, int err) {
  return path.string() + ": " + what + ": " + std::strerror(err);
}

// the outputs of a run, by name (video.<camera>.mp4 and frames.<camera>/ come from `render`)
bool IsRunOutput(const std::string& name) {
  auto starts = [&](const char* p) { return name.rfind(p, 0) == 0; };
  auto ends = [&](const char* s) {
    const size_t n = std::strlen(s);
    return name.size() >= n && name.compare(name.size() - n, n, s) == 0;
  };
  return name == kManifest || name == "metrics.json" || name == "scenario.resolved.yaml" ||
         name == "scene.xml" || name == "figures" || (starts("trace") && ends(".csv")) ||
         (starts("video") && ends(".mp4")) || starts("frames");
}

std::string ReadFirstLine(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  while (!line.empty() && line.back() == ' ') line.pop_back();
  return line;
}

}  // namespace

std::string UtcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

void WriteFileAtomically(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw IoError(SystemError(path, "cannot create", errno));
  auto fail = [&](const char* what) {
    const int err = errno;
    if (f) std::fclose(f);
    std::error_code ec;
    fs::remove(tmp, ec);
    throw IoError(SystemError(path, what, err));
  };
  if (std::fwrite(text.data(), 1, text.size(), f) != text.size()) fail("cannot write");
  if (std::fflush(f) != 0) fail("cannot write");
  if (fsync(fileno(f)) != 0 && errno != EINVAL) fail("cannot sync");
  const int closed = std::fclose(f);
  f = nullptr;
  if (closed != 0) fail("cannot close");
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail("cannot rename the temporary file");
}

bool HoldsRunOutputs(const fs::path& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (IsRunOutput(e.path().filename().string())) return true;
  return false;
}

RunFolder::RunFolder(const fs::path& dir, const std::string& holder, bool replace) : dir_(dir) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw RunFolderRefused(dir.string() + ": exists and is not a folder");
  fs::create_directories(dir, ec);
  if (ec) throw RunFolderRefused(dir.string() + ": cannot create the folder: " + ec.message());
  const fs::path lock = dir / kLockFile;

  // flock, then make sure the file locked is still the one at the path: a run that finishes
  // removes its lock file, and a run that opened it just before must not hold a lock on it
  for (int attempt = 0;; ++attempt) {
    fd_ = open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) {
      const int err = errno;
      if (err == ENOSPC || err == EIO || err == EDQUOT)
        throw IoError(SystemError(lock, "cannot create", err));
      throw RunFolderRefused(SystemError(lock, "cannot create the lock file", err));
    }
    if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      close(fd_);
      fd_ = -1;
      if (err != EWOULDBLOCK) throw RunFolderRefused(SystemError(lock, "cannot lock", err));
      const std::string who = ReadFirstLine(lock);
      throw RunFolderRefused(dir.string() + ": in use by another run (" +
                             (who.empty() ? std::string("holder unknown") : who) +
                             "); wait for it to end or choose another --out");
    }
    struct stat held {
    }, now{};
    if (fstat(fd_, &held) == 0 && stat(lock.c_str(), &now) == 0 && held.st_ino == now.st_ino &&
        held.st_dev == now.st_dev)
      break;
    close(fd_);
    fd_ = -1;
    if (attempt == 10) throw RunFolderRefused(lock.string() + ": the lock file keeps changing");
  }

  // the holder line, then a reserve of spaces the last manifest can use on a full disk
  std::string text = holder + "\n";
  holder_bytes_ = text.size();
  text.append(kSpaceReserve, ' ');
  auto release = [&] {
    unlink(lock.c_str());
    close(fd_);
    fd_ = -1;
  };
  errno = 0;
  if (ftruncate(fd_, 0) != 0 ||
      pwrite(fd_, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size())) {
    const int err = errno == 0 ? ENOSPC : errno;
    release();
    throw IoError(SystemError(lock, "cannot write", err));
  }

  if (HoldsRunOutputs(dir)) {
    if (!replace) {
      RunFolderState old = ReadRunFolder(dir);
      old.in_progress = false;  // the lock it saw held is this run's own
      release();
      throw RunFolderRefused(dir.string() + ": holds a previous run (" +
                             (old.has_manifest ? old.Describe() : std::string("no manifest")) +
                             "); pass --force to replace it, or choose another --out");
    }
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      const std::string name = e.path().filename().string();
      if (!IsRunOutput(name)) continue;
      fs::remove_all(e.path(), ec);
      if (ec) {
        release();
        throw RunFolderRefused(e.path().string() + ": cannot remove: " + ec.message());
      }
    }
    log().debug("{}: removed the previous run's outputs (--force)", dir.string());
  }
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name != kLockFile) preexisting_.push_back(name);
  }
  log().debug("{}: locked ({})", dir.string(), holder);
}

RunFolder::~RunFolder() {
  if (fd_ < 0) return;
  unlink((dir_ / kLockFile).c_str());
  close(fd_);
}

void RunFolder::WriteManifest(const std::string& json, bool last) {
  if (last && fd_ >= 0 && ftruncate(fd_, static_cast<off_t>(holder_bytes_)) != 0)
    log().debug("{}: cannot release the space reserve: {}", dir_.string(), std::strerror(errno));
  WriteFileAtomically(dir_ / kManifest, json);
}

std::vector<std::string> RunFolder::Files() const {
  std::vector<std::string> out;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir_, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    const fs::path rel = fs::relative(it->path(), dir_);
    const std::string top = rel.begin()->string();
    if (std::find(preexisting_.begin(), preexisting_.end(), top) != preexisting_.end()) {
      if (it->is_directory()) it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file()) continue;
    const std::string name = rel.string();
    if (name == kManifest || name == kLockFile) continue;
    if (name.size() > 4 && name.compare(name.size() - 4, 4, ".tmp") == 0) continue;
    out.push_back(name);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string RunFolderState::Describe() const {
  char t[96] = "";
  if (simulated_seconds >= 0) {
    if (duration > 0)
      std::snprintf(t, sizeof(t), " at t=%.2f s of %.2f s", simulated_seconds, duration);
    else
      std::snprintf(t, sizeof(t), " at t=%.2f s", simulated_seconds);
  }
  if (!has_manifest) return "no manifest.json: cannot tell whether the run finished";
  if (status == "complete") return "complete";
  if (status == "interrupted")
    return "interrupted" + (signal.empty() ? std::string() : " by " + signal) + t;
  if (status == "failed") return "failed" + std::string(t) + ": " + error;
  if (status == "running" && in_progress)
    return "still running (" + (holder.empty() ? std::string("holder unknown") : holder) + ")";
  if (status == "running")
    return "incomplete: its manifest says running but no process holds the folder (killed "
           "or crashed)";
  return "unknown status '" + status + "'";
}

RunFolderState ReadRunFolder(const fs::path& dir) {
  RunFolderState st;
  std::error_code ec;
  st.trace = dir / "trace.csv";
  if (!fs::exists(st.trace, ec) && fs::exists(dir / "trace.partial.csv", ec))
    st.trace = dir / "trace.partial.csv";
  std::ifstream in(dir / kManifest);
  if (!in) return st;
  st.has_manifest = true;
  try {
    const auto j = nlohmann::json::parse(in);
    st.status = j.value("status", "");
    st.error = j.value("error", "");
    st.signal = j.value("signal", "");
    st.name = j.value("name", "");
    st.simulated_seconds = j.value("simulated_seconds", -1.0);
    st.duration = j.value("duration", -1.0);
  } catch (const std::exception& e) {
    st.status = "unreadable";
    st.error = e.what();
    return st;
  }
  if (st.status == "running") {
    const fs::path lock = dir / kLockFile;
    const int fd = open(lock.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd >= 0) {
      if (flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK) {
        st.in_progress = true;
        st.holder = ReadFirstLine(lock);
      }
      close(fd);
    }
  }
  return st;
}

TraceToRead LocateTrace(const std::string& run_or_trace, const std::string& command) {
  TraceToRead t;
  std::error_code ec;
  fs::path folder;
  if (fs::is_directory(run_or_trace, ec)) {
    folder = run_or_trace;
  } else {
    t.path = run_or_trace;
    const fs::path p(run_or_trace);
    const std::string name = p.filename().string();
    t.partial = name.size() > 12 && name.compare(name.size() - 12, 12, ".partial.csv") == 0;
    // a trace inside a run folder: its manifest says whether the run finished
    if ((name == "trace.csv" || name == "trace.partial.csv") &&
        fs::exists(p.parent_path() / kManifest, ec))
      folder = p.parent_path();
    else if (t.partial)
      log().warn("{} is a partial trace (its run did not finish): {} reads its complete rows",
                 run_or_trace, command);
  }
  if (folder.empty()) return t;
  const RunFolderState st = ReadRunFolder(folder);
  if (t.path.empty()) t.path = st.trace.string();
  t.what = st.name;  // figure titles name the scenario, as a run's own figures do
  if (st.complete()) return t;
  t.partial = true;
  std::string mark = "[partial run]";
  if (st.status == "interrupted" && st.simulated_seconds >= 0) {
    char buf[64];
    std::snprintf(buf, sizeof(buf), "[partial: interrupted at t=%.2f s]", st.simulated_seconds);
    mark = buf;
  }
  t.what = t.what.empty() ? mark : t.what + " " + mark;
  log().warn("{} is not a finished run ({}): {} reads the partial trace {}", folder.string(),
             st.Describe(), command, fs::path(t.path).filename().string());
  return t;
}

}  // namespace inhand::app
