#ifndef EODBENCH_BENCH_IDENTIFY_DEFAULT_ARM_H_
#define EODBENCH_BENCH_IDENTIFY_DEFAULT_ARM_H_

// What `eodbench identify --write-scenarios` writes besides the real-arm experiments: the
// default real arm into the precision suite, and the identified ranges into the evidence
// campaign (bench/identify/README.md, "What --write-scenarios writes").

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "bench/identify/identify.h"

namespace eodbench {

// The text of a scenario file `text` (its key order kept) with `plant`, `sensors` and
// `controllers` replaced by those of `default_arm` (the fitted real-arm exp1): the precision
// suite runs on the default real arm, with the gains tuned on it.
std::string DefaultArmScenarioText(std::string_view text, const std::string& file,
                                   const nlohmann::json& default_arm);

// The text of a campaign file `text` with every draw of a fitted effect (a `vary` pointer into
// plant.<key> or sensors.latency_samples of kFitEffects or kFitLatency) replaced by its
// identified range: uniform over [identified_min, identified_max] (to the scenario files'
// decimals, outwards), and for the latency a choice of the grid latencies whose profile is
// within the fit's threshold (FitResult::threshold).
// Every other draw is kept. std::invalid_argument if the campaign draws none of them.
std::string EvidenceCampaignText(std::string_view text, const std::string& file,
                                 const FitResult& fit);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_IDENTIFY_DEFAULT_ARM_H_
