#include "simulation/shared_bed.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "checkpoint/text_hash.hpp"
#include "observers/atomic_file.hpp"
#include "scenario/load_scenario.hpp"
#include "simulation/packing_report_json.hpp"

namespace soilbin {

namespace fs = std::filesystem;

const std::vector<std::string> kAfterBondingKeys = {"name",
                                                    "description",
                                                    "contact.kt_N_per_m",
                                                    "contact.eta_t_Ns_per_m",
                                                    "contact.cohesion_N",
                                                    "contact.dc",
                                                    "run.duration_s",
                                                    "run.output_every_s",
                                                    "run.snapshots_s",
                                                    "run.frames_every_s",
                                                    "run.vtk_every_s",
                                                    "run.checkpoint_every_s",
                                                    "compare",
                                                    "box2d"};

namespace {

constexpr char kMagic[8] = {'S', 'O', 'I', 'L', 'B', 'E', 'D', '1'};

void erase_key(toml::table& root, const std::string& dotted) {
    const auto dot = dotted.find('.');
    if (dot == std::string::npos) {
        root.erase(dotted);
        return;
    }
    if (toml::table* table = root[dotted.substr(0, dot)].as_table()) table->erase(dotted.substr(dot + 1));
}

template <class T>
void put(std::string& out, const std::vector<T>& v) {
    out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

// Reads the next array of `n` values, or throws where the file ends first.
class Reader {
public:
    Reader(const std::string& bytes, std::size_t at, const fs::path& file) : bytes_(bytes), at_(at), file_(file) {}
    template <class T>
    void get(std::vector<T>& v, std::size_t n) {
        if (bytes_.size() - at_ < n * sizeof(T))
            throw std::runtime_error(file_.string() + ": the bed file is cut short");
        v.resize(n);
        std::memcpy(v.data(), bytes_.data() + at_, n * sizeof(T));
        at_ += n * sizeof(T);
    }

private:
    const std::string& bytes_;
    std::size_t at_;
    const fs::path& file_;
};

}  // namespace

std::string bed_key(const fs::path& scenario_file, const std::vector<std::string>& overrides) {
    toml::table table = resolved_scenario_table(scenario_file, overrides);
    for (const std::string& key : kAfterBondingKeys) erase_key(table, key);
    std::ostringstream text;
    text << table;
    std::string all = text.str();
    if (const auto file = table["packing"]["file"].value<std::string>()) all += read_whole_file(*file);
    return text_hash(all);
}

void write_shared_bed(const fs::path& file, const std::string& key, const PreparedPacking& prepared,
                      double settle_wall_time_s) {
    const PackingReport& r = prepared.report;
    const World& w = prepared.world;
    nlohmann::json header = {{"key", key},
                             {"discs", w.discs.size()},
                             {"bonds", w.bonds.size()},
                             {"settle_wall_time_s", settle_wall_time_s},
                             {"touching_pairs", w.touching_pairs},
                             {"tool_contacts", w.tool_contacts},
                             {"report", r}};
    const std::string header_text = header.dump();
    std::string out(kMagic, sizeof kMagic);
    const std::uint64_t header_bytes = header_text.size();
    out.append(reinterpret_cast<const char*>(&header_bytes), sizeof header_bytes);
    out += header_text;
    Discs discs = w.discs;  // for_each_array is not const
    discs.for_each_array([&](const auto& v) { put(out, v); });
    std::vector<std::int32_t> i(w.bonds.size()), j(w.bonds.size());
    std::vector<double> spring(w.bonds.size());
    for (std::size_t b = 0; b < w.bonds.size(); ++b) {
        const auto bond = static_cast<std::int32_t>(b);
        if (!w.bonds.intact(bond)) throw std::logic_error("a shared bed is saved at bonding, every bond intact");
        i[b] = w.bonds.first(bond), j[b] = w.bonds.second(bond), spring[b] = w.bonds.shear_spring_N(bond);
    }
    put(out, i);
    put(out, j);
    put(out, spring);
    fs::create_directories(file.parent_path());
    write_file_atomically(file, out);
}

SharedBed read_shared_bed(const fs::path& file, const std::string& key, const Scenario& scenario) {
    const std::string bytes = read_whole_file(file);
    std::uint64_t header_bytes = 0;
    if (bytes.size() < sizeof kMagic + sizeof header_bytes || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
        throw std::runtime_error(file.string() + ": not a soilbin bed file");
    std::memcpy(&header_bytes, bytes.data() + sizeof kMagic, sizeof header_bytes);
    const std::size_t header_at = sizeof kMagic + sizeof header_bytes;
    if (bytes.size() - header_at < header_bytes)
        throw std::runtime_error(file.string() + ": the bed file is cut short");
    const nlohmann::json header = nlohmann::json::parse(bytes.substr(header_at, header_bytes));
    if (header.at("key") != key)
        throw std::runtime_error(file.string() + ": a bed of another scenario (key " +
                                 header.at("key").get<std::string>() + ", this run's " + key + ")");
    SharedBed bed;
    bed.prepared.report = header.at("report").get<PackingReport>();
    bed.settle_wall_time_s = header.at("settle_wall_time_s");

    Reader in(bytes, header_at + header_bytes, file);
    const std::size_t discs = header.at("discs"), bonds = header.at("bonds");
    World& w = bed.prepared.world;
    w.discs.for_each_array([&](auto& v) { in.get(v, discs); });
    std::vector<std::int32_t> i, j;
    std::vector<double> spring;
    in.get(i, bonds);
    in.get(j, bonds);
    in.get(spring, bonds);
    for (std::size_t b = 0; b < bonds; ++b) w.bonds.install(i[b], j[b], spring[b]);
    w.tools = tools_at_start(scenario);
    w.touching_pairs = header.at("touching_pairs");
    w.tool_contacts = header.at("tool_contacts");
    return bed;
}

}  // namespace soilbin
