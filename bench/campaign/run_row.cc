#include "bench/campaign/run_row.h"

#include <algorithm>
#include <charconv>
#include <stdexcept>

#include "bench/io/format.h"

namespace eodbench {
namespace {

std::string Cell(const nlohmann::json& value) {
  if (value.is_number()) return FormatExact(value.get<double>());
  if (value.is_string()) return value.get<std::string>();
  return value.dump();
}

std::vector<std::string_view> Split(std::string_view line) {
  std::vector<std::string_view> cells;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    cells.push_back(
        line.substr(start, comma == std::string_view::npos ? line.npos : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return cells;
}

std::optional<double> Number(std::string_view cell) {
  if (cell.empty()) return std::nullopt;
  double value = 0.0;
  const auto result = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  if (result.ec != std::errc() || result.ptr != cell.data() + cell.size()) {
    throw std::invalid_argument("'" + std::string(cell) + "' is not a number");
  }
  return value;
}

long long Integer(std::string_view cell) {
  long long value = 0;
  const auto result = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  if (cell.empty() || result.ec != std::errc() || result.ptr != cell.data() + cell.size()) {
    throw std::invalid_argument("'" + std::string(cell) + "' is not a whole number");
  }
  return value;
}

size_t IndexOf(std::string_view name, const std::vector<std::string>& names, const char* what) {
  for (size_t k = 0; k < names.size(); ++k) {
    if (names[k] == name) return k;
  }
  throw std::invalid_argument("unknown " + std::string(what) + " '" + std::string(name) + "'");
}

}  // namespace

std::span<const Metric> RunRowMetrics() {
  static const std::vector<Metric> kMetrics = MetricsWith(&MetricInfo::joint_key);
  return kMetrics;
}

std::size_t RunRowColumn(Metric metric) {
  const std::span<const Metric> metrics = RunRowMetrics();
  const auto it = std::find(metrics.begin(), metrics.end(), metric);
  if (it == metrics.end()) {
    throw std::invalid_argument("'" + std::string(MetricKey(metric)) +
                                "' is not a column of runs.csv");
  }
  return static_cast<std::size_t>(it - metrics.begin());
}

std::span<const Metric> RunRowToolMetrics() {
  static const std::vector<Metric> kMetrics = MetricsIn(MetricScope::kTool);
  return kMetrics;
}

std::size_t RunRowToolColumn(Metric metric) {
  const std::span<const Metric> metrics = RunRowToolMetrics();
  const auto it = std::find(metrics.begin(), metrics.end(), metric);
  if (it == metrics.end()) {
    throw std::invalid_argument("'" + std::string(MetricKey(metric)) +
                                "' is not a tool column of runs.csv");
  }
  return static_cast<std::size_t>(it - metrics.begin());
}

std::string_view RowStatusName(RowStatus status) {
  switch (status) {
    case RowStatus::kOk:
      return "ok";
    case RowStatus::kDiverged:
      return "diverged";
    case RowStatus::kInvalid:
      return "invalid";
    case RowStatus::kCrashed:
      return "crashed";
    case RowStatus::kTimedOut:
      return "timed_out";
  }
  return "invalid";
}

void FillRunRowMetrics(const std::vector<JointMetrics>& joints, const ToolMetrics& tool,
                       const FailureCriterion& criterion, RunRow& row) {
  const std::span<const Metric> metrics = RunRowMetrics();
  row.metrics.assign(metrics.size(), {});
  row.failed = false;
  const bool by_joint = criterion.kind == FailureCriterion::Kind::kJoint;
  for (int j = 0; j < kJoints && j < static_cast<int>(joints.size()); ++j) {
    for (size_t k = 0; k < metrics.size(); ++k) {
      row.metrics[k][j] = MetricValue(metrics[k], joints[j]);
    }
    const JointTrackingMetrics& t = joints[j].tracking;
    const bool unsettled = t.measured_segments > 0 && !t.settling_time;
    row.failed = row.failed || unsettled || (by_joint && t.limit_cycle > kLimitCycleFailure);
  }
  row.tool.clear();
  for (const Metric m : RunRowToolMetrics()) row.tool.push_back(MetricValue(m, tool));
  if (!by_joint) row.failed = row.failed || tool.limit_cycle > criterion.tool_limit_cycle_mm;
}

std::string RunRowHeader(const Campaign& campaign) {
  std::string header = "run,sample,scenario,controller";
  for (const VariedField& f : campaign.vary) header += "," + f.pointer;
  header += ",status,failed";
  for (const Metric m : RunRowMetrics()) {
    const std::string key(MetricKey(m));
    for (int j = 1; j <= kJoints; ++j) header += "," + key + "_q" + std::to_string(j);
  }
  for (const Metric m : RunRowToolMetrics()) header += "," + std::string(MetricKey(m));
  return header + ",reason";
}

std::string FormatRunRow(const Campaign& campaign, const RunRow& row) {
  std::string line = std::to_string(row.run) + "," + std::to_string(row.sample) + "," +
                     campaign.scenarios[row.scenario].name + "," +
                     campaign.controllers[row.controller].label;
  for (const nlohmann::json& v : row.values) line += "," + Cell(v);
  line += "," + std::string(RowStatusName(row.status)) + (row.failed ? ",1" : ",0");
  for (size_t k = 0; k < RunRowMetrics().size(); ++k) {
    for (int j = 0; j < kJoints; ++j) {
      line += ",";
      if (k < row.metrics.size() && row.metrics[k][j]) line += FormatExact(*row.metrics[k][j]);
    }
  }
  for (size_t k = 0; k < RunRowToolMetrics().size(); ++k) {
    line += ",";
    if (k < row.tool.size() && row.tool[k]) line += FormatExact(*row.tool[k]);
  }
  std::string reason = row.reason;
  for (char& c : reason) {
    if (c == ',' || c == '\n' || c == '\r') c = c == ',' ? ';' : ' ';
  }
  return line + "," + reason;
}

RunRow ParseRunRow(const Campaign& campaign, std::string_view line) {
  const std::vector<std::string_view> cells = Split(line);
  const size_t metrics = RunRowMetrics().size() * kJoints + RunRowToolMetrics().size();
  const size_t expected = 4 + campaign.vary.size() + 2 + metrics + 1;
  if (cells.size() != expected) {
    throw std::invalid_argument("expected " + std::to_string(expected) + " cells, got " +
                                std::to_string(cells.size()));
  }
  RunRow row;
  row.run = Integer(cells[0]);
  row.sample = Integer(cells[1]);
  std::vector<std::string> scenarios, controllers;
  for (const CampaignScenario& s : campaign.scenarios) scenarios.push_back(s.name);
  for (const CampaignController& c : campaign.controllers) controllers.push_back(c.label);
  row.scenario = IndexOf(cells[2], scenarios, "scenario");
  row.controller = IndexOf(cells[3], controllers, "controller");
  size_t k = 4;
  for (size_t f = 0; f < campaign.vary.size(); ++f, ++k) {
    double number = 0.0;
    const std::string_view cell = cells[k];
    const auto r = std::from_chars(cell.data(), cell.data() + cell.size(), number);
    if (!cell.empty() && r.ec == std::errc() && r.ptr == cell.data() + cell.size()) {
      row.values.emplace_back(number);
    } else {
      row.values.emplace_back(std::string(cell));
    }
  }
  const std::string_view status = cells[k++];
  if (status == "ok") {
    row.status = RowStatus::kOk;
  } else if (status == "diverged") {
    row.status = RowStatus::kDiverged;
  } else if (status == "invalid") {
    row.status = RowStatus::kInvalid;
  } else if (status == "crashed") {
    row.status = RowStatus::kCrashed;
  } else if (status == "timed_out") {
    row.status = RowStatus::kTimedOut;
  } else {
    throw std::invalid_argument("unknown status '" + std::string(status) + "'");
  }
  const std::string_view failed = cells[k++];
  if (failed != "0" && failed != "1") throw std::invalid_argument("failed must be 0 or 1");
  row.failed = failed == "1";
  row.metrics.assign(RunRowMetrics().size(), {});
  for (size_t m = 0; m < RunRowMetrics().size(); ++m) {
    for (int j = 0; j < kJoints; ++j) row.metrics[m][j] = Number(cells[k++]);
  }
  row.tool.assign(RunRowToolMetrics().size(), {});
  for (size_t m = 0; m < RunRowToolMetrics().size(); ++m) row.tool[m] = Number(cells[k++]);
  row.reason = std::string(cells[k]);
  const long long expected_run = (row.sample * static_cast<long long>(campaign.scenarios.size()) +
                                  static_cast<long long>(row.scenario)) *
                                     static_cast<long long>(campaign.controllers.size()) +
                                 static_cast<long long>(row.controller);
  if (row.run != expected_run || row.sample < 0 || row.sample >= campaign.samples) {
    throw std::invalid_argument("run " + std::to_string(row.run) +
                                " does not match its sample, scenario and controller");
  }
  return row;
}

std::optional<double> SumOverJoints(const RunRow& row, Metric metric) {
  const std::span<const Metric> metrics = RunRowMetrics();
  const auto it = std::find(metrics.begin(), metrics.end(), metric);
  const size_t k = static_cast<size_t>(it - metrics.begin());
  if (it == metrics.end() || k >= row.metrics.size()) return std::nullopt;
  double sum = 0.0;
  for (int j = 0; j < kJoints; ++j) {
    if (!row.metrics[k][j]) return std::nullopt;
    sum += *row.metrics[k][j];
  }
  return sum;
}

}  // namespace eodbench
