#include "pictures/png_file.hpp"

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <system_error>

#include <png.h>

namespace soilbin::pictures {

namespace {

struct Failure {
    char message[256] = "";
};

[[noreturn]] void on_error(png_structp png, png_const_charp message) {
    auto* failure = static_cast<Failure*>(png_get_error_ptr(png));
    std::snprintf(failure->message, sizeof failure->message, "%s", message);
    png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}

// libpng reports errors by longjmp, so nothing here may need a destructor.
bool write_rows(FILE* file, cairo_surface_t* surface, Failure& failure) {
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &failure, on_error, on_warning);
    if (!png) return false;
    png_infop info = png_create_info_struct(png);
    if (!info) {
        png_destroy_write_struct(&png, nullptr);
        return false;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return false;
    }
    const int width = cairo_image_surface_get_width(surface), height = cairo_image_surface_get_height(surface);
    const int stride = cairo_image_surface_get_stride(surface);
    unsigned char* data = cairo_image_surface_get_data(surface);
    png_init_io(png, file);
    png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_compression_level(png, 1);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
    png_write_info(png, info);
    // cairo's RGB24 pixel is a native-endian 32-bit 0x00RRGGBB: bytes B, G, R,
    // unused on this little-endian machine.
    png_set_filler(png, 0, PNG_FILLER_AFTER);
    png_set_bgr(png);
    for (int y = 0; y < height; ++y) png_write_row(png, data + static_cast<std::size_t>(y) * stride);
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return true;
}

}  // namespace

std::string write_png(cairo_surface_t* surface, const std::string& path) {
    static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the byte order of cairo's RGB24 pixels is assumed");
    if (cairo_image_surface_get_format(surface) != CAIRO_FORMAT_RGB24) return "not an RGB24 image";
    cairo_surface_flush(surface);
    FILE* file = std::fopen(path.c_str(), "wb");
    if (!file) return std::generic_category().message(errno);  // strerror is not safe on two threads
    Failure failure;
    const bool written = write_rows(file, surface, failure);
    const bool closed = std::fclose(file) == 0;
    if (!written) return failure.message[0] ? failure.message : "libpng failed";
    if (!closed) return "cannot close the file";
    return "";
}

}  // namespace soilbin::pictures
