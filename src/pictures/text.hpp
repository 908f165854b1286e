#pragma once
// Text on a cairo context, placed by an anchor point and an alignment, with
// the one sans-serif face every picture and plot uses.
#include <string>

#include <cairo.h>

namespace soilbin::pictures {

enum class Align { start, centre, end };  // along x: left, centre, right; along y: top, middle, bottom

// Draws `text` of height size_px with its box aligned to (x, y); returns its width in pixels.
double draw_text(cairo_t* cr, double x, double y, const std::string& text, double size_px,
                 Align horizontal = Align::start, Align vertical = Align::start, bool bold = false);
double text_width(cairo_t* cr, const std::string& text, double size_px, bool bold = false);

}  // namespace soilbin::pictures
