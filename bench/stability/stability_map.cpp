/// The stability map (docs/stability.md): one binary impact per cell over G,
/// restitution, impact speed, step (in Rayleigh steps), radius ratio, precision and impact kind,
/// with the host's setup check and watchdog run on each. Writes stability_map.csv, one heat-map
/// SVG per kind, precision and radius ratio, and summary.txt (the safe region the docs quote).
///
///   stability_map [output folder, default bench/results/stability]

#include <algorithm>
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

const stability::MapAxes cAxes{{1e5, 1e6, 1e7, 3e7, 1e9, 1e11},
                               {0.01, 0.05, 0.1, 0.2, 0.5, 1.0},
                               {0.01, 0.1, 0.5, 1.0, 2.0, 5.0, 10.0, 50.0},
                               {0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.4, 0.5, 0.6, 0.8, 1.0, 1.5}};
// Each cell runs at these phases of the first touch within a step and keeps the worst: a pile has
// contacts at every phase (bench/stability/verlet_hertz_scan.py shows the spread).
const std::vector<double> cTouchPhases{0.1, 0.35, 0.6, 0.85};
// The step of the reference run of each cell, in T_R: hundreds of steps per contact.
constexpr double cFineFraction = 0.01;
/// One heat map: a kind, a precision and a radius ratio.
struct MapSlice {
  EImpactKind kind;
  dem::EPrecision precision;
  double radiusRatio;
};
// The radius ratio only changes the sphere-sphere contact; the walls see one radius. Float only
// changes the sphere-sphere law (walls are always double), and a first full run gave the same
// restitution to 6 digits in float and double at every ratio, so float is kept at ratio 1 only.
const MapSlice cSlices[] = {{EImpactKind::SphereSphere, dem::EPrecision::Double, 1.0},
                            {EImpactKind::SphereSphere, dem::EPrecision::Double, 3.0},
                            {EImpactKind::SphereSphere, dem::EPrecision::Double, 10.0},
                            {EImpactKind::SphereSphere, dem::EPrecision::Float, 1.0},
                            {EImpactKind::SphereWall, dem::EPrecision::Double, 1.0},
                            {EImpactKind::ClumpWall, dem::EPrecision::Double, 1.0}};

std::string Num(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.5g", v);
  return text;
}

const char* PrecisionName(dem::EPrecision p) { return p == dem::EPrecision::Double ? "double" : "float"; }

std::vector<stability::CellInput> Grid() {
  std::vector<stability::CellInput> grid;
  for (const MapSlice& slice : cSlices)
    for (double g : cAxes.shearModuli)
      for (double e : cAxes.restitutions)
        for (double v : cAxes.speeds)
          for (double f : cAxes.dtFractions) grid.push_back({slice.kind, slice.precision, g, e, v, f, slice.radiusRatio});
  return grid;
}

void WriteCsv(const std::vector<Cell>& cells, const std::filesystem::path& file) {
  std::ofstream csv(file);
  csv << "kind,precision,shear_modulus_pa,restitution,impact_speed_m_s,dt_rayleigh_fraction,radius_ratio,dt_s,"
         "rayleigh_step_s,steps_per_contact,touched,separated,restitution_measured,restitution_error,"
         "restitution_fine,step_error,max_overlap_over_r,energy_ratio,energy_ratio_expected,energy_created,setup_refused,watchdog,"
         "watchdog_step,watchdog_every_step,kernel_status,steps\n";
  for (const Cell& c : cells) {
    const stability::CellInput& in = c.input;
    const stability::CellResult& r = c.result;
    csv << stability::KindName(in.kind) << ',' << PrecisionName(in.precision) << ',' << Num(in.shearModulus) << ','
        << Num(in.restitution) << ',' << Num(in.speed) << ',' << Num(in.dtFraction) << ',' << Num(in.radiusRatio) << ','
        << Num(r.dt) << ',' << Num(r.rayleighStep) << ',' << Num(r.stepsPerContact) << ',' << r.touched << ','
        << r.separated << ',' << Num(r.restitution) << ',' << Num(r.restitutionError) << ',' << Num(c.fineRestitution) << ',' << Num(c.stepError) << ','
        << Num(r.maxOverlapRatio)
        << ',' << Num(r.energyRatio) << ',' << Num(in.restitution * in.restitution) << ',' << r.energyCreated << ','
        << r.refused << ',' << r.watchdog << ',' << r.watchdogStep << ',' << r.watchdogDense << ",\""
        << r.kernelStatus << "\"," << r.steps << '\n';
  }
}

/// Good: the step changes the restitution by at most `tolerance` (against the fine-step run) and
/// makes at most 1% energy (the e = 1 contact rounds to a few 0.1% either way at 10-20 steps).
bool Good(const Cell& c, double tolerance) {
  return c.stepError <= tolerance && c.result.energyRatio <= 1.01;
}

/// The cells where Hertz still holds: the deepest overlap at most 10% of the smaller radius.
bool Shallow(const Cell& c) { return c.result.maxOverlapRatio <= 0.1; }

/// Which kinds a table covers: the lone spheres, or the clump (whose law differs, see the docs).
struct KindSet {
  const char* name;
  bool clump;
  bool Has(const Cell& c) const { return (c.input.kind == EImpactKind::ClumpWall) == clump; }
};
const KindSet cKindSets[] = {{"sphere-sphere and sphere-wall", false}, {"clump-wall", true}};

void SafeSpeedTable(std::ostream& out, const std::vector<Cell>& cells, double g, double tolerance, const KindSet& kinds) {
  out << kinds.name << ", G = " << Num(g) << " Pa: fastest impact (m/s) up to which every cell with dt/T_R <= f and e >= e_min (all "
      << "precisions, ratios) has the step error within " << Num(100 * tolerance) << "% and makes no energy ('-' none)\n  f \\ e_min";
  for (double e : cAxes.restitutions) out << "  " << e;
  out << '\n';
  for (double f : cAxes.dtFractions) {
    out << "  " << f;
    for (double emin : cAxes.restitutions) {
      double best = -1.0;
      for (double v : cAxes.speeds) {
        bool all = true;
        for (const Cell& c : cells)
          if (kinds.Has(c) && c.input.shearModulus == g && c.input.dtFraction <= f && c.input.restitution >= emin && c.input.speed <= v &&
              !Good(c, tolerance))
            all = false;
        if (!all) break;
        best = v;
      }
      out << "  " << (best < 0 ? std::string("-") : Num(best));
    }
    out << '\n';
  }
}

/// The summary the docs quote: the safe region in three forms, the contact law's own error, and
/// what the guards did with the bad cells.
std::string Summary(const std::vector<Cell>& cells) {
  std::ostringstream out;
  for (const KindSet& kinds : cKindSets)
    for (double tolerance : {0.05, 0.2}) SafeSpeedTable(out, cells, 3e7, tolerance, kinds);
  // As a rule on the steps per contact (Hertz time at the impact speed over dt), which carries
  // over to any G, radius and speed while Hertz holds.
  for (const KindSet& kinds : cKindSets) {
  out << kinds.name << ": worst step error (%) over the cells with at least N steps per contact, overlap <= 0.1 R and e >= e_min "
         "('-' none); cells with energy ratio > 1.01 in brackets:\n  N \\ e_min";
  for (double e : cAxes.restitutions) out << "  " << e;
  out << '\n';
  for (double n : {2.0, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0, 15.0, 20.0, 30.0, 50.0}) {
    out << "  " << n;
    for (double emin : cAxes.restitutions) {
      double worst = -1.0;
      int made = 0;
      for (const Cell& c : cells) {
        if (!kinds.Has(c) || c.result.stepsPerContact < n || c.input.restitution < emin || !Shallow(c)) continue;
        worst = std::max(worst, std::isnan(c.stepError) ? 1e9 : c.stepError);
        made += !(c.result.energyRatio <= 1.01);
      }
      out << "  " << (worst < 0 ? std::string("-") : Num(100.0 * worst)) << (made ? " (" + std::to_string(made) + ")" : "");
    }
    out << '\n';
  }
  }
  // Where Hertz stops holding, per G: the deepest overlap at the finest step of the grid.
  out << "Deepest overlap / R at dt = " << Num(cAxes.dtFractions.front()) << " T_R, sphere-wall, e = 1, double, by G and speed:\n  G \\ v";
  for (double v : cAxes.speeds) out << "  " << v;
  out << '\n';
  for (double g : cAxes.shearModuli) {
    out << "  " << Num(g);
    for (double v : cAxes.speeds)
      for (const Cell& c : cells)
        if (c.input.kind == EImpactKind::SphereWall && c.input.precision == dem::EPrecision::Double &&
            c.input.shearModulus == g && c.input.speed == v && c.input.restitution == 1.0 &&
            c.input.dtFraction == cAxes.dtFractions.front())
          out << "  " << Num(c.result.maxOverlapRatio);
    out << '\n';
  }
  // The contact law's own restitution at a fine step, against the e asked (overlap <= 0.1 R).
  out << "Restitution at dt = 0.01 T_R over the e asked, range over G and speed (overlap <= 0.1 R), per kind:\n";
  for (EImpactKind kind : {EImpactKind::SphereSphere, EImpactKind::SphereWall, EImpactKind::ClumpWall}) {
    out << "  " << stability::KindName(kind);
    for (double e : cAxes.restitutions) {
      double lo = INFINITY, hi = -INFINITY;
      for (const Cell& c : cells)
        if (c.input.kind == kind && c.input.restitution == e && Shallow(c)) {
          const double ratio = c.fineRestitution / e;
          lo = std::min(lo, std::isnan(ratio) ? 0.0 : ratio);
          hi = std::max(hi, std::isnan(ratio) ? 0.0 : ratio);
        }
      out << "  e=" << e << ": " << Num(lo) << ".." << Num(hi);
    }
    out << '\n';
  }
  // The guards against the bad cells.
  int bad = 0, badRefused = 0, badWatchdog = 0, badDense = 0, badMissed = 0, created = 0, createdMissed = 0,
      goodRefused = 0, deep = 0, deepCaught = 0;
  for (const Cell& c : cells) {
    const bool caught = c.result.refused || !c.result.watchdog.empty();
    if (c.result.energyCreated) {
      ++created;
      if (!caught) ++createdMissed;
    }
    if (c.result.maxOverlapRatio > 0.5) {
      ++deep;
      deepCaught += caught;
    }
    if (Good(c, 0.2) && c.result.maxOverlapRatio <= 0.5) {
      if (c.result.refused) ++goodRefused;
      continue;
    }
    ++bad;
    if (c.result.refused) ++badRefused;
    else if (!c.result.watchdog.empty()) ++badWatchdog;
    else if (!c.result.watchdogDense.empty()) ++badDense;
    else ++badMissed;
  }
  out << "cells " << cells.size() << "; bad (step error > 20%, energy ratio > 1.01 or overlap > 0.5 R) " << bad
      << ": refused by the setup check " << badRefused << ", else stopped by the run loop's watchdog " << badWatchdog
      << ", else caught only by a watchdog at every step " << badDense << ", missed " << badMissed << '\n';
  out << "cells with an overlap above 0.5 R " << deep << ", caught by the setup check or the run loop's watchdog " << deepCaught << '\n';
  out << "cells that made energy (> 1.001) " << created << ", of them caught by neither guard " << createdMissed << '\n';
  out << "good cells refused by the setup check: " << goodRefused << '\n';
  return out.str();
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path folder = argc > 1 ? argv[1] : "bench/results/stability";
  std::filesystem::create_directories(folder);
  const auto start = std::chrono::steady_clock::now();
  std::vector<Cell> cells;
  double fineRestitution = 0.0;
  for (stability::CellInput in : Grid()) {
    in.touchPhase = cTouchPhases[0];
    stability::CellResult worst = stability::RunCell(in);
    for (std::size_t i = 1; i < cTouchPhases.size(); ++i) {
      in.touchPhase = cTouchPhases[i];
      worst = stability::Worst(worst, stability::RunCell(in));
    }
    // The reference at a fine step, once per cell's (kind, precision, G, e, speed, ratio): the grid
    // runs the step fractions innermost, so the previous cell's reference is reused.
    if (cells.empty() || in.dtFraction == cAxes.dtFractions.front()) {
      stability::CellInput fine = in;
      fine.dtFraction = cFineFraction;
      fine.touchPhase = 0.35;
      fineRestitution = stability::RunCell(fine).restitution;
    }
    const double stepError = std::isnan(worst.restitution) && std::isnan(fineRestitution)
                                 ? 0.0
                                 : std::fabs(worst.restitution / fineRestitution - 1.0);
    cells.push_back({in, worst, fineRestitution, stepError});
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  WriteCsv(cells, folder / "stability_map.csv");
  const std::string config = dem::BuildConfigString();
  for (const MapSlice& m : cSlices) {
    std::string name = std::string("map_") + stability::KindName(m.kind) + "_" + PrecisionName(m.precision);
    if (m.kind == EImpactKind::SphereSphere) name += "_ratio" + Num(m.radiusRatio);
    std::ofstream(folder / (name + ".svg")) << stability::HeatMapSvg(cells, cAxes, m.kind, m.precision, m.radiusRatio, config);
  }
  std::ostringstream summary;
  summary << "build: " << config << "\ncells: " << cells.size() << " in " << Num(seconds) << " s\n" << Summary(cells);
  std::ofstream(folder / "summary.txt") << summary.str();
  std::cout << summary.str();
  return 0;
}
