#include "pictures/bond_rose.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>

#include "metrics/fabric.hpp"
#include "pictures/text.hpp"

namespace soilbin::pictures {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kPanelWidth_px = 640, kPanelHeight_px = 780, kTitleBand_px = 70;
constexpr double kText = 22.0;
const char* const kDeg = "\xc2\xb0";  // the degree sign, UTF-8

// 52012 -> "52,012": the counts run to tens of thousands.
std::string grouped(std::size_t n) {
    std::string digits = std::to_string(n), out;
    for (std::size_t k = 0; k < digits.size(); ++k) {
        if (k > 0 && (digits.size() - k) % 3 == 0) out += ',';
        out += digits[k];
    }
    return out;
}

std::string bonds_text(std::size_t n) { return grouped(n) + (n == 1 ? " bond" : " bonds"); }

// A point at `deg` counter-clockwise from +x, on the page (y down).
double page_x(double cx, double r, double deg) { return cx + r * std::cos(deg * kPi / 180.0); }
double page_y(double cy, double r, double deg) { return cy - r * std::sin(deg * kPi / 180.0); }

// The sector from a to b degrees (a < b, counter-clockwise) out to r. cairo's
// arcs turn clockwise on the page, so the sector is traced from -b to -a.
void sector(cairo_t* cr, double cx, double cy, double r, double a_deg, double b_deg) {
    cairo_move_to(cr, cx, cy);
    cairo_arc(cr, cx, cy, r, -b_deg * kPi / 180.0, -a_deg * kPi / 180.0);
    cairo_close_path(cr);
}

}  // namespace

std::vector<std::size_t> rose_counts(const std::vector<double>& directions_deg, int bins) {
    std::vector<std::size_t> counts(static_cast<std::size_t>(bins), 0);
    const double width = 180.0 / bins;
    for (const double deg : directions_deg) {
        const double folded = std::fmod(std::fmod(deg, 180.0) + 180.0, 180.0);
        const int k = static_cast<int>(std::floor(folded / width + 0.5)) % bins;  // the last half bin is bin 0's
        ++counts[static_cast<std::size_t>(std::clamp(k, 0, bins - 1))];
    }
    return counts;
}

std::vector<Rose> bond_roses(const DiscPositions& initial, const std::vector<SavedBond>& bonds) {
    using bonds::FailureMode;
    const std::tuple<FailureMode, const char*, Rgb> sets[] = {
        {FailureMode::none, "all bonds at t = 0", kInk},
        {FailureMode::tensile, "broken: tensile", mode_colour(FailureMode::tensile)},
        {FailureMode::shear_compression, "broken: shear, compression", mode_colour(FailureMode::shear_compression)},
        {FailureMode::shear_tension, "broken: shear, tension", mode_colour(FailureMode::shear_tension)}};
    std::vector<Rose> roses;
    for (const auto& [mode, label, colour] : sets) {
        std::vector<double> directions;
        for (const SavedBond& b : bonds)
            if (mode == FailureMode::none || b.mode == mode)
                directions.push_back(metrics::bond_direction_deg(initial.centre_m[b.i], initial.centre_m[b.j]));
        Rose rose;
        rose.label = label;
        rose.colour = colour;
        rose.counts = rose_counts(directions);
        rose.total = directions.size();
        roses.push_back(std::move(rose));
    }
    return roses;
}

RoseFrame rose_frame(Rect area) {
    // Room above for the label and the count, beside for the angle labels, below for the scale.
    const double radius = std::min(0.5 * area.width - 70.0, 0.5 * (area.height - 300.0));
    return {area.x + 0.5 * area.width, area.y + 150.0 + radius, radius};
}

void draw_rose(cairo_t* cr, Rect area, const Rose& rose) {
    cairo_save(cr);
    const auto [cx, cy, radius] = rose_frame(area);
    set_colour(cr, kInk);
    draw_text(cr, cx, area.y + 20.0, rose.label, kText * 1.15, Align::centre, Align::start, true);
    draw_text(cr, cx, area.y + 20.0 + 1.6 * kText, "n = " + bonds_text(rose.total), kText, Align::centre, Align::start);

    // Rings at quarters of the largest bin, spokes every 30 degrees.
    cairo_set_line_width(cr, 1.0);
    set_colour(cr, kGrid);
    for (int q = 1; q <= 4; ++q) {
        cairo_new_sub_path(cr);
        cairo_arc(cr, cx, cy, 0.25 * q * radius, 0.0, 2.0 * kPi);
    }
    for (int deg = 0; deg < 360; deg += 30) {
        cairo_move_to(cr, cx, cy);
        cairo_line_to(cr, page_x(cx, radius, deg), page_y(cy, radius, deg));
    }
    cairo_stroke(cr);
    set_colour(cr, kInk);
    for (int deg = 0; deg < 360; deg += 30)
        draw_text(cr, page_x(cx, radius + 30.0, deg), page_y(cy, radius + 30.0, deg), std::to_string(deg) + kDeg,
                  0.85 * kText, Align::centre, Align::centre);

    const std::size_t largest = rose.counts.empty() ? 0 : *std::max_element(rose.counts.begin(), rose.counts.end());
    const double width_deg = 180.0 / static_cast<double>(std::max<std::size_t>(1, rose.counts.size()));
    if (largest > 0) {
        for (std::size_t k = 0; k < rose.counts.size(); ++k) {
            if (rose.counts[k] == 0) continue;
            const double r = radius * static_cast<double>(rose.counts[k]) / static_cast<double>(largest);
            const double from = (static_cast<double>(k) - 0.5) * width_deg;
            for (const double turn : {0.0, 180.0}) sector(cr, cx, cy, r, turn + from, turn + from + width_deg);
        }
        set_colour(cr, rose.colour, 0.55);
        cairo_fill_preserve(cr);
        set_colour(cr, rose.colour);
        cairo_set_line_width(cr, 1.2);
        cairo_stroke(cr);
        // What every bin would hold if the directions were uniform.
        const double isotropic = static_cast<double>(rose.total) / static_cast<double>(rose.counts.size());
        set_colour(cr, kInk);
        cairo_set_line_width(cr, 1.5);
        const double dashes[] = {8.0, 6.0};
        cairo_set_dash(cr, dashes, 2, 0.0);
        cairo_new_sub_path(cr);
        cairo_arc(cr, cx, cy, radius * isotropic / static_cast<double>(largest), 0.0, 2.0 * kPi);
        cairo_stroke(cr);
        cairo_set_dash(cr, nullptr, 0, 0.0);
    }

    const double below = cy + radius + 62.0;
    set_colour(cr, kInk);
    if (largest > 0) {
        char bin[16];
        std::snprintf(bin, sizeof bin, "%g", width_deg);
        draw_text(cr, cx, below, "outer ring: " + bonds_text(largest) + " per " + bin + kDeg + " bin", 0.9 * kText,
                  Align::centre, Align::start);
        draw_text(cr, cx, below + 1.4 * kText, "dashed: uniform directions", 0.9 * kText, Align::centre, Align::start);
    } else {
        draw_text(cr, cx, below, "none", 0.9 * kText, Align::centre, Align::start);
    }
    cairo_restore(cr);
}

std::filesystem::path write_bond_rose(const std::filesystem::path& folder, ImageFormat format,
                                      const DiscPositions& initial, const std::vector<SavedBond>& bonds) {
    const std::vector<Rose> roses = bond_roses(initial, bonds);
    const int width = kPanelWidth_px * static_cast<int>(roses.size());
    return write_image(folder / "bond_rose", format, width, kTitleBand_px + kPanelHeight_px, [&](cairo_t* cr) {
        set_colour(cr, kInk);
        draw_text(cr, 0.5 * width, 22.0,
                  std::string("Bond orientations at t = 0: 5") + kDeg + " bins centred on 0, 5, ..., 175" + kDeg +
                      ", mirrored; each rose scaled to its largest bin",
                  kText * 1.25, Align::centre, Align::start, true);
        for (std::size_t k = 0; k < roses.size(); ++k)
            draw_rose(cr, {static_cast<double>(k) * kPanelWidth_px, kTitleBand_px, kPanelWidth_px, kPanelHeight_px},
                      roses[k]);
    });
}

}  // namespace soilbin::pictures
