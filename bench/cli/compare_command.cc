// eodbench compare RUNS...: the paired comparison of a campaign summary (campaigns/README.md,
// "The statistics") on one or more results folders or runs.csv files, rows paired by
// (scenario, sample) between controllers.
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "bench/campaign/paired_runs.h"
#include "bench/cli/commands.h"
#include "bench/io/files.h"
#include "bench/io/input_error.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct CompareArgs {
  std::vector<fs::path> inputs;
  std::vector<std::string> metrics;
  fs::path json_out;
  std::uint64_t seed = 0;
  int resamples = kBootstrapResamples;
};

std::vector<ComparedMetric> ChosenMetrics(const std::vector<std::string>& keys) {
  if (keys.empty()) {
    return {{Metric::kIae, false},
            {Metric::kRmse, false},
            {Metric::kSteadyRmse, false},
            {Metric::kLimitCycle, false}};
  }
  std::vector<ComparedMetric> metrics;
  for (const std::string& key : keys) {
    const Metric m = Translate<std::invalid_argument>({"command line", "--metric", ""}, [&] {
      return MetricFromKey(key, &MetricInfo::joint_key);
    });
    for (const ComparedMetric& seen : metrics) {
      if (seen.metric == m) {
        throw InputError("command line", "--metric", "'" + key + "' is given twice");
      }
    }
    metrics.push_back({m, false});
  }
  return metrics;
}

void Compare(const CompareArgs& args) {
  const std::vector<ComparedMetric> metrics = ChosenMetrics(args.metrics);
  const PairedRuns runs = ReadPairedRuns(args.inputs, metrics);
  const BootstrapSettings bootstrap{args.seed, args.resamples};
  json out;
  json inputs = json::array(), keys = json::array(), scenarios = json::array();
  for (const fs::path& input : args.inputs) inputs.push_back(input.string());
  for (const ComparedMetric& m : metrics) keys.push_back(std::string(MetricKey(m.metric)));
  std::cout << "# Paired comparison\n\nInputs: ";
  for (std::size_t k = 0; k < args.inputs.size(); ++k) {
    std::cout << (k ? ", " : "") << "`" << args.inputs[k].string() << "`";
  }
  std::cout << ". Each metric summed over the three joints; d = A − B over the samples where "
               "both runs finished (ok) with a value (negative: A lower, i.e. better); bootstrap "
               "seed "
            << args.seed << ", " << args.resamples
            << " resamples; Holm over every pair × metric of a scenario (≈: the signed-rank "
               "test's normal approximation). campaigns/README.md defines every figure.\n\n";
  for (const PairedScenario& s : runs.scenarios) {
    std::vector<std::vector<std::vector<double>>> values = s.values;
    std::vector<std::string> labels;
    for (const std::size_t c : s.controllers) labels.push_back(runs.controllers[c]);
    const std::vector<PairedComparison> pairs = CompareControllers(values, metrics, bootstrap);
    json pair_json = json::array();
    for (const PairedComparison& p : pairs) {
      json blocks = json::array();
      for (const PairedBlock& b : p.blocks) {
        blocks.push_back(PairedBlockJson(b, labels[p.a], labels[p.b]));
      }
      pair_json.push_back({{"a", labels[p.a]}, {"b", labels[p.b]}, {"paired", blocks}});
    }
    scenarios.push_back({{"scenario", s.name},
                         {"samples", s.samples.size()},
                         {"controllers", labels},
                         {"pairs", pair_json}});
    std::cout << "## " << s.name << "\n\n";
    if (pairs.empty()) {
      std::cout << "Only " << (labels.empty() ? "no controller" : labels[0])
                << " has rows here: nothing to pair.\n\n";
      continue;
    }
    std::cout << PairedMarkdown(pairs, labels) << "\n";
  }
  out["inputs"] = inputs;
  out["metrics"] = keys;
  out["paired_settings"] = {{"bootstrap_seed", args.seed},
                            {"bootstrap_resamples", args.resamples},
                            {"confidence", 0.95},
                            {"family", "every pair x metric of the scenario"}};
  out["scenarios"] = scenarios;
  if (!args.json_out.empty()) WriteFileAtomically(args.json_out, out.dump(2) + "\n", "--json");
}

}  // namespace

void AddCompareCommand(CLI::App& app) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* compare = app.add_subcommand(
      "compare",
      "Paired statistics of controllers on the same samples, from campaign results folders or "
      "runs.csv files (bootstrap interval, Wilcoxon and sign tests with Holm, effect sizes)");
  compare->add_option("runs", args->inputs, "Results folders (DIR/runs.csv) or runs.csv files")
      ->required();
  compare->add_option("--metric", args->metrics,
                      "A metric to compare, summed over the joints (repeatable; default: iae, "
                      "rmse, steady_rmse, limit_cycle)");
  compare->add_option("--json", args->json_out, "Also write the comparison as JSON to FILE");
  compare->add_option("--seed", args->seed, "The bootstrap's seed (default 0)");
  compare->add_option("--resamples", args->resamples, "Bootstrap resamples (default 10000)")
      ->check(CLI::Range(100, 1000000));
  compare->callback([args] { Compare(*args); });
}

}  // namespace eodbench
