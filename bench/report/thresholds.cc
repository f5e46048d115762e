#include "bench/report/thresholds.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "bench/io/format.h"
#include "bench/io/input_error.h"
#include "bench/io/json_reader.h"
#include "controllers/common/types.h"

namespace eodbench {
namespace {

using nlohmann::json;

constexpr double kMaxBound = 1e12;
constexpr double kMaxRelative = 10.0;

// Both documents are user input (--thresholds, --results): every access below is checked,
// and a failure names the file and the dotted path of the field. No operator[] or at() on a
// parsed document: on a const json a missing key is undefined behaviour.

std::string Join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

const json& Object(const json& value, const std::string& file, const std::string& path,
                   const std::string& expected) {
  if (!value.is_object()) {
    throw InputError(file, path.empty() ? "top level" : path,
                     "expected " + expected + ", got " + Describe(value));
  }
  return value;
}

// The member, or nullptr; `object` is an object.
const json* Find(const json& object, const std::string& key) {
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

// A tables.json field eodbench tables always writes.
const json& TablesMember(const json& object, const std::string& key, const std::string& file,
                         const std::string& path) {
  Object(object, file, path, "an object");
  if (const json* v = Find(object, key)) return *v;
  throw InputError(file, Join(path, key),
                   "is missing; expected a tables.json written by eodbench tables");
}

std::string Status(const json& run, const std::string& file, const std::string& path) {
  const json& status = TablesMember(run, "status", file, path);
  if (!status.is_string()) {
    throw InputError(file, path + ".status", "expected a string, got " + Describe(status));
  }
  return status.get<std::string>();
}

// run.joints: kJoints objects, the i-th with "joint": i + 1, as eodbench tables writes them.
const json& Joints(const json& run, const std::string& file, const std::string& path) {
  const json& joints = TablesMember(run, "joints", file, path);
  bool ok = joints.is_array() && joints.size() == static_cast<size_t>(kJoints);
  for (size_t i = 0; ok && i < joints.size(); ++i) {
    const json* joint = joints[i].is_object() ? Find(joints[i], "joint") : nullptr;
    ok = joint != nullptr && joint->is_number_integer() && *joint == i + 1;
  }
  if (!ok) {
    throw InputError(file, path + ".joints",
                     "expected [{\"joint\": 1, ...}, {\"joint\": 2, ...}, {\"joint\": 3, ...}]");
  }
  return joints;
}

void CheckRule(const ThresholdRule& rule) {
  if (!(rule.relative >= 0.0 && rule.relative <= kMaxRelative)) {  // NaN fails both
    throw InputError("command line", "--relative",
                     "expected a number in " + FormatRange(0.0, kMaxRelative, "") + ", got " +
                         FormatExact(rule.relative));
  }
  for (double floor : {rule.floor_rmse, rule.floor_iae, rule.floor_settling, rule.floor_steady}) {
    if (!(floor >= 0.0 && floor <= 1e6)) {
      throw InputError("command line", "threshold floor",
                       "expected a number in [0, 1e+06], got " + FormatExact(floor));
    }
  }
}

std::string Number(double x) { return FormatSignificant(x, 6); }

const std::string kExpectedThresholds =
    "an object {\"thresholds\": {\"<experiment>\": {\"<controller>\": {\"q1\": {\"rmse\": "
    "bound, ...}}}}}";

// thresholds.thresholds, checked to be an object of objects.
const json& Bounds(const json& thresholds, const std::string& file) {
  if (!thresholds.is_object()) {
    throw InputError(file, "thresholds",
                     "expected " + kExpectedThresholds + ", got " + Describe(thresholds));
  }
  const json* bounds = Find(thresholds, "thresholds");
  if (bounds == nullptr)
    throw InputError(file, "thresholds", "is missing; expected " + kExpectedThresholds);
  Object(*bounds, file, "thresholds", "an object of experiments");
  for (const auto& [experiment, controllers] : bounds->items()) {
    Object(controllers, file, "thresholds." + experiment, "an object of controllers");
  }
  return *bounds;
}

}  // namespace

double ThresholdRule::Floor(Metric metric) const {
  switch (metric) {
    case Metric::kRmse:
      return floor_rmse;
    case Metric::kIae:
      return floor_iae;
    case Metric::kSettlingTime:
      return floor_settling;
    case Metric::kSteadyRmse:
    case Metric::kLimitCycle:
      return floor_steady;
    default:
      break;
  }
  throw std::logic_error("the thresholds have no floor for '" + std::string(MetricKey(metric)) +
                         "', which the metric table marks gated");
}

json MakeThresholds(const json& tables, const ThresholdRule& rule, const std::string& tables_file) {
  CheckRule(rule);
  json out;
  out["rule"] = "bound = measured * (1 + " + Number(rule.relative) + ") + floor; floors: rmse " +
                Number(rule.floor_rmse) + " deg, iae " + Number(rule.floor_iae) +
                " deg*s, settling_time " + Number(rule.floor_settling) +
                " s, steady_rmse and "
                "limit_cycle " +
                Number(rule.floor_steady) +
                " deg; a null metric (never settled, "
                "no steady window) has no bound";
  json bounds = json::object();
  const json& experiments = Object(TablesMember(tables, "experiments", tables_file, ""),
                                   tables_file, "experiments", "an object of experiments");
  for (const auto& [experiment, runs] : experiments.items()) {
    const std::string at = "experiments." + experiment;
    Object(runs, tables_file, at, "an object of controllers");
    for (const auto& [controller, run] : runs.items()) {
      const std::string path = at + "." + controller;
      if (Status(run, tables_file, path) != "ok") continue;
      const json& joints = Joints(run, tables_file, path);
      for (size_t i = 0; i < joints.size(); ++i) {
        const std::string joint_path = path + ".joints[" + std::to_string(i) + "]";
        const std::string q = "q" + std::to_string(i + 1);
        for (const Metric gated : MetricsWith(&MetricInfo::gated)) {
          const std::string metric(MetricKey(gated));
          const json& v = TablesMember(joints[i], metric, tables_file, joint_path);
          if (v.is_null()) continue;
          const double floor = rule.Floor(gated);
          // So that the bound stays within what CheckThresholds accepts.
          const double max = (kMaxBound - floor) / (1 + rule.relative);
          const double measured =
              CheckedNumber(v, tables_file, joint_path + "." + metric, 0.0, max, "");
          bounds[experiment][controller][q][metric] = measured * (1 + rule.relative) + floor;
        }
      }
    }
  }
  out["thresholds"] = bounds;
  return out;
}

std::vector<std::string> CheckThresholds(const json& thresholds, const json& tables,
                                         const std::string& file, const std::string& tables_file) {
  const json* bounds = &Bounds(thresholds, file);
  const json& experiments = Object(TablesMember(tables, "experiments", tables_file, ""),
                                   tables_file, "experiments", "an object of experiments");
  std::vector<std::string> failures;
  for (const auto& [experiment, controllers] : bounds->items()) {
    const std::string at = "thresholds." + experiment;
    Object(controllers, file, at, "an object of controllers");
    const json* runs = Find(experiments, experiment);
    if (runs != nullptr)
      Object(*runs, tables_file, "experiments." + experiment, "an object of controllers");
    for (const auto& [controller, joints] : controllers.items()) {
      const std::string who = experiment + " " + controller;
      const json* run = runs != nullptr ? Find(*runs, controller) : nullptr;
      if (run == nullptr) {
        failures.push_back(who + ": no result (the thresholds bound it; " + tables_file +
                           " has no such run)");
        continue;
      }
      const std::string path = "experiments." + experiment + "." + controller;
      const std::string status = Status(*run, tables_file, path);
      if (status != "ok") {
        failures.push_back(who + ": " + status);
        continue;
      }
      Object(joints, file, at + "." + controller, "an object of joints q1..q3");
      const json& run_joints = Joints(*run, tables_file, path);
      for (const auto& [q, metrics] : joints.items()) {
        const std::string field = at + "." + controller + "." + q;
        if (q.size() != 2 || q[0] != 'q' || q[1] < '1' || q[1] > '3' || !metrics.is_object()) {
          throw InputError(file, field, "expected a joint q1, q2 or q3 mapping metric -> bound");
        }
        const size_t index = static_cast<size_t>(q[1] - '1');
        const json& joint = run_joints[index];
        for (const auto& [metric, bound] : metrics.items()) {
          const double limit = CheckedNumber(bound, file, field + "." + metric, 0.0, kMaxBound, "");
          const json* value = Find(joint, metric);
          if (value == nullptr) throw InputError(file, field + "." + metric, "unknown metric");
          if (value->is_null()) {
            failures.push_back(who + " " + q + " " + metric +
                               " is null (never settled or no steady window), bound " +
                               Number(limit));
            continue;
          }
          const double measured = CheckedNumber(
              *value, tables_file, path + ".joints[" + std::to_string(index) + "]." + metric, 0.0,
              kMaxBound, "");
          if (measured > limit) {
            failures.push_back(who + " " + q + " " + metric + " " + Number(measured) + " > " +
                               Number(limit));
          }
        }
      }
    }
  }
  return failures;
}

std::vector<std::string> UngatedRuns(const json& thresholds, const json& tables,
                                     const std::string& file, const std::string& tables_file) {
  const json& bounds = Bounds(thresholds, file);
  const json& experiments = Object(TablesMember(tables, "experiments", tables_file, ""),
                                   tables_file, "experiments", "an object of experiments");
  std::vector<std::string> ungated;
  for (const auto& [experiment, runs] : experiments.items()) {
    Object(runs, tables_file, "experiments." + experiment, "an object of controllers");
    const json* gated = Find(bounds, experiment);
    for (const auto& [controller, run] : runs.items()) {
      if (gated == nullptr || Find(*gated, controller) == nullptr) {
        ungated.push_back(experiment + " " + controller);
      }
    }
  }
  return ungated;
}

json SelectControllers(const json& made, const std::vector<std::string>& controllers,
                       const std::string& flag) {
  json selected = made;
  json& bounds = selected["thresholds"];
  for (const std::string& controller : controllers) {
    bool found = false;
    for (const auto& [experiment, runs] : bounds.items())
      found = found || runs.contains(controller);
    if (!found) {
      throw InputError("command line", flag,
                       "'" + controller +
                           "' has no bound to derive: the results have no run of it "
                           "that finished ok");
    }
  }
  json kept = json::object();
  for (const auto& [experiment, runs] : bounds.items()) {
    for (const std::string& controller : controllers) {
      if (runs.contains(controller)) kept[experiment][controller] = runs[controller];
    }
  }
  bounds = kept;
  return selected;
}

json MergeThresholds(const json& existing, const json& selected,
                     const std::vector<std::string>& controllers, const std::string& file) {
  Bounds(existing, file);
  const json* rule = Find(existing, "rule");
  if (rule == nullptr || *rule != selected["rule"]) {
    throw InputError(file, "rule",
                     "expected the rule of these bounds, \"" + selected["rule"].get<std::string>() +
                         "\", got " + (rule == nullptr ? std::string("none") : rule->dump()) +
                         "; merge with the margin the file was made with (--relative)");
  }
  json merged = existing;
  json& bounds = merged["thresholds"];
  for (auto& [experiment, runs] : bounds.items()) {
    for (const std::string& controller : controllers) runs.erase(controller);
  }
  for (const auto& [experiment, runs] : selected["thresholds"].items()) {
    for (const auto& [controller, joints] : runs.items()) bounds[experiment][controller] = joints;
  }
  // An experiment left without any controller is dropped, as MakeThresholds would write it.
  for (auto it = bounds.begin(); it != bounds.end();) {
    it = it->empty() ? bounds.erase(it) : std::next(it);
  }
  return merged;
}

}  // namespace eodbench
