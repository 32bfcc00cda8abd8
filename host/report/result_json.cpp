// result.json. The keys of docs/design.md section 6 are a stable interface read by scripts outside the
// code: add keys freely, never rename or drop one. Pile keys are null for a scene that is not a
// repose test, so readers can tell "not measured" from zero.

#include "report/result_json.h"

#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include "common/version.h"
#include "dem/physics_version.h"
#include "repose/grain_mix.h"

namespace repose {

namespace {

using nlohmann::json;

template <class T>
json OrNull(const std::optional<T>& value) {
  return value ? json(*value) : json(nullptr);
}

/// Rate per wall-clock second, or null when the run took no measurable time.
json PerSecond(double count, double seconds) { return seconds > 0.0 ? json(count / seconds) : json(nullptr); }

const char* EndName(ERunEnd end) {
  switch (end) {
    case ERunEnd::Completed: return "completed";
    case ERunEnd::Interrupted: return "interrupted";
    case ERunEnd::Failed: return "failed";
    case ERunEnd::Refused: return "refused";
  }
  return "unknown";
}

/// The effective scene (after overrides) as JSON, through toml++'s JSON writer.
json SceneEcho(const SceneFile& file) {
  try {
    const toml::table table = toml::parse(file.effectiveToml);
    std::ostringstream text;
    text << toml::json_formatter(table);
    return json::parse(text.str());
  } catch (const std::exception&) {
    return json(nullptr);  // the echo is a courtesy; never fail a finished run over it
  }
}

/// The repose test's readings of the pile and of the fill: null for other scenes.
void AddPileKeys(const RunReport& report, json& result) {
  const PileMeasure& pile = report.pile;
  result["alpha_x_deg"] = OrNull(pile.alphaXDeg);
  result["alpha_z_deg"] = OrNull(pile.alphaZDeg);
  result["alpha_deg"] = OrNull(pile.alphaDeg);
  result["pile_height_m"] = OrNull(pile.pileHeight);
  result["x_max_m"] = OrNull(pile.xMax);
  result["z_max_m"] = OrNull(pile.zMax);
  result["excluded_grains"] = OrNull(pile.excludedGrains);
  result["pile_grains"] = OrNull(pile.pileGrains);
  result["pile_center_x_m"] = OrNull(pile.x0);
  result["pile_center_z_m"] = OrNull(pile.z0);
  result["pile_radius_m"] = OrNull(pile.footprintRadius);
  result["alpha_fit_deg"] = OrNull(pile.alphaFitDeg);
  result["alpha_top_deg"] = OrNull(pile.alphaTopDeg);
  result["alpha_com_deg"] = OrNull(pile.alphaComDeg);
  result["pile_top_height_m"] = OrNull(pile.pileTopHeight);
  result["pile_footprint_diameter_m"] = OrNull(pile.footprintDiameter);
  result["stray_share"] = OrNull(pile.strayShare);
  result["fill_mass_kg"] = OrNull(report.fill.massKg);
  result["fill_height_m"] = OrNull(report.fill.heightM);
  result["bulk_density_kg_m3"] = OrNull(report.fill.bulkDensity);
  result["spread_half_time_s"] = OrNull(report.front.halfTimeS);
  json front = json::array();
  for (std::size_t k = 0; k < report.front.timeS.size(); ++k) front.push_back({report.front.timeS[k], report.front.radiusM[k]});
  result["front_radius_by_time"] = report.front.timeS.empty() ? json(nullptr) : front;
  json byGap = json::array();
  for (const PileMeasure::GapVariant& v : pile.byGap)
    byGap.push_back({{"pile_gap_ratio", v.gapRatio}, {"alpha_deg", v.alphaDeg}, {"excluded_grains", v.excludedGrains}});
  result["alpha_by_gap"] = pile.byGap.empty() ? json(nullptr) : byGap;
}

/// What ran and how fast.
void AddRunKeys(const RunReport& report, const SceneFile& file, json& result) {
  result["grains"] = report.grains;
  result["spheres"] = report.spheres;
  result["walls"] = report.walls;
  result["steps"] = report.steps;
  result["planned_steps"] = report.plannedSteps;
  result["dt_s"] = report.dt;
  result["simulated_s"] = report.simulated;
  result["duration_s"] = file.run.duration;
  result["wall_s"] = report.wallSeconds;
  result["setup_s"] = report.setupSeconds;
  result["cpu_s"] = report.cpuSeconds;
  result["steps_per_s"] = PerSecond(static_cast<double>(report.steps), report.wallSeconds);
  result["sphere_steps_per_s"] =
      PerSecond(static_cast<double>(report.steps) * static_cast<double>(report.spheres), report.wallSeconds);
  result["threads"] = report.threads;
}

/// The grains the fill made, one entry per size class: how many, and the shape in the grain's own
/// frame ([x, y, z, r] of each sphere, m) with its volume, so another code can be given the same mix.
void AddGrainKeys(const SceneFile& file, json& result) {
  if (!file.repose) return;
  const GrainMix mix = ReposeGrainMix(file);
  json classes = json::array();
  for (std::size_t k = 0; k < mix.shapes.size(); ++k) {
    json spheres = json::array();
    for (const dem::ClumpSphere& s : mix.shapes[k].spheres) {
      spheres.push_back({s.offset.x, s.offset.y, s.offset.z, s.radius});
    }
    classes.push_back({{"count", mix.counts[k]}, {"volume_m3", mix.shapes[k].volume}, {"spheres", spheres}});
  }
  result["grain_classes"] = classes;
}

/// The model's choices, in the scene file's words.
void AddModelKeys(const dem::SceneDesc& scene, json& result) {
  result["precision"] = scene.precision == dem::EPrecision::Float ? "float" : "double";
  result["rolling_lever"] = scene.rollingLever == dem::ERollingLever::Body ? "body" : "sphere";
  result["rolling_model"] = scene.rollingModel == dem::ERollingModel::RelativeSpin ? "liggghts_cdt" : "edem_cdt";
  const auto normal = [](dem::ENormalForce f) { return f == dem::ENormalForce::Total ? "total" : "elastic"; };
  result["rolling_normal_force"] = normal(scene.rollingNormalForce);
  result["coulomb_normal_force"] = normal(scene.coulombNormalForce);
  result["damping_step"] = scene.dampingStep == dem::EDampingStep::EndOfStep ? "end_of_step" : "half_step";
}

/// The world's size and use, how the run ended, its watchdog, state hash and checkpoints.
void AddEndKeys(const RunReport& report, json& result) {
  result["arena_bytes"] = report.arenaBytes;
  result["capacity"] = {{"max_spheres", report.capacity.maxSpheres}, {"max_bodies", report.capacity.maxBodies},
                        {"max_walls", report.capacity.maxWalls},     {"max_pairs", report.capacity.maxPairs},
                        {"max_cells", report.capacity.maxCells}};
  result["peak"] = {{"pairs", report.peak.pairs}, {"cells", report.peak.cells}};
  result["neighbour_rebuilds"] = report.neighbourRebuilds;
  result["kinetic_energy_j"] = report.kineticEnergy;
  result["stopped_at_rest"] = report.stoppedAtRest;
  result["rest_rms_speed_m_s"] = OrNull(report.restRmsSpeed);
  result["sphere_steps"] = static_cast<double>(report.steps) * static_cast<double>(report.spheres);
  result["end"] = EndName(report.end);
  result["interrupted"] = report.end == ERunEnd::Interrupted;
  result["failed"] = report.end == ERunEnd::Failed || report.end == ERunEnd::Refused;
  result["refused"] = report.end == ERunEnd::Refused;
  result["failure"] = report.end == ERunEnd::Failed || report.end == ERunEnd::Refused ? json(report.failure) : json(nullptr);
  result["failure_quantity"] = report.end == ERunEnd::Failed ? json(report.failureQuantity) : json(nullptr);
  result["watchdog_checks"] = report.watchdogChecks;
  result["watchdog_s"] = report.watchdogSeconds;
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(report.stateHash));
  result["state_hash"] = hash;
  result["resumed_at_step"] = report.resumedAtStep ? nlohmann::json(*report.resumedAtStep) : nlohmann::json(nullptr);
  result["checkpoints_written"] = report.checkpointsWritten;
  result["checkpoint_s"] = report.checkpointSeconds;
  result["checkpoint_bytes"] = report.checkpointBytes;
  result["stop_signal"] = report.stopSignal == 0 ? nlohmann::json(nullptr) : nlohmann::json(report.stopSignal);
}

}  // namespace

std::string ResultJsonText(const RunReport& report, const SceneFile& file) {
  json result;
  AddPileKeys(report, result);
  AddRunKeys(report, file, result);
  AddGrainKeys(file, result);
  AddModelKeys(file.scene, result);
  AddEndKeys(report, result);
  result["build"] = dem::BuildConfigString();
  result["physics_version"] = dem::cPhysicsVersion;
  result["version"] = std::string(ReposeVersion());
  result["seed"] = file.run.seed;
  result["files"] = report.files;
  result["scene"] = SceneEcho(file);
  return result.dump(2) + "\n";
}

const std::vector<std::string>& ResultMeasurementKeys() {
  static const std::vector<std::string> keys{"alpha_deg",         "alpha_x_deg",        "alpha_z_deg",
                                             "alpha_fit_deg",     "alpha_top_deg",      "alpha_com_deg",
                                             "pile_height_m",     "pile_top_height_m",  "pile_footprint_diameter_m",
                                             "pile_radius_m",     "stray_share",        "bulk_density_kg_m3",
                                             "fill_height_m",     "fill_mass_kg",       "spread_half_time_s"};
  return keys;
}

}  // namespace repose
