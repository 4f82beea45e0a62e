#include "pdf_printer.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <thread>
#include <vector>

#include "rotor/io/input_error.hpp"

namespace rotor::cli {
namespace {

namespace fs = std::filesystem;

constexpr std::array<const char*, 4> kChromiumNames = {"chromium", "chromium-browser",
                                                       "google-chrome", "google-chrome-stable"};

bool is_executable_file(const fs::path& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(path.c_str(), X_OK) == 0;
}

// file:// URL of an absolute path: every byte but the unreserved characters of RFC 3986 and '/'
// percent-encoded, so a space, '#' or '%' in the output folder's name reaches the right file.
std::string file_url(const fs::path& path) {
  std::string url = "file://";
  for (const unsigned char c : path.string()) {
    const bool plain = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                       c == '-' || c == '.' || c == '_' || c == '~' || c == '/';
    url += plain ? std::string(1, static_cast<char>(c)) : fmt::format("%{:02X}", c);
  }
  return url;
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A fresh folder for Chromium's profile and log; removed when this goes out of scope.
class TemporaryFolder {
 public:
  TemporaryFolder() {
    std::random_device random;
    path_ = fs::temp_directory_path() /
            fmt::format("rotor-chromium-{}-{:08x}", ::getpid(), static_cast<unsigned>(random()));
    fs::create_directories(path_);
  }
  ~TemporaryFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// Runs `argv` in a process group of its own with stdout and stderr to `log`; returns its exit
// status, or -1 when it ran past `timeout` (the whole group, browser and helpers, is killed).
int run_bounded(const std::vector<std::string>& argv,
                const fs::path& log,
                std::chrono::seconds timeout) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(fmt::format("cannot start {}: fork failed", argv[0]));
  if (pid == 0) {
    ::setpgid(0, 0);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    const int null = ::open("/dev/null", O_RDONLY);
    if (fd >= 0) {
      ::dup2(fd, STDOUT_FILENO);
      ::dup2(fd, STDERR_FILENO);
    }
    if (null >= 0) ::dup2(null, STDIN_FILENO);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  ::setpgid(pid, pid);  // also here, so the group exists before any kill below
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    int status = 0;
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) {
      ::kill(-pid, SIGKILL);  // helpers the browser left behind
      return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
    if (done < 0 && errno != EINTR) return 127;
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(-pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

// The end of Chromium's log, for an error message.
std::string log_tail(const fs::path& log) {
  const std::string text = read_file(log);
  return text.size() <= 1500 ? text : text.substr(text.size() - 1500);
}

// Overwrites the literal string after every `key` ("/CreationDate (") up to its ')' with `value`
// character by character, over at most the string's own length, and zeros any digit beyond
// `value` (a time-zone suffix +01'00' becomes +00'00'): the file keeps its length.
void overwrite_strings(std::string& pdf, std::string_view key, std::string_view value) {
  for (std::size_t at = pdf.find(key); at != std::string::npos; at = pdf.find(key, at + 1)) {
    const std::size_t begin = at + key.size();
    const std::size_t end = pdf.find(')', begin);
    if (end == std::string::npos) return;
    for (std::size_t i = begin; i < end; ++i) {
      const std::size_t k = i - begin;
      if (k < value.size())
        pdf[i] = value[k];
      else if (pdf[i] >= '0' && pdf[i] <= '9')
        pdf[i] = '0';
    }
  }
}

}  // namespace

fs::path find_chromium() {
  if (const char* named = std::getenv("ROTOR_CHROMIUM"); named != nullptr && *named != '\0') {
    if (!is_executable_file(named))
      throw InputError({}, fmt::format("--pdf: ROTOR_CHROMIUM names '{}', which is not an "
                                       "executable file (it must be headless Chromium, which "
                                       "prints the PDF)",
                                       named));
    return named;
  }
  const char* path_variable = std::getenv("PATH");
  std::string_view dirs = path_variable != nullptr ? path_variable : "/usr/bin:/bin";
  for (const char* name : kChromiumNames) {
    std::string_view rest = dirs;
    while (true) {
      const std::size_t colon = rest.find(':');
      const std::string_view dir = rest.substr(0, colon);
      if (!dir.empty() && is_executable_file(fs::path(dir) / name)) return fs::path(dir) / name;
      if (colon == std::string_view::npos) break;
      rest.remove_prefix(colon + 1);
    }
  }
  throw InputError({}, fmt::format("--pdf: the PDF is printed by headless Chromium, and no "
                                   "'chromium' (nor chromium-browser, google-chrome, "
                                   "google-chrome-stable) is on PATH; install it (Debian: apt-get "
                                   "install chromium) or leave out --pdf"));
}

std::string normalize_pdf(std::string pdf) {
  overwrite_strings(pdf, "/CreationDate (", "D:19700101000000");
  overwrite_strings(pdf, "/ModDate (", "D:19700101000000");
  // /ID [<hex> <hex>]: every hex digit to '0'.
  for (std::size_t at = pdf.find("/ID ["); at != std::string::npos;
       at = pdf.find("/ID [", at + 1)) {
    const std::size_t end = pdf.find(']', at);
    if (end == std::string::npos) break;
    bool in_hex = false;
    for (std::size_t i = at + 5; i < end; ++i) {
      if (pdf[i] == '<')
        in_hex = true;
      else if (pdf[i] == '>')
        in_hex = false;
      else if (in_hex && pdf[i] != ' ')
        pdf[i] = '0';
    }
  }
  // Structure element ids of table header cells, "(node" + 8 digits + ")" from Chromium's DOM
  // node counter, which differs from run to run: renumbered 1, 2, ... by first appearance, with
  // the same digit count (a /Headers reference keeps naming the same cell).
  static constexpr std::string_view kNode = "(node";
  std::map<std::string, std::string, std::less<>> renumbered;
  for (std::size_t at = pdf.find(kNode); at != std::string::npos; at = pdf.find(kNode, at + 1)) {
    const std::size_t begin = at + kNode.size();
    const std::size_t end = pdf.find(')', begin);
    if (end == std::string::npos) break;
    const std::string id = pdf.substr(begin, end - begin);
    if (id.empty() || id.size() > 12 ||
        id.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos)
      continue;
    auto [it, inserted] = renumbered.try_emplace(id, "");
    if (inserted) {
      it->second = fmt::format("{:0{}}", renumbered.size(), id.size());
      if (it->second.size() != id.size()) it->second = id;  // more ids than digits: left as is
    }
    pdf.replace(begin, id.size(), it->second);
  }
  return pdf;
}

std::string print_pdf(const fs::path& chromium, const fs::path& html, int timeout_seconds) {
  const TemporaryFolder scratch;
  const fs::path log = scratch.path() / "chromium.log";
  const fs::path printed = scratch.path() / "report.pdf";
  const std::vector<std::string> argv = {
      chromium.string(),
      "--headless",
      "--no-sandbox",  // as root (CI containers) Chromium refuses to start with its sandbox
      "--disable-gpu",
      "--no-first-run",
      "--disable-background-networking",
      "--disable-component-update",
      "--disable-sync",
      "--disable-default-apps",
      "--no-pdf-header-footer",
      "--generate-pdf-document-outline",  // the PDF's bookmarks: the report's headings
      "--user-data-dir=" + (scratch.path() / "profile").string(),
      "--print-to-pdf=" + printed.string(),
      file_url(fs::absolute(html))};
  const int status = run_bounded(argv, log, std::chrono::seconds(timeout_seconds));
  if (status == -1)
    throw std::runtime_error(fmt::format("--pdf: {} did not print {} within {} s",
                                         chromium.string(), html.string(), timeout_seconds));
  if (status != 0 || !fs::exists(printed) || fs::file_size(printed) == 0)
    throw std::runtime_error(fmt::format("--pdf: {} failed to print {} (exit status {}): {}",
                                         chromium.string(), html.string(), status, log_tail(log)));
  return normalize_pdf(read_file(printed));
}

}  // namespace rotor::cli
