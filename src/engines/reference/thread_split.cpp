#include "engines/reference/thread_split.hpp"

#include <algorithm>

namespace soilbin::reference {

void ThreadSplit::reset(std::size_t threads, std::size_t discs) {
    first_.resize(threads + 1);
    for (std::size_t t = 0; t <= threads; ++t) first_[t] = discs * t / threads;
}

void ThreadSplit::rebalance(const std::vector<double>& busy_s) {
    const std::size_t threads = this->threads();
    // Fewer discs than threads: some ranges stay empty, as reset made them.
    if (threads < 2 || busy_s.size() < threads || first_.back() < threads) return;
    double total_s = 0.0;
    for (std::size_t t = 0; t < threads; ++t) total_s += busy_s[t];
    if (!(total_s > 0.0)) return;
    // Cost per disc is taken as even within each thread's range; each inner
    // boundary goes half way to where the cost before it is its share.
    std::vector<std::size_t>& next = next_;  // kept, so that a step allocates nothing
    next = first_;
    std::size_t t = 0;
    double before_s = 0.0;  // cost of the ranges before thread t's
    for (std::size_t b = 1; b < threads; ++b) {
        const double target_s = total_s * static_cast<double>(b) / static_cast<double>(threads);
        while (t + 1 < threads && before_s + busy_s[t] < target_s) before_s += busy_s[t++];
        const double discs = static_cast<double>(first_[t + 1] - first_[t]);
        const double per_disc_s = busy_s[t] > 0.0 && discs > 0.0 ? busy_s[t] / discs : 0.0;
        const double into = per_disc_s > 0.0 ? (target_s - before_s) / per_disc_s : 0.5 * discs;
        const double wanted = static_cast<double>(first_[t]) + std::clamp(into, 0.0, discs);
        next[b] = static_cast<std::size_t>(0.5 * (static_cast<double>(first_[b]) + wanted));
    }
    // Keep every range non-empty and in order.
    for (std::size_t b = 1; b < threads; ++b)
        next[b] = std::clamp(next[b], next[b - 1] + 1, first_.back() - (threads - b));
    first_.swap(next);
}

}  // namespace soilbin::reference
