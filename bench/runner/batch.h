#ifndef EODBENCH_BENCH_RUNNER_BATCH_H_
#define EODBENCH_BENCH_RUNNER_BATCH_H_

#include <cstddef>
#include <functional>
#include <span>
#include <vector>

#include "bench/metrics/metrics.h"
#include "bench/runner/prepared_scenario.h"
#include "bench/runner/run_plan.h"
#include "bench/runner/simulation.h"

namespace eodbench {

// One finished run of a batch: the cell's indices, its plan, its result and its metrics.
struct BatchRun {
  std::size_t scenario = 0;
  std::size_t controller = 0;
  RunPlan plan{};
  RunResult result{};
  std::vector<JointMetrics> metrics{};
};

// The grid every comparison runs: each scenario with each controller request, run k being
// scenario k / requests.size() with request k % requests.size(). Each run is planned
// (MakeRunPlan), simulated at `detail` and scored, on JobThreads(jobs, count) threads; `done`
// is called from the worker with run k as soon as it ends (keep what you need: the trace goes
// with the run). The runs are independent, so results do not depend on `jobs`. Returns the
// number of threads used. The first exception of a run is rethrown once all have stopped.
int RunBatch(std::span<const PreparedScenario> scenarios,
             std::span<const ControllerRequest> requests, int jobs, TraceDetail detail,
             const std::function<void(std::size_t k, BatchRun& run)>& done);

// The same with requests of their own per scenario: scenario s runs requests[s] (each of the
// same length), e.g. the tables' sections, each with its own parameter files.
int RunBatch(std::span<const PreparedScenario> scenarios,
             std::span<const std::vector<ControllerRequest>> requests, int jobs, TraceDetail detail,
             const std::function<void(std::size_t k, BatchRun& run)>& done);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_RUNNER_BATCH_H_
