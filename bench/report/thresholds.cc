#include "bench/report/thresholds.h"

#include <cmath>
#include <cstdio>

#include "bench/io/input_error.h"
#include "bench/io/json_reader.h"

namespace eodbench {
namespace {

using nlohmann::json;

constexpr const char* kGated[] = {"rmse", "iae", "settling_time"};

std::string Number(double x) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.6g", x);
  return buffer;
}

}  // namespace

json MakeThresholds(const json& tables, const ThresholdRule& rule) {
  json out;
  out["rule"] = "bound = measured * (1 + " + Number(rule.relative) + ") + floor; floors: rmse " +
                Number(rule.floor_rmse) + " deg, iae " + Number(rule.floor_iae) +
                " deg*s, settling_time " + Number(rule.floor_settling) +
                " s; a settling time that never settled has no bound";
  json bounds = json::object();
  for (const auto& [experiment, runs] : tables["experiments"].items()) {
    for (const auto& [controller, run] : runs.items()) {
      if (run["status"] != "ok") continue;
      for (const json& joint : run["joints"]) {
        const std::string q = "q" + std::to_string(joint["joint"].get<int>());
        for (const char* metric : kGated) {
          const json& v = joint[metric];
          if (v.is_null()) continue;
          const double floor = std::string(metric) == "rmse"  ? rule.floor_rmse
                               : std::string(metric) == "iae" ? rule.floor_iae
                                                              : rule.floor_settling;
          bounds[experiment][controller][q][metric] = v.get<double>() * (1 + rule.relative) + floor;
        }
      }
    }
  }
  out["thresholds"] = bounds;
  return out;
}

std::vector<std::string> CheckThresholds(const json& thresholds, const json& tables,
                                         const std::string& file) {
  if (!thresholds.is_object() || !thresholds.contains("thresholds") ||
      !thresholds["thresholds"].is_object()) {
    throw InputError(file, "thresholds", "expected an object {\"<experiment>\": {\"<controller>\": {\"q1\": {\"rmse\": bound, ...}}}}");
  }
  if (!tables.is_object() || !tables.contains("experiments") || !tables["experiments"].is_object()) {
    throw InputError("--results", "experiments", "expected a tables.json written by eodbench tables");
  }
  std::vector<std::string> failures;
  const json& experiments = tables["experiments"];
  for (const auto& [experiment, controllers] : thresholds["thresholds"].items()) {
    if (!controllers.is_object()) {
      throw InputError(file, "thresholds." + experiment, "expected an object of controllers");
    }
    for (const auto& [controller, joints] : controllers.items()) {
      const std::string who = experiment + " " + controller;
      if (!experiments.contains(experiment) || !experiments[experiment].contains(controller)) {
        failures.push_back(who + ": no result");
        continue;
      }
      const json& run = experiments[experiment][controller];
      if (run["status"] != "ok") {
        failures.push_back(who + ": " + run["status"].get<std::string>());
        continue;
      }
      if (!joints.is_object()) {
        throw InputError(file, "thresholds." + experiment + "." + controller, "expected an object of joints q1..q3");
      }
      for (const auto& [q, metrics] : joints.items()) {
        const std::string field = "thresholds." + experiment + "." + controller + "." + q;
        if (q.size() != 2 || q[0] != 'q' || q[1] < '1' || q[1] > '3' || !metrics.is_object()) {
          throw InputError(file, field, "expected a joint q1, q2 or q3 mapping metric -> bound");
        }
        const json& joint = run["joints"][q[1] - '1'];
        for (const auto& [metric, bound] : metrics.items()) {
          const double limit = CheckedNumber(bound, file, field + "." + metric, 0.0, 1e12, "");
          if (!joint.contains(metric)) {
            throw InputError(file, field + "." + metric, "unknown metric");
          }
          const json& value = joint[metric];
          if (value.is_null()) {
            failures.push_back(who + " " + q + " " + metric + " is null (never settled), bound " + Number(limit));
          } else if (value.get<double>() > limit) {
            failures.push_back(who + " " + q + " " + metric + " " + Number(value.get<double>()) +
                               " > " + Number(limit));
          }
        }
      }
    }
  }
  return failures;
}

}  // namespace eodbench
