#include "bench/report/tables.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>
#include <sstream>
#include <thread>

#include "bench/io/files.h"
#include "bench/runner/experiment.h"
#include "bench/metrics/metrics_json.h"

namespace eodbench {
namespace {

using nlohmann::json;

constexpr const char* kPaperControllers[] = {"pid", "rcsmc", "abftsmc"};

// Settling time for comparisons: a joint that never settled is worse than any that did.
double SettlingOrInfinity(const json& joint) {
  const json& s = joint["settling_time"];
  return s.is_null() ? std::numeric_limits<double>::infinity() : s.get<double>();
}

double Metric(const json& joint, const std::string& metric) {
  return metric == "settling_time" ? SettlingOrInfinity(joint) : joint[metric].get<double>();
}

std::string Fmt(const json& v, int precision = 3) {
  if (v.is_null()) return "—";
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", precision, v.get<double>());
  return buffer;
}

// The compact per-run entry of tables.json.
json Entry(const ExperimentRun& run) {
  json e;
  e["status"] = run.result.status;
  if (run.result.status != "ok") {
    e["failure"] = {{"time", run.result.failure_time}, {"reason", run.result.failure_reason}};
    e["joints"] = nullptr;
    return e;
  }
  json joints = json::array();
  for (const JointMetrics& m : run.metrics) {
    json j = m;  // every SPEC 3 metric, segments included
    joints.push_back(j);
  }
  e["joints"] = joints;
  e["parameters"] = ParametersToJson(run.controller.parameters);
  return e;
}

struct ClaimSpec {
  std::string id;
  std::string text;
  std::string experiment;
  std::string kind;  // "best", "never_settles", "worst", "better"
  std::vector<std::string> metrics;
  std::string controller;
  std::string other;       // for "better"
  std::vector<int> joints;  // 1-based
};

const std::vector<ClaimSpec>& Claims() {
  static const std::vector<ClaimSpec> kClaims = {
      {"exp1-settling", "ABFTSMC has the shortest settling time on all three joints in exp1 (Table 4)",
       "exp1", "best", {"settling_time"}, "abftsmc", "", {1, 2, 3}},
      {"exp1-accuracy", "ABFTSMC has the lowest RMSE and IAE on all three joints in exp1 (Table 5)",
       "exp1", "best", {"rmse", "iae"}, "abftsmc", "", {1, 2, 3}},
      {"exp1-rcsmc-faster-than-pid", "RCSMC converges faster than PID on all three joints in exp1",
       "exp1", "better", {"settling_time"}, "rcsmc", "pid", {1, 2, 3}},
      {"exp2-settling", "ABFTSMC has the shortest settling time on all three joints in exp2 (Table 6)",
       "exp2", "best", {"settling_time"}, "abftsmc", "", {1, 2, 3}},
      {"exp2-accuracy", "ABFTSMC has the lowest RMSE and IAE on all three joints in exp2 (Table 7)",
       "exp2", "best", {"rmse", "iae"}, "abftsmc", "", {1, 2, 3}},
      {"exp3-settling", "ABFTSMC has the shortest settling time on all three joints in exp3 (Table 8)",
       "exp3", "best", {"settling_time"}, "abftsmc", "", {1, 2, 3}},
      {"exp3-accuracy", "ABFTSMC has the lowest RMSE and IAE on all three joints with the 10 kg payload (Table 9)",
       "exp3", "best", {"rmse", "iae"}, "abftsmc", "", {1, 2, 3}},
      {"exp3-pid-q3", "With the payload, the PID's q3 never reaches the reference (Table 8's dash)",
       "exp3", "never_settles", {"settling_time"}, "pid", "", {3}},
      {"exp3-pid-most-affected", "With the payload, the PID is the worst of the three on q2 and q3 (RMSE)",
       "exp3", "worst", {"rmse"}, "pid", "", {2, 3}},
  };
  return kClaims;
}

}  // namespace

json PaperAsExperiments(const json& paper) {
  json out = json::object();
  for (const auto& [experiment, tables] : paper["experiments"].items()) {
    for (const char* controller : kPaperControllers) {
      json joints = json::array();
      for (int j = 0; j < 3; ++j) {
        joints.push_back({{"joint", j + 1},
                          {"settling_time", tables["settling_time"][controller][j]},
                          {"rmse", tables["rmse"][controller][j]},
                          {"iae", tables["iae"][controller][j]}});
      }
      out[experiment][controller] = {{"status", "ok"}, {"joints", joints}};
    }
  }
  return out;
}

json EvaluateClaims(const json& experiments) {
  json claims = json::array();
  for (const ClaimSpec& claim : Claims()) {
    json c = {{"id", claim.id}, {"claim", claim.text}};
    std::vector<std::string> evidence;
    bool holds = true;
    bool known = experiments.contains(claim.experiment);
    const json empty = json::object();
    const json& runs = known ? experiments[claim.experiment] : empty;
    auto usable = [&](const std::string& name) {
      return runs.contains(name) && runs[name]["status"] == "ok";
    };
    known = known && usable(claim.controller) && (claim.other.empty() || usable(claim.other));
    if (claim.kind == "best" || claim.kind == "worst") {
      for (const char* rival : kPaperControllers) {
        if (rival != claim.controller && !usable(rival)) known = false;
      }
    }
    if (!known) {
      c["holds"] = nullptr;
      c["evidence"] = "a run it depends on is missing or diverged";
      claims.push_back(c);
      continue;
    }
    for (int joint : claim.joints) {
      const std::string q = "q" + std::to_string(joint);
      const json& mine = runs[claim.controller]["joints"][joint - 1];
      for (const std::string& metric : claim.metrics) {
        const double value = Metric(mine, metric);
        if (claim.kind == "never_settles") {
          const bool never = mine["settling_time"].is_null();
          holds = holds && never;
          evidence.push_back(q + " " + metric + " " + Fmt(mine[metric]));
          continue;
        }
        std::string line = q + " " + metric + ": " + claim.controller + " " + Fmt(mine[metric]);
        const std::vector<std::string> rivals =
            claim.kind == "better" ? std::vector<std::string>{claim.other}
                                   : std::vector<std::string>{"pid", "rcsmc", "abftsmc"};
        for (const std::string& rival : rivals) {
          if (rival == claim.controller) continue;
          const json& theirs = runs[rival]["joints"][joint - 1];
          const double other = Metric(theirs, metric);
          const bool ok = claim.kind == "worst" ? value > other : value < other;
          holds = holds && ok;
          line += ", " + rival + " " + Fmt(theirs[metric]);
        }
        evidence.push_back(line);
      }
    }
    std::string joined;
    for (const std::string& e : evidence) joined += (joined.empty() ? "" : "; ") + e;
    c["holds"] = holds;
    c["evidence"] = joined;
    claims.push_back(c);
  }
  return claims;
}

json BuildTables(const TablesOptions& options, const json& paper) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  // Read and check every input before running anything.
  std::vector<PreparedScenario> scenarios;
  for (const auto& path : options.scenarios) scenarios.push_back(PrepareScenario(path));
  for (const std::string& name : options.controllers) {
    BuildController(name, scenarios.front().scenario, *scenarios.front().nominal, {}, {});
  }

  struct Job {
    size_t scenario;
    size_t controller;
  };
  std::vector<Job> jobs;
  for (size_t s = 0; s < scenarios.size(); ++s) {
    for (size_t c = 0; c < options.controllers.size(); ++c) jobs.push_back({s, c});
  }
  std::vector<std::optional<ExperimentRun>> runs(jobs.size());
  std::vector<std::string> traces(options.traces ? jobs.size() : 0);
  std::atomic<size_t> next{0};
  std::mutex error_mutex;
  std::exception_ptr error;
  auto worker = [&] {
    for (size_t k = next.fetch_add(1); k < jobs.size(); k = next.fetch_add(1)) {
      try {
        runs[k] = RunExperiment(scenarios[jobs[k].scenario], options.controllers[jobs[k].controller]);
        if (options.traces) traces[k] = TraceCsv(runs[k]->result.trace);
        runs[k]->result.trace = Trace{};  // the metrics are taken; free the memory
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
      }
    }
  };
  std::vector<std::thread> threads;
  const int n = std::max(1, std::min<int>(options.jobs, static_cast<int>(jobs.size())));
  for (int i = 0; i < n; ++i) threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
  if (error) std::rethrow_exception(error);

  json tables;
  json experiments = json::object();
  json timing = json::object();
  double physics_steps = 0;
  for (size_t k = 0; k < jobs.size(); ++k) {
    const Scenario& scenario = scenarios[jobs[k].scenario].scenario;
    const std::string& controller = options.controllers[jobs[k].controller];
    experiments[scenario.name][controller] = Entry(*runs[k]);
    timing[scenario.name][controller] = runs[k]->report["timing"];
    physics_steps += static_cast<double>(scenario.PhysicsSteps());
    if (options.traces) {
      WriteFileAtomically(*options.traces / (scenario.name + "-" + controller + ".csv"), traces[k]);
    }
  }
  // nlohmann::json sorts keys; these arrays keep the report order.
  tables["scenarios"] = json::array();
  for (const PreparedScenario& p : scenarios) tables["scenarios"].push_back(p.scenario.name);
  tables["controllers"] = options.controllers;
  tables["experiments"] = experiments;
  tables["paper"] = paper["experiments"];
  tables["claims"] = EvaluateClaims(experiments);
  tables["claims_on_paper_numbers"] = EvaluateClaims(PaperAsExperiments(paper));

  // SPEC 3: the paper's IAE cells are sqrt(10) x its RMSE cells, which eq. (49) does not imply.
  int agreeing = 0, total = 0;
  json exceptions = json::array();
  for (const auto& [experiment, t] : paper["experiments"].items()) {
    for (const char* controller : kPaperControllers) {
      for (int j = 0; j < 3; ++j) {
        const double rmse = t["rmse"][controller][j], iae = t["iae"][controller][j];
        ++total;
        if (std::abs(iae - std::sqrt(10.0) * rmse) <= 5e-4 * iae) {
          ++agreeing;
        } else {
          exceptions.push_back({{"experiment", experiment}, {"controller", controller},
                                {"joint", j + 1}, {"rmse", rmse}, {"iae", iae}});
        }
      }
    }
  }
  tables["paper_iae_note"] = {{"pairs", total}, {"iae_equals_sqrt10_rmse", agreeing},
                              {"tolerance_relative", 5e-4}, {"exceptions", exceptions}};
  tables["timing"] = {{"runs", timing},
                      {"jobs", n},
                      {"physics_steps", physics_steps},
                      {"wall_time_s", std::chrono::duration<double>(Clock::now() - start).count()}};
  return tables;
}

std::string TablesMarkdown(const json& tables) {
  std::ostringstream md;
  const json& experiments = tables["experiments"];
  const json& paper = tables["paper"];
  md << "# eodbench results beside the paper's Tables 4-9\n\n"
     << "Generated by `eodbench tables`; do not edit by hand. Each cell is **ours** (paper). "
        "Simulation of the EOD-3 reference plant (SPEC 1), the paper's numbers were measured "
        "on the real arm. Settling time in s (2.5 % band, mean over the reference's segments; "
        "— = a segment never settled), RMSE in deg, IAE in deg·s.\n\n";
  const char* names[] = {"PID", "RCSMC", "ABFTSMC"};
  for (const json& experiment_name : tables["scenarios"]) {
    const std::string experiment = experiment_name.get<std::string>();
    const json& runs = experiments[experiment];
    const bool has_paper = paper.contains(experiment);
    md << "## " << experiment << "\n\n";
    if (has_paper) {
      md << "Paper: Table " << paper[experiment]["table_settling"].get<int>() << " (settling) and Table "
         << paper[experiment]["table_errors"].get<int>() << " (RMSE, IAE).\n\n";
    }
    md << "| controller | settling q1 | settling q2 | settling q3 | RMSE q1 | RMSE q2 | RMSE q3 | IAE q1 | IAE q2 | IAE q3 |\n"
       << "|---|---|---|---|---|---|---|---|---|---|\n";
    for (const json& controller_name : tables["controllers"]) {
      const std::string controller = controller_name.get<std::string>();
      const json& run = runs[controller];
      std::string label = controller;
      for (int k = 0; k < 3; ++k) {
        if (controller == kPaperControllers[k]) label = names[k];
      }
      md << "| " << label;
      for (const char* metric : {"settling_time", "rmse", "iae"}) {
        for (int j = 0; j < 3; ++j) {
          std::string cell = run["status"] == "ok" ? "**" + Fmt(run["joints"][j][metric]) + "**"
                                                   : "diverged";
          if (has_paper && paper[experiment][metric].contains(controller)) {
            cell += " (" + Fmt(paper[experiment][metric][controller][j]) + ")";
          }
          md << " | " << cell;
        }
      }
      md << " |\n";
    }
    md << "\nFurther metrics (ours; SPEC 3): control effort ∫u²dt (V²·s), share of samples "
          "saturated at ±12 V, chattering index (V/s), max |e| after first entering the band (deg).\n\n"
       << "| controller | effort q1/q2/q3 | saturated q1/q2/q3 | chattering q1/q2/q3 | max e after band q1/q2/q3 |\n"
       << "|---|---|---|---|---|\n";
    for (const json& controller_name : tables["controllers"]) {
      const std::string controller = controller_name.get<std::string>();
      const json& run = runs[controller];
      if (run["status"] != "ok") {
        md << "| " << controller << " | diverged at t = " << Fmt(run["failure"]["time"]) << " s: "
           << run["failure"]["reason"].get<std::string>() << " | | | |\n";
        continue;
      }
      md << "| " << controller;
      for (auto [metric, precision] : {std::pair{"effort", 0}, {"saturation_fraction", 3},
                                       {"chattering", 2}, {"max_error_after_settling", 3}}) {
        md << " | ";
        for (int j = 0; j < 3; ++j) md << (j ? " / " : "") << Fmt(run["joints"][j][metric], precision);
      }
      md << " |\n";
    }
    md << "\n";
  }
  const json& note = tables["paper_iae_note"];
  md << "## A note on the paper's IAE\n\n"
     << "In " << note["iae_equals_sqrt10_rmse"].get<int>() << " of the paper's "
     << note["pairs"].get<int>() << " (RMSE, IAE) pairs, IAE = √10 × RMSE to four significant "
     << "digits (relative difference under 0.05 %)";
  for (const json& e : note["exceptions"]) {
    md << "; the exception is " << e["experiment"].get<std::string>() << " "
       << e["controller"].get<std::string>() << " q" << e["joint"].get<int>() << " (RMSE "
       << Fmt(e["rmse"]) << ", IAE " << Fmt(e["iae"]) << ")";
  }
  md << ". Eq. (49) does not imply that relation (for a 10 s window it would mean a constant |e|). "
     << "Our IAE is computed per eq. (49), ∫|e|dt over the whole run, so it is not comparable "
     << "cell by cell with the paper's IAE column.\n\n";
  md << "## The paper's claims (section VI) in this simulation\n\n"
     << "| claim | on the paper's numbers | in this simulation | evidence (ours) |\n|---|---|---|---|\n";
  auto verdict = [](const json& h) {
    return h.is_null() ? std::string("n/a") : h.get<bool>() ? std::string("holds") : std::string("does not hold");
  };
  for (size_t k = 0; k < tables["claims"].size(); ++k) {
    const json& ours = tables["claims"][k];
    const json& theirs = tables["claims_on_paper_numbers"][k];
    md << "| " << ours["claim"].get<std::string>() << " | " << verdict(theirs["holds"]) << " | **"
       << verdict(ours["holds"]) << "** | " << ours["evidence"].get<std::string>() << " |\n";
  }
  md << "\n";
  return md.str();
}

}  // namespace eodbench
