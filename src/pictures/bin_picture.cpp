#include "pictures/bin_picture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "pictures/colours.hpp"
#include "pictures/text.hpp"

namespace soilbin::pictures {

namespace {

using bonds::FailureMode;

constexpr double kDiscAlpha = 0.55;  // displacement tints over the white page

// Sizes of text and marks scale with the picture, so that a strip panel or a
// small bin reads like the full picture of the paper's bin.
struct Sizes {
    double unit;     // 1 for a 2000 px wide picture
    double bond_px;  // line width of a bond
    double text_px;
};

Sizes sizes_for(const PixelMap& map, const DiscPositions& discs) {
    Sizes s;
    s.unit = map.width_px / 2000.0;
    double mean_r = 0.0;
    for (const double r : discs.r_m) mean_r += r;
    mean_r = discs.size() ? mean_r / static_cast<double>(discs.size()) : 0.004;
    // About a tenth of a disc's diameter, never thinner than a pixel can show.
    s.bond_px = std::max(0.9 * s.unit, 0.09 * map.length_px(2.0 * mean_r));
    s.text_px = 28.0 * s.unit;
    return s;
}

void line(cairo_t* cr, Vec2 a, Vec2 b) {
    cairo_move_to(cr, a.x, a.y);
    cairo_line_to(cr, b.x, b.y);
}

void draw_discs_by_displacement(cairo_t* cr, const PixelMap& map, const DiscPositions& now,
                                const DiscPositions& initial, double full_scale_m) {
    for (std::size_t k = 0; k < now.size(); ++k) {
        const double d = length(now.centre_m[k] - initial.centre_m[k]);
        const Vec2 c = map.to_px(now.centre_m[k]);
        // Tints, a little smaller than the disc, so that the bonds drawn over them stay readable.
        set_colour(cr, viridis(d / full_scale_m), kDiscAlpha);
        cairo_arc(cr, c.x, c.y, 0.9 * map.length_px(now.r_m[k]), 0.0, 2.0 * M_PI);
        cairo_fill(cr);
    }
}

void draw_discs_by_speed(cairo_t* cr, const PixelMap& map, const DiscPositions& now, double full_scale_m_per_s) {
    for (std::size_t k = 0; k < now.size(); ++k) {
        const Vec2 c = map.to_px(now.centre_m[k]);
        set_colour(cr, viridis(length(now.velocity_m_per_s[k]) / full_scale_m_per_s), kDiscAlpha);
        cairo_arc(cr, c.x, c.y, 0.9 * map.length_px(now.r_m[k]), 0.0, 2.0 * M_PI);
        cairo_fill(cr);
    }
}

// Each zone's outline thin, its failure plane thicker, in the tool's colour.
void draw_zones(cairo_t* cr, const PixelMap& map, const std::vector<ZoneOutline>& zones, const Sizes& s) {
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    for (std::size_t t = 0; t < zones.size(); ++t) {
        set_colour(cr, zone_colour(t));
        cairo_set_line_width(cr, 2.5 * s.unit);
        for (const auto& [a, b] : zones[t].edges_m) line(cr, map.to_px(a), map.to_px(b));
        cairo_stroke(cr);
        if (!zones[t].has_plane) continue;
        cairo_set_line_width(cr, 5.0 * s.unit);
        line(cr, map.to_px(zones[t].plane_from_m), map.to_px(zones[t].plane_to_m));
        cairo_stroke(cr);
    }
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
}

void draw_bin_outline(cairo_t* cr, const PixelMap& map, const BinSettings& bin, const Sizes& s) {
    const double half = 0.5 * bin.width_m;
    const Vec2 top_left = map.to_px({-half, map.top_m}), bottom_left = map.to_px({-half, -bin.depth_m});
    const Vec2 bottom_right = map.to_px({half, -bin.depth_m}), top_right = map.to_px({half, map.top_m});
    set_colour(cr, kWall);
    cairo_set_line_width(cr, 2.0 * s.unit);
    cairo_move_to(cr, top_left.x, top_left.y);
    cairo_line_to(cr, bottom_left.x, bottom_left.y);
    cairo_line_to(cr, bottom_right.x, bottom_right.y);
    cairo_line_to(cr, top_right.x, top_right.y);
    cairo_stroke(cr);
}

// All bonds of one kind in one path: one stroke for tens of thousands of lines.
void draw_bonds(cairo_t* cr, const PixelMap& map, const BinState& state, const std::vector<SavedBond>& bonds,
                const Sizes& s, bool colour_modes) {
    const auto& c = state.discs->centre_m;
    // At least 0.8 device pixels, so that the half-size panels of the strip keep dark lines.
    double dx = 1.0, dy = 0.0;
    cairo_user_to_device_distance(cr, &dx, &dy);
    cairo_set_line_width(cr, std::max(s.bond_px, 0.8 / std::hypot(dx, dy)));
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    if (colour_modes) {
        for (const FailureMode mode :
             {FailureMode::tensile, FailureMode::shear_compression, FailureMode::shear_tension}) {
            for (const SavedBond& b : bonds)
                if (b.mode == mode && !intact_at(b, state.time_s)) line(cr, map.to_px(c[b.i]), map.to_px(c[b.j]));
            set_colour(cr, mode_colour(mode));
            cairo_stroke(cr);
        }
    }
    for (const SavedBond& b : bonds)
        if (intact_at(b, state.time_s)) line(cr, map.to_px(c[b.i]), map.to_px(c[b.j]));
    set_colour(cr, kInk);
    cairo_stroke(cr);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
}

void draw_initial_surface(cairo_t* cr, const PixelMap& map, const BinSettings& bin, const Sizes& s) {
    const double dashes[] = {14.0 * s.unit, 9.0 * s.unit};
    cairo_set_dash(cr, dashes, 2, 0.0);
    cairo_set_line_width(cr, 2.5 * s.unit);
    set_colour(cr, kSurface);
    line(cr, map.to_px({-0.5 * bin.width_m, 0.0}), map.to_px({0.5 * bin.width_m, 0.0}));
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
}

void draw_tools(cairo_t* cr, const PixelMap& map, const Scenario& scenario, const BinState& state) {
    set_colour(cr, kTool);
    for (std::size_t t = 0; t < scenario.tools.size(); ++t) {
        const Vec2 offset = t < state.tool_offsets_m.size() ? state.tool_offsets_m[t] : Vec2{};
        for (const ConvexPiece& piece : scenario.tools[t].pieces) {
            // A sub-path per piece: the move_to keeps the pieces from joining up.
            bool first = true;
            for (const Vec2 v : piece.vertices_m) {
                const Vec2 p = map.to_px(v + offset);
                if (first)
                    cairo_move_to(cr, p.x, p.y);
                else
                    cairo_line_to(cr, p.x, p.y);
                first = false;
            }
            cairo_close_path(cr);
        }
        // Fill and a hairline of the same colour: adjacent pieces then join
        // without the seam that anti-aliasing leaves between them.
        cairo_fill_preserve(cr);
        cairo_set_line_width(cr, 1.0);
        cairo_stroke(cr);
    }
}

// Time in the top-left corner, then the legends along the top.
double draw_time(cairo_t* cr, const BinState& state, const Sizes& s) {
    char text[32];
    std::snprintf(text, sizeof text, "t = %.3f s", state.time_s);
    set_colour(cr, kInk);
    return draw_text(cr, 40.0 * s.unit, 20.0 * s.unit, text, s.text_px, Align::start, Align::start, true);
}

void draw_scale_bar(cairo_t* cr, const PixelMap& map, const BinSettings& bin, const Sizes& s) {
    const double length_m = scale_bar_length_m(bin.width_m);
    const double right = map.to_px({0.5 * bin.width_m, 0.0}).x - 20.0 * s.unit;
    const double left = right - map.length_px(length_m), y = 58.0 * s.unit, tick = 8.0 * s.unit;
    set_colour(cr, kInk);
    cairo_set_line_width(cr, 3.0 * s.unit);
    cairo_move_to(cr, left, y - tick);
    cairo_line_to(cr, left, y);
    cairo_line_to(cr, right, y);
    cairo_line_to(cr, right, y - tick);
    cairo_stroke(cr);
    char text[32];
    std::snprintf(text, sizeof text, "%g cm", length_m * 100.0);
    draw_text(cr, 0.5 * (left + right), y - tick - 4.0 * s.unit, text, 0.85 * s.text_px, Align::centre, Align::end);
}

double draw_mode_legend(cairo_t* cr, double x, const Sizes& s) {
    const double y = 20.0 * s.unit + 0.5 * s.text_px, size = 0.8 * s.text_px;
    for (const FailureMode mode : {FailureMode::tensile, FailureMode::shear_compression, FailureMode::shear_tension}) {
        set_colour(cr, mode_colour(mode));
        cairo_set_line_width(cr, 4.0 * s.unit);
        line(cr, {x, y}, {x + 36.0 * s.unit, y});
        cairo_stroke(cr);
        x += 44.0 * s.unit;
        set_colour(cr, kInk);
        std::string name(bonds::failure_mode_name(mode));
        std::replace(name.begin(), name.end(), '_', ' ');
        x += draw_text(cr, x, y, name, size, Align::start, Align::centre) + 30.0 * s.unit;
    }
    return x;
}

// A viridis colour bar from "<name> 0" to the full-scale label (with its unit).
void draw_colour_scale(cairo_t* cr, double x, const Sizes& s, const std::string& name, const std::string& full_scale) {
    const double y = 20.0 * s.unit + 0.5 * s.text_px, width = 240.0 * s.unit, height = 0.6 * s.text_px;
    const double size = 0.8 * s.text_px;
    set_colour(cr, kInk);
    x += draw_text(cr, x, y, name + " 0", size, Align::start, Align::centre) + 10.0 * s.unit;
    constexpr int kSteps = 64;
    for (int k = 0; k < kSteps; ++k) {
        set_colour(cr, viridis((k + 0.5) / kSteps), kDiscAlpha);
        cairo_rectangle(cr, x + width * k / kSteps, y - 0.5 * height, width / kSteps + 0.5, height);
        cairo_fill(cr);
    }
    set_colour(cr, kInk);
    draw_text(cr, x + width + 10.0 * s.unit, y, full_scale, size, Align::start, Align::centre);
}

std::string with_unit(double value, const char* unit) {
    char text[48];
    std::snprintf(text, sizeof text, "%g %s", value, unit);
    return text;
}

}  // namespace

double scale_bar_length_m(double bin_width_m) {
    const double target_cm = bin_width_m * 100.0 / 10.0;
    const double power = std::pow(10.0, std::floor(std::log10(target_cm)));
    double best = power;
    for (const double m : {1.0, 2.0, 5.0, 10.0})
        if (m * power <= target_cm) best = m * power;
    return best / 100.0;
}

void draw_bin_picture(cairo_t* cr, const PixelMap& map, const Scenario& scenario, const BinState& state,
                      const DiscPositions& initial, const std::vector<SavedBond>& bonds,
                      const PictureOptions& options) {
    const Sizes s = sizes_for(map, *state.discs);
    cairo_save(cr);
    set_colour(cr, kBackground);
    cairo_rectangle(cr, 0, 0, map.width_px, map.height_px);
    cairo_fill(cr);
    // Speed and displacement both fill the discs: speed wins (the CLI refuses both).
    const bool speed = options.colour_speed && state.discs->has_velocities();
    if (speed)
        draw_discs_by_speed(cr, map, *state.discs, options.speed_full_scale_m_per_s);
    else if (options.colour_displacement)
        draw_discs_by_displacement(cr, map, *state.discs, initial, options.displacement_full_scale_m);
    draw_bin_outline(cr, map, scenario.bin, s);
    draw_bonds(cr, map, state, bonds, s, options.colour_modes);
    draw_zones(cr, map, options.zones, s);
    draw_initial_surface(cr, map, scenario.bin, s);
    draw_tools(cr, map, scenario, state);
    double x = draw_time(cr, state, s) + 40.0 * s.unit + 40.0 * s.unit;
    if (options.colour_modes) x = draw_mode_legend(cr, x, s);
    if (speed)
        draw_colour_scale(cr, x, s, "speed", with_unit(options.speed_full_scale_m_per_s, "m/s"));
    else if (options.colour_displacement)
        draw_colour_scale(cr, x, s, "displacement", with_unit(options.displacement_full_scale_m * 1e3, "mm"));
    draw_scale_bar(cr, map, scenario.bin, s);
    cairo_restore(cr);
}

}  // namespace soilbin::pictures
