// run --shard K/N, hexbench merge and hexbench slurm, through the program (issue 14): shards
// merge into the bytes one run writes; missing, duplicate and mismatched shards are refused.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/sim/app/run_command.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using hexbench::testing::CommandRun;
using hexbench::testing::runHexbench;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class Shards : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hexbench_shards_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    write("mc.yaml", 5);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& name, int seed) {
    std::ofstream(dir_ / name) << "schema_version: 1\nkind: monte_carlo\ndescription: shard test\nhexapod: " << HEXBENCH_SOURCE_DIR
                               << "/scenarios/hexapod.yaml\nseed: " << seed
                               << "\nparameters:\n  samples: 7\n  metrics: [table3, payload_sag]\n  vary:\n"
                                  "    - {key: 'geometry.joints.platform_mm[*][z]', distribution: normal, sigma_um: 20}\n"
                                  "    - {key: 'legs[*].hinge_base.bending_stiffness_Nm_per_rad', distribution: uniform, "
                                  "half_width_percent: 10}\n";
  }
  CommandRun run(const std::vector<std::string>& arguments) { return runHexbench(arguments, dir_.string()); }
  std::string shard(int k, int n, const std::string& out = "shards") {
    return out + "/mc.shard-" + std::to_string(k) + "-of-" + std::to_string(n);
  }
  fs::path dir_;
};

TEST_F(Shards, ShardsMergeIntoTheBytesOfOneRun) {
  ASSERT_EQ(run({"run", "mc.yaml", "--out", "single", "--quiet"}).exit_code, 0);
  // Three shards of 7 samples (2, 2, 3), computed in a scrambled order, one of them on two threads.
  for (const int k : {3, 1, 2}) {
    const CommandRun r = run({"run", "mc.yaml", "--shard", std::to_string(k) + "/3", "--out", "shards", "--quiet", "--jobs", k == 1 ? "2" : "1"});
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  const CommandRun merged = run({"merge", shard(2, 3), shard(3, 3), shard(1, 3), "--out", "merged"});
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  EXPECT_THAT(merged.output, HasSubstr("7 samples"));
  EXPECT_THAT(merged.output, HasSubstr("(merged from 3 shards)"));
  std::set<std::string> single_files, merged_files;
  for (const auto& e : fs::directory_iterator(dir_ / "single" / "mc")) single_files.insert(e.path().filename().string());
  for (const auto& e : fs::directory_iterator(dir_ / "merged" / "mc")) merged_files.insert(e.path().filename().string());
  EXPECT_EQ(single_files, merged_files);
  ASSERT_TRUE(single_files.count("samples.csv") && single_files.count("histograms.png") && single_files.count("tornado.svg"));
  for (const std::string& name : single_files) {
    if (name == "record.json") continue;  // it says how it was made: the command line, the shards
    EXPECT_EQ(slurp(dir_ / "single" / "mc" / name), slurp(dir_ / "merged" / "mc" / name)) << name;
  }
}

TEST_F(Shards, MissingDuplicateAndForeignShardsAreRefused) {
  for (const int k : {1, 2, 3}) ASSERT_EQ(run({"run", "mc.yaml", "--shard", std::to_string(k) + "/3", "--out", "shards", "--quiet"}).exit_code, 0);
  CommandRun r = run({"merge", shard(1, 3), shard(3, 3), "--out", "merged"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("shard(s) 2 of 3 are missing"));
  r = run({"merge", shard(1, 3), shard(2, 3), shard(2, 3), shard(3, 3), "--out", "merged"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("shard 2 of 3 is given twice"));
  // The same scenario name with another seed: another document.
  fs::create_directories(dir_ / "other");
  write("other/mc.yaml", 6);
  ASSERT_EQ(run({"run", "other/mc.yaml", "--shard", "2/3", "--out", "shards-other", "--quiet"}).exit_code, 0);
  r = run({"merge", shard(1, 3), shard(2, 3, "shards-other"), shard(3, 3), "--out", "merged"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("was computed from another version of scenario mc"));
  // Shards of another count.
  ASSERT_EQ(run({"run", "mc.yaml", "--shard", "1/2", "--out", "shards-two", "--quiet"}).exit_code, 0);
  r = run({"merge", "shards-two/mc.shard-1-of-2", shard(2, 3), shard(3, 3), "--out", "merged"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("its shards is 3, that one's 2"));
  // A damaged shard, and one from another build: said, exit 2. `reseal` recomputes the rows'
  // checksum after the edit, as someone hiding the edit would.
  const auto edited = [&](const std::string& from, const std::string& to, bool reseal = false) {
    const fs::path source = dir_ / shard(1, 3) / "shard.json", copy = dir_ / "edited" / "mc.shard-1-of-3" / "shard.json";
    fs::create_directories(copy.parent_path());
    fs::copy_file(dir_ / shard(1, 3) / "record.json", copy.parent_path() / "record.json", fs::copy_options::overwrite_existing);
    std::string text = slurp(source);
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    if (reseal) {
      nlohmann::ordered_json json = nlohmann::ordered_json::parse(text);  // hexbench keeps the order
      std::uint64_t hash = 14695981039346656037ull;  // FNV-1a 64 of the rows' JSON text
      for (const char c : json["rows"].dump()) hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ull;
      char hex[24];
      std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
      json["rows_checksum"] = hex;
      text = json.dump() + "\n";
    }
    std::ofstream(copy) << text;
    return run({"merge", "edited/mc.shard-1-of-3", shard(2, 3), shard(3, 3), "--out", "merged"});
  };
  r = edited("\"shards\":3", "\"shards\":0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("is damaged: shards must be a positive whole number"));
  r = edited("\"values\":[", "\"values\":[1,", true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("sample 0's row is damaged"));
  // An edited number (sample 0's first draw, a platform joint's z near 541 mm): its checksum no
  // longer matches.
  r = edited("\"values\":[5", "\"values\":[6");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("rows_checksum"));
  EXPECT_THAT(r.output, HasSubstr("the shard was changed after hexbench wrote it"));
  // Resealed, the edited draw is still not the one sample 0 makes (draws depend on seed and index).
  r = edited("\"values\":[5", "\"values\":[6", true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("sample 0's row is damaged: its draw of geometry.joints.platform_mm[1][z]"));
  // Negative counts, more failed solves than solves, an ok row with failed solves.
  r = edited("\"failed_solves\":0", "\"failed_solves\":-1", true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("sample 0's row is damaged"));
  r = edited("\"failed_solves\":0", "\"failed_solves\":1000", true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("sample 0's row is damaged"));
  r = edited("\"failed_solves\":0", "\"failed_solves\":1", true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("its status is ok, yet it counts failed solves"));
  // A row nothing was evaluated on that carries metrics.
  r = edited("\"status\":\"ok\"", "\"status\":\"the drawn hexapod is not valid: x\"", true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("its status says that nothing was evaluated"));
  r = edited("\"git_revision\":\"", "\"git_revision\":\"other-");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("was computed by another hexbench build"));
  // Not a shard at all.
  r = run({"merge", "mc.yaml", "--out", "merged"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("is not a shard folder of hexbench's"));
  EXPECT_FALSE(fs::exists(dir_ / "merged" / "mc"));
}

// A shard's record reruns its own shard only: without --shard, or with another, it is refused
// (it used to run the whole study under the shard's name).
TEST_F(Shards, AShardsRecordRerunsOnlyItsOwnShard) {
  ASSERT_EQ(run({"run", "mc.yaml", "--shard", "2/3", "--out", "shards", "--quiet"}).exit_code, 0);
  const std::string record = shard(2, 3) + "/record.json";
  CommandRun r = run({"run", record, "--out", "again"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("is the record of shard 2/3 of a study: it reruns that shard with --shard 2/3"));
  r = run({"run", record, "--shard", "1/3", "--out", "again"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "again" / "mc"));
  r = run({"run", record, "--shard", "2/3", "--out", "again", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(slurp(dir_ / "again" / "mc.shard-2-of-3" / "shard.json"), slurp(dir_ / shard(2, 3) / "shard.json"));
}

TEST_F(Shards, BadShardArgumentsAreSaidBeforeAnySampling) {
  CommandRun r = run({"run", "mc.yaml", "--shard", "4/3", "--out", "shards"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("--shard = 4/3: shard 4 is out of range: there are shards 1 to 3"));
  r = run({"run", "mc.yaml", "--shard", "", "--out", "shards"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("give the shard as K/N"));
  r = run({"run", "mc.yaml", "--shard", "two/3", "--out", "shards"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("give the shard as K/N"));
  r = run({"run", "mc.yaml", "--shard", "1/8", "--out", "shards"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("more shards (8) than samples (7)"));
  r = run({"run", std::string(HEXBENCH_SOURCE_DIR) + "/scenarios/table3.yaml", "--shard", "1/2", "--out", "shards"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("is a table3 scenario: only a scenario of samples (monte_carlo) runs in shards"));
  r = run({"slurm", "mc.yaml", "--shards", "9", "--out", "cluster"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("more shards than samples (7)"));
  EXPECT_FALSE(fs::exists(dir_ / "shards" / "mc.shard-1-of-8"));
}

TEST_F(Shards, TheSlurmScriptsRunEachShardAndMergeThemAll) {
  const CommandRun r = run({"slurm", "mc.yaml", "--shards", "3", "--out", "cluster", "--partition", "short", "--time", "00:10:00"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string array = slurp(dir_ / "cluster" / "mc.slurm" / "array.sbatch");
  const std::string merge = slurp(dir_ / "cluster" / "mc.slurm" / "merge.sbatch");
  EXPECT_THAT(array, HasSubstr("#SBATCH --array=1-3\n"));
  EXPECT_THAT(array, HasSubstr("#SBATCH --partition=short\n#SBATCH --time=00:10:00\n"));
  EXPECT_THAT(array, HasSubstr("--shard \"${SLURM_ARRAY_TASK_ID}/3\""));
  EXPECT_THAT(array, HasSubstr("'" + (dir_ / "mc.yaml").string() + "'"));
  for (int k = 1; k <= 3; ++k)
    EXPECT_THAT(merge, HasSubstr("mc.shards/" + std::to_string(k) + "/mc.shard-" + std::to_string(k) + "-of-3'"));
  EXPECT_THAT(merge, HasSubstr(" merge "));
  // A shard whose samples partly failed (exit 4) is a task done, or the merge would never run;
  // a failed array cancels the merge instead of leaving it pending.
  EXPECT_THAT(array, HasSubstr("if [ \"$status\" -eq 4 ]; then exit 0; fi"));
  EXPECT_THAT(merge, HasSubstr("#SBATCH --kill-on-invalid-dep=yes"));
  // What cannot go into an #SBATCH line is refused.
  CommandRun bad = run({"slurm", "mc.yaml", "--shards", "3", "--out", "a folder"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.output, HasSubstr("Slurm's #SBATCH lines can hold only letters"));
  // Only named characters reach a script: every other white space that sbatch splits on (vertical
  // tab, form feed, ...) and anything outside ASCII is refused, in the path and in the name.
  for (const std::string odd : {"v\vt", "f\ff", "cr\rx", "nl\nx", "sp x", "pc%x", "q'x", "d$x", "b\\x", "u\xc3\xa9"}) {
    bad = run({"slurm", "mc.yaml", "--shards", "3", "--out", "out" + odd});
    EXPECT_EQ(bad.exit_code, 2) << odd;
    EXPECT_THAT(bad.output, HasSubstr("can hold only letters")) << odd;
    EXPECT_FALSE(fs::exists(dir_ / ("out" + odd))) << odd;
    fs::copy_file(dir_ / "mc.yaml", dir_ / ("mc" + odd + ".yaml"));
    bad = run({"slurm", "mc" + odd + ".yaml", "--shards", "3", "--out", "cluster"});
    EXPECT_EQ(bad.exit_code, 2) << odd;
    EXPECT_THAT(bad.output, HasSubstr("can hold only letters")) << odd;
    fs::remove(dir_ / ("mc" + odd + ".yaml"));
  }
  bad = run({"slurm", "mc.yaml", "--shards", "3", "--partition", "short\n#SBATCH --mem=1", "--out", "cluster"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.output, HasSubstr("is not a partition name"));
  for (const char* time : {"1 hour", "::::", "-", "1:2:3:4:5", "", "99999999999"}) {
    bad = run({"slurm", "mc.yaml", "--shards", "3", "--time", time, "--out", "cluster"});
    EXPECT_EQ(bad.exit_code, 2) << time;
    EXPECT_THAT(bad.output, HasSubstr("is not a Slurm time")) << time;
  }
  for (const char* partition : {"", ",", "-x"}) {
    bad = run({"slurm", "mc.yaml", "--shards", "3", "--partition", partition, "--out", "cluster"});
    EXPECT_EQ(bad.exit_code, 2) << partition;
  }
  EXPECT_EQ(run({"slurm", "mc.yaml", "--shards", "3", "--time", "2-12:30", "--out", "cluster"}).exit_code, 0);
  // The tasks' folder holding something of the user's is refused.
  fs::create_directories(dir_ / "cluster" / "mc.shards" / "1");
  std::ofstream(dir_ / "cluster" / "mc.shards" / "1" / "mine.txt") << "mine";
  bad = run({"slurm", "mc.yaml", "--shards", "3", "--out", "cluster"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.output, HasSubstr("it holds 1/mine.txt, which hexbench did not write"));
}

}  // namespace
