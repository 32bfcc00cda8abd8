#include "report/svg_canvas.h"

#include <cmath>
#include <cstdio>

#include "common/text_format.h"

namespace repose {

namespace {

double Scaled(const SvgCanvas::Axis& a, double v) {
  return a.log ? (std::log10(v) - std::log10(a.min)) / (std::log10(a.max) - std::log10(a.min))
               : (v - a.min) / (a.max - a.min);
}

}  // namespace

double NiceStep(double span, double wanted) {
  const double raw = span / wanted;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double factor : {1.0, 2.0, 5.0}) {
    if (factor * magnitude >= raw) return factor * magnitude;
  }
  return 10.0 * magnitude;
}

std::string EscapeXml(const std::string& text) {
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

std::string Px(double value) { return Format("%.2f", value); }

SvgCanvas::SvgCanvas(double width, double height, double left, double right, double top, double bottom)
    : mWidth(width), mHeight(height), mLeft(left), mRight(right), mTop(top), mBottom(bottom) {}

void SvgCanvas::SetAxes(const Axis& x, const Axis& y) {
  mX = x;
  mY = y;
}

double SvgCanvas::X(double value) const { return mLeft + Scaled(mX, value) * (mWidth - mLeft - mRight); }
double SvgCanvas::Y(double value) const { return mHeight - mBottom - Scaled(mY, value) * (mHeight - mTop - mBottom); }

void SvgCanvas::Line(double x1, double y1, double x2, double y2, const std::string& style) {
  mBody += "<line x1=\"" + Px(x1) + "\" y1=\"" + Px(y1) + "\" x2=\"" + Px(x2) + "\" y2=\"" + Px(y2) + "\" " + style + "/>\n";
}

void SvgCanvas::Polyline(const std::vector<std::pair<double, double>>& pixels, const std::string& style) {
  std::string points;
  for (const auto& [x, y] : pixels) {
    if (!points.empty()) points += ' ';
    points += Px(x);
    points += ',';
    points += Px(y);
  }
  mBody += "<polyline fill=\"none\" " + style + " points=\"" + points + "\"/>\n";
}

void SvgCanvas::Circle(double cx, double cy, double r, const std::string& style) {
  mBody += "<circle cx=\"" + Px(cx) + "\" cy=\"" + Px(cy) + "\" r=\"" + Px(r) + "\" " + style + "/>\n";
}

void SvgCanvas::Rect(double x, double y, double w, double h, const std::string& style) {
  mBody += "<rect x=\"" + Px(x) + "\" y=\"" + Px(y) + "\" width=\"" + Px(w) + "\" height=\"" + Px(h) + "\" " + style + "/>\n";
}

void SvgCanvas::Text(double x, double y, const std::string& text, const char* anchor, const std::string& extra) {
  mBody += "<text x=\"" + Px(x) + "\" y=\"" + Px(y) + "\" text-anchor=\"" + anchor + "\"" + extra + ">" +
           EscapeXml(text) + "</text>\n";
}

void SvgCanvas::Ticks(const Axis& axis, bool horizontal) {
  std::vector<double> ticks;
  if (axis.log) {
    for (double decade = std::pow(10.0, std::floor(std::log10(axis.min))); decade <= axis.max * 1.0001; decade *= 10.0) {
      for (const double f : {1.0, 2.0, 5.0}) {
        const double t = decade * f;
        if (t >= axis.min * 0.9999 && t <= axis.max * 1.0001) ticks.push_back(t);
      }
    }
  } else {
    const double step = axis.step > 0.0 ? axis.step : NiceStep(axis.max - axis.min, 6.0);
    for (double t = std::ceil(axis.min / step) * step; t <= axis.max + 1e-9 * step; t += step) ticks.push_back(t);
  }
  const double left = mLeft, right = mWidth - mRight, top = mTop, bottom = mHeight - mBottom;
  for (const double t : ticks) {
    const std::string label = Format(axis.format, std::fabs(t) < 1e-12 ? 0.0 : t);
    if (horizontal) {
      const double x = X(t);
      Line(x, top, x, bottom, "stroke=\"#e4e4e4\"");
      Line(x, bottom, x, bottom + 5, "stroke=\"black\"");
      Text(x, bottom + 19, label, "middle");
    } else {
      const double y = Y(t);
      Line(left, y, right, y, "stroke=\"#e4e4e4\"");
      Line(left - 5, y, left, y, "stroke=\"black\"");
      Text(left - 9, y + 4.5, label, "end");
    }
  }
}

void SvgCanvas::DrawFrame(const std::string& title, const std::string& subtitle) {
  Text(mWidth / 2, 24, title, "middle", " font-size=\"16\" font-weight=\"bold\"");
  if (!subtitle.empty()) Text(mWidth / 2, 44, subtitle, "middle", " fill=\"#555\" font-size=\"12\"");
  Ticks(mX, true);
  Ticks(mY, false);
  const double left = mLeft, right = mWidth - mRight, top = mTop, bottom = mHeight - mBottom;
  Rect(left, top, right - left, bottom - top, "fill=\"none\" stroke=\"black\"");
  Text((left + right) / 2, mHeight - 22, mX.title, "middle", " font-size=\"14\"");
  mBody += "<text transform=\"translate(24," + Px((top + bottom) / 2) + ") rotate(-90)\" text-anchor=\"middle\" "
           "font-size=\"14\">" + EscapeXml(mY.title) + "</text>\n";
}

std::string SvgCanvas::Document(double width, double height, const std::string& elements) {
  std::string svg = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + Px(width) + "\" height=\"" +
         Px(height) + "\" viewBox=\"0 0 " + Px(width) + " " + Px(height) +
         "\" font-family=\"Helvetica, Arial, sans-serif\" font-size=\"13\">\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  return svg + elements + "</svg>\n";
}

std::string SvgCanvas::Finish() const { return Document(mWidth, mHeight, mBody); }

}  // namespace repose
