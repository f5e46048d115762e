// eodbench identify: the real-arm profile fitted against the paper (bench/identify/README.md).
#include <chrono>
#include <iostream>

#include "bench/campaign/campaign.h"
#include "bench/cli/commands.h"
#include "bench/cli/params_option.h"
#include "bench/identify/default_arm.h"
#include "bench/identify/identify.h"
#include "bench/identify/identify_report.h"
#include "bench/identify/prediction.h"
#include "bench/io/data_files.h"
#include "bench/io/files.h"
#include "bench/io/format.h"
#include "bench/io/input_error.h"
#include "bench/io/output_set.h"
#include "bench/report/paper.h"
#include "bench/report/tables.h"
#include "bench/runner/controller_setup.h"
#include "bench/runner/experiment.h"

namespace eodbench {

void AddIdentifyCommand(CLI::App& app) {
  struct Args {
    std::filesystem::path scenarios = "scenarios/real-arm";
    std::filesystem::path paper = "reports/paper.json";
    std::filesystem::path out = "reports";
    std::vector<std::filesystem::path> precision;  // default: the tables' precision section
    std::filesystem::path campaign = "campaigns/real-arm.json";
    std::optional<std::filesystem::path> bounds;
    FitOptions fit;
    int tune_budget = 150;
    std::uint64_t tune_seed = 1;
    PredictionOptions prediction;  // its baseline_* fields
    bool fit_only = false;
    bool write_scenarios = false;
    std::vector<std::string> controllers;  // run out of sample beside the paper's three
    std::vector<std::string> params;       // NAME=FILE
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "identify",
      "Fit the real-arm profile's effects so that ABFTSMC on exp1 matches the paper's Tables 4-5, "
      "then predict every other cell of Tables 4-9 out of sample");
  CLI::Option* scenarios_option =
      cmd->add_option("--scenarios", args->scenarios,
                      "Folder with the real-arm exp1.json, exp2.json, exp3.json")
          ->capture_default_str();
  CLI::Option* paper_option =
      cmd->add_option("--paper", args->paper, "The paper's tables")->capture_default_str();
  cmd->add_option("--out", args->out, "Folder for identification.json and real-arm.md")
      ->capture_default_str();
  cmd->add_option("--precision", args->precision,
                  "With --write-scenarios: the precision suite's scenarios, which get the fitted "
                  "arm and its gains (default: scenarios/precision/*, as tables runs them)");
  CLI::Option* campaign_option =
      cmd->add_option("--campaign", args->campaign,
                      "With --write-scenarios: the evidence campaign, whose draws of the fitted "
                      "effects become their identified ranges")
          ->capture_default_str();
  cmd->add_option("--bounds", args->bounds,
                  "JSON file of search bounds ({\"worm_efficiency\": [lo, hi], ..., "
                  "\"latency_samples\": [1, 2]}); "
                  "default: what physics allows (--list-effects, column physical)");
  cmd->add_option("--starts", args->fit.starts,
                  "Latin-hypercube points per latency, every one polished")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--budget", args->fit.budget, "Nelder-Mead simulations per start")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000));
  cmd->add_option("--finalists", args->fit.finalists, "The best polished starts, polished further")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000));
  cmd->add_option("--final-budget", args->fit.final_budget, "Nelder-Mead simulations per finalist")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000));
  cmd->add_option("--seed", args->fit.seed, "Search seed")->capture_default_str();
  cmd->add_option("--profile-points", args->fit.profile_points,
                  "Grid points per parameter profile (the fit's value added)")
      ->capture_default_str()
      ->check(CLI::Range(2, 1000));
  cmd->add_option("--profile-budget", args->fit.profile_budget,
                  "Nelder-Mead simulations re-optimising the others at each profile point")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000));
  cmd->add_option("--refine", args->fit.refine, "Bisections of each end of an identified range")
      ->capture_default_str()
      ->check(CLI::Range(0, 30));
  cmd->add_option("--tune-budget", args->tune_budget,
                  "Simulations per re-tuned controller (as tune --budget)")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--tune-seed", args->tune_seed, "Seed of the re-tuning (as tune --seed)")
      ->capture_default_str();
  cmd->add_option("--baseline-starts", args->prediction.baseline_starts,
                  "Latin-hypercube points of each paper-like baseline fit")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--baseline-searches", args->prediction.baseline_polished,
                  "Nelder-Mead searches of each paper-like baseline fit")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000));
  cmd->add_option("--baseline-budget", args->prediction.baseline_budget,
                  "Simulations per search of each paper-like baseline fit")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--jobs", args->fit.jobs,
                  "Worker threads (0: one per core); results do not depend on it")
      ->capture_default_str()
      ->check(CLI::Range(0, 1024));
  cmd->add_option(
         "--controllers", args->controllers,
         "More controllers to run out of sample on the fitted exp1-exp3, beside PID, RCSMC "
         "and ABFTSMC (a plugin's law, ctpd), comma-separated; each is re-tuned there "
         "like PID and RCSMC if it has a tuning box, unless --params gives its file")
      ->delimiter(',');
  AddParamsOption(*cmd, args->params,
                  "used by NAME out of sample (PID, RCSMC, ABFTSMC or one of --controllers) "
                  "instead of re-tuning it or its defaults; the fit itself always runs ABFTSMC "
                  "with Table 3's gains");
  cmd->add_flag("--fit-only", args->fit_only,
                "Fit and profile only: no re-tuning, no out-of-sample cells");
  cmd->add_flag(
      "--write-scenarios", args->write_scenarios,
      "Also write the fitted values and the re-tuned gains into the --scenarios files (run once, "
      "then commit them)");
  cmd->callback([args, scenarios_option, paper_option, campaign_option] {
    // The defaults are eodbench's own files, wherever eodbench runs from (data_files.h).
    if (scenarios_option->count() == 0) args->scenarios = HereOrDataFolder(args->scenarios);
    if (paper_option->count() == 0) args->paper = HereOrDataFile(args->paper);
    if (campaign_option->count() == 0) args->campaign = HereOrDataFile(args->campaign);
    const auto began = std::chrono::steady_clock::now();
    if (args->write_scenarios && args->fit_only) {
      throw InputError("--write-scenarios", "", "needs the re-tuned gains: not with --fit-only");
    }
    const std::map<std::string, std::filesystem::path> params = ParamsByController(args->params);
    if (args->write_scenarios && (!params.empty() || !args->controllers.empty())) {
      throw InputError("--write-scenarios", "",
                       "writes the common procedure's gains of the built-in laws into the "
                       "committed scenarios: not with " +
                           std::string(params.empty() ? "--controllers" : "--params"));
    }
    if (args->fit_only && (!params.empty() || !args->controllers.empty())) {
      throw InputError(params.empty() ? "--controllers" : "--params", "",
                       "applies to the out-of-sample part, which --fit-only leaves out");
    }
    std::vector<std::string> out_of_sample(kPaperControllers.begin(), kPaperControllers.end());
    for (const std::string& name : args->controllers) {
      ClosedLoopEntryOrThrow(name, "--controllers");
      if (std::find(out_of_sample.begin(), out_of_sample.end(), name) != out_of_sample.end()) {
        throw InputError("command line", "--controllers",
                         "'" + name + "' is " +
                             (std::find(kPaperControllers.begin(), kPaperControllers.end(), name) !=
                                      kPaperControllers.end()
                                  ? "one of the paper's controllers, which run out of sample "
                                    "anyway"
                                  : "given twice") +
                             "; expected each other controller once");
      }
      out_of_sample.push_back(name);
    }
    CheckParamsInRun(params, out_of_sample, "the controllers identify runs out of sample",
                     "add it with --controllers");
    // Every input is read and checked before the first simulation.
    const std::array<std::filesystem::path, 3> files = {args->scenarios / "exp1.json",
                                                        args->scenarios / "exp2.json",
                                                        args->scenarios / "exp3.json"};
    for (const auto& f : files) PrepareScenario(f);
    // Every parameter file builds its law (an unknown parameter or a value out of range is
    // refused now, not after the fit).
    const PreparedScenario exp1 = PrepareScenario(files[0]);
    for (const auto& [name, file] : params) MakeRunPlan(exp1, {.law = name, .params_file = file});
    const PaperTables paper = ReadPaperTables(args->paper);
    const FitNumbers target = PaperTarget(args->paper);
    FitBounds bounds;
    if (args->bounds) bounds = ReadFitBounds(*args->bounds);

    OutputSet outputs;
    outputs.AddInput(args->paper);
    if (args->bounds) outputs.AddInput(*args->bounds);
    for (const auto& [name, file] : params) outputs.AddInput(file);
    if (!args->write_scenarios) {
      for (const auto& f : files) outputs.AddInput(f);
    }
    outputs.AddFolder(args->out, "--out");
    const size_t json_out = outputs.AddFile(args->out / "identification.json", "--out");
    const size_t md_out = outputs.AddFile(args->out / "real-arm.md", "--out");
    std::array<size_t, 3> scenario_out{};
    std::array<std::string, 3> scenario_text;
    std::vector<std::filesystem::path> precision;  // the suite's scenarios, sorted
    std::vector<std::string> precision_text;
    std::vector<size_t> precision_out;
    std::string campaign_text;
    size_t campaign_out = 0;
    std::vector<std::filesystem::path> baseline_files;  // scenarios/params/<law>-paper.json
    std::vector<size_t> baseline_out;
    if (args->write_scenarios) {
      for (size_t i = 0; i < files.size(); ++i) {
        scenario_text[i] = ReadTextFile(files[i]);
        scenario_out[i] = outputs.AddFile(files[i], "--write-scenarios");
      }
      precision = args->precision;
      if (precision.empty()) {
        for (const TablesSection& section : DefaultSections(HereOrDataFolder("scenarios"))) {
          if (section.kind != SectionKind::kPrecision) continue;
          precision.insert(precision.end(), section.scenarios.begin(), section.scenarios.end());
        }
      }
      for (const auto& f : precision) {
        PrepareScenario(f);
        precision_text.push_back(ReadTextFile(f));
        precision_out.push_back(outputs.AddFile(f, "--write-scenarios"));
      }
      for (const std::string& law : PaperBaselineLaws()) {
        const std::filesystem::path f = PaperBaselineParamsPath(args->scenarios.parent_path(), law);
        baseline_files.push_back(f);
        baseline_out.push_back(outputs.AddFile(f, "--write-scenarios"));
      }
      ReadCampaign(args->campaign);
      campaign_text = ReadTextFile(args->campaign);
      campaign_out = outputs.AddFile(args->campaign, "--write-scenarios");
    }

    auto say = [](const std::string& line) { std::cerr << line << "\n" << std::flush; };
    FitOptions fit_options = args->fit;
    fit_options.progress = say;
    FitResult fit = FitRealArm(files[0], target, bounds, fit_options);
    fit.caps = InfeasibleCells(paper, ReadScenario(files[0]));
    std::optional<Prediction> prediction;
    if (!args->fit_only) {
      PredictionOptions p = args->prediction;
      p.tune_budget = args->tune_budget;
      p.tune_seed = args->tune_seed;
      p.jobs = args->fit.jobs;
      p.progress = say;
      p.others = args->controllers;
      p.params = params;
      prediction = PredictRealArm(files, fit.best, paper, p);
    }
    IdentifyProcedure procedure;
    procedure.scenario = files[0].string();
    procedure.paper = args->paper.string();
    procedure.bounds = bounds;
    procedure.options = args->fit;
    procedure.tune_budget = args->tune_budget;
    procedure.tune_seed = args->tune_seed;
    outputs.Put(json_out, IdentificationJson(procedure, fit, prediction, paper).dump(2) + "\n");
    outputs.Put(md_out, RealArmMarkdown(procedure, fit, prediction, paper));
    if (args->write_scenarios) {
      std::string exp1_text;
      for (size_t i = 0; i < files.size(); ++i) {
        const std::string text =
            FittedScenarioText(scenario_text[i], files[i].string(), fit.best, prediction->tuned);
        if (i == 0) exp1_text = text;
        outputs.Put(scenario_out[i], text);
      }
      const nlohmann::json default_arm = nlohmann::json::parse(exp1_text);
      for (size_t i = 0; i < precision.size(); ++i) {
        outputs.Put(precision_out[i],
                    DefaultArmScenarioText(precision_text[i], precision[i].string(), default_arm));
      }
      const std::vector<std::string> laws = PaperBaselineLaws();
      for (size_t i = 0; i < laws.size(); ++i) {
        const BaselineFit& b = prediction->paper_like.at(laws[i]);
        outputs.Put(baseline_out[i],
                    PaperBaselineParamsText(laws[i], b.gains, b.at_best.objective));
      }
      outputs.Put(campaign_out, EvidenceCampaignText(campaign_text, args->campaign.string(), fit));
    }
    outputs.Commit();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    std::cout << "identify: J " << FormatFixed(fit.at_start.objective, 4) << " -> "
              << FormatFixed(fit.at_best.objective, 4) << " in " << fit.evaluations
              << " simulations (+" << (prediction ? prediction->evaluations : 0)
              << " out of sample), " << FormatFixed(seconds, 1) << " s; wrote "
              << (args->out / "real-arm.md").string() << "\n";
  });
}

}  // namespace eodbench
