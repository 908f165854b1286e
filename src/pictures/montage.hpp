#pragma once
// Several runs side by side, as the paper's Figs. 13 (one scenario, several
// d_c) and 15 (several shank arrangements): the final picture of each run at
// half size, one under the other, each under its label "(a) LABEL".
#include <filesystem>
#include <string>
#include <vector>

#include "pictures/image_file.hpp"
#include "pictures/render_results.hpp"

namespace soilbin::pictures {

struct MontagePanel {
    std::filesystem::path results_dir;
    std::string label;  // empty: the results folder's name
};

// Writes `stem` + the format's extension; returns the path written.
std::filesystem::path write_montage(const std::filesystem::path& stem, ImageFormat format,
                                    const std::vector<MontagePanel>& panels, const RenderOptions& options);

}  // namespace soilbin::pictures
