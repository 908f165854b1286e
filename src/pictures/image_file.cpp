#include "pictures/image_file.hpp"

#include <unistd.h>
#include <stdexcept>

#include <cairo-pdf.h>
#include <cairo-svg.h>

#include "pictures/png_file.hpp"

namespace soilbin::pictures {

const char* extension(ImageFormat format) {
    switch (format) {
        case ImageFormat::png: return ".png";
        case ImageFormat::svg: return ".svg";
        case ImageFormat::pdf: return ".pdf";
    }
    return "";
}

namespace {
void check(cairo_status_t status, const std::filesystem::path& path) {
    if (status != CAIRO_STATUS_SUCCESS)
        throw std::runtime_error("cannot write " + path.string() + ": " + cairo_status_to_string(status));
}
}  // namespace

std::filesystem::path write_image(const std::filesystem::path& stem, ImageFormat format, int width_px, int height_px,
                                  const std::function<void(cairo_t*)>& draw) {
    std::filesystem::path path = stem;
    path += extension(format);
    std::filesystem::path temporary = path;
    temporary += ".tmp-" + std::to_string(::getpid());
    cairo_surface_t* surface = nullptr;
    switch (format) {
        case ImageFormat::png: surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width_px, height_px); break;
        case ImageFormat::svg: surface = cairo_svg_surface_create(temporary.c_str(), width_px, height_px); break;
        case ImageFormat::pdf: surface = cairo_pdf_surface_create(temporary.c_str(), width_px, height_px); break;
    }
    cairo_t* cr = cairo_create(surface);
    cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
    cairo_paint(cr);
    draw(cr);
    cairo_status_t status = cairo_status(cr);
    cairo_destroy(cr);
    std::string png_failure;
    if (status == CAIRO_STATUS_SUCCESS && format == ImageFormat::png)
        png_failure = write_png(surface, temporary.string());
    cairo_surface_finish(surface);
    if (status == CAIRO_STATUS_SUCCESS) status = cairo_surface_status(surface);
    cairo_surface_destroy(surface);
    if (status != CAIRO_STATUS_SUCCESS || !png_failure.empty()) {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        if (!png_failure.empty()) throw std::runtime_error("cannot write " + path.string() + ": " + png_failure);
        check(status, path);
    }
    std::filesystem::rename(temporary, path);
    return path;
}

}  // namespace soilbin::pictures
