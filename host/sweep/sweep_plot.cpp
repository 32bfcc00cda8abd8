// The plot is laid out in pixels: a fixed canvas, a plot area inside margins that leave room for
// tick labels and axis titles, and a linear map from data to pixels. The axis ranges cover every
// point and both curves, so no data is ever clipped, and ticks fall on round numbers.

#include "sweep/sweep_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace repose {

namespace {

constexpr double cWidth = 820.0;   ///< canvas (unit: px)
constexpr double cHeight = 580.0;  ///< (unit: px)
constexpr double cLeft = 80.0, cRight = 30.0, cTop = 62.0, cBottom = 70.0;  ///< margins (unit: px)
constexpr int cCurveSamples = 100;  ///< line segments per fit curve

constexpr const char* cOurColour = "#1f5fa8";
constexpr const char* cPaperColour = "#d0611a";

std::string Format(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

/// Coordinates to 0.01 px: plenty for a screen, and short.
std::string Px(double value) { return Format("%.2f", value); }

std::string Escape(const std::string& text) {
  std::string escaped;
  for (const char c : text) {
    switch (c) {
      case '&': escaped += "&amp;"; break;
      case '<': escaped += "&lt;"; break;
      case '>': escaped += "&gt;"; break;
      case '"': escaped += "&quot;"; break;
      default: escaped += c;
    }
  }
  return escaped;
}

/// A round tick step (1, 2 or 5 x 10^k) that splits `span` into about `wanted` intervals.
double NiceStep(double span, double wanted) {
  const double raw = span / wanted;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double factor : {1.0, 2.0, 5.0}) {
    if (factor * magnitude >= raw) return factor * magnitude;
  }
  return 10.0 * magnitude;
}

struct Axes {
  double xMin, xMax, yMin, yMax;
  double Px(double x) const { return cLeft + (x - xMin) / (xMax - xMin) * (cWidth - cLeft - cRight); }
  double Py(double y) const { return cHeight - cBottom - (y - yMin) / (yMax - yMin) * (cHeight - cTop - cBottom); }
};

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

std::string Polyline(const QuadraticFit& fit, const Axes& axes, const char* colour, const char* dash) {
  std::string points;
  for (int i = 0; i <= cCurveSamples; ++i) {
    const double x = static_cast<double>(i) / cCurveSamples;  // the paper's d/d_max range, 0 to 1
    if (i > 0) points += ' ';
    points += Px(axes.Px(x));
    points += ',';
    points += Px(axes.Py(fit.At(x)));
  }
  std::string line = "<polyline fill=\"none\" stroke=\"" + std::string(colour) + "\" stroke-width=\"2\"";
  if (dash[0] != '\0') line += " stroke-dasharray=\"" + std::string(dash) + "\"";
  return line + " points=\"" + points + "\"/>\n";
}

std::string Circle(double cx, double cy, const char* colour) {
  return "<circle cx=\"" + Px(cx) + "\" cy=\"" + Px(cy) + "\" r=\"4\" fill=\"" + colour +
         "\" fill-opacity=\"0.8\" stroke=\"white\" stroke-width=\"0.8\"/>\n";
}

/// An open triangle: a different shape as well as a colour, so the plot reads in grey too.
std::string Triangle(double cx, double cy, const char* colour) {
  return "<polygon points=\"" + Px(cx) + "," + Px(cy - 5.5) + " " + Px(cx - 5) + "," + Px(cy + 3.5) + " " + Px(cx + 5) +
         "," + Px(cy + 3.5) + "\" fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"1.5\"/>\n";
}

std::string Text(double x, double y, const std::string& text, const char* anchor, const char* extra = "") {
  return "<text x=\"" + Px(x) + "\" y=\"" + Px(y) + "\" text-anchor=\"" + anchor + "\"" + extra + ">" + Escape(text) +
         "</text>\n";
}

/// Ranges that hold every point and both curves on [0, 1], widened to whole tick steps.
Axes ChooseAxes(const PlotInput& input, double& outYStep) {
  double lo = 0.0, hi = 10.0;  // angles of repose start at 0; 10 deg keeps an empty plot sensible
  for (const auto* rows : {&input.ours, &input.paper}) {
    for (const Table3Row& row : *rows) {
      if (!std::isfinite(row.alphaMeanDeg)) continue;
      lo = std::min(lo, row.alphaMeanDeg);
      hi = std::max(hi, row.alphaMeanDeg);
    }
  }
  for (const QuadraticFit* fit : {&input.ourFit, &input.paperFit}) {
    if (!fit->HasCurve()) continue;
    for (int i = 0; i <= cCurveSamples; ++i) {
      const double y = fit->At(static_cast<double>(i) / cCurveSamples);
      lo = std::min(lo, y);
      hi = std::max(hi, y);
    }
  }
  outYStep = NiceStep(hi - lo, 6.0);
  // Room above the highest point for the legend, which sits in the empty upper left.
  return Axes{-0.05, 1.05, std::floor(lo / outYStep) * outYStep, std::ceil(hi * 1.25 / outYStep) * outYStep};
}

}  // namespace

std::string PlotSvgText(const PlotInput& input) {
  double yStep = 1.0;
  const Axes axes = ChooseAxes(input, yStep);
  const double left = axes.Px(axes.xMin), right = axes.Px(axes.xMax);
  const double top = axes.Py(axes.yMax), bottom = axes.Py(axes.yMin);

  std::string svg = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + Px(cWidth) + "\" height=\"" +
         Px(cHeight) + "\" viewBox=\"0 0 " + Px(cWidth) + " " + Px(cHeight) +
         "\" font-family=\"Helvetica, Arial, sans-serif\" font-size=\"13\">\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg += Text(cWidth / 2, 24, "Angle of repose against d/d_max: this sweep and the paper's Table 3", "middle",
              " font-size=\"16\" font-weight=\"bold\"");
  if (!input.note.empty()) svg += Text(cWidth / 2, 44, input.note, "middle", " fill=\"#555\" font-size=\"12\"");

  // Grid lines and ticks.
  svg += "<g stroke=\"#e4e4e4\" stroke-width=\"1\">\n";
  std::string labels;
  for (int i = 0; i <= 10; ++i) {
    const double x = 0.1 * i;
    svg += "<line x1=\"" + Px(axes.Px(x)) + "\" y1=\"" + Px(top) + "\" x2=\"" + Px(axes.Px(x)) + "\" y2=\"" +
           Px(bottom) + "\"/>\n";
    labels += "<line x1=\"" + Px(axes.Px(x)) + "\" y1=\"" + Px(bottom) + "\" x2=\"" + Px(axes.Px(x)) + "\" y2=\"" +
              Px(bottom + 5) + "\" stroke=\"black\"/>\n";
    labels += Text(axes.Px(x), bottom + 19, Format("%.1f", x), "middle");
  }
  const int yTicks = static_cast<int>(std::lround((axes.yMax - axes.yMin) / yStep));
  for (int i = 0; i <= yTicks; ++i) {
    const double y = axes.yMin + yStep * i;
    svg += "<line x1=\"" + Px(left) + "\" y1=\"" + Px(axes.Py(y)) + "\" x2=\"" + Px(right) + "\" y2=\"" +
           Px(axes.Py(y)) + "\"/>\n";
    labels += "<line x1=\"" + Px(left - 5) + "\" y1=\"" + Px(axes.Py(y)) + "\" x2=\"" + Px(left) + "\" y2=\"" +
              Px(axes.Py(y)) + "\" stroke=\"black\"/>\n";
    labels += Text(left - 9, axes.Py(y) + 4.5, Format("%g", y), "end");
  }
  svg += "</g>\n" + labels;
  svg += "<rect x=\"" + Px(left) + "\" y=\"" + Px(top) + "\" width=\"" + Px(right - left) + "\" height=\"" +
         Px(bottom - top) + "\" fill=\"none\" stroke=\"black\"/>\n";
  svg += Text((left + right) / 2, cHeight - 22, "d/d_max", "middle", " font-size=\"14\"");
  svg += "<text transform=\"translate(24," + Px((top + bottom) / 2) +
         ") rotate(-90)\" text-anchor=\"middle\" font-size=\"14\">angle of repose [deg]</text>\n";

  // Curves under the points, so every point stays visible.
  if (input.paperFit.HasCurve()) svg += Polyline(input.paperFit, axes, cPaperColour, "7,4");
  if (input.ourFit.HasCurve()) svg += Polyline(input.ourFit, axes, cOurColour, "");
  for (const Table3Row& row : input.paper) svg += Triangle(axes.Px(row.dOverDmax), axes.Py(row.alphaMeanDeg), cPaperColour);
  for (const Table3Row& row : input.ours) svg += Circle(axes.Px(row.dOverDmax), axes.Py(row.alphaMeanDeg), cOurColour);

  // Legend in the upper left, where the rising curves leave the plot empty.
  const double lx = left + 14, ly = top + 14, rowHeight = 21;
  svg += "<rect x=\"" + Px(lx - 8) + "\" y=\"" + Px(ly - 8) + "\" width=\"560\" height=\"" + Px(4 * rowHeight + 8) +
         "\" fill=\"white\" fill-opacity=\"0.9\" stroke=\"#999\"/>\n";
  svg += Circle(lx + 12, ly + 6, cOurColour);
  svg += Text(lx + 30, ly + 10.5, "this sweep: mean angle of each run (" + std::to_string(input.ours.size()) + ")", "start");
  if (input.ourFit.HasCurve()) {  // no sample of a line that is not drawn
    svg += "<line x1=\"" + Px(lx) + "\" y1=\"" + Px(ly + rowHeight + 6) + "\" x2=\"" + Px(lx + 24) + "\" y2=\"" +
           Px(ly + rowHeight + 6) + "\" stroke=\"" + cOurColour + "\" stroke-width=\"2\"/>\n";
  }
  svg += Text(lx + 30, ly + rowHeight + 10.5,
              input.ourFit.HasCurve() ? "our fit: " + Equation(input.ourFit) : "our fit: none (" + input.ourFit.reason + ")",
              "start");
  svg += Triangle(lx + 12, ly + 2 * rowHeight + 6, cPaperColour);
  svg += Text(lx + 30, ly + 2 * rowHeight + 10.5,
              "paper, Table 3: mean angle of each run (" + std::to_string(input.paper.size()) + ")", "start");
  svg += "<line x1=\"" + Px(lx) + "\" y1=\"" + Px(ly + 3 * rowHeight + 6) + "\" x2=\"" + Px(lx + 24) + "\" y2=\"" +
         Px(ly + 3 * rowHeight + 6) + "\" stroke=\"" + cPaperColour + "\" stroke-width=\"2\" stroke-dasharray=\"7,4\"/>\n";
  svg += Text(lx + 30, ly + 3 * rowHeight + 10.5,
              input.paperFit.HasCurve() ? "paper's fit: " + Equation(input.paperFit) : "paper's fit: none", "start");
  svg += "</svg>\n";
  return svg;
}

}  // namespace repose
