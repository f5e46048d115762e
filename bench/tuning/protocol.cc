#include "bench/tuning/protocol.h"

#include <algorithm>
#include <chrono>
#include <nlohmann/json.hpp>

#include "bench/catalog/control_laws.h"
#include "bench/io/input_error.h"
#include "bench/io/json_reader.h"
#include "bench/io/names.h"
#include "bench/runner/controller_setup.h"
#include "bench/runner/experiment.h"
#include "bench/runner/job_pool.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

// The profile's scenario without its "controllers" overrides: every law is tuned from its
// catalog defaults and its box's start, on every profile alike.
PreparedScenario CleanSlate(const fs::path& path) {
  Scenario scenario = ReadScenario(path);
  scenario.controllers = json::object();
  return PrepareScenario(std::move(scenario));
}

json BoxJson(const TuningBox& box) {
  json out = json::array();
  for (const TunedParameter& t : box) {
    out.push_back({{"name", t.name},
                   {"lower", t.lower},
                   {"upper", t.upper},
                   {"log", t.log},
                   {"start", t.start}});
  }
  return out;
}

json TunedJson(const ProtocolEntry& entry) {
  json tuned = json::object();
  for (const TunedParameter& t : entry.box) {
    tuned[t.name] = FindParameter(entry.result.parameters, t.name)->value[0];
  }
  return tuned;
}

// A string member of an object of protocol.json, or an InputError naming the field.
std::string StringMember(const json& object, const std::string& key, const std::string& file,
                         const std::string& field) {
  const auto it = object.find(key);
  if (it == object.end() || !it->is_string()) {
    throw InputError(file, field + "." + key,
                     "expected a string (a protocol.json written by eodbench protocol)");
  }
  return it->get<std::string>();
}

}  // namespace

std::vector<ProtocolProfile> BuiltInProfiles(const fs::path& scenarios) {
  return {{"ideal", scenarios / "exp1.json"}, {"real-arm", scenarios / "real-arm" / "exp1.json"}};
}

std::vector<std::string> TunableLawNames() {
  std::vector<std::string> names;
  for (const LawEntry& entry : Catalog()) {
    if (!entry.needs_schedule && !entry.tuning.empty()) names.push_back(entry.law.name);
  }
  return names;
}

void CheckProtocolOptions(const ProtocolOptions& options) {
  if (options.controllers.empty())
    throw InputError("command line", "--controllers", "expected at least one controller");
  if (options.profiles.empty())
    throw InputError("command line", "--profiles", "expected at least one profile");
  for (size_t i = 0; i < options.controllers.size(); ++i) {
    const std::string& name = options.controllers[i];
    const LawEntry& entry = CatalogEntryOrThrow(name, "--controllers");
    if (entry.needs_schedule || entry.tuning.empty()) {
      throw InputError("command line", "--controllers",
                       "'" + name + "' has no tuning box: nothing to tune; expected one of " +
                           JoinNames(TunableLawNames()));
    }
    if (std::count(options.controllers.begin(), options.controllers.begin() + i, name) > 0) {
      throw InputError("command line", "--controllers",
                       "'" + name + "' is given twice; expected each controller once");
    }
  }
  for (size_t i = 0; i < options.profiles.size(); ++i) {
    const std::string& name = options.profiles[i].name;
    if (!IsSafeName(name)) {
      throw InputError("command line", "--profile",
                       "profile name " + QuotedName(name) + ": expected " +
                           std::string(SafeNameRule()) + " (it names a folder of --out)");
    }
    for (size_t k = 0; k < i; ++k) {
      if (options.profiles[k].name == name) {
        throw InputError("command line", "--profiles",
                         "'" + name + "' is given twice; expected each profile once");
      }
    }
  }
}

ProtocolResult RunProtocol(const ProtocolOptions& options) {
  CheckProtocolOptions(options);
  const auto start = Clock::now();
  // Every scenario is read and every law planned on it before the first simulation.
  std::vector<PreparedScenario> prepared;
  for (const ProtocolProfile& profile : options.profiles) {
    prepared.push_back(CleanSlate(profile.scenario));
  }
  const size_t laws = options.controllers.size();
  ProtocolResult result;
  result.options = options;
  result.entries.resize(prepared.size() * laws);
  for (size_t p = 0; p < prepared.size(); ++p) {
    for (size_t c = 0; c < laws; ++c) {
      ProtocolEntry& entry = result.entries[p * laws + c];
      entry.controller = options.controllers[c];
      entry.profile = options.profiles[p].name;
      entry.box = CatalogEntryOrThrow(entry.controller, "--controllers").tuning;
      MakeRunPlan(prepared[p], {.law = entry.controller});
    }
  }
  TuningOptions tuning;
  tuning.budget = options.budget;
  tuning.seed = options.seed;
  result.jobs = JobThreads(options.jobs, result.entries.size());
  // One (controller, profile) per job, each a sequential search: the same result on any
  // number of threads.
  RunJobs(result.entries.size(), result.jobs, [&](size_t k) {
    const auto begin = Clock::now();
    ProtocolEntry& entry = result.entries[k];
    const PreparedScenario& scenario = prepared[k / laws];
    TuningOptions search = tuning;
    if (options.progress) search.progress = options.progress(entry.profile, entry.controller);
    entry.result = Tune(scenario, MakeRunPlan(scenario, {.law = entry.controller}), search);
    entry.warnings = TuningWarnings(entry.result, entry.box);
    entry.wall_seconds = std::chrono::duration<double>(Clock::now() - begin).count();
  });
  result.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

fs::path ProtocolParamsPath(const std::string& profile, const std::string& law) {
  return fs::path(profile) / (law + ".json");
}

fs::path ProtocolPaperParamsPath(const std::string& profile, const std::string& law) {
  return fs::path(profile) / "paper" / (law + ".json");
}

bool HasPaperSet(const std::string& law) {
  const LawEntry* entry = FindInCatalog(law);
  return entry != nullptr && entry->paper == PaperRole::kProposed;
}

json ProtocolParamsJson(const ProtocolEntry& entry) {
  return ParametersToJson(entry.result.parameters);
}

json ProtocolPaperParamsJson(const std::string& law) {
  return ParametersToJson(CatalogEntryOrThrow(law, "--controllers").law.defaults());
}

json ProtocolJson(const ProtocolResult& result) {
  const ProtocolOptions& o = result.options;
  json profiles = json::array();
  for (const ProtocolProfile& p : o.profiles) {
    profiles.push_back({{"name", p.name}, {"scenario", p.scenario.generic_string()}});
  }
  json entries = json::array();
  for (const ProtocolEntry& e : result.entries) {
    const TuningResult& r = e.result;
    json sets = {{"tuned", ProtocolParamsPath(e.profile, e.controller).generic_string()}};
    if (HasPaperSet(e.controller)) {
      sets["paper"] = ProtocolPaperParamsPath(e.profile, e.controller).generic_string();
    }
    entries.push_back({{"controller", e.controller},
                       {"profile", e.profile},
                       {"file", sets["tuned"]},
                       {"sets", sets},
                       {"budget", o.budget},
                       {"seed", o.seed},
                       {"box", BoxJson(e.box)},
                       {"tuned", TunedJson(e)},
                       {"objective_at_defaults", r.default_objective},
                       {"objective_at_start", r.start_objective},
                       {"objective_best", r.best_objective},
                       {"evaluations", r.evaluations},
                       {"restarts", r.restarts},
                       {"iae", r.best_iae},
                       {"chattering", r.best_chattering},
                       {"warnings", e.warnings},
                       {"timing", {{"wall_time_s", e.wall_seconds}}}});
  }
  return {{"procedure",
           {{"search", "seeded Nelder-Mead over each law's catalog tuning box (tuner.h)"},
            {"objective", "sum_j IAE_j [deg s] + chattering_weight * sum_j chattering_j [V/s]"},
            {"chattering_weight", TuningOptions{}.chattering_weight},
            {"budget", o.budget},
            {"seed", o.seed},
            {"start", "catalog defaults, scenario overrides ignored"}}},
          {"controllers", o.controllers},
          {"profiles", profiles},
          {"entries", entries},
          {"timing", {{"jobs", result.jobs}, {"wall_time_s", result.wall_seconds}}}};
}

ProtocolSet ProtocolSet::Read(const fs::path& folder, const std::string& flag) {
  const fs::path file = folder / "protocol.json";
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) {
    throw InputError("command line", flag,
                     "'" + folder.string() +
                         "' is not a folder; expected the --out folder of eodbench protocol");
  }
  if (!fs::is_regular_file(file, ec)) {
    throw InputError(file.string(), "",
                     "missing; expected the protocol.json that eodbench protocol writes (" + flag +
                         " " + folder.string() + ")");
  }
  const json document = ReadJsonFile(file);
  const auto entries = document.find("entries");
  if (!document.is_object() || entries == document.end() || !entries->is_array()) {
    throw InputError(file.string(), "entries",
                     "expected an array (a protocol.json written by eodbench protocol)");
  }
  ProtocolSet set;
  set.folder_ = folder;
  set.flag_ = flag;
  for (size_t k = 0; k < entries->size(); ++k) {
    const std::string field = "entries[" + std::to_string(k) + "]";
    const json& e = (*entries)[k];
    if (!e.is_object()) throw InputError(file.string(), field, "expected an object");
    const std::string profile = StringMember(e, "profile", file.string(), field);
    const std::string law = StringMember(e, "controller", file.string(), field);
    const std::string path = StringMember(e, "file", file.string(), field);
    // The file must stay inside the set: a relative path of safe names.
    if (!IsSafeName(profile) || !IsSafeName(law) || path != ProtocolParamsPath(profile, law)) {
      throw InputError(file.string(), field + ".file",
                       "expected \"" + ProtocolParamsPath(profile, law).generic_string() +
                           "\" for a safe profile and controller name, got '" + path + "'");
    }
    if (!set.files_.emplace(std::pair{profile, law}, folder / path).second) {
      throw InputError(file.string(), field,
                       "a second entry for controller '" + law + "' on profile '" + profile + "'");
    }
    if (std::find(set.profiles_.begin(), set.profiles_.end(), profile) == set.profiles_.end())
      set.profiles_.push_back(profile);
  }
  return set;
}

std::vector<std::string> ProtocolSet::Profiles() const { return profiles_; }

fs::path ProtocolSet::File(const std::string& profile, const std::string& law) const {
  const auto it = files_.find({profile, law});
  if (it == files_.end()) {
    throw InputError((folder_ / "protocol.json").string(), "entries",
                     "no entry for controller '" + law + "' on profile '" + profile + "' (" +
                         flag_ + " " + folder_.string() + "); expected one: run eodbench " +
                         "protocol with --controllers including " + law +
                         " and --profiles "
                         "including " +
                         profile);
  }
  std::error_code ec;
  if (!fs::is_regular_file(it->second, ec)) {
    throw InputError(it->second.string(), "",
                     "missing; expected the parameter file of controller '" + law +
                         "' on profile '" + profile + "' that " +
                         (folder_ / "protocol.json").string() + " lists");
  }
  return it->second;
}

}  // namespace eodbench
