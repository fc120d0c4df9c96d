// The reliability suite (CTest label "reliability"): the runner as a hostile world treats it.
// Runs killed with SIGKILL and SIGINT at random moments, a full disk, four concurrent runs on one
// output folder and hostile paths. After each, every result folder must be the complete old one
// or the complete new one, byte for byte, and the next run must leave nothing behind.
//
// Old and new differ: variant A is the default suite, variant B the same with the hexapod 0.3 mm
// lower (every table changes), so a folder can be told to be A's or B's. Runs are deterministic
// (record.json but for its command line and working folder, PNGs and SVGs included), so a
// complete folder equals its reference run exactly.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "common/files.h"
#include "common/process.h"
#include "sim/app/runner.h"
#include "sim/report/record.h"
#include "tests/sim/app/run_command.h"

namespace hexbench::sim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const fs::path kSource = HEXBENCH_SOURCE_DIR;
constexpr const char* kStaging = ".staging.";

// Every result folder of an output folder: name → file → bytes (the marker included), except the
// two parts of record.json that name how this run was started (its command line, with its own
// --out, and its working folder), which differ between a run and its reference by design.
using Snapshot = std::map<std::string, std::map<std::string, std::string>>;

std::string withoutInvocation(const std::string& record) {
  hexbench::sim::Json json = hexbench::sim::Json::parse(record, nullptr, false);
  if (json.is_discarded() || !json.is_object()) return record;  // a torn file stays as it is, and differs
  json.erase("command_line");
  json.erase("working_directory");
  return hexbench::sim::recordText(json);
}

Snapshot snapshot(const fs::path& out) {
  Snapshot s;
  for (const auto& entry : fs::directory_iterator(out)) {
    const std::string name = entry.path().filename().string();
    if (name[0] == '.' || !entry.is_directory()) continue;
    for (const auto& file : fs::directory_iterator(entry.path()))
      s[name][file.path().filename().string()] = file.path().filename() == "record.json"
                                                     ? withoutInvocation(readFile(file.path().string()).value_or("<unreadable>"))
                                                     : readFile(file.path().string()).value_or("<unreadable>");
  }
  return s;
}

class Reliability : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hexbench_reliability_" + std::to_string(getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Variants A and B of the default suite (see the top of the file); returns their folders.
  void makeVariants() {
    for (const char* variant : {"A", "B"}) {
      fs::create_directories(dir_ / variant);
      for (const auto& entry : fs::directory_iterator(kSource / "scenarios"))
        if (entry.is_regular_file()) fs::copy_file(entry.path(), dir_ / variant / entry.path().filename());
    }
    // The Monte Carlo study with 20 of its 200 samples: the kills need a run of every kind, not
    // the study's statistics, and 24 whole runs of the suite must fit the test's time under a
    // sanitizer.
    for (const char* variant : {"A", "B"}) {
      std::string study = readFile((dir_ / variant / "monte_carlo.yaml").string()).value();
      const std::size_t samples = study.find("  samples: 200\n");
      ASSERT_NE(samples, std::string::npos);
      study.replace(samples, 15, "  samples: 20\n");
      writeFileAtomically((dir_ / variant / "monte_carlo.yaml").string(), study);
    }
    std::string hexapod = readFile((dir_ / "B" / "hexapod.yaml").string()).value();
    const std::size_t at = hexapod.find("    value: 541.3\n");
    ASSERT_NE(at, std::string::npos);
    hexapod.replace(at, 16, "    value: 541.0");
    writeFileAtomically((dir_ / "B" / "hexapod.yaml").string(), hexapod);
    names_.clear();
    for (const auto& entry : fs::directory_iterator(dir_ / "A"))
      if (entry.path().stem() != "hexapod") names_.insert(entry.path().stem().string());
  }

  ProgramResult run(const char* variant, const fs::path& out, double signal_after = 600.0, int signal = SIGKILL) const {
    return runProgram({HEXBENCH_BINARY, "run", (dir_ / variant).string(), "--out", out.string(), "--jobs", "2"}, "",
                      signal_after, signal, 60.0);
  }

  // Every entry of `out` is the lock, a result folder equal to A's or B's reference, or (when
  // allowed) a staging folder a killed run left; every scenario's folder is there. Returns the
  // staging folders found and counts the folders that are B's.
  int checkOldOrNew(const fs::path& out, bool staging_allowed, int* new_folders = nullptr) const {
    int staging = 0;
    const Snapshot now = snapshot(out);
    for (const auto& entry : fs::directory_iterator(out)) {
      const std::string name = entry.path().filename().string();
      if (name == ".hexbench.lock") continue;
      if (name == "index.html") {  // the run index: complete, or absent (a run killed before it)
        EXPECT_THAT(readFile(entry.path().string()).value_or(""), ::testing::EndsWith("</html>\n"));
        continue;
      }
      // The temporary file of an index being written when the run was killed: the next run removes it.
      if (name.rfind(".index.html.tmp", 0) == 0) {
        EXPECT_TRUE(staging_allowed) << "left behind: " << name;
        ++staging;
        continue;
      }
      if (name.rfind(kStaging, 0) == 0) {
        ++staging;
        std::string inside;
        for (const auto& file : fs::directory_iterator(entry.path())) inside += " " + file.path().filename().string();
        EXPECT_TRUE(staging_allowed) << "left behind: " << name << ", holding" << inside;
        continue;
      }
      EXPECT_EQ(names_.count(name), 1u) << "unexpected entry " << name;
    }
    for (const std::string& name : names_) {
      const auto it = now.find(name);
      if (it == now.end()) {
        ADD_FAILURE() << name << " is missing";
        continue;
      }
      const bool old_one = it->second == reference_a_.at(name), new_one = it->second == reference_b_.at(name);
      EXPECT_TRUE(old_one || new_one) << name << " is neither the complete A nor the complete B folder";
      if (new_folders != nullptr && new_one && !old_one) ++*new_folders;
    }
    return staging;
  }

  void makeReferences() {
    ASSERT_EQ(run("A", dir_ / "reference_a").exit_code, 0);
    ASSERT_EQ(run("B", dir_ / "reference_b").exit_code, 0);
    reference_a_ = snapshot(dir_ / "reference_a");
    reference_b_ = snapshot(dir_ / "reference_b");
    ASSERT_EQ(reference_a_.size(), names_.size());
    int differing = 0;
    for (const std::string& name : names_) differing += reference_a_.at(name) != reference_b_.at(name) ? 1 : 0;
    // notch_design does not depend on the height; every other scenario differs between A and B.
    EXPECT_GE(differing, int(names_.size()) - 1);
  }

  fs::path dir_;
  std::set<std::string> names_;
  Snapshot reference_a_, reference_b_;
};

TEST_F(Reliability, RunsKilledAtRandomMomentsLeaveOldOrNewFoldersAndTheNextRunCleansUp) {
  makeVariants();
  makeReferences();
  const fs::path out = dir_ / "out";
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(run("A", out).exit_code, 0);
  const double full_run = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // 20 kills, alternately SIGKILL and SIGINT, of runs of A and B in turn, each at a moment drawn
  // from the whole length of a run (a fixed seed, so that a failure can be repeated).
  std::mt19937 random(20261214);
  std::uniform_real_distribution<double> moment(0.01, 1.1 * full_run);
  int finished = 0, leftovers = 0, new_folders = 0;
  for (int k = 0; k < 20; ++k) {
    const int signal = k % 2 == 0 ? SIGKILL : SIGINT;
    const char* variant = (k / 2) % 2 == 0 ? "B" : "A";
    const double at = moment(random);
    const ProgramResult r = run(variant, out, at, signal);
    SCOPED_TRACE("kill " + std::to_string(k) + ": signal " + std::to_string(signal) + " after " + std::to_string(at) +
                 " s of a run of " + variant);
    const bool completed = r.exit_code == 0 && r.output.find(std::to_string(names_.size()) + " of " +
                                                             std::to_string(names_.size()) + " scenarios ran") != std::string::npos;
    if (!r.timed_out || (signal == SIGINT && completed) || (signal == SIGKILL && r.end_signal == 0)) {
      // It was done before the signal, or the signal came after its last check (while the
      // process was exiting: under a sanitizer the leak check at exit takes a while), or a
      // SIGKILL reached a process that had already exited by itself (the timer and the exit
      // race): then it must have completed, and its output says why not.
      ++finished;
      EXPECT_TRUE(completed) << r.output;
    } else if (signal == SIGINT) {
      EXPECT_EQ(r.exit_code, 128 + SIGINT) << r.output;  // stopped cleanly: staging removed
    } else {
      EXPECT_EQ(r.end_signal, SIGKILL);
    }
    leftovers += checkOldOrNew(out, signal == SIGKILL, &new_folders);
    // The next run, even of one scenario, removes what a killed run left.
    ASSERT_EQ(runProgram({HEXBENCH_BINARY, "run", (dir_ / "A" / "stiffness.yaml").string(), "--out", out.string()})
                  .exit_code,
              0);
    checkOldOrNew(out, false);
  }
  // A complete run at the end makes every folder A's again.
  ASSERT_EQ(run("A", out).exit_code, 0);
  checkOldOrNew(out, false);
  EXPECT_EQ(snapshot(out), reference_a_);
  std::printf("20 kills (a full run takes %.2f s): %d runs finished first, %d staging folders left by SIGKILL and "
              "removed by the next run, %d folders found new after a kill\n",
              full_run, finished, leftovers, new_folders);
  // The moments are spread over the run, so most kills must land while it is running. (Measured
  // alone: 1 to 2 of 20 runs finish first; beside the full-disk test, which slows the measured
  // run, up to 8.)
  EXPECT_LE(finished, 10);
}

// Fills the file system of `path` with `filler` until it is full, then frees `free_bytes`.
void fillDisk(const fs::path& filler, std::size_t free_bytes) {
  std::FILE* f = std::fopen(filler.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  const std::string chunk(4096, 'x');
  std::size_t written = 0;
  while (std::fwrite(chunk.data(), 1, chunk.size(), f) == chunk.size() && std::fflush(f) == 0) written += chunk.size();
  std::fclose(f);
  fs::resize_file(filler, written > free_bytes ? written - free_bytes : 0);
}

TEST_F(Reliability, AFullDiskKeepsTheOldResultsAndExitsNonZero) {
  makeVariants();
  makeReferences();
  const fs::path disk = dir_ / "disk";
  fs::create_directories(disk);
  // A small tmpfs when this runs as root (CI does), else a file-size limit (ulimit -f), which
  // makes every file larger than it fail to write as a full disk would. 32 MB: room for the
  // suite's 6.6 MB (PNG and SVG plots) twice over while a folder is swapped in.
  struct Tmpfs {
    explicit Tmpfs(const fs::path& at) : path(at), mounted(geteuid() == 0 && mount("tmpfs", at.c_str(), "tmpfs", 0, "size=32m") == 0) {}
    ~Tmpfs() {
      if (mounted) umount2(path.c_str(), MNT_DETACH);  // also when an assertion ends the test early
    }
    fs::path path;
    bool mounted;
  } mounted(disk);
  const bool tmpfs = mounted.mounted;
  const fs::path out = disk / "out";
  ASSERT_EQ(run("A", out).exit_code, 0);
  ProgramResult full;
  if (tmpfs) {
    // Room for a few small folders, not for the large ones (the suite writes 6.6 MB).
    fillDisk(disk / "filler", 200 * 1024);
    full = run("B", out);
  } else {
    signal(SIGXFSZ, SIG_IGN);
    rlimit previous{};
    getrlimit(RLIMIT_FSIZE, &previous);
    rlimit limited = previous;
    limited.rlim_cur = 64 * 1024;
    setrlimit(RLIMIT_FSIZE, &limited);
    full = run("B", out);
    setrlimit(RLIMIT_FSIZE, &previous);
  }
  EXPECT_EQ(full.exit_code, 1) << full.output;  // files that cannot be written: exit 1, not 0
  EXPECT_THAT(full.output, HasSubstr("FAILED"));
  EXPECT_THAT(full.output, HasSubstr(tmpfs ? "No space left on device" : "File too large"));
  int new_folders = 0;
  checkOldOrNew(out, false, &new_folders);  // no staging folder left, each folder complete
  EXPECT_LT(new_folders, int(names_.size()));  // some were kept old...
  std::printf("%s: %d of %zu folders replaced, the others kept\n", tmpfs ? "tmpfs of 32 MB, 200 kB free" : "RLIMIT_FSIZE 64 kB",
              new_folders, names_.size());
  // ...and with room again the same run completes.
  if (tmpfs) fs::remove(disk / "filler");
  const ProgramResult again = run("B", out);
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(snapshot(out), reference_b_);
}

TEST_F(Reliability, ConcurrentRunsOnOneFolderWaitForEachOther) {
  // Four processes on one output folder: each waits for the lock, each writes whole folders.
  const std::string out = (dir_ / "out").string();
  std::vector<std::thread> runs;
  std::vector<int> codes(4, -1);
  for (int k = 0; k < 4; ++k)
    runs.emplace_back([&, k] {
      codes[std::size_t(k)] =
          testing::runHexbench({"run", "scenarios/stiffness.yaml", "scenarios/ik_table3_poses.yaml", "--out", out},
                               kSource.string())
              .exit_code;
    });
  for (std::thread& t : runs) t.join();
  for (int k = 0; k < 4; ++k) EXPECT_EQ(codes[std::size_t(k)], 0) << "run " << k;
  EXPECT_EQ(readFile((fs::path(out) / "stiffness" / "stiffness.csv").string()),
            readFile((kSource / "results" / "golden" / "stiffness" / "stiffness.csv").string()));
  for (const auto& entry : fs::directory_iterator(out))
    EXPECT_NE(entry.path().filename().string().rfind(kStaging, 0), 0u) << "left behind: " << entry.path();
}

TEST_F(Reliability, HostilePathsExecuteNothingAndThePlotsAreDrawn) {
  // Spaces, quotes, $(...), backticks, a newline and a byte that is not UTF-8 in the output path:
  // gnuplot is started without a shell and runs on fixed file names inside the folder.
  const fs::path marker = dir_ / "executed";
  const std::string name = std::string("out 'a\"b $(touch ") + marker.string() + ") `touch " + marker.string() +
                           "` ;\nline \xff";
  RunOptions options;
  options.out_dir = (dir_ / name).string();
  const auto outcomes = runScenarios({(kSource / "scenarios" / "workspace_xy.yaml").string()}, options);
  ASSERT_TRUE(outcomes[0].ok) << outcomes[0].summary;
  EXPECT_TRUE(outcomes[0].warnings.empty()) << outcomes[0].warnings[0];
  EXPECT_FALSE(fs::exists(marker));
  const std::string png = readFile((dir_ / name / "workspace_xy" / "workspace.png").string()).value_or("");
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  // The record parses although the path is not UTF-8.
  const Json record = Json::parse(readFile((dir_ / name / "workspace_xy" / "record.json").string()).value());
  EXPECT_EQ(record["scenario"], "workspace_xy");
}

}  // namespace
}  // namespace hexbench::sim
