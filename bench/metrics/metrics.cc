#include "bench/metrics/metrics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "bench/io/format.h"

namespace eodbench {
namespace {

void RequireFinite(std::span<const double> values, const char* name) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw std::invalid_argument(std::string(name) + "[" + std::to_string(i) +
                                  "] is not a finite number");
    }
  }
}

void RequireStrictlyIncreasing(std::span<const double> t, const char* name) {
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (!(t[i] > t[i - 1])) {
      throw std::invalid_argument(std::string(name) + " must be strictly increasing, but " + name +
                                  "[" + std::to_string(i) + "] = " + FormatExact(t[i]) +
                                  " follows " + name + "[" + std::to_string(i - 1) +
                                  "] = " + FormatExact(t[i - 1]));
    }
  }
}

void RequireSameSize(std::span<const double> a, const char* a_name, std::span<const double> b,
                     const char* b_name) {
  if (a.size() != b.size()) {
    throw std::invalid_argument(std::string(a_name) + " has " + std::to_string(a.size()) +
                                " samples but " + b_name + " has " + std::to_string(b.size()));
  }
}

// A joint's recorded trace as the tracking and disturbance metrics take it: t, qd and q of one
// length, at least 2 samples, finite, t strictly increasing.
void RequireTrace(std::span<const double> t, std::span<const double> qd,
                  std::span<const double> q) {
  RequireSameSize(t, "t", qd, "qd");
  RequireSameSize(t, "t", q, "q");
  if (t.size() < 2) {
    throw std::invalid_argument("expected at least 2 samples, got " + std::to_string(t.size()));
  }
  RequireFinite(t, "t");
  RequireFinite(qd, "qd");
  RequireFinite(q, "q");
  RequireStrictlyIncreasing(t, "t");
}

// Squares of large but finite inputs can overflow; a metric must never be reported as inf.
double RequireFiniteResult(double value, const char* metric) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument(std::string(metric) +
                                " overflowed: the input values are too large");
  }
  return value;
}

void Validate(const SettlingSettings& s) {
  if (!(s.reference_jump >= 0.0) || !std::isfinite(s.reference_jump)) {
    throw std::invalid_argument("reference_jump = " + FormatExact(s.reference_jump) +
                                " deg, expected a finite value >= 0");
  }
  if (!(s.min_initial_error >= 0.0) || !std::isfinite(s.min_initial_error)) {
    throw std::invalid_argument("min_initial_error = " + FormatExact(s.min_initial_error) +
                                " deg, expected a finite value >= 0");
  }
  if (!(s.band_fraction >= 0.0 && s.band_fraction < 1.0)) {
    throw std::invalid_argument("band_fraction = " + FormatExact(s.band_fraction) +
                                ", expected a value in [0, 1)");
  }
  for (const auto& [value, name] : {std::pair{s.steady_delay, "steady_delay"},
                                    {s.cycle_window, "cycle_window"},
                                    {s.paper_window, "paper_window"}}) {
    if (!(value > 0.0) || !std::isfinite(value)) {
      throw std::invalid_argument(std::string(name) + " = " + FormatExact(value) +
                                  " s, expected a finite value > 0");
    }
  }
}

// ∫ e² dt over the samples [from, to] by the trapezoidal rule (0 if from >= to).
double IntegralOfSquare(std::span<const double> t, std::span<const double> abs_e, std::size_t from,
                        std::size_t to) {
  double integral = 0.0;
  for (std::size_t i = from + 1; i <= to; ++i) {
    integral += 0.5 * (abs_e[i - 1] * abs_e[i - 1] + abs_e[i] * abs_e[i]) * (t[i] - t[i - 1]);
  }
  return integral;
}

// The first sample index in [from, to] with t >= time, or to + 1.
std::size_t FirstAtOrAfter(std::span<const double> t, std::size_t from, std::size_t to,
                           double time) {
  const auto it = std::lower_bound(t.begin() + from, t.begin() + to + 1, time);
  return static_cast<std::size_t>(it - t.begin());
}

void Validate(const ControlSettings& s) {
  if (!(s.voltage_limit > 0.0) || !std::isfinite(s.voltage_limit)) {
    throw std::invalid_argument("voltage_limit = " + FormatExact(s.voltage_limit) +
                                " V, expected a finite value > 0");
  }
  if (!(s.saturation_tolerance >= 0.0) || !std::isfinite(s.saturation_tolerance)) {
    throw std::invalid_argument("saturation_tolerance = " + FormatExact(s.saturation_tolerance) +
                                " V, expected a finite value >= 0");
  }
}

// The steady window [w, l] of a segment (w > l: empty) and the limit cycle over its last
// cycle_window seconds, on the signed error e.
void MeasureSteadyState(std::span<const double> t, std::span<const double> e,
                        std::span<const double> abs_e, std::size_t w,
                        const SettlingSettings& settings, SegmentMetrics& segment,
                        double* steady_integral, double* steady_length) {
  const std::size_t b = segment.first_sample, l = segment.last_sample;
  segment.steady_first = w;
  if (w < l && t[l] > t[w]) {
    const double integral = IntegralOfSquare(t, abs_e, w, l);
    const double length = t[l] - t[w];
    segment.steady_rmse = std::sqrt(integral / length);
    *steady_integral += integral;
    *steady_length += length;
  }
  const std::size_t from = std::max(b, FirstAtOrAfter(t, b, l, t[l] - settings.cycle_window));
  const auto [lo, hi] = std::minmax_element(e.begin() + from, e.begin() + l + 1);
  segment.limit_cycle = *hi - *lo;
}

// The first time in [b, l] at which the progress y reaches `level`, linearly interpolated
// between the samples on either side, or none.
std::optional<double> FirstCrossing(std::span<const double> t, std::span<const double> y,
                                    std::size_t b, std::size_t l, double level) {
  for (std::size_t k = b; k <= l; ++k) {
    if (y[k] < level) continue;
    if (k == b) return t[b];
    return t[k - 1] + (level - y[k - 1]) / (y[k] - y[k - 1]) * (t[k] - t[k - 1]);
  }
  return std::nullopt;
}

// Overshoot, rise and peak time of a measured segment [b, l] (metrics.h), on y = 1 − e/e_b.
void MeasureStepResponse(std::span<const double> t, std::span<const double> e,
                         SegmentMetrics& segment) {
  const std::size_t b = segment.first_sample, l = segment.last_sample;
  std::vector<double> y(l + 1, 0.0);
  for (std::size_t k = b; k <= l; ++k) y[k] = 1.0 - e[k] / e[b];
  const std::size_t peak =
      static_cast<std::size_t>(std::max_element(y.begin() + b, y.end()) - y.begin());
  segment.overshoot = 100.0 * std::max(0.0, y[peak] - 1.0);
  segment.peak_time = t[peak] - t[b];
  const std::optional<double> t90 = FirstCrossing(t, y, b, l, 0.9);
  if (t90) segment.rise_time = *t90 - *FirstCrossing(t, y, b, l, 0.1);
}

// The samples [b, l] (inclusive) of one segment: its settling and steady-state figures.
// Adds the steady window's ∫e² dt and length to the accumulators.
SegmentMetrics MeasureSegment(std::span<const double> t, std::span<const double> e,
                              std::span<const double> abs_e, std::size_t b, std::size_t l,
                              const SettlingSettings& settings, double* steady_integral,
                              double* steady_length) {
  SegmentMetrics segment;
  segment.first_sample = b;
  segment.last_sample = l;
  segment.start = t[b];
  segment.end = t[l];
  segment.e0 = abs_e[b];
  if (segment.e0 < settings.min_initial_error) {
    segment.skipped = true;
    MeasureSteadyState(t, e, abs_e, b, settings, segment, steady_integral, steady_length);
    return segment;
  }
  const double band = settings.band_fraction * segment.e0;
  MeasureStepResponse(t, e, segment);

  std::size_t first_entry = l + 1;
  for (std::size_t k = b; k <= l; ++k) {
    if (abs_e[k] <= band) {
      first_entry = k;
      break;
    }
  }
  if (first_entry <= l) {
    segment.max_error_after_band =
        *std::max_element(abs_e.begin() + first_entry, abs_e.begin() + l + 1);
  }

  // Settled from the sample after the last excursion outside the band.
  std::size_t steady_from = FirstAtOrAfter(t, b, l, t[b] + settings.steady_delay);
  if (abs_e[l] <= band) {
    std::size_t settled_from = b;
    for (std::size_t k = l + 1; k-- > b;) {
      if (abs_e[k] > band) {
        settled_from = k + 1;
        break;
      }
    }
    segment.settling_time = t[settled_from] - t[b];
    steady_from = settled_from;
  }
  MeasureSteadyState(t, e, abs_e, steady_from, settings, segment, steady_integral, steady_length);
  return segment;
}

}  // namespace

JointTrackingMetrics ComputeTrackingMetrics(int joint, std::span<const double> t,
                                            std::span<const double> qd, std::span<const double> q,
                                            const SettlingSettings& settings) {
  Validate(settings);
  RequireTrace(t, qd, q);

  const std::size_t n = t.size();
  std::vector<double> e(n), abs_e(n);
  for (std::size_t i = 0; i < n; ++i) {
    e[i] = qd[i] - q[i];
    abs_e[i] = std::abs(e[i]);
  }

  JointTrackingMetrics metrics;
  metrics.joint = joint;

  double integral_e2 = 0.0;
  double integral_abs_e = 0.0;
  for (std::size_t i = 1; i < n; ++i) {
    const double dt = t[i] - t[i - 1];
    integral_e2 += 0.5 * (abs_e[i - 1] * abs_e[i - 1] + abs_e[i] * abs_e[i]) * dt;
    integral_abs_e += 0.5 * (abs_e[i - 1] + abs_e[i]) * dt;
  }
  metrics.rmse = RequireFiniteResult(std::sqrt(integral_e2 / (t[n - 1] - t[0])), "rmse");
  metrics.iae = RequireFiniteResult(integral_abs_e, "iae");
  // The paper's apparent window: the samples up to t_0 + 10 s (a hair of tolerance, so that a
  // sample time of 10.000000000000002 s still counts).
  const std::size_t window_last =
      std::min(n - 1, FirstAtOrAfter(t, 0, n - 1, t[0] + settings.paper_window + 1e-9) - 1);
  const double window_integral = IntegralOfSquare(t, abs_e, 0, window_last);
  metrics.rmse_10s =
      RequireFiniteResult(std::sqrt(window_integral / (t[window_last] - t[0])), "rmse_10s");
  metrics.iae_paper = RequireFiniteResult(std::sqrt(window_integral), "iae_paper");

  std::vector<std::size_t> starts = {0};
  for (std::size_t i = 1; i < n; ++i) {
    if (std::abs(qd[i] - qd[i - 1]) > settings.reference_jump) starts.push_back(i);
  }

  double settling_sum = 0.0, rise_sum = 0.0, peak_sum = 0.0;
  bool every_rise = true;
  double steady_integral = 0.0, steady_length = 0.0;
  for (std::size_t s = 0; s < starts.size(); ++s) {
    const std::size_t last = s + 1 < starts.size() ? starts[s + 1] - 1 : n - 1;
    SegmentMetrics segment =
        MeasureSegment(t, e, abs_e, starts[s], last, settings, &steady_integral, &steady_length);
    metrics.limit_cycle = std::max(metrics.limit_cycle, segment.limit_cycle);
    if (!segment.skipped) {
      ++metrics.measured_segments;
      if (segment.settling_time) {
        settling_sum += *segment.settling_time;
      } else {
        ++metrics.unsettled_segments;
      }
      if (segment.max_error_after_band) {
        metrics.max_error_after_settling =
            std::max(metrics.max_error_after_settling.value_or(0.0), *segment.max_error_after_band);
      }
      metrics.overshoot = std::max(metrics.overshoot.value_or(0.0), *segment.overshoot);
      peak_sum += *segment.peak_time;
      every_rise = every_rise && segment.rise_time.has_value();
      rise_sum += segment.rise_time.value_or(0.0);
    }
    metrics.segments.push_back(segment);
  }
  if (metrics.measured_segments > 0 && metrics.unsettled_segments == 0) {
    metrics.settling_time = settling_sum / metrics.measured_segments;
  }
  if (metrics.measured_segments > 0) {
    metrics.peak_time = peak_sum / metrics.measured_segments;
    if (every_rise) metrics.rise_time = rise_sum / metrics.measured_segments;
  }
  if (steady_length > 0.0) metrics.steady_rmse = std::sqrt(steady_integral / steady_length);
  return metrics;
}

std::vector<DisturbanceMetrics> ComputeDisturbanceMetrics(int joint, std::span<const double> t,
                                                          std::span<const double> qd,
                                                          std::span<const double> q,
                                                          std::span<const Pulse> pulses,
                                                          const DisturbanceSettings& settings) {
  RequireTrace(t, qd, q);
  if (!(settings.recovery_band >= 0.0) || !std::isfinite(settings.recovery_band)) {
    throw std::invalid_argument("recovery_band = " + FormatExact(settings.recovery_band) +
                                " deg, expected a finite value >= 0");
  }
  for (std::size_t p = 0; p < pulses.size(); ++p) {
    const Pulse& pulse = pulses[p];
    if (!std::isfinite(pulse.start) || !std::isfinite(pulse.duration) || pulse.start < 0.0 ||
        pulse.duration < 0.0) {
      throw std::invalid_argument("pulse " + std::to_string(p) + " needs a finite start and " +
                                  "duration >= 0, got " + FormatExact(pulse.start) + " and " +
                                  FormatExact(pulse.duration));
    }
    if (p > 0 && pulse.start < pulses[p - 1].start) {
      throw std::invalid_argument("pulses must be sorted by start; pulse " + std::to_string(p) +
                                  " starts before pulse " + std::to_string(p - 1));
    }
  }
  const std::size_t n = t.size();
  std::vector<DisturbanceMetrics> out;
  for (std::size_t p = 0; p < pulses.size(); ++p) {
    const Pulse& pulse = pulses[p];
    if (pulse.joint != joint) continue;
    DisturbanceMetrics m;
    m.joint = joint;
    m.start = pulse.start;
    m.end = pulse.start + pulse.duration;
    m.window_end = p + 1 < pulses.size() ? pulses[p + 1].start : t[n - 1];
    const std::size_t a = FirstAtOrAfter(t, 0, n - 1, m.start);
    if (a >= n) {  // the pulse starts after the run
      out.push_back(m);
      continue;
    }
    std::size_t z = FirstAtOrAfter(t, a, n - 1, m.window_end);
    z = std::min(z, n - 1);
    for (std::size_t k = a; k <= z; ++k) {
      m.peak_deviation = std::max(m.peak_deviation, std::abs(qd[k] - q[k]));
    }
    if (std::abs(qd[z] - q[z]) <= settings.recovery_band) {
      const std::size_t from = std::min(FirstAtOrAfter(t, a, z, m.end), z);
      std::size_t recovered = from;
      for (std::size_t k = z + 1; k-- > from;) {
        if (std::abs(qd[k] - q[k]) > settings.recovery_band) {
          recovered = k + 1;
          break;
        }
      }
      m.recovery_time = std::max(0.0, t[recovered] - m.end);
    }
    out.push_back(m);
  }
  return out;
}

JointControlMetrics ComputeControlMetrics(std::span<const double> t, std::span<const double> u,
                                          double t_end, const ControlSettings& settings) {
  Validate(settings);
  RequireSameSize(t, "t", u, "u");
  if (t.empty()) throw std::invalid_argument("expected at least 1 control sample, got none");
  RequireFinite(t, "t");
  RequireFinite(u, "u");
  RequireStrictlyIncreasing(t, "t");
  if (!std::isfinite(t_end) || t_end < t.back()) {
    throw std::invalid_argument("t_end = " + FormatExact(t_end) +
                                " s, expected a finite time at or after the last control sample " +
                                FormatExact(t.back()) + " s");
  }
  const double duration = t_end - t.front();
  if (!(duration > 0.0)) {
    throw std::invalid_argument("the run lasts " + FormatExact(duration) +
                                " s (t_end − t[0]), expected a positive duration");
  }

  const std::size_t count = t.size();
  const double saturated_from = settings.voltage_limit - settings.saturation_tolerance;
  double effort = 0.0;
  double variation = 0.0;
  std::size_t saturated = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const double held_until = k + 1 < count ? t[k + 1] : t_end;
    effort += u[k] * u[k] * (held_until - t[k]);
    if (std::abs(u[k]) >= saturated_from) ++saturated;
    if (k > 0) variation += std::abs(u[k] - u[k - 1]);
  }

  JointControlMetrics metrics;
  metrics.effort = RequireFiniteResult(effort, "effort");
  metrics.saturation_fraction = static_cast<double>(saturated) / static_cast<double>(count);
  metrics.chattering = RequireFiniteResult(variation / duration, "chattering");
  return metrics;
}

}  // namespace eodbench
