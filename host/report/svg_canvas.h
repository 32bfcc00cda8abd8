#pragma once
/// The SVG plots' one drawing helper: a fixed canvas, a plot area inside margins, linear or log10
/// axes with ticks on round numbers, and the few shapes the plots use. Hand-written SVG 1.1 that a
/// browser shows as it is: no scripts, no external fonts or styles.

#include <string>
#include <vector>

namespace repose {

/// A round tick step (1, 2 or 5 x 10^k) that splits `span` into about `wanted` intervals.
double NiceStep(double span, double wanted);

/// Text safe inside SVG/XML.
std::string EscapeXml(const std::string& text);

/// Coordinates to 0.01 px: plenty for a screen, and short.
std::string Px(double value);

class SvgCanvas {
 public:
  struct Axis {
    double min = 0.0, max = 1.0;
    bool log = false;  ///< log10 scale (min, max > 0)
    std::string title;
    double step = 0.0;           ///< linear tick step; 0: a round step for about 6 ticks
    const char* format = "%g";   ///< printf format of the tick labels
  };

  SvgCanvas(double width, double height, double left, double right, double top, double bottom);

  void SetAxes(const Axis& x, const Axis& y);
  double X(double value) const;  ///< data to pixels
  double Y(double value) const;

  /// Title, subtitle, grid, ticks, frame and axis titles.
  void DrawFrame(const std::string& title, const std::string& subtitle);

  void Line(double x1, double y1, double x2, double y2, const std::string& style);  ///< pixels
  void Polyline(const std::vector<std::pair<double, double>>& pixels, const std::string& style);
  void Circle(double cx, double cy, double r, const std::string& style);
  void Rect(double x, double y, double w, double h, const std::string& style);
  void Text(double x, double y, const std::string& text, const char* anchor, const std::string& extra = "");
  void Raw(const std::string& element) { mBody += element; }

  /// The whole document.
  std::string Finish() const;

  /// The elements drawn so far, to place in a document of several panels.
  const std::string& Elements() const { return mBody; }

  /// A document of `width` x `height` px holding `elements` (white background, the plots' font).
  static std::string Document(double width, double height, const std::string& elements);

 private:
  void Ticks(const Axis& axis, bool horizontal);

  double mWidth, mHeight, mLeft, mRight, mTop, mBottom;
  Axis mX, mY;
  std::string mBody;
};

}  // namespace repose
