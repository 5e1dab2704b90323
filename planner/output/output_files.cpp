#include "planner/output/output_files.h"

#include <fcntl.h>      // open, renameat2 flags
#include <signal.h>     // kill
#include <stdio.h>      // renameat2 (glibc >= 2.28, _GNU_SOURCE)
#include <sys/stat.h>   // lstat, fchmod, mkdir
#include <sys/types.h>  // pid_t
#include <unistd.h>     // write, close, fsync, getpid, _exit

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <streambuf>
#include <vector>

#include "planner/base/version.h"

namespace liftplan {
namespace fs = std::filesystem;

namespace {

std::string Quoted(const fs::path& p) { return "'" + p.string() + "'"; }

std::string Why() { return std::strerror(errno); }

// LIFTPLAN_TEST_CRASH_AT (see the header): ends the process here when it names `point`.
void CrashPoint(const char* point) {
  const char* at = std::getenv("LIFTPLAN_TEST_CRASH_AT");
  if (at != nullptr && std::strcmp(at, point) == 0) _exit(kCrashExitCode);
}

// --- Staging names ---------------------------------------------------------------------------

std::string StagingPrefix(const std::string& name) { return "." + name + ".liftplan-"; }

// The writing process of a staging entry `.NAME.liftplan-PID-N`, or 0 when `entry` is not one.
pid_t StagingOwner(const std::string& entry, const std::string& name) {
  const std::string prefix = StagingPrefix(name);
  if (entry.compare(0, prefix.size(), prefix) != 0) return 0;
  const std::string rest = entry.substr(prefix.size());
  const size_t dash = rest.find('-');
  if (dash == 0 || dash == std::string::npos || dash + 1 == rest.size()) return 0;
  const auto digits = [](const std::string& s) {
    return !s.empty() && s.size() <= 18 &&
           std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  if (!digits(rest.substr(0, dash)) || !digits(rest.substr(dash + 1))) return 0;
  const long long pid = std::stoll(rest.substr(0, dash));
  return pid > 0 && pid <= 0x3fffffff ? static_cast<pid_t>(pid) : 0;
}

bool ProcessIsGone(pid_t pid) {
  if (pid == getpid()) return false;
  return kill(pid, 0) != 0 && errno == ESRCH;
}

bool IsMarker(const fs::path& file) {
  struct stat st;
  if (lstat(file.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return false;
  std::ifstream in(file, std::ios::binary);
  std::string first;
  std::getline(in, first);
  return first == kReportMarkerText;
}

// The entries of a folder, sorted (messages name the first one).
std::vector<std::string> Entries(const fs::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    out.push_back(it->path().filename().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// A folder that may be replaced or removed: empty, or holding the report marker.
bool IsReplaceable(const fs::path& dir) {
  return Entries(dir).empty() || IsMarker(dir / kReportMarker);
}

// Removes a report folder with its marker last, so that a kill midway leaves a folder that is
// still recognised as ours (marked or empty).
void RemoveReportFolder(const fs::path& dir) {
  std::error_code ec;
  for (const std::string& e : Entries(dir)) {
    if (e != kReportMarker) fs::remove_all(dir / e, ec);
  }
  fs::remove(dir / kReportMarker, ec);
  fs::remove(dir, ec);
}

// Removes the staging entries for `name` in `dir` that killed runs left: regular files when
// `folders` is false, folders that are marked or empty when it is true.
void RemoveLeftovers(const fs::path& dir, const std::string& name, bool folders) {
  for (const std::string& e : Entries(dir)) {
    const pid_t owner = StagingOwner(e, name);
    if (owner == 0 || !ProcessIsGone(owner)) continue;
    const fs::path p = dir / e;
    struct stat st;
    if (lstat(p.c_str(), &st) != 0) continue;
    if (!folders && S_ISREG(st.st_mode)) {
      unlink(p.c_str());
    } else if (folders && S_ISDIR(st.st_mode) && IsReplaceable(p)) {
      RemoveReportFolder(p);
    }
  }
}

// The descriptor that /dev/stdout, /dev/stderr, /dev/fd/N and /proc/self/fd/N stand for, or -1.
int DescriptorAlias(const fs::path& path) {
  const std::string p = path.lexically_normal().string();
  if (p == "/dev/stdout") return 1;
  if (p == "/dev/stderr") return 2;
  for (const char* prefix : {"/dev/fd/", "/proc/self/fd/"}) {
    const std::string pre = prefix;
    if (p.compare(0, pre.size(), pre) != 0 || p.size() == pre.size() || p.size() > pre.size() + 6)
      continue;
    const std::string n = p.substr(pre.size());
    if (std::all_of(n.begin(), n.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      return std::stoi(n);
    }
  }
  return -1;
}

// Follows symbolic links from `path` to the entry they end at (which need not exist). Stops at
// a descriptor alias (`fd` set). False, with `error`, for a loop of links.
bool ResolveLinks(const fs::path& path, fs::path& resolved, int& fd, std::string& error) {
  fs::path p = path;
  fd = -1;
  for (int hop = 0; hop < 40; ++hop) {
    fd = DescriptorAlias(p);
    if (fd >= 0) {
      resolved = p;
      return true;
    }
    struct stat st;
    if (lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) {
      resolved = p;
      return true;
    }
    std::error_code ec;
    const fs::path to = fs::read_symlink(p, ec);
    if (ec) {
      error = "cannot read the link " + Quoted(p) + ": " + ec.message();
      return false;
    }
    p = to.is_absolute() ? to : p.parent_path() / to;
  }
  error = "the links from " + Quoted(path) + " do not end (a loop?)";
  return false;
}

fs::path ParentOf(const fs::path& p) {
  const fs::path parent = p.parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

// --- A stream buffer over a file descriptor ---------------------------------------------------

class FdBuffer : public std::streambuf {
 public:
  FdBuffer(int fd, bool line_buffered) : fd_(fd), line_buffered_(line_buffered) {}

  // Writes out everything buffered; false (error_ set) when a write failed.
  bool Flush() {
    size_t done = 0;
    while (error_ == 0 && done < buffer_.size()) {
      const ssize_t n = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        error_ = n < 0 ? errno : EIO;
        break;
      }
      done += static_cast<size_t>(n);
    }
    buffer_.clear();
    return error_ == 0;
  }
  int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override {
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    const char ch = traits_type::to_char_type(c);
    return Put(&ch, 1) ? c : traits_type::eof();
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    return Put(s, static_cast<size_t>(n)) ? n : 0;
  }
  int sync() override { return Flush() ? 0 : -1; }

 private:
  static constexpr size_t kCapacity = 1 << 16;

  bool Put(const char* s, size_t n) {
    if (error_ != 0) return false;
    buffer_.insert(buffer_.end(), s, s + n);
    const bool line = line_buffered_ && std::memchr(s, '\n', n) != nullptr;
    if (line || buffer_.size() >= kCapacity) return Flush();
    return true;
  }

  int fd_;
  bool line_buffered_;
  std::vector<char> buffer_;
  int error_ = 0;
};

}  // namespace

// --- OutputFile ------------------------------------------------------------------------------

struct OutputFile::State {
  std::string path;  // as given, for messages
  fs::path target;   // links resolved
  fs::path temp;     // empty for a direct target
  int fd = -1;
  std::unique_ptr<FdBuffer> buffer;
  std::unique_ptr<std::ostream> stream;
};

OutputFile::OutputFile() = default;
OutputFile::~OutputFile() { Discard(); }

bool OutputFile::Open(const std::string& path, std::string& error) {
  Discard();
  const auto fail = [&](const std::string& why) {
    error = why;
    return false;
  };
  if (path.empty()) return fail("expected a file name, got ''");
  auto s = std::make_unique<State>();
  s->path = path;
  int alias = -1;
  if (!ResolveLinks(path, s->target, alias, error)) return false;

  bool line_buffered = true;
  if (alias >= 0) {
    s->fd = fcntl(alias, F_DUPFD_CLOEXEC, 3);
    if (s->fd < 0) return fail("cannot write to " + Quoted(s->target) + ": " + Why());
  } else {
    struct stat st;
    const bool exists = lstat(s->target.c_str(), &st) == 0;
    if (!exists && errno != ENOENT) return fail("cannot write " + Quoted(s->target) + ": " + Why());
    if (exists && S_ISDIR(st.st_mode)) return fail(Quoted(s->target) + " is a folder");
    if (exists && S_ISBLK(st.st_mode)) return fail(Quoted(s->target) + " is a block device");
    if (exists && !S_ISREG(st.st_mode)) {
      // A character device, a FIFO or a socket: written as it is.
      s->fd = ::open(s->target.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
      if (s->fd < 0) return fail("cannot write to " + Quoted(s->target) + ": " + Why());
    } else {
      const fs::path dir = ParentOf(s->target);
      const std::string name = s->target.filename().string();
      RemoveLeftovers(dir, name, false);
      for (int n = 0; s->fd < 0; ++n) {
        s->temp = dir / (StagingPrefix(name) + std::to_string(getpid()) + "-" + std::to_string(n));
        // 0666 here: the kernel takes the umask off, as for any new file.
        s->fd = ::open(s->temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (s->fd < 0 && errno != EEXIST) {
          return fail("cannot create a file in " + Quoted(dir) + ": " + Why());
        }
      }
      if (exists && fchmod(s->fd, st.st_mode & 07777) != 0) {
        const std::string why = Why();
        ::close(s->fd);
        unlink(s->temp.c_str());
        return fail("cannot give the new " + Quoted(s->target) + " the old one's mode: " + why);
      }
      line_buffered = false;
    }
  }
  s->buffer = std::make_unique<FdBuffer>(s->fd, line_buffered);
  s->stream = std::make_unique<std::ostream>(s->buffer.get());
  state_ = std::move(s);
  return true;
}

std::ostream& OutputFile::stream() { return *state_->stream; }

bool OutputFile::direct() const { return state_ && state_->temp.empty(); }

bool OutputFile::Commit(std::string& error) {
  if (!state_) {
    error = "no file is open";
    return false;
  }
  State& s = *state_;
  bool ok = s.buffer->Flush();
  int why = s.buffer->error();
  if (ok && !s.temp.empty() && fsync(s.fd) != 0) {
    ok = false;
    why = errno;
  }
  if (::close(s.fd) != 0 && ok) {
    ok = false;
    why = errno;
  }
  s.fd = -1;
  if (!ok) {
    error = "cannot write " + Quoted(s.target) + ": " + std::strerror(why);
    Discard();
    return false;
  }
  if (!s.temp.empty()) {
    CrashPoint("before-rename");
    if (std::rename(s.temp.c_str(), s.target.c_str()) != 0) {
      error = "cannot rename " + Quoted(s.temp) + " to " + Quoted(s.target) + ": " + Why();
      Discard();
      return false;
    }
  }
  state_.reset();
  return true;
}

void OutputFile::Discard() {
  if (!state_) return;
  if (state_->fd >= 0) ::close(state_->fd);
  if (!state_->temp.empty()) unlink(state_->temp.c_str());
  state_.reset();
}

bool IsStandardOutput(const std::string& path) {
  fs::path resolved;
  int fd = -1;
  std::string error;
  return !path.empty() && ResolveLinks(path, resolved, fd, error) && fd == 1;
}

bool WriteOutputFile(const std::string& path, const std::string& text, std::string& error) {
  OutputFile file;
  if (!file.Open(path, error)) return false;
  file.stream() << text;
  return file.Commit(error);
}

// --- OutputFolder ----------------------------------------------------------------------------

OutputFolder::OutputFolder() = default;

OutputFolder::~OutputFolder() {
  if (!committed_ && !staging_.empty()) RemoveReportFolder(staging_);
}

const fs::path& OutputFolder::path() const { return staging_; }
const fs::path& OutputFolder::target() const { return target_; }

bool OutputFolder::Create(const std::string& out_dir, std::string& error) {
  fs::path out = fs::path(out_dir).lexically_normal();
  if (!out.has_filename()) out = out.parent_path();
  if (out.empty() || out.filename() == "." || out.filename() == "..") {
    error = "expected an output folder name, got '" + out_dir + "'";
    return false;
  }
  int alias = -1;
  if (!ResolveLinks(out, target_, alias, error)) return false;
  if (alias >= 0) {
    error = "expected an output folder, got " + Quoted(out);
    return false;
  }
  const fs::path parent = ParentOf(target_);
  const std::string name = target_.filename().string();
  std::error_code ec;
  if (!fs::is_directory(parent, ec)) {
    error = "the folder '" + parent.string() + "' that should hold '" + name + "' does not exist";
    return false;
  }
  struct stat st;
  if (lstat(target_.c_str(), &st) == 0) {
    if (!S_ISDIR(st.st_mode)) {
      error = Quoted(target_) + " exists and is not a folder";
      return false;
    }
    if (!IsReplaceable(target_)) {
      const std::vector<std::string> entries = Entries(target_);
      error = Quoted(target_) + " holds files that are not a liftplan report (" +
              Quoted(entries.front()) + (entries.size() > 1 ? " and more" : "") +
              "); expected a new folder name, an empty folder or an earlier report";
      return false;
    }
  } else if (errno != ENOENT) {
    error = "cannot look at " + Quoted(target_) + ": " + Why();
    return false;
  }

  RemoveLeftovers(parent, name, true);
  for (int n = 0;; ++n) {
    const fs::path p =
        parent / (StagingPrefix(name) + std::to_string(getpid()) + "-" + std::to_string(n));
    // 0777 here: the kernel takes the umask off, as for any new folder.
    if (mkdir(p.c_str(), 0777) == 0) {
      staging_ = p;
      break;
    }
    if (errno != EEXIST) {
      error = "cannot create a folder in " + Quoted(parent) + ": " + Why();
      return false;
    }
  }
  std::ofstream marker(staging_ / kReportMarker, std::ios::binary);
  marker << kReportMarkerText << "\nversion " << kVersion << "\n";
  marker.close();
  if (!marker) {
    error = "cannot write " + Quoted(staging_ / kReportMarker);
    RemoveReportFolder(staging_);
    staging_.clear();
    return false;
  }
  return true;
}

bool OutputFolder::Commit(std::string& error) {
  if (staging_.empty() || committed_) {
    error = "no folder is staged";
    return false;
  }
  CrashPoint("before-swap");
  // Nothing there yet: a rename that does not replace what another run may have put there since.
  if (renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_NOREPLACE) == 0) {
    committed_ = true;
    staging_.clear();
    return true;
  }
  if (errno == EINVAL) {
    // No RENAME_NOREPLACE here: rename replaces an empty folder only.
    if (std::rename(staging_.c_str(), target_.c_str()) == 0) {
      committed_ = true;
      staging_.clear();
      return true;
    }
    if (errno != ENOTEMPTY && errno != EEXIST) {
      error = "cannot rename " + Quoted(staging_) + " to " + Quoted(target_) + ": " + Why();
      return false;
    }
  } else if (errno != EEXIST) {
    error = "cannot rename " + Quoted(staging_) + " to " + Quoted(target_) + ": " + Why();
    return false;
  }

  // A folder is there: swap the two in one step; the staging name then holds the old one.
  if (renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
    if (!IsReplaceable(staging_)) {
      // It changed since Create looked at it: put it back.
      error = Quoted(target_) + " was replaced by a folder that is not a liftplan report while " +
              "the report was written";
      if (renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) != 0) {
        error += "; it is now " + Quoted(staging_) + " (" + Why() + ")";
        staging_.clear();  // not ours to remove
        return false;
      }
      error += "; it is left as it is";
      return false;
    }
    committed_ = true;
    CrashPoint("after-swap");
    RemoveReportFolder(staging_);
    staging_.clear();
    return true;
  }
  if (errno != EINVAL) {
    error = "cannot swap " + Quoted(staging_) + " into place as " + Quoted(target_) + ": " + Why();
    return false;
  }

  // No RENAME_EXCHANGE on this file system: move the old folder aside, then the new one in.
  if (!IsReplaceable(target_)) {
    error = Quoted(target_) + " was replaced by a folder that is not a liftplan report while the " +
            "report was written; it is left as it is";
    return false;
  }
  fs::path aside;
  for (int n = 0;; ++n) {
    aside = ParentOf(target_) / (StagingPrefix(target_.filename().string()) +
                                 std::to_string(getpid()) + "-" + std::to_string(n));
    struct stat st;
    if (lstat(aside.c_str(), &st) != 0) break;
  }
  if (std::rename(target_.c_str(), aside.c_str()) != 0) {
    error = "cannot move the old " + Quoted(target_) + " aside: " + Why();
    return false;
  }
  if (std::rename(staging_.c_str(), target_.c_str()) != 0) {
    error = "cannot rename " + Quoted(staging_) + " to " + Quoted(target_) + ": " + Why();
    std::rename(aside.c_str(), target_.c_str());
    return false;
  }
  committed_ = true;
  staging_.clear();
  CrashPoint("after-swap");
  RemoveReportFolder(aside);
  return true;
}

}  // namespace liftplan
