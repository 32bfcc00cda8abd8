#include "report/summary.h"

#include <string>

#include "dem/world.h"
#include "common/version.h"

namespace repose {

namespace {

const char* Plural(std::int64_t n) { return n == 1 ? "" : "s"; }

}  // namespace

void PrintSummary(std::FILE* out, const RunReport& report, const SceneFile& file, const std::string& outDir) {
  const double rate = report.wallSeconds > 0.0 ? static_cast<double>(report.steps) / report.wallSeconds : 0.0;
  std::fprintf(out, "repose %.*s | %s\n", static_cast<int>(ReposeVersion().size()), ReposeVersion().data(),
               dem::BuildConfigString());
  std::fprintf(out, "scene   %lld %s (%lld sphere%s), %lld wall%s, dt %.4g s, %lld steps to %.4g s, %d thread%s%s%s%s\n",
               static_cast<long long>(report.grains), report.grains == 1 ? "body" : "bodies",
               static_cast<long long>(report.spheres), Plural(report.spheres), static_cast<long long>(report.walls),
               Plural(report.walls), report.dt, static_cast<long long>(report.plannedSteps), file.run.duration,
               report.threads, Plural(report.threads),
               file.scene.precision == dem::EPrecision::Float ? ", contact law in float" : "",
               file.scene.rollingLever == dem::ERollingLever::Body ? ", rolling lever from the centre of mass" : "",
               file.scene.rollingModel == dem::ERollingModel::RelativeSpin ? ", rolling model liggghts_cdt" : "");
  const char* end = report.end == ERunEnd::Completed     ? "completed"
                    : report.end == ERunEnd::Interrupted ? "INTERRUPTED"
                                                         : "FAILED";
  std::fprintf(out, "run     %s: %.4g s simulated in %.3g s (%.3g steps/s, %.3g sphere-steps/s); setup %.3g s\n", end,
               report.simulated, report.wallSeconds, rate, rate * static_cast<double>(report.spheres),
               report.setupSeconds);
  if (report.end == ERunEnd::Failed) std::fprintf(out, "failure %s\n", report.failure.c_str());
  std::fprintf(out, "memory  arena %.3g MiB; peak %lld pairs (capacity %lld), %lld cells (capacity %lld)\n",
               static_cast<double>(report.arenaBytes) / (1024.0 * 1024.0), static_cast<long long>(report.peak.pairs),
               static_cast<long long>(report.capacity.maxPairs), static_cast<long long>(report.peak.cells),
               static_cast<long long>(report.capacity.maxCells));
  if (report.pile.alphaDeg) {
    std::fprintf(out, "pile    alpha %.3f deg (x %.3f, z %.3f), height %.4g m, %lld grain%s excluded\n",
                 *report.pile.alphaDeg, report.pile.alphaXDeg.value_or(0.0), report.pile.alphaZDeg.value_or(0.0),
                 report.pile.pileHeight.value_or(0.0), static_cast<long long>(report.pile.excludedGrains.value_or(0)),
                 Plural(report.pile.excludedGrains.value_or(0)));
    char fit[64] = "n/a (pile too small for a profile)";
    if (report.pile.alphaFitDeg) std::snprintf(fit, sizeof fit, "%.3f deg", *report.pile.alphaFitDeg);
    std::fprintf(out, "        fitted surface line %s; footprint radius %.4g m about (%.4g, %.4g)\n", fit,
                 report.pile.footprintRadius.value_or(0.0), report.pile.x0.value_or(0.0), report.pile.z0.value_or(0.0));
    std::fprintf(out, "        other readings: to the top of the highest sphere %.3f deg, from grain centres of mass %.3f deg\n",
                 report.pile.alphaTopDeg.value_or(0.0), report.pile.alphaComDeg.value_or(0.0));
    std::fprintf(out, "        top %.4g m, footprint diameter %.4g m, stray share %.3g\n",
                 report.pile.pileTopHeight.value_or(0.0), report.pile.footprintDiameter.value_or(0.0),
                 report.pile.strayShare.value_or(0.0));
  }
  if (report.fill.bulkDensity) {
    std::fprintf(out, "fill    before the lift: bulk density %.4g kg/m^3, height %.4g m, mass %.4g kg\n",
                 *report.fill.bulkDensity, report.fill.heightM.value_or(0.0), report.fill.massKg.value_or(0.0));
  }
  if (report.front.halfTimeS) {
    std::fprintf(out, "front   while lifting: half time %.3g s, radius %.4g m to %.4g m\n", *report.front.halfTimeS,
                 report.front.radiusM.front(), report.front.radiusM.back());
  }
  std::string files;
  for (const std::string& name : report.files) files += (files.empty() ? "" : ", ") + outDir + "/" + name;
  std::fprintf(out, "wrote   %s\n", files.c_str());
}

}  // namespace repose
