#include "bench/identify/settling_readings.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <stdexcept>

#include "bench/io/demand.h"
#include "bench/io/format.h"
#include "bench/metrics/metrics.h"

namespace eodbench {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

void RequireFinite(std::span<const double> values, const char* name) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw std::invalid_argument(std::string(name) + "[" + std::to_string(i) +
                                  "] = " + FormatExact(values[i]) + ", expected a finite value");
    }
  }
}

void RequireTime(std::span<const double> t, std::size_t at_least) {
  if (t.size() < at_least) {
    throw std::invalid_argument(std::to_string(t.size()) + " samples, expected at least " +
                                std::to_string(at_least));
  }
  RequireFinite(t, "t");
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (!(t[i] > t[i - 1])) {
      throw std::invalid_argument("t[" + std::to_string(i) + "] = " + FormatExact(t[i]) +
                                  " follows t[" + std::to_string(i - 1) +
                                  "] = " + FormatExact(t[i - 1]) + ", expected later");
    }
  }
}

void RequireSameSize(std::span<const double> t, std::span<const double> values, const char* name) {
  if (values.size() != t.size()) {
    throw std::invalid_argument(std::string(name) + " has " + std::to_string(values.size()) +
                                " samples and t " + std::to_string(t.size()) +
                                ", expected as many");
  }
  RequireFinite(values, name);
}

double Band(SettlingReading reading, double e0, double qd) {
  const double fraction = SettlingSettings{}.band_fraction;
  return reading == SettlingReading::kReferenceBand ? fraction * std::abs(qd)
                                                    : fraction * std::abs(e0);
}

// ∫ (a + (b − a) x)² dx over an interval of length h, a and b the values at its ends.
double IntegralOfSquareOfLinear(double a, double b, double h) {
  return h * (a * a + a * b + b * b) / 3.0;
}

}  // namespace

std::string_view SettlingReadingKey(SettlingReading reading) {
  switch (reading) {
    case SettlingReading::kStays:
      return "stays";
    case SettlingReading::kFirstEntry:
      return "first_entry";
    case SettlingReading::kReferenceBand:
      return "reference_band";
  }
  return "";
}

std::string_view SettlingReadingDescription(SettlingReading reading) {
  switch (reading) {
    case SettlingReading::kStays:
      return "last entry into 2.5 % of |e(0)|, in the band to the end of the run";
    case SettlingReading::kFirstEntry:
      return "first entry into 2.5 % of |e(0)|";
    case SettlingReading::kReferenceBand:
      return "last entry into 2.5 % of |qd(t)| at each instant, in the band to the end of the run";
  }
  return "";
}

std::optional<double> SettlingUnder(SettlingReading reading, std::span<const double> t,
                                    std::span<const double> qd_deg, std::span<const double> q_deg) {
  RequireTime(t, 1);
  RequireSameSize(t, qd_deg, "qd");
  RequireSameSize(t, q_deg, "q");
  const std::size_t n = t.size();
  const double e0 = qd_deg[0] - q_deg[0];
  const auto in_band = [&](std::size_t i) {
    return std::abs(qd_deg[i] - q_deg[i]) <= Band(reading, e0, qd_deg[i]);
  };
  if (reading == SettlingReading::kFirstEntry) {
    for (std::size_t i = 0; i < n; ++i) {
      if (in_band(i)) return t[i] - t[0];
    }
    return std::nullopt;
  }
  if (!in_band(n - 1)) return std::nullopt;
  std::size_t settled_from = 0;  // the sample after the last one outside the band
  for (std::size_t k = n; k-- > 0;) {
    if (!in_band(k)) {
      settled_from = k + 1;
      break;
    }
  }
  return t[settled_from] - t[0];
}

double SlewRmseCap(SettlingReading reading, double settling_time, std::span<const double> t,
                   std::span<const double> qd_deg, double e0_deg, double slew_deg_s,
                   double window_s) {
  RequireTime(t, 2);
  RequireSameSize(t, qd_deg, "qd");
  if (!std::isfinite(e0_deg)) {
    throw std::invalid_argument("e0 = " + FormatExact(e0_deg) + " deg, expected a finite value");
  }
  if (!(slew_deg_s > 0.0) || !std::isfinite(slew_deg_s)) {
    throw std::invalid_argument("slew = " + FormatExact(slew_deg_s) +
                                " deg/s, expected a finite value > 0");
  }
  if (!(window_s > 0.0) || !std::isfinite(window_s)) {
    throw std::invalid_argument("window = " + FormatExact(window_s) +
                                " s, expected a finite value > 0");
  }
  const double run = t.back() - t.front();
  if (!(settling_time >= 0.0 && settling_time <= run)) {
    throw std::invalid_argument("settling time = " + FormatExact(settling_time) +
                                " s, expected a value in [0, " + FormatExact(run) +
                                "] s, the samples' span");
  }
  if (reading == SettlingReading::kFirstEntry) return std::numeric_limits<double>::infinity();

  // The nodes: every sample, with the settling instant inserted between two of them if it falls
  // there; s[k] = ∫_{t_0}^{τ_k} (ω0 + |q̇d|) ds and the band b[k] at each.
  const std::size_t n = t.size();
  const double t_settled = std::min(t[0] + settling_time, t.back());
  std::vector<double> tau, s, band;
  tau.reserve(n + 1);
  s.reserve(n + 1);
  band.reserve(n + 1);
  const auto add = [&](double time, double slewed, double qd) {
    tau.push_back(time);
    s.push_back(slewed);
    band.push_back(Band(reading, e0_deg, qd));
  };
  add(t[0], 0.0, qd_deg[0]);
  std::size_t settled_node = t_settled == t[0] ? 0 : n + 1;
  for (std::size_t i = 1; i < n; ++i) {
    const double h = t[i] - t[i - 1];
    const double rate = slew_deg_s + std::abs(qd_deg[i] - qd_deg[i - 1]) / h;
    if (t_settled > t[i - 1] && t_settled < t[i]) {
      const double x = (t_settled - t[i - 1]) / h;
      add(t_settled, s.back() + rate * (t_settled - t[i - 1]),
          qd_deg[i - 1] + x * (qd_deg[i] - qd_deg[i - 1]));
      settled_node = tau.size() - 1;
    }
    add(t[i], s.back() + rate * (t[i] - tau.back()), qd_deg[i]);
    if (t[i] == t_settled) settled_node = tau.size() - 1;
  }

  EODBENCH_DEMAND(settled_node < tau.size(), "the settling instant is one of the nodes");
  const double s_settled = s[settled_node], band_settled = band[settled_node];
  // Before T two limits hold, and the cap is the smaller: the error can have shrunk no faster
  // than the slew on its way into the band at T (falling towards T), and it can have grown no
  // faster than that from |e(0)| (rising from 0). After T it is the band.
  const auto falling = [&](std::size_t k) { return band_settled + (s_settled - s[k]); };
  const auto rising = [&](std::size_t k) { return std::abs(e0_deg) + s[k]; };
  // The window, as ComputeTrackingMetrics': the samples up to t_0 + window_s (with its hair of
  // tolerance, so that a sample at 10.000000000000002 s still counts).
  const double window_end = t[0] + window_s + 1e-9;
  double integral = 0.0, length = 0.0;
  for (std::size_t k = 1; k < tau.size() && tau[k] <= window_end; ++k) {
    const double h = tau[k] - tau[k - 1];
    if (k > settled_node) {
      integral += IntegralOfSquareOfLinear(band[k - 1], band[k], h);
    } else {
      // min of two lines: split where they cross, if they do inside the interval.
      const double f0 = falling(k - 1), f1 = falling(k), r0 = rising(k - 1), r1 = rising(k);
      const double d0 = f0 - r0, d1 = f1 - r1;
      if ((d0 < 0.0) == (d1 < 0.0) || d0 == d1) {
        integral += IntegralOfSquareOfLinear(std::min(f0, r0), std::min(f1, r1), h);
      } else {
        const double x = d0 / (d0 - d1);  // in (0, 1)
        const double mid = r0 + x * (r1 - r0);
        integral += IntegralOfSquareOfLinear(std::min(f0, r0), mid, x * h) +
                    IntegralOfSquareOfLinear(mid, std::min(f1, r1), (1.0 - x) * h);
      }
    }
    length += h;
  }
  if (!(length > 0.0)) {
    throw std::invalid_argument("window = " + FormatExact(window_s) + " s holds no interval (" +
                                FormatExact(t[1] - t[0]) + " s between the first two samples)");
  }
  return std::sqrt(integral / length);
}

std::vector<SettlingCapCell> InfeasibleCells(const PaperTables& paper, const Scenario& exp1,
                                             double slew_deg_s) {
  const PaperExperiment* table = paper.Find("exp1");
  if (table == nullptr) {
    throw std::invalid_argument(paper.source + ": no experiment \"exp1\"");
  }
  // The reference over the run, or longer where the paper's settling times or the 10 s window
  // reach past it (a shortened copy of exp1 still gets the paper's cells judged).
  double span = std::max(exp1.duration, 10.0);  // s, SlewRmseCap's window
  for (const char* controller : kPaperControllers) {
    const auto it = table->settling_time.find(controller);
    if (it == table->settling_time.end()) continue;
    for (const std::optional<double>& settling : it->second) {
      if (settling) span = std::max(span, *settling);
    }
  }
  const long long steps = std::max<long long>(
      exp1.PhysicsSteps(), static_cast<long long>(std::ceil(span / exp1.timestep - 1e-9)));
  EODBENCH_DEMAND(steps >= 1, "a validated scenario lasts at least one step");
  const std::size_t rows = static_cast<std::size_t>(steps) + 1;
  std::vector<double> t(rows);
  std::array<std::vector<double>, kJoints> qd;
  for (auto& column : qd) column.resize(rows);
  for (long long step = 0; step <= steps; ++step) {
    const std::size_t k = static_cast<std::size_t>(step);
    t[k] = static_cast<double>(step) * exp1.timestep;  // as Simulate's clock
    const Vec3 q = exp1.reference.Evaluate(t[k]).q;
    for (int j = 0; j < kJoints; ++j) qd[j][k] = q[j] * kDegPerRad;
  }
  const double jump = SettlingSettings{}.reference_jump;
  for (int j = 0; j < kJoints; ++j) {
    for (std::size_t k = 1; k < t.size(); ++k) {
      if (std::abs(qd[j][k] - qd[j][k - 1]) > jump) {
        throw std::invalid_argument(exp1.file + ": q" + std::to_string(j + 1) +
                                    "'s reference jumps by more than " + FormatExact(jump) +
                                    " deg at t = " + FormatExact(t[k]) +
                                    " s; the slew cap needs one segment (exp1's reference)");
      }
    }
  }

  std::vector<SettlingCapCell> cells;
  for (SettlingReading reading : kSettlingReadings) {
    for (const char* controller : kPaperControllers) {
      const PaperRow& settling = table->settling_time.at(controller);
      const PaperRow& rmse = table->rmse.at(controller);
      for (int j = 0; j < kJoints; ++j) {
        SettlingCapCell cell;
        cell.reading = reading;
        cell.controller = controller;
        cell.joint = j + 1;
        cell.paper_settling = settling[j];
        cell.paper_rmse = rmse[j].value();
        const double e0 = qd[j][0] - exp1.initial_pose_deg[j];
        cell.cap = settling[j] ? SlewRmseCap(reading, *settling[j], t, qd[j], e0, slew_deg_s)
                               : std::numeric_limits<double>::infinity();
        cell.infeasible = cell.paper_rmse > cell.cap;
        cells.push_back(std::move(cell));
      }
    }
  }
  return cells;
}

}  // namespace eodbench
