#include "bench/report/tables.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "bench/io/demand.h"
#include "bench/io/files.h"
#include "bench/io/input_error.h"
#include "bench/metrics/metrics_json.h"
#include "bench/runner/batch.h"
#include "bench/runner/controller_setup.h"
#include "bench/runner/run_report.h"

namespace eodbench {
namespace {

using nlohmann::json;

json RunJson(const TableRun& run) {
  json e;
  e["status"] = RunStatusName(run.status);
  if (run.status != RunStatus::kOk) {
    e["failure"] = {{"time", run.failure_time}, {"reason", run.failure_reason}};
    e["joints"] = nullptr;
    e["tool"] = nullptr;
    return e;
  }
  e["joints"] = run.joints;
  e["tool"] = run.tool ? json(*run.tool) : json(nullptr);
  e["parameters"] = ParametersToJson(run.parameters);
  return e;
}

// The metrics whose keys tables.json holds: each joint's and the tool's, and the pulses' when a
// run had any (a joint's "disturbances").
std::vector<Metric> MetricsInTables(const Tables& tables) {
  bool pulses = false;
  for (const TableRun& run : tables.runs) {
    for (const JointMetrics& joint : run.joints) pulses = pulses || !joint.disturbances.empty();
  }
  std::vector<Metric> metrics;
  for (const MetricInfo& info : Metrics()) {
    if (info.joint_key || info.scope == MetricScope::kTool || pulses)
      metrics.push_back(info.metric);
  }
  return metrics;
}

}  // namespace

std::string_view SectionKindName(SectionKind kind) {
  return kind == SectionKind::kPaper ? "paper" : "precision";
}

std::vector<TablesSection> DefaultSections(const std::filesystem::path& scenarios) {
  return {
      {"The paper's experiments on the ideal plant",
       SectionKind::kPaper,
       {scenarios / "exp1.json", scenarios / "exp2.json", scenarios / "exp3.json"},
       "ideal"},
      {"The paper's experiments on the real-arm profile",
       SectionKind::kPaper,
       {scenarios / "real-arm/exp1.json", scenarios / "real-arm/exp2.json",
        scenarios / "real-arm/exp3.json"},
       "real-arm"},
      {"The precision suite (real arm, 10 kg)",
       SectionKind::kPrecision,
       {scenarios / "precision/small-steps.json", scenarios / "precision/slow-tracking.json",
        scenarios / "precision/knocks.json", scenarios / "precision/grab.json"},
       "real-arm"},
  };
}

ParamsSource SectionParams(const TablesOptions& options, const TablesSection& section,
                           const std::string& controller) {
  if (const auto given = options.params.find(controller); given != options.params.end())
    return {"--params", given->second};
  if (const auto own = section.params.find(controller); own != section.params.end())
    return own->second;
  return {};
}

Tables BuildTables(const TablesOptions& options, const PaperTables& paper) {
  std::vector<PreparedScenario> prepared;
  for (const TablesSection& section : options.sections) {
    for (const auto& path : section.scenarios) prepared.push_back(PrepareScenario(path));
  }
  return BuildTables(options, paper, prepared);
}

Tables BuildTables(const TablesOptions& options, const PaperTables& paper,
                   const std::vector<PreparedScenario>& scenarios) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  // Check every input before running anything: one name per scenario, every controller
  // buildable.
  Tables tables;
  for (size_t s = 0; s < scenarios.size(); ++s) {
    const Scenario& scenario = scenarios[s].scenario;
    for (size_t k = 0; k < s; ++k) {
      if (tables.scenarios[k] == scenario.name) {
        throw InputError(scenario.file, "name",
                         "another scenario of these tables (" + scenarios[k].scenario.file +
                             ") has the name '" + scenario.name +
                             "'; results are keyed by "
                             "name, so give one of them its own \"name\"");
      }
    }
    tables.scenarios.push_back(scenario.name);
    tables.papers.push_back(paper.Find(scenario.paper) != nullptr ? scenario.paper : "");
    tables.descriptions.push_back(scenario.description);
  }
  if (scenarios.empty())
    throw InputError("command line", "--scenarios", "expected at least one scenario");
  for (const auto& [name, file] : options.params) {
    if (std::find(options.controllers.begin(), options.controllers.end(), name) ==
        options.controllers.end()) {
      throw InputError(
          "command line", "--params " + name + "=" + file.string(),
          "'" + name + "' is not one of the tables' controllers; expected one of --controllers");
    }
  }
  // The requests of each scenario: its section's parameter sources.
  std::vector<std::vector<ControllerRequest>> requests;
  std::vector<std::vector<ParamsSource>> sources;  // per section, per controller
  for (const TablesSection& section : options.sections) {
    std::vector<ControllerRequest> section_requests;
    sources.emplace_back();
    for (const std::string& name : options.controllers) {
      sources.back().push_back(SectionParams(options, section, name));
      section_requests.push_back({.law = name, .params_file = sources.back().back().file});
    }
    for (size_t k = 0; k < section.scenarios.size(); ++k) requests.push_back(section_requests);
  }
  EODBENCH_DEMAND(requests.size() == scenarios.size(), "one prepared scenario per section entry");
  // Every controller builds with each section's parameters (on the section's first scenario).
  for (size_t s = 0, first = 0; s < options.sections.size(); ++s) {
    if (options.sections[s].scenarios.empty()) continue;
    for (const ControllerRequest& request : requests[first]) MakeRunPlan(scenarios[first], request);
    first += options.sections[s].scenarios.size();
  }

  tables.controllers = options.controllers;
  tables.runs.resize(scenarios.size() * options.controllers.size());
  // A finished run keeps only its metrics: its trace is written (--traces) and dropped.
  tables.jobs = RunBatch(
      scenarios, requests, options.jobs,
      options.traces ? TraceDetail::kFull : TraceDetail::kMetrics, [&](size_t k, BatchRun& run) {
        const std::string& scenario = scenarios[run.scenario].scenario.name;
        if (options.traces) {
          WriteFileAtomically(*options.traces / (scenario + "-" + run.plan.name + ".csv"),
                              TraceCsv(run.result.trace, run.plan.name));
        }
        TableRun& out = tables.runs[k];
        out.scenario = scenario;
        out.controller = run.plan.name;
        out.status = run.result.status;
        out.failure_time = run.result.failure_time;
        out.failure_reason = run.result.failure_reason;
        out.tool = ComputeRunToolMetrics(run.result, run.metrics);
        out.joints = std::move(run.metrics);
        out.parameters = std::move(run.plan.parameters);
        out.wall_seconds = run.result.wall_seconds;
        out.update_ns_mean = run.result.update_ns_mean;
        out.update_ns_max = run.result.update_ns_max;
      });
  for (const PreparedScenario& p : scenarios) {
    tables.physics_steps += static_cast<double>(p.scenario.PhysicsSteps()) *
                            static_cast<double>(tables.controllers.size());
  }

  for (const PreparedScenario& p : scenarios) {
    for (FileDigest& d : ScenarioDigests(p.scenario.file, p.scenario.model)) {
      tables.inputs.push_back(std::move(d));
    }
  }
  for (const std::vector<ParamsSource>& section : sources) {
    for (const ParamsSource& source : section) {
      if (source.file) tables.inputs.push_back(InputDigest("params", *source.file));
    }
  }
  tables.inputs = Unique(std::move(tables.inputs));

  tables.paper = paper;
  size_t next = 0;
  for (size_t i = 0; i < options.sections.size(); ++i) {
    const TablesSection& section = options.sections[i];
    SectionResult result;
    result.title = section.title;
    result.kind = section.kind;
    result.params = sources[i];
    for (size_t k = 0; k < section.scenarios.size(); ++k) result.scenarios.push_back(next++);
    if (section.kind == SectionKind::kPaper) {
      result.claims = EvaluateClaims(PaperClaims(), RunScores(tables, result.scenarios, true));
      result.claims_on_paper = EvaluateClaims(PaperClaims(), PaperScores(paper));
    } else {
      result.claims = EvaluateClaims(PrecisionClaims(), RunScores(tables, result.scenarios, false));
    }
    tables.sections.push_back(std::move(result));
  }
  tables.paper_iae_note = MakePaperIaeNote(paper);
  tables.paper_window_note = MakePaperWindowNote(tables);
  tables.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return tables;
}

ScoreTable RunScores(const Tables& tables, const std::vector<size_t>& scenarios, bool by_paper) {
  ScoreTable scores;
  for (size_t s : scenarios) {
    const std::string& key = by_paper ? tables.papers[s] : tables.scenarios[s];
    if (key.empty()) continue;
    for (size_t c = 0; c < tables.controllers.size(); ++c) {
      const TableRun& run = tables.Run(s, c);
      RunScore& score = scores[key][run.controller];
      score.ok = run.status == RunStatus::kOk;
      if (!score.ok) continue;
      for (int j = 0; j < kJoints; ++j) score.joints[j] = run.joints[j];
    }
  }
  return scores;
}

PaperIaeNote MakePaperIaeNote(const PaperTables& paper) {
  // The paper's IAE cells are sqrt(10) x its RMSE cells, which its eq. (49) does not imply.
  PaperIaeNote note;
  for (const PaperExperiment& e : paper.experiments) {
    for (const char* controller : kPaperControllers) {
      for (int j = 0; j < kJoints; ++j) {
        const double rmse = *e.rmse.at(controller)[j], iae = *e.iae.at(controller)[j];
        ++note.pairs;
        if (std::abs(iae - std::sqrt(10.0) * rmse) <= note.tolerance * iae) {
          ++note.agreeing;
        } else {
          note.exceptions.push_back({e.name, controller, j + 1, rmse, iae});
        }
      }
    }
  }
  return note;
}

PaperWindowNote MakePaperWindowNote(const Tables& tables) {
  PaperWindowNote note;
  const auto section =
      std::find_if(tables.sections.begin(), tables.sections.end(),
                   [](const SectionResult& r) { return r.kind == SectionKind::kPaper; });
  if (section == tables.sections.end()) return note;
  for (size_t s : section->scenarios) {
    for (size_t c = 0; c < tables.controllers.size(); ++c) {
      const TableRun& run = tables.Run(s, c);
      const PaperExperiment* paper = tables.paper.Find(tables.papers[s]);
      if (paper == nullptr || run.status != RunStatus::kOk) continue;
      const auto row = paper->rmse.find(run.controller);
      if (row == paper->rmse.end()) continue;
      PaperWindowNote::Row r{tables.papers[s], run.controller, 0.0, 0.0};
      for (int j = 0; j < kJoints; ++j) {
        const double theirs = *row->second[j];
        const JointTrackingMetrics& m = run.joints[j].tracking;
        r.whole_run += std::pow(std::log(m.rmse / theirs), 2);
        r.first_10s += std::pow(std::log(m.rmse_10s / theirs), 2);
      }
      note.whole_run += r.whole_run;
      note.first_10s += r.first_10s;
      note.rows.push_back(r);
    }
  }
  return note;
}

json TablesJson(const Tables& tables) {
  json out;
  out["scenarios"] = tables.scenarios;
  out["controllers"] = tables.controllers;
  json experiments = json::object();
  for (const TableRun& run : tables.runs) experiments[run.scenario][run.controller] = RunJson(run);
  out["experiments"] = experiments;
  json paper_of = json::object();
  for (size_t s = 0; s < tables.scenarios.size(); ++s) {
    paper_of[tables.scenarios[s]] =
        tables.papers[s].empty() ? json(nullptr) : json(tables.papers[s]);
  }
  out["paper_of"] = paper_of;
  json sections = json::array();
  for (const SectionResult& section : tables.sections) {
    json names = json::array(), claims = json::array(), on_paper = json::array();
    for (size_t s : section.scenarios) names.push_back(tables.scenarios[s]);
    for (const ClaimVerdict& v : section.claims) claims.push_back(ClaimVerdictJson(v));
    for (const ClaimVerdict& v : section.claims_on_paper) on_paper.push_back(ClaimVerdictJson(v));
    json params = json::object();
    for (size_t c = 0; c < tables.controllers.size(); ++c) {
      // A section built by hand may leave params empty: the scenario's own gains.
      const ParamsSource source = c < section.params.size() ? section.params[c] : ParamsSource{};
      json& entry = params[tables.controllers[c]] = {{"set", source.set}};
      if (source.file) entry["file"] = source.file->generic_string();
    }
    sections.push_back({{"title", section.title},
                        {"kind", SectionKindName(section.kind)},
                        {"scenarios", names},
                        {"params", params},
                        {"claims", claims},
                        {"claims_on_paper_numbers", on_paper}});
  }
  out["sections"] = sections;
  out["paper"] = PaperExperimentsJson(tables.paper);
  const PaperIaeNote& note = tables.paper_iae_note;
  json exceptions = json::array();
  for (const PaperIaeNote::Exception& e : note.exceptions) {
    exceptions.push_back({{"experiment", e.experiment},
                          {"controller", e.controller},
                          {"joint", e.joint},
                          {"rmse", e.rmse},
                          {"iae", e.iae}});
  }
  out["paper_iae_note"] = {{"pairs", note.pairs},
                           {"iae_equals_sqrt10_rmse", note.agreeing},
                           {"tolerance_relative", note.tolerance},
                           {"exceptions", exceptions}};
  json rows = json::array();
  for (const PaperWindowNote::Row& r : tables.paper_window_note.rows) {
    rows.push_back({{"experiment", r.experiment},
                    {"controller", r.controller},
                    {"whole_run", r.whole_run},
                    {"first_10s", r.first_10s}});
  }
  out["paper_window_note"] = {{"sum_log2_rmse_whole_run", tables.paper_window_note.whole_run},
                              {"sum_log2_rmse_first_10s", tables.paper_window_note.first_10s},
                              {"rows", rows}};
  out["metrics"] = MetricUnitsJson(MetricsInTables(tables));
  out["provenance"] = ProvenanceJson(tables.inputs);
  return out;
}

json TimingJson(const Tables& tables) {
  json runs = json::object();
  for (const TableRun& run : tables.runs) {
    runs[run.scenario][run.controller] = {{"wall_time_s", run.wall_seconds},
                                          {"update_ns_mean", run.update_ns_mean},
                                          {"update_ns_max", run.update_ns_max}};
  }
  return {{"runs", runs},
          {"jobs", tables.jobs},
          {"physics_steps", tables.physics_steps},
          {"wall_time_s", tables.wall_seconds}};
}

}  // namespace eodbench
