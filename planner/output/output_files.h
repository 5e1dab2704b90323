// Files and folders the command line writes (`simulate --csv`, `solve --write-expect`,
// `report --out`, `sweep --report`): whole or not at all, and never at the cost of anything that
// is not ours.
//
// Temporary names. A file or folder is staged beside its destination NAME as
// `.NAME.liftplan-PID-N` (PID the writing process, N counting up from 0 until the name is free).
// A run that is killed leaves its staging entry behind; the next run that writes NAME removes
// every such entry whose process is no longer running (kill(PID, 0) fails with ESRCH). Folders
// are removed only when they hold the report marker or nothing at all.
//
// Test hook. The environment variable LIFTPLAN_TEST_CRASH_AT makes the process end at once
// (_exit(kCrashExitCode), no clean-up, as if it were killed there) at one point of a commit:
//   before-rename  OutputFile: the temporary file is whole, not yet renamed over the destination
//   before-swap    OutputFolder: the staging folder is whole, not yet swapped into place
//   after-swap     OutputFolder: swapped into place, the replaced folder not yet removed
// The tests use it to show that a kill at any of these points leaves the destination whole.
#pragma once

#include <filesystem>
#include <memory>
#include <ostream>
#include <string>

namespace liftplan {

// The exit status of a process ended by LIFTPLAN_TEST_CRASH_AT.
inline constexpr int kCrashExitCode = 86;

// The file that marks a folder as a liftplan report: `report --out` replaces only a folder that
// holds it (or an empty one). Its first line is kReportMarkerText, its second the version.
inline constexpr const char* kReportMarker = ".liftplan-report";
inline constexpr const char* kReportMarkerText = "liftplan report";

// One output file, written in full before anything is at its path.
// - A new name or a regular file: the data goes to a temporary file beside it, renamed over the
//   path by Commit. Runs writing one path at the same time each rename a whole file of their
//   own: the last to commit wins. A new file gets mode 0666 less the umask; a replaced file
//   keeps its permission bits.
// - A symbolic link is followed to its final target (which need not exist yet), and that target
//   is replaced as above: the link stays a link.
// - /dev/stdout, /dev/stderr, /dev/fd/N and /proc/self/fd/N write to that descriptor itself; a
//   character device or a FIFO is opened and written. Both get the data as it comes, a line at a
//   time; what was written stays written if the run fails.
// - A folder or a block device is refused.
class OutputFile {
 public:
  OutputFile();
  ~OutputFile();  // an uncommitted file is discarded
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  // Opens `path` for writing. False, with `error` (what could not be done and why), when it
  // cannot be written; nothing is created then.
  bool Open(const std::string& path, std::string& error);
  // Where the data goes; valid between Open and Commit or Discard.
  std::ostream& stream();
  // True when the data goes straight to a descriptor, device or FIFO (no temporary file).
  bool direct() const;
  // Writes out what is buffered, then renames the temporary file over the path. False, with
  // `error`, when a write failed: the path is then as it was before Open.
  bool Commit(std::string& error);
  // Drops the temporary file; the path is as it was before Open.
  void Discard();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// True when `path` (links followed) is this process's standard output: /dev/stdout, /dev/fd/1,
// /proc/self/fd/1 or a link to one of them.
bool IsStandardOutput(const std::string& path);

// `text` written to `path` as OutputFile writes it.
bool WriteOutputFile(const std::string& path, const std::string& text, std::string& error);

// One output folder (a report), filled in a staging folder and swapped into place whole.
class OutputFolder {
 public:
  OutputFolder();
  ~OutputFolder();  // an uncommitted staging folder is removed
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  // Checks `out_dir` (a symbolic link is followed): its parent must be a folder, and it must be
  // absent, an empty folder or a folder holding the report marker; anything else is refused
  // with `error` and nothing is created. Then removes the leftovers of killed runs beside it and
  // creates the staging folder (mode 0777 less the umask) with the marker in it.
  bool Create(const std::string& out_dir, std::string& error);
  // The staging folder to write the files into.
  const std::filesystem::path& path() const;
  // The destination, links resolved.
  const std::filesystem::path& target() const;
  // Swaps the staging folder into place in one step (renameat2 RENAME_EXCHANGE; RENAME_NOREPLACE
  // when nothing is there yet) and removes the folder it replaced. A kill at any point leaves
  // the destination either the old folder or the new one, whole. On a file system without
  // RENAME_EXCHANGE the old folder is moved aside first, and a kill between the two renames
  // leaves the destination absent (the old folder kept in its staging name). False, with
  // `error`, when the swap cannot be done; the destination is then as it was.
  bool Commit(std::string& error);

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

}  // namespace liftplan
