// Rendering a results folder: a hand-made folder of three discs, one bond
// intact throughout and one that breaks, drawn where the files say; and
// `soilbin render` re-creating the pictures of a real (short) run.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>

#include <cairo.h>
#include <omp.h>

#include "pictures/montage.hpp"
#include "pictures/render_results.hpp"
#include "support/run_command.hpp"

using namespace soilbin;
using namespace soilbin::pictures;
using soilbin::testing::read_text;
using soilbin::testing::run_soilbin;
namespace fs = std::filesystem;

namespace {

const fs::path scratch = fs::temp_directory_path() / "soilbin-render-test";

void write(const fs::path& file, const std::string& text) {
    fs::create_directories(file.parent_path());
    std::ofstream(file) << text;
}

// A 10 cm x 5 cm bin with a static blade at its right; the bond 0-1 stays
// intact, the bond 1-2 breaks at 0.01 s, between the two snapshots.
const char* const kScenario = R"(name = "hand-made"
[run]
duration_s = 0.02
dt_s = 4.0e-5
snapshots_s = [0.005, 0.02]
[bin]
width_m = 0.10
depth_m = 0.05
[packing]
diameters_m = [0.008]
masses_kg = [0.0302]
fractions = [1.0]
[contact]
kn_N_per_m = 9.0e5
kt_N_per_m = 6.75e5
ks_N_per_m = 9.0e4
friction_deg = 50.9
cohesion_N = 65.9
dc = 0.005
[[tools]]
name = "blade"
  [[tools.shapes]]
  kind = "polygon"
  vertices_m = [[0.035, -0.01], [0.045, -0.01], [0.045, 0.01], [0.035, 0.01]]
)";

const Vec2 kA{-0.03, -0.02}, kB{0.0, -0.02}, kC{0.02, -0.035};

std::string particles(Vec2 c_offset) {
    std::string text = "id,type,x_m,y_m,r_m,m_kg,vx_m_per_s,vy_m_per_s,w_rad_per_s,angle_rad\n";
    const Vec2 c = kC + c_offset;
    int id = 0;
    for (const Vec2 p : {kA, kB, c})
        text +=
            std::to_string(id++) + ",0," + std::to_string(p.x) + "," + std::to_string(p.y) + ",0.004,0.0302,0,0,0,0\n";
    return text;
}

// Each test case gets its own folder: ctest runs them in parallel processes.
fs::path hand_made_results(const std::string& label) {
    const fs::path dir = scratch / ("hand-made-" + label);
    fs::remove_all(dir);
    write(dir / "scenario.toml", kScenario);
    write(dir / "particles_initial.csv", particles({}));
    write(dir / "particles_final.csv", particles({0.001, 0.0}));
    write(dir / "snapshots" / "particles_00005ms.csv", particles({}));
    write(dir / "snapshots" / "particles_00020ms.csv", particles({0.001, 0.0}));
    write(dir / "snapshots" / "index.json", R"({"snapshots": [
        {"time_s": 0.005, "file": "particles_00005ms.csv", "tools": [{"name": "blade", "offset_m": [0, 0]}]},
        {"time_s": 0.02, "file": "particles_00020ms.csv", "tools": [{"name": "blade", "offset_m": [0, 0]}]}]})");
    write(dir / "bonds_final.csv",
          "bond,i,j,state,failure_mode,failure_time_s\n"
          "0,0,1,intact,none,\n"
          "1,1,2,broken,tensile,0.01\n");
    const std::string tools = ",blade_fx_N,blade_fy_N,blade_moment_Nm,blade_offset_y_m\n";
    write(dir / "timeseries.csv",
          "time_s,bonds_intact,broken_tensile,broken_shear_compression,broken_shear_tension,touching_pairs,"
          "tool_contacts,kinetic_energy_J" +
              tools + "0,2,0,0,0,1,0,0,0,0,0,0\n0.01,1,1,0,0,1,0,0.002,1,-2,0,0\n0.02,1,1,0,0,1,0,0.001,0.5,-1,0,0\n");
    write(dir / "summary.json", R"({"simulated_time_s": 0.02})");
    return dir;
}

struct Png {
    explicit Png(const fs::path& file) : surface(cairo_image_surface_create_from_png(file.c_str())) {
        REQUIRE(cairo_surface_status(surface) == CAIRO_STATUS_SUCCESS);
    }
    ~Png() { cairo_surface_destroy(surface); }
    int width() const { return cairo_image_surface_get_width(surface); }
    int height() const { return cairo_image_surface_get_height(surface); }
    // The darkest channel sum in a 3 x 3 neighbourhood (0: black, 765: white).
    int darkest_near(Vec2 px) const {
        int darkest = 765;
        const unsigned char* data = cairo_image_surface_get_data(surface);
        const int stride = cairo_image_surface_get_stride(surface);
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const int x = static_cast<int>(px.x) + dx, y = static_cast<int>(px.y) + dy;
                const auto p = *reinterpret_cast<const std::uint32_t*>(data + y * stride + 4 * x);
                darkest = std::min(darkest, static_cast<int>(((p >> 16) & 255) + ((p >> 8) & 255) + (p & 255)));
            }
        return darkest;
    }
    cairo_surface_t* surface;
};

// The darkest pixel found at points along the middle of the segment a-b.
int darkest_along(const Png& png, const PixelMap& map, Vec2 a, Vec2 b) {
    int darkest = 765;
    for (double f = 0.3; f <= 0.7; f += 0.05) darkest = std::min(darkest, png.darkest_near(map.to_px(a + f * (b - a))));
    return darkest;
}
int lightest_along(const Png& png, const PixelMap& map, Vec2 a, Vec2 b) {
    int lightest = 0;
    for (double f = 0.3; f <= 0.7; f += 0.05)
        lightest = std::max(lightest, png.darkest_near(map.to_px(a + f * (b - a))));
    return lightest;
}

}  // namespace

TEST_CASE("intact bonds are dark lines between the centres, broken ones are left out", "[pictures][render]") {
    const fs::path dir = hand_made_results("1");
    const auto written = render_results(dir, RenderOptions{});
    CHECK(written.size() == 9);  // 2 snapshots, final, strip, 5 plots
    BinSettings bin;
    bin.width_m = 0.10;
    bin.depth_m = 0.05;
    const PixelMap map = picture_map(bin, 0.01);  // the blade's top is the highest point
    const Vec2 c_final = kC + Vec2{0.001, 0.0};

    const Png before(dir / "pictures" / "snapshot_00005ms.png");  // t = 0.005 s: both bonds intact
    REQUIRE(before.width() == map.width_px);
    REQUIRE(before.height() == map.height_px);
    CHECK(darkest_along(before, map, kA, kB) < 150);
    CHECK(darkest_along(before, map, kB, kC) < 150);

    const Png after(dir / "pictures" / "final.png");  // t = 0.02 s: 1-2 broke at 0.01 s
    CHECK(darkest_along(after, map, kA, kB) < 150);
    CHECK(lightest_along(after, map, kB, c_final) > 740);
    // The blade is drawn solid where the scenario puts it.
    CHECK(after.darkest_near(map.to_px({0.04, -0.005})) < 400);
    CHECK(after.darkest_near(map.to_px({0.04, -0.005})) == before.darkest_near(map.to_px({0.04, -0.005})));

    for (const char* plot :
         {"bonds_broken.png", "tool_forces.png", "kinetic_energy.png", "surface_profile.png", "bond_rose.png"})
        CHECK(fs::file_size(dir / "plots" / plot) > 1000);
    CHECK(fs::exists(dir / "pictures" / "strip.png"));
}

TEST_CASE("colouring by failure mode draws the broken bond in its mode's colour", "[pictures][render]") {
    const fs::path dir = hand_made_results("2");
    RenderOptions options;
    options.colour_modes = true;
    options.svg = true;
    render_results(dir, options);
    BinSettings bin;
    bin.width_m = 0.10;
    bin.depth_m = 0.05;
    const PixelMap map = picture_map(bin, 0.01);
    const Png after(dir / "pictures" / "final.png");
    const int along = lightest_along(after, map, kB, kC + Vec2{0.001, 0.0});
    CHECK(along < 600);  // not background any more
    CHECK(fs::exists(dir / "pictures" / "final.svg"));
    CHECK(fs::exists(dir / "plots" / "tool_forces.svg"));
}

TEST_CASE("colouring by displacement tints the moved disc at the top of the scale, the others at its foot",
          "[pictures][render]") {
    const fs::path dir = hand_made_results("3");  // only the third disc moves, by 1 mm
    RenderOptions options;
    options.colour_displacement = true;
    render_results(dir, options);
    BinSettings bin;
    bin.width_m = 0.10;
    bin.depth_m = 0.05;
    const PixelMap map = picture_map(bin, 0.01);
    const Png after(dir / "pictures" / "final.png");
    auto rgb = [&](Vec2 at_m) {
        const Vec2 px = map.to_px(at_m);
        const auto* data = cairo_image_surface_get_data(after.surface);
        const int stride = cairo_image_surface_get_stride(after.surface);
        const auto p = *reinterpret_cast<const std::uint32_t*>(data + static_cast<int>(px.y) * stride +
                                                               4 * static_cast<int>(px.x));
        return std::array<int, 3>{static_cast<int>((p >> 16) & 255), static_cast<int>((p >> 8) & 255),
                                  static_cast<int>(p & 255)};
    };
    const auto moved = rgb(kC + Vec2{0.001, 0.0});  // its centre: no bond drawn there any more
    const auto still = rgb(kA + Vec2{0.0, 0.003});  // inside the disc, off its bond
    CHECK(moved[2] < moved[1] - 60);                // yellow: the top of viridis
    CHECK(still[1] < still[0]);                     // purple: its foot
    CHECK(still[1] < still[2]);
}

TEST_CASE("the pictures drawn on several threads are those of one thread, byte for byte, listed in one order",
          "[pictures][render]") {
    const fs::path dir = hand_made_results("7");
    const int threads = omp_get_max_threads();
    auto render_with = [&](int n) {
        omp_set_num_threads(n);
        const auto written = render_results(dir, RenderOptions{});
        std::vector<std::string> files;
        for (const fs::path& f : written) files.push_back(f.string() + "\n" + read_text(f));
        return files;
    };
    const auto one = render_with(1);
    const auto several = render_with(3);
    omp_set_num_threads(threads);
    REQUIRE(one.size() == 9);
    CHECK(one == several);
}

TEST_CASE("a results folder without snapshots gets the final picture and the plots", "[pictures][render]") {
    const fs::path dir = hand_made_results("4");
    fs::remove_all(dir / "snapshots");
    const auto written = render_results(dir, RenderOptions{});
    CHECK(written.size() == 6);  // final and 5 plots
    CHECK(fs::exists(dir / "pictures" / "final.png"));
    CHECK_FALSE(fs::exists(dir / "pictures" / "strip.png"));
}

TEST_CASE("a montage stacks the final pictures of several runs at half size, each under its label",
          "[pictures][render]") {
    const fs::path one = hand_made_results("5"), two = scratch / "hand-made-copy";
    fs::remove_all(two);
    fs::copy(one, two, fs::copy_options::recursive);
    const fs::path written =
        write_montage(scratch / "montage", ImageFormat::png, {{one, "d_c = 0.005"}, {two, ""}}, RenderOptions{});
    CHECK(written == scratch / "montage.png");
    BinSettings bin;
    bin.width_m = 0.10;
    bin.depth_m = 0.05;
    const PixelMap map = picture_map(bin, 0.01);
    const Png montage(written);
    CHECK(montage.width() == static_cast<int>(std::ceil(0.5 * map.width_px)));
    const double panel = 46.0 + 0.5 * map.height_px;  // the label band, then the picture
    CHECK(montage.height() == Approx(2.0 * panel + 16.0).margin(1.0));
    // The intact bond of the second panel, at half scale below the first panel and the second label.
    const Vec2 mid = 0.5 * map.to_px(0.5 * (kA + kB)) + Vec2{0.0, panel + 16.0 + 46.0};
    CHECK(montage.darkest_near(mid) < 150);

    const auto r = run_soilbin("montage " + (scratch / "m.png").string() + " " + one.string() + " " + two.string() +
                               " --label only-one");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains("1 labels for 2 results folders"));
}

TEST_CASE("a results folder that lacks a file is refused with its name", "[pictures][render]") {
    const fs::path dir = hand_made_results("6");
    fs::remove(dir / "bonds_final.csv");
    CHECK_THROWS_WITH(render_results(dir, RenderOptions{}), Catch::Contains("bonds_final.csv"));
}

TEST_CASE("a run saves its snapshots and pictures, and soilbin render re-creates them", "[pictures][render][cli]") {
    const fs::path out = scratch / "small-bin";
    fs::remove_all(out);
    const auto r =
        run_soilbin("run scenarios/tests/small-bin.toml --quiet --set run.duration_s=0.02 --out " + out.string());
    REQUIRE(r.exit_code == 0);
    // The default snapshots of a 0.02 s run: its start and its end (the shank moves on past it).
    CHECK(read_text((out / "snapshots" / "particles_00000ms.csv").string()) ==
          read_text((out / "particles_initial.csv").string()));
    CHECK(read_text((out / "snapshots" / "particles_00020ms.csv").string()) ==
          read_text((out / "particles_final.csv").string()));
    const std::vector<fs::path> pictures{out / "pictures" / "final.png",
                                         out / "pictures" / "strip.png",
                                         out / "pictures" / "snapshot_00000ms.png",
                                         out / "pictures" / "snapshot_00020ms.png",
                                         out / "plots" / "bonds_broken.png",
                                         out / "plots" / "tool_forces.png",
                                         out / "plots" / "kinetic_energy.png",
                                         out / "plots" / "surface_profile.png",
                                         out / "plots" / "bond_rose.png"};
    for (const fs::path& p : pictures) CHECK(fs::exists(p));
    for (const char* folder : {"pictures", "plots", "snapshots"})
        for (const auto& entry : fs::directory_iterator(out / folder))
            CHECK_THAT(entry.path().string(), !Catch::Contains(".tmp"));

    const std::string final_png = read_text((out / "pictures" / "final.png").string());
    fs::remove_all(out / "pictures");
    fs::remove_all(out / "plots");
    const auto again = run_soilbin("render " + out.string());
    REQUIRE(again.exit_code == 0);
    for (const fs::path& p : pictures) CHECK(fs::exists(p));
    CHECK(read_text((out / "pictures" / "final.png").string()) == final_png);  // the same files, the same bytes

    const auto missing = run_soilbin("render " + (scratch / "no-such-run").string());
    CHECK(missing.exit_code == 2);
    CHECK_THAT(missing.output, Catch::Contains("no such results folder"));
}
