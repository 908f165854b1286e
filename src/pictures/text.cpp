#include "pictures/text.hpp"

namespace soilbin::pictures {

namespace {
void select_font(cairo_t* cr, double size_px, bool bold) {
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, size_px);
}

double shift(Align a, double extent) {
    switch (a) {
        case Align::start: return 0.0;
        case Align::centre: return -0.5 * extent;
        case Align::end: return -extent;
    }
    return 0.0;
}
}  // namespace

double text_width(cairo_t* cr, const std::string& text, double size_px, bool bold) {
    select_font(cr, size_px, bold);
    cairo_text_extents_t e;
    cairo_text_extents(cr, text.c_str(), &e);
    return e.x_advance;
}

double draw_text(cairo_t* cr, double x, double y, const std::string& text, double size_px, Align horizontal,
                 Align vertical, bool bold) {
    select_font(cr, size_px, bold);
    cairo_text_extents_t e;
    cairo_text_extents(cr, text.c_str(), &e);
    cairo_font_extents_t f;
    cairo_font_extents(cr, &f);
    // Vertical placement by the font's ascent, not the glyphs', so that labels
    // of one row share a baseline whatever letters they hold.
    const double height = f.ascent;
    cairo_move_to(cr, x + shift(horizontal, e.x_advance), y + height + shift(vertical, height));
    cairo_show_text(cr, text.c_str());
    cairo_new_path(cr);
    return e.x_advance;
}

}  // namespace soilbin::pictures
