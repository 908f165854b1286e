#pragma once
// The points of a sweep still to run, dealt in order to whoever runs them
// (this machine's processes, or MPI ranks), so that no two settle the same
// bed: a point whose shared bed is being settled by another waits for it.
#include <cstddef>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "sweep/run_sweep.hpp"

namespace soilbin::sweep {

class PointQueue {
public:
    // Every point of the plan that is not done yet in the sweep's folder.
    PointQueue(const Plan& plan, const SweepOptions& options);

    // The next point that may start now, taken off the queue; none where the
    // queue is empty or every point left waits for a bed being settled.
    std::optional<std::size_t> next();
    // A point taken by next() has ended (well or not): its bed, if it was
    // settling one, is no longer being made.
    void finished(std::size_t index);

    bool empty() const { return waiting_.empty(); }
    std::size_t waiting() const { return waiting_.size(); }
    std::size_t done_before() const { return done_before_; }

private:
    const SweepOptions& options_;
    std::vector<std::size_t> waiting_;
    std::vector<std::string> keys_;    // each point's bed key
    std::vector<std::string> making_;  // the bed key a started point settles, or ""
    std::set<std::string> being_made_;
    std::size_t done_before_ = 0;
};

}  // namespace soilbin::sweep
