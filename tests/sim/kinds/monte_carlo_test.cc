// The monte_carlo kind (issue 14): draws that depend on (seed, sample) alone, the nominal against
// the table3 kind, one drawn value against a hexapod built without YAML, failed samples kept, and
// bad input said before any sampling.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "common/config_error.h"
#include "common/units.h"
#include "sim/config/hexapod_reader.h"
#include "sim/kinds/table3_moves.h"
#include "sim/kinds/scenario.h"
#include "sim/report/plot.h"

namespace hexbench::sim {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

const std::string kScenarios = std::string(HEXBENCH_SOURCE_DIR) + "/scenarios/";

std::string study(const std::string& parameters, int seed = 3) {
  return "schema_version: 1\nkind: monte_carlo\nhexapod: " + kScenarios + "hexapod.yaml\nseed: " + std::to_string(seed) +
         "\nparameters:\n" + parameters;
}

Scenario load(const std::string& text) { return parseScenario(text, kScenarios + "probe.yaml"); }

const SampledJob& sampled(const Scenario& s) { return dynamic_cast<const SampledJob&>(*s.job); }

const std::string kJointsAndHinges =
    "  samples: 8\n  metrics: [table3]\n  vary:\n"
    "    - {key: 'geometry.joints.base_mm[*][*]', distribution: normal, sigma_um: 20}\n"
    "    - {key: 'legs[*].hinge_platform.bending_stiffness_Nm_per_rad', distribution: uniform, half_width_percent: 10}\n"
    "    - {key: 'payload.center_of_mass_mm[z]', distribution: truncated_normal, sigma_mm: 10, lower_mm: -10, upper_mm: 5}\n";

TEST(MonteCarlo, ASamplesRowDependsOnlyOnTheSeedAndItsIndex) {
  const Scenario s = load(study(kJointsAndHinges));
  const Json one_thread = sampled(s).sampleRows(0, 8, 1);
  const Json two_threads = sampled(s).sampleRows(0, 8, 2);
  EXPECT_EQ(one_thread.dump(), two_threads.dump());
  // Any subset, in any order of computing, gives the same rows.
  const Json middle = sampled(s).sampleRows(5, 7, 2);
  ASSERT_EQ(middle.size(), 2u);
  EXPECT_EQ(middle[0].dump(), one_thread[5].dump());
  EXPECT_EQ(middle[1].dump(), one_thread[6].dump());
  // Another seed, other draws.
  const Json other = sampled(load(study(kJointsAndHinges, 4))).sampleRows(5, 6, 1);
  EXPECT_NE(other[0]["values"][0], one_thread[5]["values"][0]);
  // 18 joint coordinates, 6 hinges, 1 centre of mass, then 8 metrics; all converged.
  ASSERT_EQ(one_thread[0]["values"].size(), 18u + 6u + 1u + 8u);
  for (const Json& row : one_thread) EXPECT_EQ(row["status"], "ok");
  // The truncated draws stay inside [300 - 10, 300 + 5] mm.
  for (const Json& row : one_thread) {
    EXPECT_GE(row["values"][24].get<double>(), 290.0);
    EXPECT_LE(row["values"][24].get<double>(), 305.0);
  }
}

TEST(MonteCarlo, TheNominalIsWhatTheTable3KindComputes) {
  const Scenario mc = load(study("  samples: 3\n  metrics: [table3, safety]\n  vary:\n"
                                 "    - {key: 'geometry.joints.platform_mm[*][*]', distribution: normal, sigma_um: 0}\n"));
  const ResultSet r = mc.job->run();
  const ResultTable& summary = r.table("summary");
  const ResultSet t3 = load("schema_version: 1\nkind: table3\nhexapod: " + kScenarios +
                            "hexapod.yaml\nparameters: {translation_mm: 6, rotation_deg: 0.6}\n").job->run();
  const ResultTable& table3 = t3.table("table3");
  // The worst of a table3 figure over one load's translation or rotation moves, rows by name.
  const auto worst = [&](bool loaded, bool translations, const char* name) {
    double w = 0.0;
    for (std::size_t row = 0; row < table3.rows.size(); ++row) {
      const char axis = table3.cell(row, "move").text.front();
      const bool translation = axis == 'x' || axis == 'y' || axis == 'z';
      if ((table3.cell(row, "load").text != "platform alone") == loaded && translation == translations)
        w = std::max(w, table3.cell(row, name).number);
    }
    return w;
  };
  const auto row_of = [&](const std::string& metric) {
    for (std::size_t row = 0; row < summary.rows.size(); ++row)
      if (summary.cell(row, "metric").text == metric) return row;
    ADD_FAILURE() << "no summary row " << metric;
    return std::size_t(0);
  };
  struct Expected {
    std::string metric;
    double value;
  };
  std::vector<Expected> expected;
  for (const bool loaded : {false, true}) {
    const std::string load = loaded ? "loaded_" : "alone_";
    expected.push_back({load + "max_translation_error_um", worst(loaded, true, "error_um")});
    expected.push_back({load + "max_parasitic_rotation_arcsec", worst(loaded, true, "parasitic_arcsec")});
    expected.push_back({load + "max_rotation_error_arcsec", worst(loaded, false, "error_arcsec")});
    expected.push_back({load + "max_parasitic_translation_um", worst(loaded, false, "parasitic_um")});
  }
  double safety = 1e300;
  for (std::size_t row = 0; row < table3.rows.size(); ++row) safety = std::min(safety, table3.cell(row, "min_safety_factor_at_pose").number);
  double largest = 0.0;
  for (const Expected& e : expected) largest = std::max(largest, std::abs(summary.cell(row_of(e.metric), "nominal").number - e.value));
  std::printf("nominal through the joints form vs table3: largest difference %.3g um or arcsec\n", largest);
  for (const Expected& e : expected) {
    // The same solves through the joints form of the same layout: measured 0 (the coordinates
    // written with 17 digits read back to the same bits here); 1e-9 um or arcsec allows another
    // libm's last bit in the layout's sines, which the solver's 1e-12 m steps would not hide.
    EXPECT_NEAR(summary.cell(row_of(e.metric), "nominal").number, e.value, 1e-9) << e.metric;
    // No spread: every sample is the nominal.
    EXPECT_NEAR(summary.cell(row_of(e.metric), "worst").number, e.value, 1e-9) << e.metric;
  }
  const std::size_t safety_row = row_of("min_safety_factor_at_moves");
  EXPECT_NEAR(summary.cell(safety_row, "nominal").number, safety, 1e-9);
}

// The drawn stiffness of one hinge, written into the YAML and read back, against the same hexapod
// built as structs: the Table 3 errors of the row and of the direct solves agree.
TEST(MonteCarlo, ADrawnValueReachesItsOwnHingeOnly) {
  const Scenario mc = load(study("  samples: 2\n  metrics: [table3]\n  vary:\n"
                                 "    - {key: 'legs[3].hinge_platform.bending_stiffness_Nm_per_rad', distribution: uniform, "
                                 "half_width_percent: 60}\n"));
  const Json rows = sampled(mc).sampleRows(0, 2, 1);
  const double drawn = rows[1]["values"][0].get<double>();
  EXPECT_GT(std::abs(drawn - 1.17e3), 1.0);
  HexapodConfig c = loadHexapodConfig(kScenarios + "hexapod.yaml");
  hinge::HingeModelParameters p = c.hinge.parameters();
  hinge::Matrix6d K = p.stiffness.matrix();
  K(hinge::kBendX, hinge::kBendX) = K(hinge::kBendY, hinge::kBendY) = drawn;
  p.stiffness = hinge::HingeStiffness::fromMatrix(K);
  c.legs[2].platform_hinge = hinge::HingeModel(p);
  ModelOptions loaded;
  const CompliantModel model(c, loaded), nominal(loadHexapodConfig(kScenarios + "hexapod.yaml"), loaded);
  ModelWorkspace workspace(model);
  double worst = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    kinematics::Pose desired = model.geometry().homePose();
    desired[axis] += 6e-3;
    const MoveResult r = summarize(workspace.solve(nominal.motorAngles(desired, true), desired), desired, axis);
    ASSERT_TRUE(r.converged);
    worst = std::max(worst, r.error_um);
  }
  // values: the drawn stiffness, then alone x4, loaded x4 (loaded_max_translation_error_um first).
  // The same solves, so the same bits up to the YAML's 17 digits of the drawn value: 1e-9 um.
  EXPECT_NEAR(rows[1]["values"][5].get<double>(), worst, 1e-9);
}

TEST(MonteCarlo, ASampleThatFailsIsKeptWithItsDrawsAndCounted) {
  // ±150 %: about a sixth of the draws give a negative bending stiffness, which the reader refuses.
  const Scenario mc = load(study("  samples: 12\n  metrics: [payload_sag]\n  vary:\n"
                                 "    - {key: hinge.bending_stiffness_Nm_per_rad, distribution: uniform, half_width_percent: 150}\n"));
  const ResultSet r = mc.job->run();
  const ResultTable& samples = r.table("samples");
  int failed = 0;
  for (std::size_t i = 0; i < samples.rows.size(); ++i) {
    const double drawn = samples.cell(i, "hinge.bending_stiffness_Nm_per_rad").number;
    if (drawn > 0.0) {
      EXPECT_EQ(samples.status[i], "ok") << drawn;
      EXPECT_TRUE(std::isfinite(samples.cell(i, "payload_sag_um").number));
      continue;
    }
    ++failed;
    EXPECT_THAT(samples.status[i], HasSubstr("the drawn hexapod is not valid"));
    EXPECT_THAT(samples.status[i], HasSubstr("hinge.bending_stiffness_Nm_per_rad: must be at least 0.01"));
    EXPECT_TRUE(std::isnan(samples.cell(i, "payload_sag_um").number));  // never a zero
  }
  ASSERT_GT(failed, 0);
  const ResultTable& summary = r.table("summary");
  EXPECT_EQ(summary.cell(0, "samples_not_ok").number, failed);
  EXPECT_EQ(summary.cell(0, "samples_used").number, 12 - failed);
  EXPECT_THAT(r.summary, HasSubstr(std::to_string(failed) + " not ok"));
}

TEST(MonteCarlo, SolvesThatFailAreNeverNumbers) {
  // One Newton iteration never meets the step tolerance: every solve fails, the nominal's too.
  const Scenario mc = parseScenario("schema_version: 1\nkind: monte_carlo\nhexapod: " + kScenarios +
                                        "hexapod.yaml\nsolver: {max_iterations: 1}\nparameters:\n  samples: 3\n"
                                        "  metrics: [table3, lateral_stiffness, payload_sag, first_mode]\n  vary:\n"
                                        "    - {key: 'payload.mass_kg', distribution: normal, sigma_kg: 10}\n",
                                    kScenarios + "probe.yaml");
  const ResultSet r = mc.job->run();
  ASSERT_GT(r.solves, 0);
  EXPECT_EQ(r.failed_solves, r.solves);
  const ResultTable& samples = r.table("samples");
  for (std::size_t i = 0; i < samples.rows.size(); ++i) {
    EXPECT_THAT(samples.status[i], HasSubstr("not converged"));
    EXPECT_TRUE(std::isfinite(samples.cell(i, "payload.mass_kg").number));  // the draw is kept
    for (std::size_t k = 2; k < samples.columns.size(); ++k)
      EXPECT_TRUE(std::isnan(samples.rows[i][k].number)) << samples.columns[k].name;
  }
  const ResultTable& summary = r.table("summary");
  for (std::size_t m = 0; m < summary.rows.size(); ++m) {
    EXPECT_THAT(summary.status[m], HasSubstr("no sample ok; nominal hexapod: "));
    for (const char* statistic : {"nominal", "mean", "p95", "worst", "within_requirement_percent"})
      EXPECT_TRUE(std::isnan(summary.cell(m, statistic).number)) << summary.cell(m, "metric").text << " " << statistic;
  }
  EXPECT_THAT(r.summary, HasSubstr("3 samples, 3 not ok (3 not converged)"));
  EXPECT_THAT(r.summary, Not(HasSubstr("P95")));
  // The histograms still draw, each empty panel saying so; no tornado (no sample to rank).
  ASSERT_EQ(r.plots.size(), 1u);
  const std::string folder = ::testing::TempDir() + "/hexbench_mc_failed_plots";
  std::filesystem::create_directories(folder);
  for (const Plot& p : r.plots) {
    const PlotOutcome drawn = renderPlot(p, folder);
    EXPECT_EQ(drawn.status, PlotOutcome::Status::kDrawn) << p.name << ": " << drawn.message;
  }
  std::filesystem::remove_all(folder);
}

TEST(MonteCarlo, DrawsFollowTheirDistributionInTheKeysUnit) {
  // sigma 20 um on a key in mm: 0.02 mm; 300 samples of the cheapest metric.
  const Scenario mc = load(study("  samples: 300\n  metrics: [payload_sag]\n  vary:\n"
                                 "    - {key: 'geometry.joints.base_mm[1][x]', distribution: normal, sigma_um: 20}\n"
                                 "    - {key: 'payload.mass_kg', distribution: uniform, half_width_kg: 60}\n"));
  const ResultSet r = mc.job->run();
  const ResultTable& inputs = r.table("inputs");
  const auto row_of = [&](const std::string& input) {
    for (std::size_t row = 0; row < inputs.rows.size(); ++row)
      if (inputs.cell(row, "input").text == input) return row;
    ADD_FAILURE() << "no input " << input;
    return std::size_t(0);
  };
  const std::size_t joint = row_of("geometry.joints.base_mm[1][x]"), mass = row_of("payload.mass_kg");
  // Standard errors at n = 300: mean sigma/sqrt(n) = 0.0012 mm, std about sigma/sqrt(2n) = 0.0008 mm;
  // for the uniform, std w/sqrt(3) = 34.6 kg, mean error 2.0 kg. Four standard errors allowed.
  EXPECT_NEAR(inputs.cell(joint, "drawn_mean").number, inputs.cell(joint, "nominal").number, 4 * 0.02 / std::sqrt(300.0));
  EXPECT_NEAR(inputs.cell(joint, "drawn_std").number, 0.02, 4 * 0.02 / std::sqrt(600.0));
  EXPECT_NEAR(inputs.cell(mass, "drawn_mean").number, 1200.0, 4 * 34.64 / std::sqrt(300.0));
  EXPECT_NEAR(inputs.cell(mass, "drawn_std").number, 60.0 / std::sqrt(3.0), 4 * 34.64 / std::sqrt(600.0));
  // The payload's mass drives its sag: the rank correlation is close to one.
  const ResultTable& top = r.table("sensitivity_top");
  EXPECT_EQ(top.cell(0, "input").text, "payload.mass_kg");
  EXPECT_GT(top.cell(0, "spearman_rho").number, 0.95);
}

TEST(MonteCarlo, BadInputIsSaidWithFileLineAndValueBeforeSampling) {
  const auto problems = [](const std::string& vary, const std::string& samples = "4") {
    try {
      load(study("  samples: " + samples + "\n  metrics: [payload_sag]\n  vary:\n" + vary));
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no problem");
  };
  EXPECT_THAT(problems("    - {key: '', distribution: normal, sigma_value: 1}\n"), HasSubstr("the key path is empty"));
  EXPECT_THAT(problems("    - {key: 'geometry.joints.base_mm[1][x]', distribution: normal, sigma_um: 1}\n"
                       "    - {key: 'geometry.base_radius_mm', distribution: normal, sigma_um: 1}\n"),
              HasSubstr("so the layout is varied as joints: vary its joints or its symmetric keys, not both"));
  EXPECT_THAT(problems("    - {key: 'payload.center_of_mass_mm[x]', distribution: truncated_normal, mean_mm: 1e-30, sigma_mm: 1, "
                       "lower_percent: -1e-300, upper_percent: 1e-300}\n"),
              HasSubstr("leaves no room about the mean"));
  EXPECT_THAT(problems("    - {key: 'legs[*].hinge_base.bending_stiffness_Nm_per_rad', distribution: normal, sigma_Nm_per_rad: 1e12}\n"),
              HasSubstr("parameters.vary[0].key = legs[1].hinge_base.bending_stiffness_Nm_per_rad: with every varied value at its "
                        "mean plus about half its spread"));
  EXPECT_THAT(problems("    - {key: 'hinge.bendin_stiffness_Nm_per_rad', distribution: normal, sigma_percent: 5}\n"),
              HasSubstr("probe.yaml:9:8: parameters.vary[0].key = hinge.bendin_stiffness_Nm_per_rad: 'hinge.bendin_stiffness_Nm_per_rad' is not in the hexapod"));
  EXPECT_THAT(problems("    - {key: 'payload.mass_kg', distribution: normal, sigma_kg: -1}\n"),
              HasSubstr("probe.yaml:9:64: parameters.vary[0].sigma_kg = -1: must be at least 0 kg"));
  EXPECT_THAT(problems("    - {key: 'payload.mass_kg', distribution: truncated_normal, sigma_kg: 10, lower_kg: 5, upper_kg: 20}\n"),
              HasSubstr("excludes the mean"));
  EXPECT_THAT(problems("    - {key: 'payload.mass_kg', distribution: normal, sigma_mm: 10}\n"),
              HasSubstr("probe.yaml:9:54: parameters.vary[0].sigma_mm = 10: is not in a unit of mass_kg (kg)"));
  EXPECT_THAT(problems("    - {key: 'payload.mass_kg', distribution: uniform, sigma_kg: 10}\n"),
              HasSubstr("a uniform distribution needs half_width_<unit>"));
  EXPECT_THAT(problems("    - {key: 'payload.mass_kg', distribution: normal, sigma_kg: 10}\n"
                       "    - {key: 'payload.mass_kg', distribution: normal, sigma_kg: 10}\n"),
              HasSubstr("probe.yaml:10:8: parameters.vary[1].key = payload.mass_kg: 'payload.mass_kg' is varied already (" + kScenarios + "probe.yaml:9)"));
  EXPECT_THAT(problems("    - {key: 'payload.mass_kg', distribution: normal, sigma_kg: 10}\n", "0"),
              HasSubstr("parameters.samples = 0"));
  EXPECT_THAT(problems("    - {key: 'legs[2].drive.screw_lead_mm', distribution: normal, sigma_percent: 1}\n"),
              HasSubstr("drive has none to start from"));
  // A percentage of a mean of 0 (x and y of the centre of mass) would be no spread at all.
  EXPECT_THAT(problems("    - {key: 'payload.center_of_mass_mm[*]', distribution: normal, sigma_percent: 5}\n"),
              HasSubstr("sigma_percent = 5: is a percentage of payload.center_of_mass_mm[x]'s mean, which is 0"));
  EXPECT_THAT(problems("    - {key: 'payload.center_of_mass_mm[*]', distribution: uniform, half_width_mm: 5, mean_mm: 10}\n"),
              HasSubstr("one mean for the 3 values the key addresses"));
  EXPECT_THAT(problems("    - {key: 'payload.mass_kg', distribution: normal, sigma_kg: 5, mean_percent: 10}\n"),
              HasSubstr("mean_percent = 10: is not in a unit of mass_kg (kg)"));
  // A whole-number key cannot take a continuous distribution: said before sampling.
  EXPECT_THAT(problems("    - {key: 'drive.encoder_counts_per_rev', distribution: normal, sigma_percent: 1}\n"),
              HasSubstr("parameters.vary[0].key = drive.encoder_counts_per_rev: with every varied value at its mean plus "
                        "about half its spread (10051.4) the hexapod does not read: must be a whole number"));
  EXPECT_THAT(problems("    - {key: 'hinge.bending_stiffness_Nm_per_rad', distribution: normal, sigma_percent: 1, mean_Nm_per_rad: -5}\n"),
              HasSubstr("vary[0].key = hinge.bending_stiffness_Nm_per_rad: with every varied value at its mean (-5) the "
                        "hexapod does not read: must be at least 0.01"));
  EXPECT_THAT(problems("    - {key: 'payload.mass_kg.value', distribution: normal, sigma_kg: 1}\n"),
              HasSubstr("'payload.mass_kg' is not a section: it has no key 'value'"));  // plain in the default hexapod
  EXPECT_THAT(problems("    - {key: 'platform.mass_kg.value', distribution: normal, sigma_kg: 1}\n"),
              HasSubstr("address the number itself, not the value inside its {value, assumption}"));
  // Keys of metrics that are not chosen change nothing: refused.
  try {
    load(study("  samples: 2\n  metrics: [payload_sag]\n  translation_mm: 6\n  vary:\n"
               "    - {key: 'payload.mass_kg', distribution: normal, sigma_kg: 10}\n"));
    ADD_FAILURE() << "translation_mm without a metric that moves was accepted";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("parameters.translation_mm = 6: is used by the table3, table3_compensated and safety metrics only"));
  }
}

}  // namespace
}  // namespace hexbench::sim
