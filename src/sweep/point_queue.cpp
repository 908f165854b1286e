#include "sweep/point_queue.hpp"

#include <algorithm>

#include "sweep/sweep_folder.hpp"

namespace soilbin::sweep {

PointQueue::PointQueue(const Plan& plan, const SweepOptions& options)
    : options_(options), keys_(plan.points.size()), making_(plan.points.size()) {
    for (const Point& p : plan.points) {
        if (point_done(options.out_dir, p)) {
            ++done_before_;
            continue;
        }
        waiting_.push_back(p.index);
        keys_[p.index] = point_bed_key(plan, p);
    }
}

std::optional<std::size_t> PointQueue::next() {
    const auto ready = std::find_if(waiting_.begin(), waiting_.end(),
                                    [&](std::size_t index) { return !being_made_.count(keys_[index]); });
    if (ready == waiting_.end()) return std::nullopt;
    const std::size_t index = *ready;
    waiting_.erase(ready);
    if (!std::filesystem::exists(bed_file(options_.out_dir, keys_[index]))) {
        being_made_.insert(keys_[index]);
        making_[index] = keys_[index];
    }
    return index;
}

void PointQueue::finished(std::size_t index) {
    if (!making_[index].empty()) being_made_.erase(making_[index]);
    making_[index].clear();
}

}  // namespace soilbin::sweep
