// Cost of a campaign's runs against MuJoCo alone on the same steps, measured in one run:
//   BM_CampaignOverBareStep: each iteration computes one run of a 200-sample exp2 campaign
//     (payload 0-15 kg grabbed in the first 5 s; pid, rcsmc, abftsmc), exactly as
//     `eodbench sweep` does (RunCampaignRow: sampling, scenario, controller, simulation,
//     metrics, the row), then steps the bare MJCF with mj_step for as many steps as the run
//     took, as mujoco-testspeed does. Whatever else the machine does slows both alike; the
//     ratio of their sums is printed at the end (goal <= 1.15).
//   BM_CampaignJobsSpeedUp: the same runs on one thread, then on two (RunJobs, as --jobs 2),
//     alternately; prints the speed-up (goal >= 1.9 on two free cores), and, since a shared
//     machine may not give two free cores, the cores the two threads actually got (process
//     CPU time / wall time) and their CPU time per run against one thread's: with no
//     contention between the workers that is 1, and the speed-up on two free cores would be
//     about 2 / it.
//
//   BM_CampaignIsolatedOverThreads: 200 runs on 2 threads, then the same 200 in 2 forked worker
//     processes (sweep --isolate), alternately; prints the ratio of their wall times and the
//     extra cost per run of the isolation.
//
//   build/tests/campaign_benchmark
#include <benchmark/benchmark.h>
#include <time.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

#include "bench/campaign/campaign.h"
#include "bench/campaign/sweep.h"
#include "bench/plant/mujoco_model.h"
#include "bench/runner/isolation.h"
#include "bench/runner/job_pool.h"
#include "bench/scenario/scenario.h"
#include "tests/benchmarks/counter_reporter.h"

namespace eodbench {
namespace {

using Clock = std::chrono::steady_clock;
const std::string kSource = EODBENCH_SOURCE_DIR;

// The 200-sample exp2 campaign, written next to nothing else in a private temporary file.
const Campaign& Exp2Campaign() {
  static const Campaign campaign = [] {
    const std::string path =
        "/tmp/eodbench-campaign-benchmark-" + std::to_string(::getpid()) + ".json";
    std::ofstream(path) << R"({"scenarios": [")" << kSource << R"(/scenarios/exp2.json"],
      "controllers": ["pid", "rcsmc", "abftsmc"], "samples": 200, "seed": 1,
      "vary": {"/payload_mass": {"uniform": [0, 15]}, "/payload_attach_at": {"uniform": [0, 5]}}})";
    Campaign c = ReadCampaign(path);
    std::remove(path.c_str());
    return c;
  }();
  return campaign;
}

// What mujoco-testspeed times: mj_step on the MJCF as compiled, from mj_resetData.
void BareSteps(const mjModel& model, mjData& data, long long steps) {
  mj_resetData(&model, &data);
  for (long long k = 0; k < steps; ++k) {
    if (k % 10 == 0) {
      for (int a = 0; a < model.nu; ++a) data.ctrl[a] = (a % 2 ? 6.0 : -4.0);
    }
    mj_step(&model, &data);
  }
}

void BM_CampaignOverBareStep(benchmark::State& state) {
  const Campaign& campaign = Exp2Campaign();
  const long long steps = ReadScenario(kSource + "/scenarios/exp2.json").PhysicsSteps();
  ModelPtr model = LoadModel(kSource + "/models/eod3.xml");
  DataPtr data = MakeData(*model);
  RunCampaignRow(campaign, 0);  // the worker's models compiled, as after a sweep's first run
  double campaign_ns = 0.0, bare_ns = 0.0;
  long long run = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    const RunRow row = RunCampaignRow(campaign, run);
    const auto t1 = Clock::now();
    BareSteps(*model, *data, steps);
    const auto t2 = Clock::now();
    benchmark::DoNotOptimize(row.metrics.data());
    campaign_ns += std::chrono::duration<double, std::nano>(t1 - t0).count();
    bare_ns += std::chrono::duration<double, std::nano>(t2 - t1).count();
    run = (run + 1) % campaign.Runs();
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["run_ms"] = campaign_ns / n * 1e-6;
  state.counters["bare_ms"] = bare_ns / n * 1e-6;
  state.counters["ratio"] = campaign_ns / bare_ns;
}
BENCHMARK(BM_CampaignOverBareStep)->Unit(benchmark::kMillisecond)->Iterations(30);

double ProcessCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void BM_CampaignJobsSpeedUp(benchmark::State& state) {
  const Campaign& campaign = Exp2Campaign();
  constexpr int kRuns = 8;
  RunJobs(2, 2, [&](size_t) { RunCampaignRow(campaign, 0); });  // both workers' models
  double one_ns = 0.0, two_ns = 0.0, one_cpu = 0.0, two_cpu = 0.0;
  long long first = 0;
  for (auto _ : state) {
    const auto job = [&](size_t k) {
      benchmark::DoNotOptimize(
          RunCampaignRow(campaign, (first + static_cast<long long>(k)) % campaign.Runs()));
    };
    const double c0 = ProcessCpuSeconds();
    const auto t0 = Clock::now();
    RunJobs(kRuns, 1, job);
    const double c1 = ProcessCpuSeconds();
    const auto t1 = Clock::now();
    RunJobs(kRuns, 2, job);
    const double c2 = ProcessCpuSeconds();
    const auto t2 = Clock::now();
    one_ns += std::chrono::duration<double, std::nano>(t1 - t0).count();
    two_ns += std::chrono::duration<double, std::nano>(t2 - t1).count();
    one_cpu += c1 - c0;
    two_cpu += c2 - c1;
    first += kRuns;
  }
  state.counters["speed_up"] = one_ns / two_ns;
  state.counters["cores_used"] = two_cpu / (two_ns * 1e-9);
  state.counters["cpu_ratio"] = two_cpu / one_cpu;
}
BENCHMARK(BM_CampaignJobsSpeedUp)->Unit(benchmark::kMillisecond)->Iterations(4);

// The cost of sweep --isolate: the same 200 runs on 2 threads (RunJobs) and in 2 worker processes
// (RunIsolatedJobs, each worker forked fresh and compiling its models, as a sweep's), alternately;
// the ratio of their wall times, and the extra milliseconds per run.
void BM_CampaignIsolatedOverThreads(benchmark::State& state) {
  const Campaign& campaign = Exp2Campaign();
  constexpr std::size_t kRuns = 200;
  RunJobs(2, 2, [&](size_t) { RunCampaignRow(campaign, 0); });  // the threads' models
  double threads_ns = 0.0, isolated_ns = 0.0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    RunJobs(kRuns, 2, [&](size_t k) {
      benchmark::DoNotOptimize(RunCampaignRow(campaign, static_cast<long long>(k)));
    });
    const auto t1 = Clock::now();
    std::size_t rows = 0;
    RunIsolatedJobs(
        kRuns, 2,
        [&](size_t k) {
          return FormatRunRow(campaign, RunCampaignRow(campaign, static_cast<long long>(k)));
        },
        [&](size_t, const IsolatedOutcome& outcome) {
          rows += outcome.kind == IsolatedOutcome::Kind::kDone ? 1 : 0;
        });
    const auto t2 = Clock::now();
    if (rows != kRuns) state.SkipWithError("a worker process did not return its row");
    threads_ns += std::chrono::duration<double, std::nano>(t1 - t0).count();
    isolated_ns += std::chrono::duration<double, std::nano>(t2 - t1).count();
  }
  const double n = static_cast<double>(state.iterations()) * kRuns;
  state.counters["isolated_ratio"] = isolated_ns / threads_ns;
  state.counters["extra_ms_per_run"] = (isolated_ns - threads_ns) / n * 1e-6;
  state.counters["thread_ms_per_run"] = threads_ns / n * 1e-6;
}
BENCHMARK(BM_CampaignIsolatedOverThreads)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace
}  // namespace eodbench

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  eodbench::CounterReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  if (reporter.has("ratio")) {
    std::printf(
        "campaign run / bare mj_step on the same steps, interleaved in one loop: %.3f "
        "(%.1f ms / %.1f ms per run; goal <= 1.15)\n",
        reporter.counter("ratio"), reporter.counter("run_ms"), reporter.counter("bare_ms"));
  }
  if (reporter.has("speed_up")) {
    std::printf(
        "campaign runs on 2 threads vs 1, alternately: speed-up %.2f (goal >= 1.9 on two "
        "free cores; this machine has %ld); the 2 threads got %.2f cores and used %.3f "
        "times 1 thread's CPU time per run\n",
        reporter.counter("speed_up"), sysconf(_SC_NPROCESSORS_ONLN), reporter.counter("cores_used"),
        reporter.counter("cpu_ratio"));
  }
  if (reporter.has("isolated_ratio")) {
    std::printf(
        "200 campaign runs in 2 worker processes (sweep --isolate) vs 2 threads, alternately: "
        "%.3f times the wall time (%+.2f ms per run on %.1f ms per run)\n",
        reporter.counter("isolated_ratio"), reporter.counter("extra_ms_per_run"),
        reporter.counter("thread_ms_per_run"));
  }
  benchmark::Shutdown();
  return 0;
}
