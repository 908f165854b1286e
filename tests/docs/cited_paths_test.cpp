// The docs as references: every path of the repository that the README and
// the docs cite exists, and they speak of the project alone.
//
// Every path of the repository that the README and the docs cite exists: a
// reader who follows one finds the file. A citation is a path under src/,
// bonds/, tests/, scenarios/, docs/ or .ci/ (in backquotes or plain text),
// or a relative markdown link; `file.*` and `file` stand for the file with
// any extension (`src/viewer/view_page.*`, `scenarios/scaling/13k`); a
// glob (`scenarios/paper/*.toml`) for a folder that exists.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path root = SOILBIN_SOURCE_DIR;

std::string read(const fs::path& file) {
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// The path, or a file that is the path with an extension.
bool exists_as_cited(const fs::path& path) {
    std::string p = path.string();
    if (p.size() > 2 && p.compare(p.size() - 2, 2, ".*") == 0) p.resize(p.size() - 2);
    if (p.find('*') != std::string::npos) return fs::is_directory(fs::path(p).parent_path());  // a glob: its folder
    if (fs::exists(p)) return true;
    const fs::path stem(p);
    if (!fs::is_directory(stem.parent_path())) return false;
    for (const auto& entry : fs::directory_iterator(stem.parent_path()))
        if (entry.path().stem() == stem.filename()) return true;
    return false;
}

std::vector<fs::path> documents() {
    std::vector<fs::path> files{root / "README.md"};
    for (const fs::path& folder : {root / "docs", root / "docs/tutorials"})
        for (const auto& entry : fs::directory_iterator(folder))
            if (entry.path().extension() == ".md") files.push_back(entry.path());
    return files;
}

}  // namespace

TEST_CASE("every repository path the README and the docs cite exists", "[docs]") {
    const std::regex cited(R"((?:^|[^\w/.\-])((?:src|bonds|tests|scenarios|docs|\.ci)/[\w./\-]*[\w*]))");
    const std::regex link(R"(\]\(([^)#\s]+))");
    std::size_t citations = 0;
    for (const fs::path& doc : documents()) {
        const std::string text = read(doc);
        for (auto it = std::sregex_iterator(text.begin(), text.end(), cited); it != std::sregex_iterator(); ++it) {
            const std::string path = (*it)[1];
            if (path.find('<') != std::string::npos) continue;  // a pattern such as points/<id>
            ++citations;
            INFO(doc.filename().string() << " cites " << path);
            CHECK(exists_as_cited(root / path));
        }
        for (auto it = std::sregex_iterator(text.begin(), text.end(), link); it != std::sregex_iterator(); ++it) {
            const std::string target = (*it)[1];
            if (target.rfind("http", 0) == 0) continue;
            ++citations;
            INFO(doc.filename().string() << " links to " << target);
            CHECK(fs::exists(doc.parent_path() / target));
        }
    }
    CHECK(citations > 200);  // the scan reads the docs at all
}

TEST_CASE("the docs speak of the project alone: no issue numbers, sessions or closing notes", "[docs]") {
    // The history is in git; a reader of the repository has no issue tracker's numbers.
    const std::regex diary(R"(closing note|this session|\bissue #?[0-9]+|(^|[^\w&/])#[0-9]{1,3}\b)", std::regex::icase);
    for (const fs::path& doc : documents()) {
        const std::string text = read(doc);
        std::smatch found;
        const bool diary_found = std::regex_search(text, found, diary);
        INFO(doc.filename().string() << (diary_found ? ": " + found.str() : std::string()));
        CHECK_FALSE(diary_found);
    }
}
