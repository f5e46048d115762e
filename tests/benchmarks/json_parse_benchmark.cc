// Reading a 64 MiB scenario (the input size cap, kMaxInputBytes) with eodbench's JSON reader
// against nlohmann::json::parse of the same text, in one run:
//   BM_PlainParse:  nlohmann::json::parse(text), no checks: the baseline.
//   BM_StrictParse: ParseJsonText(text, file), eodbench's reader (bench/io/json_reader.h):
//                   the same DOM plus the nesting limit and the duplicate-key check.
// The text is a scenario whose reference is a table of about a million {"t": .., "q": [..]}
// rows, the shape of a long recorded reference. At the end it prints the strict parse's
// median time (goal <= 2 s) and its ratio to the plain parse's; the ratio is the figure, as
// the machine's speed changes both alike.
//
//   build/tests/json_parse_benchmark [--size_mib=N]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/io/files.h"
#include "bench/io/json_reader.h"

namespace eodbench {
namespace {

size_t g_bytes = static_cast<size_t>(kMaxInputBytes);

// A scenario of just under `bytes` bytes: a steps reference with one row per millisecond.
const std::string& ScenarioText() {
  static const std::string text = [] {
    std::string s = R"({"model": "models/eod3.xml", "duration": 1, "initial_pose": [90, 120, 90],)"
                    "\n \"reference\": {\"type\": \"steps\", \"table\": [\n";
    const std::string end = "\n]}}\n";
    char row[128];
    for (long long k = 0;; ++k) {
      const int n = std::snprintf(
          row, sizeof row, "%s{\"t\": %lld.%03lld, \"q\": [%lld.25, %lld.5, %lld.125]}",
          k == 0 ? "" : ",\n", k / 1000, k % 1000, 90 + k % 40, 120 + k % 30, 90 + k % 50);
      if (s.size() + static_cast<size_t>(n) + end.size() > g_bytes) break;
      s.append(row, static_cast<size_t>(n));
    }
    return s + end;
  }();
  return text;
}

void BM_PlainParse(benchmark::State& state) {
  const std::string& text = ScenarioText();
  for (auto _ : state) {
    nlohmann::json j = nlohmann::json::parse(text);
    benchmark::DoNotOptimize(j);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
}

void BM_StrictParse(benchmark::State& state) {
  const std::string& text = ScenarioText();
  for (auto _ : state) {
    nlohmann::json j = ParseJsonText(text, "benchmark.json");
    benchmark::DoNotOptimize(j);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
}

BENCHMARK(BM_PlainParse)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(5);
BENCHMARK(BM_StrictParse)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(5);

// Console output as usual; keeps every repetition's time per benchmark, for the medians.
class MedianReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.run_type != Run::RT_Iteration) continue;
      seconds_[run.run_name.function_name].push_back(run.GetAdjustedRealTime() / 1e3);
      cpu_seconds_[run.run_name.function_name].push_back(run.GetAdjustedCPUTime() / 1e3);
    }
    ConsoleReporter::ReportRuns(runs);
  }
  // Of wall time, or of the process's CPU time (what a machine shared with other work still
  // measures fairly: one thread, no waiting on the disk).
  double Median(const std::string& name, bool cpu = false) {
    std::vector<double>& v = (cpu ? cpu_seconds_ : seconds_)[name];
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  }

 private:
  std::map<std::string, std::vector<double>> seconds_, cpu_seconds_;
};

}  // namespace
}  // namespace eodbench

int main(int argc, char** argv) {
  // --size_mib=N (ours) is taken out before Google Benchmark sees the flags.
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strncmp(argv[i], "--size_mib=", 11) == 0) {
      eodbench::g_bytes = static_cast<size_t>(std::stod(argv[i] + 11) * (1 << 20));
    } else {
      args.push_back(argv[i]);
    }
  }
  int count = static_cast<int>(args.size());
  benchmark::Initialize(&count, args.data());
  const std::string& text = eodbench::ScenarioText();
  std::printf("scenario text: %.1f MiB\n", static_cast<double>(text.size()) / (1 << 20));
  eodbench::MedianReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const double plain = reporter.Median("BM_PlainParse");
  const double strict = reporter.Median("BM_StrictParse");
  const double plain_cpu = reporter.Median("BM_PlainParse", true);
  const double strict_cpu = reporter.Median("BM_StrictParse", true);
  if (plain > 0 && strict > 0 && plain_cpu > 0 && strict_cpu > 0) {
    std::printf(
        "ParseJsonText: %.3f s (CPU %.3f s) for %.1f MiB (goal <= 2 s at 64 MiB); "
        "nlohmann::json::parse: %.3f s (CPU %.3f s); ratio %.2f (CPU %.2f), medians of the "
        "repetitions\n",
        strict, strict_cpu, static_cast<double>(text.size()) / (1 << 20), plain, plain_cpu,
        strict / plain, strict_cpu / plain_cpu);
  }
  benchmark::Shutdown();
  return 0;
}
