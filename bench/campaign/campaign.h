#ifndef EODBENCH_BENCH_CAMPAIGN_CAMPAIGN_H_
#define EODBENCH_BENCH_CAMPAIGN_CAMPAIGN_H_

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bench/metrics/metric_table.h"
#include "bench/runner/provenance.h"
#include "bench/runner/run_plan.h"

namespace eodbench {

// A robustness campaign (campaigns/README.md): base scenarios, controllers, a number of
// samples, a seed, and the scenario fields to vary, each with a distribution. Sample i of a
// campaign is the same plant for every controller (common random numbers), so controllers
// are compared in pairs on the same draws.

// How one field is drawn (campaigns/README.md gives the formulas).
struct Distribution {
  enum class Kind { kUniform, kLogUniform, kNormal, kChoice };
  Kind kind = Kind::kUniform;
  double a = 0.0;                   // uniform, loguniform: lower bound; normal: mean
  double b = 0.0;                   // uniform, loguniform: upper bound; normal: standard deviation
  std::optional<double> clip_low;   // normal only
  std::optional<double> clip_high;  // normal only
  std::vector<nlohmann::json> choices;  // choice only: numbers or strings
};

// A scenario field (a JSON pointer into the scenario, e.g. "/plant/backlash_deg/1") and how
// it is drawn.
struct VariedField {
  std::string pointer;
  Distribution distribution;
};

// One controller of a campaign: a law of the catalog under a label (unique in the campaign),
// with optional parameter overrides on top of what `eodbench run` would use, given in the entry
// ("params") or in a parameter file ("params_file", the format `--params` reads).
struct CampaignController {
  std::string label;                                     // the name in runs.csv and the summary
  std::string law;                                       // a catalog name, e.g. "pid"
  nlohmann::json parameters = nlohmann::json::object();  // overrides, as --params
  std::filesystem::path params_file{};  // where `parameters` were read from; empty: the entry
};

struct CampaignScenario {
  std::string name;            // the file's stem, unique in the campaign
  std::filesystem::path path;  // where it was found (FindBesideOrDataFile)
  nlohmann::json source;       // the file as read
};

// When a finished run counts as failed (campaigns/README.md, "criterion"): always if a joint
// never settled; then, with kTool, if the tool's limit cycle (tool_limit_cycle, mm) exceeds
// tool_limit_cycle_mm, with kJoint, if a joint's limit cycle exceeds kLimitCycleFailure (deg,
// run_row.h). A diverged run fails under either.
struct FailureCriterion {
  enum class Kind { kTool, kJoint };
  Kind kind = Kind::kTool;
  double tool_limit_cycle_mm = 2.2;  // mm, kTool only: two encoder counts at full reach
};

// With the joint criterion, a joint limit-cycling above this (deg, peak to peak) fails a run.
inline constexpr double kLimitCycleFailure = 0.5;

// The default tool threshold and the bounds a campaign may set it within (mm).
inline constexpr double kToolLimitCycleFailureMm = FailureCriterion{}.tool_limit_cycle_mm;
inline constexpr double kMinToolLimitCycleMm = 0.001;
inline constexpr double kMaxToolLimitCycleMm = 1000.0;

// "tool" or "joint".
std::string_view FailureCriterionName(FailureCriterion::Kind kind);

struct Campaign {
  std::string file;  // as given, for messages
  std::string description;
  std::vector<CampaignScenario> scenarios;
  std::vector<CampaignController> controllers;
  long long samples = 0;
  std::uint64_t seed = 0;
  std::vector<std::pair<std::string, nlohmann::json>> set;  // fixed overrides, in key order
  std::vector<VariedField> vary;                            // in pointer order
  Metric score = Metric::kIae;  // the metric (summed over the joints) of the pairwise comparison
  FailureCriterion criterion;   // when a run counts as failed
  // What the campaign's runs read, as (what, SHA-256 hex) in a fixed order: eodbench's
  // version, the campaign file and each base scenario (their JSON re-serialised with sorted
  // keys), every file each scenario's model reads (the MJCF, its <include>s, meshes,
  // textures), the plugin library of each law it runs, and each controller's parameter file
  // (its JSON re-serialised). A results folder keeps it (campaign.json) and is refused, naming
  // what changed, by a campaign whose identity differs.
  std::vector<std::pair<std::string, std::string>> identity;
  std::string hash;                // SHA-256 of `identity`, one "what<TAB>digest" line each
  std::vector<FileDigest> inputs;  // the campaign, scenario and model files, for provenance
  // Per scenario (in `scenarios` order): SHA-256 of what its runs simulate before the draws, its
  // JSON (sorted keys), the campaign's `set` and the digest of every file its model reads.
  // campaign.json keeps them; `eodbench compare` pairs two folders' rows of one scenario name
  // only when these agree.
  std::vector<std::string> scenario_hashes;

  // runs in the campaign: samples x scenarios x controllers.
  long long Runs() const;
};

// How a run of `controller` is built (MakeRunPlan): its law, with the campaign entry's
// "params" (or its parameter file's) applied last. Points into `campaign`, which must outlive
// it.
ControllerRequest CampaignRequest(const Campaign& campaign, const CampaignController& controller);

// Documented bounds.
inline constexpr long long kMaxSamples = 10'000'000;

// Reads and validates a campaign file: the schema (unknown keys are errors), the scenarios
// (each parsed as `eodbench run` would), the controllers (catalog names, parameter overrides
// and parameter files checked), and every varied field: each pointer is applied to each base
// scenario at the ends of its distribution's range and the result validated as a scenario, so
// a pointer into nothing, a value a scenario refuses or a normal distribution that needs a clip
// is an InputError naming the campaign file and the field ("vary./payload_mass: ...") before
// anything runs. The files it names (scenarios, parameter files) are found beside it, else in
// eodbench's data folder (FindBesideOrDataFile); one found in neither is an InputError naming
// the field and every place tried.
Campaign ReadCampaign(const std::filesystem::path& path);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_CAMPAIGN_CAMPAIGN_H_
