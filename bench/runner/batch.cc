#include "bench/runner/batch.h"

#include "bench/runner/experiment.h"
#include "bench/runner/job_pool.h"

namespace eodbench {

int RunBatch(std::span<const PreparedScenario> scenarios,
             std::span<const ControllerRequest> requests, int jobs, TraceDetail detail,
             const std::function<void(std::size_t k, BatchRun& run)>& done) {
  const std::size_t count = scenarios.size() * requests.size();
  const int threads = JobThreads(jobs, count);
  RunJobs(count, threads, [&](std::size_t k) {
    BatchRun run;
    run.scenario = k / requests.size();
    run.controller = k % requests.size();
    const PreparedScenario& prepared = scenarios[run.scenario];
    run.plan = MakeRunPlan(prepared, requests[run.controller]);
    run.result = SimulateAndScore(prepared, *run.plan.controller, &run.metrics, detail);
    done(k, run);
  });
  return threads;
}

}  // namespace eodbench
