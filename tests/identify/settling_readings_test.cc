// The three settling readings and the slew cap (bench/identify/settling_readings.h): on series
// whose answers are known by hand, on a real exp1 run against the benchmark's own metric, and on
// the paper's exp1 cells.
#include "bench/identify/settling_readings.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "bench/metrics/metrics.h"
#include "bench/report/paper.h"
#include "bench/runner/experiment.h"
#include "bench/runner/prepared_scenario.h"
#include "bench/runner/run_plan.h"
#include "bench/scenario/scenario.h"
#include "tests/build_paths.h"

namespace eodbench {
namespace {

std::filesystem::path Source(const char* relative) {
  return std::filesystem::path(build_paths::SourceDir()) / relative;
}

// n samples 0, dt, 2 dt, ... (times from the index, as the runner's clock).
std::vector<double> Grid(std::size_t n, double dt) {
  std::vector<double> t(n);
  for (std::size_t i = 0; i < n; ++i) t[i] = static_cast<double>(i) * dt;
  return t;
}

// q such that qd − q is e(t_i) at every sample.
std::vector<double> AngleFor(const std::vector<double>& t, const std::vector<double>& qd,
                             const std::function<double(double)>& e) {
  std::vector<double> q(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) q[i] = qd[i] - e(t[i]);
  return q;
}

double RmseOver10s(const std::vector<double>& t, const std::vector<double>& qd,
                   const std::vector<double>& q) {
  return ComputeTrackingMetrics(1, t, qd, q).rmse_10s;
}

TEST(SettlingReadings, KeysAndDescriptions) {
  ASSERT_EQ(kSettlingReadings.size(), 3u);
  EXPECT_EQ(SettlingReadingKey(SettlingReading::kStays), "stays");
  EXPECT_EQ(SettlingReadingKey(SettlingReading::kFirstEntry), "first_entry");
  EXPECT_EQ(SettlingReadingKey(SettlingReading::kReferenceBand), "reference_band");
  for (SettlingReading r : kSettlingReadings) EXPECT_FALSE(SettlingReadingDescription(r).empty());
}

// e0 = 10°, band 0.25°: the error falls as 10 (1 − t), is in the band from the 0.98 s sample
// (0.2°) to 2 s, out again on [2, 3) s (−0.4°), and in from 3 s on. The reference is 90°, so
// the reference band is 2.25°: the error is inside it from the 0.78 s sample (2.2°) on, the
// −0.4° included.
TEST(SettlingReadings, EnterLeaveReEnter) {
  const std::vector<double> t = Grid(501, 0.01);  // 0..5 s
  const std::vector<double> qd(t.size(), 90.0);
  const auto e = [](double time) {
    if (time < 1.0 - 1e-9) return 10.0 * (1.0 - time);
    if (time < 2.0 - 1e-9) return 0.1;
    if (time < 3.0 - 1e-9) return -0.4;
    return 0.05;
  };
  const std::vector<double> q = AngleFor(t, qd, e);
  const std::optional<double> stays = SettlingUnder(SettlingReading::kStays, t, qd, q);
  const std::optional<double> first = SettlingUnder(SettlingReading::kFirstEntry, t, qd, q);
  const std::optional<double> wide = SettlingUnder(SettlingReading::kReferenceBand, t, qd, q);
  ASSERT_TRUE(stays && first && wide);
  EXPECT_NEAR(*stays, 3.0, 1e-12);
  EXPECT_NEAR(*first, 0.98, 1e-12);
  EXPECT_NEAR(*wide, 0.78, 1e-12);

  // Outside at the last sample: no settling time for the readings that stay, the first entry
  // still has one.
  std::vector<double> late = q;
  late.back() = qd.back() - 5.0;  // outside both bands
  EXPECT_FALSE(SettlingUnder(SettlingReading::kStays, t, qd, late));
  EXPECT_FALSE(SettlingUnder(SettlingReading::kReferenceBand, t, qd, late));
  EXPECT_NEAR(*SettlingUnder(SettlingReading::kFirstEntry, t, qd, late), 0.98, 1e-12);
  // Never in the band.
  const std::vector<double> never = AngleFor(t, qd, [](double) { return 5.0; });
  EXPECT_FALSE(SettlingUnder(SettlingReading::kFirstEntry, t, qd, never));
  // Times from t[0], not from 0.
  std::vector<double> shifted = t;
  for (double& x : shifted) x += 7.0;
  EXPECT_NEAR(*SettlingUnder(SettlingReading::kStays, shifted, qd, q), 3.0, 1e-9);
}

TEST(SettlingReadings, RefusesBadInput) {
  const std::vector<double> t = {0.0, 1.0, 2.0}, qd = {1.0, 1.0, 1.0}, q = {0.0, 1.0, 1.0};
  const std::vector<double> short_q = {0.0, 1.0};
  const std::vector<double> backwards = {0.0, 2.0, 1.0};
  const std::vector<double> nan = {0.0, std::nan(""), 1.0};
  EXPECT_THROW(SettlingUnder(SettlingReading::kStays, t, qd, short_q), std::invalid_argument);
  EXPECT_THROW(SettlingUnder(SettlingReading::kStays, backwards, qd, q), std::invalid_argument);
  EXPECT_THROW(SettlingUnder(SettlingReading::kStays, t, qd, nan), std::invalid_argument);
  EXPECT_THROW(SlewRmseCap(SettlingReading::kStays, 2.5, t, qd, 1.0, 18.0),
               std::invalid_argument);  // after the last sample
  EXPECT_THROW(SlewRmseCap(SettlingReading::kStays, -0.1, t, qd, 1.0, 18.0), std::invalid_argument);
  EXPECT_THROW(SlewRmseCap(SettlingReading::kStays, 1.0, t, qd, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(SlewRmseCap(SettlingReading::kStays, 1.0, t, qd, 1.0, 18.0, 0.0),
               std::invalid_argument);
}

// A constant reference, so cap(τ) = b + ω0 (T − τ) before T and b after: the closed form of
// sqrt((1/W) ∫ cap²), with T off the grid, under both readings that bound anything.
// With |e(0)| large enough that the error's growth from it never binds, the cap is the fall at
// full slew into the band: cap(τ) = b + ω0 (T − τ) before T, b after.
TEST(SettlingSlewCap, ConstantReferenceMatchesTheClosedForm) {
  const std::vector<double> t = Grid(12001, 0.001);
  const double w0 = kNoLoadJointSpeed, settling = 1.2345, window = 10.0;
  const auto closed_form = [&](double b) {
    const double top = b + w0 * settling;  // cap at τ = 0
    const double before = (top * top * top - b * b * b) / (3.0 * w0);
    return std::sqrt((before + b * b * (window - settling)) / window);
  };
  const std::vector<double> qd(t.size(), 40.0);
  EXPECT_NEAR(SlewRmseCap(SettlingReading::kStays, settling, t, qd, -30.0, w0),
              closed_form(0.025 * 30.0), 1e-9);
  EXPECT_NEAR(SlewRmseCap(SettlingReading::kReferenceBand, settling, t, qd, -30.0, w0),
              closed_form(0.025 * 40.0), 1e-9);
  EXPECT_EQ(SlewRmseCap(SettlingReading::kFirstEntry, settling, t, qd, -30.0, w0),
            std::numeric_limits<double>::infinity());
}

// With a small |e(0)|, the error's growth from it binds near τ = 0: cap(τ) = min(|e0| + ω0 τ,
// b + ω0 (T − τ)), the two meeting at τ* = (b + ω0 T − |e0|) / (2 ω0).
TEST(SettlingSlewCap, TheErrorsGrowthFromItsStartBindsNearZero) {
  const std::vector<double> t = Grid(12001, 0.001);
  const double w0 = kNoLoadJointSpeed, settling = 1.2345, window = 10.0, e0 = 14.0;
  const double b = 0.025 * e0;
  const double meet = (b + w0 * settling - e0) / (2.0 * w0);
  ASSERT_GT(meet, 0.0);
  const double peak = e0 + w0 * meet;
  const double rising = (peak * peak * peak - e0 * e0 * e0) / (3.0 * w0);
  const double falling = (peak * peak * peak - b * b * b) / (3.0 * w0);
  const double expected = std::sqrt((rising + falling + b * b * (window - settling)) / window);
  const std::vector<double> qd(t.size(), 40.0);
  EXPECT_NEAR(SlewRmseCap(SettlingReading::kStays, settling, t, qd, e0, w0), expected, 1e-9);
  // Smaller than the fall alone would allow.
  const double top = b + w0 * settling;
  EXPECT_LT(expected,
            std::sqrt(((top * top * top - b * b * b) / (3.0 * w0) + b * b * (window - settling)) /
                      window));
}

// The reference's own speed adds to the slew: on a ramp qd = v t, cap(τ) = b + (ω0 + v)(T − τ)
// (|e(0)| large enough not to bind).
TEST(SettlingSlewCap, AReferenceThatMovesAddsItsSpeed) {
  const std::vector<double> t = Grid(12001, 0.001);
  const double v = 4.0, settling = 2.0, e0 = 50.0, b = 0.025 * e0;
  std::vector<double> ramp(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) ramp[i] = 30.0 - v * t[i];
  const double rate = kNoLoadJointSpeed + v, top = b + rate * settling;
  ASSERT_LT(top, e0);
  const double expected =
      std::sqrt(((top * top * top - b * b * b) / (3.0 * rate) + b * b * (10.0 - settling)) / 10.0);
  EXPECT_NEAR(SlewRmseCap(SettlingReading::kStays, settling, t, ramp, e0, kNoLoadJointSpeed),
              expected, 1e-9);
}

// The extreme run: a constant reference and an error falling at exactly the slew into the band
// at T, then on the band's edge (a hair inside it, so that rounding in e0 cannot put it out).
// Its RMSE is the cap; every slew-feasible error that settles at the same T has less; an error
// that beats the slew can exceed it.
TEST(SettlingSlewCap, IsReachedByTheExtremeRunAndBoundsSlowerOnes) {
  const std::vector<double> t = Grid(15001, 0.001);  // 0..15 s
  const std::vector<double> qd(t.size(), 0.0);
  const double w0 = kNoLoadJointSpeed, settling = t[1500];  // 1.5 s
  // e0 = b + ω0 T with b = 0.025 e0.
  const double e0 = w0 * settling / 0.975, band = 0.025 * e0, edge = (1.0 - 1e-9) * band;
  const auto extreme = [&](double time) {
    return time < settling ? band + w0 * (settling - time) : edge;
  };
  const std::vector<double> q = AngleFor(t, qd, extreme);
  ASSERT_NEAR(qd[0] - q[0], e0, 1e-12);
  const std::optional<double> settled = SettlingUnder(SettlingReading::kStays, t, qd, q);
  ASSERT_TRUE(settled);
  EXPECT_NEAR(*settled, settling, 1e-12);
  const double cap = SlewRmseCap(SettlingReading::kStays, *settled, t, qd, e0, w0);
  EXPECT_NEAR(RmseOver10s(t, qd, q), cap, 1e-3 * cap);

  // Slower falls that settle at the same T, each against the cap from its own e0.
  struct Case {
    const char* name;
    double e0;
    std::function<double(double)> e;
  };
  const double half = 0.5 * w0 * settling / 0.975;        // e0 of a fall at half the slew
  const double tau = settling / (std::log(40.0) + 1e-6);  // e0 exp(−T/τ) just below 2.5 % e0
  const double small = 0.9 * w0 * tau;  // e0 of an exponential that starts at 0.9 ω0
  const Case cases[] = {
      {"half the slew", half,
       [&](double x) { return x < settling ? 0.025 * half + 0.5 * w0 * (settling - x) : 0.0; }},
      {"holds, then full slew", half,
       [&](double x) { return std::min(half, 0.025 * half + w0 * std::max(settling - x, 0.0)); }},
      {"exponential", small, [&](double x) { return small * std::exp(-x / tau); }},
      {"the extreme, then to zero", e0,
       [&](double x) { return x < settling ? extreme(x) : edge * std::exp(-(x - settling)); }},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::vector<double> slower = AngleFor(t, qd, c.e);
    const std::optional<double> at = SettlingUnder(SettlingReading::kStays, t, qd, slower);
    ASSERT_TRUE(at);
    EXPECT_NEAR(*at, settling, 0.0015);
    EXPECT_LT(RmseOver10s(t, qd, slower),
              SlewRmseCap(SettlingReading::kStays, settling, t, qd, c.e0, w0));
  }
  // Faster than the slew: holds at e0 until 0.5 s before T, then falls at three times the slew.
  const double fast_e0 = 40.0;
  const std::vector<double> fast = AngleFor(t, qd, [&](double x) {
    return std::clamp(0.025 * fast_e0 + 3.0 * w0 * (settling - x), 0.025 * fast_e0, fast_e0);
  });
  ASSERT_NEAR(*SettlingUnder(SettlingReading::kStays, t, qd, fast), settling, 1e-12);
  EXPECT_GT(RmseOver10s(t, qd, fast),
            SlewRmseCap(SettlingReading::kStays, settling, t, qd, fast_e0, w0));
}

// ABFTSMC on the ideal exp1, with the trace the metrics use (radians, converted here as the
// runner converts them). Run once for the tests below.
struct Exp1Run {
  std::vector<double> t;
  std::array<std::vector<double>, kJoints> qd, q;  // deg
  std::vector<JointMetrics> metrics;
};

const Exp1Run& AbftsmcOnExp1() {
  static const Exp1Run run = [] {
    const PreparedScenario prepared = PrepareScenario(Source("scenarios/exp1.json"));
    const RunPlan built = MakeRunPlan(prepared, {.law = "abftsmc"});
    Exp1Run r;
    const RunResult result =
        SimulateAndScore(prepared, *built.controller, &r.metrics, TraceDetail::kMetrics);
    EXPECT_EQ(result.status, RunStatus::kOk) << result.failure_reason;
    constexpr double kDegPerRad = 180.0 / std::numbers::pi;
    r.t = result.trace.t;
    for (int j = 0; j < kJoints; ++j) {
      for (std::size_t k = 0; k < result.trace.rows(); ++k) {
        r.qd[j].push_back(result.trace.qd[k][j] * kDegPerRad);
        r.q[j].push_back(result.trace.q[k][j] * kDegPerRad);
      }
    }
    return r;
  }();
  return run;
}

TEST(SettlingReadings, StaysIsTheBenchmarksSettlingTimeOnExp1) {
  const Exp1Run& run = AbftsmcOnExp1();
  ASSERT_EQ(run.metrics.size(), static_cast<std::size_t>(kJoints));
  for (int j = 0; j < kJoints; ++j) {
    SCOPED_TRACE("q" + std::to_string(j + 1));
    const JointTrackingMetrics& m = run.metrics[j].tracking;
    ASSERT_TRUE(m.settling_time);
    const std::optional<double> stays =
        SettlingUnder(SettlingReading::kStays, run.t, run.qd[j], run.q[j]);
    ASSERT_TRUE(stays);
    EXPECT_EQ(*stays, *m.settling_time);
    // The first entry cannot come after the final one.
    const std::optional<double> first =
        SettlingUnder(SettlingReading::kFirstEntry, run.t, run.qd[j], run.q[j]);
    ASSERT_TRUE(first);
    EXPECT_LE(*first, *stays);
    const std::optional<double> wide =
        SettlingUnder(SettlingReading::kReferenceBand, run.t, run.qd[j], run.q[j]);
    std::printf("q%d: stays %.3f s, first_entry %.3f s, reference_band %.3f s\n", j + 1, *stays,
                *first, wide.value_or(std::nan("")));
  }
}

// The cap's premise on this run, |q̇| ≤ ω0 (from the angles' differences), and its conclusion:
// the run's own rmse_10s is below the cap of its own settling time, joint by joint. The ideal
// arm's gear is not self-locking, so gravity can carry a joint a little past ω0 (measured: q2
// 18.04 °/s); the premise is checked to 5 %, as the worm gear's lowering test does.
TEST(SettlingSlewCap, BoundsARealExp1Run) {
  const Exp1Run& run = AbftsmcOnExp1();
  ASSERT_EQ(run.metrics.size(), static_cast<std::size_t>(kJoints));
  for (int j = 0; j < kJoints; ++j) {
    SCOPED_TRACE("q" + std::to_string(j + 1));
    double fastest = 0.0, fastest_at = 0.0;
    for (std::size_t k = 1; k < run.t.size(); ++k) {
      const double speed = std::abs(run.q[j][k] - run.q[j][k - 1]) / (run.t[k] - run.t[k - 1]);
      if (speed > fastest) {
        fastest = speed;
        fastest_at = run.t[k];
      }
    }
    EXPECT_LE(fastest, 1.05 * kNoLoadJointSpeed);
    const JointTrackingMetrics& m = run.metrics[j].tracking;
    ASSERT_TRUE(m.settling_time);
    const double e0 = run.qd[j][0] - run.q[j][0];
    const double cap = SlewRmseCap(SettlingReading::kStays, *m.settling_time, run.t, run.qd[j], e0,
                                   kNoLoadJointSpeed);
    std::printf(
        "q%d: fastest %.3f deg/s at %.3f s; settling %.3f s, rmse_10s %.4f deg, cap %.4f deg\n",
        j + 1, fastest, fastest_at, *m.settling_time, m.rmse_10s, cap);
    EXPECT_LT(m.rmse_10s, cap);
    const auto reference_band =
        SettlingUnder(SettlingReading::kReferenceBand, run.t, run.qd[j], run.q[j]);
    ASSERT_TRUE(reference_band);
    EXPECT_LT(m.rmse_10s, SlewRmseCap(SettlingReading::kReferenceBand, *reference_band, run.t,
                                      run.qd[j], e0, kNoLoadJointSpeed));
  }
}

// The paper's exp1: its RMSE against the cap of its own settling time, cell by cell. An earlier
// analysis (with a slightly different cap) found PID q3 12.07° against 5.84°, RCSMC q1 7.77°
// against 5.02° and ABFTSMC q3 3.35° against 2.85°: printed beside ours, not compared.
TEST(SettlingPaperCells, PaperExp1) {
  const PaperTables paper = ReadPaperTables(Source("reports/paper.json"));
  const Scenario exp1 = ReadScenario(Source("scenarios/exp1.json"));
  const std::vector<SettlingCapCell> cells = InfeasibleCells(paper, exp1);
  ASSERT_EQ(cells.size(), kSettlingReadings.size() * kPaperControllers.size() * kJoints);
  struct Earlier {
    const char* controller;
    int joint;
    double cap;
  };
  const Earlier earlier[] = {{"pid", 3, 5.84}, {"rcsmc", 1, 5.02}, {"abftsmc", 3, 2.85}};
  std::array<int, kSettlingReadings.size()> infeasible{};
  for (const SettlingCapCell& c : cells) {
    EXPECT_EQ(c.infeasible, c.paper_rmse > c.cap);
    if (c.infeasible) ++infeasible[static_cast<std::size_t>(c.reading)];
    char note[48] = "";
    for (const Earlier& e : earlier) {
      if (c.reading == SettlingReading::kStays && c.controller == e.controller &&
          c.joint == e.joint) {
        std::snprintf(note, sizeof note, "  (earlier analysis: cap %.2f)", e.cap);
        EXPECT_TRUE(c.infeasible) << c.controller << " q" << c.joint;
      }
    }
    std::printf("%-14s %-7s q%d  T %7.3f s  RMSE %6.3f  cap %8.3f  %s%s\n",
                std::string(SettlingReadingKey(c.reading)).c_str(), c.controller.c_str(), c.joint,
                c.paper_settling.value_or(std::nan("")), c.paper_rmse, c.cap,
                c.infeasible ? "INFEASIBLE" : "ok", note);
  }
  for (SettlingReading r : kSettlingReadings) {
    std::printf("%s: %d of 9 cells infeasible\n", std::string(SettlingReadingKey(r)).c_str(),
                infeasible[static_cast<std::size_t>(r)]);
  }
  EXPECT_GT(infeasible[static_cast<std::size_t>(SettlingReading::kStays)], 0);
  EXPECT_EQ(infeasible[static_cast<std::size_t>(SettlingReading::kFirstEntry)], 0);
}

TEST(SettlingPaperCells, RefusesAReferenceWithSteps) {
  const PaperTables paper = ReadPaperTables(Source("reports/paper.json"));
  EXPECT_THROW(InfeasibleCells(paper, ReadScenario(Source("scenarios/exp2.json"))),
               std::invalid_argument);
}

}  // namespace
}  // namespace eodbench
