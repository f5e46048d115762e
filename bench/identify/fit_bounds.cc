// The identification's bounds, target and points (identify.h): what it searches, what it fits
// to and how a point is written into a scenario, and how a profile's range is read.
#include <algorithm>

#include "bench/identify/identify.h"
#include "bench/io/format.h"
#include "bench/io/input_error.h"
#include "bench/io/json_reader.h"
#include "bench/report/paper.h"

namespace eodbench {

std::array<FitBound, kFitDimensions> PhysicalFitBounds() {
  std::array<FitBound, kFitDimensions> bounds;
  for (int k = 0; k < kFitDimensions; ++k) {
    const EffectRange& physical = EffectInfo(kFitEffects[k]).physical;
    bounds[k] = {physical.min, physical.max};
  }
  return bounds;
}

std::vector<int> PhysicalLatencyGrid() {
  const EffectRange& physical = EffectInfo(kFitLatency).physical;
  std::vector<int> grid;
  for (int d = static_cast<int>(physical.min); d <= static_cast<int>(physical.max); ++d)
    grid.push_back(d);
  return grid;
}

FitBounds ParseFitBounds(const nlohmann::json& json, const std::string& file) {
  FitBounds bounds;
  if (!json.is_object()) throw InputError(file, "", "expected a JSON object of bounds");
  const EffectEntry& latency = EffectInfo(kFitLatency);
  for (const auto& item : json.items()) {
    // Not a structured binding: clang (the fuzz build) does not capture one in a lambda.
    const std::string& key = item.key();
    const nlohmann::json& value = item.value();
    const auto it = std::find_if(kFitEffects.begin(), kFitEffects.end(),
                                 [&](Effect e) { return EffectInfo(e).key == key; });
    if (it != kFitEffects.end()) {
      const size_t k = static_cast<size_t>(it - kFitEffects.begin());
      const EffectEntry& effect = EffectInfo(*it);
      const std::string range =
          FormatRange(effect.legal.min, effect.legal.max, std::string(effect.unit));
      if (!value.is_array() || value.size() != 2 || !value[0].is_number() ||
          !value[1].is_number()) {
        throw InputError(file, key,
                         "expected [lower, upper] within " + range + ", got " + Describe(value));
      }
      const double lo = value[0].get<double>();
      const double hi = value[1].get<double>();
      if (!(lo >= effect.legal.min && hi <= effect.legal.max && lo <= hi)) {
        throw InputError(file, key,
                         "expected lower <= upper within " + range + ", got [" + FormatExact(lo) +
                             ", " + FormatExact(hi) + "]");
      }
      bounds.continuous[k] = {lo, hi};
    } else if (key == latency.key) {
      const std::string range = "whole numbers in [" + FormatExact(latency.legal.min) + ", " +
                                FormatExact(latency.legal.max) + "]";
      if (!value.is_array() || value.empty()) {
        throw InputError(file, key,
                         "expected a non-empty array of " + range + ", got " + Describe(value));
      }
      bounds.latency.clear();
      for (const auto& d : value) {
        if (!d.is_number_integer() ||
            !latency.legal.Contains(static_cast<double>(d.get<long long>()))) {
          throw InputError(file, key, "expected " + range + ", got " + Describe(d));
        }
        bounds.latency.push_back(static_cast<int>(d.get<long long>()));
      }
      std::sort(bounds.latency.begin(), bounds.latency.end());
      bounds.latency.erase(std::unique(bounds.latency.begin(), bounds.latency.end()),
                           bounds.latency.end());
    } else {
      std::string known;
      for (Effect e : kFitEffects) known += std::string(EffectInfo(e).key) + ", ";
      throw InputError(file, key,
                       "unknown key: expected one of " + known + std::string(latency.key));
    }
  }
  return bounds;
}

FitBounds ReadFitBounds(const std::filesystem::path& path) {
  return ParseFitBounds(ReadJsonFile(path), path.string());
}

FitNumbers PaperTarget(const std::filesystem::path& paper_file) {
  const PaperTables paper = ReadPaperTables(paper_file);
  const PaperExperiment* exp1 = paper.Find("exp1");
  if (exp1 == nullptr) {
    throw InputError(paper_file.string(), "experiments.exp1",
                     "expected the paper's exp1 (Tables 4-5)");
  }
  FitNumbers target{};
  for (int j = 0; j < kJoints; ++j) {
    const auto settling = exp1->settling_time.at("abftsmc")[j];
    const auto rmse = exp1->rmse.at("abftsmc")[j];
    const std::string field = "experiments.exp1.*.abftsmc[" + std::to_string(j) + "]";
    if (!settling || !(*settling > 0.0) || !rmse || !(*rmse > 0.0)) {
      throw InputError(paper_file.string(), field,
                       "expected a positive settling time and RMSE to fit on");
    }
    target[j] = *settling;
    target[3 + j] = *rmse;
  }
  return target;
}

nlohmann::json WithPoint(nlohmann::json document, const FitPoint& point) {
  WritePoint(document, point);
  return document;
}

void SetPoint(const FitPoint& point, PlantEffects& plant, SensorConfig& sensors) {
  for (int k = 0; k < kFitDimensions; ++k) SetEffect(kFitEffects[k], point.x[k], plant, sensors);
  SetEffect(kFitLatency, point.latency, plant, sensors);
}

std::string RangeVerdict(double identified_min, double identified_max, const FitBound& searched,
                         const EffectRange& prior, bool flat) {
  if (!(searched.lower < searched.upper)) return "held fixed";
  if (flat) return "flat: not identified";
  if (identified_min <= prior.min && identified_max >= prior.max) return "not identified";
  const bool at_lower = identified_min <= searched.lower;
  const bool at_upper = identified_max >= searched.upper;
  if (at_lower && at_upper) return "flat: not identified";
  if (at_lower) return "bounded above only";
  if (at_upper) return "bounded below only";
  return "identified";
}

}  // namespace eodbench
