// pareto.svg of the fidelity map (fidelity_outputs.h): the 95% bound against run time, a marker
// per variant, the front as a staircase.

#include "fidelity/fidelity_pareto.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "common/text_format.h"
#include "report/svg_canvas.h"

namespace repose {

namespace {

const auto F = Format;

/// The markers' colour by the knobs a variant turns.
const char* Colour(const FidelityVariant& v) {
  if (v.name == "reference") return "#000000";
  if (v.combination) return "#7b3294";
  const std::string& k = v.knobs.front();
  if (k == "dt") return "#1f5fa8";
  if (k == "precision") return "#666666";
  if (k == "scale") return "#d0611a";
  if (k == "G") return "#2a9d4b";
  if (k == "coarse") return "#17a2b8";
  return "#b8860b";  // rest
}

/// The legend: the knobs' colours and how to read a marker, then the broken variants that have
/// no run time to place them by (refused at setup).
void DrawLegend(SvgCanvas& canvas, const std::vector<FidelityVariant>& variants, const std::vector<VariantStats>& stats) {
  const double lx = 900.0 - 190.0;
  const char* entries[][2] = {{"#000000", "reference"}, {"#1f5fa8", "step (dt)"},   {"#666666", "float law"},
                              {"#d0611a", "rig scale"}, {"#2a9d4b", "shear modulus"}, {"#b8860b", "rest stop"}, {"#17a2b8", "coarse grains"},
                              {"#7b3294", "combination / front"}};
  double ly = 80.0;
  for (const auto& entry : entries) {
    canvas.Circle(lx + 8, ly - 4, 4.0, std::string("fill=\"") + entry[0] + "\"");
    canvas.Text(lx + 20, ly, entry[1], "start", " font-size=\"12\"");
    ly += 20.0;
  }
  canvas.Circle(lx + 8, ly - 4, 4.0, "fill=\"white\" stroke=\"#000\"");
  canvas.Text(lx + 20, ly, "one seed per d (x1)", "start", " font-size=\"12\"");
  ly += 20.0;
  canvas.Text(lx, ly + 6, "bars: from |bias| up to the bound", "start", " font-size=\"11\" fill=\"#555\"");
  canvas.Text(lx, ly + 22, "dashed: incomplete or broke", "start", " font-size=\"11\" fill=\"#555\"");
  canvas.Text(lx, ly + 38, "broke: on the top edge", "start", " font-size=\"11\" fill=\"#555\"");
  canvas.Text(lx, ly + 54, "named: the Pareto front", "start", " font-size=\"11\" fill=\"#555\"");
  double by = ly + 78;
  for (const VariantStats& s : stats) {
    if (!s.broke || s.oneSeedForm || s.RunSeconds() > 0.0) continue;
    canvas.Text(lx, by, s.Name(variants) + ": broke (no run time)", "start", " font-size=\"10\" fill=\"#c00\"");
    by += 14.0;
  }
}

}  // namespace

std::string ParetoSvg(const std::vector<FidelityVariant>& variants, const std::vector<VariantStats>& stats,
                      const std::vector<std::size_t>& front, double tolerance, const std::string& note) {
  SvgCanvas canvas(900.0, 620.0, 80.0, 200.0, 62.0, 70.0);
  double tMin = INFINITY, tMax = 0.0, eMax = tolerance * 2.0;
  for (const VariantStats& s : stats) {
    if (s.RunSeconds() <= 0.0) continue;
    tMin = std::min(tMin, s.RunSeconds());
    tMax = std::max(tMax, s.RunSeconds());
    if (s.broke || !std::isfinite(s.maxBoundDeg)) continue;  // drawn at the top edge: it would squash every other
    eMax = std::max(eMax, s.maxBoundDeg);
  }
  if (!(tMax > 0.0)) {
    tMin = 1.0;
    tMax = 10.0;
  }
  SvgCanvas::Axis x{std::pow(10.0, std::floor(std::log10(tMin))), std::pow(10.0, std::ceil(std::log10(tMax * 1.0001))),
                    true, "run time of one angle at every d: CPU s of one-thread runs (log scale)"};
  if (x.max <= x.min) x.max = x.min * 10.0;
  const double eStep = NiceStep(eMax, 6.0);
  SvgCanvas::Axis y{0.0, std::ceil(eMax * 1.1 / eStep) * eStep, false,
                    "95% bound of a fresh run's |angle error|, largest over d [deg]"};
  canvas.SetAxes(x, y);
  canvas.DrawFrame("Fidelity map: angle error against run time", note);

  canvas.Line(canvas.X(x.min), canvas.Y(tolerance), canvas.X(x.max), canvas.Y(tolerance),
              "stroke=\"#c00\" stroke-dasharray=\"6,4\"");
  canvas.Text(canvas.X(x.max) - 4, canvas.Y(tolerance) - 5, "tolerance " + F("%.2g", tolerance) + " deg", "end",
              " fill=\"#c00\" font-size=\"12\"");
  // The front as a staircase: from each point, level to the next cheaper-and-better one.
  std::vector<std::pair<double, double>> stairs;
  for (std::size_t k = 0; k < front.size(); ++k) {
    const VariantStats& s = stats[front[k]];
    if (k > 0) stairs.push_back({canvas.X(s.RunSeconds()), stairs.back().second});
    stairs.push_back({canvas.X(s.RunSeconds()), canvas.Y(s.maxBoundDeg)});
  }
  if (stairs.size() > 1) canvas.Polyline(stairs, "stroke=\"#7b3294\" stroke-width=\"1.5\" stroke-opacity=\"0.6\"");

  for (const VariantStats& s : stats) {
    if (s.RunSeconds() <= 0.0) continue;
    const FidelityVariant& v = variants[s.variant];
    const double cx = canvas.X(s.RunSeconds());
    const bool top = s.broke || !std::isfinite(s.maxBoundDeg);
    const double cy = canvas.Y(top ? y.max : std::min(y.max, s.maxBoundDeg));
    if (!top) {  // down to |bias| at the d of the largest bound: the rest of the bound is scatter
      double bias = 0.0;
      for (const FidelityPoint& p : s.points) {
        if (p.boundDeg == s.maxBoundDeg) bias = std::fabs(p.errorDeg);
      }
      canvas.Line(cx, canvas.Y(std::min(y.max, bias)), cx, cy, std::string("stroke=\"") + Colour(v) + "\"");
    }
    const bool onFront = std::find_if(front.begin(), front.end(), [&](std::size_t i) { return &stats[i] == &s; }) != front.end();
    const std::string fill = s.oneSeedForm ? "fill=\"white\"" : std::string("fill=\"") + Colour(v) + "\"";
    canvas.Circle(cx, cy, onFront ? 5.5 : 4.0,
                  fill + " stroke=\"" + Colour(v) + "\" stroke-width=\"" + (onFront ? "2" : "1") + "\"" +
                      (s.complete && !s.broke ? "" : " stroke-dasharray=\"2,2\""));
    // Names for the front and the broken only: the rest crowd each other (report.md lists all).
    if (onFront) canvas.Text(cx + 7, cy - 6, s.Name(variants), "start", " font-size=\"10\" fill=\"#333\"");
    if (s.broke) canvas.Text(cx + 7, cy + 14, s.Name(variants) + ": broke", "start", " font-size=\"10\" fill=\"#c00\"");
  }
  DrawLegend(canvas, variants, stats);
  return canvas.Finish();
}

}  // namespace repose
