/// The stability map (issue 14 item 3, docs/stability.md): one binary impact per cell over G,
/// restitution, impact speed, step (in Rayleigh steps), radius ratio, precision and impact kind,
/// with the host's setup check and watchdog run on each. Writes stability_map.csv, one heat-map
/// SVG per kind, precision and radius ratio, and summary.txt (the safe region the docs quote).
///
///   stability_map [output folder, default bench/results/stability]

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "dem/world.h"
#include "stability_heat_map.h"
#include "stability_impact.h"

namespace {

using stability::Cell;
using stability::EImpactKind;

const stability::MapAxes cAxes{{1e5, 1e7, 1e9, 1e11}, {0.01, 0.1, 0.5, 1.0}, {0.01, 0.5, 5.0, 50.0},
                               {0.05, 0.25, 0.5, 0.8, 1.0, 1.5}};
// The radius ratio only changes the sphere-sphere contact; the walls see one radius.
const std::vector<double> cRadiusRatios{1.0, 3.0, 10.0};

std::string Num(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

const char* PrecisionName(dem::EPrecision p) { return p == dem::EPrecision::Double ? "double" : "float"; }

std::vector<stability::CellInput> Grid() {
  std::vector<stability::CellInput> grid;
  for (EImpactKind kind : {EImpactKind::SphereSphere, EImpactKind::SphereWall, EImpactKind::ClumpWall})
    for (dem::EPrecision precision : {dem::EPrecision::Double, dem::EPrecision::Float})
      for (double ratio : kind == EImpactKind::SphereSphere ? cRadiusRatios : std::vector<double>{1.0})
        for (double g : cAxes.shearModuli)
          for (double e : cAxes.restitutions)
            for (double v : cAxes.speeds)
              for (double f : cAxes.dtFractions) grid.push_back({kind, precision, g, e, v, f, ratio});
  return grid;
}

void WriteCsv(const std::vector<Cell>& cells, const std::filesystem::path& file) {
  std::ofstream csv(file);
  csv << "kind,precision,shear_modulus_pa,restitution,impact_speed_m_s,dt_rayleigh_fraction,radius_ratio,dt_s,"
         "rayleigh_step_s,steps_per_contact,touched,separated,restitution_measured,restitution_error,"
         "max_overlap_over_r,energy_ratio,energy_ratio_expected,energy_created,setup_refused,watchdog,"
         "watchdog_step,watchdog_every_step,kernel_status,steps\n";
  for (const Cell& c : cells) {
    const stability::CellInput& in = c.input;
    const stability::CellResult& r = c.result;
    csv << stability::KindName(in.kind) << ',' << PrecisionName(in.precision) << ',' << Num(in.shearModulus) << ','
        << Num(in.restitution) << ',' << Num(in.speed) << ',' << Num(in.dtFraction) << ',' << Num(in.radiusRatio) << ','
        << Num(r.dt) << ',' << Num(r.rayleighStep) << ',' << Num(r.stepsPerContact) << ',' << r.touched << ','
        << r.separated << ',' << Num(r.restitution) << ',' << Num(r.restitutionError) << ',' << Num(r.maxOverlapRatio)
        << ',' << Num(r.energyRatio) << ',' << Num(in.restitution * in.restitution) << ',' << r.energyCreated << ','
        << r.refused << ',' << r.watchdog << ',' << r.watchdogStep << ',' << r.watchdogDense << ",\""
        << r.kernelStatus << "\"," << r.steps << '\n';
  }
}

/// Good: the restitution within `tolerance` of the asked and no energy made.
bool Good(const Cell& c, double tolerance) {
  return c.result.restitutionError <= tolerance && !c.result.energyCreated;
}

/// For each step fraction and least restitution, the fastest impact speed up to which every cell
/// (all G, kinds, precisions, ratios) is good, and what the guards did with the bad ones.
std::string Summary(const std::vector<Cell>& cells) {
  std::ostringstream out;
  for (double tolerance : {0.05, 0.2}) {
    out << "Fastest speed (m/s) up to which every cell with dt/T_R <= f and e >= e_min has the restitution within "
        << tolerance * 100 << "% and makes no energy (all G, kinds, precisions, ratios; '-' none):\n";
    out << "  f \\ e_min";
    for (double e : cAxes.restitutions) out << "  " << e;
    out << '\n';
    for (double f : cAxes.dtFractions) {
      out << "  " << f;
      for (double emin : cAxes.restitutions) {
        double best = -1.0;
        for (double v : cAxes.speeds) {
          bool all = true;
          for (const Cell& c : cells)
            if (c.input.dtFraction <= f && c.input.restitution >= emin && c.input.speed <= v && !Good(c, tolerance)) all = false;
          if (!all) break;
          best = v;
        }
        out << "  " << (best < 0 ? std::string("-") : Num(best));
      }
      out << '\n';
    }
  }
  // The guards against the bad cells.
  int bad = 0, badRefused = 0, badWatchdog = 0, badDense = 0, badMissed = 0, created = 0, createdMissed = 0,
      goodRefused = 0, total = 0;
  for (const Cell& c : cells) {
    ++total;
    const bool caught = c.result.refused || !c.result.watchdog.empty();
    if (c.result.energyCreated) {
      ++created;
      if (!caught) ++createdMissed;
    }
    if (Good(c, 0.2)) {
      if (c.result.refused) ++goodRefused;
      continue;
    }
    ++bad;
    if (c.result.refused) ++badRefused;
    else if (!c.result.watchdog.empty()) ++badWatchdog;
    else if (!c.result.watchdogDense.empty()) ++badDense;
    else ++badMissed;
  }
  out << "cells " << total << "; bad (error > 20% or energy made) " << bad << ": refused by the setup check "
      << badRefused << ", else stopped by the run loop's watchdog " << badWatchdog
      << ", else caught only by a watchdog at every step " << badDense << ", missed " << badMissed << '\n';
  out << "cells that made energy " << created << ", of them caught by neither guard " << createdMissed << '\n';
  out << "good cells (error <= 20%, no energy made) refused by the setup check: " << goodRefused << '\n';
  return out.str();
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path folder = argc > 1 ? argv[1] : "bench/results/stability";
  std::filesystem::create_directories(folder);
  const auto start = std::chrono::steady_clock::now();
  std::vector<Cell> cells;
  for (const stability::CellInput& in : Grid()) cells.push_back({in, stability::RunCell(in)});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  WriteCsv(cells, folder / "stability_map.csv");
  const std::string config = dem::BuildConfigString();
  for (EImpactKind kind : {EImpactKind::SphereSphere, EImpactKind::SphereWall, EImpactKind::ClumpWall})
    for (dem::EPrecision precision : {dem::EPrecision::Double, dem::EPrecision::Float})
      for (double ratio : kind == EImpactKind::SphereSphere ? cRadiusRatios : std::vector<double>{1.0}) {
        std::string name = std::string("map_") + stability::KindName(kind) + "_" + PrecisionName(precision);
        if (kind == EImpactKind::SphereSphere) name += "_ratio" + Num(ratio);
        std::ofstream(folder / (name + ".svg")) << stability::HeatMapSvg(cells, cAxes, kind, precision, ratio, config);
      }
  std::ostringstream summary;
  summary << "build: " << config << "\ncells: " << cells.size() << " in " << Num(seconds) << " s\n" << Summary(cells);
  std::ofstream(folder / "summary.txt") << summary.str();
  std::cout << summary.str();
  return 0;
}
