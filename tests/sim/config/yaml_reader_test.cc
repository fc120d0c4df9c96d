#include "sim/config/yaml_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace hexbench::sim {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

std::vector<std::string> messages(const YamlDocument& doc) {
  std::vector<std::string> out;
  for (const ConfigProblem& p : doc.problems()) out.push_back(p.format());
  return out;
}

TEST(YamlReader, ConvertsUnitsFromTheKeySuffix) {
  YamlDocument doc = YamlDocument::parse("a_mm: 550\nb_deg: 90\nc_N_per_um: 2\nd_um: 3\nratio: 0.5\n", "t.yaml");
  YamlMap root = doc.root();
  EXPECT_DOUBLE_EQ(root.quantity("a_mm", Range::any()), 0.55);
  EXPECT_DOUBLE_EQ(root.quantity("b_deg", Range::any()), M_PI / 2);
  EXPECT_DOUBLE_EQ(root.quantity("c_N_per_um", Range::any()), 2e6);
  EXPECT_DOUBLE_EQ(root.quantity("d_um", Range::any()), 3e-6);
  EXPECT_DOUBLE_EQ(root.quantity("ratio", Range::any()), 0.5);
  root.finish();
  EXPECT_TRUE(doc.problems().empty());
}

TEST(YamlReader, CollectsEveryProblemWithItsPlace) {
  const std::string text =
      "radius_mm: -3\n"          // line 1
      "height_mm: \"550\"\n"     // line 2
      "mass_kg: .nan\n"          // line 3
      "angle_deg: .inf\n"        // line 4
      "lead_mm: abc\n"           // line 5
      "extra: 1\n"               // line 6
      "section:\n"               // line 7
      "  inner_mm: [1, 2]\n"     // line 8
      "  count: 2.5\n"           // line 9
      "  hand: middle\n"         // line 10
      "  empty_mm:\n";           // line 11
  YamlDocument doc = YamlDocument::parse(text, "bad.yaml");
  YamlMap root = doc.root();
  root.quantity("radius_mm", Range::positive());
  root.quantity("height_mm", Range::positive());
  root.quantity("mass_kg", Range::positive());
  root.quantity("angle_deg", Range::closed(0, 90));
  root.quantity("lead_mm", Range::positive());
  root.quantity("missing_mm", Range::positive());
  YamlMap section = root.map("section");
  section.vector3("inner_mm", Range::any());
  section.integer("count", Range::closed(0, 10));
  section.choice("hand", {"right", "left"});
  section.quantity("empty_mm", Range::any());
  section.finish();
  root.finish();
  EXPECT_THAT(messages(doc),
              ElementsAre("bad.yaml:1:12: radius_mm = -3: must be greater than 0 mm",
                          "bad.yaml:2:12: height_mm = \"550\": expected a number, found a quoted string",
                          "bad.yaml:3:10: mass_kg = .nan: must be a finite number",
                          "bad.yaml:4:12: angle_deg = .inf: must be a finite number",
                          "bad.yaml:5:10: lead_mm = abc: expected a number, found \"abc\"",
                          "bad.yaml:1:1: missing_mm: missing required key",
                          "bad.yaml:8:13: section.inner_mm = [...]: expected a list of three numbers [x, y, z], found a list of 2",
                          "bad.yaml:9:10: section.count = 2.5: must be a whole number",
                          "bad.yaml:10:9: section.hand = middle: must be one of right, left",
                          "bad.yaml:11:3: section.empty_mm: has no value",
                          "bad.yaml:6:1: extra: unknown key (known here: angle_deg, height_mm, lead_mm, mass_kg, missing_mm, radius_mm, section)"));
}

TEST(YamlReader, RangesDescribeThemselvesInTheKeysUnit) {
  EXPECT_EQ(Range::positive(1e5).describe("mm"), "must be greater than 0 mm and at most 100000 mm");
  EXPECT_EQ(Range::closed(-1, 1).describe(""), "must be at least -1 and at most 1");
  EXPECT_EQ((Range{0, 120, true, true}).describe("deg"), "must be greater than 0 deg and less than 120 deg");
  EXPECT_EQ(Range::any().describe("m"), "must be a finite number");
  EXPECT_FALSE(Range::positive().contains(0.0));
  EXPECT_TRUE(Range::nonNegative().contains(0.0));
  EXPECT_FALSE(Range::any().contains(std::nan("")));
}

TEST(YamlReader, AssumptionWrappersAreUnwrappedAndRecorded) {
  YamlDocument doc = YamlDocument::parse(
      "g:\n  r_mm: {value: 550, assumption: Table 2 unknown}\n  s_mm: {value: 1, note: x}\n", "a.yaml");
  YamlMap root = doc.root();
  YamlMap g = root.map("g");
  EXPECT_DOUBLE_EQ(g.quantity("r_mm", Range::positive()), 0.55);
  g.quantity("s_mm", Range::positive());
  g.finish();
  root.finish();
  ASSERT_EQ(doc.assumptions().size(), 1u);
  EXPECT_EQ(doc.assumptions()[0].key, "g.r_mm");
  EXPECT_EQ(doc.assumptions()[0].reason, "Table 2 unknown");
  EXPECT_THAT(messages(doc),
              ElementsAre("a.yaml:3:20: g.s_mm.note: unknown key in a value wrapper (only 'value' and 'assumption')"));
}

TEST(YamlReader, StructuresWhereScalarsBelongAreReported) {
  YamlDocument doc = YamlDocument::parse("a_mm: {x: 1}\nhand: [left]\n[1, 2]: 3\nsub: 4\n", "s.yaml");
  YamlMap root = doc.root();
  root.quantity("a_mm", Range::any());
  root.choice("hand", {"right", "left"});
  root.map("sub");
  root.finish();
  EXPECT_THAT(messages(doc),
              ElementsAre("s.yaml:1:7: a_mm = {...}: expected a number, found a map",
                          "s.yaml:2:7: hand = [...]: expected one of right, left, found a list",
                          "s.yaml:4:1: sub = 4: expected a map of keys, found \"4\"",
                          "s.yaml:3:1: a key must be a plain name"));
}

TEST(YamlReader, IntegerRangeIsReported) {
  YamlDocument doc = YamlDocument::parse("count: 12\n", "i.yaml");
  doc.root().integer("count", Range::closed(1, 10));
  EXPECT_THAT(messages(doc), ElementsAre("i.yaml:1:8: count = 12: must be at least 1 and at most 10"));
}

TEST(YamlReader, LargeWholeNumbersAreWholeAndToldTheirRange) {
  YamlDocument doc = YamlDocument::parse("seed: 5e9\ncount: 3000000000\nhalf: 2.5\nbig: 1e10\n", "w.yaml");
  YamlMap root = doc.root();
  root.integer("seed", Range::closed(0, 2147483647));
  root.integer("count", Range::closed(0, 1e6));
  root.integer("half", Range::closed(0, 10));
  root.integer("big", Range::any());
  EXPECT_THAT(messages(doc), ElementsAre("w.yaml:1:7: seed = 5e9: must be at least 0 and at most 2147483647",
                                         "w.yaml:2:8: count = 3000000000: must be at least 0 and at most 1e+06",
                                         "w.yaml:3:7: half = 2.5: must be a whole number",
                                         "w.yaml:4:6: big = 1e10: must be at least -2147483648 and at most 2147483647"));
  YamlDocument ok = YamlDocument::parse("seed: 2147483647\n", "w.yaml");
  EXPECT_EQ(ok.root().integer("seed", Range::closed(0, 2147483647)), 2147483647);
  EXPECT_TRUE(ok.problems().empty());
}

TEST(YamlReader, DuplicateKeysAreReported) {
  YamlDocument doc = YamlDocument::parse("a_mm: 1\nb_mm: 2\na_mm: 3\n", "d.yaml");
  YamlMap root = doc.root();
  root.quantity("a_mm", Range::any());
  root.quantity("b_mm", Range::any());
  root.finish();
  EXPECT_THAT(messages(doc), ElementsAre("d.yaml:3:1: a_mm: duplicate key (first given on line 1)"));
}

TEST(YamlReader, UnusableFilesAreReportedOnce) {
  EXPECT_THAT(messages(YamlDocument::parse("", "e.yaml")), ElementsAre("e.yaml: the file is empty"));
  EXPECT_THAT(messages(YamlDocument::parse("# only a comment\n", "c.yaml")),
              ElementsAre("c.yaml: the file holds no YAML document (only comments?)"));
  EXPECT_THAT(messages(YamlDocument::parse(std::string("a: \0\x01", 5), "b.yaml")),
              ElementsAre("b.yaml: not a text file (a NUL byte at offset 3)"));
  EXPECT_THAT(messages(YamlDocument::parse("- 1\n- 2\n", "s.yaml")),
              ElementsAre("s.yaml:1:1: the top level must be a map of keys, found a list"));
  EXPECT_THAT(messages(YamlDocument::parse("a: [1, 2\n", "y.yaml")),
              ElementsAre("y.yaml:2:1: YAML syntax error: end of sequence flow not found"));
  EXPECT_THAT(messages(YamlDocument::load("/nonexistent/h.yaml")),
              ElementsAre("/nonexistent/h.yaml: no such file"));
  // Reading from an unusable document adds nothing further.
  YamlDocument empty = YamlDocument::parse("", "e.yaml");
  YamlMap root = empty.root();
  root.quantity("a_mm", Range::any());
  root.map("g").quantity("b_mm", Range::any());
  root.finish();
  EXPECT_EQ(empty.problems().size(), 1u);
}

TEST(YamlReader, DeepNestingIsAnErrorNotACrash) {
  const std::string text = "a: " + std::string(5000, '[') + std::string(5000, ']') + "\n";
  const YamlDocument doc = YamlDocument::parse(text, "deep.yaml");
  ASSERT_EQ(doc.problems().size(), 1u);
  EXPECT_NE(doc.problems()[0].message.find("YAML syntax error"), std::string::npos) << doc.problems()[0].message;
}

TEST(YamlReader, AnAliasInsideItsOwnAnchorIsAnErrorNotACrash) {
  // yaml-cpp shares an aliased node, so these are cycles; every walk over them used to recurse
  // until the stack overflowed (found by a hostile pass).
  for (const char* text : {"a: &p\n  b: *p\n", "a:\n  b: &p {c: *p}\n", "a: &p\n  <<: *p\n", "a: &l [1, *l]\n"}) {
    const YamlDocument doc = YamlDocument::parse(text, "alias.yaml");
    ASSERT_EQ(doc.problems().size(), 1u) << text;
    EXPECT_EQ(doc.problems()[0].message, "an alias refers to a map or list that contains it, which would never end");
  }
  // Aliases of aliases, nine to the ninth values: refused by their count, quickly.
  std::string laughs = "a: &a [1, 1, 1, 1, 1, 1, 1, 1, 1]\n";
  for (char c = 'b'; c <= 'i'; ++c) {
    laughs += std::string(1, c) + ": &" + c + " [";
    for (int k = 0; k < 9; ++k) laughs += std::string(k == 0 ? "*" : ", *") + char(c - 1);
    laughs += "]\n";
  }
  const YamlDocument bomb = YamlDocument::parse(laughs, "laughs.yaml");
  ASSERT_EQ(bomb.problems().size(), 1u);
  EXPECT_NE(bomb.problems()[0].message.find("its aliases repeat more than 1000000 values"), std::string::npos);
}

// The guard counts what aliases repeat, not plain values: a plain table of 90,000 poses (7.5 MB,
// 1.2 million values) was refused as if it were an alias bomb.
TEST(YamlReader, APlainTableFarAboveAMillionValuesIsNoAliasBomb) {
  std::string poses = "poses:\n";
  for (int k = 0; k < 90000; ++k) poses += "  - {x_mm: 1.5, y_mm: -2, z_mm: 0.25, alpha_deg: 0, beta_deg: 0.1, gamma_deg: 0}\n";
  const YamlDocument doc = YamlDocument::parse(poses, "poses.yaml");
  EXPECT_TRUE(doc.problems().empty()) << doc.problems()[0].format();
  // An alias used many times is still counted: 1001 uses of a 1000-value list.
  std::string reused = "a: &a [";
  for (int k = 0; k < 999; ++k) reused += "1, ";
  reused += "1]\nb: [";
  for (int k = 0; k < 1001; ++k) reused += std::string(k ? ", " : "") + "*a";
  reused += "]\n";
  const YamlDocument many = YamlDocument::parse(reused, "reused.yaml");
  ASSERT_EQ(many.problems().size(), 1u);
  EXPECT_THAT(many.problems()[0].message, HasSubstr("its aliases repeat more than 1000000 values"));
}

// Aliases nest too: each level below an alias counts where the alias stands (a review found
// 95 anchors of 199 levels, each holding the one before, passing a 200-level limit).
TEST(YamlReader, NestingThroughAliasesCountsEveryLevel) {
  std::string text;
  for (int a = 0; a < 3; ++a) {
    text += "a" + std::to_string(a) + ": &a" + std::to_string(a) + " ";
    for (int k = 0; k < 90; ++k) text += "[";
    text += a == 0 ? "1" : "*a" + std::to_string(a - 1);
    for (int k = 0; k < 90; ++k) text += "]";
    text += "\n";
  }
  const YamlDocument doc = YamlDocument::parse(text, "deep.yaml");
  ASSERT_EQ(doc.problems().size(), 1u) << text.size();
  EXPECT_THAT(doc.problems()[0].message, HasSubstr("nested more than 200 levels deep (through aliases)"));
}

// !!str makes a string, and a literal below what a double holds is refused, not made 0.
TEST(YamlReader, TaggedStringsAndUnderflowsAreNotNumbers) {
  YamlDocument doc = YamlDocument::parse("a_mm: !!str 5\nb_mm: 1e-400\nc_mm: -2e-320\nd_mm: !!float 5\ne_mm: !foo 5\n", "t.yaml");
  YamlMap root = doc.root();
  for (const char* key : {"a_mm", "b_mm", "c_mm", "d_mm", "e_mm"}) root.quantity(key, Range::any());
  root.finish();
  EXPECT_THAT(messages(doc), ElementsAre("t.yaml:1:7: a_mm = !!str 5: expected a number, found a string (tagged !!str)",
                                         HasSubstr("t.yaml:2:7: b_mm = 1e-400: is too small to be a number hexbench computes with"),
                                         HasSubstr("t.yaml:3:7: c_mm = -2e-320: is too small"),
                                         "t.yaml:5:7: e_mm = 5: expected a number, found a value tagged !foo"));
}

class YamlIncludes : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("hexbench_include_test_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_ / "sub");
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
  std::filesystem::path dir_;
};

TEST_F(YamlIncludes, OverlayOverridesTheIncludedFileRecursively) {
  write("sub/base.yaml", "a_mm: 1\ng:\n  r_mm: 2\n  s_mm: 3\nlist: [1, 2]\n");
  const std::string top = write("top.yaml", "include: sub/base.yaml\ng:\n  s_mm: 30\nlist: [9]\n");
  YamlDocument doc = YamlDocument::load(top);
  YamlMap root = doc.root();
  EXPECT_DOUBLE_EQ(root.quantity("a_mm", Range::any()), 1e-3);
  YamlMap g = root.map("g");
  EXPECT_DOUBLE_EQ(g.quantity("r_mm", Range::any()), 2e-3);
  EXPECT_DOUBLE_EQ(g.quantity("s_mm", Range::any()), 30e-3);
  g.finish();
  root.claim("list");
  root.finish();
  EXPECT_TRUE(doc.problems().empty()) << doc.problems()[0].format();
}

TEST_F(YamlIncludes, NullInTheOverlayRemovesTheIncludedKey) {
  write("sub/base.yaml", "a_mm: 1\ng:\n  r_mm: 2\n  s_mm: 3\n");
  const std::string top = write("top.yaml", "include: sub/base.yaml\ng:\n  s_mm: ~\n  u_mm: 4\n");
  YamlDocument doc = YamlDocument::load(top);
  YamlMap root = doc.root();
  root.quantity("a_mm", Range::any());
  YamlMap g = root.map("g");
  EXPECT_TRUE(g.has("r_mm"));
  EXPECT_FALSE(g.has("s_mm"));
  EXPECT_DOUBLE_EQ(g.quantity("u_mm", Range::any()), 4e-3);
  g.quantity("r_mm", Range::any());
  g.finish();
  root.finish();
  EXPECT_TRUE(doc.problems().empty()) << doc.problems()[0].format();
  // Asked for anyway, the removed key is missing, not null.
  YamlDocument again = YamlDocument::load(top);
  YamlMap again_root = again.root();
  YamlMap again_g = again_root.map("g");
  again_g.quantity("s_mm", Range::any());
  EXPECT_THAT(messages(again), ElementsAre(HasSubstr("g.s_mm: missing required key")));
}

TEST_F(YamlIncludes, ProblemsNameTheFileTheKeyCameFrom) {
  const std::string base = write("sub/base.yaml", "a_mm: -1\ng:\n  r_mm: x\n");
  const std::string top = write("top.yaml", "include: sub/base.yaml\ng:\n  s_mm: y\n");
  YamlDocument doc = YamlDocument::load(top);
  YamlMap root = doc.root();
  root.quantity("a_mm", Range::positive());
  YamlMap g = root.map("g");
  g.quantity("r_mm", Range::any());
  g.quantity("s_mm", Range::any());
  g.quantity("t_mm", Range::any());
  g.finish();
  root.finish();
  const std::string base_name = (dir_ / "top.yaml").parent_path().string() + "/sub/base.yaml";
  EXPECT_THAT(messages(doc),
              ElementsAre(base_name + ":1:7: a_mm = -1: must be greater than 0 mm",
                          base_name + ":3:9: g.r_mm = x: expected a number, found \"x\"",
                          top + ":3:9: g.s_mm = y: expected a number, found \"y\"",
                          top + ":2:1: g.t_mm: missing required key"));
}

TEST_F(YamlIncludes, MissingFilesAndCyclesAreReported) {
  const std::string missing = write("missing.yaml", "include: nowhere.yaml\na_mm: 1\n");
  EXPECT_THAT(messages(YamlDocument::load(missing)),
              ElementsAre(missing + ":1:10: include = nowhere.yaml: the included file " +
                          (dir_ / "nowhere.yaml").string() + ": no such file"));
  write("b.yaml", "include: c.yaml\n");
  write("c.yaml", "include: b.yaml\n");
  const std::string a = write("a.yaml", "include: b.yaml\n");
  const std::vector<std::string> cycle = messages(YamlDocument::load(a));
  ASSERT_EQ(cycle.size(), 1u);
  EXPECT_EQ(cycle[0], (dir_ / "c.yaml").string() + ":1:10: include = b.yaml: include cycle: b.yaml -> c.yaml -> b.yaml");
  const std::string self = write("self.yaml", "x: 1\ninclude: self.yaml\n");
  EXPECT_THAT(messages(YamlDocument::load(self)),
              ElementsAre(self + ":2:10: include = self.yaml: include cycle: self.yaml -> self.yaml"));
  const std::string bad = write("bad.yaml", "include: [1]\n");
  EXPECT_THAT(messages(YamlDocument::load(bad)), ElementsAre(bad + ":1:1: include = [...]: expected a file name"));
}

// An included file that is not YAML of hexbench's may be anyone's (include: /etc/shadow): it is
// said at the line that includes it, and nothing of its content is printed (a line of a foreign
// file used to be).
TEST_F(YamlIncludes, AnIncludedFileThatIsNotYamlIsSaidWhereItIsIncludedWithoutItsContent) {
  write("junk.yaml", "a: [1, 2\n");
  write("notes.txt", "the secret text\n");
  write("list.txt", "- the secret item\n");
  write("notes.yaml", "the secret text\n");
  write("list.yaml", "- the secret item\n");
  for (const char* name : {"notes.txt", "passwd"}) {  // not YAML by name: not read at all
    const std::string top = write("top.yaml", "x_mm: 1\ninclude: " + std::string(name) + "\n");
    EXPECT_THAT(messages(YamlDocument::load(top)),
                ElementsAre(top + ":2:10: include = " + name + ": includes only a .yaml or .yml file (a hexapod description or a part of one)"));
  }
  for (const char* name : {"junk.yaml", "notes.yaml", "list.yaml"}) {
    const std::string top = write("top.yaml", "x_mm: 1\ninclude: " + std::string(name) + "\n");
    const std::vector<std::string> m = messages(YamlDocument::load(top));
    ASSERT_EQ(m.size(), 1u) << name;
    EXPECT_EQ(m[0].rfind(top + ":2:10: include = " + name + ": the included file " + (dir_ / name).string(), 0), 0u) << m[0];
    EXPECT_THAT(m[0], ::testing::Not(HasSubstr("secret"))) << m[0];
  }
  EXPECT_THAT(messages(YamlDocument::load((dir_ / "top.yaml").string())), ElementsAre(HasSubstr("found a list")));
}

TEST_F(YamlIncludes, ASecondIncludeInOneMapIsRefused) {
  write("a.yaml", "a_mm: 1\n");
  write("b.yaml", "b_mm: 1\n");
  const std::string top = write("top.yaml", "include: a.yaml\ninclude: b.yaml\n");
  EXPECT_THAT(messages(YamlDocument::load(top)),
              ElementsAre(top + ":2:1: include = b.yaml: a second include in one map (the first is at line 1): a map includes "
                                "one file; let the included file include the other"));
}

TEST(YamlReader, ThrowIfProblemsCarriesThemAll) {
  YamlDocument doc = YamlDocument::parse("a_mm: x\nb_mm: y\n", "t.yaml");
  YamlMap root = doc.root();
  root.quantity("a_mm", Range::any());
  root.quantity("b_mm", Range::any());
  try {
    doc.throwIfProblems();
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.problems().size(), 2u);
    EXPECT_STREQ(e.what(),
                 "t.yaml:1:7: a_mm = x: expected a number, found \"x\"\n"
                 "t.yaml:2:7: b_mm = y: expected a number, found \"y\"");
  }
}

}  // namespace
}  // namespace hexbench::sim
