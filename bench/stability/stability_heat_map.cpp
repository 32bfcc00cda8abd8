#include "stability_heat_map.h"

#include <cmath>
#include <cstdio>

#include "report/svg_canvas.h"

namespace stability {

namespace {

constexpr double cCell = 16.0;      // one (dt, speed) cell (unit: px)
constexpr double cGap = 26.0;       // between panels (unit: px)
constexpr double cLeft = 140.0, cTop = 92.0, cBottom = 120.0;

std::string Format(const char* format, double value) {
  char text[32];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

/// Colour bins of |e_measured / e - 1|: the bands a user would care about.
const char* ErrorColour(double error) {
  if (!(error <= 1.0)) return "#b2182b";  // >= 100% or no rebound: broken
  if (error > 0.2) return "#ef8a62";
  if (error > 0.05) return "#fddbc7";
  if (error > 0.01) return "#d1e5f0";
  return "#67a9cf";
}

/// The guard's mark: R refused by the setup check, W stopped by the run loop's watchdog, w caught
/// only by a watchdog checking every step, E energy created and no guard caught it.
std::string Mark(const CellResult& r) {
  std::string mark;
  if (r.refused) mark += "R";
  if (!r.watchdog.empty()) mark += "W";
  else if (!r.watchdogDense.empty()) mark += "w";
  if (r.energyCreated && mark.empty()) mark += "E";
  return mark;
}

}  // namespace

std::string HeatMapSvg(const std::vector<Cell>& cells, const MapAxes& axes, EImpactKind kind,
                       dem::EPrecision precision, double radiusRatio, const std::string& buildConfig) {
  const double panelW = cCell * double(axes.dtFractions.size()), panelH = cCell * double(axes.speeds.size());
  const double width = cLeft + double(axes.restitutions.size()) * (panelW + cGap) + 20.0;
  const double height = cTop + double(axes.shearModuli.size()) * (panelH + cGap) + cBottom;
  repose::SvgCanvas svg(width, height, cLeft, 20.0, cTop, cBottom);
  const std::string precisionName = precision == dem::EPrecision::Double ? "double" : "float";
  svg.Text(12.0, 22.0, std::string("Stability map: ") + KindName(kind) + ", " + precisionName +
                           (kind == EImpactKind::SphereSphere ? ", radius ratio " + Format("%g", radiusRatio) : ""),
           "start", " font-size=\"16\" font-weight=\"bold\"");
  svg.Text(12.0, 40.0, "restitution error |e_measured / e - 1| per cell; x: dt / T_R, y: impact speed (m/s); " + buildConfig,
           "start", " font-size=\"11\"");
  for (std::size_t ie = 0; ie < axes.restitutions.size(); ++ie) {
    const double x0 = cLeft + double(ie) * (panelW + cGap);
    svg.Text(x0 + 0.5 * panelW, cTop - 30.0, "e = " + Format("%g", axes.restitutions[ie]), "middle", " font-weight=\"bold\"");
    for (std::size_t id = 0; id < axes.dtFractions.size(); ++id)
      svg.Text(x0 + (double(id) + 0.5) * cCell, cTop - 6.0, Format("%g", axes.dtFractions[id]), "middle", " font-size=\"6\"");
  }
  for (std::size_t ig = 0; ig < axes.shearModuli.size(); ++ig) {
    const double y0 = cTop + double(ig) * (panelH + cGap);
    svg.Text(12.0, y0 + 0.5 * panelH, "G = " + Format("%.0e", axes.shearModuli[ig]) + " Pa", "start", " font-size=\"12\" font-weight=\"bold\"");
    for (std::size_t iv = 0; iv < axes.speeds.size(); ++iv)
      svg.Text(cLeft - 4.0, y0 + panelH - (double(iv) + 0.5) * cCell + 3.0, Format("%g", axes.speeds[iv]), "end", " font-size=\"8\"");
  }
  for (const Cell& c : cells) {
    const CellInput& in = c.input;
    if (in.kind != kind || in.precision != precision || in.radiusRatio != radiusRatio) continue;
    const auto index = [](const std::vector<double>& values, double v) {
      for (std::size_t i = 0; i < values.size(); ++i)
        if (values[i] == v) return double(i);
      return -1.0;
    };
    const double ig = index(axes.shearModuli, in.shearModulus), ie = index(axes.restitutions, in.restitution);
    const double iv = index(axes.speeds, in.speed), id = index(axes.dtFractions, in.dtFraction);
    if (ig < 0 || ie < 0 || iv < 0 || id < 0) continue;
    const double x = cLeft + ie * (panelW + cGap) + id * cCell;
    const double y = cTop + ig * (panelH + cGap) + panelH - (iv + 1.0) * cCell;
    svg.Rect(x, y, cCell, cCell, std::string("fill=\"") + ErrorColour(c.result.restitutionError) + "\" stroke=\"white\"");
    const std::string mark = Mark(c.result);
    if (!mark.empty()) svg.Text(x + 0.5 * cCell, y + 0.68 * cCell, mark, "middle", " font-size=\"7\"");
  }
  // Legend.
  const double ly = height - cBottom + 24.0;
  const double bins[] = {0.0, 0.02, 0.1, 0.5, 2.0};
  const char* labels[] = {"< 1%", "1-5%", "5-20%", "20-100%", ">= 100% or no rebound"};
  for (int i = 0; i < 5; ++i) {
    svg.Rect(cLeft + i * 120.0, ly, 14.0, 14.0, std::string("fill=\"") + ErrorColour(bins[i]) + "\"");
    svg.Text(cLeft + i * 120.0 + 18.0, ly + 11.0, labels[i], "start", " font-size=\"11\"");
  }
  svg.Text(cLeft, ly + 36.0,
           "R: refused by the setup checks (CheckContacts: step or depth)   W: stopped by the run loop's watchdog (every 200 steps)",
           "start", " font-size=\"11\"");
  svg.Text(cLeft, ly + 52.0, "w: caught only by the same guards checked every step   E: energy created (KE_end > 1.001 KE_start), no guard",
           "start", " font-size=\"11\"");
  return svg.Finish();
}

}  // namespace stability
