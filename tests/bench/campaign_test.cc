// Campaigns: the counter-based draws, the distributions, the pointers, the statistics, and a
// campaign run that is the same as `eodbench run` on the sampled scenario.
#include "bench/campaign/campaign.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <memory>
#include <new>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "bench/campaign/run_row.h"
#include "bench/campaign/sampler.h"
#include "bench/campaign/statistics.h"
#include "bench/campaign/summary.h"
#include "bench/campaign/sweep.h"
#include "bench/catalog/control_laws.h"
#include "bench/io/counter_random.h"
#include "bench/io/input_error.h"
#include "bench/runner/experiment.h"
#include "bench/runner/run_report.h"
#include "bench/scenario/set_at_pointer.h"
#include "tests/bench/test_paths.h"

namespace eodbench {
namespace {

std::filesystem::path SmallCampaign() {
  return testing::SourceDir() / "tests/bench/data/small_campaign.json";
}

// ---- Draws.

// The draws themselves are part of every committed campaign and identification result: these are
// Philox4x64-10's for (seed 3, index 17, "/payload_mass"), pinned bit for bit.
TEST(CampaignDraws, StayTheSameBitForBit) {
  const UniformPair u = CounterUniforms(3, 17, "/payload_mass");
  EXPECT_EQ(u.u1, 0x1.c84e4a7bfc27cp-2);
  EXPECT_EQ(u.u2, 0x1.04b4a04bb7694p-2);
}

TEST(CampaignDraws, AreAPureFunctionOfSeedSampleAndField) {
  const UniformPair a = CounterUniforms(3, 17, "/payload_mass");
  const UniformPair b = CounterUniforms(3, 17, "/payload_mass");
  EXPECT_EQ(a.u1, b.u1);
  EXPECT_EQ(a.u2, b.u2);
  EXPECT_NE(a.u1, CounterUniforms(3, 18, "/payload_mass").u1);
  EXPECT_NE(a.u1, CounterUniforms(4, 17, "/payload_mass").u1);
  EXPECT_NE(a.u1, CounterUniforms(3, 17, "/plant/drag_nm").u1);
  for (int i = 0; i < 1000; ++i) {
    const UniformPair u = CounterUniforms(1, i, "/x");
    ASSERT_GE(u.u1, 0.0);
    ASSERT_LT(u.u1, 1.0);
    ASSERT_GE(u.u2, 0.0);
    ASSERT_LT(u.u2, 1.0);
  }
}

// The largest distance between the empirical CDF of `x` and `cdf` (Kolmogorov-Smirnov D).
double KolmogorovSmirnov(std::vector<double> x, const std::function<double(double)>& cdf) {
  std::sort(x.begin(), x.end());
  const double n = static_cast<double>(x.size());
  double d = 0.0;
  for (size_t i = 0; i < x.size(); ++i) {
    const double f = cdf(x[i]);
    d = std::max({d, (i + 1) / n - f, f - i / n});
  }
  return d;
}

std::vector<double> Draws(const Distribution& d, int n, const char* field) {
  std::vector<double> x;
  for (int i = 0; i < n; ++i) x.push_back(DrawValue(d, CounterUniforms(5, i, field)).get<double>());
  return x;
}

// At n = 4000 the 1 % critical value of D is 1.628/sqrt(n) = 0.0257; the seed is fixed, so
// these are deterministic checks that the formulas draw from the distributions they claim.
constexpr int kN = 4000;
const double kCritical = 1.628 / std::sqrt(static_cast<double>(kN));

TEST(CampaignDistributions, UniformPassesKolmogorovSmirnovAndHasItsMoments) {
  Distribution d;
  d.kind = Distribution::Kind::kUniform;
  d.a = 2.0;
  d.b = 6.0;
  const std::vector<double> x = Draws(d, kN, "/u");
  EXPECT_LT(KolmogorovSmirnov(x, [](double v) { return std::clamp((v - 2.0) / 4.0, 0.0, 1.0); }),
            kCritical);
  const Distributional s = Describe(x);
  EXPECT_NEAR(s.mean, 4.0, 4 * (4.0 / std::sqrt(12.0)) / std::sqrt(kN));
  EXPECT_NEAR(s.std, 4.0 / std::sqrt(12.0), 0.05);
  EXPECT_GE(*std::min_element(x.begin(), x.end()), 2.0);
  EXPECT_LE(*std::max_element(x.begin(), x.end()), 6.0);
}

TEST(CampaignDistributions, LogUniformIsUniformInTheLog) {
  Distribution d;
  d.kind = Distribution::Kind::kLogUniform;
  d.a = 0.1;
  d.b = 10.0;
  const std::vector<double> x = Draws(d, kN, "/l");
  const double la = std::log(0.1), lb = std::log(10.0);
  EXPECT_LT(KolmogorovSmirnov(x, [&](double v) { return (std::log(v) - la) / (lb - la); }),
            kCritical);
}

TEST(CampaignDistributions, NormalPassesKolmogorovSmirnovAndClips) {
  Distribution d;
  d.kind = Distribution::Kind::kNormal;
  d.a = 1.0;
  d.b = 0.5;
  const std::vector<double> x = Draws(d, kN, "/n");
  EXPECT_LT(KolmogorovSmirnov(
                x, [](double v) { return 0.5 * std::erfc(-(v - 1.0) / (0.5 * std::sqrt(2.0))); }),
            kCritical);
  const Distributional s = Describe(x);
  EXPECT_NEAR(s.mean, 1.0, 4 * 0.5 / std::sqrt(kN));
  EXPECT_NEAR(s.std, 0.5, 0.02);
  d.clip_low = 0.8;
  d.clip_high = 1.1;
  const std::vector<double> clipped = Draws(d, kN, "/n");
  EXPECT_EQ(*std::min_element(clipped.begin(), clipped.end()), 0.8);
  EXPECT_EQ(*std::max_element(clipped.begin(), clipped.end()), 1.1);
  // P(x < 0.8) = Phi(-0.4) = 0.3446: the clip piles that share onto 0.8.
  const double share = std::count(clipped.begin(), clipped.end(), 0.8) / static_cast<double>(kN);
  EXPECT_NEAR(share, 0.3446, 0.025);
}

TEST(CampaignDistributions, ChoicePicksEachValueEquallyOften) {
  Distribution d;
  d.kind = Distribution::Kind::kChoice;
  d.choices = {0, 1, 2, 3};
  std::vector<int> counts(4, 0);
  for (int i = 0; i < kN; ++i) ++counts[DrawValue(d, CounterUniforms(9, i, "/c")).get<int>()];
  // Binomial(4000, 1/4): sd 27.4; 4 sd either side.
  for (int c : counts) EXPECT_NEAR(c, kN / 4, 110);
}

// ---- Pointers.

TEST(CampaignPointers, CreateObjectsExpandPerJointNumbersAndRefuseWhatIsInTheWay) {
  nlohmann::json s = {{"plant", {{"backlash_deg", 1.0}}}, {"initial_pose", {90, 120, 90}}};
  SetAtPointer(s, "/plant/backlash_deg/2", 3.0);
  EXPECT_EQ(s["plant"]["backlash_deg"], nlohmann::json({1.0, 1.0, 3.0}));
  SetAtPointer(s, "/initial_pose/0", 85);
  EXPECT_EQ(s["initial_pose"], nlohmann::json({85, 120, 90}));
  SetAtPointer(s, "/sensors/noise_std_deg", 0.1);
  EXPECT_EQ(s["sensors"]["noise_std_deg"], 0.1);
  EXPECT_THROW(SetAtPointer(s, "/initial_pose/3", 1), std::invalid_argument);
  EXPECT_THROW(SetAtPointer(s, "/plant/drag_nm/1", 1), std::invalid_argument);
  EXPECT_THROW(SetAtPointer(s, "/sensors/noise_std_deg/x", 1), std::invalid_argument);
  EXPECT_THROW(SetAtPointer(s, "no-slash", 1), std::invalid_argument);
  EXPECT_THROW(SetAtPointer(s, "/initial_pose/99999999999999999999999", 1), std::invalid_argument);
}

// Values that are each fine alone can be in each other's way in one sample: that is the campaign
// file's fault, an InputError naming its field, not an internal error.
TEST(CampaignPointers, ASampleWhoseValuesCollideIsAnInputErrorNamingTheField) {
  Campaign campaign = ReadCampaign(SmallCampaign());
  campaign.set.emplace_back("/initial_pose/0/x", 1);
  try {
    SampleScenario(campaign, 0, DrawSample(campaign, 0));
    FAIL() << "nothing thrown";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), campaign.file +
                                         ": set./initial_pose/0/x: in exp2: 'x' goes "
                                         "into a number, which has no members or elements");
  }
}

// ---- Statistics, against values worked out by hand.

TEST(CampaignStatistics, MatchHandComputedValuesOnASmallTable) {
  // 20 values 1..20: mean 10.5, sample std sqrt(35) = 5.9160797831, type-7 quantiles
  // p5 = 1 + 0.95 = 1.95, median 10.5, p95 = 19.05; worst 20; CVaR95 = mean of the top
  // ceil(0.05 * 20) = 1 value = 20.
  std::vector<double> v;
  for (int i = 20; i >= 1; --i) v.push_back(i);
  Distributional d = Describe(v);
  EXPECT_EQ(d.n, 20u);
  EXPECT_DOUBLE_EQ(d.mean, 10.5);
  EXPECT_NEAR(d.std, std::sqrt(35.0), 1e-12);
  EXPECT_NEAR(d.p5, 1.95, 1e-12);
  EXPECT_NEAR(d.median, 10.5, 1e-12);
  EXPECT_NEAR(d.p95, 19.05, 1e-12);
  EXPECT_EQ(d.worst, 20.0);
  EXPECT_EQ(d.cvar95, 20.0);
  // 21 values 0..20: ceil(1.05) = 2 in the tail, CVaR95 = (19 + 20) / 2.
  v.push_back(0.0);
  d = Describe(v);
  EXPECT_DOUBLE_EQ(d.cvar95, 19.5);
  EXPECT_DOUBLE_EQ(d.median, 10.0);
  // One value: std 0, everything else the value.
  d = Describe(std::vector<double>{3.25});
  EXPECT_EQ(d.std, 0.0);
  EXPECT_EQ(d.p5, 3.25);
  EXPECT_EQ(d.cvar95, 3.25);
}

// The pairs on five hand-made samples of scenario 0 (a = pid, b = rcsmc-slow), score iae:
//   0: both fine, 3 vs 6        a wins                  on the score: a wins
//   1: a failed (1), b fine (9) a loses                 on the score: a wins
//   2: both failed, 5 vs 2      half                    on the score: a loses
//   3: a diverged, b fine (4)   a loses                 on the score: not counted
//   4: b invalid                not counted             not counted
TEST(CampaignSummary, PairsCountFailuresAndTheScoreAloneAsDefined) {
  const Campaign campaign = ReadCampaign(SmallCampaign());
  const size_t iae = RunRowColumn(Metric::kIae);
  struct Made {
    RowStatus status;
    bool failed;
    double score;
  };
  const Made a[5] = {{RowStatus::kOk, false, 3},
                     {RowStatus::kOk, true, 1},
                     {RowStatus::kOk, true, 5},
                     {RowStatus::kDiverged, true, 0},
                     {RowStatus::kOk, false, 7}};
  const Made b[5] = {{RowStatus::kOk, false, 6},
                     {RowStatus::kOk, false, 9},
                     {RowStatus::kOk, true, 2},
                     {RowStatus::kOk, false, 4},
                     {RowStatus::kInvalid, false, 0}};
  const auto row = [&](long long run) {
    RunRow r;
    r.run = run;
    r.controller = static_cast<size_t>(run % 2);
    r.scenario = static_cast<size_t>((run / 2) % 2);
    r.sample = run / 4;
    r.metrics.assign(RunRowMetrics().size(), {});
    const Made& m = (r.controller == 0 ? a : b)[r.sample];
    r.status = r.scenario == 0 ? m.status : RowStatus::kOk;
    r.failed = r.scenario == 0 && m.failed;
    if (r.status == RowStatus::kOk) r.metrics[iae] = {r.scenario == 0 ? m.score : 1.0, 0.0, 0.0};
    return r;
  };
  const CampaignSummary summary = Summarize(campaign, row);
  ASSERT_EQ(summary.pairs.size(), 2u);
  const CampaignPair& p = summary.pairs[0];
  ASSERT_EQ(p.scenario, 0u);
  EXPECT_EQ(p.a_beats_b.n, 4.0);
  EXPECT_EQ(p.a_beats_b.k, 1.5);
  EXPECT_EQ(p.a_beats_b_finished.n, 3.0);
  EXPECT_EQ(p.a_beats_b_finished.k, 2.0);
  // The paired blocks: the score (iae) first, over the same three finished samples: d = 3 − 6,
  // 1 − 9, 5 − 2; then rmse, steady_rmse and limit_cycle, which these rows do not have.
  ASSERT_EQ(p.paired.size(), 4u);
  EXPECT_TRUE(p.paired[0].metric.score);
  EXPECT_EQ(p.paired[0].metric.metric, Metric::kIae);
  EXPECT_EQ(p.paired[0].stats.n, 3u);
  EXPECT_DOUBLE_EQ(p.paired[0].stats.mean, -8.0 / 3.0);
  EXPECT_EQ(p.paired[1].metric.metric, Metric::kRmse);
  EXPECT_EQ(p.paired[1].stats.n, 0u);
  // Scenario 1: every run fine with equal scores: half a win each, both ways of counting.
  EXPECT_EQ(summary.pairs[1].a_beats_b.k, 2.5);
  EXPECT_EQ(summary.pairs[1].a_beats_b_finished.k, 2.5);
}

TEST(CampaignStatistics, WilsonIntervalMatchesTheTextbookValue) {
  // k = 5 of n = 10: p = 0.5, interval 0.5 -+ 0.2634 (z = 1.96): [0.2366, 0.7634].
  const Share s = WilsonShare(5, 10);
  EXPECT_DOUBLE_EQ(s.share, 0.5);
  EXPECT_NEAR(s.low, 0.236593, 1e-6);
  EXPECT_NEAR(s.high, 0.763407, 1e-6);
  // k = 0 of 6: [0, z^2/(n + z^2)] = [0, 0.390].
  const Share none = WilsonShare(0, 6);
  EXPECT_EQ(none.low, 0.0);
  EXPECT_NEAR(none.high, 3.841459 / (6 + 3.841459), 1e-6);
}

// ---- A campaign run is `eodbench run` on its sampled scenario.

// Each run of `runs`, computed as a sweep does, against `eodbench run`'s way on the same
// sampled scenario written to a file: the same metrics, to the last bit.
void ExpectRowsEqualPlainRuns(const Campaign& campaign, std::initializer_list<long long> runs) {
  for (long long run : runs) {
    const RunRow row = RunCampaignRow(campaign, run);
    ASSERT_EQ(row.status, RowStatus::kOk) << row.reason;
    // The same scenario, written to a file and run the ordinary way. The files sit in the
    // checkout (the scenario's relative model path must resolve), so their names carry the
    // process id: ctest runs the tests that call this at once, each in its own process.
    const std::string tag = std::to_string(getpid()) + "_" + std::to_string(run);
    const nlohmann::json document = SampleScenario(campaign, row.scenario, row.values);
    const std::filesystem::path file = campaign.scenarios[row.scenario].path.parent_path() /
                                       ("campaign_test_sample_" + tag + ".json");
    std::ofstream(file) << document.dump(2);
    const PreparedScenario prepared = PrepareScenario(file);
    std::filesystem::remove(file);
    const std::string law = campaign.controllers[row.controller].law;
    const std::filesystem::path params =
        testing::SourceDir() / ("campaign_test_params_" + tag + ".json");
    std::ofstream(params) << campaign.controllers[row.controller].parameters.dump();
    const ExperimentRun expected = RunExperiment(prepared, {.law = law, .params_file = params});
    std::filesystem::remove(params);
    RunRow from_run;
    const std::optional<ToolMetrics> tool =
        ComputeRunToolMetrics(expected.result, expected.metrics);
    ASSERT_TRUE(tool.has_value());
    FillRunRowMetrics(expected.metrics, *tool, campaign.criterion, from_run);
    ASSERT_EQ(from_run.metrics.size(), row.metrics.size());
    for (size_t k = 0; k < row.metrics.size(); ++k) {
      for (int j = 0; j < kJoints; ++j) {
        EXPECT_EQ(row.metrics[k][j], from_run.metrics[k][j])
            << "run " << run << " " << MetricKey(RunRowMetrics()[k]) << " q" << j + 1;
      }
    }
    EXPECT_EQ(row.tool, from_run.tool) << "run " << run;
    EXPECT_EQ(row.failed, from_run.failed) << "run " << run;
    // The row survives its CSV form.
    const RunRow parsed = ParseRunRow(campaign, FormatRunRow(campaign, row));
    EXPECT_EQ(FormatRunRow(campaign, parsed), FormatRunRow(campaign, row));
  }
}

TEST(CampaignRun, EqualsRunOnTheSampledScenario) {
  const Campaign campaign = ReadCampaign(SmallCampaign());
  ASSERT_EQ(campaign.Runs(), 5 * 2 * 2);
  ExpectRowsEqualPlainRuns(campaign, {0, 7, 19});
}

// The runs of one thread share a backlash template (each play set per run); each equals a
// run on a freshly compiled backlash model.
TEST(CampaignRun, WithBacklashEqualsRunOnAFreshlyCompiledModel) {
  const Campaign campaign =
      ReadCampaign(testing::SourceDir() / "tests/bench/data/small_backlash_campaign.json");
  ExpectRowsEqualPlainRuns(campaign, {0, 1, 2, 3, 4, 5});
}

TEST(CampaignRun, TheSameSampleIsTheSamePlantForEveryController) {
  const Campaign campaign = ReadCampaign(SmallCampaign());
  const RunRow pid = RunCampaignRow(campaign, 4), rcsmc = RunCampaignRow(campaign, 5);
  ASSERT_EQ(pid.sample, rcsmc.sample);
  ASSERT_EQ(pid.scenario, rcsmc.scenario);
  EXPECT_NE(pid.controller, rcsmc.controller);
  EXPECT_EQ(nlohmann::json(pid.values).dump(), nlohmann::json(rcsmc.values).dump());
}

// Each varied value fits the memory budget alone (the campaign is accepted); a sample that
// draws 600 s at 1e-5 s together is an invalid row saying why, without being simulated.
TEST(CampaignRun, ADrawTooBigForMemoryIsAnInvalidRow) {
  const Campaign campaign =
      ReadCampaign(testing::SourceDir() / "tests/bench/data/memory_campaign.json");
  std::optional<long long> too_big;
  for (long long sample = 0; sample < campaign.samples && !too_big; ++sample) {
    const std::vector<nlohmann::json> values = DrawSample(campaign, sample);
    if (values[0] == 600 && values[1] == 1e-5) too_big = sample;
  }
  ASSERT_TRUE(too_big) << "no sample drew 600 s at 1e-5 s";
  const RunRow row = RunCampaignRow(campaign, *too_big);  // one scenario, one controller
  EXPECT_EQ(row.status, RowStatus::kInvalid);
  EXPECT_NE(row.reason.find("over the memory budget"), std::string::npos) << row.reason;
}

// A law whose factory throws `Error`.
template <typename Error>
ControlLaw ThrowingLaw(const std::string& name, const char* what) {
  ControlLaw law;
  law.name = name;
  law.summary = "throws on make, for the tests";
  law.defaults = [] { return ParameterList{}; };
  law.make = [what](const ParameterList&, const ControllerContext&) -> std::unique_ptr<Controller> {
    if constexpr (std::is_same_v<Error, std::bad_alloc>) {
      throw std::bad_alloc();
    } else {
      throw Error(what);
    }
  };
  return law;
}

// Only what the sample's input can be blamed for makes an invalid row: a ParameterError. A bug
// (std::logic_error) or std::bad_alloc is no row; it stops the sweep, to be reported (exit 3).
// In a child process (EXPECT_EXIT), whose catalog gets the throwing laws.
TEST(CampaignRunDeathTest, OnlyRefusedInputMakesAnInvalidRow) {
  const auto child = [] {
    AppendToCatalog({{ThrowingLaw<ParameterError>("test-parameter", "test-parameter: bad"), {}},
                     {ThrowingLaw<std::logic_error>("test-logic", "a bug"), {}},
                     {ThrowingLaw<std::bad_alloc>("test-alloc", ""), {}}});
    Campaign campaign = ReadCampaign(SmallCampaign());
    const auto row_of = [&campaign](const std::string& law) {
      campaign.controllers = {{law, law, nlohmann::json::object()}};
      return RunCampaignRow(campaign, 0);
    };
    const RunRow refused = row_of("test-parameter");
    // MakeRunPlan names where the parameters came from: "<campaign>: controllers.<law>: ...".
    const std::string expected = "controllers.test-parameter: test-parameter: bad";
    if (refused.status != RowStatus::kInvalid || refused.reason.size() < expected.size() ||
        refused.reason.compare(refused.reason.size() - expected.size(), expected.size(),
                               expected) != 0) {
      std::fprintf(stderr, "no invalid row for a ParameterError: %s\n", refused.reason.c_str());
      std::_Exit(1);
    }
    try {
      row_of("test-logic");
      std::fprintf(stderr, "a std::logic_error became a row\n");
      std::_Exit(1);
    } catch (const std::logic_error& e) {
      std::fprintf(stderr, "propagated: %s\n", e.what());
    }
    try {
      row_of("test-alloc");
      std::fprintf(stderr, "a std::bad_alloc became a row\n");
      std::_Exit(1);
    } catch (const std::bad_alloc&) {
      std::fprintf(stderr, "propagated: bad_alloc\n");
    }
    std::_Exit(0);
  };
  EXPECT_EXIT(child(), ::testing::ExitedWithCode(0), "propagated: a bug\npropagated: bad_alloc");
}

}  // namespace
}  // namespace eodbench
