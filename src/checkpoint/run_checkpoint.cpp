#include "checkpoint/run_checkpoint.hpp"

#include <cstring>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "checkpoint/byte_archive.hpp"
#include "checkpoint/text_hash.hpp"
#include "checkpoint/world_bytes.hpp"
#include "observers/atomic_file.hpp"
#include "simulation/packing_report_json.hpp"

namespace soilbin {

namespace fs = std::filesystem;

namespace {

constexpr char kMagic[8] = {'S', 'O', 'I', 'L', 'C', 'K', 'P', 'T'};

void put_world(ByteWriter& out, const World& w) {
    put_world_state(out, w);
    put_tools_state(out, w.tools);
}

World get_world(ByteReader& in, const Scenario& scenario) {
    World w = get_world_state(in);
    w.tools = tools_at_start(scenario);
    get_tools_state(in, w.tools);
    return w;
}

void put_contacts(ByteWriter& out, const ContactHistory& h) {
    std::vector<std::int32_t> i, j;
    std::vector<double> es;
    for (const PairSpring& s : h.pairs) i.push_back(s.i), j.push_back(s.j), es.push_back(s.es_N);
    out.put(i), out.put(j), out.put(es);
    for (const auto* surfaces : {&h.walls_N, &h.tools_N}) {
        out.put(static_cast<std::uint64_t>(surfaces->size()));
        for (const std::vector<double>& springs : *surfaces) out.put(springs);
    }
}

ContactHistory get_contacts(ByteReader& in) {
    ContactHistory h;
    std::vector<std::int32_t> i, j;
    std::vector<double> es;
    in.get(i), in.get(j), in.get(es);
    if (j.size() != i.size() || es.size() != i.size())
        throw std::invalid_argument(in.source() + ": the contact springs' arrays differ in length");
    for (std::size_t k = 0; k < i.size(); ++k) h.pairs.push_back({i[k], j[k], es[k]});
    for (auto* surfaces : {&h.walls_N, &h.tools_N}) {
        surfaces->resize(in.get<std::uint64_t>());
        for (std::vector<double>& springs : *surfaces) in.get(springs);
    }
    return h;
}

// The header's fields from the file's bytes, once the magic, the format and
// the checksum (the last 8 bytes: fnv1a64 of all before) hold; `in` reads the
// bytes before the checksum and is left after the header.
CheckpointHeader get_header(const std::string& bytes, ByteReader& in, const fs::path& file) {
    if (bytes.size() < sizeof kMagic || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
        throw std::invalid_argument(file.string() + ": not a soilbin checkpoint");
    char magic[sizeof kMagic];
    in.get(magic);
    CheckpointHeader h;
    in.get(h.format);
    if (h.format != kCheckpointFormat)
        throw std::invalid_argument(file.string() + ": a checkpoint of format " + std::to_string(h.format) +
                                    "; this soilbin reads format " + std::to_string(kCheckpointFormat) +
                                    " only (run the scenario again from the start)");
    std::uint64_t checksum = 0;
    if (bytes.size() >= sizeof kMagic + sizeof h.format + sizeof checksum)
        std::memcpy(&checksum, bytes.data() + bytes.size() - sizeof checksum, sizeof checksum);
    if (bytes.size() < sizeof kMagic + sizeof h.format + sizeof checksum ||
        checksum != fnv1a64(std::string_view(bytes).substr(0, bytes.size() - sizeof checksum)))
        throw std::invalid_argument(file.string() +
                                    ": its checksum does not match its contents (a damaged or partly copied file)");
    in = ByteReader(std::string_view(bytes).substr(0, bytes.size() - sizeof checksum), file.string());
    in.get(magic);
    in.get(h.format);
    in.get(h.scenario_toml);
    in.get(h.engine);
    return h;
}

std::string read_checkpoint_bytes(const fs::path& file) {
    std::error_code ec;
    if (!fs::is_regular_file(file, ec))
        throw std::invalid_argument(file.string() +
                                    ": no checkpoint (a run writes one where run.checkpoint_every_s > 0)");
    return read_whole_file(file);
}

}  // namespace

std::string scenario_fingerprint(const std::string& resolved_toml) {
    const std::size_t first_line_end = resolved_toml.rfind('#', 0) == 0 ? resolved_toml.find('\n') : std::string::npos;
    return text_hash(first_line_end == std::string::npos ? std::string_view(resolved_toml)
                                                         : std::string_view(resolved_toml).substr(first_line_end + 1));
}

void write_checkpoint(const fs::path& file, const RunCheckpoint& c) {
    ByteWriter out;
    char magic[sizeof kMagic];
    std::memcpy(magic, kMagic, sizeof kMagic);
    out.put(magic);
    out.put(kCheckpointFormat);
    out.put(c.header.scenario_toml);
    out.put(c.header.engine);
    out.put(c.steps_done);
    out.put(nlohmann::json(c.packing).dump());
    out.put(c.settle_wall_time_s);
    put_world(out, c.start);
    put_world(out, c.now);
    put_contacts(out, c.contacts);
    out.put(c.recorders);
    out.put(fnv1a64(out.bytes()));
    write_file_atomically(file, out.bytes());
}

CheckpointHeader read_checkpoint_header(const fs::path& file) {
    const std::string bytes = read_checkpoint_bytes(file);
    ByteReader in(bytes, file.string());
    return get_header(bytes, in, file);
}

RunCheckpoint read_checkpoint(const fs::path& file, const Scenario& scenario) {
    const std::string bytes = read_checkpoint_bytes(file);
    ByteReader in(bytes, file.string());
    RunCheckpoint c;
    c.header = get_header(bytes, in, file);
    in.get(c.steps_done);
    const std::string packing = in.get<std::string>();
    try {
        c.packing = nlohmann::json::parse(packing).get<PackingReport>();
    } catch (const nlohmann::json::exception& e) {
        throw std::invalid_argument(file.string() + ": its packing report does not read: " + e.what());
    }
    in.get(c.settle_wall_time_s);
    c.start = get_world(in, scenario);
    c.now = get_world(in, scenario);
    if (c.now.discs.size() != c.start.discs.size() || c.now.bonds.size() != c.start.bonds.size())
        throw std::invalid_argument(file.string() + ": its World now and at t = 0 hold other discs or bonds");
    c.contacts = get_contacts(in);
    in.get(c.recorders);
    if (!in.at_end()) throw std::invalid_argument(file.string() + ": bytes after the checkpoint's end");
    return c;
}

}  // namespace soilbin
