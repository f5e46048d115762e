#include "bench/report/claims.h"

#include <algorithm>
#include <limits>
#include <nlohmann/json.hpp>

#include "bench/io/format.h"

namespace eodbench {
namespace {

// Three decimals, "—" for a settling time that never came.
std::string Cell(const JointScore& joint, ClaimMetric metric) {
  if (!joint.Has(metric)) return "—";
  return FormatFixed(joint.Value(metric), 3);
}

bool Usable(const std::map<std::string, RunScore>& runs, const std::string& controller) {
  const auto it = runs.find(controller);
  return it != runs.end() && it->second.ok;
}

}  // namespace

std::string_view ClaimMetricKey(ClaimMetric metric) {
  switch (metric) {
    case ClaimMetric::kSettlingTime:
      return "settling_time";
    case ClaimMetric::kRmse:
      return "rmse";
    case ClaimMetric::kIae:
      return "iae";
    case ClaimMetric::kRmse10s:
      return "rmse_10s";
    case ClaimMetric::kIaePaper:
      return "iae_paper";
    case ClaimMetric::kSteadyRmse:
      return "steady_rmse";
    case ClaimMetric::kLimitCycle:
      return "limit_cycle";
    case ClaimMetric::kPeakDeviation:
      return "peak_deviation";
    case ClaimMetric::kRecoveryTime:
      return "recovery_time";
    case ClaimMetric::kChattering:
      return "chattering";
  }
  return "";
}

double JointScore::Value(ClaimMetric metric) const {
  constexpr double kNever = std::numeric_limits<double>::infinity();
  switch (metric) {
    case ClaimMetric::kSettlingTime:
      return settling_time.value_or(kNever);
    case ClaimMetric::kRmse:
      return rmse;
    case ClaimMetric::kIae:
      return iae;
    case ClaimMetric::kRmse10s:
      return rmse_10s;
    case ClaimMetric::kIaePaper:
      return iae_paper;
    case ClaimMetric::kSteadyRmse:
      return steady_rmse.value_or(kNever);
    case ClaimMetric::kLimitCycle:
      return limit_cycle;
    case ClaimMetric::kPeakDeviation:
      return peak_deviation;
    case ClaimMetric::kRecoveryTime:
      return recovery_time.value_or(kNever);
    case ClaimMetric::kChattering:
      return chattering;
  }
  return 0.0;
}

bool JointScore::Has(ClaimMetric metric) const {
  if (metric == ClaimMetric::kSettlingTime) return settling_time.has_value();
  if (metric == ClaimMetric::kSteadyRmse) return steady_rmse.has_value();
  if (metric == ClaimMetric::kRecoveryTime) return recovery_time.has_value();
  return true;
}

JointScore JointScoreOf(const JointMetrics& metrics) {
  const JointTrackingMetrics& m = metrics.tracking;
  JointScore score;
  score.settling_time = m.settling_time;
  score.rmse = m.rmse;
  score.iae = m.iae;
  score.rmse_10s = m.rmse_10s;
  score.iae_paper = m.iae_paper;
  score.steady_rmse = m.steady_rmse;
  score.limit_cycle = m.limit_cycle;
  score.recovery_time = 0.0;
  for (const DisturbanceMetrics& d : metrics.disturbances) {
    score.peak_deviation = std::max(score.peak_deviation, d.peak_deviation);
    if (!d.recovery_time) {
      score.recovery_time.reset();
    } else if (score.recovery_time) {
      score.recovery_time = std::max(*score.recovery_time, *d.recovery_time);
    }
  }
  score.chattering = metrics.control ? metrics.control->chattering : 0.0;
  return score;
}

std::span<const Claim> PaperClaims() {
  using enum ClaimKind;
  constexpr ClaimMetric kSettling = ClaimMetric::kSettlingTime;
  // The paper's RMSE and IAE columns are its 10 s window (reports/README.md): like with like.
  constexpr ClaimMetric kRmse = ClaimMetric::kRmse10s;
  constexpr ClaimMetric kIae = ClaimMetric::kIaePaper;
  static const std::vector<Claim> kClaims = {
      {"exp1-settling", "ABFTSMC has the shortest settling time on all three joints in exp1 (Table 4)",
       "exp1", kBest, {kSettling}, "abftsmc", "", {1, 2, 3}},
      {"exp1-accuracy", "ABFTSMC has the lowest RMSE and IAE on all three joints in exp1 (Table 5)",
       "exp1", kBest, {kRmse, kIae}, "abftsmc", "", {1, 2, 3}},
      {"exp1-rcsmc-faster-than-pid", "RCSMC converges faster than PID on all three joints in exp1",
       "exp1", kBetter, {kSettling}, "rcsmc", "pid", {1, 2, 3}},
      {"exp2-settling", "ABFTSMC has the shortest settling time on all three joints in exp2 (Table 6)",
       "exp2", kBest, {kSettling}, "abftsmc", "", {1, 2, 3}},
      {"exp2-accuracy", "ABFTSMC has the lowest RMSE and IAE on all three joints in exp2 (Table 7)",
       "exp2", kBest, {kRmse, kIae}, "abftsmc", "", {1, 2, 3}},
      {"exp3-settling", "ABFTSMC has the shortest settling time on all three joints in exp3 (Table 8)",
       "exp3", kBest, {kSettling}, "abftsmc", "", {1, 2, 3}},
      {"exp3-accuracy", "ABFTSMC has the lowest RMSE and IAE on all three joints with the 10 kg payload (Table 9)",
       "exp3", kBest, {kRmse, kIae}, "abftsmc", "", {1, 2, 3}},
      {"exp3-pid-q3", "With the payload, the PID's q3 never reaches the reference (Table 8's dash)",
       "exp3", kNeverSettles, {kSettling}, "pid", "", {3}},
      {"exp3-pid-most-affected", "With the payload, the PID is the worst of the three on q2 and q3 (RMSE)",
       "exp3", kWorst, {kRmse}, "pid", "", {2, 3}},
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
      const JointScore& mine = runs.at(claim.controller).joints[joint - 1];
      for (ClaimMetric metric : claim.metrics) {
        const std::string key(ClaimMetricKey(metric));
        if (claim.kind == ClaimKind::kNeverSettles) {
          holds = holds && !mine.Has(metric);
          add(q + " " + key + " " + Cell(mine, metric));
          continue;
        }
        std::string line = q + " " + key + ": " + claim.controller + " " + Cell(mine, metric);
        for (const std::string& rival : rivals) {
          const JointScore& theirs = runs.at(rival).joints[joint - 1];
          const bool ok = claim.kind == ClaimKind::kWorst
                              ? mine.Value(metric) > theirs.Value(metric)
                              : mine.Value(metric) < theirs.Value(metric);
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
  constexpr ClaimMetric kSettling = ClaimMetric::kSettlingTime;
  constexpr ClaimMetric kSteady = ClaimMetric::kSteadyRmse;
  constexpr ClaimMetric kCycle = ClaimMetric::kLimitCycle;
  constexpr ClaimMetric kRmse = ClaimMetric::kRmse;
  static const std::vector<Claim> kClaims = {
      {"small-steps-settling", "ABFTSMC settles fastest on all three joints after small steps",
       "precision-small-steps", kBest, {kSettling}, "abftsmc", "", {1, 2, 3}},
      {"small-steps-accuracy", "ABFTSMC has the lowest steady RMSE on all three joints after small steps",
       "precision-small-steps", kBest, {kSteady}, "abftsmc", "", {1, 2, 3}},
      {"small-steps-no-hunting", "ABFTSMC has the smallest limit cycle on all three joints after small steps",
       "precision-small-steps", kBest, {kCycle}, "abftsmc", "", {1, 2, 3}},
      {"small-steps-chattering", "ABFTSMC's command chatters least on all three joints (small steps)",
       "precision-small-steps", kBest, {ClaimMetric::kChattering}, "abftsmc", "", {1, 2, 3}},
      {"slow-tracking-accuracy", "ABFTSMC tracks a slow sinusoid with the lowest RMSE on all three joints",
       "precision-slow-tracking", kBest, {kRmse}, "abftsmc", "", {1, 2, 3}},
      {"knocks-deviation", "ABFTSMC is knocked the least far off its pose on all three joints",
       "precision-knocks", kBest, {ClaimMetric::kPeakDeviation}, "abftsmc", "", {1, 2, 3}},
      {"knocks-recovery", "ABFTSMC recovers from knocks fastest on all three joints",
       "precision-knocks", kBest, {ClaimMetric::kRecoveryTime}, "abftsmc", "", {1, 2, 3}},
      {"grab-accuracy", "ABFTSMC tracks with the lowest RMSE on all three joints when it grabs the package",
       "precision-grab", kBest, {kRmse}, "abftsmc", "", {1, 2, 3}},
      {"grab-pid-most-affected", "When it grabs the package, the PID is the worst of the three on q2 and q3 (RMSE)",
       "precision-grab", kWorst, {kRmse}, "pid", "", {2, 3}},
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
        run.joints[j].settling_time = e.settling_time.at(controller)[j];
        // The paper's columns are its 10 s window's (an inference, reports/README.md).
        run.joints[j].rmse_10s = e.rmse.at(controller)[j].value_or(0.0);
        run.joints[j].iae_paper = e.iae.at(controller)[j].value_or(0.0);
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
