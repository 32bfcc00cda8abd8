#include "report/pile_svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <tuple>

#include "report/svg_canvas.h"

#include "common/text_format.h"

namespace repose {

namespace {

constexpr double cPanelWidth = 620.0, cPanelHeight = 520.0;
constexpr const char* cPileColour = "#1f5fa8";
constexpr const char* cStrayColour = "#b0b0b0";

const auto F = Format;  // short: the report formats many numbers

double RoundUp(double value) {
  const double step = NiceStep(value, 5.0);
  return std::ceil(value / step) * step;
}

/// Draws spheres inside the panel's axes, dropping any whose cell (about one marker) is taken
/// already, strays first so that pile spheres are drawn over them. `radiusPx`: the marker for a
/// sphere of radius r; returns how many spheres fell outside the axes.
template <class Position, class Radius>
std::size_t Spheres(SvgCanvas& canvas, const std::vector<PileSphere>& spheres, const std::vector<std::uint8_t>& inPile,
                    const double box[4], Position position, Radius radiusPx) {
  std::size_t outside = 0;
  for (const int pass : {0, 1}) {
    std::set<std::tuple<int, int>> taken;
    for (std::size_t k = 0; k < spheres.size(); ++k) {
      if ((k < inPile.size() && inPile[k] != 0) != (pass == 1)) continue;
      const auto [px, py] = position(spheres[k]);
      if (px < box[0] || px > box[1] || py < box[2] || py > box[3]) {
        ++outside;
        continue;
      }
      const double r = std::max(0.6, radiusPx(spheres[k].radius));
      if (!taken.insert({static_cast<int>(std::floor(px / r)), static_cast<int>(std::floor(py / r))}).second) continue;
      canvas.Circle(px, py, r, std::string("fill=\"") + (pass == 1 ? cPileColour : cStrayColour) + "\" fill-opacity=\"0.55\"");
    }
  }
  return outside;
}

}  // namespace

std::string PileSvgText(const std::vector<PileSphere>& spheres, const std::vector<std::uint8_t>& inPile,
                        const PileAngles& a, const std::string& title) {
  // Side profile: the pile's reach plus a margin; strays further out fall off the panel.
  const double reach = RoundUp(std::max({a.xMax, a.zMax, a.footprintRadius, 1e-3}) * 1.15);
  double top = a.yMax;
  for (std::size_t k = 0; k < spheres.size(); ++k) top = std::max(top, spheres[k].y + spheres[k].radius);
  const double height = RoundUp(std::max(top * 1.25, 1e-3));
  SvgCanvas side(cPanelWidth, cPanelHeight, 80.0, 20.0, 70.0, 70.0);
  side.SetAxes({0.0, reach, false, "distance from the pile's centre [m]"}, {0.0, height, false, "height [m]"});
  side.DrawFrame("Side profile", "vertical scale " + F("%.1f", (reach / height) * (cPanelHeight - 140.0) / (cPanelWidth - 100.0)) +
                                     "x the horizontal");
  // The vertical scale is stretched, so spheres are markers here, not to scale.
  const double sideBox[4] = {side.X(0.0), side.X(reach), side.Y(height), side.Y(0.0)};
  const std::size_t offSide = Spheres(
      side, spheres, inPile, sideBox,
      [&](const PileSphere& s) { return std::pair{side.X(std::hypot(s.x - a.x0, s.z - a.z0)), side.Y(s.y)}; },
      [](double) { return 2.0; });
  // The paper's rule: the cone from the highest centre to x_max and to z_max.
  side.Line(side.X(0.0), side.Y(a.yMax), side.X(a.xMax), side.Y(0.0), "stroke=\"#c0392b\" stroke-width=\"2\"");
  side.Line(side.X(0.0), side.Y(a.yMax), side.X(a.zMax), side.Y(0.0),
            "stroke=\"#c0392b\" stroke-width=\"2\" stroke-dasharray=\"6,3\"");
  std::string legend = "max-coordinate rule: alpha_x " + F("%.2f", a.alphaXDeg) + " deg (solid), alpha_z " +
                       F("%.2f", a.alphaZDeg) + " deg (dashed), alpha " + F("%.2f", a.alphaDeg) + " deg";
  side.Text(side.X(reach) - 6, side.Y(height) + 18, legend, "end", " fill=\"#c0392b\" font-size=\"11\"");
  if (a.fitRings >= 3) {
    const auto y = [&](double rho) { return a.fitIntercept + a.fitSlope * rho; };
    side.Line(side.X(a.fitRhoMin), side.Y(y(a.fitRhoMin)), side.X(a.fitRhoMax), side.Y(y(a.fitRhoMax)),
              "stroke=\"#2a9d4b\" stroke-width=\"2.5\"");
    side.Text(side.X(reach) - 6, side.Y(height) + 34,
              "fitted surface line (15-85% of the footprint radius): " + F("%.2f", a.alphaFitDeg) + " deg", "end",
              " fill=\"#2a9d4b\" font-size=\"11\"");
  }
  side.Text(side.X(reach) - 6, side.Y(height) + 50,
            std::to_string(a.pileGrains) + " grains in the pile (blue), " + std::to_string(a.excludedGrains) +
                " strays (grey)" + (offSide > 0 ? ", " + std::to_string(offSide) + " spheres beyond this panel" : ""),
            "end", " font-size=\"11\" fill=\"#333\"");

  // Top view, square, centred on the footprint.
  const double half = RoundUp(a.footprintRadius * 1.15 + 1e-3);
  SvgCanvas plan(cPanelWidth, cPanelHeight, 80.0 + (cPanelWidth - cPanelHeight), 20.0, 70.0, 70.0);
  plan.SetAxes({a.x0 - half, a.x0 + half, false, "x [m]"}, {a.z0 - half, a.z0 + half, false, "z [m]"});
  plan.DrawFrame("Top view", "the footprint and the smallest circle around it");
  const double planScale = (cPanelHeight - 140.0) / (2.0 * half);  // the same in x and z: spheres to scale
  const double planBox[4] = {plan.X(a.x0 - half), plan.X(a.x0 + half), plan.Y(a.z0 + half), plan.Y(a.z0 - half)};
  const std::size_t offPlan = Spheres(
      plan, spheres, inPile, planBox, [&](const PileSphere& s) { return std::pair{plan.X(s.x), plan.Y(s.z)}; },
      [&](double r) { return r * planScale; });
  if (offPlan > 0) {
    plan.Text(plan.X(a.x0 + half) - 4, plan.Y(a.z0 + half) + 14, std::to_string(offPlan) + " spheres beyond this panel",
              "end", " font-size=\"11\" fill=\"#555\"");
  }
  plan.Circle(plan.X(a.x0), plan.Y(a.z0), a.footprintRadius * planScale, "fill=\"none\" stroke=\"#c0392b\" stroke-width=\"2\"");
  plan.Text(plan.X(a.x0), plan.Y(a.z0 - half) - 8, "radius " + F("%.4f", a.footprintRadius) + " m", "middle",
            " fill=\"#c0392b\" font-size=\"11\"");

  std::string elements = "<text x=\"" + Px(cPanelWidth) + "\" y=\"22\" text-anchor=\"middle\" font-size=\"16\" "
                         "font-weight=\"bold\">" + EscapeXml(title) + "</text>\n";
  elements += "<g transform=\"translate(0,20)\">\n" + side.Elements() + "</g>\n";
  elements += "<g transform=\"translate(" + Px(cPanelWidth) + ",20)\">\n" + plan.Elements() + "</g>\n";
  return SvgCanvas::Document(2.0 * cPanelWidth, cPanelHeight + 20.0, elements);
}

}  // namespace repose
