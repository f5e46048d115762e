#include "bench/runner/batch.h"

#include "bench/io/demand.h"
#include "bench/runner/experiment.h"
#include "bench/runner/job_pool.h"

namespace eodbench {

int RunBatch(std::span<const PreparedScenario> scenarios,
             std::span<const ControllerRequest> requests, int jobs, TraceDetail detail,
             const std::function<void(std::size_t k, BatchRun& run)>& done) {
  const std::vector<std::vector<ControllerRequest>> each(
      scenarios.size(), std::vector<ControllerRequest>(requests.begin(), requests.end()));
  return RunBatch(scenarios, each, jobs, detail, done);
}

int RunBatch(std::span<const PreparedScenario> scenarios,
             std::span<const std::vector<ControllerRequest>> requests, int jobs, TraceDetail detail,
             const std::function<void(std::size_t k, BatchRun& run)>& done) {
  const std::size_t controllers = requests.empty() ? 0 : requests.front().size();
  EODBENCH_DEMAND(requests.size() == scenarios.size(), "one list of requests per scenario");
  for (const auto& r : requests) {
    EODBENCH_DEMAND(r.size() == controllers, "as many requests for every scenario");
  }
  const std::size_t count = scenarios.size() * controllers;
  const int threads = JobThreads(jobs, count);
  RunJobs(count, threads, [&](std::size_t k) {
    BatchRun run;
    run.scenario = k / controllers;
    run.controller = k % controllers;
    const PreparedScenario& prepared = scenarios[run.scenario];
    run.plan = MakeRunPlan(prepared, requests[run.scenario][run.controller]);
    run.result = SimulateAndScore(prepared, *run.plan.controller, &run.metrics, detail);
    done(k, run);
  });
  return threads;
}

}  // namespace eodbench
