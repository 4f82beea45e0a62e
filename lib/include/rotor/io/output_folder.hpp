#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

namespace rotor {

// Receives consecutive pieces of a text file (OutputFolder::write_streamed).
using TextSink = std::function<void(std::string_view)>;

// The marker file in every folder rotor writes (DIR/<name>/.rotor-output) and its contents. Only
// a folder holding it, or an empty folder, is ever replaced: anything else at DIR/<name> is the
// user's, and is refused and left as it is.
inline constexpr std::string_view kOutputMarkerFile = ".rotor-output";
inline constexpr std::string_view kOutputMarkerText = "rotor output folder\n";

// A case's output folder DIR/<name>/, written all-or-nothing: files go into a hidden staging
// folder beside it, and commit() moves the staging folder into place in one atomic rename, so a
// reader (or a killed run) only ever sees the old complete folder or the new complete one.
// Without commit() the staging folder is removed.
//
// What may be replaced. DIR/<name> is replaced only when it is a folder rotor wrote (it holds
// the marker file above, a regular file with the marker text) or an empty folder. A file, a
// symbolic link, or a folder with other contents and no marker is refused with rotor::InputError
// (exit code 2: the command line asks to write over something that is not rotor's), checked by
// check_location() before any solving and again at commit() (another program may have put
// something there meanwhile); nothing is written or deleted then.
//
// Concurrent runs of one case into one DIR (commit). The state of DIR/<name> is read, then the
// staging folder is moved with renameat2: RENAME_NOREPLACE when DIR/<name> is absent,
// RENAME_EXCHANGE when it is a replaceable folder (the old folder then sits at the staging name
// and is removed, after checking it still is rotor's; if not, it is swapped back and refused).
// When another run changes DIR/<name> between the read and the rename, the rename fails
// (EEXIST, ENOENT) and the whole step is retried, so both runs succeed and the last one's folder
// stays. Before the rename every file and folder of the staging folder is fsync'ed, and DIR after
// it, so that after a power loss DIR/<name> is never a folder of empty or partial files.
//
// Staging folders are hidden, ".<name>.staging-<pid>-<start>-<token>": the process id, that
// process's start time (field 22 of /proc/<pid>/stat, clock ticks since boot) and 8 random hex
// digits. The next run for the same name removes a staging folder whose process is gone, or
// whose pid now belongs to a process that started at another time (a reused pid); a live run's
// folder is left alone. (A name with only a pid, from an older rotor, is removed when that pid is
// gone.)
//
// Signals. SIGINT, SIGTERM and SIGHUP remove the staging folders of the live OutputFolders
// before the process ends by the signal. The handler is async-signal-safe: the staging paths
// sit in a static table (written before the folder is created, cleared after it is gone), and
// the handler removes each tree with open/getdents64/unlinkat/close on a stack buffer only (no
// allocation, no stdio, no locks), then restores the default action and re-raises the signal,
// so the exit status still says which signal ended the process. It is installed only for a
// signal whose action is the default: a signal the process ignores (nohup) or handles itself
// keeps its handling. SIGKILL cannot be caught; its staging folder is left for the next run.
//
// Test hooks (tests/output_folder_test.cpp):
// - ROTOR_TEST_KILL_AT set to "write" (after each write()), "commit" (before the rename) or
//   "swapped" (after the swap, before the old folder is removed): the process raises
//   ROTOR_TEST_KILL_SIGNAL there ("KILL" when unset, or "TERM", "INT", "HUP"); if the signal
//   does not end it, it exits with code 125.
// - ROTOR_TEST_RIVAL_AT set to "rotor" or "user": once, in commit() between reading the state of
//   DIR/<name> and the rename, DIR/<name> is replaced by a rival folder holding rival.txt, as a
//   concurrent run ("rotor": with the marker) or another program ("user": without) would.
class OutputFolder {
 public:
  // Checks, writing nothing, that DIR/<name> can be written: `parent` (DIR) is not empty, is a
  // folder or can be created as one (its nearest existing ancestor is a folder the process may
  // write into), and DIR/<name> is absent or replaceable (see above). Throws rotor::InputError
  // for a location the command line got wrong, std::runtime_error for anything else. Commands
  // call it before solving, so a bad --out costs no computation.
  static void check_location(const std::filesystem::path& parent, const std::string& name);

  // `parent` is DIR (created if missing); `name` is the validated case name (a plain folder
  // name: throws std::runtime_error for anything that could lead outside `parent`). Makes the
  // checks of check_location() (same exceptions), creates the staging folder with the marker
  // file in it and removes stale staging folders of earlier runs.
  OutputFolder(const std::filesystem::path& parent, const std::string& name);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  // The folder to write into now (the staging folder).
  const std::filesystem::path& staging() const { return staging_; }
  // Where the files will be after commit().
  const std::filesystem::path& final_path() const { return final_; }

  // Writes `contents` to staging()/relative (creating subfolders); `relative` stays inside.
  // Throws std::runtime_error naming the file and the reason ("No space left on device").
  void write(const std::filesystem::path& relative, std::string_view contents) const;

  // Writes staging()/relative from pieces, for files too large to build in memory first
  // (response.csv of 1000 stations x 10000 speeds is ~2 GB): `produce` is called once with a
  // sink, and every call of the sink appends its text to the file. Same checks as write().
  void write_streamed(const std::filesystem::path& relative,
                      const std::function<void(const TextSink&)>& produce) const;

  // Syncs the staging folder to disk and moves it into place, replacing an earlier rotor folder.
  // Throws rotor::InputError when DIR/<name> has become something that is not rotor's,
  // std::runtime_error for an I/O failure.
  void commit();

 private:
  std::filesystem::path final_;
  std::filesystem::path staging_;
  int slot_ = -1;  // this folder's entry in the signal handler's table, -1 when none
  bool committed_ = false;
};

}  // namespace rotor
