#include "bench/campaign/paired_runs.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <tuple>

#include "bench/campaign/results_folder.h"
#include "bench/io/files.h"
#include "bench/io/input_error.h"
#include "bench/io/json_reader.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<std::string_view> SplitCells(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(line.substr(start, comma == line.npos ? line.npos : comma - start));
    if (comma == line.npos) break;
    start = comma + 1;
  }
  return cells;
}

// Where a row came from, for messages: "results/a/runs.csv line 7".
struct Origin {
  std::string file;
  std::size_t line = 0;
  std::string Text() const { return file + " line " + std::to_string(line); }
};

// The columns of one file's header that this reads.
struct Columns {
  std::size_t count = 0;
  std::size_t sample = 0, scenario = 0, controller = 0, status = 0;
  std::vector<std::pair<std::string, std::size_t>> drawn;  // pointer columns: name, index
  std::vector<std::array<std::size_t, 3>> metrics;         // per compared metric, q1 … q3
};

Columns ReadHeader(std::string_view line, const std::string& file,
                   std::span<const ComparedMetric> metrics) {
  const std::vector<std::string_view> names = SplitCells(line);
  const auto find = [&](const std::string& name) {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) {
      throw InputError(file, "line 1 (the header)",
                       "expected a column '" + name +
                           "' (runs.csv's columns: campaigns/README.md, \"The outputs\")");
    }
    return static_cast<std::size_t>(it - names.begin());
  };
  Columns c;
  c.count = names.size();
  c.sample = find("sample");
  c.scenario = find("scenario");
  c.controller = find("controller");
  c.status = find("status");
  for (std::size_t k = c.controller + 1; k < c.status; ++k) {
    c.drawn.emplace_back(std::string(names[k]), k);
  }
  for (const ComparedMetric& m : metrics) {
    const std::string key(MetricKey(m.metric));
    c.metrics.push_back({find(key + "_q1"), find(key + "_q2"), find(key + "_q3")});
  }
  return c;
}

std::string Field(const Origin& at, std::string_view column) {
  return "line " + std::to_string(at.line) + ", column '" + std::string(column) + "'";
}

long long Sample(std::string_view cell, const Origin& at) {
  long long v = -1;
  const auto r = std::from_chars(cell.data(), cell.data() + cell.size(), v);
  if (cell.empty() || r.ec != std::errc() || r.ptr != cell.data() + cell.size() || v < 0) {
    throw InputError(at.file, Field(at, "sample"),
                     "expected a whole number ≥ 0, got '" + std::string(cell) + "'");
  }
  return v;
}

std::optional<double> Value(std::string_view cell, const Origin& at, const std::string& column) {
  if (cell.empty()) return std::nullopt;
  double v = 0.0;
  const auto r = std::from_chars(cell.data(), cell.data() + cell.size(), v);
  if (r.ec != std::errc() || r.ptr != cell.data() + cell.size() || !std::isfinite(v)) {
    throw InputError(at.file, Field(at, column),
                     "expected a finite number or an empty cell, got '" + std::string(cell) + "'");
  }
  return v;
}

// One (scenario, sample) seen so far: its drawn values, and the row of each controller.
struct Draw {
  std::map<std::string, std::pair<std::string, Origin>> drawn;         // pointer -> cell, where
  std::map<std::size_t, std::pair<std::vector<double>, Origin>> rows;  // controller -> values
};

class Reader {
 public:
  explicit Reader(std::span<const ComparedMetric> metrics) : metrics_(metrics) {}

  void Read(const fs::path& input) {
    std::error_code ec;
    const fs::path path = fs::is_directory(input, ec) ? input / "runs.csv" : input;
    const std::string file = path.string();
    CheckScenarioHashes(path.parent_path() / kCampaignMetaFile);
    const std::string text = ReadTextFile(path, kMaxTraceBytes);
    std::size_t position = 0, line_number = 0;
    std::optional<Columns> columns;
    while (position < text.size()) {
      std::size_t end = text.find('\n', position);
      if (end == std::string::npos) end = text.size();
      std::string_view line(text.data() + position, end - position);
      position = end + 1;
      ++line_number;
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      if (line.empty()) continue;
      if (!columns) {
        columns = ReadHeader(line, file, metrics_);
        continue;
      }
      Row(SplitCells(line), *columns, {file, line_number});
    }
    if (!columns) throw InputError(file, "line 1", "expected runs.csv's header, found nothing");
  }

  // A results folder's campaign.json (beside its runs.csv) says what each scenario simulated
  // (Campaign::scenario_hashes): a scenario name seen before with another hash is another
  // experiment under the same name, whose rows must not be paired. A runs.csv alone, or a
  // campaign.json from before the hashes, is not checked.
  void CheckScenarioHashes(const fs::path& meta) {
    std::error_code ec;
    if (!fs::is_regular_file(meta, ec)) return;
    const nlohmann::json j = ReadJsonFile(meta);
    if (!j.is_object() || !j.contains("scenario_hashes") || !j["scenario_hashes"].is_object()) {
      return;
    }
    for (const auto& [name, hash] : j["scenario_hashes"].items()) {
      if (!hash.is_string()) continue;
      const auto [seen, fresh] = scenario_hashes_.try_emplace(name, hash.get<std::string>(), meta);
      if (!fresh && seen->second.first != hash.get<std::string>()) {
        throw InputError(meta.string(), "scenario_hashes." + name,
                         "differs from " + seen->second.second.string() +
                             "'s: the two folders ran different scenarios (or models) under the "
                             "name '" +
                             name + "'; compare pairs only runs of the same scenario");
      }
    }
  }

  PairedRuns Finish(const std::string& inputs) {
    PairedRuns out;
    out.controllers = controllers_;
    bool any_pair = false;
    for (std::size_t s = 0; s < scenarios_.size(); ++s) {
      PairedScenario scenario;
      scenario.name = scenarios_[s];
      std::map<std::size_t, bool> present;
      for (const auto& [key, draw] : draws_) {
        if (key.first != s) continue;
        scenario.samples.push_back(key.second);
        for (const auto& [c, row] : draw.rows) present[c] = true;
      }
      for (const auto& [c, yes] : present) scenario.controllers.push_back(c);
      scenario.values.assign(scenario.controllers.size(),
                             std::vector<std::vector<double>>(metrics_.size()));
      for (const long long sample : scenario.samples) {
        const Draw& draw = draws_.at({s, sample});
        for (std::size_t k = 0; k < scenario.controllers.size(); ++k) {
          const auto it = draw.rows.find(scenario.controllers[k]);
          if (it == draw.rows.end()) Unpaired(draw, scenario, sample, scenario.controllers[k]);
          for (std::size_t m = 0; m < metrics_.size(); ++m) {
            scenario.values[k][m].push_back(it->second.first[m]);
          }
        }
      }
      any_pair = any_pair || scenario.controllers.size() >= 2;
      out.scenarios.push_back(std::move(scenario));
    }
    if (!any_pair) {
      throw InputError(inputs, "controller",
                       "expected rows of at least two controllers on one scenario to pair, "
                       "found " +
                           std::to_string(controllers_.size()) + " controller(s)");
    }
    return out;
  }

 private:
  std::map<std::string, std::pair<std::string, fs::path>> scenario_hashes_;  // name -> hash, file
  void Row(const std::vector<std::string_view>& cells, const Columns& c, const Origin& at) {
    if (cells.size() != c.count) {
      throw InputError(at.file, "line " + std::to_string(at.line),
                       "expected " + std::to_string(c.count) + " cells as in the header, got " +
                           std::to_string(cells.size()));
    }
    const long long sample = Sample(cells[c.sample], at);
    for (const auto& [column, k] :
         {std::pair{"scenario", c.scenario}, {"controller", c.controller}}) {
      if (cells[k].empty())
        throw InputError(at.file, Field(at, column), "expected a name, got none");
    }
    const std::size_t scenario = Index(scenarios_, cells[c.scenario]);
    const std::size_t controller = Index(controllers_, cells[c.controller]);
    const std::string_view status = cells[c.status];
    if (status != "ok" && status != "diverged" && status != "invalid") {
      throw InputError(at.file, Field(at, "status"),
                       "expected ok, diverged or invalid, got '" + std::string(status) + "'");
    }
    std::vector<double> values;
    for (std::size_t m = 0; m < metrics_.size(); ++m) {
      const std::string key(MetricKey(metrics_[m].metric));
      std::optional<double> sum = 0.0;
      for (int j = 0; j < 3; ++j) {
        const std::string column = key + "_q" + std::to_string(j + 1);
        const std::optional<double> v = Value(cells[c.metrics[m][j]], at, column);
        sum = sum && v ? std::optional<double>(*sum + *v) : std::nullopt;
      }
      values.push_back(status == "ok" && sum ? *sum : kNaN);
    }
    Draw& draw = draws_[{scenario, sample}];
    for (const auto& [name, k] : c.drawn) {
      const auto [it, inserted] = draw.drawn.try_emplace(name, std::string(cells[k]), at);
      if (!inserted && it->second.first != cells[k]) {
        throw InputError(at.file, Field(at, name),
                         "expected '" + it->second.first + "' as " + it->second.second.Text() +
                             " has for sample " + std::to_string(sample) + " of scenario " +
                             scenarios_[scenario] +
                             ": these runs were not drawn alike and cannot be paired");
      }
    }
    const auto [it, inserted] = draw.rows.try_emplace(controller, std::move(values), at);
    if (!inserted) {
      throw InputError(at.file, "line " + std::to_string(at.line),
                       "a second row for sample " + std::to_string(sample) + ", scenario " +
                           scenarios_[scenario] + ", controller " + controllers_[controller] +
                           " (the first is " + it->second.second.Text() +
                           "): rows cannot be paired twice");
    }
  }

  static std::size_t Index(std::vector<std::string>& names, std::string_view name) {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it != names.end()) return static_cast<std::size_t>(it - names.begin());
    names.emplace_back(name);
    return names.size() - 1;
  }

  [[noreturn]] void Unpaired(const Draw& draw, const PairedScenario& scenario, long long sample,
                             std::size_t controller) const {
    const Origin& other = draw.rows.begin()->second.second;
    throw InputError(other.file, Field(other, "sample"),
                     "sample " + std::to_string(sample) + " of scenario " + scenario.name +
                         " has a row for " + controllers_[draw.rows.begin()->first] +
                         " but none for " + controllers_[controller] +
                         " in any input: unpaired rows");
  }

  std::span<const ComparedMetric> metrics_;
  std::vector<std::string> scenarios_, controllers_;
  std::map<std::pair<std::size_t, long long>, Draw> draws_;
};

}  // namespace

PairedRuns ReadPairedRuns(const std::vector<fs::path>& inputs,
                          std::span<const ComparedMetric> metrics) {
  Reader reader(metrics);
  std::string names;
  for (const fs::path& input : inputs) {
    reader.Read(input);
    names += (names.empty() ? "" : ", ") + input.string();
  }
  return reader.Finish(names);
}

}  // namespace eodbench
