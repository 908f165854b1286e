#include "simulation/shared_bed.hpp"

#include <cstdint>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "checkpoint/byte_archive.hpp"
#include "checkpoint/text_hash.hpp"
#include "checkpoint/world_bytes.hpp"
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

constexpr char kMagic[8] = {'S', 'O', 'I', 'L', 'B', 'E', 'D', '2'};  // 2: the World in world_bytes.hpp's layout

void erase_key(toml::table& root, const std::string& dotted) {
    const auto dot = dotted.find('.');
    if (dot == std::string::npos) {
        root.erase(dotted);
        return;
    }
    if (toml::table* table = root[dotted.substr(0, dot)].as_table()) table->erase(dotted.substr(dot + 1));
}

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
    const World& w = prepared.world;
    for (std::size_t b = 0; b < w.bonds.size(); ++b)
        if (!w.bonds.intact(static_cast<std::int32_t>(b)))
            throw std::logic_error("a shared bed is saved at bonding, every bond intact");
    const nlohmann::json header = {
        {"key", key}, {"settle_wall_time_s", settle_wall_time_s}, {"report", prepared.report}};
    ByteWriter out;
    char magic[sizeof kMagic];
    std::memcpy(magic, kMagic, sizeof kMagic);
    out.put(magic);
    out.put(header.dump());
    put_world_state(out, w);
    fs::create_directories(file.parent_path());
    write_file_atomically(file, out.bytes());
}

SharedBed read_shared_bed(const fs::path& file, const std::string& key, const Scenario& scenario) {
    const std::string bytes = read_whole_file(file);
    if (bytes.size() < sizeof kMagic || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
        throw std::runtime_error(file.string() + ": not a soilbin bed file");
    ByteReader in(std::string_view(bytes).substr(sizeof kMagic), file.string());
    const nlohmann::json header = nlohmann::json::parse(in.get<std::string>());
    if (header.at("key") != key)
        throw std::runtime_error(file.string() + ": a bed of another scenario (key " +
                                 header.at("key").get<std::string>() + ", this run's " + key + ")");
    SharedBed bed;
    bed.prepared.report = header.at("report").get<PackingReport>();
    bed.settle_wall_time_s = header.at("settle_wall_time_s");
    bed.prepared.world = get_world_state(in);
    bed.prepared.world.tools = tools_at_start(scenario);
    return bed;
}

}  // namespace soilbin
