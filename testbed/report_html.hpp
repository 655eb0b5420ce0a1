// The report page's parts (report_html.cpp writes the page; report_page.cpp holds its style and
// script; report_plot.cpp draws the plots).
#pragma once

#include <map>
#include <string>

#include "report_model.hpp"

namespace testbed::report {

/// The plot as inline SVG (axes with labels and units, decade ticks on log axes, a legend).
[[nodiscard]] std::string plotSvg(const Plot& plot);
/// The page's style sheet (inline in <style>).
[[nodiscard]] const char* pageStyle();
/// The page's script (inline, at the end of <body>): the image viewers, the shared zoom, the pixel
/// inspector and the #selftest run; the page is complete without it.
[[nodiscard]] const char* pageScript();

/// Data URIs already encoded, by card id, role and downscale factor: the page is rewritten after
/// every section, and each image is encoded once.
using UriCache = std::map<std::string, std::string>;

/// index.html of `report`, aiming under `budget` bytes: passing checks' images are stored further
/// downscaled (x2, x4, ...) until the page fits or they are thumbnails.
[[nodiscard]] std::string renderPage(const Report& report, std::size_t budget, UriCache& cache);

}  // namespace testbed::report
