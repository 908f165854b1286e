#pragma once
// Which discs each thread sweeps. The cost of a disc is uneven (the discs by
// the tools and in the cracks do more), so after each step the boundaries
// move towards where each thread would have taken the same time.
// The results do not depend on the boundaries (the kernel's sums run in one
// order whatever the split: tests/engines/reference/kernel_order_test.cpp);
// only the speed does.
#include <cstddef>
#include <vector>

namespace soilbin::reference {

class ThreadSplit {
public:
    // Thread t sweeps discs [first(t), first(t + 1)); an even split until measured.
    void reset(std::size_t threads, std::size_t discs);
    std::size_t threads() const { return first_.empty() ? 0 : first_.size() - 1; }
    std::size_t first(std::size_t thread) const { return first_[thread]; }

    // busy_s[t]: how long thread t took over its discs this step.
    void rebalance(const std::vector<double>& busy_s);

private:
    std::vector<std::size_t> first_, next_;
};

}  // namespace soilbin::reference
