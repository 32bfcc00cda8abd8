#include "calibrate/joint_outputs.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "calibrate/calibrate_params.h"
#include "calibrate/joint_plots.h"
#include "common/files.h"
#include "common/text_format.h"
#include "dem/world.h"
#include "report/machine.h"
#include "report/markdown_table.h"

namespace repose {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int cLabRuns = 3;  ///< the lab mean the sensitivity's half-widths are for

/// "per mm" style units of a parameter's u: per unit of the value, or per decade in log.
std::string PerU(const CalibrateParam& p, bool log) { return log ? "per decade of " + ShortKey(p.key) : "per unit of " + ShortKey(p.key); }

JointSensitivity SensitivityOf(const JointModel& m, const Point2& at) {
  JointSensitivity s;
  const SurfaceFit& f = m.Fit();
  if (f.degree == 0) return s;
  s.fitted = true, s.at = at;
  s.perU = f.Gradient(at);
  for (int i = 0; i < f.responses; ++i) {
    s.sd.push_back(f.Sd(i));
    std::array<double, 2> row{};
    for (int a = 0; a < 2; ++a) row[a] = s.perU[i][a] * 2.0 * f.scale[a] / std::max(f.Sd(i), 1e-300);
    s.scaled.push_back(row);
  }
  s.separation = SeparationOf(s.perU, f.covariance, {2.0 * f.scale[0], 2.0 * f.scale[1]}, cLabRuns);
  return s;
}

double FromUOf(bool log, double u) { return log ? std::pow(10.0, u) : u; }

json Finite(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

std::string Range(double lo, double hi, bool loBounded, bool hiBounded) {
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "(" + std::string here.
  const auto end = [](double v, bool bounded) {
    std::string text = bounded ? "" : "(";
    text.append(FormatG(v, 4));
    if (!bounded) text.append(", the range's end)");
    return text;
  };
  return end(lo, loBounded).append(" to ").append(end(hi, hiBounded));
}

/// calibration.json's answer.lack_of_fit: per measurement, the test of the fit against its replicate runs.
json LackOfFitJson(const CalibrateOptions& o, const JointAnswer& a) {
  json out = json::object();
  for (std::size_t i = 0; i < o.targets.size() && i < a.lackOfFit.size(); ++i) {
    const LackOfFit& t = a.lackOfFit[i];
    out[o.targets[i].name] = t.tested ? json{{"f", Finite(t.f)}, {"dof_lack_of_fit", t.dofLackOfFit}, {"dof_pure", t.dofPure},
                                             {"p", t.p}, {"pure_sd", t.pureSd}, {"fit_sd", t.fitSd}}
                                      : json{{"tested", false}, {"dof_pure", t.dofPure}};
  }
  return out;
}

/// The report's paragraph on whether the fit's shape holds against the runs' own scatter.
std::string LackOfFitText(const CalibrateOptions& o, const JointAnswer& a) {
  std::string tested, untested;
  for (std::size_t i = 0; i < o.targets.size() && i < a.lackOfFit.size(); ++i) {
    const LackOfFit& t = a.lackOfFit[i];
    if (!t.tested) {
      untested += (untested.empty() ? "" : ", ") + o.targets[i].name;
      continue;
    }
    tested += "\n| " + o.targets[i].name + " | " + FormatG(t.fitSd, 3) + " | " + FormatG(t.pureSd, 3) + " (" + FormatG(t.dofPure, 3) +
              " dof) | " + (std::isfinite(t.f) ? Format("%.2f", t.f) : std::string("inf")) + " on " + FormatG(t.dofLackOfFit, 3) +
              " and " + FormatG(t.dofPure, 3) + " dof | " + FormatG(t.p, 2) + " |";
  }
  std::string md;
  if (!tested.empty()) {
    md += a.fitHolds ? "The fit's shape holds against the runs' own scatter (replicate runs, lack-of-fit F test at " +
                           FormatG(100.0 * LackOfFitLevel(static_cast<int>(o.targets.size())), 2) + "% each):\n\n"
                     : "**The fit does not hold**: its residuals scatter more than replicate runs do (lack-of-fit F test at " +
                           FormatG(100.0 * LackOfFitLevel(static_cast<int>(o.targets.size())), 2) +
                           "% each), so the region covers less than it says. A finer grid (`--grid`) or narrower ranges "
                           "give a fit that holds.\n\n";
    md += "| measurement | one run's sd, fit | one run's sd, replicates | F | p |\n| --- | ---: | ---: | ---: | ---: |" + tested + "\n\n";
  }
  if (!untested.empty()) {
    md += "Lack of fit not tested for " + untested +
          ": the fit's runs hold no replicates (`--grid-seeds 2` makes every grid point twice), so nothing says "
          "whether the fitted shape follows the response.\n\n";
  }
  return md;
}

json JsonOf(const CalibrateOptions& o, const std::vector<JointRun>& runs, const std::optional<JointAnswer>& answer,
            const JointSensitivity& sens, const std::string& error, const std::string& machine, const std::array<bool, 2>& log) {
  json j;
  j["scene"] = o.scenePath.empty() ? "the paper's scene" : o.scenePath;
  j["overrides"] = o.overrides;
  j["targets"] = json::array();
  for (const JointTarget& t : o.targets) j["targets"].push_back({{"name", t.name}, {"value", t.value}, {"sd", t.sd}});
  j["params"] = json::array();
  for (int a = 0; a < 2; ++a) j["params"].push_back({{"key", o.params[a].key}, {"range", {o.params[a].lo, o.params[a].hi}}, {"log_scale", log[a]}});
  j["tolerance_share"] = o.toleranceShare;
  j["max_runs"] = o.maxRuns;
  j["seeds"] = o.seeds;
  j["error"] = error.empty() ? json(nullptr) : json(error);
  const bool done = answer && answer->own.size() + static_cast<std::size_t>(answer->ownBroke) >= o.seeds.size();
  j["status"] = !error.empty() ? "failed" : (done ? "done" : "running");
  j["machine"] = machine;
  j["answer"] = nullptr;
  if (answer) {
    const JointAnswer& a = *answer;
    json ja;
    for (int k = 0; k < 2; ++k) {
      ja["values"][o.params[k].key] = a.value[k];
      ja["region95"][o.params[k].key] = {{"lo", a.lo95[k]}, {"hi", a.hi95[k]}, {"lo_bounded", a.region.lo95Bounded[k]},
                                         {"hi_bounded", a.region.hi95Bounded[k]}};
      ja["region68"][o.params[k].key] = {{"lo", a.lo68[k]}, {"hi", a.hi68[k]}};
    }
    ja["band"] = a.region.band;
    ja["converged"] = a.converged;
    ja["stop_reason"] = a.stopReason;
    ja["fit"] = {{"of", a.fitOf}, {"runs", a.fitRuns}, {"degree", a.fit.degree}, {"dof", a.fit.dof}};
    ja["statistic"] = a.region.statistic;
    ja["critical95"] = a.region.critical95;
    ja["condition"] = Finite(a.region.condition);
    for (std::size_t i = 0; i < o.targets.size(); ++i) {
      const std::string& n = o.targets[i].name;
      ja["run_sd"][n] = a.runSd[i];
      ja["predicted"][n] = a.region.predicted[i];
      ja["mean_prediction95"][n] = {a.meanLo[i], a.meanHi[i]};
      ja["correlation"][n] = a.correlation[i];
    }
    ja["mean_seeds"] = a.meanSeeds;
    ja["own_runs"] = a.own;
    ja["own_broke"] = a.ownBroke;
    ja["lack_of_fit"] = LackOfFitJson(o, a);
    // Null when no measurement could be tested: an untested fit is not a fit that holds.
    const bool tested = std::any_of(a.lackOfFit.begin(), a.lackOfFit.end(), [](const LackOfFit& t) { return t.tested; });
    ja["fit_holds"] = tested ? json(a.fitHolds) : json(nullptr);
    j["answer"] = ja;
  }
  j["sensitivity"] = nullptr;
  if (sens.fitted) {
    json js;
    js["at"] = {o.params[0].key, FromUOf(log[0], sens.at[0]), o.params[1].key, FromUOf(log[1], sens.at[1])};
    for (std::size_t i = 0; i < o.targets.size(); ++i) {
      js["per_u"][o.targets[i].name] = sens.perU[i];
      js["sds_over_range"][o.targets[i].name] = sens.scaled[i];
      js["run_sd"][o.targets[i].name] = sens.sd[i];
    }
    js["u"] = {log[0] ? "log10" : "value", log[1] ? "log10" : "value"};
    js["angle_between_deg"] = sens.separation.angleDeg;
    js["condition"] = Finite(sens.separation.condition);
    js["lab_runs"] = cLabRuns;
    js["half_width95_u"] = {Finite(sens.separation.halfWidth95[0]), Finite(sens.separation.halfWidth95[1])};
    j["sensitivity"] = js;
  }
  j["runs"] = json::array();
  for (const JointRun& r : runs) {
    j["runs"].push_back({{"values", r.value}, {"seed", r.seed}, {"phase", r.phase},
                         {"measures", r.measures ? json(*r.measures) : json(nullptr)}});
  }
  return j;
}

/// The ends of the ranges the answer's 95% region runs to ("the lower end of `KEY` (0.0025)"), or
/// nothing when the measurements bound it everywhere.
std::string OpenEnds(const CalibrateOptions& o, const JointAnswer& a) {
  std::string ends;
  for (int k = 0; k < 2; ++k) {
    const auto add = [&](bool bounded, const char* which, double at) {
      if (bounded) return;
      ends += (ends.empty() ? "" : " and ") + std::string("the ") + which + " end of `" + o.params[k].key + "` (" +
              FormatG(at, 4) + ")";
    };
    add(a.region.lo95Bounded[k], "lower", o.params[k].lo);
    add(a.region.hi95Bounded[k], "upper", o.params[k].hi);
  }
  return ends;
}

std::string ReportOf(const CalibrateOptions& o, const std::vector<JointRun>& runs, const std::optional<JointAnswer>& answer,
                     const JointSensitivity& sens, const std::string& error, const std::string& machine, const std::array<bool, 2>& log) {
  std::string md = "# Joint calibration of `" + o.params[0].key + "` and `" + o.params[1].key + "`\n\nTargets:";
  for (const JointTarget& t : o.targets) md += " " + t.name + " = " + FormatG(t.value, 6) + (t.sd > 0 ? " +- " + FormatG(t.sd, 3) : "") + ";";
  md += " ranges " + FormatG(o.params[0].lo, 4) + " to " + FormatG(o.params[0].hi, 4) + (log[0] ? " (searched in log10)" : "") + " and " +
        FormatG(o.params[1].lo, 4) + " to " + FormatG(o.params[1].hi, 4) + (log[1] ? " (searched in log10)" : "") + ". " +
        std::to_string(runs.size()) + " runs so far.\n\n";
  if (!error.empty()) md += "**No answer**: " + error + "\n\n";
  if (answer) {
    const JointAnswer& a = *answer;
    md += "## The answer\n\n";
    for (int k = 0; k < 2; ++k) {
      md += "- `" + o.params[k].key + "` = **" + FormatG(a.value[k], 4) + "**, 95% region " +
            Range(a.lo95[k], a.hi95[k], a.region.lo95Bounded[k], a.region.hi95Bounded[k]) + ", 68% " + FormatG(a.lo68[k], 4) + " to " +
            FormatG(a.hi68[k], 4) + "\n";
    }
    md += a.region.band ? "- **The measurements do not fix both parameters**: the 95% region is a band that runs to both ends of a range "
                          "(region.svg). Any point of the band gives the targets within the runs' scatter.\n"
                        : OpenEnds(o, a).empty()
                        ? "- The 95% region is closed inside the ranges: the measurements fix both parameters to it.\n"
                        : "- The 95% region is closed except where it reaches " + OpenEnds(o, a) +
                              ": there the range searched bounds it, not the measurements.\n";
    md += "- Stop: " + a.stopReason + ". Fit of " + a.fitOf + ": " + std::to_string(a.fitRuns) + " runs, " +
          (a.fit.degree == 2 ? "a quadratic" : "a plane") + ", " + FormatG(a.fit.dof, 3) + " degrees of freedom; T = " +
          Format("%.2f", a.region.statistic) + " at the answer against the 95% bound " + Format("%.2f", a.region.critical95) + ".\n\n";
    std::vector<std::vector<std::string>> rows;
    for (std::size_t i = 0; i < o.targets.size(); ++i) {
      double mean = 0.0;
      for (const std::vector<double>& own : a.own) mean += own[i] / static_cast<double>(a.own.size());
      rows.push_back({o.targets[i].name, FormatG(a.runSd[i], 3), FormatG(a.region.predicted[i], 5),
                      FormatG(a.meanLo[i], 5) + " to " + FormatG(a.meanHi[i], 5), a.own.empty() ? "-" : FormatG(mean, 5)});
    }
    md += MarkdownTable({"measurement", "one run's sd", "predicted at the answer",
                         "95% prediction of a " + std::to_string(a.meanSeeds) + "-run mean", "the answer's own runs (mean)"},
                        rows, "lrrrr") +
          "\n";
    if (o.targets.size() >= 2) md += "Correlation of one run's first two measurements: " + Format("%.2f", a.correlation[0][1]) + ".\n\n";
    md += LackOfFitText(o, a);
  }
  if (sens.fitted) {
    md += "## Sensitivity (the fit of every run" + std::string(answer ? ", at the answer" : ", at the ranges' centre") + ")\n\n";
    std::vector<std::vector<std::string>> rows;
    for (std::size_t i = 0; i < o.targets.size(); ++i) {
      rows.push_back({o.targets[i].name, FormatG(sens.sd[i], 3), FormatG(sens.perU[i][0], 4), FormatG(sens.perU[i][1], 4),
                      Format("%.1f", sens.scaled[i][0]), Format("%.1f", sens.scaled[i][1])});
    }
    md += MarkdownTable({"measurement", "one run's sd", "d/d " + ShortKey(o.params[0].key) + " (" + PerU(o.params[0], log[0]) + ")",
                         "d/d " + ShortKey(o.params[1].key) + " (" + PerU(o.params[1], log[1]) + ")",
                         "sds over " + ShortKey(o.params[0].key) + "'s range", "sds over " + ShortKey(o.params[1].key) + "'s range"},
                        rows, "lrrrrr");
    const JointSeparation& sep = sens.separation;
    const auto half = [&](int a) {
      const CalibrateParam& p = o.params[a];
      const double range = log[a] ? std::log10(p.hi / p.lo) : p.hi - p.lo;
      if (!std::isfinite(sep.halfWidth95[a])) return std::string("not fixed");
      if (sep.halfWidth95[a] > range) return std::string("not fixed (the half-width is wider than the range searched)");
      return log[a] ? "a factor of " + Format("%.2f", std::pow(10.0, sep.halfWidth95[a])) : "+-" + FormatG(sep.halfWidth95[a], 3);
    };
    md += "\nThe first two measurements' gradients, each parameter scaled by its range, lie " + Format("%.0f", sep.angleDeg) +
          " deg apart (90: each moves with its own parameter; 0: they move together and fix the pair along one direction only); "
          "condition number " + (std::isfinite(sep.condition) ? Format("%.1f", sep.condition) : std::string("infinite")) +
          ". A lab mean of " + std::to_string(cLabRuns) + " runs would fix `" + o.params[0].key + "` to " + half(0) + " and `" +
          o.params[1].key + "` to " + half(1) + " (95%, linearised here, the fit's own error aside).\n\n";
  }
  md += "Machine: " + machine + ", build `" + dem::BuildConfigString() + "`. Every run: `cases/<name>/`; every figure: calibration.json.\n";
  return md;
}

}  // namespace

JointFiles::JointFiles(const CalibrateOptions& options) : mOptions(options), mMachine(MachineDescription()) {
  for (int a = 0; a < 2; ++a) mLog[a] = options.params[a].lo > 0.0 && options.params[a].hi >= 10.0 * options.params[a].lo;
}

void JointFiles::Update(const JointSearch& search, const std::string& error) {
  mRuns = search.History();
  mAnswer = search.Answer();
  mError = error;
  mGlobal = search.GlobalModel();
  const Point2 centre{0.5 * (search.U(0, mOptions.params[0].lo) + search.U(0, mOptions.params[0].hi)),
                      0.5 * (search.U(1, mOptions.params[1].lo) + search.U(1, mOptions.params[1].hi))};
  mGlobalRegion = mGlobal->Usable() ? mGlobal->Region(61, mAnswer ? mAnswer->region.estimate : centre) : JointRegion{};
  mSensitivity = SensitivityOf(*mGlobal, mAnswer ? mAnswer->region.estimate : centre);
}

std::string JointFiles::Describe(const CaseResult& result) const {
  if (result.failed) return "broke (" + result.failure + ")";
  std::string text;
  for (const JointTarget& t : mOptions.targets) {
    const auto found = result.numbers.find(t.name);
    text += (text.empty() ? "" : ", ") + t.name + " " + (found == result.numbers.end() ? std::string("none") : FormatG(found->second, 5));
  }
  return text;
}

void JointFiles::Write(const BatchState& state) {
  (void)state;
  const fs::path dir(mOptions.outDir);
  WriteFileAtomically(dir / "calibration.json", JsonOf(mOptions, mRuns, mAnswer, mSensitivity, mError, mMachine, mLog).dump(2) + "\n");
  const JointPlotData plot{&mOptions, mLog, &mRuns, mAnswer ? &*mAnswer : nullptr, mGlobal ? &*mGlobal : nullptr, &mGlobalRegion};
  WriteFileAtomically(dir / "region.svg", RegionSvg(plot));
  WriteFileAtomically(dir / "maps.svg", MapsSvg(plot));
  WriteFileAtomically(dir / "report.md", ReportOf(mOptions, mRuns, mAnswer, mSensitivity, mError, mMachine, mLog));
  if (!mCalibratedToml.empty()) WriteFileAtomically(dir / "calibrated.toml", mCalibratedToml);
}

std::string JointAnswerLine(const CalibrateOptions& o, const JointAnswer& a) {
  std::string line;
  for (int k = 0; k < 2; ++k) {
    line += (k ? "; " : "") + o.params[k].key + " = " + FormatG(a.value[k], 4) + " (95%: " +
            Range(a.lo95[k], a.hi95[k], a.region.lo95Bounded[k], a.region.hi95Bounded[k]) + ")";
  }
  if (!a.converged) line += "; " + a.stopReason;
  return line;
}

}  // namespace repose
