// eodbench protocol: every controller tuned on every plant profile by the one procedure, with the
// same budget and seed (controllers/COMPARING.md).
#include <iostream>
#include <nlohmann/json.hpp>

#include "bench/catalog/control_laws.h"
#include "bench/cli/commands.h"
#include "bench/cli/tuning_progress.h"
#include "bench/io/data_files.h"
#include "bench/io/format.h"
#include "bench/io/input_error.h"
#include "bench/io/output_set.h"
#include "bench/plant/mujoco_model.h"
#include "bench/scenario/scenario.h"
#include "bench/tuning/protocol.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;

struct ProtocolArgs {
  std::vector<std::string> controllers;  // empty: TunableLawNames()
  std::vector<std::string> profiles;     // empty: the built-ins, then the --profile ones
  std::vector<std::string> custom;       // --profile NAME=SCENARIO
  ProtocolOptions options;
  fs::path out;
  bool quiet = false;
};

// The built-in profiles with each --profile NAME=SCENARIO in place of the built-in of its name
// or after them, then the --profiles chosen from those (all of them by default).
std::vector<ProtocolProfile> ChosenProfiles(const ProtocolArgs& args) {
  std::vector<ProtocolProfile> known = BuiltInProfiles(HereOrDataFile("scenarios"));
  for (const std::string& item : args.custom) {
    const size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size()) {
      throw InputError(
          "command line", "--profile",
          "expected NAME=SCENARIO (a profile and the exp1 scenario it tunes on), got '" + item +
              "'");
    }
    ProtocolProfile profile{item.substr(0, eq), item.substr(eq + 1)};
    const auto same = std::find_if(known.begin(), known.end(), [&](const ProtocolProfile& p) {
      return p.name == profile.name;
    });
    if (same != known.end()) {
      *same = profile;
    } else {
      known.push_back(profile);
    }
  }
  if (args.profiles.empty()) return known;
  std::vector<std::string> names;
  for (const ProtocolProfile& p : known) names.push_back(p.name);
  std::vector<ProtocolProfile> chosen;
  for (const std::string& name : args.profiles) {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) {
      throw InputError("command line", "--profiles",
                       "unknown profile '" + name + "'; expected one of " + JoinNames(names) +
                           " (or add one with --profile NAME=SCENARIO)");
    }
    chosen.push_back(known[it - names.begin()]);
  }
  return chosen;
}

void PrintSummary(const ProtocolResult& result, const fs::path& out) {
  std::cout << "wrote " << (out / "protocol.json").string() << " and " << result.entries.size()
            << " parameter files (budget " << result.options.budget << ", seed "
            << result.options.seed << ", " << result.jobs
            << (result.jobs == 1 ? " thread, " : " threads, ")
            << FormatFixed(result.wall_seconds, 1) << " s)\n";
  for (const ProtocolEntry& e : result.entries) {
    std::cout << "  " << e.profile << " " << e.controller << ": J "
              << FormatSignificant(e.result.start_objective, 6) << " at start -> "
              << FormatSignificant(e.result.best_objective, 6) << " (" << e.result.evaluations
              << " evaluations)\n";
    for (const std::string& w : e.warnings) {
      std::cerr << "protocol: warning: " << e.profile << " " << e.controller << ": " << w << "\n";
    }
  }
}

void RunProtocolCommand(ProtocolArgs& args) {
  ProtocolOptions& options = args.options;
  options.controllers = args.controllers.empty() ? TunableLawNames() : args.controllers;
  options.profiles = ChosenProfiles(args);
  CheckProtocolOptions(options);
  // Every input and output is checked before the first simulation.
  OutputSet outputs;
  for (const ProtocolProfile& p : options.profiles) {
    const Scenario scenario = ReadScenario(p.scenario);
    outputs.AddInput(p.scenario);
    outputs.AddInput(scenario.model);
  }
  outputs.AddFolder(args.out, "--out");
  const size_t summary = outputs.AddFile(args.out / "protocol.json", "--out");
  std::vector<size_t> tuned, paper;
  for (const ProtocolProfile& p : options.profiles) {
    for (const std::string& law : options.controllers) {
      tuned.push_back(outputs.AddFile(args.out / ProtocolParamsPath(p.name, law), "--out"));
      if (HasPaperSet(law))
        paper.push_back(outputs.AddFile(args.out / ProtocolPaperParamsPath(p.name, law), "--out"));
    }
  }
  if (!args.quiet) {
    options.progress = [](const std::string& profile, const std::string& controller) {
      return TuningProgressLines("protocol: " + profile + " " + controller);
    };
  }
  const ProtocolResult result =
      Translate<MujocoError>({"command line", "--profiles",
                              "MuJoCo stopped the simulation of one of the profiles' models: "},
                             [&] { return RunProtocol(options); });
  size_t next_paper = 0;
  for (size_t k = 0; k < result.entries.size(); ++k) {
    const ProtocolEntry& e = result.entries[k];
    outputs.Put(tuned[k], ProtocolParamsJson(e).dump(2) + "\n");
    if (HasPaperSet(e.controller))
      outputs.Put(paper[next_paper++], ProtocolPaperParamsJson(e.controller).dump(2) + "\n");
  }
  outputs.Put(summary, ProtocolJson(result).dump(2) + "\n");
  outputs.Commit();
  PrintSummary(result, args.out);
}

}  // namespace

void AddProtocolCommand(CLI::App& app) {
  auto args = std::make_shared<ProtocolArgs>();
  CLI::App* protocol = app.add_subcommand(
      "protocol",
      "Tune every controller on every plant profile by the common procedure, with the same "
      "budget and seed; writes one parameter set per profile (controllers/COMPARING.md)");
  protocol
      ->add_option("--controllers", args->controllers,
                   "Controllers to tune, comma-separated (default: every law with a tuning box, "
                   "plugins included)")
      ->delimiter(',');
  protocol
      ->add_option("--profiles", args->profiles,
                   "Profiles to tune on, comma-separated (default: ideal, real-arm and every "
                   "--profile)")
      ->delimiter(',');
  protocol->add_option("--profile", args->custom,
                       "NAME=SCENARIO: a profile of your own, tuned on SCENARIO (or a built-in "
                       "profile, ideal or real-arm, tuned on another scenario); repeatable");
  protocol->add_option("--budget", args->options.budget, "Simulations per controller and profile")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  protocol->add_option("--seed", args->options.seed, "Search seed")->capture_default_str();
  protocol
      ->add_option("--jobs", args->options.jobs,
                   "Worker threads (default: all cores, at most one per controller and profile); "
                   "results do not depend on it")
      ->check(CLI::Range(0, 256));
  protocol
      ->add_option("--out", args->out,
                   "Output folder: protocol.json and <profile>/<controller>.json")
      ->required();
  protocol->add_flag("--quiet", args->quiet,
                     "No progress lines on stderr (per profile and controller: evaluation k of N "
                     "and the best J so far, about one a second)");
  protocol->callback([args] { RunProtocolCommand(*args); });
}

}  // namespace eodbench
