#include "calibrate/calibration_json.h"

#include <nlohmann/json.hpp>

#include "calibrate/calibration_cost.h"
#include "dem/world.h"

namespace repose {

namespace {

nlohmann::json AnswerJson(const CalibrateOptions& o, const CalibrationAnswer& a, const std::optional<double>& secondary) {
  return {{"value", a.value},
          {"interval_95", {a.lo95, a.hi95}},
          {"interval_95_bounded", {a.lo95Bounded, a.hi95Bounded}},
          {"interval_68", {a.lo68, a.hi68}},
          {"half_width_95", a.halfWidthValue},
          {"half_width_95_deg", a.halfWidthDeg},
          {"slope_deg_per_unit", a.slopeDegPerUnit},
          {"response", a.degree == 2 ? "parabola" : "line"},
          {"full_runs_in_fit", a.fullRuns},
          {"sd_run_deg", a.sdRunDeg},
          {"sd_dof", a.dof},
          {"sd_all_runs_deg", a.sdAllRunsDeg},
          {"sd_all_runs_dof", a.dofAllRuns},
          {"predicted_deg", a.predictedDeg},
          {"one_run_95_deg", {a.oneRunLo, a.oneRunHi}},
          {"mean_seeds", a.meanSeeds},
          {"mean_95_deg", {a.meanLo, a.meanHi}},
          {"cheap_offset_deg", a.cheapOffsetDeg ? nlohmann::json(*a.cheapOffsetDeg) : nlohmann::json(nullptr)},
          {"cheap_offset_se_deg", a.cheapOffsetDeg ? nlohmann::json(a.cheapOffsetSeDeg) : nlohmann::json(nullptr)},
          {"own_runs_deg", a.ownAnglesDeg},
          {"own_runs_broke", a.ownBroke},
          {"own_mean_deg", a.ownAnglesDeg.empty() ? nlohmann::json(nullptr) : nlohmann::json(OwnMean(a))},
          {"own_mean_within_prediction", !a.ownAnglesDeg.empty() && a.meanLo <= OwnMean(a) && OwnMean(a) <= a.meanHi},
          {"converged", a.converged},
          {"stop_reason", a.stopReason},
          {"command", AnswerCommand(o, a, secondary)}};
}

}  // namespace

std::string CalibrationJson(const CalibrateOptions& o, const std::optional<CheapFidelity>& cheap,
                            const std::vector<CalibrationRunKey>& keys, const std::vector<CurveSearch>& curves,
                            const BatchState& state, const std::string& machine) {
  nlohmann::json j;
  j["scene"] = o.scenePath.empty() ? "the paper's scene" : o.scenePath;
  j["overrides"] = o.overrides;
  j["target_deg"] = o.targetDeg;
  j["target_sd_deg"] = o.targetSdDeg;
  j["tolerance_deg"] = o.toleranceDeg;
  j["tolerance_value"] = o.toleranceValue;
  j["max_runs"] = o.maxRuns;
  j["max_cpu_hours"] = o.maxCpuHours;
  j["seeds"] = o.seeds;
  nlohmann::json params = nlohmann::json::array();
  for (const CalibrateParam& p : o.params) params.push_back({{"key", p.key}, {"range", {p.lo, p.hi}}, {"log_scale", SearchedInLog(p)}});
  j["params"] = params;
  j["fidelity"] = cheap ? nlohmann::json{{"name", cheap->name}, {"sets", cheap->sets}, {"seeds", cheap->seeds}, {"source", cheap->source}}
                        : nlohmann::json(nullptr);
  bool done = true, failed = false;
  nlohmann::json jc = nlohmann::json::array();
  for (std::size_t c = 0; c < curves.size(); ++c) {
    const CurveSearch& curve = curves[c];
    done = done && (curve.answer || !curve.error.empty());
    failed = failed || !curve.error.empty();
    nlohmann::json values = nlohmann::json::array();
    for (const CalibrationPoint& p : curve.history) {
      values.push_back({{"value", p.value},
                        {"fidelity", FidelityName(p.fidelity)},
                        {"phase", p.phase},
                        {"angles_deg", p.anglesDeg},
                        {"mean_deg", p.anglesDeg.empty() ? nlohmann::json(nullptr) : nlohmann::json(p.MeanDeg())},
                        {"sd_deg", p.SdDeg()},
                        {"broke_runs", p.brokeRuns}});
    }
    jc.push_back({{"secondary", curve.secondary ? nlohmann::json(*curve.secondary) : nlohmann::json(nullptr)},
                  {"answer", curve.answer ? AnswerJson(o, *curve.answer, curve.secondary) : nlohmann::json(nullptr)},
                  {"error", curve.error.empty() ? nlohmann::json(nullptr) : nlohmann::json(curve.error)},
                  {"values", values}});
  }
  j["status"] = !done ? "running" : (o.params.size() == 1 && failed ? "error" : "done");
  if (o.params.size() == 1) j["answer"] = jc[0]["answer"];
  j["curves"] = jc;
  nlohmann::json runs = nlohmann::json::array();
  for (std::size_t i = 0; i < keys.size() && i < state.results.size(); ++i) {
    const CalibrationRunKey& k = keys[i];
    nlohmann::json run{{"case", (*state.plan)[i].name}, {"value", k.value}, {"fidelity", FidelityName(k.fidelity)},
                       {"phase", k.phase}, {"seed", k.seed}};
    if (curves[k.curve].secondary) run["secondary"] = *curves[k.curve].secondary;
    if (const std::optional<CaseResult>& r = state.results[i]) {
      run["alpha_deg"] = r->failed ? nlohmann::json(nullptr) : nlohmann::json(r->alphaDeg);
      run["failed"] = r->failed;
      run["wall_s"] = r->wallSeconds ? nlohmann::json(*r->wallSeconds) : nlohmann::json(nullptr);
      run["cpu_s"] = r->cpuSeconds ? nlohmann::json(*r->cpuSeconds) : nlohmann::json(nullptr);
      run["sphere_steps"] = r->sphereSteps;
      run["reused_from"] = r->reusedFrom ? nlohmann::json(*r->reusedFrom) : nlohmann::json(nullptr);
    } else {
      run["alpha_deg"] = nullptr;
      run["not_done"] = true;
    }
    runs.push_back(run);
  }
  j["runs"] = runs;
  const CalibrationCost cost = CostOf(keys, state, o, curves);
  j["cost"] = {{"runs", cost.runs},
               {"cheap_runs", cost.cheapRuns},
               {"full_runs", cost.fullRuns},
               {"reused_runs", cost.reusedRuns},
               {"wall_s", cost.wallS},
               {"cpu_s", cost.cpuS},
               {"sphere_steps", cost.sphereSteps},
               {"plain_grid_values", cost.gridValues},
               {"plain_grid_runs", cost.gridValues * o.seeds.size()}};
  j["build"] = dem::BuildConfigString();
  j["machine"] = machine;
  return j.dump(2) + "\n";
}

}  // namespace repose
