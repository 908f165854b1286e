#pragma once
// Where a sweep keeps each thing in its folder (the layout: run_sweep.hpp).
#include <filesystem>
#include <string>

#include "simulation/shared_bed.hpp"
#include "sweep/sweep_plan.hpp"

namespace soilbin::sweep {

inline std::filesystem::path point_dir(const std::filesystem::path& out, const Point& p) {
    return out / "points" / p.id;
}
inline std::filesystem::path point_log(const std::filesystem::path& out, const Point& p) {
    return out / "logs" / (p.id + ".log");
}
// A point is done once its folder holds its summary (renamed into place whole).
inline bool point_done(const std::filesystem::path& out, const Point& p) {
    return std::filesystem::exists(point_dir(out, p) / "summary.json");
}
// The settled bed a point starts from, shared by every point with its bed key.
inline std::string point_bed_key(const Plan& plan, const Point& p) {
    return bed_key(plan.request.scenario, plan.overrides(p));
}
inline std::filesystem::path bed_file(const std::filesystem::path& out, const std::string& key) {
    return out / "beds" / (key + ".bed");
}

}  // namespace soilbin::sweep
