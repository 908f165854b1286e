#pragma once
// Writing a drawing to a PNG, SVG or PDF file, whole: cairo draws to a
// temporary name beside the target, which is then renamed over it, so that a
// reader never sees half a picture (as results/ files, atomic_file.hpp).
#include <filesystem>
#include <functional>
#include <string>

#include <cairo.h>

namespace soilbin::pictures {

enum class ImageFormat { png, svg, pdf };

const char* extension(ImageFormat format);  // ".png", ".svg", ".pdf"

// Writes `stem` + extension; `draw` paints on a white page of width x height
// pixels (points for SVG and PDF). Returns the path written. Throws
// std::runtime_error if cairo fails.
std::filesystem::path write_image(const std::filesystem::path& stem, ImageFormat format, int width_px, int height_px,
                                  const std::function<void(cairo_t*)>& draw);

}  // namespace soilbin::pictures
