// `soilbin view` without a browser: the embedding, and the refusals. The page
// itself is tested in Chromium by view_in_chromium.mjs.
#include <catch2/catch.hpp>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <string>

#include "viewer/page_template.hpp"
#include "viewer/view_page.hpp"

using namespace soilbin::viewer;
namespace fs = std::filesystem;

TEST_CASE("base64 follows RFC 4648, padding included", "[viewer]") {
    // RFC 4648 section 10's test vectors.
    CHECK(base64("") == "");
    CHECK(base64("f") == "Zg==");
    CHECK(base64("fo") == "Zm8=");
    CHECK(base64("foo") == "Zm9v");
    CHECK(base64("foobar") == "Zm9vYmFy");
    CHECK(base64(std::string("\xff\x00\x80", 3)) == "/wCA");
}

TEST_CASE("the page template carries every marker the writer fills", "[viewer]") {
    for (const char* marker : {"/*SOILBIN_STYLE*/", "{{TITLE}}", "/*SOILBIN_FRAMES_JSON*/", "/*SOILBIN_FRAMES_BIN*/",
                               "/*SOILBIN_TIMESERIES*/", "/*SOILBIN_SCRIPT*/"})
        CHECK(kPageHtml.find(marker) != std::string_view::npos);
    CHECK(kPageJs.find("window.soilbinViewer") != std::string_view::npos);
}

TEST_CASE("a folder without frames is refused, naming the key to set", "[viewer]") {
    const fs::path dir = fs::temp_directory_path() /
                         ("soilbin-view-page-test-" + std::to_string(::getpid()));  // unique: tests run in parallel
    fs::create_directories(dir);
    CHECK_THROWS_WITH(view_page(dir), Catch::Contains("run.frames_every_s"));
    CHECK_THROWS_AS(write_view_page(dir / "missing"), std::invalid_argument);
    // A frames.bin that does not match its header is malformed, not absent.
    std::ofstream(dir / "frames.json") << R"({"format": "soilbin-frames", "binary": {"total_bytes": 8}})";
    std::ofstream(dir / "frames.bin") << "1234";
    CHECK_THROWS_WITH(view_page(dir), Catch::Contains("4 bytes, but"));
    fs::remove_all(dir);
}
