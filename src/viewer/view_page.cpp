#include "viewer/view_page.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "observers/atomic_file.hpp"
#include "viewer/page_template.hpp"

namespace soilbin::viewer {

namespace fs = std::filesystem;

namespace {

// Text that sits inside a <script> element must not close it early.
std::string script_safe(std::string text) {
    for (std::size_t at = text.find("</"); at != std::string::npos; at = text.find("</", at + 3))
        text.replace(at, 2, "<\\/");
    return text;
}

void replace_once(std::string& page, std::string_view marker, const std::string& with) {
    const std::size_t at = page.find(marker);
    if (at == std::string::npos) throw std::logic_error("page template lacks " + std::string(marker));
    page.replace(at, marker.size(), with);
}

}  // namespace

std::string base64(std::string_view bytes) {
    static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    std::size_t k = 0;
    for (; k + 2 < bytes.size(); k += 3) {
        const unsigned v = static_cast<unsigned char>(bytes[k]) << 16 | static_cast<unsigned char>(bytes[k + 1]) << 8 |
                           static_cast<unsigned char>(bytes[k + 2]);
        for (const int shift : {18, 12, 6, 0}) out += kAlphabet[(v >> shift) & 63];
    }
    if (k < bytes.size()) {
        const bool two = k + 1 < bytes.size();
        const unsigned v =
            static_cast<unsigned char>(bytes[k]) << 16 | (two ? static_cast<unsigned char>(bytes[k + 1]) << 8 : 0u);
        out += kAlphabet[(v >> 18) & 63];
        out += kAlphabet[(v >> 12) & 63];
        out += two ? kAlphabet[(v >> 6) & 63] : '=';
        out += '=';
    }
    return out;
}

std::string view_page(const fs::path& results_dir) {
    const fs::path header_file = results_dir / "frames.json", binary_file = results_dir / "frames.bin";
    if (!fs::exists(header_file) || !fs::exists(binary_file))
        throw std::invalid_argument(results_dir.string() +
                                    ": no frames (frames.json, frames.bin); run the scenario with run.frames_every_s "
                                    "> 0, e.g. --set run.frames_every_s=0.01");
    const std::string header_text = read_whole_file(header_file);
    nlohmann::json header;
    try {
        header = nlohmann::json::parse(header_text);
    } catch (const nlohmann::json::exception& e) {
        throw std::runtime_error(header_file.string() + ": not JSON (" + e.what() + ")");
    }
    const std::string binary = read_whole_file(binary_file);
    const auto expected = header.value("/binary/total_bytes"_json_pointer, std::size_t{0});
    if (header.value("format", "") != "soilbin-frames" || binary.size() != expected)
        throw std::runtime_error(binary_file.string() + ": " + std::to_string(binary.size()) + " bytes, but " +
                                 header_file.string() + " describes " + std::to_string(expected));
    const fs::path timeseries_file = results_dir / "timeseries.csv";
    const std::string timeseries = fs::exists(timeseries_file) ? read_whole_file(timeseries_file) : std::string();

    // In reverse order of where the markers sit in the page, so that a marker
    // is always found in the template and never in text already put in.
    std::string page(kPageHtml);
    replace_once(page, "/*SOILBIN_SCRIPT*/", script_safe(std::string(kPageJs)));
    replace_once(page, "/*SOILBIN_TIMESERIES*/", script_safe(nlohmann::json(timeseries).dump()));
    replace_once(page, "/*SOILBIN_FRAMES_BIN*/", base64(binary));
    replace_once(page, "/*SOILBIN_FRAMES_JSON*/", script_safe(header_text));
    replace_once(page, "/*SOILBIN_STYLE*/", std::string(kPageCss));
    replace_once(page, "{{TITLE}}", "soilbin: " + header.value("scenario", std::string("run")));
    return page;
}

fs::path write_view_page(const fs::path& results_dir, fs::path out_file) {
    if (!fs::is_directory(results_dir)) throw std::invalid_argument(results_dir.string() + ": no such results folder");
    if (out_file.empty()) out_file = results_dir / "view.html";
    const std::string page = view_page(results_dir);
    if (out_file.has_parent_path()) fs::create_directories(out_file.parent_path());
    write_file_atomically(out_file, page);
    return out_file;
}

}  // namespace soilbin::viewer
