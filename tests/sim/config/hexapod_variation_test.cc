// Key paths into a hexapod description (sim/config/hexapod_variation.h).
#include "sim/config/hexapod_variation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sim/config/hexapod_reader.h"

namespace hexbench::sim {
namespace {

using ::testing::HasSubstr;

const std::string kHexapod = std::string(HEXBENCH_SOURCE_DIR) + "/scenarios/hexapod.yaml";

YAML::Node defaultTree() { return YamlDocument::load(kHexapod).resolved(); }

HexapodConfig read(const YAML::Node& tree) {
  YamlDocument document = YamlDocument::fromTree(tree, "test");
  YamlMap root = document.root();
  HexapodConfig c = readHexapodConfig(document, root);
  document.throwIfProblems();
  return c;
}

TEST(HexapodVariation, AddressesPlainWrappedListedAndPerLegValues) {
  const YAML::Node tree = defaultTree();
  const Addressed bending = addressValues(tree, "hinge.bending_stiffness_Nm_per_rad");
  ASSERT_EQ(bending.values.size(), 1u) << bending.problem;
  EXPECT_EQ(bending.values[0].nominal, 1.17e3);
  EXPECT_EQ(bending.values[0].key, "bending_stiffness_Nm_per_rad");
  // A wrapped list ({value, assumption}), by component.
  const Addressed com = addressValues(tree, "payload.center_of_mass_mm[*]");
  ASSERT_EQ(com.values.size(), 3u) << com.problem;
  EXPECT_EQ(com.values[2].path, "payload.center_of_mass_mm[z]");
  EXPECT_EQ(com.values[2].nominal, 300.0);
  // A leg without a `legs` entry starts from the shared value.
  const Addressed legs = addressValues(tree, "legs[*].hinge_platform.axial_stiffness_N_per_m");
  ASSERT_EQ(legs.values.size(), 6u) << legs.problem;
  EXPECT_EQ(legs.values[3].path, "legs[4].hinge_platform.axial_stiffness_N_per_m");
  EXPECT_EQ(legs.values[3].nominal, 3.15e8);
}

TEST(HexapodVariation, SaysWhyAPathAddressesNothing) {
  const YAML::Node tree = defaultTree();
  EXPECT_THAT(addressValues(tree, "hinge.bendin_stiffness_Nm_per_rad").problem,
              HasSubstr("'hinge.bendin_stiffness_Nm_per_rad' is not in the hexapod (hinge has: material, axial_stiffness_N_per_m"));
  EXPECT_THAT(addressValues(tree, "payload.center_of_mass_mm").problem, HasSubstr("is a list: give a position"));
  EXPECT_THAT(addressValues(tree, "payload.center_of_mass_mm[4]").problem, HasSubstr("has 3 entries: there is no [4]"));
  EXPECT_THAT(addressValues(tree, "legs[7].drive.harmonic_ratio").problem, HasSubstr("a hexapod has legs 1 to 6"));
  EXPECT_THAT(addressValues(tree, "legs[2].hinge.bending_stiffness_Nm_per_rad").problem, HasSubstr("a leg has no section 'hinge'"));
  EXPECT_THAT(addressValues(tree, "legs[2].actuator.axial_stiffness_N_per_m").problem,
              HasSubstr("leg 2 gives no axial_stiffness_N_per_m of its own, and actuator has none to start from"));
  EXPECT_THAT(addressValues(tree, "hinge.material").problem, HasSubstr("is not a number"));
  EXPECT_THAT(addressValues(tree, "hinge.[1]").problem, HasSubstr("a key name is missing"));
  EXPECT_THAT(addressValues(tree, "geometry.joints.base_mm[*][*]").problem, HasSubstr("'geometry.joints' is not in the hexapod"));
}

TEST(HexapodVariation, WrittenValuesReachTheirHingeLegAndComponentOnly) {
  YAML::Node tree = YAML::Clone(defaultTree());
  writeValue(tree, "legs[3].hinge_platform.bending_stiffness_Nm_per_rad", 2.5e3);
  writeValue(tree, "payload.center_of_mass_mm[x]", 7.25);
  writeValue(tree, "hinge.axial_stiffness_N_per_m", 3.0e8);
  const HexapodConfig c = read(tree);
  EXPECT_EQ(c.platformHinge(2).parameters().stiffness(hinge::kBendX, hinge::kBendX), 2.5e3);
  EXPECT_EQ(c.platformHinge(1).parameters().stiffness(hinge::kBendX, hinge::kBendX), 1.17e3);
  EXPECT_EQ(c.baseHinge(2).parameters().stiffness(hinge::kBendX, hinge::kBendX), 1.17e3);
  // The leg's own hinge keeps the shared values it does not replace.
  EXPECT_EQ(c.platformHinge(2).parameters().stiffness(hinge::kAxial, hinge::kAxial), 3.0e8);
  EXPECT_DOUBLE_EQ(c.payload.center_of_mass.x(), 7.25e-3);
  EXPECT_DOUBLE_EQ(c.payload.center_of_mass.z(), 0.3);
  EXPECT_EQ(c.hinge.parameters().stiffness(hinge::kAxial, hinge::kAxial), 3.0e8);
}

TEST(HexapodVariation, TheJointsFormIsTheSymmetricLayout) {
  const YAML::Node tree = defaultTree();
  const HexapodConfig symmetric = read(tree);
  const YAML::Node joints_tree = toJointsForm(tree, symmetric);
  const HexapodConfig joints = read(joints_tree);
  ASSERT_TRUE(joints.joints.has_value());
  const kinematics::ExplicitParameters a = symmetric.coordinates(), b = joints.coordinates();
  double worst = (a.home_pose - b.home_pose).cwiseAbs().maxCoeff();
  for (std::size_t i = 0; i < 6; ++i) {
    worst = std::max({worst, (a.p_BoBi_B[i] - b.p_BoBi_B[i]).cwiseAbs().maxCoeff(), (a.p_PoAi_P[i] - b.p_PoAi_P[i]).cwiseAbs().maxCoeff(),
                      (a.n_B[i].normalized() - b.n_B[i].normalized()).cwiseAbs().maxCoeff(),
                      (a.j_P[i].normalized() - b.j_P[i].normalized()).cwiseAbs().maxCoeff()});
  }
  // Written with 17 significant digits and read back through mm: a few 1e-17 m; axes rounded likewise.
  EXPECT_LT(worst, 1e-15);
  // A joint moved: its leg only, and P's origin stays where the layout put it.
  YAML::Node moved = YAML::Clone(joints_tree);
  const Addressed z = addressValues(moved, "geometry.joints.platform_mm[2][z]");
  ASSERT_EQ(z.values.size(), 1u) << z.problem;
  writeValue(moved, z.values[0].path, z.values[0].nominal + 0.02);
  const kinematics::ExplicitParameters m = read(moved).coordinates();
  EXPECT_NEAR(m.p_PoAi_P[1].z() - b.p_PoAi_P[1].z(), 20e-6, 1e-15);
  EXPECT_EQ(m.p_PoAi_P[0], b.p_PoAi_P[0]);
  EXPECT_EQ(m.home_pose, b.home_pose);
}

// A reader's key ("legs[0]...": the first entry of the list) in the key paths' terms (the leg's
// own number), and any other key as it is.
TEST(HexapodVariation, ReaderKeysAreSaidByLegNumber) {
  const YAML::Node tree = YAML::Load("legs:\n  - {leg: 4, drive: {encoder_counts_per_rev: 10}}\n  - {leg: 2}\n");
  EXPECT_EQ(keyPathOf(tree, "legs[0].drive.encoder_counts_per_rev"), "legs[4].drive.encoder_counts_per_rev");
  EXPECT_EQ(keyPathOf(tree, "legs[1]"), "legs[2]");
  EXPECT_EQ(keyPathOf(tree, "legs[7].drive"), "legs[7].drive");  // no such entry: as it is
  EXPECT_EQ(keyPathOf(tree, "hinge.bending_stiffness_Nm_per_rad"), "hinge.bending_stiffness_Nm_per_rad");
  EXPECT_EQ(keyPathOf(YAML::Load("{}"), "legs[0].x"), "legs[0].x");
}

// A number written once and used twice through an alias becomes two numbers: writing one leaves
// the other, and the copy shares nothing with the tree it came from.
TEST(HexapodVariation, AliasesBecomeValuesOfTheirOwn) {
  const YAML::Node tree = YAML::Load("a: &k {x: 1, list: [1, 2]}\nb: *k\n");
  YAML::Node copy = withoutAliases(tree);
  copy["a"]["x"] = 5;
  copy["b"]["list"][0] = 9;
  EXPECT_EQ(copy["b"]["x"].as<int>(), 1);
  EXPECT_EQ(copy["a"]["list"][0].as<int>(), 1);
  EXPECT_EQ(tree["a"]["x"].as<int>(), 1);
  EXPECT_EQ(copy["b"]["list"].Style(), YAML::EmitterStyle::Flow);  // a flow list stays one
}

}  // namespace
}  // namespace hexbench::sim
