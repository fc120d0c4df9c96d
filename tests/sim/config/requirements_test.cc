// A hexapod file's requirements and references (sim/config/requirements.h): their forms, their
// sources, a load case's own replacing the shared one, and the problems of bad ones said with file,
// line, key, value and unit.
#include "sim/config/requirements.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/paper.h"
#include "common/units.h"
#include "sim/config/hexapod_reader.h"
#include "sim/config/requirements_reader.h"

namespace hexbench::sim {
namespace {

using ::testing::HasSubstr;

struct Read {
  Requirements requirements;
  std::vector<std::string> problems;
};

Read read(const std::string& text) {
  YamlDocument document = YamlDocument::parse(text, "r.yaml");
  YamlMap root = document.root();
  Read r{readRequirements(document, root), {}};
  root.claimAll();
  for (const ConfigProblem& p : document.problems()) r.problems.push_back(p.format());
  return r;
}

TEST(Requirements, ANumberOrAListPerAxisWithItsUnitAndSource) {
  const Read r = read(
      "requirements:\n"
      "  translation_error_max_um: {value: [4, 4, 17.2], source: \"budget rev. B\"}\n"
      "  rotation_error_max_arcsec: 0.65\n"
      "  lateral_stiffness_min_N_per_um: {value: 80, source: \"spec 4.2\"}\n"
      "  workspace_rotation_min_deg: [0.6, 0.6, 1.0]\n");
  ASSERT_TRUE(r.problems.empty()) << r.problems.front();
  const Requirement* z = r.requirements.find(Quantity::kTranslationError, LoadCase::kWithPayload, 2);
  ASSERT_NE(z, nullptr);
  EXPECT_DOUBLE_EQ(z->value, 17.2 * units::kUm);
  EXPECT_EQ(z->source, "budget rev. B");
  EXPECT_EQ(z->key, "requirements.translation_error_max_um[2]");
  EXPECT_EQ(z->what(), "translation error of the z moves");
  EXPECT_EQ(z->bound(), "at most 17.2 um (budget rev. B)");
  // A number is every axis's, and has no source unless it says one.
  const Requirement* gamma = r.requirements.find(Quantity::kRotationError, LoadCase::kPlatformAlone, 5);
  ASSERT_NE(gamma, nullptr);
  EXPECT_EQ(gamma->axis, -1);
  EXPECT_DOUBLE_EQ(gamma->value, 0.65 * units::kArcsec);
  EXPECT_EQ(gamma->source, "");
  const Requirement* lateral = r.requirements.find(Quantity::kLateralStiffness, LoadCase::kPlatformAlone);
  ASSERT_NE(lateral, nullptr);
  EXPECT_DOUBLE_EQ(lateral->value, 80 * units::kNPerUm);
  EXPECT_TRUE(lateral->met(80 * units::kNPerUm));
  EXPECT_FALSE(lateral->met(79.9 * units::kNPerUm));
  EXPECT_DOUBLE_EQ(r.requirements.find(Quantity::kWorkspaceRotation, LoadCase::kPlatformAlone, 5)->value, 1.0 * units::kDeg);
  // Nothing declared, nothing found.
  EXPECT_EQ(r.requirements.find(Quantity::kFirstMode, LoadCase::kWithPayload), nullptr);
  EXPECT_EQ(r.requirements.find(Quantity::kParasiticRotation, LoadCase::kWithPayload, 0), nullptr);
}

TEST(Requirements, ALoadCasesOwnReplacesTheSharedOne) {
  const Read r = read(
      "requirements:\n"
      "  translation_error_max_um: 4\n"
      "  first_mode_min_Hz: 40\n"
      "  with_payload:\n"
      "    translation_error_max_um: [5, 5, 20]\n");
  ASSERT_TRUE(r.problems.empty()) << r.problems.front();
  EXPECT_DOUBLE_EQ(r.requirements.find(Quantity::kTranslationError, LoadCase::kPlatformAlone, 2)->value, 4 * units::kUm);
  EXPECT_DOUBLE_EQ(r.requirements.find(Quantity::kTranslationError, LoadCase::kWithPayload, 2)->value, 20 * units::kUm);
  EXPECT_DOUBLE_EQ(r.requirements.find(Quantity::kTranslationError, LoadCase::kWithPayload, 0)->value, 5 * units::kUm);
  // Each applies once per load: the shared 4 um is not among the loaded case's.
  int loaded = 0;
  for (const Requirement* q : r.requirements.applying(LoadCase::kWithPayload))
    loaded += q->quantity == Quantity::kTranslationError ? 1 : 0;
  EXPECT_EQ(loaded, 3);
  EXPECT_DOUBLE_EQ(r.requirements.find(Quantity::kFirstMode, LoadCase::kWithPayload)->value, 40.0);
}

TEST(Requirements, BadOnesAreSaidWithFileLineKeyValueAndUnit) {
  const Read r = read(
      "requirements:\n"
      "  translation_error_max_um: -4\n"
      "  lateral_stiffness_min_N_per_um: [80, 80, 80]\n"
      "  translation_eror_max_um: 4\n"
      "  platform_alone:\n"
      "    hinge_safety_factor_min: 1.4\n"
      "  first_mode_min_Hz: {value: 40, source: \"\"}\n"
      "references:\n"
      "  lateral_stiffness_simulated_N_per_um: 139.71\n");
  ASSERT_EQ(r.problems.size(), 6u);
  EXPECT_THAT(r.problems[0], HasSubstr("r.yaml:2:29: requirements.translation_error_max_um = -4: must be at least 1e-06 µm"));
  // In the order of the quantity table, not of the file.
  EXPECT_THAT(r.problems[1], HasSubstr("r.yaml:7:42: requirements.first_mode_min_Hz.source: must be one line"));
  EXPECT_THAT(r.problems[2], HasSubstr("r.yaml:3:35: requirements.lateral_stiffness_min_N_per_um = [...]: expected a number"));
  EXPECT_THAT(r.problems[3], HasSubstr("requirements.platform_alone.hinge_safety_factor_min: the hinge safety factor "
                                       "requirement is one for both load cases"));
  EXPECT_THAT(r.problems[4], HasSubstr("r.yaml:4:3: requirements.translation_eror_max_um: unknown key (known here: "
                                       "compensated_rotation_max_arcsec, compensated_translation_max_um, first_mode_min_Hz"));
  EXPECT_THAT(r.problems[5], HasSubstr("r.yaml:9:41: references.lateral_stiffness_simulated_N_per_um = 139.71: a reference "
                                       "says where it was published"));
}

// `source` belongs to figures with a provenance: elsewhere it is a key hexbench would not use.
TEST(Requirements, ASourceIsTakenOnlyWhereItIsUsed) {
  YamlDocument document = YamlDocument::parse("a:\n  radius_mm: {value: 3, source: \"drawing 12\"}\n", "s.yaml");
  YamlMap a = document.root().map("a");
  (void)a.quantity("radius_mm", Range::any());
  ASSERT_EQ(document.problems().size(), 1u);
  EXPECT_THAT(document.problems()[0].format(), HasSubstr("a.radius_mm.source: unknown key in a value wrapper (only 'value' and 'assumption')"));
}

// The default hexapod declares the paper's requirements and references, each with its section,
// against common/paper.h (written independently of the file).
TEST(Requirements, TheDefaultHexapodDeclaresThePapersFiguresWithTheirSections) {
  const Requirements r = loadHexapodConfig(std::string(HEXBENCH_SOURCE_DIR) + "/scenarios/hexapod.yaml").requirements;
  EXPECT_EQ(r.bounds.size(), 14u);
  for (const Requirement& q : r.bounds) EXPECT_THAT(q.source, HasSubstr("paper section")) << q.key;
  const auto value = [&](Quantity q, LoadCase l, int axis = -1) { return r.find(q, l, axis)->reported(); };
  EXPECT_DOUBLE_EQ(value(Quantity::kParasiticTranslation, LoadCase::kWithPayload, 3), paper::kRotationMoveParasiticLoaded.value);
  EXPECT_DOUBLE_EQ(value(Quantity::kHingeSafetyFactor, LoadCase::kWithPayload), paper::kRequiredSafetyFactor.value);
  EXPECT_DOUBLE_EQ(value(Quantity::kResolutionTranslation, LoadCase::kWithPayload, 0), 0.5);  // section 6.3's need
  EXPECT_DOUBLE_EQ(value(Quantity::kRepeatabilityRotation, LoadCase::kWithPayload, 5), paper::kRotationRepeatability.value);
  ASSERT_EQ(r.references.size(), 7u);
  EXPECT_DOUBLE_EQ(r.reference(ReferenceId::kLateralStiffnessMeasuredY)->reported(), paper::kMeasuredLateralStiffnessY.value);
  EXPECT_DOUBLE_EQ(r.reference(ReferenceId::kResolutionTranslation)->reported(), paper::kTranslationResolution.value);
  EXPECT_EQ(r.reference(ReferenceId::kLateralStiffnessSimulated)->quoted(), "139.71 N/um (paper section 5, simulated)");
}

}  // namespace
}  // namespace hexbench::sim
