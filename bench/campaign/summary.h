#ifndef EODBENCH_BENCH_CAMPAIGN_SUMMARY_H_
#define EODBENCH_BENCH_CAMPAIGN_SUMMARY_H_

#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "bench/campaign/campaign.h"
#include "bench/campaign/paired_comparison.h"
#include "bench/campaign/run_row.h"
#include "bench/campaign/statistics.h"

namespace eodbench {

// What a campaign says, per scenario x controller and per pair of controllers
// (campaigns/README.md defines every figure).
struct CampaignCell {
  std::size_t scenario = 0;
  std::size_t controller = 0;
  long long runs = 0;     // samples
  long long invalid = 0;  // samples whose scenario was refused (not counted below)
  long long diverged = 0;
  long long failures = 0;  // diverged, or failed the campaign's criterion (campaign.h)
  Share failure_share;     // failures / valid runs, with its 95 % interval
  Distributional score;    // campaign.score summed over the joints, over the ok runs
  // per metric of RunRowMetrics() (k) and joint (j): metrics[k][j], over the ok runs that
  // have a value
  std::vector<std::array<Distributional, kJoints>> metrics;
  // per tool metric of RunRowToolMetrics() (k): tool[k], over the ok runs that have a value
  std::vector<Distributional> tool;
};

struct CampaignPair {
  std::size_t scenario = 0;
  std::size_t a = 0;  // controller indices, a < b
  std::size_t b = 0;
  // The share of samples where a's score beats b's (a failed or diverged run loses to one that
  // did not; two failures, or equal scores, count half), over the samples valid for both.
  Share a_beats_b;
  // The same on the score alone, over the samples where both runs finished (ok, with a
  // score), failed or not: what the pair says when both fail (a plant on which every
  // controller limit-cycles makes a_beats_b one half whatever the scores).
  Share a_beats_b_finished;
  // Per metric of SummaryComparedMetrics(campaign.score): the paired statistics of a − b over
  // the samples where both finished (ok) with a value, Holm-corrected over every pair × metric
  // of the scenario (paired_comparison.h).
  std::vector<PairedBlock> paired;
};

struct CampaignSummary {
  std::vector<CampaignCell> cells;  // scenario-major, then controller
  std::vector<CampaignPair> pairs;
};

// The bootstrap of a campaign's paired intervals: seeded with the campaign's seed.
BootstrapSettings SummaryBootstrap(const Campaign& campaign);

// Reads the rows through `row(run)` one group at a time, so memory grows with the samples of
// one scenario x controller, not with the whole campaign.
CampaignSummary Summarize(const Campaign& campaign, const std::function<RunRow(long long)>& row);

nlohmann::json SummaryJson(const Campaign& campaign, const CampaignSummary& summary);
std::string SummaryMarkdown(const Campaign& campaign, const CampaignSummary& summary);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_CAMPAIGN_SUMMARY_H_
