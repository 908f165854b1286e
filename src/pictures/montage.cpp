#include "pictures/montage.hpp"

#include <algorithm>
#include <cmath>

#include "pictures/colours.hpp"
#include "pictures/saved_run.hpp"
#include "pictures/text.hpp"

namespace soilbin::pictures {

namespace {
constexpr double kScale = 0.5;
constexpr double kLabelBand_px = 46.0, kGap_px = 16.0, kLabel_px = 26.0;

std::string panel_label(std::size_t k, const MontagePanel& p) {
    std::string name = p.label;
    if (name.empty()) name = std::filesystem::absolute(p.results_dir).lexically_normal().filename().string();
    if (name.empty()) name = p.results_dir.string();  // a path ending in '/'
    std::string label = "(";  // appended piecewise: GCC 12 warns (falsely, -Wrestrict) on "(" + std::string
    label += static_cast<char>('a' + k % 26);
    label += ") ";
    label += name;
    return label;
}
}  // namespace

std::filesystem::path write_montage(const std::filesystem::path& stem, ImageFormat format,
                                    const std::vector<MontagePanel>& panels, const RenderOptions& options) {
    std::vector<SavedRun> runs;
    for (const MontagePanel& p : panels) runs.push_back(read_saved_run(p.results_dir));
    double width = 0.0, height = 0.0;
    for (const SavedRun& run : runs) {
        width = std::max(width, kScale * run.map.width_px);
        height += kLabelBand_px + kScale * run.map.height_px + kGap_px;
    }
    return write_image(stem, format, static_cast<int>(std::ceil(width)), static_cast<int>(std::ceil(height - kGap_px)),
                       [&](cairo_t* cr) {
                           double y = 0.0;
                           for (std::size_t k = 0; k < runs.size(); ++k) {
                               set_colour(cr, kInk);
                               draw_text(cr, 12.0, y + 0.5 * kLabelBand_px, panel_label(k, panels[k]), kLabel_px,
                                         Align::start, Align::centre, true);
                               y += kLabelBand_px;
                               cairo_save(cr);
                               cairo_translate(cr, 0.0, y);
                               cairo_scale(cr, kScale, kScale);
                               const SavedRun& run = runs[k];
                               draw_bin_picture(cr, run.map, run.scenario, run.final_state().bin, run.initial,
                                                run.bonds, picture_options(options, run));
                               cairo_restore(cr);
                               y += kScale * run.map.height_px + kGap_px;
                           }
                       });
}

}  // namespace soilbin::pictures
