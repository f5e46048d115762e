#include "bench/report/paper.h"

#include <nlohmann/json.hpp>

#include "bench/io/input_error.h"
#include "bench/io/json_reader.h"

namespace eodbench {
namespace {

constexpr double kMaxPaperValue = 1e6;

PaperRow ReadRow(const nlohmann::json& value, const std::string& file, const std::string& field,
                 bool nulls_allowed, const std::string& unit) {
  if (!value.is_array() || value.size() != static_cast<size_t>(kJoints)) {
    throw InputError(file, field,
                     "expected an array of 3 values (q1, q2, q3), got " + Describe(value));
  }
  PaperRow row;
  for (int j = 0; j < kJoints; ++j) {
    const std::string element = field + "[" + std::to_string(j) + "]";
    if (value[j].is_null()) {
      if (!nulls_allowed) {
        throw InputError(file, element, "expected a number in [0, 1e+06] " + unit + ", got null");
      }
      continue;
    }
    row[j] = CheckedNumber(value[j], file, element, 0.0, kMaxPaperValue, unit);
  }
  return row;
}

std::map<std::string, PaperRow> ReadTable(JsonObjectReader& experiment, const std::string& key,
                                          bool nulls_allowed, const std::string& unit) {
  JsonObjectReader table(experiment.Required(key), experiment.file(), experiment.FieldPath(key));
  std::map<std::string, PaperRow> rows;
  for (const char* controller : kPaperControllers) {
    rows[controller] = ReadRow(table.Required(controller), experiment.file(),
                               table.FieldPath(controller), nulls_allowed, unit);
  }
  table.Finish();
  return rows;
}

nlohmann::json RowJson(const PaperRow& row) {
  nlohmann::json out = nlohmann::json::array();
  for (const std::optional<double>& v : row) out.push_back(v ? nlohmann::json(*v) : nullptr);
  return out;
}

}  // namespace

const PaperExperiment* PaperTables::Find(std::string_view experiment) const {
  for (const PaperExperiment& e : experiments) {
    if (e.name == experiment) return &e;
  }
  return nullptr;
}

PaperTables ParsePaperTables(const nlohmann::json& json, const std::string& file) {
  PaperTables paper;
  JsonObjectReader top(json, file, "");
  paper.source = top.StringOr("source", "");
  const nlohmann::json& experiments = top.Required("experiments");
  if (!experiments.is_object() || experiments.empty()) {
    top.Fail("experiments",
             "expected an object {\"exp1\": {...}, ...}, got " + Describe(experiments));
  }
  for (const auto& [name, value] : experiments.items()) {
    JsonObjectReader e(value, file, "experiments." + name);
    PaperExperiment experiment;
    experiment.name = name;
    experiment.table_settling = static_cast<int>(e.Integer("table_settling", 1, 100));
    experiment.table_errors = static_cast<int>(e.Integer("table_errors", 1, 100));
    experiment.settling_time = ReadTable(e, "settling_time", true, "s");
    experiment.rmse = ReadTable(e, "rmse", false, "deg");
    experiment.iae = ReadTable(e, "iae", false, "deg s");
    e.Finish();
    paper.experiments.push_back(std::move(experiment));
  }
  top.Finish();
  return paper;
}

PaperTables ReadPaperTables(const std::filesystem::path& path) {
  return ParsePaperTables(ReadJsonFile(path), path.string());
}

nlohmann::json PaperExperimentsJson(const PaperTables& paper) {
  nlohmann::json out = nlohmann::json::object();
  for (const PaperExperiment& e : paper.experiments) {
    nlohmann::json& j = out[e.name];
    j["table_settling"] = e.table_settling;
    j["table_errors"] = e.table_errors;
    for (const auto& [key, table] : {std::pair{"settling_time", &e.settling_time},
                                     std::pair{"rmse", &e.rmse}, std::pair{"iae", &e.iae}}) {
      for (const auto& [controller, row] : *table) j[key][controller] = RowJson(row);
    }
  }
  return out;
}

}  // namespace eodbench
