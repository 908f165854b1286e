// The PNG writer (src/pictures/png_file.hpp) turns cairo's native-endian
// 0x00RRGGBB pixels into RGB bytes: read back, every pixel must be the one
// drawn, channels in their places; and a file it cannot create is an error.
#include <catch2/catch.hpp>

#include <cstdint>
#include <filesystem>

#include <cairo.h>

#include "pictures/png_file.hpp"

using namespace soilbin::pictures;
namespace fs = std::filesystem;

namespace {
std::uint32_t pixel(cairo_surface_t* s, int x, int y) {
    cairo_surface_flush(s);
    const unsigned char* row = cairo_image_surface_get_data(s) + y * cairo_image_surface_get_stride(s);
    return reinterpret_cast<const std::uint32_t*>(row)[x] & 0xffffffu;
}
}  // namespace

TEST_CASE("a PNG written from a cairo image reads back pixel for pixel", "[pictures]") {
    // Seven columns of distinct colours over three rows, each row a shade darker.
    const std::uint32_t colours[] = {0xff0000, 0x00ff00, 0x0000ff, 0x123456, 0xfedcba, 0xffffff, 0x000000};
    cairo_surface_t* image = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 7, 3);
    cairo_surface_flush(image);
    for (int y = 0; y < 3; ++y) {
        auto* row = reinterpret_cast<std::uint32_t*>(cairo_image_surface_get_data(image) +
                                                     y * cairo_image_surface_get_stride(image));
        // Each channel halved per row: the word shifted, what crossed into the next channel masked off.
        const std::uint32_t keep = y == 0 ? 0xffffffu : y == 1 ? 0x7f7f7fu : 0x3f3f3fu;
        for (int x = 0; x < 7; ++x) row[x] = (colours[x] >> y) & keep;
    }
    cairo_surface_mark_dirty(image);
    const fs::path file = fs::temp_directory_path() / "soilbin-png-file-test.png";
    REQUIRE(write_png(image, file.string()).empty());
    cairo_surface_t* back = cairo_image_surface_create_from_png(file.string().c_str());
    REQUIRE(cairo_surface_status(back) == CAIRO_STATUS_SUCCESS);
    REQUIRE(cairo_image_surface_get_width(back) == 7);
    REQUIRE(cairo_image_surface_get_height(back) == 3);
    CHECK(pixel(back, 0, 0) == 0xff0000);  // red stays red: the channels are not swapped
    CHECK(pixel(back, 2, 0) == 0x0000ff);
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 7; ++x) {
            INFO("pixel " << x << ", " << y);
            CHECK(pixel(back, x, y) == pixel(image, x, y));
        }
    cairo_surface_destroy(back);
    cairo_surface_destroy(image);
    fs::remove(file);
}

TEST_CASE("a PNG that cannot be created says why, and a surface of another format is refused", "[pictures]") {
    cairo_surface_t* image = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 2, 2);
    CHECK_FALSE(write_png(image, "/nonexistent-folder/picture.png").empty());
    cairo_surface_destroy(image);
    cairo_surface_t* alpha = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 2, 2);
    CHECK_FALSE(write_png(alpha, (fs::temp_directory_path() / "soilbin-png-argb.png").string()).empty());
    cairo_surface_destroy(alpha);
}
