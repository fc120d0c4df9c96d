// Scenario kinds that solve the compliant Simbody model.
#include <algorithm>
#include <cmath>

#include "kinematics/limits.h"
#include "kinematics/stiffness.h"
#include "common/units.h"
#include "sim/model/compliant_model.h"
#include "sim/kinds/compliant_scenarios.h"

namespace hexbench::sim {
namespace {

using kinematics::Pose;
using units::kArcsec;
using units::kDeg;
using units::kMm;
using units::kUm;

constexpr const char* kAxisNames[6] = {"x", "y", "z", "alpha", "beta", "gamma"};
const double kNan = std::numeric_limits<double>::quiet_NaN();

// The paper's bounds (section 5): [loaded][translation move?] → {bound in µm, bound in arcsec}.
// Translation moves: error (µm) and parasitic rotation (arcsec); rotation moves: parasitic
// translation (µm) and error (arcsec).
struct PaperBound {
  double um, arcsec;
};
PaperBound paperBound(bool loaded, bool translation) {
  if (translation) return loaded ? PaperBound{17.20, 0.65} : PaperBound{4.0, 0.6};
  return loaded ? PaperBound{17.16, 0.65} : PaperBound{1.3, 0.65};
}

// One commanded move on one axis, solved: the errors as the paper's Table 3 reports them.
struct MoveResult {
  bool converged = false;
  std::string status;  // "ok", or what went wrong
  Pose error = Pose::Zero();  // output − desired
  double error_um = kNan, error_arcsec = kNan;  // along the commanded axis
  double parasitic_um = 0.0, parasitic_arcsec = 0.0;  // largest of the other axes
  double min_safety_factor = kNan;
  double max_stress = kNan;  // Pa
  bool stop_engaged = false;
};

MoveResult summarize(const StaticSolution& s, const Pose& desired, int axis) {
  MoveResult r;
  r.converged = s.converged();
  if (!r.converged) {
    r.status = std::string(toString(s.status)) + ": " + s.message;
    return r;
  }
  r.status = "ok";
  r.error = s.pose - desired;
  for (int k = 0; k < 6; ++k) {
    const double v = std::abs(r.error[k]) / (k < 3 ? kUm : kArcsec);
    if (k == axis) (k < 3 ? r.error_um : r.error_arcsec) = v;
    else (k < 3 ? r.parasitic_um : r.parasitic_arcsec) = std::max(k < 3 ? r.parasitic_um : r.parasitic_arcsec, v);
  }
  r.min_safety_factor = std::numeric_limits<double>::infinity();
  r.max_stress = 0.0;
  for (const auto& h : s.hinges) {
    r.min_safety_factor = std::min(r.min_safety_factor, h.safety_factor);
    r.max_stress = std::max(r.max_stress, h.von_mises);
    r.stop_engaged = r.stop_engaged || h.stop_engaged;
  }
  if (r.stop_engaged) r.status = "a hinge is on its mechanical stop";
  return r;
}

MoveResult solveMove(ModelWorkspace& workspace, int axis, double amount, bool corrected) {
  const CompliantModel& model = workspace.model();
  Pose desired = model.geometry().homePose();
  if (axis >= 0) desired[axis] += amount;
  return summarize(workspace.solve(model.motorAngles(desired, corrected), desired), desired, axis);
}

// Lateral stiffness along x (axis 0) or y (1) at the platform origin from one push of `force`.
double pushStiffness(ModelWorkspace& workspace, int axis, double force) {
  const CompliantModel& model = workspace.model();
  const Pose home = model.geometry().homePose();
  const kinematics::Vector6d motors = model.motorAngles(home, true);
  workspace.setExternalLoad(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  const StaticSolution rest = workspace.solve(motors, home);
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  f[axis] = force;
  workspace.setExternalLoad(f, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  const StaticSolution pushed = workspace.solve(motors, home);
  workspace.setExternalLoad(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  if (!rest.converged() || !pushed.converged()) return kNan;
  return force / (pushed.pose[axis] - rest.pose[axis]) / units::kNPerUm;
}

class Table3Job : public ScenarioJob {
 public:
  Table3Job(HexapodConfig config, double translation, double rotation, double elevation)
      : config_(std::move(config)), translation_(translation), rotation_(rotation), elevation_(elevation) {}

  ResultSet run() const override {
    ResultSet result;
    for (const bool corrected : {true, false}) result.tables.push_back(table(corrected));
    int met = 0, total = 0;
    for (const auto& row : result.tables[0].rows) {
      ++total;
      met += row.back().text == "yes" ? 1 : 0;
    }
    result.summary = std::to_string(met) + " of " + std::to_string(total) +
                     " moves within the paper's bounds (with the passive-spiral correction)";
    return result;
  }

  void describeInputs(JsonWriter& json) const override {
    json.field("translation_mm", translation_ / kMm).field("rotation_deg", rotation_ / kDeg);
    json.field("elevation_deg", elevation_ / kDeg);
  }

 private:
  ResultTable table(bool corrected) const {
    ResultTable t;
    t.name = corrected ? "table3" : "table3_without_spiral_correction";
    t.title = corrected ? "Table 3: commanded moves with the passive-spiral correction"
                        : "The same moves commanded without the passive-spiral correction";
    // Deterministic to the solver's tolerance (1e-12 m and rad): 1e-6 µm and arcsec, far above it.
    const double tol = 1e-6;
    t.columns = {{"move", 0},
                 {"load", 0},
                 {"dx_um", 4, tol},
                 {"dy_um", 4, tol},
                 {"dz_um", 4, tol},
                 {"dalpha_arcsec", 4, tol},
                 {"dbeta_arcsec", 4, tol},
                 {"dgamma_arcsec", 4, tol},
                 {"error_um", 4, tol},
                 {"error_arcsec", 4, tol},
                 {"parasitic_um", 4, tol},
                 {"parasitic_arcsec", 4, tol},
                 {"paper_bound_um", 2},
                 {"paper_bound_arcsec", 2},
                 {"min_safety_factor", 3, 1e-6},
                 {"within_paper_bounds", 0}};
    for (const bool loaded : {false, true}) {
      ModelOptions options;
      options.payload = loaded;
      options.elevation = elevation_;
      CompliantModel model(config_, options);
      ModelWorkspace workspace(model);
      for (int axis = 0; axis < 6; ++axis) {
        const bool translation = axis < 3;
        const MoveResult r = solveMove(workspace, axis, translation ? translation_ : rotation_, corrected);
        const std::string move = std::string(kAxisNames[axis]) + " " +
                                 (translation ? hexbench::formatNumber(translation_ / kMm) + " mm"
                                              : hexbench::formatNumber(rotation_ / kDeg) + " deg");
        const std::string load = loaded ? "1.2 t payload" : "platform alone";
        const PaperBound bound = paperBound(loaded, translation);
        const bool meets = r.converged && (translation ? (r.error_um < bound.um && r.parasitic_arcsec < bound.arcsec)
                                                       : (r.parasitic_um < bound.um && r.error_arcsec < bound.arcsec));
        const Pose& e = r.error;
        const double nan_unless = r.converged ? 1.0 : kNan;
        t.addRow({Cell::of(move), Cell::of(load), Cell::of(nan_unless * e[0] / kUm), Cell::of(nan_unless * e[1] / kUm),
                  Cell::of(nan_unless * e[2] / kUm), Cell::of(nan_unless * e[3] / kArcsec),
                  Cell::of(nan_unless * e[4] / kArcsec), Cell::of(nan_unless * e[5] / kArcsec), Cell::of(r.error_um),
                  Cell::of(r.error_arcsec), Cell::of(nan_unless * r.parasitic_um), Cell::of(nan_unless * r.parasitic_arcsec),
                  Cell::of(bound.um), Cell::of(bound.arcsec), Cell::of(r.min_safety_factor),
                  Cell::of(std::string(r.converged ? (meets ? "yes" : "no") : "-"))},
                 r.status);
      }
    }
    t.notes = std::string("Output minus desired pose at static equilibrium under gravity (elevation ") +
              hexbench::formatNumber(elevation_ / kDeg) +
              " deg), motor angles from the rigid inverse kinematics" +
              (corrected ? " with the passive-spiral correction (eqs. 6-13)." : " WITHOUT the passive-spiral correction.") +
              " error is along the commanded axis; parasitic is the largest of the other translations or rotations. "
              "The paper's Table 3 values are not available; its bounds (section 5) are: 6 mm moves, error < 4.0 um and "
              "parasitic rotation < 0.6 arcsec without load, < 17.20 um and < 0.65 arcsec with 1.2 t; 0.6 deg moves, "
              "error < 0.65 arcsec and parasitic translation < 1.3 um without load, < 0.65 arcsec and < 17.16 um with "
              "1.2 t. The z errors include the sag of the structure under its weight, as the paper's do.";
    return t;
  }

  HexapodConfig config_;
  double translation_, rotation_, elevation_;
};

class Table3Kind : public ScenarioKind {
 public:
  std::string name() const override { return "table3"; }
  std::string summary() const override {
    return "the paper's Table 3: 6 mm and 0.6 deg moves on each axis, with and without payload, solved in the "
           "compliant model, with and without the passive-spiral correction";
  }
  std::unique_ptr<ScenarioJob> prepare(const ScenarioContext& context, YamlDocument& document,
                                       YamlMap& parameters) const override {
    const std::size_t before = document.problems().size();
    const double translation = parameters.quantity("translation_mm", Range::positive(1e3));
    const double rotation = parameters.quantity("rotation_deg", Range::positive(45));
    const double elevation = parameters.optionalQuantity("elevation_deg", Range::closed(0, 90)).value_or(90 * kDeg);
    parameters.finish();
    if (document.problems().size() != before) return nullptr;
    const kinematics::HexapodGeometry geometry = context.hexapod.geometry();
    for (int axis = 0; axis < 6; ++axis) {
      Pose pose = geometry.homePose();
      pose[axis] += axis < 3 ? translation : rotation;
      const kinematics::LimitReport limits = kinematics::checkLimits(geometry, pose);
      if (!limits.withinLimits()) {
        document.addProblem(parameters.mark(), parameters.path(), "",
                            std::string("the ") + kAxisNames[axis] + " move is outside the hexapod's limits: " +
                                limits.violations[0].describe());
        return nullptr;
      }
    }
    return std::make_unique<Table3Job>(context.hexapod, translation, rotation, elevation);
  }
};

// --- lateral_stiffness -------------------------------------------------------------------

class LateralStiffnessJob : public ScenarioJob {
 public:
  LateralStiffnessJob(HexapodConfig config, double max_force, int steps, bool payload)
      : config_(std::move(config)), max_force_(max_force), steps_(steps), payload_(payload) {}

  ResultSet run() const override {
    ModelOptions options;
    options.payload = payload_;
    CompliantModel model(config_, options);
    ModelWorkspace workspace(model);
    const Pose home = model.geometry().homePose();
    const kinematics::Vector6d motors = model.motorAngles(home, true);
    ResultTable points;
    points.name = "push_pull";
    points.title = "Push-pull at the platform origin";
    points.columns = {{"axis", 0}, {"force_N", 1, 1e-9}, {"displacement_um", 5, 1e-6}};
    ResultTable summary;
    summary.name = "lateral_stiffness";
    summary.title = "Lateral stiffness at the platform origin";
    summary.columns = {{"axis", 0}, {"hexbench_N_per_um", 3, 1e-6}, {"fit_r_squared", 9, 1e-9},
                       {"paper_simulated_N_per_um", 2}, {"paper_measured_N_per_um", 1},
                       {"analytic_ideal_hinges_N_per_um", 3, 1e-6}};
    std::string data;
    const kinematics::StiffnessSummary analytic = kinematics::stiffnessAt(
        model.geometry(), home,
        kinematics::Vector6d::Constant(kinematics::legAxialStiffness(
            config_.hinge.parameters().stiffness(hinge::kAxial, hinge::kAxial), config_.actuator_stiffness)),
        Eigen::Vector3d::Zero());
    double stiffness[2] = {0, 0};
    for (int axis = 0; axis < 2; ++axis) {
      // 0 → max → 0 in `steps` equal steps each way, as the paper's push-pull gauge (Fig. 14).
      std::vector<double> forces, displacements;
      double reference = 0.0;
      bool failed = false;
      for (int k = 0; k <= 2 * steps_; ++k) {
        const int level = k <= steps_ ? k : 2 * steps_ - k;
        const double force = max_force_ * level / steps_;
        Eigen::Vector3d f = Eigen::Vector3d::Zero();
        f[axis] = force;
        workspace.setExternalLoad(f, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
        const StaticSolution s = workspace.solve(motors, home);
        if (!s.converged()) {
          points.addRow({Cell::of(std::string(kAxisNames[axis])), Cell::of(force), Cell::of(kNan)},
                        std::string(toString(s.status)) + ": " + s.message);
          failed = true;
          continue;
        }
        if (k == 0) reference = s.pose[axis];
        const double d = (s.pose[axis] - reference) / kUm;
        forces.push_back(force);
        displacements.push_back(d);
        points.addRow({Cell::of(std::string(kAxisNames[axis])), Cell::of(force), Cell::of(d)});
        char line[64];
        std::snprintf(line, sizeof line, "%.9g %.9g\n", d, force);
        data += line;
      }
      data += "\n\n";
      workspace.setExternalLoad(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
      // Least-squares line force = k·d + c and its R².
      const double n = double(forces.size());
      double sd = 0, sf = 0, sdd = 0, sdf = 0, sff = 0;
      for (std::size_t i = 0; i < forces.size(); ++i) {
        sd += displacements[i];
        sf += forces[i];
        sdd += displacements[i] * displacements[i];
        sdf += displacements[i] * forces[i];
        sff += forces[i] * forces[i];
      }
      const double k = (n * sdf - sd * sf) / (n * sdd - sd * sd);
      const double c = (sf - k * sd) / n;
      double ss_res = 0, ss_tot = 0;
      for (std::size_t i = 0; i < forces.size(); ++i) {
        ss_res += std::pow(forces[i] - (k * displacements[i] + c), 2);
        ss_tot += std::pow(forces[i] - sf / n, 2);
      }
      stiffness[axis] = k;
      summary.addRow({Cell::of(std::string(kAxisNames[axis])), Cell::of(failed ? kNan : k),
                      Cell::of(failed ? kNan : 1.0 - ss_res / ss_tot), Cell::of(139.71), Cell::of(axis == 0 ? 131.6 : 133.0),
                      Cell::of((axis == 0 ? analytic.lateral_x : analytic.lateral_y) / units::kNPerUm)},
                     failed ? "a solve did not converge" : "ok");
    }
    summary.notes = std::string("Force along x or y at the platform origin, ") + (payload_ ? "with" : "without") +
                    " the payload, gravity at zenith, platform free to rotate; stiffness is the slope of a straight-line "
                    "fit over the loading and unloading points. Paper: 139.71 N/um simulated (section 5), 131.6 (x) and "
                    "133.0 (y) N/um measured (section 6.2). The analytic figure has ideal hinges and no screw back-drive.";
    // The sag of the payload that follows from the calibrated geometry: home command at zenith,
    // payload on minus payload off.
    ResultTable sag;
    sag.name = "payload_sag";
    sag.title = "Sag of the 1.2 t payload at zenith (home command)";
    sag.columns = {{"quantity", 0}, {"hexbench_um", 3, 1e-6}, {"paper_um", 2}};
    {
      ModelOptions off;
      off.payload = false;
      const CompliantModel unloaded(config_, off), loaded(config_, ModelOptions{});
      ModelWorkspace at_rest(unloaded), under_payload(loaded);
      const MoveResult a = solveMove(at_rest, -1, 0.0, true), b = solveMove(under_payload, -1, 0.0, true);
      const bool ok = a.converged && b.converged;
      sag.addRow({Cell::of(std::string("piston under the payload")), Cell::of(ok ? (b.error[2] - a.error[2]) / kUm : kNan),
                  Cell::of(-17.20)},
                 ok ? "ok" : "a solve did not converge");
      sag.notes = "A prediction of the calibrated default hexapod (its platform height is set so that the lateral "
                  "stiffness above is the paper's 139.7 N/um), set beside the paper's bound of 17.20 um for the 1.2 t "
                  "z error (section 5).";
    }
    ResultSet result;
    result.tables.push_back(std::move(summary));
    result.tables.push_back(std::move(sag));
    result.tables.push_back(std::move(points));
    Plot plot;
    plot.name = "lateral_stiffness";
    plot.title = "Lateral stiffness";
    plot.data = data;
    plot.script = "set xlabel 'displacement (um)'\nset ylabel 'force (N)'\nset key left top\nset grid\n"
                  "plot 'DATA' index 0 using 1:2 with linespoints title 'x', 'DATA' index 1 using 1:2 with linespoints title 'y'\n";
    result.plots.push_back(std::move(plot));
    char line[160];
    std::snprintf(line, sizeof line, "x %.2f N/um, y %.2f N/um (paper: 139.71 simulated, 131.6 / 133.0 measured)", stiffness[0],
                  stiffness[1]);
    result.summary = line;
    return result;
  }

  void describeInputs(JsonWriter& json) const override {
    json.field("max_force_N", max_force_).field("steps", steps_).field("payload", payload_);
  }

 private:
  HexapodConfig config_;
  double max_force_;
  int steps_;
  bool payload_;
};

class LateralStiffnessKind : public ScenarioKind {
 public:
  std::string name() const override { return "lateral_stiffness"; }
  std::string summary() const override {
    return "push-pull in x and y at the platform origin in the compliant model, straight-line fit and R^2 (Fig. 14)";
  }
  std::unique_ptr<ScenarioJob> prepare(const ScenarioContext& context, YamlDocument& document,
                                       YamlMap& parameters) const override {
    const std::size_t before = document.problems().size();
    const double max_force = parameters.quantity("max_force_N", Range::positive(1e6));
    const int steps = parameters.integer("steps", Range::closed(1, 1000));
    const std::string payload = parameters.choice("payload", {"on", "off"});
    parameters.finish();
    if (document.problems().size() != before) return nullptr;
    return std::make_unique<LateralStiffnessJob>(context.hexapod, max_force, steps, payload == "on");
  }
};

// --- helix -----------------------------------------------------------------------------------

class HelixJob : public ScenarioJob {
 public:
  HelixJob(HexapodConfig config, int steps) : config_(std::move(config)), steps_(steps) {}

  ResultSet run() const override {
    ResultSet result;
    Plot position, orientation;
    position.name = "helix_position_error";
    position.title = "Position error along the helix";
    orientation.name = "helix_orientation_error";
    orientation.title = "Orientation error along the helix";
    double worst[2] = {0, 0};
    for (const bool loaded : {false, true}) {
      ModelOptions options;
      options.payload = loaded;
      CompliantModel model(config_, options);
      ModelWorkspace workspace(model);
      ResultTable t;
      t.name = loaded ? "helix_payload" : "helix_platform_alone";
      t.title = std::string("Helix of eq. 14, ") + (loaded ? "1.2 t payload" : "platform alone");
      const double tol = 1e-6;
      t.columns = {{"t", 3, 1e-12},          {"x_mm", 4, 1e-9},      {"y_mm", 4, 1e-9},       {"z_mm", 4, 1e-9},
                   {"ex_um", 4, tol},        {"ey_um", 4, tol},      {"ez_um", 4, tol},       {"position_error_um", 4, tol},
                   {"ealpha_arcsec", 4, tol}, {"ebeta_arcsec", 4, tol}, {"egamma_arcsec", 4, tol},
                   {"orientation_error_arcsec", 4, tol}};
      t.in_report = false;
      for (int k = 0; k <= steps_; ++k) {
        const double s = double(k) / steps_;
        // eq. 14: x = −2cos(2πt), y = 2sin(2πt), z = 20t/7 (mm), no rotation.
        Pose desired = model.geometry().homePose();
        desired[0] += -2.0 * kMm * std::cos(2.0 * units::kPi * s);
        desired[1] += 2.0 * kMm * std::sin(2.0 * units::kPi * s);
        desired[2] += 20.0 / 7.0 * kMm * s;
        const MoveResult r = summarize(workspace.solve(model.motorAngles(desired, true), desired), desired, -1);
        const Pose& e = r.error;
        const double pos = r.converged ? e.head<3>().norm() / kUm : kNan;
        const double rot = r.converged ? e.tail<3>().norm() / kArcsec : kNan;
        worst[loaded] = std::max(worst[loaded], r.converged ? pos : 0.0);
        t.addRow({Cell::of(s), Cell::of((desired[0] - model.geometry().homePose()[0]) / kMm),
                  Cell::of((desired[1] - model.geometry().homePose()[1]) / kMm),
                  Cell::of((desired[2] - model.geometry().homePose()[2]) / kMm), Cell::of(e[0] / kUm), Cell::of(e[1] / kUm),
                  Cell::of(e[2] / kUm), Cell::of(pos), Cell::of(e[3] / kArcsec), Cell::of(e[4] / kArcsec),
                  Cell::of(e[5] / kArcsec), Cell::of(rot)},
                 r.status);
        char line[96];
        std::snprintf(line, sizeof line, "%.6g %.9g %.9g\n", s, pos, rot);
        position.data += line;
      }
      position.data += "\n\n";
      result.tables.push_back(std::move(t));
    }
    orientation.data = position.data;
    position.script = "set xlabel 't'\nset ylabel 'position error (um)'\nset grid\n"
                      "plot 'DATA' index 0 using 1:2 with lines title 'platform alone', 'DATA' index 1 using 1:2 with lines title '1.2 t payload'\n";
    orientation.script = "set xlabel 't'\nset ylabel 'orientation error (arcsec)'\nset grid\n"
                         "plot 'DATA' index 0 using 1:3 with lines title 'platform alone', 'DATA' index 1 using 1:3 with lines title '1.2 t payload'\n";
    result.plots.push_back(std::move(position));
    result.plots.push_back(std::move(orientation));
    result.tables[0].notes = "Trajectory of eq. 14 commanded with the rigid IK and the passive-spiral correction; errors are "
                             "output minus desired under gravity at zenith (so they include the sag). See the PNG plots "
                             "(like the paper's Fig. 9) and the CSV files.";
    char line[128];
    std::snprintf(line, sizeof line, "largest position error %.2f um alone, %.2f um with the payload", worst[0], worst[1]);
    result.summary = line;
    return result;
  }
  void describeInputs(JsonWriter& json) const override { json.field("steps", steps_); }

 private:
  HexapodConfig config_;
  int steps_;
};

class HelixKind : public ScenarioKind {
 public:
  std::string name() const override { return "helix"; }
  std::string summary() const override {
    return "the helix of eq. 14 in the compliant model, with and without payload: position and orientation error (Fig. 9)";
  }
  std::unique_ptr<ScenarioJob> prepare(const ScenarioContext& context, YamlDocument& document,
                                       YamlMap& parameters) const override {
    const std::size_t before = document.problems().size();
    const int steps = parameters.integer("steps", Range::closed(100, 100000));
    parameters.finish();
    if (document.problems().size() != before) return nullptr;
    return std::make_unique<HelixJob>(context.hexapod, steps);
  }
};

// --- elevation_sweep ---------------------------------------------------------------------------

class ElevationSweepJob : public ScenarioJob {
 public:
  ElevationSweepJob(HexapodConfig config, double step) : config_(std::move(config)), step_(step) {}

  ResultSet run() const override {
    ResultTable t;
    t.name = "elevation_sweep";
    t.title = "Home command against telescope elevation, 1.2 t payload";
    const double tol = 1e-6;
    t.columns = {{"elevation_deg", 1, 1e-9}, {"decentre_x_um", 4, tol}, {"decentre_y_um", 4, tol},
                 {"piston_um", 4, tol},      {"tilt_alpha_arcsec", 4, tol}, {"tilt_beta_arcsec", 4, tol},
                 {"max_hinge_stress_MPa", 3, 1e-6}, {"min_safety_factor", 3, 1e-6}};
    std::string data;
    const int count = int(std::floor(90.0 * kDeg / step_ + 1e-9));
    for (int k = 0; k <= count; ++k) {
      const double elevation = std::min(90.0 * kDeg, k * step_);
      ModelOptions options;
      options.elevation = elevation;
      CompliantModel model(config_, options);
      ModelWorkspace workspace(model);
      const MoveResult r = solveMove(workspace, -1, 0.0, true);
      const Pose& e = r.error;
      t.addRow({Cell::of(elevation / kDeg), Cell::of(e[0] / kUm), Cell::of(e[1] / kUm), Cell::of(e[2] / kUm),
                Cell::of(e[3] / kArcsec), Cell::of(e[4] / kArcsec), Cell::of(r.max_stress / units::kMPa),
                Cell::of(r.min_safety_factor)},
               r.status);
      char line[160];
      std::snprintf(line, sizeof line, "%.6g %.9g %.9g %.9g %.9g\n", elevation / kDeg, e[0] / kUm, e[2] / kUm,
                    e[4] / kArcsec, r.max_stress / units::kMPa);
      data += line;
    }
    t.notes = "Gravity turns about the base's y axis with elevation (90 deg = zenith, gravity along -z of the base); "
              "decentre, piston and tilt are the platform's offsets from home under the home command.";
    ResultSet result;
    result.tables.push_back(std::move(t));
    Plot plot;
    plot.name = "elevation_sweep";
    plot.title = "Elevation sweep";
    plot.data = data;
    plot.script = "set xlabel 'elevation (deg)'\nset ylabel 'um'\nset y2label 'arcsec'\nset y2tics\nset grid\n"
                  "plot 'DATA' using 1:2 with linespoints title 'decentre x (um)', 'DATA' using 1:3 with linespoints title "
                  "'piston (um)', 'DATA' using 1:4 axes x1y2 with linespoints title 'tilt beta (arcsec)'\n";
    result.plots.push_back(std::move(plot));
    result.summary = std::to_string(count + 1) + " elevations from 0 to 90 deg";
    return result;
  }
  void describeInputs(JsonWriter& json) const override { json.field("step_deg", step_ / kDeg); }

 private:
  HexapodConfig config_;
  double step_;
};

class ElevationSweepKind : public ScenarioKind {
 public:
  std::string name() const override { return "elevation_sweep"; }
  std::string summary() const override {
    return "home command from horizon to zenith: decentre, tilt, piston, hinge stress and safety against elevation";
  }
  std::unique_ptr<ScenarioJob> prepare(const ScenarioContext& context, YamlDocument& document,
                                       YamlMap& parameters) const override {
    const std::size_t before = document.problems().size();
    const double step = parameters.quantity("step_deg", Range::closed(0.1, 90));
    parameters.finish();
    if (document.problems().size() != before) return nullptr;
    return std::make_unique<ElevationSweepJob>(context.hexapod, step);
  }
};

// --- hinge_sweep -------------------------------------------------------------------------------

class HingeSweepJob : public ScenarioJob {
 public:
  HingeSweepJob(HexapodConfig config, std::vector<double> factors, double translation, double rotation)
      : config_(std::move(config)), factors_(std::move(factors)), translation_(translation), rotation_(rotation) {}

  ResultSet run() const override {
    ResultTable t;
    t.name = "hinge_sweep";
    t.title = "Table 3 errors (1.2 t payload) and lateral stiffness against hinge stiffness";
    const double tol = 1e-6;
    t.columns = {{"stiffness", 0},
                 {"factor", 3, 1e-12},
                 {"max_translation_error_um", 4, tol},
                 {"max_parasitic_rotation_arcsec", 4, tol},
                 {"max_rotation_error_arcsec", 4, tol},
                 {"max_parasitic_translation_um", 4, tol},
                 {"lateral_stiffness_N_per_um", 3, tol}};
    // Torsion and shear are assumed values (not in the paper), so they are swept beside the two
    // the paper's FEA gives.
    constexpr int kGroups = 4;
    const char* names[kGroups] = {"bending", "torsion", "axial", "shear"};
    const int coordinates[kGroups][2] = {
        {hinge::kBendX, hinge::kBendY}, {hinge::kTorsion, -1}, {hinge::kAxial, -1}, {hinge::kShearX, hinge::kShearY}};
    std::string data;
    for (int q = 0; q < kGroups; ++q) {
      for (const double factor : factors_) {
        HexapodConfig c = config_;
        hinge::HingeModelParameters p = c.hinge.parameters();
        hinge::Vector6d scale = hinge::Vector6d::Ones();
        for (const int index : coordinates[q])
          if (index >= 0) scale[index] = factor;
        p.stiffness = p.stiffness.scaledPerCoordinate(scale);  // couplings of a 6x6 hinge scale with it
        c.hinge = hinge::HingeModel(p);
        CompliantModel model(c, ModelOptions{});
        ModelWorkspace workspace(model);
        double worst[4] = {0, 0, 0, 0};
        std::string status = "ok";
        for (int axis = 0; axis < 6; ++axis) {
          const MoveResult r = solveMove(workspace, axis, axis < 3 ? translation_ : rotation_, true);
          if (!r.converged) status = r.status;
          if (axis < 3) {
            worst[0] = std::max(worst[0], r.error_um);
            worst[1] = std::max(worst[1], r.parasitic_arcsec);
          } else {
            worst[2] = std::max(worst[2], r.error_arcsec);
            worst[3] = std::max(worst[3], r.parasitic_um);
          }
        }
        const double lateral = pushStiffness(workspace, 0, 1000.0);
        t.addRow({Cell::of(std::string(names[q])), Cell::of(factor), Cell::of(worst[0]), Cell::of(worst[1]),
                  Cell::of(worst[2]), Cell::of(worst[3]), Cell::of(lateral)},
                 status);
        char line[160];
        std::snprintf(line, sizeof line, "%.6g %.9g %.9g %.9g\n", factor, lateral, worst[0], worst[2]);
        data += line;
      }
      data += "\n\n";
    }
    t.notes = "Each row scales one hinge stiffness of all twelve hinges by the factor (bending and shear scale both axes); "
              "the Table 3 moves are solved with the passive-spiral correction and the payload at zenith; the lateral "
              "stiffness is a 1000 N push along x at the platform origin.";
    ResultSet result;
    result.tables.push_back(std::move(t));
    Plot plot;
    plot.name = "hinge_sweep";
    plot.title = "Hinge stiffness sweep";
    plot.data = data;
    plot.script = "set logscale x\nset xlabel 'stiffness factor'\nset ylabel 'lateral stiffness (N/um)'\nset grid\n"
                  "plot 'DATA' index 0 using 1:2 with linespoints title 'bending', 'DATA' index 1 using 1:2 with linespoints "
                  "title 'torsion', 'DATA' index 2 using 1:2 with linespoints title 'axial', 'DATA' index 3 using 1:2 with "
                  "linespoints title 'shear'\n";
    result.plots.push_back(std::move(plot));
    result.summary = std::to_string(kGroups * factors_.size()) + " hinge variants";
    return result;
  }
  void describeInputs(JsonWriter& json) const override {
    json.key("factors").beginArray();
    for (const double f : factors_) json.value(f);
    json.endArray();
    json.field("translation_mm", translation_ / kMm).field("rotation_deg", rotation_ / kDeg);
  }

 private:
  HexapodConfig config_;
  std::vector<double> factors_;
  double translation_, rotation_;
};

class HingeSweepKind : public ScenarioKind {
 public:
  std::string name() const override { return "hinge_sweep"; }
  std::string summary() const override {
    return "bending, torsion, axial and shear hinge stiffness scaled 0.1x to 10x: Table 3 errors and lateral stiffness";
  }
  std::unique_ptr<ScenarioJob> prepare(const ScenarioContext& context, YamlDocument& document,
                                       YamlMap& parameters) const override {
    const std::size_t before = document.problems().size();
    const double low = parameters.quantity("lowest_factor", Range::positive(1e3));
    const double high = parameters.quantity("highest_factor", Range::positive(1e3));
    const int points = parameters.integer("points", Range::closed(2, 100));
    const double translation = parameters.quantity("translation_mm", Range::positive(1e3));
    const double rotation = parameters.quantity("rotation_deg", Range::positive(45));
    parameters.finish();
    if (document.problems().size() != before) return nullptr;
    if (!(high > low)) {
      document.addProblem(parameters.markOf("highest_factor"), parameters.pathOf("highest_factor"),
                          hexbench::formatNumber(high), "must be above lowest_factor (" + hexbench::formatNumber(low) + ")");
      return nullptr;
    }
    std::vector<double> factors;
    for (int k = 0; k < points; ++k) factors.push_back(low * std::pow(high / low, double(k) / (points - 1)));
    return std::make_unique<HingeSweepJob>(context.hexapod, factors, translation, rotation);
  }
};

}  // namespace

const ScenarioKind& helixKind() {
  static const HelixKind kind;
  return kind;
}
const ScenarioKind& elevationSweepKind() {
  static const ElevationSweepKind kind;
  return kind;
}
const ScenarioKind& hingeSweepKind() {
  static const HingeSweepKind kind;
  return kind;
}

const ScenarioKind& lateralStiffnessKind() {
  static const LateralStiffnessKind kind;
  return kind;
}

const ScenarioKind& table3Kind() {
  static const Table3Kind kind;
  return kind;
}

}  // namespace hexbench::sim
