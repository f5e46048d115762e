#ifndef EODBENCH_BENCH_RUNNER_SIMULATION_H_
#define EODBENCH_BENCH_RUNNER_SIMULATION_H_

#include <string>
#include <string_view>
#include <vector>

#include "bench/plant/mujoco_model.h"
#include "bench/scenario/scenario.h"
#include "controllers/common/controller.h"

namespace eodbench {

// Everything a run records, one row per physics step from t = 0 to t = duration inclusive.
// SI units here (rad, rad/s, V); the CSV writer converts angles to degrees.
struct Trace {
  std::vector<double> t;                  // s
  std::vector<Vec3> qd;                   // reference, rad
  std::vector<Vec3> q;                    // true joint angles, rad
  std::vector<Vec3> qdot;                 // true joint rates, rad/s
  std::vector<Vec3> u;                    // voltage applied over [t, t + dt), V (clamped)
  std::vector<Vec3> q_measured;           // the controller's last reading, rad
  std::vector<Vec3> qdot_measured;        // the controller's last rate estimate, rad/s
  std::vector<unsigned char> sample;      // 1 where a control sample was taken at this row
  std::vector<std::string> signal_names;  // the controller's Signals(), in its order
  std::vector<std::string> signal_units;  // the unit of each, e.g. "rad/s" (SI, as the law has it)
  std::vector<double> signals;  // row-major, rows x signal_names.size(), after the last update

  size_t rows() const { return t.size(); }
  // Whether every column has a value for every row, as Simulate's TraceDetail::kFull records;
  // a kMetrics trace keeps only t, qd and q.
  bool HasEveryColumn() const;
};

// What Simulate records. kFull: every column of Trace, for the trace CSV and the figures.
// kMetrics: only what ComputeRunMetrics reads (t, qd, q, and RunResult's control samples);
// the other columns stay empty, and the signals are checked for finiteness as they are read
// instead of being kept. A campaign's runs keep a third of the bytes per step this way, and
// the status, failure and metrics are the same as with kFull (tests/bench/model_reuse_test.cc).
enum class TraceDetail { kFull, kMetrics };

// How a run ended. Text ("ok", "diverged") only at the JSON boundary: RunStatusName().
enum class RunStatus { kOk, kDiverged };

std::string_view RunStatusName(RunStatus status);

struct RunResult {
  RunStatus status = RunStatus::kOk;
  double failure_time = 0.0;  // s, when kDiverged
  std::string failure_reason;
  Trace trace;
  std::vector<double> sample_t;  // s, the time of each control sample
  std::vector<Vec3> sample_u;    // V, the clamped voltage applied from each control sample on
  double update_ns_mean = 0.0;   // wall time of Controller::Update, measured by the runner
  double update_ns_max = 0.0;
  double wall_seconds = 0.0;  // the whole simulation loop
};

// Runs one scenario with one controller (already built; Reset is called here) on a fresh
// copy of `model` with the scenario's payload and real-arm effects (Plant). `model` is
// PreparedScenario::PlantModel(): the MJCF as compiled, or with backlash BuildBacklashModel's
// (std::invalid_argument otherwise). Deterministic: the same inputs give the same
// trace bit for bit, whatever else runs in other threads (timing fields aside).
//
// The loop, with Ts = control_period and dt = timestep (Ts = k dt):
//   at t = j Ts: read the sensors, u_j = clamp(controller(t, q_meas, qdot_est, ref, u_(j-1)))
//   hold u_j for k physics steps (zero-order hold), metrics see the true state every dt.
// The trace's u is u_j, what the controller is told; the motor gets Plant::MotorVoltage().
// With backlash, q is the link's angle (what the encoder reads), as everywhere else.
// A non-finite command, a non-finite state or a MuJoCo warning that invalidates the step ends
// the run with RunStatus::kDiverged; the trace then stops at the last good row.
// The run has a wall-clock deadline (RunDeadlineSeconds, bench/catalog/run_guard.h): an Update
// that returns past it ends the run with LawFailure(kTimedOut).
RunResult Simulate(const Scenario& scenario, const mjModel& model, Controller& controller,
                   TraceDetail detail = TraceDetail::kFull);

// The trace as CSV: t,qd1,qd2,qd3,q1,q2,q3,u1,u2,u3,dq1,dq2,dq3,qm1,qm2,qm3,dqm1,dqm2,dqm3,
// sample, then one column per signal of the controller of law `law`, named
// TraceSignalColumn(law, name, unit), e.g. `abftsmc.s1[rad/s]`, with its value in the law's own
// (SI) unit. Degrees and deg/s for angles and rates, volts; docs/formats.md describes every
// column. Numbers are written in shortest round-trip form, so equal runs give equal bytes.
// `trace` is a TraceDetail::kFull one (HasEveryColumn); anything else is a bug, and aborts
// (EODBENCH_DEMAND).
std::string TraceCsv(const Trace& trace, std::string_view law);

// The trace column of signal `name` of law `law`: "<law>.<name>[<unit>]".
std::string TraceSignalColumn(std::string_view law, std::string_view name, std::string_view unit);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_RUNNER_SIMULATION_H_
