// PNG and PDF renderings of our SVG documents, through librsvg and cairo (the Debian packages
// librsvg2-2 and libcairo2). Internal to api/: dispatch.cpp calls these for Format::png and
// Format::pdf. Thread-safe: every call has its own handle and surface.
#pragma once

#include <string>

namespace rollres::api::raster {

// The SVG at `scale` device pixels per SVG pixel (2: sharp on a high-density screen).
// Throws ApiError(internal) when librsvg cannot read the document.
std::string png_from_svg(const std::string& svg, double scale = 2.0);
// The SVG as a one-page vector PDF, one SVG pixel to 0.75 pt (96 px per inch).
std::string pdf_from_svg(const std::string& svg);

}  // namespace rollres::api::raster
