#include "bench/campaign/campaign.h"

#include <cmath>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>

#include "bench/campaign/sampler.h"
#include "bench/catalog/plugins.h"
#include "bench/io/data_files.h"
#include "bench/io/files.h"
#include "bench/io/format.h"
#include "bench/io/input_error.h"
#include "bench/io/json_reader.h"
#include "bench/io/names.h"
#include "bench/io/sha256.h"
#include "bench/runner/controller_setup.h"
#include "bench/runner/experiment.h"
#include "bench/runner/memory_budget.h"
#include "bench/runner/provenance.h"
#include "bench/scenario/set_at_pointer.h"
#include "bench/version.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;

// [a, b] of two finite numbers with a <= b (and a > 0 for a log scale).
std::pair<double, double> ReadPair(const nlohmann::json& value, const std::string& file,
                                   const std::string& field, const std::string& what) {
  if (!value.is_array() || value.size() != 2) {
    throw InputError(file, field, "expected [" + what + "], got " + Describe(value));
  }
  const double a = CheckedNumber(value[0], file, field + "[0]", -1e12, 1e12, "");
  const double b = CheckedNumber(value[1], file, field + "[1]", -1e12, 1e12, "");
  return {a, b};
}

Distribution ReadDistribution(const nlohmann::json& value, const std::string& file,
                              const std::string& field) {
  JsonObjectReader r(value, file, field);
  Distribution d;
  int kinds = 0;
  for (const char* k : {"uniform", "loguniform", "normal", "choice"}) kinds += r.Has(k) ? 1 : 0;
  if (kinds != 1) {
    throw InputError(file, field,
                     "expected exactly one of \"uniform\": [a, b], \"loguniform\": "
                     "[a, b], \"normal\": [mean, std] (with optional \"clip\": "
                     "[low, high]) or \"choice\": [values], got " +
                         Describe(value));
  }
  if (const nlohmann::json* u = r.Optional("uniform")) {
    d.kind = Distribution::Kind::kUniform;
    std::tie(d.a, d.b) = ReadPair(*u, file, r.FieldPath("uniform"), "a, b");
    if (!(d.a <= d.b)) r.Fail("uniform", "expected a <= b, got " + Describe(*u));
  } else if (const nlohmann::json* l = r.Optional("loguniform")) {
    d.kind = Distribution::Kind::kLogUniform;
    std::tie(d.a, d.b) = ReadPair(*l, file, r.FieldPath("loguniform"), "a, b");
    if (!(d.a > 0.0 && d.a <= d.b))
      r.Fail("loguniform", "expected 0 < a <= b, got " + Describe(*l));
  } else if (const nlohmann::json* n = r.Optional("normal")) {
    d.kind = Distribution::Kind::kNormal;
    std::tie(d.a, d.b) = ReadPair(*n, file, r.FieldPath("normal"), "mean, std");
    if (!(d.b >= 0.0)) r.Fail("normal", "expected a standard deviation >= 0, got " + Describe(*n));
  } else {
    d.kind = Distribution::Kind::kChoice;
    const nlohmann::json& c = r.Required("choice");
    if (!c.is_array() || c.empty()) {
      r.Fail("choice", "expected a non-empty array of numbers or strings, got " + Describe(c));
    }
    for (size_t k = 0; k < c.size(); ++k) {
      if (!c[k].is_number() && !c[k].is_string()) {
        throw InputError(file, r.FieldPath("choice") + "[" + std::to_string(k) + "]",
                         "expected a number or a string, got " + Describe(c[k]));
      }
      if (c[k].is_string() &&
          c[k].get<std::string>().find_first_of(",\"\n\r") != std::string::npos) {
        throw InputError(file, r.FieldPath("choice") + "[" + std::to_string(k) + "]",
                         "expected a string without commas, quotes or line breaks");
      }
      d.choices.push_back(c[k]);
    }
  }
  if (const nlohmann::json* clip = r.Optional("clip")) {
    if (d.kind != Distribution::Kind::kNormal)
      r.Fail("clip", "only a normal distribution takes a clip");
    const auto [lo, hi] = ReadPair(*clip, file, r.FieldPath("clip"), "low, high");
    if (!(lo <= hi)) r.Fail("clip", "expected low <= high, got " + Describe(*clip));
    d.clip_low = lo;
    d.clip_high = hi;
  }
  r.Finish();
  return d;
}

// The values at the ends of a distribution's range: what validation tries.
std::vector<nlohmann::json> Extremes(const Distribution& d) {
  switch (d.kind) {
    case Distribution::Kind::kUniform:
    case Distribution::Kind::kLogUniform:
      return {d.a, d.b};
    case Distribution::Kind::kNormal:
      // Unclipped, 1e-9 of the draws fall beyond 6 sigma; a field's range must take that.
      return {d.clip_low.value_or(d.a - 6.0 * d.b), d.clip_high.value_or(d.a + 6.0 * d.b)};
    case Distribution::Kind::kChoice:
      return d.choices;
  }
  return {};
}

// The file a campaign names in `field` (a scenario, a parameter file): beside the campaign, else
// in eodbench's data folder (FindBesideOrDataFile). InputError naming every place tried if
// neither has it.
fs::path FindNamedFile(const fs::path& folder, const std::string& name, const std::string& file,
                       const std::string& field, const std::string& what) {
  const NamedFile found = FindBesideOrDataFile(folder, name);
  if (found.path) return *found.path;
  std::string tried = found.tried.front().string() + " (beside the campaign)";
  if (found.tried.size() > 1) {
    tried += " nor in eodbench's data folder at ";
    for (size_t k = 1; k < found.tried.size(); ++k) {
      tried += (k > 1 ? ", " : "") + found.tried[k].string();
    }
  }
  throw InputError(file, field, "no " + what + " " + QuotedName(name) + ": not at " + tried);
}

// A controller's "params_file": the parameters of `law` that file holds, read and checked now
// (names, shapes, ranges), so that a typo, another law's file or a missing file stops the
// campaign with the entry and the file named.
nlohmann::json ReadParamsFile(const fs::path& path, const std::string& law, const std::string& file,
                              const std::string& field) {
  const nlohmann::json parameters =
      Translate<InputError>({file, field, ""}, [&] { return ReadJsonFile(path); });
  const LawEntry* entry = FindInCatalog(law);
  if (entry->needs_schedule) {
    throw InputError(file, field,
                     "the " + law +
                         " controller has no parameters (it plays a voltage "
                         "schedule); remove the \"params_file\"");
  }
  ParameterList checked = entry->law.defaults();
  Translate<InputError>({file, field, ""}, [&] {
    ApplyOverrides(checked, parameters, path.string() + " (parameters of '" + law + "')", "");
  });
  return parameters;
}

std::vector<CampaignController> ReadControllers(const nlohmann::json& value, const fs::path& folder,
                                                const std::string& file) {
  if (!value.is_array() || value.empty()) {
    throw InputError(file, "controllers",
                     "expected a non-empty array of names or {\"name\": law, \"label\": text, "
                     "\"params\": {...}} or {\"name\": law, \"label\": text, \"params_file\": "
                     "file}");
  }
  std::vector<CampaignController> controllers;
  std::set<std::string> labels;
  for (size_t k = 0; k < value.size(); ++k) {
    const std::string field = "controllers[" + std::to_string(k) + "]";
    CampaignController c;
    std::optional<std::string> params_file;  // as written in the entry
    if (value[k].is_string()) {
      c.law = value[k].get<std::string>();
      c.label = c.law;
    } else {
      JsonObjectReader r(value[k], file, field);
      c.law = r.String("name");
      c.label = r.StringOr("label", c.law);
      if (const nlohmann::json* p = r.Optional("params")) {
        if (!p->is_object()) r.Fail("params", "expected an object of parameter overrides");
        c.parameters = *p;
      }
      if (const nlohmann::json* f = r.Optional("params_file")) {
        if (r.Has("params")) {
          r.Fail("params_file",
                 "give the parameters in \"params\" or in a \"params_file\", not both (to "
                 "change a file's values, copy it and edit the copy)");
        }
        if (!f->is_string() || f->get<std::string>().empty()) {
          r.Fail("params_file",
                 "expected the path of a parameter file (what --params reads and `eodbench "
                 "tune --out` writes), got " +
                     Describe(*f));
        }
        params_file = f->get<std::string>();
      }
      r.Finish();
    }
    if (FindInCatalog(c.law) == nullptr) {
      throw InputError(file, field, UnknownControllerText(c.law));
    }
    if (params_file) {
      const std::string where = field + ".params_file";
      c.params_file = FindNamedFile(folder, *params_file, file, where, "parameter file");
      c.parameters = ReadParamsFile(c.params_file, c.law, file, where);
    }
    if (!IsSafeName(c.label)) {
      throw InputError(file, field,
                       "label " + QuotedName(c.label) + ": expected " +
                           std::string(SafeNameRule()) + " (it becomes part of file names)");
    }
    if (!labels.insert(c.label).second) {
      throw InputError(file, field,
                       "the label '" + c.label +
                           "' is used twice; give each "
                           "controller entry its own \"label\"");
    }
    controllers.push_back(std::move(c));
  }
  return controllers;
}

// Parses the scenario document as `eodbench run` would and builds every controller on it.
void CheckScenario(const Campaign& campaign, size_t s, const nlohmann::json& document,
                   const std::string& field, const std::string& what) {
  const CampaignScenario& scenario = campaign.scenarios[s];
  Translate<InputError>({campaign.file, field, what + ": "}, [&] {
    const PreparedScenario prepared = PrepareScenario(
        ParseScenario(document, scenario.path.string(), scenario.path.parent_path()));
    // One run must fit the memory budget (values drawn together past it make invalid rows).
    for (const CampaignController& c : campaign.controllers) {
      MakeRunPlan(prepared, CampaignRequest(campaign, c));
    }
  });
}

// "criterion": "tool" (the default), "joint", or {"tool_limit_cycle_mm": x}.
FailureCriterion ReadCriterion(const nlohmann::json* value, const std::string& file) {
  FailureCriterion criterion;
  if (value == nullptr) return criterion;
  if (value->is_string() && *value == "tool") return criterion;
  if (value->is_string() && *value == "joint") {
    criterion.kind = FailureCriterion::Kind::kJoint;
    return criterion;
  }
  if (value->is_object()) {
    JsonObjectReader r(*value, file, "criterion");
    criterion.tool_limit_cycle_mm =
        r.Number("tool_limit_cycle_mm", kMinToolLimitCycleMm, kMaxToolLimitCycleMm, "mm");
    r.Finish();
    return criterion;
  }
  throw InputError(file, "criterion",
                   "expected \"tool\" (the tool's limit cycle above " +
                       FormatExact(kToolLimitCycleFailureMm) +
                       " mm fails a run), \"joint\" (a joint's limit cycle above " +
                       FormatExact(kLimitCycleFailure) +
                       " deg fails it) or {\"tool_limit_cycle_mm\": a number in [" +
                       FormatExact(kMinToolLimitCycleMm) + ", " +
                       FormatExact(kMaxToolLimitCycleMm) + "]}, got " + Describe(*value));
}

}  // namespace

std::string_view FailureCriterionName(FailureCriterion::Kind kind) {
  return kind == FailureCriterion::Kind::kTool ? "tool" : "joint";
}

ControllerRequest CampaignRequest(const Campaign& campaign, const CampaignController& controller) {
  if (!controller.params_file.empty()) {
    // A flat file, as --params reads: its errors name the file and the parameter.
    return {.law = controller.law,
            .overrides = &controller.parameters,
            .overrides_file = controller.params_file.string(),
            .overrides_field = ""};
  }
  return {.law = controller.law,
          .overrides = &controller.parameters,
          .overrides_file = campaign.file,
          .overrides_field = "controllers." + controller.label + ".params"};
}

long long Campaign::Runs() const {
  return samples * static_cast<long long>(scenarios.size()) *
         static_cast<long long>(controllers.size());
}

namespace {

// What a campaign's runs read, each under a name a message can show: the campaign (its JSON
// re-serialised with sorted keys, so a reformatting is not a change), each base scenario
// likewise, every file each scenario's model reads (ModelFiles: the MJCF, what it includes,
// its meshes), the plugin library of each law it runs, and eodbench's version. Also the
// digests of those files for the provenance of its results.
std::vector<std::pair<std::string, std::string>> CampaignIdentity(const Campaign& campaign,
                                                                  const nlohmann::json& json,
                                                                  std::vector<FileDigest>* inputs) {
  std::vector<std::pair<std::string, std::string>> identity;
  identity.emplace_back("eodbench version", kVersion);
  identity.emplace_back("campaign file " + ShownPath(campaign.file), Sha256Hex(json.dump()));
  inputs->push_back(InputDigest("campaign", campaign.file));
  for (const CampaignScenario& s : campaign.scenarios) {
    identity.emplace_back("scenario " + ShownPath(s.path), Sha256Hex(s.source.dump()));
    const Scenario parsed = ParseScenario(s.source, s.path.string(), s.path.parent_path());
    for (FileDigest& d : ScenarioDigests(s.path, parsed.model)) inputs->push_back(std::move(d));
  }
  for (const CampaignController& c : campaign.controllers) {
    if (!c.params_file.empty()) inputs->push_back(InputDigest("params", c.params_file));
  }
  *inputs = Unique(std::move(*inputs));
  for (const FileDigest& d : *inputs) {
    if (d.role == "model" || d.role == "model file") {
      identity.emplace_back(d.role + " " + d.path, d.sha256);
    }
  }
  std::set<std::string> laws;
  for (const CampaignController& c : campaign.controllers) laws.insert(c.law);
  for (const LoadedPlugin& plugin : LoadedPlugins()) {
    for (const std::string& law : plugin.laws) {
      if (laws.count(law) > 0) {
        identity.emplace_back("plugin " + plugin.library.string() + " (law '" + law + "')",
                              plugin.sha256);
      }
    }
  }
  // Each parameter file as ReadControllers read it, once: what the runs use is what is hashed.
  for (const CampaignController& c : campaign.controllers) {
    if (c.params_file.empty()) continue;
    identity.emplace_back(
        "params file " + ShownPath(c.params_file) + " (controller '" + c.label + "')",
        Sha256Hex(c.parameters.dump()));
  }
  return identity;
}

}  // namespace

Campaign ReadCampaign(const fs::path& path) {
  const nlohmann::json json = ReadJsonFile(path);
  Campaign campaign;
  campaign.file = path.string();
  const std::string& file = campaign.file;
  const fs::path folder = path.parent_path();
  JsonObjectReader r(json, file, "");
  campaign.description = r.StringOr("description", "");

  const nlohmann::json& scenarios = r.Required("scenarios");
  if (!scenarios.is_array() || scenarios.empty()) {
    r.Fail("scenarios", "expected a non-empty array of scenario files (relative to this file)");
  }
  std::set<std::string> names;
  for (size_t k = 0; k < scenarios.size(); ++k) {
    const std::string field = "scenarios[" + std::to_string(k) + "]";
    if (!scenarios[k].is_string() || scenarios[k].get<std::string>().empty()) {
      throw InputError(file, field, "expected a scenario file name, got " + Describe(scenarios[k]));
    }
    CampaignScenario s;
    s.path = FindNamedFile(folder, scenarios[k].get<std::string>(), file, field, "scenario file");
    s.name = s.path.stem().string();
    if (!names.insert(s.name).second) {
      throw InputError(file, field,
                       "a second scenario called '" + s.name +
                           "': results are "
                           "keyed by the file's stem, so stems must differ");
    }
    if (!IsSafeName(s.name)) {
      throw InputError(file, field,
                       "the file's stem " + QuotedName(s.name) + " keys its results: expected " +
                           std::string(SafeNameRule()));
    }
    s.source = Translate<InputError>({file, field, ""}, [&] { return ReadJsonFile(s.path); });
    campaign.scenarios.push_back(std::move(s));
  }
  campaign.controllers = ReadControllers(r.Required("controllers"), folder, file);
  campaign.samples = r.Integer("samples", 1, kMaxSamples);
  campaign.seed = static_cast<std::uint64_t>(r.Integer("seed", 0, 9007199254740991LL));
  if (const nlohmann::json* set = r.Optional("set")) {
    if (!set->is_object()) r.Fail("set", "expected an object {\"/json/pointer\": value}");
    for (const auto& [pointer, value] : set->items()) campaign.set.emplace_back(pointer, value);
  }
  if (const nlohmann::json* vary = r.Optional("vary")) {
    if (!vary->is_object()) {
      r.Fail("vary", "expected an object {\"/json/pointer\": {distribution}}");
    }
    for (const auto& [pointer, value] : vary->items()) {
      campaign.vary.push_back({pointer, ReadDistribution(value, file, "vary." + pointer)});
    }
  }
  // The metrics a campaign's score may name: summed over the three joints, lower is better.
  const std::string score = r.StringOr("score", std::string(MetricKey(campaign.score)));
  try {
    campaign.score = MetricFromKey(score, &MetricInfo::campaign_score);
  } catch (const std::invalid_argument& e) {
    r.Fail("score", e.what());
  }
  campaign.criterion = ReadCriterion(r.Optional("criterion"), file);
  r.Finish();

  // Every pointer alone, at every end of its range, on every scenario, must make a scenario
  // `eodbench run` accepts; then all of them together at their sample-0 values.
  const std::vector<nlohmann::json> base = DrawSample(campaign, 0);
  for (size_t s = 0; s < campaign.scenarios.size(); ++s) {
    const std::string name = campaign.scenarios[s].name;
    nlohmann::json document = campaign.scenarios[s].source;
    // A pair, not a structured binding: clang 14 cannot capture a binding in a lambda.
    for (const auto& set : campaign.set) {
      Translate<std::invalid_argument>({file, "set." + set.first, "in " + name + ": "},
                                       [&] { SetAtPointer(document, set.first, set.second); });
    }
    CheckScenario(campaign, s, document,
                  campaign.set.empty() ? "scenarios[" + std::to_string(s) + "]" : "set",
                  "scenario " + name);
    for (size_t f = 0; f < campaign.vary.size(); ++f) {
      const VariedField& field = campaign.vary[f];
      for (const nlohmann::json& extreme : Extremes(field.distribution)) {
        nlohmann::json alone = document;
        Translate<std::invalid_argument>({file, "vary." + field.pointer, "in " + name + ": "},
                                         [&] { SetAtPointer(alone, field.pointer, extreme); });
        CheckScenario(campaign, s, alone, "vary." + field.pointer,
                      "at " + Describe(extreme) + " in " + name);
      }
    }
    if (!campaign.vary.empty()) {
      CheckScenario(campaign, s, SampleScenario(campaign, s, base), "vary", "sample 0 of " + name);
    }
  }

  campaign.identity = CampaignIdentity(campaign, json, &campaign.inputs);
  // The failure criterion as resolved, default included: a results folder written under
  // another rule (or before there was a choice) holds another `failed` column.
  campaign.identity.emplace_back("failure criterion",
                                 std::string(FailureCriterionName(campaign.criterion.kind)) + " " +
                                     FormatExact(campaign.criterion.tool_limit_cycle_mm));
  for (const CampaignScenario& s : campaign.scenarios) {
    const Scenario parsed = ParseScenario(s.source, s.path.string(), s.path.parent_path());
    std::string what = s.source.dump() + "\n";
    for (const auto& set : campaign.set) what += set.first + "=" + set.second.dump() + "\n";
    for (const FileDigest& d : ScenarioDigests(s.path, parsed.model)) {
      if (d.role != "scenario") what += d.role + " " + d.sha256 + "\n";
    }
    campaign.scenario_hashes.push_back(Sha256Hex(what));
  }
  std::string canonical = "eodbench campaign identity\n";
  for (const auto& [what, digest] : campaign.identity) canonical += what + "\t" + digest + "\n";
  campaign.hash = Sha256Hex(canonical);
  return campaign;
}

}  // namespace eodbench
