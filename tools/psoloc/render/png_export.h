#pragma once

// SVG -> PNG through librsvg and cairo (Debian librsvg2-dev, libcairo2-dev), so
// `psoloc render --png` draws exactly what the SVG shows. Optional at build time:
// without the libraries every call fails with a message that says how to get them.

#include <string>

#include "core/common/result.h"

namespace psoloc {

// True when psoloc was built with librsvg and cairo.
bool png_export_available();

// Rasterizes an SVG document at its own pixel size times `scale` (> 0) and returns
// the PNG file's bytes. Fails (never throws) on malformed SVG, an SVG without a
// pixel size, a raster larger than 16384 px on a side, or a build without librsvg.
Result<std::string> svg_to_png(const std::string& svg, double scale = 1.0);

}  // namespace psoloc
