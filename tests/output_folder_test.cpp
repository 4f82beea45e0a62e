// The output folder (lib/include/rotor/io/output_folder.hpp) is all-or-nothing: whatever kills a
// run, DIR/<name>/ is the old complete folder, the new complete one, or absent when there was
// none; nothing is written outside DIR/<name>/ and its hidden staging folders, and the staging
// folders a killed run leaves are cleared by the next one (or by the run itself on SIGINT,
// SIGTERM, SIGHUP). Only a folder rotor wrote (or an empty one) is replaced; anything else, and
// an unusable --out, is refused with exit code 2 before any solving.
#include "rotor/io/output_folder.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "support/subprocess.hpp"

namespace rotor {
namespace {

namespace fs = std::filesystem;
using rotor::testing::Process;
using rotor::testing::read_text;
using rotor::testing::run_program;
using rotor::testing::write_text;

// A damped two-section shaft (SI) whose sweep has `points` speeds; `title` tells runs apart in
// summary.json.
std::string case_text(const std::string& title, int points) {
  return "[case]\nname = \"k\"\nunits = \"SI\"\ntitle = \"" + title +
         "\"\n\n"
         "[[material]]\nname = \"steel\"\nE = 2.1e11\ndensity = 7850\n\n"
         "[[section]]\nlength = 0.6\nod = 0.05\n\n[[section]]\nlength = 0.6\nod = 0.05\n\n"
         "[[bearing]]\nnode = 1\nk = 1e7\nc = 1e3\n\n[[bearing]]\nnode = 3\nk = 1e7\nc = 1e3\n\n"
         "[[unbalance]]\nnode = 2\namount = 1e-4\n\n"
         "[sweep]\nfrom = 100\nto = 20000\npoints = " +
         std::to_string(points) + "\n";
}

// A scratch folder per test, removed afterwards.
class OutputFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = fs::path(::testing::TempDir()) /
            (std::string("output_folder_") + info->name() + "_" + std::to_string(getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    out_ = root_ / "out";
  }
  void TearDown() override { fs::remove_all(root_); }

  // Writes a case file with `title` and runs `rotor run` on it, with `environment` added.
  int run(const std::string& title,
          const std::vector<std::string>& environment = {},
          int points = 50) {
    const fs::path file = root_ / "k.toml";
    write_text(file, case_text(title, points));
    return run_program(ROTOR_EXECUTABLE, {"run", file.string(), "--out", out_.string(), "-q"},
                       environment, (root_ / "log.txt").string());
  }

  // What the last runs printed (stdout and stderr); cleared by each call.
  std::string log() const {
    const std::string text = read_text((root_ / "log.txt").string());
    fs::remove(root_ / "log.txt");
    return text;
  }

  // The names in DIR not starting with '.' (what a reader of DIR sees).
  std::vector<std::string> visible() const {
    std::vector<std::string> names;
    if (!fs::exists(out_)) return names;
    for (const auto& entry : fs::directory_iterator(out_)) {
      const std::string name = entry.path().filename().string();
      if (name.front() != '.') names.push_back(name);
    }
    return names;
  }
  std::vector<std::string> staging() const {
    std::vector<std::string> names;
    if (!fs::exists(out_)) return names;
    for (const auto& entry : fs::directory_iterator(out_)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind(".k.staging-", 0) == 0) names.push_back(name);
    }
    return names;
  }
  // "" when DIR/k is absent, else its title; fails the test unless the folder is complete:
  // summary.json ends its JSON object and response.csv has its header plus one row per
  // (speed, station).
  std::string complete_folder_title(int points) const {
    const fs::path folder = out_ / "k";
    if (!fs::exists(folder)) return "";
    const std::string summary = read_text((folder / "summary.json").string());
    const std::string csv = read_text((folder / "response.csv").string());
    EXPECT_EQ(summary.substr(summary.size() < 2 ? 0 : summary.size() - 2), "}\n");
    EXPECT_EQ(static_cast<long>(std::count(csv.begin(), csv.end(), '\n')), 1 + 3L * points);
    const std::size_t at = summary.find("\"title\": \"");
    if (at == std::string::npos) return "?";
    const std::size_t from = at + 10;
    return summary.substr(from, summary.find('"', from) - from);
  }

  fs::path root_, out_;
};

bool killed(int status) { return WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL; }
bool exited(int status, int code) { return WIFEXITED(status) && WEXITSTATUS(status) == code; }

// Field 22 of /proc/self/stat: this process's start time in clock ticks after boot.
unsigned long long own_start_time() {
  std::ifstream in("/proc/self/stat");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::istringstream fields(text.substr(text.rfind(')') + 1));
  std::string field;
  for (int k = 3; k <= 22; ++k) fields >> field;
  return std::stoull(field);
}

TEST_F(OutputFolderTest, AnUninterruptedRunLeavesOnlyTheFolder) {
  ASSERT_EQ(run("old"), 0) << read_text((root_ / "log.txt").string());
  EXPECT_EQ(complete_folder_title(50), "old");
  EXPECT_EQ(visible(), std::vector<std::string>{"k"});
  EXPECT_TRUE(staging().empty());
}

// Killed at each step of replacing an earlier folder: before the swap the old folder is intact,
// after it the new one is complete; the only other trace is a hidden staging folder.
TEST_F(OutputFolderTest, AKilledRunLeavesTheOldOrTheNewCompleteFolder) {
  ASSERT_EQ(run("old"), 0);
  for (const char* point : {"write", "commit"}) {
    EXPECT_TRUE(killed(run("new", {std::string("ROTOR_TEST_KILL_AT=") + point}))) << point;
    EXPECT_EQ(complete_folder_title(50), "old") << point;
    EXPECT_EQ(visible(), std::vector<std::string>{"k"}) << point;
  }
  EXPECT_TRUE(killed(run("new", {"ROTOR_TEST_KILL_AT=swapped"})));
  EXPECT_EQ(complete_folder_title(50), "new");
  EXPECT_EQ(visible(), std::vector<std::string>{"k"});
  EXPECT_FALSE(staging().empty());  // the old folder, under the dead run's staging name
}

TEST_F(OutputFolderTest, AKilledFirstRunLeavesNoFolder) {
  for (const char* point : {"write", "commit"}) {
    EXPECT_TRUE(killed(run("new", {std::string("ROTOR_TEST_KILL_AT=") + point}))) << point;
    EXPECT_EQ(complete_folder_title(50), "") << point;
    EXPECT_TRUE(visible().empty()) << point;
  }
}

// The staging folder a killed run leaves is removed by the next run of the same case.
TEST_F(OutputFolderTest, TheNextRunClearsStaleStagingFolders) {
  ASSERT_EQ(run("old"), 0);
  EXPECT_TRUE(killed(run("new", {"ROTOR_TEST_KILL_AT=write"})));
  const std::vector<std::string> first = staging();
  ASSERT_EQ(first.size(), 1u);
  EXPECT_TRUE(killed(run("new", {"ROTOR_TEST_KILL_AT=swapped"})));
  const std::vector<std::string> second = staging();  // the first one is gone, this run's stays
  ASSERT_EQ(second.size(), 1u);
  EXPECT_NE(second, first);
  ASSERT_EQ(run("newest"), 0);
  EXPECT_TRUE(staging().empty());
  EXPECT_EQ(complete_folder_title(50), "newest");
}

// A real SIGKILL at arbitrary moments of a longer run (no timing is asserted: whatever the
// moment, the folder is the old complete one or the new complete one).
TEST_F(OutputFolderTest, SigkillAtAnyMomentKeepsAFolderComplete) {
  constexpr int kPoints = 20000;
  ASSERT_EQ(run("old", {}, kPoints), 0);
  write_text((root_ / "k.toml").string(), case_text("new", kPoints));
  for (int delay_ms : {0, 5, 20, 50, 100, 200}) {
    Process p(ROTOR_EXECUTABLE, {"run", (root_ / "k.toml").string(), "--out", out_.string(), "-q"},
              {}, (root_ / "log.txt").string());
    ASSERT_TRUE(p.started());
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    p.kill_now();
    p.wait();
    const std::string title = complete_folder_title(kPoints);
    EXPECT_TRUE(title == "old" || title == "new") << delay_ms << " ms: '" << title << "'";
    EXPECT_EQ(visible(), std::vector<std::string>{"k"}) << delay_ms << " ms";
  }
}

TEST_F(OutputFolderTest, RefusesNamesThatLeadOutsideTheParent) {
  for (const char* name : {"../x", "/tmp/x", "a/b", "..", ".", ".hidden", ""})
    EXPECT_THROW(OutputFolder(out_, name), std::runtime_error) << name;
  EXPECT_FALSE(fs::exists(root_ / "x"));
}

// Only an earlier output folder is replaced; a file or a symbolic link of that name is refused
// and left untouched, and so is the folder a link points to.
TEST_F(OutputFolderTest, NeverReplacesAFileOrALink) {
  fs::create_directories(out_);
  write_text((out_ / "k").string(), "precious");
  EXPECT_THROW(OutputFolder(out_, "k"), std::runtime_error);
  EXPECT_EQ(read_text((out_ / "k").string()), "precious");
  fs::remove(out_ / "k");
  fs::create_directories(root_ / "elsewhere");
  write_text((root_ / "elsewhere" / "keep.txt").string(), "keep");
  fs::create_directory_symlink(root_ / "elsewhere", out_ / "k");
  log();
  const int status = run("new");
  EXPECT_TRUE(exited(status, 2)) << status;  // the command line asks for something not rotor's
  EXPECT_EQ(log(), "rotor: error: '" + (out_ / "k").string() +
                       "' exists and is not a folder; remove it or choose another --out\n");
  EXPECT_TRUE(fs::is_symlink(out_ / "k"));
  EXPECT_EQ(read_text((root_ / "elsewhere" / "keep.txt").string()), "keep");
  EXPECT_FALSE(fs::exists(root_ / "elsewhere" / "summary.json"));
}

TEST_F(OutputFolderTest, WritesOnlyInsideItsFolder) {
  {
    OutputFolder folder(out_, "k");
    folder.write("a.txt", "a");
    folder.write("sub/b.txt", "b");
    folder.commit();
  }
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(root_))
    if (entry.is_regular_file()) files.push_back(fs::relative(entry.path(), root_));
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files,
            (std::vector<fs::path>{"out/k/.rotor-output", "out/k/a.txt", "out/k/sub/b.txt"}));
  EXPECT_EQ(read_text((out_ / "k" / ".rotor-output").string()), "rotor output folder\n");
}

// An --out that is a symbolic link to a folder is written through (the link is DIR, not
// DIR/<name>), including the sync of DIR after the rename.
TEST_F(OutputFolderTest, WritesThroughAnOutThatIsALinkToAFolder) {
  fs::create_directories(root_ / "real");
  fs::create_directory_symlink(root_ / "real", out_);
  ASSERT_EQ(run("new"), 0) << log();
  EXPECT_TRUE(fs::is_symlink(out_));
  EXPECT_TRUE(fs::exists(root_ / "real" / "k" / "summary.json"));
  EXPECT_EQ(complete_folder_title(50), "new");
}

// Item 2 of the reliability issue: a folder of the case's name that rotor did not write (no
// marker file) is the user's: refused with exit code 2 before any solving, nothing deleted or
// written (before the fix it was replaced and deleted, exit 0). A marker with other contents is
// no marker.
TEST_F(OutputFolderTest, RefusesAFolderItDidNotWrite) {
  for (const char* marker : {"", "something else\n"}) {
    fs::remove_all(out_);
    fs::create_directories(out_ / "k");
    write_text((out_ / "k" / "notes.txt").string(), "mine");
    if (*marker) write_text((out_ / "k" / ".rotor-output").string(), marker);
    log();
    EXPECT_TRUE(exited(run("new"), 2)) << marker;
    EXPECT_EQ(log(), "rotor: error: '" + (out_ / "k").string() +
                         "' is a folder rotor did not write (it has no .rotor-output file), so it "
                         "is left as it is; choose another --out or another name\n")
        << marker;
    EXPECT_EQ(read_text((out_ / "k" / "notes.txt").string()), "mine") << marker;
    EXPECT_FALSE(fs::exists(out_ / "k" / "summary.json")) << marker;
    EXPECT_TRUE(staging().empty()) << marker;
  }
}

// An empty folder of the case's name holds nothing to lose: it is replaced (docs: README).
TEST_F(OutputFolderTest, ReplacesAnEmptyFolder) {
  fs::create_directories(out_ / "k");
  ASSERT_EQ(run("new"), 0) << log();
  EXPECT_EQ(complete_folder_title(50), "new");
  EXPECT_TRUE(staging().empty());
}

// Item 16: --out "" and an --out that is a file (or lies below one) are bad command lines,
// exit code 2, found before solving: the case below has 1 000 000 speeds, so a check after the
// solve would take seconds and fail with exit code 1 (the catalogue has the `run` entries;
// these are `plot`, `report` of a case and `report` of a definition).
TEST_F(OutputFolderTest, ChecksTheOutputLocationBeforeSolving) {
  const fs::path file = root_ / "k.toml";
  write_text(file.string(), case_text("new", 1000000));
  const std::string thesis = std::string(ROTOR_SOURCE_DIR) + "/cases/thesis";
  struct Attempt {
    std::vector<std::string> arguments;
    std::string message;
  };
  const std::string f = file.string();
  const std::vector<Attempt> attempts = {
      {{"plot", f, "--out", ""}, "--out is empty: give the folder to write into (default: out)"},
      {{"report", f, "--out", f}, "--out '" + f + "' is not a folder"},
      {{"plot", f, "--out", f + "/sub"}, "--out '" + f + "/sub': '" + f + "' is not a folder"},
      {{"report", thesis, "--out", f}, "--out '" + f + "' is not a folder"},
  };
  log();
  for (const Attempt& a : attempts) {
    EXPECT_TRUE(
        exited(run_program(ROTOR_EXECUTABLE, a.arguments, {}, (root_ / "log.txt").string()), 2))
        << a.arguments[0];
    EXPECT_EQ(log(), "rotor: error: " + a.message + "\n") << a.arguments[0];
  }
  EXPECT_FALSE(fs::exists(out_));
}

// Item 15: a concurrent run of the same case that puts DIR/k in place between this run's check
// and its rename (the test hook does it, deterministically) no longer makes this run fail with
// "Directory not empty": the rename is retried as a swap, and this run's folder stays.
TEST_F(OutputFolderTest, ARivalRunPlacingTheFolderFirstIsReplaced) {
  for (bool earlier : {false, true}) {
    fs::remove_all(out_);
    if (earlier) {
      ASSERT_EQ(run("old"), 0);
    }
    log();
    EXPECT_EQ(run("new", {"ROTOR_TEST_RIVAL_AT=rotor"}), 0) << log();
    EXPECT_EQ(complete_folder_title(50), "new") << earlier;
    EXPECT_FALSE(fs::exists(out_ / "k" / "rival.txt")) << earlier;
    EXPECT_EQ(visible(), std::vector<std::string>{"k"}) << earlier;
    EXPECT_TRUE(staging().empty()) << earlier;
  }
}

// The check is made again at commit: a folder that is not rotor's appearing there meanwhile (in
// place of nothing, or of the earlier rotor folder) is refused and kept as it is.
TEST_F(OutputFolderTest, AForeignFolderAppearingBeforeTheRenameIsKept) {
  for (bool earlier : {false, true}) {
    fs::remove_all(out_);
    if (earlier) {
      ASSERT_EQ(run("old"), 0);
    }
    log();
    EXPECT_TRUE(exited(run("new", {"ROTOR_TEST_RIVAL_AT=user"}), 2)) << earlier;
    EXPECT_EQ(log(), "rotor: error: '" + (out_ / "k").string() +
                         "' is a folder rotor did not write (it has no .rotor-output file), so it "
                         "is left as it is; choose another --out or another name\n")
        << earlier;
    EXPECT_EQ(read_text((out_ / "k" / "rival.txt").string()), "rival\n") << earlier;
    EXPECT_FALSE(fs::exists(out_ / "k" / "summary.json")) << earlier;
    EXPECT_TRUE(staging().empty()) << earlier;
  }
}

// Item 20: SIGTERM, SIGINT and SIGHUP while the staging folder is being written remove it, keep
// the earlier folder, and still end the process by that signal (before the fix the staging
// folder stayed until the next run).
TEST_F(OutputFolderTest, SignalsRemoveTheStagingFolder) {
  ASSERT_EQ(run("old"), 0);
  for (const auto& [name, number] : std::vector<std::pair<std::string, int>>{
           {"TERM", SIGTERM}, {"INT", SIGINT}, {"HUP", SIGHUP}}) {
    const int status = run("new", {"ROTOR_TEST_KILL_AT=write", "ROTOR_TEST_KILL_SIGNAL=" + name});
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == number) << name << " " << status;
    EXPECT_TRUE(staging().empty()) << name;
    EXPECT_EQ(complete_folder_title(50), "old") << name;
  }
}

// Item 20: a staging folder whose pid now belongs to another, live process (here the test's own
// pid, with another start time) is stale and removed; one of a live run (right pid and start
// time) is left alone. Before the fix the first was kept forever.
TEST_F(OutputFolderTest, AStagingFolderOfAReusedPidIsRemoved) {
  fs::create_directories(out_);
  const std::string pid = std::to_string(getpid());
  const std::string start = std::to_string(own_start_time());
  const fs::path reused = out_ / (".k.staging-" + pid + "-" + start + "1-0123abcd");
  const fs::path live = out_ / (".k.staging-" + pid + "-" + start + "-0123abcd");
  for (const fs::path& p : {reused, live}) {
    fs::create_directories(p);
    write_text((p / "response.csv").string(), "partial");
  }
  ASSERT_EQ(run("new"), 0) << log();
  EXPECT_FALSE(fs::exists(reused));
  EXPECT_TRUE(fs::exists(live / "response.csv"));
}

// Item 23: a write error says why. The file size limit (ulimit -f, SIGXFSZ ignored) makes the
// write of response.csv fail with EFBIG as a full disk fails with ENOSPC: the message has the
// reason, the earlier folder is intact and no staging folder is left.
TEST_F(OutputFolderTest, AWriteErrorSaysWhy) {
  ASSERT_EQ(run("old"), 0);
  const fs::path file = root_ / "k.toml";
  write_text(file.string(), case_text("new", 50));
  log();
  const int status =
      run_program("/bin/sh",
                  {"-c", "ulimit -f 8; trap '' XFSZ; exec \"$0\" \"$@\"", ROTOR_EXECUTABLE, "run",
                   file.string(), "--out", out_.string(), "-q"},
                  {}, (root_ / "log.txt").string());
  EXPECT_TRUE(exited(status, 1)) << status;
  const std::string message = log();
  EXPECT_EQ(message.rfind("rotor: error: cannot write '", 0), 0u) << message;
  EXPECT_NE(message.find("/response.csv': File too large\n"), std::string::npos) << message;
  EXPECT_EQ(complete_folder_title(50), "old");
  EXPECT_TRUE(staging().empty());
}

// Power loss cannot leave a renamed folder with empty files: every file of the new folder, and the
// staging folder itself, is fsynced before the rename that puts it in place, and --out after it
// (the calls recorded by a preload library, tests/support/syscall_recorder.c).
TEST_F(OutputFolderTest, EverythingIsSyncedBeforeTheRename) {
  const std::string calls = (root_ / "calls.txt").string();
  ASSERT_TRUE(exited(
      run("synced", {std::string("LD_PRELOAD=") + ROTOR_SYSCALL_RECORDER,
                     "ROTOR_TEST_SYSCALL_LOG=" + calls, "ASAN_OPTIONS=verify_asan_link_order=0"}),
      0))
      << log();
  std::vector<std::string> lines;
  std::istringstream in(read_text(calls));
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::size_t rename = lines.size();
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (lines[i].rfind("rename ", 0) == 0 && lines[i].find(".k.staging-") != std::string::npos) {
      rename = i;
      break;
    }
  ASSERT_LT(rename, lines.size()) << "no rename of the staging folder recorded";
  const std::string staging = lines[rename].substr(7, lines[rename].find(' ', 7) - 7);
  auto synced_before_rename = [&](const std::string& path) {
    for (std::size_t i = 0; i < rename; ++i)
      if (lines[i] == "fsync " + path) return true;
    return false;
  };
  for (const char* name : {"response.csv", "summary.json", ".rotor-output"})
    EXPECT_TRUE(synced_before_rename(staging + "/" + name)) << name;
  EXPECT_TRUE(synced_before_rename(staging));
  bool parent_after = false;
  for (std::size_t i = rename + 1; i < lines.size(); ++i)
    parent_after = parent_after || lines[i] == "fsync " + fs::canonical(out_).string();
  EXPECT_TRUE(parent_after);
}

}  // namespace
}  // namespace rotor
