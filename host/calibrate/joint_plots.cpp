#include "calibrate/joint_plots.h"

#include <algorithm>
#include <cmath>

#include "calibrate/calibrate_params.h"
#include "common/text_format.h"
#include "report/contour.h"
#include "report/svg_canvas.h"

namespace repose {

namespace {

constexpr const char* cTargetColours[] = {"#c0392b", "#2874a6", "#7d3c98", "#b9770e"};
constexpr const char* cAnswerColour = "#2a9d4b";
constexpr int cField = 61;

SvgCanvas::Axis ParamAxis(const CalibrateParam& p, bool log) {
  return SvgCanvas::Axis{log ? p.lo / 1.1 : p.lo - 0.04 * (p.hi - p.lo), log ? p.hi * 1.1 : p.hi + 0.04 * (p.hi - p.lo), log, p.key,
                         0.0, "%g"};
}

double FromU(bool log, double u) { return log ? std::pow(10.0, u) : u; }

/// A field over the box [lo, hi] (in u) on an n x n lattice, drawn as the contour at `level`.
void DrawContour(SvgCanvas& c, const std::array<bool, 2>& log, const std::vector<double>& field, int n, const Point2& lo,
                 const Point2& hi, double level, const std::string& style) {
  for (const std::array<double, 4>& s : ContourSegments(field, n, n, level)) {
    const auto x = [&](double i) { return c.X(FromU(log[0], lo[0] + (hi[0] - lo[0]) * i / (n - 1))); };
    const auto y = [&](double j) { return c.Y(FromU(log[1], lo[1] + (hi[1] - lo[1]) * j / (n - 1))); };
    c.Line(x(s[0]), y(s[1]), x(s[2]), y(s[3]), style);
  }
}

/// Measurement i of the fit over the whole box, less `offset`.
std::vector<double> FieldOf(const JointModel& m, int i, double offset) {
  const Point2 lo = {m.Fit().centre[0] - m.Fit().scale[0], m.Fit().centre[1] - m.Fit().scale[1]};
  const Point2 hi = {m.Fit().centre[0] + m.Fit().scale[0], m.Fit().centre[1] + m.Fit().scale[1]};
  std::vector<double> f(cField * cField);
  for (int j = 0; j < cField; ++j)
    for (int k = 0; k < cField; ++k) {
      const Point2 u{lo[0] + (hi[0] - lo[0]) * k / (cField - 1), lo[1] + (hi[1] - lo[1]) * j / (cField - 1)};
      f[static_cast<std::size_t>(j) * cField + k] = m.Fit().Predict(u)[i] - offset;
    }
  return f;
}

void DrawRuns(SvgCanvas& c, const std::vector<JointRun>& runs) {
  for (const JointRun& r : runs) {
    const char* fill = r.phase == "answer" ? cAnswerColour : (r.phase == "round" ? "#1f4e79" : "#777777");
    const std::string style = r.measures ? std::string("fill=\"") + fill + "\" fill-opacity=\"0.7\""
                                         : std::string("fill=\"none\" stroke=\"") + fill + "\"";
    c.Circle(c.X(r.value[0]), c.Y(r.value[1]), r.phase == "known" ? 2.5 : 3.0, style);
  }
}

}  // namespace

std::string RegionSvg(const JointPlotData& d) {
  const CalibrateOptions& o = *d.options;
  SvgCanvas c(900, 640, 90, 30, 70, 70);
  c.SetAxes(ParamAxis(o.params[0], d.log[0]), ParamAxis(o.params[1], d.log[1]));
  std::string title = "Joint calibration of " + ShortKey(o.params[0].key) + " and " + ShortKey(o.params[1].key) + " to";
  for (const JointTarget& t : o.targets) title += " " + t.name + " = " + FormatG(t.value, 5);
  c.DrawFrame(title, "dots: runs (grey: grid, blue: rounds, green: the answer); lines: each target on the fit of every run; "
                     "black: the 95% region, dashed: 68%");
  if (d.global && d.global->Usable()) {
    const JointModel& m = *d.global;
    const Point2 lo = {m.Fit().centre[0] - m.Fit().scale[0], m.Fit().centre[1] - m.Fit().scale[1]};
    const Point2 hi = {m.Fit().centre[0] + m.Fit().scale[0], m.Fit().centre[1] + m.Fit().scale[1]};
    for (std::size_t i = 0; i < o.targets.size(); ++i) {
      DrawContour(c, d.log, FieldOf(m, static_cast<int>(i), o.targets[i].value), cField, lo, hi, 0.0,
                  std::string("stroke=\"") + cTargetColours[i % 4] + "\" stroke-width=\"1.5\"");
    }
  }
  const JointRegion* region = d.answer ? &d.answer->region : d.globalRegion;
  if (region && region->lattice > 1 && !region->statistics.empty()) {
    DrawContour(c, d.log, region->statistics, region->lattice, region->boxLo, region->boxHi, region->critical95,
                "stroke=\"#111\" stroke-width=\"2\"");
    DrawContour(c, d.log, region->statistics, region->lattice, region->boxLo, region->boxHi, region->critical68,
                "stroke=\"#111\" stroke-dasharray=\"5,4\"");
  }
  DrawRuns(c, *d.runs);
  if (d.answer) {
    const double x = c.X(d.answer->value[0]), y = c.Y(d.answer->value[1]);
    c.Line(x - 8, y, x + 8, y, std::string("stroke=\"") + cAnswerColour + "\" stroke-width=\"2.5\"");
    c.Line(x, y - 8, x, y + 8, std::string("stroke=\"") + cAnswerColour + "\" stroke-width=\"2.5\"");
  }
  // The legend: one row per target.
  const double lx = 110, ly = 90;
  c.Rect(lx - 8, ly - 8, 300, 20.0 * static_cast<double>(o.targets.size()) + 8, "fill=\"white\" fill-opacity=\"0.9\" stroke=\"#999\"");
  for (std::size_t i = 0; i < o.targets.size(); ++i) {
    const double y = ly + 20.0 * static_cast<double>(i);
    c.Line(lx, y + 6, lx + 16, y + 6, std::string("stroke=\"") + cTargetColours[i % 4] + "\" stroke-width=\"2\"");
    c.Text(lx + 22, y + 10, o.targets[i].name + " = " + FormatG(o.targets[i].value, 5), "start");
  }
  return c.Finish();
}

std::string MapsSvg(const JointPlotData& d) {
  const CalibrateOptions& o = *d.options;
  const int k = static_cast<int>(o.targets.size());
  const double w = 560, h = 460;
  std::string body;
  for (int i = 0; i < k; ++i) {
    SvgCanvas c(w, h, 80, 20, 60, 60);
    c.SetAxes(ParamAxis(o.params[0], d.log[0]), ParamAxis(o.params[1], d.log[1]));
    c.DrawFrame(o.targets[i].name + " over the two ranges", "contours of the fit of every run; dots: the runs");
    if (d.global && d.global->Fit().degree > 0) {
      const JointModel& m = *d.global;
      const std::vector<double> field = FieldOf(m, i, 0.0);
      const auto [lo, hi] = std::minmax_element(field.begin(), field.end());
      const double step = NiceStep(std::max(*hi - *lo, 1e-12), 8.0);
      const Point2 boxLo = {m.Fit().centre[0] - m.Fit().scale[0], m.Fit().centre[1] - m.Fit().scale[1]};
      const Point2 boxHi = {m.Fit().centre[0] + m.Fit().scale[0], m.Fit().centre[1] + m.Fit().scale[1]};
      for (double level = std::ceil(*lo / step) * step; level <= *hi; level += step) {
        DrawContour(c, d.log, field, cField, boxLo, boxHi, level, std::string("stroke=\"") + cTargetColours[i % 4] + "\"");
        // The level's label where its line crosses the middle of the first parameter's range.
        const std::vector<std::array<double, 4>> segments = ContourSegments(field, cField, cField, level);
        if (!segments.empty()) {
          const std::array<double, 4>& s = segments[segments.size() / 2];
          const double x = c.X(FromU(d.log[0], boxLo[0] + (boxHi[0] - boxLo[0]) * s[0] / (cField - 1)));
          const double y = c.Y(FromU(d.log[1], boxLo[1] + (boxHi[1] - boxLo[1]) * s[1] / (cField - 1)));
          c.Text(x, y - 3, FormatG(level, 4), "middle", " font-size=\"11\"");
        }
      }
    }
    DrawRuns(c, *d.runs);
    const double x = (i % 2) * w, y = (i / 2) * h;
    body += "<g transform=\"translate(" + Px(x) + "," + Px(y) + ")\">" + c.Elements() + "</g>\n";
  }
  return SvgCanvas::Document(k > 1 ? 2 * w : w, ((k + 1) / 2) * h, body);
}

}  // namespace repose
