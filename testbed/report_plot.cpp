// The report's plots: a Plot as inline SVG, drawn here (axes with their labels and units, decade
// ticks on a log axis, one coloured line with dots per series, a legend).
#include <algorithm>
#include <cmath>
#include <string>

#include "report_html.hpp"
#include "report_model.hpp"

namespace testbed::report {
namespace {

constexpr double kW = 640, kH = 360, kLeft = 70, kRight = 150, kTop = 30, kBottom = 50;
constexpr const char* kColours[] = {"#5aa7ff", "#ffa94d", "#69db7c", "#f783ac",
                                    "#b197fc", "#ffd43b", "#66d9e8", "#ced4da"};

/// One axis: its range (in log10 where log) and where a value lands.
struct Axis {
  bool log;
  double lo, hi, from, to;  ///< data range, pixel range
  [[nodiscard]] double at(double v) const {
    const double t = log ? std::log10(std::max(v, 1e-300)) : v;
    return from + (t - lo) / std::max(hi - lo, 1e-12) * (to - from);
  }
};

Axis makeAxis(const Plot& plot, bool x, double from, double to) {
  double lo = INFINITY, hi = -INFINITY;
  const bool log = x ? plot.logX : plot.logY;
  for (const Series& s : plot.series) {
    for (const auto& [px, py] : s.points) {
      const double v = x ? px : py;
      if (log && v <= 0) continue;
      lo = std::min(lo, log ? std::log10(v) : v);
      hi = std::max(hi, log ? std::log10(v) : v);
    }
  }
  if (!std::isfinite(lo)) lo = 0, hi = 1;
  if (log) lo = std::floor(lo), hi = std::max(std::ceil(hi), lo + 1);
  if (hi - lo < 1e-12) hi = lo + 1;
  return {log, lo, hi, from, to};
}

/// Ticks: every decade on a log axis (value labels), else five even steps.
std::string ticks(const Axis& axis, bool x) {
  std::string out;
  const int n = axis.log ? static_cast<int>(axis.hi - axis.lo) : 5;
  for (int i = 0; i <= n; ++i) {
    const double t = axis.lo + (axis.hi - axis.lo) * i / n;
    const double value = axis.log ? std::pow(10.0, t) : t;
    const double p = axis.at(value);
    const std::string label = number(value, 6);
    if (x) {
      out += "<line x1=\"" + number(p, 5) + "\" y1=\"" + number(kTop, 5) + "\" x2=\"" + number(p, 5) + "\" y2=\"" +
             number(kH - kBottom, 5) + "\" class=\"grid\"/><text x=\"" + number(p, 5) + "\" y=\"" +
             number(kH - kBottom + 16, 5) + "\" text-anchor=\"middle\">" + label + "</text>";
    } else {
      out += "<line x1=\"" + number(kLeft, 5) + "\" y1=\"" + number(p, 5) + "\" x2=\"" + number(kW - kRight, 5) +
             "\" y2=\"" + number(p, 5) + "\" class=\"grid\"/><text x=\"" + number(kLeft - 6, 5) + "\" y=\"" +
             number(p + 4, 5) + "\" text-anchor=\"end\">" + label + "</text>";
    }
  }
  return out;
}

}  // namespace

std::string plotSvg(const Plot& plot) {
  const Axis x = makeAxis(plot, true, kLeft, kW - kRight), y = makeAxis(plot, false, kH - kBottom, kTop);
  std::string svg =
      "<svg class=\"plot\" viewBox=\"0 0 640 360\" width=\"640\" height=\"360\" role=\"img\" "
      "aria-label=\"" +
      escapeHtml(plot.title) + "\"><text x=\"" + number(kLeft, 5) + "\" y=\"18\" class=\"title\">" +
      escapeHtml(plot.title) + "</text>" + ticks(x, true) + ticks(y, false);
  svg += "<rect x=\"" + number(kLeft, 5) + "\" y=\"" + number(kTop, 5) + "\" width=\"" +
         number(kW - kLeft - kRight, 5) + "\" height=\"" + number(kH - kTop - kBottom, 5) + "\" class=\"frame\"/>";
  svg += "<text x=\"" + number((kLeft + kW - kRight) / 2, 5) + "\" y=\"" + number(kH - 12, 5) +
         "\" text-anchor=\"middle\">" + escapeHtml(plot.xLabel) + (plot.logX ? " (log)" : "") + "</text>";
  svg += "<text transform=\"translate(16 " + number((kTop + kH - kBottom) / 2, 5) +
         ") rotate(-90)\" text-anchor=\"middle\">" + escapeHtml(plot.yLabel) + (plot.logY ? " (log)" : "") + "</text>";
  for (std::size_t k = 0; k < plot.series.size(); ++k) {
    const Series& s = plot.series[k];
    const std::string colour = kColours[k % std::size(kColours)];
    std::string points, dots;
    for (const auto& [px, py] : s.points) {
      const std::string cx = number(x.at(px), 5), cy = number(y.at(py), 5);
      points += cx + "," + cy + " ";
      dots += "<circle cx=\"" + cx + "\" cy=\"" + cy + "\" r=\"2.5\" fill=\"" + colour + "\"><title>" +
              escapeHtml(s.name) + ": " + number(px, 4) + ", " + number(py, 4) + "</title></circle>";
    }
    svg += "<polyline points=\"" + points + "\" fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"1.5\"/>" + dots;
    const std::string ly = number(kTop + 14 + 16 * static_cast<double>(k), 5);
    svg += "<line x1=\"" + number(kW - kRight + 10, 5) + "\" y1=\"" + ly + "\" x2=\"" + number(kW - kRight + 28, 5) +
           "\" y2=\"" + ly + "\" stroke=\"" + colour + "\" stroke-width=\"2\"/><text x=\"" +
           number(kW - kRight + 32, 5) + "\" y=\"" + number(kTop + 18 + 16 * static_cast<double>(k), 5) + "\">" +
           escapeHtml(s.name) + "</text>";
  }
  return svg + "</svg>";
}

}  // namespace testbed::report
