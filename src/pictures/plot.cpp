#include "pictures/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <tuple>

#include "pictures/text.hpp"

namespace soilbin::pictures {

double nice_step(double lo, double hi, int max_ticks) {
    const double span = hi - lo;
    if (!(span > 0.0) || !std::isfinite(span)) return 1.0;
    double power = std::pow(10.0, std::floor(std::log10(span / max_ticks)));
    for (;; power *= 10.0) {
        for (const double m : {1.0, 2.0, 5.0}) {
            const double step = m * power;
            const double first = std::ceil(lo / step - 1e-9), last = std::floor(hi / step + 1e-9);
            if (last - first + 1.0 <= max_ticks) return step;
        }
    }
}

std::vector<double> nice_ticks(double lo, double hi, int max_ticks) {
    const double step = nice_step(lo, hi, max_ticks);
    std::vector<double> ticks;
    const double first = std::ceil(lo / step - 1e-9), last = std::floor(hi / step + 1e-9);
    for (double k = first; k <= last; k += 1.0) ticks.push_back(k * step == 0.0 ? 0.0 : k * step);
    return ticks;
}

std::string tick_label(double value, double step) {
    const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
    char text[64];
    if (std::abs(value) < 0.5 * step) value = 0.0;  // no "-0.0"
    if (decimals > 6 || std::abs(value) >= 1e7)
        std::snprintf(text, sizeof text, "%.3g", value);
    else
        std::snprintf(text, sizeof text, "%.*f", decimals, value);
    return text;
}

namespace {

constexpr double kText = 22.0;  // px, tick labels; titles a little larger

std::pair<double, double> data_range(const std::vector<Series>& series, bool use_x) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const Series& s : series)
        for (const double v : use_x ? s.x : s.y)
            if (std::isfinite(v)) {
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
    if (!std::isfinite(lo)) return {0.0, 1.0};
    if (hi - lo <= 1e-12 * std::max(1.0, std::abs(hi))) {
        const double pad = std::max(1.0, std::abs(hi)) * 0.5;  // a flat line sits mid-plot
        return {lo - pad, hi + pad};
    }
    return {lo, hi};
}

struct Frame {
    Rect inner;
    double x_lo, x_hi, y_lo, y_hi;
    double px(double x) const { return inner.x + (x - x_lo) / (x_hi - x_lo) * inner.width; }
    double py(double y) const { return inner.y + inner.height - (y - y_lo) / (y_hi - y_lo) * inner.height; }
};

void draw_axes(cairo_t* cr, const Frame& f, const PlotSpec& plot) {
    const std::vector<double> xt = nice_ticks(f.x_lo, f.x_hi), yt = nice_ticks(f.y_lo, f.y_hi);
    const double xs = nice_step(f.x_lo, f.x_hi), ys = nice_step(f.y_lo, f.y_hi);
    cairo_set_line_width(cr, 1.0);
    set_colour(cr, kGrid);
    for (const double x : xt) {
        cairo_move_to(cr, std::round(f.px(x)) + 0.5, f.inner.y);
        cairo_line_to(cr, std::round(f.px(x)) + 0.5, f.inner.y + f.inner.height);
    }
    for (const double y : yt) {
        cairo_move_to(cr, f.inner.x, std::round(f.py(y)) + 0.5);
        cairo_line_to(cr, f.inner.x + f.inner.width, std::round(f.py(y)) + 0.5);
    }
    cairo_stroke(cr);
    set_colour(cr, kInk);
    cairo_set_line_width(cr, 1.5);
    cairo_rectangle(cr, f.inner.x, f.inner.y, f.inner.width, f.inner.height);
    cairo_stroke(cr);
    const double bottom = f.inner.y + f.inner.height, tick = 7.0;
    for (const double x : xt) {
        cairo_move_to(cr, f.px(x), bottom);
        cairo_line_to(cr, f.px(x), bottom + tick);
        cairo_stroke(cr);
        draw_text(cr, f.px(x), bottom + tick + 4.0, tick_label(x, xs), kText, Align::centre, Align::start);
    }
    double widest = 0.0;
    for (const double y : yt) {
        cairo_move_to(cr, f.inner.x - tick, f.py(y));
        cairo_line_to(cr, f.inner.x, f.py(y));
        cairo_stroke(cr);
        widest = std::max(widest, draw_text(cr, f.inner.x - tick - 5.0, f.py(y), tick_label(y, ys), kText, Align::end,
                                            Align::centre));
    }
    draw_text(cr, f.inner.x + 0.5 * f.inner.width, bottom + tick + 10.0 + 1.2 * kText, plot.x_label, kText * 1.1,
              Align::centre, Align::start);
    // The y label reads upwards along the axis.
    cairo_save(cr);
    cairo_translate(cr, f.inner.x - tick - 16.0 - widest, f.inner.y + 0.5 * f.inner.height);
    cairo_rotate(cr, -M_PI / 2.0);
    draw_text(cr, 0.0, 0.0, plot.y_label, kText * 1.1, Align::centre, Align::end);
    cairo_restore(cr);
    draw_text(cr, f.inner.x + 0.5 * f.inner.width, f.inner.y - 12.0, plot.title, kText * 1.25, Align::centre,
              Align::end, true);
}

void draw_series(cairo_t* cr, const Frame& f, const Series& s) {
    cairo_save(cr);
    cairo_rectangle(cr, f.inner.x, f.inner.y, f.inner.width, f.inner.height);
    cairo_clip(cr);
    set_colour(cr, s.colour);
    cairo_set_line_width(cr, s.width_px);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    if (s.dashed) {
        const double dashes[] = {10.0, 6.0};
        cairo_set_dash(cr, dashes, 2, 0.0);
    }
    bool pen_down = false;
    for (std::size_t k = 0; k < std::min(s.x.size(), s.y.size()); ++k) {
        if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) {
            pen_down = false;
            continue;
        }
        if (pen_down)
            cairo_line_to(cr, f.px(s.x[k]), f.py(s.y[k]));
        else
            cairo_move_to(cr, f.px(s.x[k]), f.py(s.y[k]));
        pen_down = true;
    }
    cairo_stroke(cr);
    cairo_restore(cr);
}

void draw_legend(cairo_t* cr, const Frame& f, const std::vector<Series>& series, LegendPlace place) {
    std::vector<const Series*> named;
    double widest = 0.0;
    for (const Series& s : series)
        if (!s.name.empty()) {
            named.push_back(&s);
            widest = std::max(widest, text_width(cr, s.name, kText));
        }
    if (named.empty()) return;
    const double row = 1.4 * kText, pad = 10.0, swatch = 36.0;
    const double width = pad + swatch + 10.0 + widest + pad, height = pad + row * named.size() + pad - 0.4 * kText;
    const double left = f.inner.x + 12.0, right = f.inner.x + f.inner.width - width - 12.0;
    const double top = f.inner.y + 12.0, bottom = f.inner.y + f.inner.height - height - 12.0;
    double x = right, y = top;
    switch (place) {
        case LegendPlace::top_right: break;
        case LegendPlace::top_left: x = left; break;
        case LegendPlace::bottom_right: y = bottom; break;
        case LegendPlace::bottom_centre:
            x = f.inner.x + 0.5 * (f.inner.width - width);
            y = bottom;
            break;
    }
    set_colour(cr, kBackground, 0.88);
    cairo_rectangle(cr, x, y, width, height);
    cairo_fill_preserve(cr);
    set_colour(cr, kGrid);
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
    for (std::size_t k = 0; k < named.size(); ++k) {
        const double cy = y + pad + row * k + 0.5 * kText;
        set_colour(cr, named[k]->colour);
        cairo_set_line_width(cr, std::max(2.5, named[k]->width_px));
        if (named[k]->dashed) {
            const double dashes[] = {10.0, 6.0};
            cairo_set_dash(cr, dashes, 2, 0.0);
        }
        cairo_move_to(cr, x + pad, cy);
        cairo_line_to(cr, x + pad + swatch, cy);
        cairo_stroke(cr);
        cairo_set_dash(cr, nullptr, 0, 0.0);
        set_colour(cr, kInk);
        draw_text(cr, x + pad + swatch + 10.0, cy, named[k]->name, kText, Align::start, Align::centre);
    }
}

}  // namespace

void draw_plot(cairo_t* cr, Rect area, const PlotSpec& plot) {
    cairo_save(cr);
    Frame f;
    f.inner = {area.x + 130.0, area.y + 60.0, area.width - 130.0 - 40.0, area.height - 60.0 - 95.0};
    std::tie(f.x_lo, f.x_hi) = plot.x_range.value_or(data_range(plot.series, true));
    if (plot.y_range) {
        std::tie(f.y_lo, f.y_hi) = *plot.y_range;
    } else {
        auto [lo, hi] = data_range(plot.series, false);
        if (plot.y_includes_zero) {
            lo = std::min(lo, 0.0);
            hi = std::max(hi, 0.0);
        }
        // Widen to whole ticks, with a little air above the highest curve for the legend.
        const double step = nice_step(lo, hi);
        f.y_lo = std::floor(lo / step + 1e-9) * step;
        f.y_hi = std::ceil(hi / step - 1e-9) * step;
        if (f.y_hi <= f.y_lo) f.y_hi = f.y_lo + step;
    }
    draw_axes(cr, f, plot);
    for (const Series& s : plot.series) draw_series(cr, f, s);
    draw_legend(cr, f, plot.series, plot.legend);
    cairo_restore(cr);
}

}  // namespace soilbin::pictures
