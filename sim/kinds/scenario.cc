#include "sim/kinds/scenario.h"

#include <algorithm>
#include <filesystem>
#include <optional>

#include "common/files.h"
#include "common/units.h"
#include "sim/config/hexapod_reader.h"

namespace hexbench::sim {

void KindInput::problem(const YamlMap& map, const std::string& key, const std::string& value,
                        const std::string& message) {
  document.addProblem(key.empty() ? map.mark() : map.markOf(key), key.empty() ? map.path() : map.pathOf(key), value,
                      message);
}

std::unique_ptr<ScenarioJob> ScenarioKind::prepare(const ScenarioContext& context, YamlDocument& document,
                                                   YamlMap& parameters) const {
  KindInput input{context, document, parameters, document.problems().size()};
  std::unique_ptr<ScenarioJob> job = reader_(input);
  parameters.finish();
  if (!input.clean()) return nullptr;
  return job;
}

const ScenarioKind* findScenarioKind(const std::string& name) {
  for (const ScenarioKind& kind : scenarioKinds())
    if (kind.name() == name) return &kind;
  return nullptr;
}

namespace {

Json pointJson(const Eigen::Vector3d& p, double unit) { return Json::array({p.x() / unit, p.y() / unit, p.z() / unit}); }

// The geometry as used, in either form, so that it can be rebuilt from the record alone: the
// hinge centres in B at home, the hinge axes as normalised by the kinematics (eq. 11), P's
// origin at home and the pivot in P.
Json geometryJson(const HexapodConfig& h) {
  Json g;
  g["form"] = h.joints ? "joints" : "symmetric";
  if (!h.joints) {
    g["symmetric"] = {{"base_radius_mm", h.symmetric.base_radius / units::kMm},
                      {"platform_radius_mm", h.symmetric.platform_radius / units::kMm},
                      {"base_pair_separation_deg", h.symmetric.base_pair_separation / units::kDeg},
                      {"platform_pair_separation_deg", h.symmetric.platform_pair_separation / units::kDeg},
                      {"height_mm", h.symmetric.height / units::kMm},
                      {"azimuth_offset_deg", h.symmetric.azimuth_offset / units::kDeg}};
  }
  const kinematics::HexapodGeometry geometry = h.geometry();
  const kinematics::Transform X_home = kinematics::transformFromPose(geometry.homePose());
  Json joints;
  Json base = Json::array(), platform = Json::array(), base_axes = Json::array(), platform_axes = Json::array();
  for (int i = 0; i < kinematics::kNumLegs; ++i) {
    base.push_back(pointJson(geometry.p_BoBi_B(i), units::kMm));
    platform.push_back(pointJson(X_home.p_BoPo_B + X_home.R_BP * geometry.p_PoAi_P(i), units::kMm));
    base_axes.push_back(pointJson(geometry.n_B(i), 1.0));
    platform_axes.push_back(pointJson(X_home.R_BP * geometry.j_P(i), 1.0));
  }
  joints["base_mm"] = base;
  joints["platform_mm"] = platform;
  joints["platform_origin_mm"] = pointJson(X_home.p_BoPo_B - X_home.R_BP * h.pivot, units::kMm);
  joints["base_axes"] = base_axes;
  joints["platform_axes"] = platform_axes;
  g["joints"] = joints;
  g["pivot_mm"] = pointJson(h.pivot, units::kMm);
  return g;
}

Json bodyJson(const RigidBodyConfig& b) {
  return {{"mass_kg", b.mass},
          {"center_of_mass_mm", pointJson(b.center_of_mass, units::kMm)},
          {"principal_inertia_kg_m2", pointJson(b.principal_inertia, 1.0)}};
}

Json matrixJson(const hinge::Matrix6d& m) {
  Json rows = Json::array();
  for (int row = 0; row < 6; ++row) {
    Json values = Json::array();
    for (int column = 0; column < 6; ++column) values.push_back(m(row, column));
    rows.push_back(values);
  }
  return rows;
}

// One hinge as used, whatever form its file gave (values, matrix or notch).
Json hingeJson(const hinge::HingeModel& model) {
  const hinge::HingeModelParameters& p = model.parameters();
  const hinge::StressParameters& stress = p.stress.parameters();
  return {{"material", p.material.name},
          {"stiffness_matrix_SI", matrixJson(p.stiffness.matrix())},
          {"damping_matrix_SI", matrixJson(model.dampingMatrix())},
          {"rotation_limit_deg", p.stop.limit() / units::kDeg},
          {"stop_stiffness_Nm_per_rad", p.stop.stopStiffness()},
          {"stress_anchor", {{"angle_deg", stress.anchor_angle / units::kDeg},
                             {"stress_MPa", stress.anchor_stress / units::kMPa},
                             {"youngs_modulus_GPa", stress.anchor_youngs_modulus / 1e9},
                             {"throat_area_mm2", stress.throat_area / (units::kMm * units::kMm)},
                             {"torsion_section_modulus_mm3", stress.torsion_section_modulus / (units::kMm * units::kMm * units::kMm)}}},
          {"stress_at_limit_MPa", model.vonMisesAtStop() / units::kMPa},
          {"pivot_drift_along_m_per_rad", p.pivot.along},
          {"pivot_drift_across_m_per_rad", p.pivot.across}};
}

// A hinge given by its geometry: the part, its FEA's 6×6 and stress, the levels' convergence and
// the cache key (hinge_model/fea_hinge.h).
Json feaJson(const std::string& where, const hinge::FeaHingeResult& r) {
  const hinge::HingeGeometry& g = r.geometry;
  const auto mm = [](double m) { return m / units::kMm; };
  Json geometry = {{"kind", g.kindName()}, {"radius_mm", mm(g.radius)}, {"throat_mm", mm(g.throat)}, {"land_mm", mm(g.land)}};
  if (g.twoAxis()) {
    geometry[g.kind == hinge::HingeGeometry::Kind::kTwoAxisRod ? "diameter_mm" : "side_mm"] = mm(g.thickness);
    geometry["notch_distance_mm"] = mm(g.notch_distance);
  } else {
    geometry["width_mm"] = mm(g.width);
    geometry["thickness_mm"] = mm(g.thickness);
  }
  Json levels = Json::array();
  for (const hinge::FeaLevelResult& l : r.levels)
    levels.push_back({{"level", l.level}, {"nodes", l.nodes}, {"tetrahedra", l.tetrahedra}, {"mesh_s", l.mesh_seconds},
                      {"solve_s", l.solve_seconds}, {"asymmetry", l.asymmetry}, {"straightened_elements", l.straightened}});
  Json convergence = Json::array();
  const auto finite = [](double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); };
  for (const hinge::FeaConvergence& c : r.convergence)
    convergence.push_back({{"quantity", c.quantity}, {"unit", c.unit}, {"values", c.values}, {"observed_order", finite(c.order)},
                           {"extrapolated", finite(c.extrapolated)}, {"relative_error", c.error}, {"scatter", finite(c.scatter)},
                           {"converging", c.converging}});
  // The 6×6 as the base holds the part (its first notch toward the base); a platform hinge uses it
  // turned end for end, which the record gives as well.
  const hinge::HingeStiffness at_base = hinge::HingeStiffness::fromMatrix(r.stiffness);
  const bool platform_only = where.size() >= 14 && where.compare(where.size() - 14, 14, "hinge_platform") == 0;
  Json placed = Json::object();
  if (!platform_only) placed["base"] = matrixJson(at_base.matrix());
  placed["platform"] = matrixJson(hinge::turnedEndForEnd(at_base).matrix());
  return {{"where", where},
          {"geometry", geometry},
          {"material", r.material.name},
          {"stiffness_matrix_SI", placed},
          {"stop_angle_deg", r.stop_angle / units::kDeg},
          {"stop_stress_MPa", {finite(r.stop_stress_x / units::kMPa), finite(r.stop_stress_y / units::kMPa)}},
          {"stress_concentration", {finite(r.stress_concentration_x), finite(r.stress_concentration_y)}},
          {"bending_centres_mm", {mm(r.bending_centre_x), mm(r.bending_centre_y)}},
          {"levels", levels},
          {"convergence", convergence},
          {"gmsh", r.tools.gmsh_version},
          {"ccx", r.tools.ccx_version},
          {"cache_key", r.cache_key}};
}

// Every leg's values as used: its own where `legs:` gives one, the shared ones otherwise; an
// actuator stiffness of null is a rigid actuator.
Json legsJson(const HexapodConfig& h) {
  Json legs = Json::array();
  for (int i = 0; i < kinematics::kNumLegs; ++i) {
    const kinematics::ActuatorParameters a = h.legActuator(i);
    const DriveTrainParameters& d = h.legDrive(i);
    const double k = h.legActuatorStiffness(i);
    legs.push_back(
        {{"leg", i + 1},
         {"differs_from_shared", h.legDiffers(i)},
         {"actuator", {{"screw_lead_mm", a.screw_lead / units::kMm},
                       {"screw_hand", a.screw_hand == kinematics::ScrewHand::kLeft ? "left" : "right"},
                       {"stroke_min_mm", a.stroke_min / units::kMm},
                       {"stroke_max_mm", a.stroke_max / units::kMm},
                       {"axial_stiffness_N_per_m", std::isfinite(k) ? Json(k) : Json(nullptr)}}},
         {"drive", {{"harmonic_ratio", d.harmonic_ratio},
                    {"encoder_counts_per_rev", d.encoder_counts_per_rev},
                    {"dead_band_counts", d.dead_band_counts},
                    {"transmission_error_arcsec", d.transmission_error / units::kArcsec},
                    {"lost_motion_arcsec", d.lost_motion / units::kArcsec},
                    {"smallest_step_nm", d.smallest_step / units::kNm},
                    {"lead_error_periodic_um", d.lead_error_periodic / units::kUm},
                    {"lead_error_cumulative_ratio", d.lead_error_cumulative},
                    {"thermal_expansion_um_per_K", d.thermal_expansion / units::kUm},
                    {"servo_stiffness_Nm_per_rad", std::isfinite(d.servo_stiffness) ? Json(d.servo_stiffness) : Json(nullptr)},
                    {"rotor_inertia_kg_m2", d.rotor_inertia}}},
         {"hinge_base", hingeJson(h.baseHinge(i))},
         {"hinge_platform", hingeJson(h.platformHinge(i))}});
  }
  return legs;
}

}  // namespace

Json Scenario::record() const {
  Json r;
  r["scenario"] = context.name;
  r["kind"] = kind->name();
  r["source"] = context.source;
  r["description"] = context.description;
  r["seed"] = context.seed;
  r["solver"] = {{"max_iterations", context.solver.max_iterations},
                 {"step_tolerance_m", context.solver.step_tolerance},
                 {"residual_tolerance_N", context.solver.residual_tolerance}};
  const HexapodConfig& h = context.hexapod;
  Json hexapod;
  hexapod["source"] = h.source;
  if (context.hexapod_replaced_by_run)
    hexapod["replaces_the_scenarios"] = context.hexapod_replaced.empty() ? Json(nullptr) : Json(context.hexapod_replaced);
  hexapod["geometry"] = geometryJson(h);
  hexapod["legs"] = legsJson(h);
  if (!h.fea_hinges.empty()) {
    Json fea = Json::array();
    for (const auto& [where, result] : h.fea_hinges) fea.push_back(feaJson(where, *result));
    hexapod["hinges_by_fea"] = fea;
  }
  hexapod["homing_repeatability_um"] = h.homing_repeatability / units::kUm;
  hexapod["magnetic_scale_resolution_um"] = h.magnetic_scale_resolution / units::kUm;
  hexapod["telescope"] = {{"elevation_axis", {h.elevation_axis.x(), h.elevation_axis.y(), h.elevation_axis.z()}}};
  hexapod["platform"] = bodyJson(h.platform);
  hexapod["payload"] = bodyJson(h.payload);
  hexapod["leg_bodies"] = {{"housing_mass_kg", h.leg_bodies.housing_mass},
                           {"screw_mass_kg", h.leg_bodies.screw_mass},
                           {"nut_mass_kg", h.leg_bodies.nut_mass}};
  Json requirements = Json::array();
  for (const Requirement& q : h.requirements.bounds)
    requirements.push_back({{"key", q.key}, {"value", q.reported()}, {"unit", q.info().unit}, {"source", q.source}});
  hexapod["requirements"] = requirements;
  Json references = Json::array();
  for (const Reference& q : h.requirements.references)
    references.push_back({{"key", q.key}, {"value", q.reported()}, {"source", q.source}});
  hexapod["references"] = references;
  r["inputs"] = {{"hexapod", hexapod}, {"parameters", job->inputs()}};
  // What the run can be rebuilt from: `hexbench run record.json` reads this and nothing else.
  r["input"] = {{"format", "yaml"}, {"document", context.resolved_document}};
  Json files = Json::array();
  for (const YamlDocument::DataFile& f : context.data_files) files.push_back({{"path", f.path}, {"sha256", f.sha256}});
  r["input"]["files"] = files;
  Json list = Json::array();
  for (const Assumption& a : assumptions) list.push_back({{"key", a.key}, {"reason", a.reason}});
  r["assumptions"] = list;
  Json inherited = Json::array();
  for (const Assumption& a : context.hexapod.inherited) inherited.push_back({{"key", a.key}, {"reason", a.reason}});
  r["inherited_assumptions"] = inherited;
  return r;
}

namespace fs = std::filesystem;

bool isScenarioFile(const std::string& path) {
  std::error_code error;
  // Too large to be one: let loadScenario say so.
  if (fs::file_size(path, error) > kMaxConfigFileSize || error) return true;
  try {
    // A file with a kind, or with a scenario's other keys (hexapod, parameters) and no geometry:
    // a misspelt `kind` is then reported rather than the file skipped, while hexapod
    // descriptions and fragments that scenarios include are skipped.
    const YAML::Node root = YAML::LoadFile(path);
    if (!root.IsMap()) return true;
    return root["kind"] || (!root["geometry"] && (root["hexapod"] || root["parameters"]));
  } catch (const YAML::Exception&) {
    return true;  // let loadScenario report what is wrong with it
  }
}

namespace {

// The hexapod from a file, into `c`; says whether it read cleanly. `tree` receives the file's
// resolved tree (for the record's document).
bool readHexapodFile(YamlDocument& document, const std::string& file, ScenarioContext& c, YAML::Node& tree) {
  YamlDocument hexapod_document = YamlDocument::load(file);
  YamlMap hexapod_root = hexapod_document.root();
  c.hexapod = readHexapodConfig(hexapod_document, hexapod_root);
  // After reading: the tree without the keys an including file's own form set aside.
  tree = YAML::Clone(hexapod_document.resolved());
  document.addProblems(hexapod_document.problems());
  for (const Assumption& a : hexapod_document.assumptions()) document.addAssumption(a);
  for (RangeRead r : hexapod_document.rangesRead()) {
    r.path = "hexapod." + r.path;
    document.noteRange(std::move(r));
  }
  return hexapod_document.problems().empty();
}

Scenario readScenario(YamlDocument& document, const std::string& path, const LoadOptions& options) {
  const std::string& hexapod_override = options.hexapod_override;
  namespace fs = std::filesystem;
  YamlMap root = document.root();
  Scenario scenario;
  ScenarioContext& c = scenario.context;
  c.name = fs::path(path).stem().string();
  c.source = path;

  // A hexapod description given where a scenario belongs: said once, with what to do.
  if (!root.has("kind") && (root.has("geometry") || root.has("legs") || root.has("hinge"))) {
    const std::string key = root.has("geometry") ? "geometry" : root.has("legs") ? "legs" : "hinge";
    const YAML::Mark mark = root.markOf(key);
    throw ConfigError({{path, mark.line + 1, mark.column + 1, key, "",
                        "this is a hexapod file, not a scenario (it has " + key +
                            " and no kind); name it in a scenario's `hexapod:`, or give it to run --hexapod"}});
  }
  const int version = root.integer("schema_version", Range::closed(1, 1e6));
  if (version != 0 && version != kScenarioSchemaVersion)
    document.addProblem(root.markOf("schema_version"), "schema_version", std::to_string(version),
                        "this hexbench reads scenario schema version " + std::to_string(kScenarioSchemaVersion));
  std::vector<std::string> kind_names;
  for (const ScenarioKind& k : scenarioKinds()) kind_names.push_back(k.name());
  const std::string kind_name = root.choice("kind", kind_names);
  scenario.kind = findScenarioKind(kind_name);
  if (root.has("description")) c.description = root.text("description");
  c.seed = static_cast<std::uint64_t>(root.has("seed") ? root.integer("seed", Range::closed(0, 2147483647)) : 1);
  if (root.has("solver")) {
    YamlMap solver = root.map("solver");
    if (solver.has("max_iterations")) c.solver.max_iterations = solver.integer("max_iterations", Range::closed(1, 1000));
    // Tolerances looser than these would report solves that are not equilibria as converged;
    // tighter ones than the rounding floor are met by the floor rule (the README says so).
    if (const auto step = solver.optionalQuantity("step_tolerance_m", Range::physical(1e-16, 1e-9, "looser would call a step of more than 1 nm converged")))
      c.solver.step_tolerance = *step;
    if (const auto residual = solver.optionalQuantity("residual_tolerance_N", Range::physical(1e-12, 1e-3, "looser would call a force of more than 1 mN an equilibrium")))
      c.solver.residual_tolerance = *residual;
    if (solver.empty()) document.addProblem(solver.mark(), "solver", "{}", "an empty section: give max_iterations, "
                                                                           "step_tolerance_m or residual_tolerance_N, or leave it out");
    solver.finish();
  }
  if (options.tighter_solver) {
    c.solver.step_tolerance /= 100.0;
    c.solver.residual_tolerance /= 100.0;
    c.solver.jacobian_step *= 2.0;
  }
  if (root.has("tolerances")) {
    YamlMap tables = root.map("tolerances");
    if (tables.usable() && tables.empty())
      document.addProblem(tables.mark(), "tolerances", "{}", "an empty section: name a table, or leave it out");
    for (const std::string& table : tables.keys()) {
      YamlMap columns = tables.map(table);
      if (columns.usable() && columns.empty())
        document.addProblem(columns.mark(), columns.path(), "{}", "an empty table: name a column with its tolerance");
      for (const std::string& column : columns.keys()) {
        YamlMap t = columns.map(column);
        // Where it is written: its own file (an included one, perhaps) and line.
        ScenarioContext::Tolerance tolerance{table, column, 0.0, 0.0,
                                             document.fileOf(t.path()) + ":" + std::to_string(t.mark().line + 1)};
        // abs in the column's unit (its name's suffix), rel a fraction of the reference value.
        tolerance.abs = t.optionalQuantity("abs", Range::physical(0.0, 1e13, "at most the largest magnitude a result has"))
                            .value_or(0.0);
        tolerance.rel = t.optionalQuantity("rel", Range::nonNegative(1.0)).value_or(0.0);
        if (t.usable() && !t.has("abs") && !t.has("rel"))
          document.addProblem(t.mark(), t.path(), "{}", "give abs (in the column's unit), rel (a fraction), or both");
        t.finish();
        c.tolerances.push_back(tolerance);
      }
      columns.finish();
    }
    tables.finish();
  }

  // The hexapod: a file name, or an inline map (which may include a file and override it).
  bool hexapod_ok = false;
  YAML::Node hexapod_tree;  // a hexapod read from its own file, for the record's document
  if (!hexapod_override.empty()) {
    // run --hexapod: this hexapod replaces the scenario's, which is not read (the record says so).
    c.hexapod_replaced_by_run = true;
    c.hexapod_replaced = root.has("hexapod") ? (root.isScalar("hexapod") ? root.text("hexapod") : "an inline hexapod") : "";
    root.claim("hexapod");
    hexapod_ok = readHexapodFile(document, hexapod_override, c, hexapod_tree);
  } else if (root.has("hexapod") && root.isScalar("hexapod")) {
    const std::string file = (fs::path(path).parent_path() / root.text("hexapod")).lexically_normal().string();
    std::error_code missing;
    if (!fs::exists(file, missing)) {
      // Said where the scenario names it, so that the user sees which file asked for it.
      document.addProblem(root.valueMarkOf("hexapod"), "hexapod", root.text("hexapod"), "no such hexapod file: " + file);
    } else {
      hexapod_ok = readHexapodFile(document, file, c, hexapod_tree);
    }
  } else if (!root.has("hexapod")) {
    document.addProblem(root.mark(), "hexapod", "",
                        "missing: a scenario names its hexapod, a file (`hexapod: hexapod.yaml`, beside the scenario) or an "
                        "inline map of the hexapod's keys");
  } else {
    const std::size_t before = document.problems().size();
    YamlMap hexapod = root.map("hexapod");
    c.hexapod = readHexapodConfig(document, hexapod);
    hexapod_ok = hexapod.usable() && document.problems().size() == before;
  }

  // (A missing key's node is invalid, and asking an invalid node its type throws.)
  const YAML::Node inline_hexapod = document.resolved().IsMap() ? document.resolved()["hexapod"] : YAML::Node();
  c.hexapod_tree = hexapod_tree.IsMap()                      ? YAML::Clone(hexapod_tree)
                   : inline_hexapod && inline_hexapod.IsMap() ? YAML::Clone(inline_hexapod)
                                                              : YAML::Node();
  YamlMap parameters = root.map("parameters");
  if (scenario.kind != nullptr && hexapod_ok && parameters.usable()) {
    scenario.job = scenario.kind->prepare(c, document, parameters);
  } else {
    parameters.claimAll();
  }
  root.finish();
  scenario.assumptions = document.assumptions();
  c.ranges_read = document.rangesRead();
  document.throwIfProblems();
  YAML::Node tree = YAML::Clone(document.resolved());
  if (hexapod_tree.IsMap()) tree["hexapod"] = hexapod_tree;
  c.resolved_document = YAML::Dump(tree) + "\n";
  c.data_files = document.dataFiles();
  if (!scenario.job) throw ConfigError({{path, 0, 0, "", "", "the scenario could not be prepared"}});
  return scenario;
}

}  // namespace

Scenario loadScenario(const std::string& path, const std::string& hexapod_override) {
  return loadScenario(path, LoadOptions{hexapod_override, false});
}

namespace {

// The record of `path`, or a ConfigError saying why it is not one.
Json loadRecord(const std::string& path) {
  std::string problem;
  const std::optional<std::string> text = readRegularFile(path, kMaxConfigFileSize, "a record", problem);
  if (!text) throw ConfigError({{path, 0, 0, "", "", problem}});
  Json record = Json::parse(*text, nullptr, false);
  if (record.is_discarded() || !record.is_object())
    throw ConfigError({{path, 0, 0, "", "", "is not JSON: a .json scenario must be a record.json that hexbench wrote"}});
  const auto text_at = [&](const Json& object, const char* key) -> std::string {
    if (!object.is_object() || !object.contains(key) || !object[key].is_string())
      throw ConfigError({{path, 0, 0, key, "", "is not a record.json hexbench wrote: no text '" + std::string(key) + "'"}});
    return object[key].get<std::string>();
  };
  text_at(record, "scenario");
  if (!record.contains("input") || text_at(record["input"], "format") != "yaml")
    throw ConfigError({{path, 0, 0, "input", "", "the record has no scenario document to rebuild the run from (written by an "
                                                 "older hexbench?)"}});
  text_at(record["input"], "document");
  return record;
}

bool isRecordPath(const std::string& path) { return std::filesystem::path(path).extension() == ".json"; }

}  // namespace

std::optional<std::pair<int, int>> recordedShard(const std::string& path) {
  if (!isRecordPath(path)) return std::nullopt;
  const Json record = loadRecord(path);
  const auto shard = record.find("shard");
  if (shard == record.end() || !shard->is_object()) return std::nullopt;
  const auto k = shard->find("shard"), n = shard->find("shards");
  if (k == shard->end() || n == shard->end() || !k->is_number_unsigned() || !n->is_number_unsigned())
    throw ConfigError({{path, 0, 0, "shard", shard->dump(), "is the record of a shard, but its shard is damaged"}});
  return std::make_pair(k->get<int>(), n->get<int>());
}

std::string scenarioNameOf(const std::string& path) {
  if (!isRecordPath(path)) return std::filesystem::path(path).stem().string();
  return loadRecord(path)["scenario"].get<std::string>();
}

Scenario loadScenario(const std::string& path, const LoadOptions& options) {
  if (isRecordPath(path)) {
    // The document stands for a file beside the record named after the scenario: its includes
    // are resolved and its hexapod is inline, so nothing else is read.
    const Json record = loadRecord(path);
    const std::string name = (std::filesystem::path(path).parent_path() / (record["scenario"].get<std::string>() + ".yaml")).string();
    YamlDocument document = YamlDocument::parse(record["input"]["document"].get<std::string>(), name);
    Scenario scenario = readScenario(document, name, options);
    scenario.context.source = path;
    // The hexapod's name as the recorded run had it (plot titles name it).
    const Json& source = record["inputs"]["hexapod"]["source"];
    if (source.is_string() && options.hexapod_override.empty()) scenario.context.hexapod.source = source.get<std::string>();
    return scenario;
  }
  YamlDocument document = YamlDocument::load(path);
  return readScenario(document, path, options);
}

Scenario parseScenario(const std::string& text, const std::string& name, const std::string& hexapod_override) {
  return parseScenario(text, name, LoadOptions{hexapod_override, false});
}

Scenario parseScenario(const std::string& text, const std::string& name, const LoadOptions& options) {
  YamlDocument document = YamlDocument::parse(text, name);
  return readScenario(document, name, options);
}

void applyDeclaredTolerances(const ScenarioContext& context, ResultSet& results) {
  std::vector<ConfigProblem> problems;
  for (const ScenarioContext::Tolerance& t : context.tolerances) {
    const std::string file = t.where.substr(0, t.where.rfind(':'));
    const int line = std::stoi(t.where.substr(t.where.rfind(':') + 1));
    const std::string key = "tolerances." + t.table + "." + t.column;
    const auto table = std::find_if(results.tables.begin(), results.tables.end(),
                                    [&](const ResultTable& r) { return r.name == t.table; });
    if (table == results.tables.end()) {
      std::string names;
      for (const ResultTable& r : results.tables) names += (names.empty() ? "" : ", ") + r.name;
      problems.push_back({file, line, 1, key, t.table, "this scenario writes no such table; its tables: " + names});
      continue;
    }
    const auto column = std::find_if(table->columns.begin(), table->columns.end(),
                                     [&](const Column& c) { return c.name == t.column; });
    if (column == table->columns.end()) {
      std::string names;
      for (const Column& c : table->columns) names += (names.empty() ? "" : ", ") + c.name;
      problems.push_back({file, line, 1, key, t.column, "table " + t.table + " has no such column; its columns: " + names});
      continue;
    }
    const std::size_t k = std::size_t(column - table->columns.begin());
    if (std::any_of(table->rows.begin(), table->rows.end(), [&](const std::vector<Cell>& row) { return row[k].is_text; })) {
      problems.push_back({file, line, 1, key, t.column, "a column of text is compared exactly; a tolerance does not apply"});
      continue;
    }
    column->abs_tolerance = t.abs;
    column->rel_tolerance = t.rel;
    column->tolerance_source = "scenario " + t.where;
    column->row_tolerances.clear();  // the scenario's tolerance is the column's, every row's
  }
  if (!problems.empty()) throw ConfigError(problems);
}

}  // namespace hexbench::sim
