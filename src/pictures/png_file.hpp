#pragma once
// Writing cairo's RGB24 image surfaces as PNG, faster than cairo's own writer.
// cairo leaves zlib at its default level and libpng tries every row filter:
// about 100 ms for a 2060 x 717 picture of the bin. zlib's fastest level with
// no row filter writes the same pixels in about 25 ms, and the file is no
// larger for these flat-coloured drawings (740 KB against cairo's 1,020 KB).
#include <string>

#include <cairo.h>

namespace soilbin::pictures {

// Writes `surface` (CAIRO_FORMAT_RGB24, flushed) to `path` as 8-bit RGB.
// Returns an empty string, or what went wrong.
std::string write_png(cairo_surface_t* surface, const std::string& path);

}  // namespace soilbin::pictures
