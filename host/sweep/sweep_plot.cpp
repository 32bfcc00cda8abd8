// The plot is drawn on the shared SvgCanvas (report/svg_canvas.h): a fixed canvas, a plot area
// inside margins, linear axes. The ranges cover every point and both curves, so no data is ever
// clipped, and ticks fall on round numbers.

#include "sweep/sweep_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "report/svg_canvas.h"

#include "common/text_format.h"

namespace repose {

namespace {

constexpr double cWidth = 820.0;   ///< canvas (unit: px)
constexpr double cHeight = 580.0;  ///< (unit: px)
constexpr double cLeft = 80.0, cRight = 30.0, cTop = 62.0, cBottom = 70.0;  ///< margins (unit: px)
constexpr int cCurveSamples = 100;  ///< line segments per fit curve

constexpr const char* cOurColour = "#1f5fa8";
constexpr const char* cPaperColour = "#d0611a";
constexpr const char* cTopColour = "#2a8a4a";

/// A signed "+ 28.052 x" term of the legend's equation.
std::string Term(double coefficient, const char* suffix, bool first) {
  std::string text = first ? (coefficient < 0 ? "-" : "") : (coefficient < 0 ? " - " : " + ");
  return text + Format("%.5g", std::fabs(coefficient)) + suffix;
}

std::string Equation(const QuadraticFit& fit) {
  std::string text = "\u03b1 = " + Term(*fit.a2, " x\u00b2", true) + Term(*fit.a1, " x", false) + Term(*fit.a0, "", false);
  if (fit.r2) text += ", R\u00b2 = " + Format("%.4f", *fit.r2);
  return text;
}

void Curve(SvgCanvas& canvas, const QuadraticFit& fit, const char* colour, const char* dash) {
  std::vector<std::pair<double, double>> points;
  for (int i = 0; i <= cCurveSamples; ++i) {
    const double x = static_cast<double>(i) / cCurveSamples;  // the paper's d/d_max range, 0 to 1
    points.push_back({canvas.X(x), canvas.Y(fit.At(x))});
  }
  std::string style = "stroke=\"" + std::string(colour) + "\" stroke-width=\"2\"";
  if (dash[0] != '\0') style += " stroke-dasharray=\"" + std::string(dash) + "\"";
  canvas.Polyline(points, style);
}

void Dot(SvgCanvas& canvas, double cx, double cy, const char* colour) {
  canvas.Circle(cx, cy, 4.0, "fill=\"" + std::string(colour) + "\" fill-opacity=\"0.8\" stroke=\"white\" stroke-width=\"0.8\"");
}

/// An open circle: our top-of-grain reading, the same runs as the filled dots.
void Ring(SvgCanvas& canvas, double cx, double cy, const char* colour) {
  canvas.Circle(cx, cy, 4.0, "fill=\"none\" stroke=\"" + std::string(colour) + "\" stroke-width=\"1.5\"");
}

bool HasTopReading(const PlotInput& input) {
  return std::any_of(input.ours.begin(), input.ours.end(), [](const Table3Row& row) { return row.alphaTopDeg.has_value(); });
}

/// An open triangle: a different shape as well as a colour, so the plot reads in grey too.
void Triangle(SvgCanvas& canvas, double cx, double cy, const char* colour) {
  canvas.Raw("<polygon points=\"" + Px(cx) + "," + Px(cy - 5.5) + " " + Px(cx - 5) + "," + Px(cy + 3.5) + " " +
             Px(cx + 5) + "," + Px(cy + 3.5) + "\" fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"1.5\"/>\n");
}

/// The y range: every point and both curves on [0, 1], widened to whole tick steps, with room
/// above the highest point for the legend, which sits in the empty upper left.
SvgCanvas::Axis ChooseY(const PlotInput& input) {
  double lo = 0.0, hi = 10.0;  // angles of repose start at 0; 10 deg keeps an empty plot sensible
  for (const auto* rows : {&input.ours, &input.paper}) {
    for (const Table3Row& row : *rows) {
      for (const std::optional<double>& angle : {std::optional<double>(row.alphaMeanDeg), row.alphaTopDeg}) {
        if (!angle || !std::isfinite(*angle)) continue;
        lo = std::min(lo, *angle);
        hi = std::max(hi, *angle);
      }
    }
  }
  for (const QuadraticFit* fit : {&input.ourFit, &input.ourTopFit, &input.paperFit}) {
    if (!fit->HasCurve()) continue;
    for (int i = 0; i <= cCurveSamples; ++i) {
      const double y = fit->At(static_cast<double>(i) / cCurveSamples);
      lo = std::min(lo, y);
      hi = std::max(hi, y);
    }
  }
  const double step = NiceStep(hi - lo, 6.0);
  return SvgCanvas::Axis{std::floor(lo / step) * step, std::ceil(hi * 1.25 / step) * step, false,
                         "angle of repose [deg]", step, "%g"};
}

}  // namespace

std::string PlotSvgText(const PlotInput& input) {
  SvgCanvas canvas(cWidth, cHeight, cLeft, cRight, cTop, cBottom);
  const SvgCanvas::Axis y = ChooseY(input);
  canvas.SetAxes(SvgCanvas::Axis{-0.05, 1.05, false, "d/d_max", 0.1, "%.1f"}, y);
  canvas.DrawFrame("Angle of repose against d/d_max: this sweep and the paper's Table 3", input.note);

  // Curves under the points, so every point stays visible.
  if (input.paperFit.HasCurve()) Curve(canvas, input.paperFit, cPaperColour, "7,4");
  if (input.ourFit.HasCurve()) Curve(canvas, input.ourFit, cOurColour, "");
  const bool top = HasTopReading(input);
  if (top && input.ourTopFit.HasCurve()) Curve(canvas, input.ourTopFit, cTopColour, "2,3");
  for (const Table3Row& row : input.paper) Triangle(canvas, canvas.X(row.dOverDmax), canvas.Y(row.alphaMeanDeg), cPaperColour);
  for (const Table3Row& row : input.ours) Dot(canvas, canvas.X(row.dOverDmax), canvas.Y(row.alphaMeanDeg), cOurColour);
  for (const Table3Row& row : input.ours) {
    if (row.alphaTopDeg) Ring(canvas, canvas.X(row.dOverDmax), canvas.Y(*row.alphaTopDeg), cTopColour);
  }

  // Legend in the upper left, where the rising curves leave the plot empty.
  const double lx = canvas.X(-0.05) + 14, ly = canvas.Y(y.max) + 14, rowHeight = 21;
  canvas.Rect(lx - 8, ly - 8, 560, (top ? 6 : 4) * rowHeight + 8, "fill=\"white\" fill-opacity=\"0.9\" stroke=\"#999\"");
  Dot(canvas, lx + 12, ly + 6, cOurColour);
  canvas.Text(lx + 30, ly + 10.5, "this sweep: mean angle of each run (" + std::to_string(input.ours.size()) + ")", "start");
  if (input.ourFit.HasCurve()) {  // no sample of a line that is not drawn
    canvas.Line(lx, ly + rowHeight + 6, lx + 24, ly + rowHeight + 6,
                "stroke=\"" + std::string(cOurColour) + "\" stroke-width=\"2\"");
  }
  canvas.Text(lx + 30, ly + rowHeight + 10.5,
              input.ourFit.HasCurve() ? "our fit: " + Equation(input.ourFit) : "our fit: none (" + input.ourFit.reason + ")",
              "start");
  Triangle(canvas, lx + 12, ly + 2 * rowHeight + 6, cPaperColour);
  canvas.Text(lx + 30, ly + 2 * rowHeight + 10.5,
              "paper, Table 3: mean angle of each run (" + std::to_string(input.paper.size()) + ")", "start");
  canvas.Line(lx, ly + 3 * rowHeight + 6, lx + 24, ly + 3 * rowHeight + 6,
              "stroke=\"" + std::string(cPaperColour) + "\" stroke-width=\"2\" stroke-dasharray=\"7,4\"");
  canvas.Text(lx + 30, ly + 3 * rowHeight + 10.5,
              input.paperFit.HasCurve() ? "paper's fit: " + Equation(input.paperFit) : "paper's fit: none", "start");
  if (top) {
    Ring(canvas, lx + 12, ly + 4 * rowHeight + 6, cTopColour);
    canvas.Text(lx + 30, ly + 4 * rowHeight + 10.5, "this sweep, height to the top of the highest grain", "start");
    if (input.ourTopFit.HasCurve()) {
      canvas.Line(lx, ly + 5 * rowHeight + 6, lx + 24, ly + 5 * rowHeight + 6,
                  "stroke=\"" + std::string(cTopColour) + "\" stroke-width=\"2\" stroke-dasharray=\"2,3\"");
    }
    canvas.Text(lx + 30, ly + 5 * rowHeight + 10.5,
                input.ourTopFit.HasCurve() ? "its fit: " + Equation(input.ourTopFit) : "its fit: none (" + input.ourTopFit.reason + ")",
                "start");
  }
  return canvas.Finish();
}

}  // namespace repose
