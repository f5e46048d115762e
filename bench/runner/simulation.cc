#include "bench/runner/simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>
#include <utility>

#include "bench/catalog/run_guard.h"
#include "bench/io/demand.h"
#include "bench/io/files.h"
#include "bench/io/format.h"
#include "bench/plant/plant.h"
#include "bench/sensors/sensor_model.h"

namespace eodbench {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

bool AllFinite(const Vec3& v) { return v.allFinite(); }

}  // namespace

std::string_view RunStatusName(RunStatus status) {
  switch (status) {
    case RunStatus::kOk:
      return "ok";
    case RunStatus::kDiverged:
      return "diverged";
  }
  return "diverged";
}

RunResult Simulate(const Scenario& scenario, const mjModel& model, Controller& controller,
                   TraceDetail detail) {
  using Clock = std::chrono::steady_clock;
  const auto wall_start = Clock::now();
  // The run's deadline, and what a watcher is told of it (bench/catalog/run_guard.h).
  RunGuard guard(scenario.duration);

  RunResult result;
  Trace& trace = result.trace;
  Plant plant(model, scenario.payload_mass, scenario.timestep, scenario.plant);
  SensorModel sensors(scenario.sensors, scenario.control_period);

  const Vec3 q0 = scenario.initial_pose_deg / kDegPerRad;
  plant.Reset(q0);
  sensors.Reset(plant.q(), plant.qdot());

  const long long steps = scenario.PhysicsSteps();
  const int per_sample = scenario.StepsPerSample();
  const double dt = scenario.timestep;
  const size_t rows = static_cast<size_t>(steps) + 1;
  const std::span<const SignalInfo> signal_table = controller.Signals();
  for (const SignalInfo& s : signal_table) {
    trace.signal_names.push_back(s.name);
    trace.signal_units.push_back(s.unit);
  }
  const size_t n_signals = signal_table.size();
  const bool full = detail == TraceDetail::kFull;
  trace.t.reserve(rows);
  trace.qd.reserve(rows);
  trace.q.reserve(rows);
  if (full) {
    for (auto* v : {&trace.qdot, &trace.u, &trace.q_measured, &trace.qdot_measured}) {
      v->reserve(rows);
    }
    trace.sample.reserve(rows);
    trace.signals.reserve(rows * n_signals);
  }
  result.sample_t.reserve(static_cast<size_t>(steps / per_sample) + 1);
  result.sample_u.reserve(static_cast<size_t>(steps / per_sample) + 1);
  std::vector<double> signal_values(n_signals, 0.0);

  // kMetrics: the first row whose signals were not all finite, as the scan of the kept
  // signals below would find it (signals change only at control samples).
  std::optional<std::pair<double, size_t>> bad_signal;  // (t, index of the signal)

  Vec3 u_applied = Vec3::Zero();
  Measurement measurement;
  double update_ns_total = 0.0;
  long long updates = 0;

  for (long long step = 0; step <= steps; ++step) {
    // Time from the step count, not an accumulated sum, so sample instants are exact.
    const double t = static_cast<double>(step) * dt;
    const Reference reference = scenario.reference.Evaluate(t);
    const bool is_sample = step % per_sample == 0 && step < steps;
    if (is_sample) {
      measurement.t = t;
      measurement.q = sensors.Sample(plant.q(), plant.qdot(), &measurement.qdot);
      measurement.u_applied = u_applied;
      if (step == 0) {
        guard.Enter(LawPhase::kReset, t);
        controller.Reset(measurement, reference);
      }
      guard.Enter(LawPhase::kUpdate, t);
      const auto before = Clock::now();
      const Vec3 command = controller.Update(measurement, reference);
      const auto after = Clock::now();
      guard.Leave();
      // An Update that returned past the deadline ends the run here; one that never returns
      // is the watcher's (bench/runner/isolation.h).
      guard.CheckDeadline(std::chrono::duration<double>(after.time_since_epoch()).count());
      const double ns = std::chrono::duration<double, std::nano>(after - before).count();
      update_ns_total += ns;
      result.update_ns_max = std::max(result.update_ns_max, ns);
      ++updates;
      if (!AllFinite(command)) {
        result.status = RunStatus::kDiverged;
        result.failure_time = t;
        result.failure_reason = "the controller returned a non-finite voltage";
        break;
      }
      u_applied = plant.Command(command);
      result.sample_t.push_back(t);
      result.sample_u.push_back(u_applied);
      controller.ReadSignals(signal_values);
      if (!full && !bad_signal) {
        for (size_t k = 0; k < n_signals; ++k) {
          if (!std::isfinite(signal_values[k])) {
            bad_signal.emplace(t, k);
            break;
          }
        }
      }
    }

    trace.t.push_back(t);
    trace.qd.push_back(reference.q);
    trace.q.push_back(plant.q());
    if (full) {
      trace.qdot.push_back(plant.qdot());
      trace.u.push_back(u_applied);
      trace.q_measured.push_back(measurement.q);
      trace.qdot_measured.push_back(measurement.qdot);
      trace.sample.push_back(is_sample ? 1 : 0);
      trace.signals.insert(trace.signals.end(), signal_values.begin(), signal_values.end());
    }

    if (step == steps) break;
    plant.Step();
    const std::string failure = plant.FailureReason();
    if (!failure.empty()) {
      result.status = RunStatus::kDiverged;
      result.failure_time = static_cast<double>(step + 1) * dt;
      result.failure_reason = failure;
      break;
    }
  }
  // The signals of a row with no finite value would poison every output: a controller whose
  // internals overflowed is reported as diverged even if its voltage stayed finite.
  if (result.status == RunStatus::kOk && bad_signal) {
    result.status = RunStatus::kDiverged;
    result.failure_time = bad_signal->first;
    result.failure_reason =
        "controller signal " + trace.signal_names[bad_signal->second] + " became non-finite";
  }
  if (result.status == RunStatus::kOk) {
    for (size_t k = 0; k < trace.signals.size(); ++k) {
      if (!std::isfinite(trace.signals[k])) {
        result.status = RunStatus::kDiverged;
        result.failure_time = trace.t[k / std::max<size_t>(n_signals, 1)];
        result.failure_reason =
            "controller signal " + trace.signal_names[k % n_signals] + " became non-finite";
        break;
      }
    }
  }
  if (result.status != RunStatus::kOk) {
    // Keep only finite numbers in anything written out.
    for (double& s : trace.signals) {
      if (!std::isfinite(s)) s = 0.0;
    }
  }
  result.update_ns_mean = updates > 0 ? update_ns_total / static_cast<double>(updates) : 0.0;
  result.wall_seconds = std::chrono::duration<double>(Clock::now() - wall_start).count();
  return result;
}

bool Trace::HasEveryColumn() const {
  const size_t n = rows();
  return qd.size() == n && q.size() == n && qdot.size() == n && u.size() == n &&
         q_measured.size() == n && qdot_measured.size() == n && sample.size() == n &&
         signals.size() == n * signal_names.size() && signal_units.size() == signal_names.size();
}

std::string TraceSignalColumn(std::string_view law, std::string_view name, std::string_view unit) {
  std::string column(law);
  column += '.';
  column += name;
  column += '[';
  column += unit;
  column += ']';
  return column;
}

std::string TraceCsv(const Trace& trace, std::string_view law) {
  EODBENCH_DEMAND(trace.HasEveryColumn(),
                  "TraceCsv needs a TraceDetail::kFull trace; this one has " +
                      std::to_string(trace.rows()) + " rows but " + std::to_string(trace.u.size()) +
                      " voltages and " + std::to_string(trace.signals.size()) + " signal values");
  std::string out = "t,qd1,qd2,qd3,q1,q2,q3,u1,u2,u3,dq1,dq2,dq3,qm1,qm2,qm3,dqm1,dqm2,dqm3,sample";
  for (size_t s = 0; s < trace.signal_names.size(); ++s) {
    out += ',';
    out += TraceSignalColumn(law, trace.signal_names[s], trace.signal_units[s]);
  }
  out += "\n";
  out.reserve(trace.rows() * (20 + trace.signal_names.size()) * 12);
  const size_t n_signals = trace.signal_names.size();
  auto put = [&out](double x) {
    out += ',';
    out += FormatExact(x);
  };
  auto put3 = [&put](const Vec3& v, double scale) {
    for (int i = 0; i < kJoints; ++i) put(v[i] * scale);
  };
  for (size_t r = 0; r < trace.rows(); ++r) {
    out += FormatExact(trace.t[r]);
    put3(trace.qd[r], kDegPerRad);
    put3(trace.q[r], kDegPerRad);
    put3(trace.u[r], 1.0);
    put3(trace.qdot[r], kDegPerRad);
    put3(trace.q_measured[r], kDegPerRad);
    put3(trace.qdot_measured[r], kDegPerRad);
    out += trace.sample[r] ? ",1" : ",0";
    for (size_t s = 0; s < n_signals; ++s) put(trace.signals[r * n_signals + s]);
    out += '\n';
  }
  return out;
}

}  // namespace eodbench
