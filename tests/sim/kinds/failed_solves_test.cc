// A solve that does not converge is never a number: in every kind that solves the compliant
// model, with the solver held to one Newton iteration, every output of a failed solve is empty,
// its row says why, and the summary counts the failures.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "sim/kinds/scenario.h"

namespace hexbench::sim {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

struct Case {
  const char* kind;
  const char* parameters;
  std::set<std::string> inputs;  // columns that hold inputs or references, numbers even when a solve fails
};

class FailedSolves : public ::testing::TestWithParam<Case> {};

TEST_P(FailedSolves, AreEmptyCellsWithAStatusAndACount) {
  const Case& c = GetParam();
  const std::string text = std::string("schema_version: 1\nkind: ") + c.kind + "\nhexapod: " + HEXBENCH_SOURCE_DIR +
                           "/scenarios/hexapod.yaml\nsolver: {max_iterations: 1}\nparameters: " + c.parameters + "\n";
  const Scenario scenario = parseScenario(text, std::string(HEXBENCH_SOURCE_DIR) + "/scenarios/stuck.yaml");
  const ResultSet r = scenario.job->run();
  ASSERT_GT(r.solves, 0);
  EXPECT_EQ(r.failed_solves, r.solves);  // one iteration never meets the step tolerance
  EXPECT_THAT(r.fullSummary(), HasSubstr(std::to_string(r.solves) + " of " + std::to_string(r.solves) +
                                         " solves did not converge"));
  // Nor is the summary made of the failed solves' numbers (helix once said "largest position
  // error 0.00 um" when no solve had converged).
  EXPECT_THAT(r.summary, Not(HasSubstr("0.00"))) << r.summary;
  if (std::string(c.kind) == "table3") {
    EXPECT_THAT(r.summary, HasSubstr("no move converged"));  // not "0 of 12 moves within the bounds"
  }
  for (const ResultTable& t : r.tables) {
    for (std::size_t row = 0; row < t.rows.size(); ++row) {
      EXPECT_NE(t.status[row], "ok") << t.name << " row " << row;
      for (std::size_t k = 0; k < t.columns.size(); ++k) {
        const Cell& cell = t.rows[row][k];
        if (cell.is_text || c.inputs.count(t.columns[k].name) > 0) continue;
        EXPECT_FALSE(std::isfinite(cell.number))
            << t.name << " row " << row << " column " << t.columns[k].name << " = " << cell.number;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    EveryCompliantKind, FailedSolves,
    ::testing::Values(
        Case{"table3", "{translation_mm: 6, rotation_deg: 0.6}", {"required_um", "required_arcsec", "safety_factor_at_stop", "required_min_safety_factor"}},
        Case{"lateral_stiffness", "{max_force_N: 1000, steps: 1, payload: on}",
             {"force_N", "reference_simulated_N_per_um", "reference_measured_N_per_um", "analytic_ideal_hinges_N_per_um",
              "required_min_N_per_um"}},
        Case{"helix", "{steps: 100}", {"t", "x_mm", "y_mm", "z_mm"}},
        Case{"elevation_sweep", "{step_deg: 45}", {"elevation_deg"}},
        Case{"hinge_sweep",
             "{sweep: [{stiffness: bending, from_factor: 0.5, to_factor: 2}], points: 2, spacing: log, payload: both, "
             "translation_mm: 6, rotation_deg: 0.6}",
             {"factor", "value_Nm_per_rad", "value_N_per_m", "requirement", "safety_factor_at_stop"}},
        Case{"resolution",
             "{translation_axis: x, rotation_axis: gamma, translation_step_um: 0.3, rotation_step_arcsec: 0.5, "
             "segments: 2, sample_time_s: 0.1, settle_time_s: 1, sensors: {resolution_um: 0.03, linear_error_ratio: 3e-4, "
             "range_mm: 2, noise_um: 0.01, sample_rate_Hz: 100, gross_error_probability: 0.002, gross_error_um: 1, "
             "rotation_lever_mm: 300, vibration_um: 0.02, thermal_drift_K_per_s: 1e-5, thermal_gradient_ratio: 0.5}}",
             {"step", "reference", "required_max"}},
        Case{"repeatability",
             "{translation_axis: x, rotation_axis: gamma, translation_step_mm: 0.5, rotation_step_arcsec: 1250, "
             "cycles: 2, sample_time_s: 0.1, settle_time_s: 1, sensors: {resolution_um: 0.03, linear_error_ratio: 3e-4, "
             "range_mm: 2, noise_um: 0.01, sample_rate_Hz: 100, gross_error_probability: 0.002, gross_error_um: 1, "
             "rotation_lever_mm: 150, vibration_um: 0.02, thermal_drift_K_per_s: 1e-5, thermal_gradient_ratio: 0.5}}",
             {"step", "reference_plus_minus", "required_plus_minus"}}),
    [](const ::testing::TestParamInfo<Case>& param) { return std::string(param.param.kind); });

}  // namespace
}  // namespace hexbench::sim
