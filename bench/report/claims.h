#ifndef EODBENCH_BENCH_REPORT_CLAIMS_H_
#define EODBENCH_BENCH_REPORT_CLAIMS_H_

#include <array>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "bench/metrics/metric_table.h"
#include "bench/metrics/metrics.h"
#include "bench/report/paper.h"
#include "controllers/common/types.h"

namespace eodbench {

// The paper's claims (its section VI) as typed values, judged on any table of scores: ours or
// the paper's own numbers.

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
  // What it compares (bench/metrics/metric_table.h). A joint that never settled is worse than
  // any that did, and so is one without a steady window.
  std::vector<Metric> metrics;
  std::string controller;
  std::string other;        // kBetter only
  std::vector<int> joints;  // 1-based
};

// One run's metrics, per joint. The paper's numbers (PaperScores) fill only the metrics of its
// tables: settling_time, and RMSE and IAE as it computed them, which are our rmse_10s and
// iae_paper.
struct RunScore {
  bool ok = false;  // false: diverged, nothing to compare
  std::array<JointMetrics, kJoints> joints{};
};

// experiment -> controller -> scores.
using ScoreTable = std::map<std::string, std::map<std::string, RunScore>>;

struct ClaimVerdict {
  std::string id;
  std::string text;
  std::optional<bool> holds;  // empty: a run it depends on is missing or diverged
  std::string evidence;  // the numbers it was judged on, e.g. "q1 rmse: abftsmc 1.371, pid 1.367"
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
