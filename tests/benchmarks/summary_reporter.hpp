#pragma once
// `make bench`'s console output, then a short table: one line per benchmark
// with its median (over the repetitions) particle-steps per second and ns per
// particle-step, the scaling series' cost per step relative to its first bin
// (from the medians, and from each bin's fastest repetition where the
// benchmark reports a "min" statistic), and the speed targets: the reference
// kernel's and the Box2D hybrid's on the paper bed, and the scaling series'
// cost per disc.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace soilbin::bench {

class SummaryReporter : public benchmark::ConsoleReporter {
public:
    void ReportRuns(const std::vector<Run>& runs) override {
        ConsoleReporter::ReportRuns(runs);
        for (const Run& run : runs) {
            // With repetitions, the medians; with one, the run itself.
            const std::string name =
                run.run_name.function_name + (run.run_name.args.empty() ? "" : "/" + run.run_name.args);
            if (run.run_type == Run::RT_Aggregate && run.aggregate_name == "min" && !run.error_occurred) {
                fastest_ns_[name] = counter(run, "ns_per_particle_step");
                continue;
            }
            const bool median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
            const bool single = run.run_type == Run::RT_Iteration && run.repetitions <= 1;
            if (!(median || single) || run.error_occurred) continue;
            rows_.push_back({name, counter(run, "discs"), counter(run, "particle_steps_per_s"),
                             counter(run, "ns_per_particle_step")});
        }
    }

    void Finalize() override {
        ConsoleReporter::Finalize();
        // The repetitions ran interleaved; the table goes by name (the scaling bins in order).
        std::sort(rows_.begin(), rows_.end(), [](const Row& a, const Row& b) { return a.name < b.name; });
        std::printf("\n%-34s %9s %22s %17s %16s %16s\n", "benchmark (medians)", "discs", "M particle-steps/s",
                    "ns/particle-step", "step cost", "fastest runs");
        const Row* first_bin = nullptr;
        for (const Row& row : rows_) {
            std::string cost, fastest_cost;
            if (row.name.rfind("BM_reference_scaling", 0) == 0) {
                if (!first_bin) first_bin = &row;
                // Per step, relative to the first bin: (discs x ns per particle-step) / the same for bin 0.
                cost = ratio_text(row.discs * row.ns, first_bin->discs * first_bin->ns, row.discs / first_bin->discs);
                const auto mine = fastest_ns_.find(row.name), first = fastest_ns_.find(first_bin->name);
                if (mine != fastest_ns_.end() && first != fastest_ns_.end())
                    fastest_cost = ratio_text(row.discs * mine->second, first_bin->discs * first->second,
                                              row.discs / first_bin->discs);
            }
            std::printf("%-34s %9.0f %22.2f %17.1f %16s %16s\n", row.name.c_str(), row.discs, row.rate * 1e-6, row.ns,
                        cost.c_str(), fastest_cost.c_str());
        }
        for (const auto& [name, target] :
             {std::pair{"BM_reference_paper/threads:1", 25e6}, std::pair{"BM_reference_paper/threads:2", 50e6},
              std::pair{"BM_box2d_paper/threads:2", 2.4e6}})
            for (const Row& row : rows_)
                if (row.name == name)
                    std::printf("target %s: %.0f M particle-steps/s, measured %.2f M: %s\n", name, target * 1e-6,
                                row.rate * 1e-6, row.rate >= target ? "met" : "not met");
        // Each bin of the scaling series against the one before (4 times the
        // discs at most 4.4 times the cost per step): at most 1.1 times the
        // cost per particle-step.
        const Row* before = nullptr;
        for (const Row& row : rows_) {
            if (row.name.rfind("BM_reference_scaling", 0) != 0) continue;
            if (before) {
                const double per_disc = row.ns / before->ns;
                const auto mine = fastest_ns_.find(row.name), theirs = fastest_ns_.find(before->name);
                const double fastest = mine != fastest_ns_.end() && theirs != fastest_ns_.end() && theirs->second > 0.0
                                           ? mine->second / theirs->second
                                           : 0.0;
                std::printf(
                    "target %s against %s: at most %.1fx the cost per particle-step, measured %.2fx "
                    "(%.2fx fastest runs): %s\n",
                    row.name.c_str(), before->name.c_str(), kScalingBound, per_disc, fastest,
                    per_disc <= kScalingBound ? "met" : "not met");
            }
            before = &row;
        }
        std::fflush(stdout);
    }

private:
    static constexpr double kScalingBound = 1.1;  // the 4.4x the cost per step for 4x the discs

    static std::string ratio_text(double cost, double first_cost, double discs_ratio) {
        char text[64];
        std::snprintf(text, sizeof text, "%.2fx for %.2fx", cost / first_cost, discs_ratio);
        return text;
    }
    struct Row {
        std::string name;
        double discs, rate, ns;
    };
    static double counter(const Run& run, const char* name) {
        const auto it = run.counters.find(name);
        return it == run.counters.end() ? 0.0 : it->second.value;
    }
    std::vector<Row> rows_;
    std::map<std::string, double> fastest_ns_;  // ns per particle-step of the fastest repetition
};

}  // namespace soilbin::bench
