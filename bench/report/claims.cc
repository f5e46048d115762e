#include "bench/report/claims.h"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "bench/io/format.h"

namespace eodbench {
namespace {

// Three decimals, "—" for a settling time that never came.
std::string Cell(const JointMetrics& joint, Metric metric) {
  const std::optional<double> value = MetricValue(metric, joint);
  return value ? FormatFixed(*value, 3) : "—";
}

bool Usable(const std::map<std::string, RunScore>& runs, const std::string& controller) {
  const auto it = runs.find(controller);
  return it != runs.end() && it->second.ok;
}

}  // namespace

std::span<const Claim> PaperClaims() {
  using enum ClaimKind;
  constexpr Metric kSettling = Metric::kSettlingTime;
  // The paper's RMSE and IAE columns are its 10 s window (reports/README.md): like with like.
  constexpr Metric kRmse = Metric::kRmse10s;
  constexpr Metric kIae = Metric::kIaePaper;
  static const std::vector<Claim> kClaims = {
      {"exp1-settling",
       "ABFTSMC has the shortest settling time on all three joints in exp1 (Table 4)",
       "exp1",
       kBest,
       {kSettling},
       "abftsmc",
       "",
       {1, 2, 3}},
      {"exp1-accuracy",
       "ABFTSMC has the lowest RMSE and IAE on all three joints in exp1 (Table 5)",
       "exp1",
       kBest,
       {kRmse, kIae},
       "abftsmc",
       "",
       {1, 2, 3}},
      {"exp1-rcsmc-faster-than-pid",
       "RCSMC converges faster than PID on all three joints in exp1",
       "exp1",
       kBetter,
       {kSettling},
       "rcsmc",
       "pid",
       {1, 2, 3}},
      {"exp2-settling",
       "ABFTSMC has the shortest settling time on all three joints in exp2 (Table 6)",
       "exp2",
       kBest,
       {kSettling},
       "abftsmc",
       "",
       {1, 2, 3}},
      {"exp2-accuracy",
       "ABFTSMC has the lowest RMSE and IAE on all three joints in exp2 (Table 7)",
       "exp2",
       kBest,
       {kRmse, kIae},
       "abftsmc",
       "",
       {1, 2, 3}},
      {"exp3-settling",
       "ABFTSMC has the shortest settling time on all three joints in exp3 (Table 8)",
       "exp3",
       kBest,
       {kSettling},
       "abftsmc",
       "",
       {1, 2, 3}},
      {"exp3-accuracy",
       "ABFTSMC has the lowest RMSE and IAE on all three joints with the 10 kg payload (Table 9)",
       "exp3",
       kBest,
       {kRmse, kIae},
       "abftsmc",
       "",
       {1, 2, 3}},
      {"exp3-pid-q3",
       "With the payload, the PID's q3 never reaches the reference (Table 8's dash)",
       "exp3",
       kNeverSettles,
       {kSettling},
       "pid",
       "",
       {3}},
      {"exp3-pid-most-affected",
       "With the payload, the PID is the worst of the three on q2 and q3 (RMSE)",
       "exp3",
       kWorst,
       {kRmse},
       "pid",
       "",
       {2, 3}},
  };
  return kClaims;
}

std::vector<ClaimVerdict> EvaluateClaims(std::span<const Claim> claims, const ScoreTable& scores) {
  std::vector<ClaimVerdict> verdicts;
  for (const Claim& claim : claims) {
    ClaimVerdict verdict{claim.id, claim.text, std::nullopt, ""};
    const auto experiment = scores.find(claim.experiment);
    bool known = experiment != scores.end();
    const std::map<std::string, RunScore> none;
    const std::map<std::string, RunScore>& runs = known ? experiment->second : none;
    known = known && Usable(runs, claim.controller) &&
            (claim.kind != ClaimKind::kBetter || Usable(runs, claim.other));
    std::vector<std::string> rivals;
    if (claim.kind == ClaimKind::kBetter) {
      rivals = {claim.other};
    } else if (claim.kind != ClaimKind::kNeverSettles) {
      for (const char* rival : kPaperControllers) {
        if (rival == claim.controller) continue;
        rivals.push_back(rival);
        known = known && Usable(runs, rival);
      }
    }
    if (!known) {
      verdict.evidence = "a run it depends on is missing or diverged";
      verdicts.push_back(verdict);
      continue;
    }
    bool holds = true;
    std::string evidence;
    auto add = [&evidence](const std::string& line) {
      evidence += (evidence.empty() ? "" : "; ") + line;
    };
    for (int joint : claim.joints) {
      const std::string q = "q" + std::to_string(joint);
      const JointMetrics& mine = runs.at(claim.controller).joints[joint - 1];
      for (Metric metric : claim.metrics) {
        const std::string key(MetricKey(metric));
        const std::optional<double> my_value = MetricValue(metric, mine);
        if (claim.kind == ClaimKind::kNeverSettles) {
          holds = holds && !my_value;
          add(q + " " + key + " " + Cell(mine, metric));
          continue;
        }
        std::string line = q + " " + key + ": " + claim.controller + " " + Cell(mine, metric);
        for (const std::string& rival : rivals) {
          const JointMetrics& theirs = runs.at(rival).joints[joint - 1];
          const std::optional<double> their_value = MetricValue(metric, theirs);
          const bool ok = claim.kind == ClaimKind::kWorst
                              ? MetricBetter(metric, their_value, my_value)
                              : MetricBetter(metric, my_value, their_value);
          holds = holds && ok;
          line += ", " + rival + " " + Cell(theirs, metric);
        }
        add(line);
      }
    }
    verdict.holds = holds;
    verdict.evidence = evidence;
    verdicts.push_back(verdict);
  }
  return verdicts;
}

std::span<const Claim> PrecisionClaims() {
  using enum ClaimKind;
  constexpr Metric kSettling = Metric::kSettlingTime;
  constexpr Metric kSteady = Metric::kSteadyRmse;
  constexpr Metric kCycle = Metric::kLimitCycle;
  constexpr Metric kRmse = Metric::kRmse;
  static const std::vector<Claim> kClaims = {
      {"small-steps-settling",
       "ABFTSMC settles fastest on all three joints after small steps",
       "precision-small-steps",
       kBest,
       {kSettling},
       "abftsmc",
       "",
       {1, 2, 3}},
      {"small-steps-accuracy",
       "ABFTSMC has the lowest steady RMSE on all three joints after small steps",
       "precision-small-steps",
       kBest,
       {kSteady},
       "abftsmc",
       "",
       {1, 2, 3}},
      {"small-steps-no-hunting",
       "ABFTSMC has the smallest limit cycle on all three joints after small steps",
       "precision-small-steps",
       kBest,
       {kCycle},
       "abftsmc",
       "",
       {1, 2, 3}},
      {"small-steps-chattering",
       "ABFTSMC's command chatters least on all three joints (small steps)",
       "precision-small-steps",
       kBest,
       {Metric::kChattering},
       "abftsmc",
       "",
       {1, 2, 3}},
      {"slow-tracking-accuracy",
       "ABFTSMC tracks a slow sinusoid with the lowest RMSE on all three joints",
       "precision-slow-tracking",
       kBest,
       {kRmse},
       "abftsmc",
       "",
       {1, 2, 3}},
      {"knocks-deviation",
       "ABFTSMC is knocked the least far off its pose on all three joints",
       "precision-knocks",
       kBest,
       {Metric::kPeakDeviation},
       "abftsmc",
       "",
       {1, 2, 3}},
      {"knocks-recovery",
       "ABFTSMC recovers from knocks fastest on all three joints",
       "precision-knocks",
       kBest,
       {Metric::kRecoveryTime},
       "abftsmc",
       "",
       {1, 2, 3}},
      {"grab-accuracy",
       "ABFTSMC tracks with the lowest RMSE on all three joints when it grabs the package",
       "precision-grab",
       kBest,
       {kRmse},
       "abftsmc",
       "",
       {1, 2, 3}},
      {"grab-pid-most-affected",
       "When it grabs the package, the PID is the worst of the three on q2 and q3 (RMSE)",
       "precision-grab",
       kWorst,
       {kRmse},
       "pid",
       "",
       {2, 3}},
  };
  return kClaims;
}

ScoreTable PaperScores(const PaperTables& paper) {
  ScoreTable scores;
  for (const PaperExperiment& e : paper.experiments) {
    for (const char* controller : kPaperControllers) {
      RunScore& run = scores[e.name][controller];
      run.ok = true;
      for (int j = 0; j < kJoints; ++j) {
        JointTrackingMetrics& tracking = run.joints[j].tracking;
        tracking.settling_time = e.settling_time.at(controller)[j];
        // The paper's columns are its 10 s window's (an inference, reports/README.md).
        tracking.rmse_10s = e.rmse.at(controller)[j].value_or(0.0);
        tracking.iae_paper = e.iae.at(controller)[j].value_or(0.0);
      }
    }
  }
  return scores;
}

nlohmann::json ClaimVerdictJson(const ClaimVerdict& verdict) {
  return {{"id", verdict.id},
          {"claim", verdict.text},
          {"holds", verdict.holds ? nlohmann::json(*verdict.holds) : nlohmann::json(nullptr)},
          {"evidence", verdict.evidence}};
}

}  // namespace eodbench
