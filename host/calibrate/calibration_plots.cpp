#include "calibrate/calibration_plots.h"

#include <algorithm>
#include <cmath>

#include "common/text_format.h"
#include "report/svg_canvas.h"

namespace repose {

namespace {

const char* const cCheapColour = "#e08a1e";
const char* const cFullColour = "#1f5fa8";
const char* const cAnswerColour = "#2a9d4b";

/// The y range over every angle, with a margin; the target inside.
SvgCanvas::Axis AngleAxis(const std::vector<CurveSearch>& curves, double target) {
  double lo = target, hi = target;
  for (const CurveSearch& c : curves)
    for (const CalibrationPoint& p : c.history)
      for (const double a : p.anglesDeg) lo = std::min(lo, a), hi = std::max(hi, a);
  const double step = NiceStep(std::max(hi - lo, 1.0), 6.0);
  return SvgCanvas::Axis{std::floor(lo / step) * step - step, std::ceil(hi / step) * step + step, false, "angle of repose [deg]",
                         step, "%g"};
}

SvgCanvas::Axis ParamAxis(const CalibrateParam& p) {
  const bool log = SearchedInLog(p);
  return SvgCanvas::Axis{log ? p.lo / 1.15 : p.lo - 0.05 * (p.hi - p.lo), log ? p.hi * 1.15 : p.hi + 0.05 * (p.hi - p.lo), log,
                         p.key, 0.0, "%g"};
}

}  // namespace

std::string CurveSvg(const CalibrateOptions& o, const std::vector<CurveSearch>& curves) {
  SvgCanvas canvas(900, 560, 80, 30, 60, 70);
  canvas.SetAxes(ParamAxis(o.params[0]), AngleAxis(curves, o.targetDeg));
  canvas.DrawFrame("Calibration of " + o.params[0].key + " to " + Format("%.2f", o.targetDeg) + " deg",
                   "dots: each run; rings: means of a value, bars +-1 sd; band: target +- tolerance; green: the answer, its 95% interval and its own runs");
  // The target band.
  const double x0 = canvas.X(ParamAxis(o.params[0]).min), x1 = canvas.X(ParamAxis(o.params[0]).max);
  const double yTop = canvas.Y(o.targetDeg + o.toleranceDeg), yBottom = canvas.Y(o.targetDeg - o.toleranceDeg);
  canvas.Rect(x0, yTop, x1 - x0, yBottom - yTop, "fill=\"#2a9d4b\" fill-opacity=\"0.12\"");
  canvas.Line(x0, canvas.Y(o.targetDeg), x1, canvas.Y(o.targetDeg), "stroke=\"#2a9d4b\" stroke-dasharray=\"6,4\"");
  for (const CurveSearch& c : curves) {
    if (c.answer) {
      // The interval and the value.
      const double a = canvas.X(c.answer->lo95), b = canvas.X(c.answer->hi95);
      canvas.Rect(a, canvas.Y(AngleAxis(curves, o.targetDeg).max), std::max(b - a, 1.0),
                  canvas.Y(AngleAxis(curves, o.targetDeg).min) - canvas.Y(AngleAxis(curves, o.targetDeg).max),
                  "fill=\"#2a9d4b\" fill-opacity=\"0.10\"");
      canvas.Line(canvas.X(c.answer->value), canvas.Y(AngleAxis(curves, o.targetDeg).min), canvas.X(c.answer->value),
                  canvas.Y(AngleAxis(curves, o.targetDeg).max), std::string("stroke=\"") + cAnswerColour + "\" stroke-width=\"1.5\"");
      for (const double own : c.answer->ownAnglesDeg) {
        canvas.Circle(canvas.X(c.answer->value), canvas.Y(own), 3.5, std::string("fill=\"") + cAnswerColour + "\"");
      }
    }
    std::vector<const CalibrationPoint*> sorted;
    for (const CalibrationPoint& p : c.history)
      if (!p.anglesDeg.empty() && p.fidelity == EFidelity::Full) sorted.push_back(&p);
    std::sort(sorted.begin(), sorted.end(), [](const auto* a, const auto* b) { return a->value < b->value; });
    std::vector<std::pair<double, double>> line;
    for (const CalibrationPoint* p : sorted) line.emplace_back(canvas.X(p->value), canvas.Y(p->MeanDeg()));
    if (line.size() > 1) canvas.Polyline(line, std::string("stroke=\"") + cFullColour + "\" stroke-opacity=\"0.5\"");
    for (const CalibrationPoint& p : c.history) {
      if (p.anglesDeg.empty()) continue;
      const char* colour = p.fidelity == EFidelity::Cheap ? cCheapColour : cFullColour;
      const double x = canvas.X(p.value);
      for (const double a : p.anglesDeg) canvas.Circle(x, canvas.Y(a), 2.5, std::string("fill=\"") + colour + "\" fill-opacity=\"0.6\"");
      const double m = p.MeanDeg(), sd = p.SdDeg();
      canvas.Line(x, canvas.Y(m - sd), x, canvas.Y(m + sd), std::string("stroke=\"") + colour + "\"");
      canvas.Circle(x, canvas.Y(m), 5.0, std::string("fill=\"none\" stroke=\"") + colour + "\" stroke-width=\"1.5\"");
    }
  }
  // The legend: a row for the cheap runs only when there are some.
  bool anyCheap = false;
  for (const CurveSearch& c : curves)
    for (const CalibrationPoint& p : c.history) anyCheap = anyCheap || p.fidelity == EFidelity::Cheap;
  const double lx = canvas.X(ParamAxis(o.params[0]).min) + 14, ly = canvas.Y(AngleAxis(curves, o.targetDeg).max) + 14;
  const int rows = anyCheap ? 3 : 2;
  canvas.Rect(lx - 8, ly - 8, 330, rows * 20 + 8, "fill=\"white\" fill-opacity=\"0.9\" stroke=\"#999\"");
  canvas.Circle(lx + 6, ly + 6, 5.0, std::string("fill=\"none\" stroke=\"") + cFullColour + "\" stroke-width=\"1.5\"");
  canvas.Text(lx + 20, ly + 10, "at the scene's own settings", "start");
  double row = ly + 20;
  if (anyCheap) {
    canvas.Circle(lx + 6, row + 6, 5.0, std::string("fill=\"none\" stroke=\"") + cCheapColour + "\" stroke-width=\"1.5\"");
    canvas.Text(lx + 20, row + 10, "cheap runs (the early search)", "start");
    row += 20;
  }
  canvas.Line(lx, row + 6, lx + 12, row + 6, std::string("stroke=\"") + cAnswerColour + "\" stroke-width=\"1.5\"");
  canvas.Text(lx + 20, row + 10, "the answer and its interval", "start");
  return canvas.Finish();
}

std::string IsoSvg(const CalibrateOptions& o, const std::vector<CurveSearch>& curves) {
  SvgCanvas canvas(900, 560, 80, 30, 60, 70);
  const CalibrateParam& p = o.params[0];
  canvas.SetAxes(ParamAxis(o.params[1]), ParamAxis(p));
  canvas.DrawFrame("Values that give " + Format("%.2f", o.targetDeg) + " deg: " + p.key + " against " + o.params[1].key,
                   "each point a calibration of the first parameter, bars its 95% interval; crosses: no value in range");
  std::vector<std::pair<double, double>> line;
  for (const CurveSearch& c : curves) {
    const double x = canvas.X(*c.secondary);
    if (!c.answer) {
      if (c.error.empty()) continue;
      const double y = canvas.Y(ParamAxis(p).min) - 10;
      canvas.Line(x - 5, y - 5, x + 5, y + 5, "stroke=\"#c0392b\" stroke-width=\"2\"");
      canvas.Line(x - 5, y + 5, x + 5, y - 5, "stroke=\"#c0392b\" stroke-width=\"2\"");
      continue;
    }
    const CalibrationAnswer& a = *c.answer;
    canvas.Line(x, canvas.Y(std::max(a.lo95, ParamAxis(p).min)), x, canvas.Y(std::min(a.hi95, ParamAxis(p).max)),
                std::string("stroke=\"") + cFullColour + "\" stroke-width=\"1.5\"");
    canvas.Circle(x, canvas.Y(a.value), 5.0, std::string("fill=\"") + cFullColour + "\"");
    line.emplace_back(x, canvas.Y(a.value));
  }
  if (line.size() > 1) canvas.Polyline(line, std::string("stroke=\"") + cFullColour + "\" stroke-opacity=\"0.6\"");
  return canvas.Finish();
}

}  // namespace repose
