#include "observers/vtk_files.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "observers/atomic_file.hpp"
#include "observers/frames_file.hpp"
#include "observers/frames_reader.hpp"

namespace soilbin {

namespace fs = std::filesystem;

namespace {

// One piece of XML PolyData with its arrays appended raw: each array a
// UInt64 byte count and the bytes, in the order they are declared.
class PolyData {
public:
    explicit PolyData(std::size_t points) : points_(points) {}

    template <class T>
    void point_array(const std::string& name, int components, const std::vector<T>& values) {
        add(point_data_, name, components, values);
    }
    template <class T>
    void cell_array(const std::string& name, int components, const std::vector<T>& values) {
        add(cell_data_, name, components, values);
    }
    void points(const std::vector<float>& xyz) { add(points_xml_, "Points", 3, xyz); }
    // Cells of one kind (Verts, Lines, Polys): the point indices of each, one after another, and where each ends.
    void cells(const std::string& kind, const std::vector<std::int32_t>& connectivity,
               const std::vector<std::int32_t>& offsets) {
        std::string& xml = kind == "Verts" ? verts_ : kind == "Lines" ? lines_ : polys_;
        add(xml, "connectivity", 1, connectivity);
        add(xml, "offsets", 1, offsets);
        (kind == "Verts" ? n_verts_ : kind == "Lines" ? n_lines_ : n_polys_) = offsets.size();
    }

    std::string text() const {
        std::string out = "<?xml version=\"1.0\"?>\n";
        out += "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n";
        out += "<PolyData>\n<Piece NumberOfPoints=\"" + std::to_string(points_) + "\" NumberOfVerts=\"" +
               std::to_string(n_verts_) + "\" NumberOfLines=\"" + std::to_string(n_lines_) +
               "\" NumberOfStrips=\"0\" NumberOfPolys=\"" + std::to_string(n_polys_) + "\">\n";
        out += "<PointData>\n" + point_data_ + "</PointData>\n<CellData>\n" + cell_data_ + "</CellData>\n";
        out += "<Points>\n" + points_xml_ + "</Points>\n";
        for (const auto& [kind, xml] : {std::pair{"Verts", &verts_}, {"Lines", &lines_}, {"Polys", &polys_}})
            if (!xml->empty()) out += std::string("<") + kind + ">\n" + *xml + "</" + kind + ">\n";
        out += "</Piece>\n</PolyData>\n<AppendedData encoding=\"raw\">\n_";
        out += blob_;
        out += "\n</AppendedData>\n</VTKFile>\n";
        return out;
    }

private:
    template <class T>
    static const char* type_name() {
        if constexpr (std::is_same_v<T, float>) return "Float32";
        if constexpr (std::is_same_v<T, double>) return "Float64";
        if constexpr (std::is_same_v<T, std::int32_t>) return "Int32";
        if constexpr (std::is_same_v<T, std::uint8_t>) return "UInt8";
    }
    template <class T>
    void add(std::string& xml, const std::string& name, int components, const std::vector<T>& values) {
        xml += "<DataArray type=\"" + std::string(type_name<T>()) + "\" Name=\"" + name + "\" NumberOfComponents=\"" +
               std::to_string(components) + "\" format=\"appended\" offset=\"" + std::to_string(blob_.size()) +
               "\"/>\n";
        const std::uint64_t bytes = values.size() * sizeof(T);
        blob_.append(reinterpret_cast<const char*>(&bytes), sizeof bytes);  // x86 and ARM: little-endian
        blob_.append(reinterpret_cast<const char*>(values.data()), bytes);
    }

    std::size_t points_, n_verts_ = 0, n_lines_ = 0, n_polys_ = 0;
    std::string point_data_, cell_data_, points_xml_, verts_, lines_, polys_, blob_;
};

std::vector<float> xyz_of(const Discs& d) {
    std::vector<float> xyz;
    xyz.reserve(3 * d.size());
    for (std::size_t k = 0; k < d.size(); ++k) {
        xyz.push_back(static_cast<float>(d.x_m[k]));
        xyz.push_back(static_cast<float>(d.y_m[k]));
        xyz.push_back(0.0f);
    }
    return xyz;
}

std::string frame_name(const char* what, std::size_t index) {
    char name[64];
    std::snprintf(name, sizeof name, "%s_%05zu.vtp", what, index);
    return name;
}

std::string discs_file(const World& w, const std::vector<double>& x0, const std::vector<double>& y0) {
    const Discs& d = w.discs;
    const std::size_t n = d.size();
    std::vector<float> radius(n), velocity, spin(n), displacement;
    std::vector<std::int32_t> type(n), broken(n, 0), connectivity(n), offsets(n);
    for (std::size_t k = 0; k < n; ++k) {
        radius[k] = static_cast<float>(d.r_m[k]);
        type[k] = d.type[k];
        velocity.insert(velocity.end(),
                        {static_cast<float>(d.vx_m_per_s[k]), static_cast<float>(d.vy_m_per_s[k]), 0.0f});
        spin[k] = static_cast<float>(d.w_rad_per_s[k]);
        displacement.insert(displacement.end(),
                            {static_cast<float>(d.x_m[k] - x0[k]), static_cast<float>(d.y_m[k] - y0[k]), 0.0f});
        connectivity[k] = static_cast<std::int32_t>(k);
        offsets[k] = static_cast<std::int32_t>(k + 1);
    }
    for (std::int32_t b = 0; b < static_cast<std::int32_t>(w.bonds.size()); ++b)
        if (!w.bonds.intact(b)) ++broken[w.bonds.first(b)], ++broken[w.bonds.second(b)];
    PolyData vtp(n);
    vtp.point_array("radius_m", 1, radius);
    vtp.point_array("type", 1, type);
    vtp.point_array("velocity_m_per_s", 3, velocity);
    vtp.point_array("spin_rad_per_s", 1, spin);
    vtp.point_array("displacement_m", 3, displacement);
    vtp.point_array("broken_bonds", 1, broken);
    vtp.points(xyz_of(d));
    vtp.cells("Verts", connectivity, offsets);
    return vtp.text();
}

std::string bonds_file(const World& w) {
    const std::size_t n = w.bonds.size();
    std::vector<std::int32_t> connectivity, offsets;
    std::vector<std::uint8_t> state(n), mode(n);
    std::vector<float> failure_time(n);
    connectivity.reserve(2 * n);
    for (std::int32_t b = 0; b < static_cast<std::int32_t>(n); ++b) {
        connectivity.insert(connectivity.end(), {w.bonds.first(b), w.bonds.second(b)});
        offsets.push_back(2 * (b + 1));
        state[b] = w.bonds.intact(b) ? 0 : 1;
        mode[b] = static_cast<std::uint8_t>(w.bonds.mode(b));
        failure_time[b] = w.bonds.intact(b) ? -1.0f : static_cast<float>(w.bonds.failure_time_s(b));
    }
    PolyData vtp(w.discs.size());
    vtp.cell_array("state", 1, state);
    vtp.cell_array("failure_mode", 1, mode);
    vtp.cell_array("failure_time_s", 1, failure_time);
    vtp.points(xyz_of(w.discs));
    vtp.cells("Lines", connectivity, offsets);
    return vtp.text();
}

std::string tools_file(const World& w) {
    std::vector<float> xyz;
    std::vector<std::int32_t> connectivity, offsets, tool;
    for (std::size_t t = 0; t < w.tools.size(); ++t)
        for (const ConvexPiece& piece : w.tools[t].settings.pieces) {
            for (const Vec2 v : piece.vertices_m) {
                const Vec2 p = v + w.tools[t].offset_m;
                connectivity.push_back(static_cast<std::int32_t>(xyz.size() / 3));
                xyz.insert(xyz.end(), {static_cast<float>(p.x), static_cast<float>(p.y), 0.0f});
            }
            offsets.push_back(static_cast<std::int32_t>(connectivity.size()));
            tool.push_back(static_cast<std::int32_t>(t));
        }
    PolyData vtp(xyz.size() / 3);
    vtp.cell_array("tool", 1, tool);
    vtp.points(xyz);
    vtp.cells("Polys", connectivity, offsets);
    return vtp.text();
}

std::string collection(const char* what, const std::vector<double>& times_s) {
    std::string out = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\">\n<Collection>\n";
    for (std::size_t k = 0; k < times_s.size(); ++k) {
        char time[32];
        std::snprintf(time, sizeof time, "%.9g", times_s[k]);
        out +=
            std::string("<DataSet timestep=\"") + time + "\" part=\"0\" file=\"vtk/" + frame_name(what, k) + "\"/>\n";
    }
    return out + "</Collection>\n</VTKFile>\n";
}

}  // namespace

void write_vtk_frame(const fs::path& folder, std::size_t index, const World& world, const std::vector<double>& x0_m,
                     const std::vector<double>& y0_m) {
    fs::create_directories(folder);
    write_file_atomically(folder / frame_name("discs", index), discs_file(world, x0_m, y0_m));
    write_file_atomically(folder / frame_name("bonds", index), bonds_file(world));
    write_file_atomically(folder / frame_name("tools", index), tools_file(world));
}

VtkRecorder::VtkRecorder(const Scenario& s, const World& start, fs::path out_dir)
    : scenario_(s),
      out_dir_(std::move(out_dir)),
      wanted_(frame_count(s.run.duration_s, s.run.vtk_every_s)),
      x0_m_(start.discs.x_m),
      y0_m_(start.discs.y_m) {}

void VtkRecorder::observe(const World& world, double dt_s) {
    while (times_s_.size() < wanted_ &&
           world.time_s >= static_cast<double>(times_s_.size()) * scenario_.run.vtk_every_s - 0.5 * dt_s) {
        write_vtk_frame(out_dir_ / "vtk", times_s_.size(), world, x0_m_, y0_m_);
        times_s_.push_back(world.time_s);
    }
}

void write_vtk_collections(const fs::path& out_dir, const std::vector<double>& times_s) {
    for (const char* what : {"discs", "bonds", "tools"})
        write_file_atomically(out_dir / (std::string(what) + ".pvd"), collection(what, times_s));
}

void VtkRecorder::finish() const {
    if (!times_s_.empty()) write_vtk_collections(out_dir_, times_s_);
}

std::size_t frames_to_vtk(const fs::path& dir) {
    const FramesReader frames(dir);
    const nlohmann::json& h = frames.header();
    const std::vector<double> radii = h["disc_radii_m"].get<std::vector<double>>();
    const std::vector<std::int32_t> ends = h["bond_ends"].get<std::vector<std::int32_t>>();
    World w;
    for (std::size_t k = 0; k < frames.discs(); ++k) w.discs.add({0.0, 0.0}, radii[k], 0.0, 0);
    for (std::size_t b = 0; b < frames.bonds(); ++b) w.bonds.install(ends[2 * b], ends[2 * b + 1]);
    for (const auto& tool : h["tools"]) {
        Tool t;
        t.settings.name = tool["name"];
        for (const auto& piece : tool["pieces_m"]) {
            ConvexPiece p;
            for (const auto& v : piece) p.vertices_m.push_back({v[0].get<double>(), v[1].get<double>()});
            t.settings.pieces.push_back(p);
        }
        w.tools.push_back(t);
    }
    const std::vector<double>& times_s = frames.times_s();
    std::vector<double> x0, y0;
    for (std::size_t f = 0; f < frames.frames(); ++f) {
        const double dt_s = f > 0 ? times_s[f] - times_s[f - 1] : 0.0;
        for (std::size_t t = 0; t < w.tools.size(); ++t) w.tools[t].offset_m = frames.tool_offset_m(f, t);
        for (std::size_t k = 0; k < frames.discs(); ++k) {
            const Vec2 p = frames.position_m(f, k);
            w.discs.vx_m_per_s[k] = dt_s > 0.0 ? (p.x - w.discs.x_m[k]) / dt_s : 0.0;
            w.discs.vy_m_per_s[k] = dt_s > 0.0 ? (p.y - w.discs.y_m[k]) / dt_s : 0.0;
            w.discs.x_m[k] = p.x;
            w.discs.y_m[k] = p.y;
        }
        for (std::size_t b = 0; b < frames.bonds(); ++b) {
            const bonds::FailureMode mode = frames.bond_mode(f, b);
            if (mode != bonds::FailureMode::none && w.bonds.intact(static_cast<std::int32_t>(b)))
                w.bonds.record_failure(static_cast<std::int32_t>(b), mode, times_s[f]);
        }
        w.time_s = times_s[f];
        if (f == 0) x0 = w.discs.x_m, y0 = w.discs.y_m;
        write_vtk_frame(dir / "vtk", f, w, x0, y0);
    }
    write_vtk_collections(dir, times_s);
    return frames.frames();
}

}  // namespace soilbin
