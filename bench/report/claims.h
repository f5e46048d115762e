#ifndef EODBENCH_BENCH_REPORT_CLAIMS_H_
#define EODBENCH_BENCH_REPORT_CLAIMS_H_

#include <array>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "bench/metrics/metrics.h"
#include "bench/report/paper.h"
#include "controllers/common/types.h"

namespace eodbench {

// The paper's claims (its section VI) as typed values, judged on any table of scores: ours or
// the paper's own numbers.

// What a claim compares (bench/metrics/metrics.h defines each). A joint that never settled
// is worse than any that did, and so is one without a steady window.
enum class ClaimMetric {
  kSettlingTime,  // s
  kRmse,          // deg, whole run (eq. 49)
  kIae,           // deg s, whole run (eq. 49)
  kRmse10s,       // deg, the paper's apparent 10 s window
  kIaePaper,      // sqrt(∫ e² dt) over that window: the paper's apparent IAE
  kSteadyRmse,    // deg, after the transients
  kLimitCycle,    // deg, peak to peak over each segment's last 2 s
  kPeakDeviation, // deg, the largest of the joint's knocks
  kRecoveryTime,  // s, the slowest recovery from the joint's knocks (never: infinity)
  kChattering,    // V/s, the command's total variation per second
};

// The metric's key in tables.json and in the evidence text, e.g. "settling_time", "rmse_10s".
std::string_view ClaimMetricKey(ClaimMetric metric);

enum class ClaimKind {
  kBest,          // `controller` beats every other paper controller on every metric and joint
  kWorst,         // `controller` is worse than every other paper controller
  kBetter,        // `controller` beats `other`
  kNeverSettles,  // `controller`'s settling time is empty (the paper's dash) on the joints
};

struct Claim {
  std::string id;          // e.g. "exp1-settling"
  std::string text;        // the claim in words
  std::string experiment;  // the scenario it is judged on
  ClaimKind kind = ClaimKind::kBest;
  std::vector<ClaimMetric> metrics;
  std::string controller;
  std::string other;        // kBetter only
  std::vector<int> joints;  // 1-based
};

// One run's scores, per joint. The paper's tables give settling_time, and RMSE and IAE as
// it computed them, which are our rmse_10s and iae_paper (PaperScores).
struct JointScore {
  std::optional<double> settling_time;  // s; empty = never settled
  double rmse = 0.0;                    // deg
  double iae = 0.0;                     // deg s
  double rmse_10s = 0.0;                // deg
  double iae_paper = 0.0;               // deg s^(1/2)
  std::optional<double> steady_rmse;    // deg; empty = no steady window
  double limit_cycle = 0.0;             // deg
  double peak_deviation = 0.0;          // deg; 0 without knocks
  std::optional<double> recovery_time;  // s; empty = some knock never recovered (0 without)
  double chattering = 0.0;              // V/s
  // The value compared; an empty optional compares as infinity.
  double Value(ClaimMetric metric) const;
  // Whether the metric has a value (false: settling time never came, no steady window).
  bool Has(ClaimMetric metric) const;
};

struct RunScore {
  bool ok = false;  // false: diverged, nothing to compare
  std::array<JointScore, kJoints> joints{};
};

// The scores of one joint's metrics.
JointScore JointScoreOf(const JointMetrics& metrics);

// experiment -> controller -> scores.
using ScoreTable = std::map<std::string, std::map<std::string, RunScore>>;

struct ClaimVerdict {
  std::string id;
  std::string text;
  std::optional<bool> holds;  // empty: a run it depends on is missing or diverged
  std::string evidence;       // the numbers it was judged on, e.g. "q1 rmse: abftsmc 1.371, pid 1.367"
};

// The nine claims of the paper's section VI about Tables 4-9.
std::span<const Claim> PaperClaims();

// The paper's claims (fast settling, accuracy, robustness to disturbances and to the payload,
// a chattering-free command) judged where the paper has no table: on the precision suite's
// scenarios (precision-small-steps, -slow-tracking, -knocks, -grab), after the transient.
std::span<const Claim> PrecisionClaims();

std::vector<ClaimVerdict> EvaluateClaims(std::span<const Claim> claims, const ScoreTable& scores);

// The paper's own numbers as scores.
ScoreTable PaperScores(const PaperTables& paper);

// {"id", "claim", "holds" (true, false or null), "evidence"}
nlohmann::json ClaimVerdictJson(const ClaimVerdict& verdict);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_REPORT_CLAIMS_H_
