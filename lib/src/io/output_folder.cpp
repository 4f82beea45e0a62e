#include "rotor/io/output_folder.hpp"

#include <dirent.h>  // getdents64, struct dirent64 (glibc >= 2.30)
#include <fcntl.h>   // open, openat, AT_FDCWD
#include <fmt/format.h>
#include <signal.h>  // sigaction, kill, raise
#include <stdio.h>   // renameat2, RENAME_EXCHANGE, RENAME_NOREPLACE (glibc >= 2.28)
#include <unistd.h>  // getpid, unlinkat, fsync, faccessat

#include <array>
#include <atomic>
#include <cassert>
#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <mutex>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "rotor/io/input_error.hpp"

namespace rotor {
namespace fs = std::filesystem;
namespace {

// The text of an errno value ("No space left on device"), thread-safe unlike strerror.
std::string reason(int error) { return std::error_code(error, std::generic_category()).message(); }

[[noreturn]] void refuse(const std::string& message) { throw InputError({}, message); }

// ---------------------------------------------------------------------------------------------
// Removing staging folders on SIGINT, SIGTERM, SIGHUP (the design is in output_folder.hpp).

constexpr std::size_t kStagingSlots = 16;  // live OutputFolders at once; more are not cleaned
constexpr std::size_t kPathBytes = 4096;   // PATH_MAX; a longer path is not cleaned either
constexpr int kRemoveDepth = 8;            // subfolder levels (rotor writes figures/, one)
constexpr std::array<int, 3> kCleanupSignals = {SIGINT, SIGTERM, SIGHUP};

struct StagingSlot {
  std::atomic<bool> claimed{false};  // owned by an OutputFolder
  std::atomic<bool> armed{false};    // `path` is complete: the handler removes it
  char path[kPathBytes] = {};
};
static_assert(std::atomic<bool>::is_always_lock_free, "read in a signal handler");
StagingSlot g_staging[kStagingSlots];

// Removes everything inside the open folder `folder`, with system calls only (no allocation:
// the buffer is on the stack), so that it can run in a signal handler.
void remove_contents_signal_safe(int folder, int depth) {
  alignas(alignof(struct dirent64)) char buffer[2048];
  // Removing entries while reading the folder may make getdents64 skip some: passes repeat
  // from the start until one removes nothing.
  for (bool removed = true; removed;) {
    removed = false;
    if (lseek(folder, 0, SEEK_SET) < 0) return;
    for (;;) {
      const ssize_t bytes = getdents64(folder, buffer, sizeof buffer);
      if (bytes <= 0) break;
      for (ssize_t at = 0; at < bytes;) {
        const auto* entry = reinterpret_cast<const struct dirent64*>(buffer + at);
        at += entry->d_reclen;
        const char* name = entry->d_name;
        if (name[0] == '.' && (name[1] == '\0' || (name[1] == '.' && name[2] == '\0'))) continue;
        if (unlinkat(folder, name, 0) == 0) {
          removed = true;
          continue;
        }
        if (errno != EISDIR || depth == 0) continue;
        const int sub = openat(folder, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
        if (sub < 0) continue;
        remove_contents_signal_safe(sub, depth - 1);
        close(sub);
        if (unlinkat(folder, name, AT_REMOVEDIR) == 0) removed = true;
      }
    }
  }
}

extern "C" void remove_staging_on_signal(int signal) {
  const int saved_errno = errno;
  for (StagingSlot& slot : g_staging) {
    if (!slot.armed.load(std::memory_order_acquire)) continue;
    const int folder = open(slot.path, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (folder < 0) continue;  // already moved into place, or removed
    remove_contents_signal_safe(folder, kRemoveDepth);
    close(folder);
    unlinkat(AT_FDCWD, slot.path, AT_REMOVEDIR);
  }
  // End the process by the same signal, as if there were no handler (the signal is blocked
  // while the handler runs: it is delivered, with the default action, when the handler returns).
  struct sigaction default_action = {};
  default_action.sa_handler = SIG_DFL;
  sigemptyset(&default_action.sa_mask);
  sigaction(signal, &default_action, nullptr);
  errno = saved_errno;
  raise(signal);
}

// Installs the handler, once per process, for each cleanup signal whose action is the default.
void install_signal_cleanup() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (const int signal : kCleanupSignals) {
      struct sigaction current = {};
      if (sigaction(signal, nullptr, &current) != 0) continue;
      if ((current.sa_flags & SA_SIGINFO) != 0 || current.sa_handler != SIG_DFL) continue;
      struct sigaction action = {};
      action.sa_handler = remove_staging_on_signal;
      sigemptyset(&action.sa_mask);
      for (const int other : kCleanupSignals) sigaddset(&action.sa_mask, other);
      sigaction(signal, &action, nullptr);
    }
  });
}

// Enters `path` in the handler's table; returns the slot, or -1 when the table is full or the
// path too long (that staging folder is then left for the next run, as after SIGKILL).
int arm_signal_cleanup(const fs::path& path) {
  const std::string text = path.string();
  if (text.size() >= kPathBytes) return -1;
  for (std::size_t k = 0; k < kStagingSlots; ++k) {
    bool expected = false;
    if (!g_staging[k].claimed.compare_exchange_strong(expected, true)) continue;
    std::memcpy(g_staging[k].path, text.c_str(), text.size() + 1);
    g_staging[k].armed.store(true, std::memory_order_release);
    return static_cast<int>(k);
  }
  return -1;
}

void disarm_signal_cleanup(int slot) {
  if (slot < 0) return;
  g_staging[slot].armed.store(false, std::memory_order_release);
  g_staging[slot].claimed.store(false, std::memory_order_release);
}

// ---------------------------------------------------------------------------------------------
// Test hooks (output_folder.hpp).

void kill_point(std::string_view point) {
  const char* wanted = std::getenv("ROTOR_TEST_KILL_AT");
  if (!wanted || point != wanted) return;
  const char* name = std::getenv("ROTOR_TEST_KILL_SIGNAL");
  const std::string_view signal_name = name ? name : "KILL";
  const int signal = signal_name == "TERM"  ? SIGTERM
                     : signal_name == "INT" ? SIGINT
                     : signal_name == "HUP" ? SIGHUP
                                            : SIGKILL;
  raise(signal);
  _exit(125);  // the signal is ignored: say so by an exit code no other path gives
}

// ---------------------------------------------------------------------------------------------
// Files.

// An open file descriptor, closed on destruction.
class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  int get() const { return fd_; }
  // Closes now; returns 0 or the errno of close().
  int close() {
    const int result = ::close(fd_);
    fd_ = -1;
    return result == 0 ? 0 : errno;
  }

 private:
  int fd_;
};

std::string cannot_write(const fs::path& path, int error) {
  return fmt::format("cannot write '{}': {}", path.string(), reason(error));
}

// Writes all of `text` to `fd`; returns 0 or the errno of the failure.
int write_all(int fd, std::string_view text) {
  const char* data = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t written = ::write(fd, data, left);
    if (written < 0 && errno == EINTR) continue;
    if (written < 0) return errno;
    if (written == 0) return EIO;
    data += written;
    left -= static_cast<std::size_t>(written);
  }
  return 0;
}

// Writes the file `path` (created, or truncated) from the pieces `produce` gives, collected in
// a 1 MB buffer; throws std::runtime_error naming the file and the reason.
void write_file(const fs::path& path, const std::function<void(const TextSink&)>& produce) {
  constexpr std::size_t kBufferBytes = 1 << 20;
  FileDescriptor file(
      ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_CLOEXEC, 0644));
  if (file.get() < 0) throw std::runtime_error(cannot_write(path, errno));
  std::string buffer;
  auto flush = [&](std::string_view text) {
    if (const int error = write_all(file.get(), text); error != 0)
      throw std::runtime_error(cannot_write(path, error));
  };
  produce([&](std::string_view piece) {
    if (buffer.size() + piece.size() <= kBufferBytes) {
      buffer.append(piece);
      return;
    }
    flush(buffer);
    buffer.clear();
    flush(piece);
  });
  flush(buffer);
  if (const int error = file.close(); error != 0)
    throw std::runtime_error(cannot_write(path, error));
}

// fsync of `path` (a file or a folder); throws naming it. EINVAL (a file system that cannot
// sync, or a folder that cannot be synced on it) is not a failure. A symbolic link is followed
// only when `follow` (DIR itself may be one: --out is then written through it).
void sync_path(const fs::path& path, bool folder, bool follow = false) {
  FileDescriptor fd(::open(
      path.c_str(), O_RDONLY | O_CLOEXEC | (follow ? 0 : O_NOFOLLOW) | (folder ? O_DIRECTORY : 0)));
  if (fd.get() < 0) throw std::runtime_error(cannot_write(path, errno));
  if (::fsync(fd.get()) != 0 && errno != EINVAL && errno != EROFS)
    throw std::runtime_error(cannot_write(path, errno));
}

// Syncs every file and folder under `folder`, then `folder` itself: whatever wrote them
// (write(), or figures written straight into staging()), they are on disk before the rename.
void sync_tree(const fs::path& folder) {
  std::error_code error;
  for (fs::recursive_directory_iterator it(folder, error), end; !error && it != end;
       it.increment(error)) {
    const fs::file_status status = it->symlink_status(error);
    if (error) break;
    if (fs::is_regular_file(status) || fs::is_directory(status))
      sync_path(it->path(), fs::is_directory(status));
  }
  if (error) throw std::runtime_error(cannot_write(folder, error.value()));
  sync_path(folder, true);
}

// ---------------------------------------------------------------------------------------------
// What may be replaced.

// True when `folder` holds rotor's marker (a regular file with the marker text), or is empty.
bool is_replaceable(const fs::path& folder) {
  std::error_code error;
  const fs::path marker = folder / kOutputMarkerFile;
  if (fs::is_regular_file(fs::symlink_status(marker, error))) {
    std::ifstream in(marker, std::ios::binary);
    std::string text(kOutputMarkerText.size() + 1, '\0');
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    text.resize(static_cast<std::size_t>(in.gcount()));
    if (text == kOutputMarkerText) return true;
  }
  return fs::is_empty(folder, error) && !error;
}

std::string not_rotors_folder(const fs::path& folder) {
  return fmt::format(
      "'{}' is a folder rotor did not write (it has no {} file), so it is left as it is; choose "
      "another --out or another name",
      folder.string(), kOutputMarkerFile);
}

enum class Existing { kAbsent, kReplaceable };

// What is at DIR/<name> now: nothing, or a folder that may be replaced; throws InputError for
// anything else (output_folder.hpp).
Existing inspect(const fs::path& folder) {
  std::error_code error;
  const fs::file_status status = fs::symlink_status(folder, error);
  if (status.type() == fs::file_type::not_found) return Existing::kAbsent;
  if (status.type() == fs::file_type::none)
    throw std::runtime_error(fmt::format("cannot read '{}': {}", folder.string(), error.message()));
  if (!fs::is_directory(status))
    refuse(fmt::format("'{}' exists and is not a folder; remove it or choose another --out",
                       folder.string()));
  if (!is_replaceable(folder)) refuse(not_rotors_folder(folder));
  return Existing::kReplaceable;
}

// The test hook ROTOR_TEST_RIVAL_AT: DIR/<name> becomes a rival folder.
void place_rival(const fs::path& folder, std::string_view kind) {
  std::error_code ignored;
  fs::remove_all(folder, ignored);
  fs::create_directory(folder, ignored);
  write_file(folder / "rival.txt", [](const TextSink& sink) { sink("rival\n"); });
  if (kind == "rotor")
    write_file(folder / kOutputMarkerFile, [](const TextSink& sink) { sink(kOutputMarkerText); });
}

// ---------------------------------------------------------------------------------------------
// Staging folders.

// Field 22 of /proc/<pid>/stat (`pid` may be "self"): the process's start time in clock ticks
// after boot; 0 when unknown (no such process, no /proc).
unsigned long long process_start_time(const std::string& pid) {
  std::ifstream in("/proc/" + pid + "/stat", std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t name_end = text.rfind(')');  // field 2, the command, may hold anything
  if (name_end == std::string::npos) return 0;
  std::istringstream fields(text.substr(name_end + 1));
  std::string field;
  for (int k = 3; k <= 22; ++k)
    if (!(fields >> field)) return 0;
  unsigned long long start = 0;
  std::from_chars(field.data(), field.data() + field.size(), start);
  return start;
}

std::string staging_prefix(const std::string& name) { return fmt::format(".{}.staging-", name); }

// This process's staging name for `name`: prefix, pid, start time, random token.
std::string new_staging_name(const std::string& name) {
  std::random_device random;
  return fmt::format("{}{}-{}-{:08x}", staging_prefix(name), static_cast<long>(getpid()),
                     process_start_time("self"), static_cast<unsigned>(random()));
}

// The process that made a staging folder, from the part of its name after the prefix:
// "<pid>-<start>-<token>", or "<pid>" (an older rotor).
struct StagingOwner {
  long pid = 0;
  std::optional<unsigned long long> start;
};

std::optional<StagingOwner> parse_owner(std::string_view text) {
  StagingOwner owner;
  const char* end = text.data() + text.size();
  auto [at, status] = std::from_chars(text.data(), end, owner.pid);
  if (status != std::errc() || owner.pid <= 0) return std::nullopt;
  if (at == end) return owner;
  if (*at != '-') return std::nullopt;
  unsigned long long start = 0;
  const auto [after_start, start_status] = std::from_chars(at + 1, end, start);
  if (start_status != std::errc() || after_start == end || *after_start != '-') return std::nullopt;
  owner.start = start;
  return owner;
}

// True when the process that made the staging folder is gone: no process has its pid, or the
// one that has it started at another time (the pid was reused).
bool is_stale(const StagingOwner& owner) {
  if (kill(static_cast<pid_t>(owner.pid), 0) != 0 && errno == ESRCH) return true;
  if (!owner.start) return false;  // an older rotor's name: a live pid may be its run
  const unsigned long long start = process_start_time(std::to_string(owner.pid));
  return start != 0 && start != *owner.start;
}

// Removes the staging folders for `name` that runs killed before they could clean up left.
void remove_stale_staging(const fs::path& parent, const std::string& name) {
  const std::string prefix = staging_prefix(name);
  std::error_code error;
  for (const fs::directory_entry& entry : fs::directory_iterator(parent, error)) {
    const std::string file = entry.path().filename().string();
    if (file.rfind(prefix, 0) != 0) continue;
    const std::optional<StagingOwner> owner =
        parse_owner(std::string_view(file).substr(prefix.size()));
    if (!owner || !is_stale(*owner)) continue;
    std::error_code ignored;
    if (!fs::is_directory(entry.symlink_status(ignored))) continue;
    fs::remove_all(entry.path(), ignored);
  }
}

// The guard of every constructor: `name` is one plain entry of `parent`, never a path that
// leads elsewhere (case names are validated where they are read; this guards other callers).
void check_plain_name(const fs::path& parent, const std::string& name) {
  if (name.empty() || name.front() == '.' || name.find('/') != std::string::npos ||
      name.find('\0') != std::string::npos)
    throw std::runtime_error(fmt::format(
        "refusing to write outside '{}': '{}' is not a plain folder name", parent.string(), name));
}

// Moves `from` to `to` unless `to` exists; false when it does (another run was faster).
bool move_no_replace(const fs::path& from, const fs::path& to) {
  if (renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_NOREPLACE) == 0) return true;
  int error = errno;
  if (error == EINVAL) {  // a file system without RENAME_NOREPLACE: rename() replaces only an
    if (::rename(from.c_str(), to.c_str()) == 0) return true;  // empty folder, else fails
    error = errno;
  }
  if (error == EEXIST || error == ENOTEMPTY) return false;
  throw std::runtime_error(fmt::format("cannot create '{}': {}", to.string(), reason(error)));
}

constexpr int kCommitAttempts = 100;

}  // namespace

void OutputFolder::check_location(const fs::path& parent, const std::string& name) {
  check_plain_name(parent, name);
  if (parent.empty()) refuse("--out is empty: give the folder to write into (default: out)");
  // DIR may not exist yet (it is created): its nearest existing ancestor must be a folder.
  fs::path existing = parent;
  std::error_code error;
  for (;;) {
    const fs::file_status status = fs::status(existing, error);  // follows symbolic links
    if (status.type() == fs::file_type::none)
      throw std::runtime_error(
          fmt::format("cannot read '{}': {}", existing.string(), error.message()));
    if (status.type() != fs::file_type::not_found) break;
    if (fs::exists(fs::symlink_status(existing, error)))
      refuse(fmt::format("--out '{}': '{}' is a broken symbolic link", parent.string(),
                         existing.string()));
    const fs::path up = existing.parent_path();
    existing = up.empty() ? fs::path(".") : up;
  }
  if (!fs::is_directory(existing)) {
    if (existing == parent) refuse(fmt::format("--out '{}' is not a folder", parent.string()));
    refuse(fmt::format("--out '{}': '{}' is not a folder", parent.string(), existing.string()));
  }
  if (faccessat(AT_FDCWD, existing.c_str(), W_OK | X_OK, AT_EACCESS) != 0)
    throw std::runtime_error(
        fmt::format("cannot write into '{}': {}", existing.string(), reason(errno)));
  if (existing == parent) inspect(parent / name);
}

OutputFolder::OutputFolder(const fs::path& parent, const std::string& name)
    : final_(parent / name) {
  check_location(parent, name);
  std::error_code error;
  fs::create_directories(parent, error);
  if (error)
    throw std::runtime_error(
        fmt::format("cannot create '{}': {}", parent.string(), error.message()));
  staging_ = parent / new_staging_name(name);
  install_signal_cleanup();
  // Entered in the handler's table before it exists, so that no moment leaves it behind.
  slot_ = arm_signal_cleanup(fs::absolute(staging_, error));
  try {
    remove_stale_staging(parent, name);
    if (!fs::create_directory(staging_, error) || error)
      throw std::runtime_error(fmt::format("cannot create '{}': {}", staging_.string(),
                                           error ? error.message() : reason(EEXIST)));
    write_file(staging_ / kOutputMarkerFile, [](const TextSink& sink) { sink(kOutputMarkerText); });
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(staging_, ignored);
    disarm_signal_cleanup(slot_);
    throw;
  }
}

OutputFolder::~OutputFolder() {
  std::error_code ignored;
  if (!committed_) fs::remove_all(staging_, ignored);
  disarm_signal_cleanup(slot_);
}

void OutputFolder::write(const fs::path& relative, std::string_view contents) const {
  write_streamed(relative, [contents](const TextSink& sink) { sink(contents); });
}

void OutputFolder::write_streamed(const fs::path& relative,
                                  const std::function<void(const TextSink&)>& produce) const {
  assert(relative.is_relative() && "files go inside the folder");
  for ([[maybe_unused]] const fs::path& part : relative)
    assert(part != ".." && "files go inside the folder");
  const fs::path path = staging_ / relative;
  std::error_code error;
  fs::create_directories(path.parent_path(), error);
  if (error)
    throw std::runtime_error(
        fmt::format("cannot create '{}': {}", path.parent_path().string(), error.message()));
  write_file(path, produce);
  kill_point("write");
}

void OutputFolder::commit() {
  kill_point("commit");
  sync_tree(staging_);
  const char* rival = std::getenv("ROTOR_TEST_RIVAL_AT");
  bool rival_pending = rival && *rival;
  // Another run may change DIR/<name> between inspect() and the rename: the rename then fails
  // and the step is retried with the new state (output_folder.hpp).
  for (int attempt = 0; attempt < kCommitAttempts && !committed_; ++attempt) {
    const Existing existing = inspect(final_);
    if (rival_pending) place_rival(final_, rival);
    rival_pending = false;
    if (existing == Existing::kAbsent) {
      committed_ = move_no_replace(staging_, final_);
      continue;
    }
    if (renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, final_.c_str(), RENAME_EXCHANGE) != 0) {
      if (errno == ENOENT) continue;  // removed meanwhile: now absent
      throw std::runtime_error(
          fmt::format("cannot replace '{}': {}", final_.string(), reason(errno)));
    }
    // The old folder is at the staging name now. If something else took its place after
    // inspect(), it is not ours to delete: swap it back.
    if (!is_replaceable(staging_)) {
      if (renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, final_.c_str(), RENAME_EXCHANGE) != 0)
        throw std::runtime_error(fmt::format("'{}' was replaced meanwhile and is now at '{}': {}",
                                             final_.string(), staging_.string(), reason(errno)));
      refuse(not_rotors_folder(final_));
    }
    committed_ = true;
    kill_point("swapped");
    std::error_code ignored;
    fs::remove_all(staging_, ignored);
  }
  if (!committed_)
    throw std::runtime_error(
        fmt::format("cannot create '{}': other runs kept changing it ({} attempts)",
                    final_.string(), kCommitAttempts));
  sync_path(final_.parent_path().empty() ? fs::path(".") : final_.parent_path(), true, true);
}

}  // namespace rotor
