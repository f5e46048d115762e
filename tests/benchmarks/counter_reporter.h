#ifndef EODBENCH_TESTS_BENCHMARKS_COUNTER_REPORTER_H_
#define EODBENCH_TESTS_BENCHMARKS_COUNTER_REPORTER_H_

#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

namespace eodbench {

// Google Benchmark's console output as usual, and every iteration run's user counters kept by
// name (the last run's value), for the ratio a benchmark prints after its runs.
class CounterReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.run_type != Run::RT_Iteration) continue;
      for (const auto& [name, counter] : run.counters) counters_[name] = counter.value;
    }
    ConsoleReporter::ReportRuns(runs);
  }
  bool has(const std::string& name) const { return counters_.count(name) > 0; }
  double counter(const std::string& name) const { return counters_.at(name); }

 private:
  std::map<std::string, double> counters_;
};

}  // namespace eodbench

#endif  // EODBENCH_TESTS_BENCHMARKS_COUNTER_REPORTER_H_
