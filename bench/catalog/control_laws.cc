#include "bench/catalog/control_laws.h"

#include <algorithm>
#include <stdexcept>

#include "bench/catalog/plugins.h"
#include "bench/io/names.h"
#include "controllers/abftsmc/abftsmc.h"
#include "controllers/computed_torque/computed_torque.h"
#include "controllers/pid/pid.h"
#include "controllers/rcsmc/rcsmc.h"
#include "controllers/replay/replay.h"

namespace eodbench {
namespace {

// Replay is not a law with parameters: it applies the schedule it is given.
ControlLaw ReplayLaw() {
  ControlLaw law;
  law.name = "replay";
  law.summary = "applies a logged voltage schedule open loop (--voltages or the scenario's)";
  law.defaults = [] { return ParameterList{}; };
  law.make = [](const ParameterList&,
                const ControllerContext& context) -> std::unique_ptr<Controller> {
    return std::make_unique<ReplayController>(
        std::vector<VoltageRow>(context.schedule.begin(), context.schedule.end()));
  };
  return law;
}

// The built-in laws, in report order: one entry each, listed explicitly (no static
// registration). A new law is its folder under controllers/ and one entry here. Tuning
// boxes: one value for all three joints, start = the provisional value before tuning;
// ABFTSMC keeps Table 3 and tunes only its learning rate.
std::vector<LawEntry> BuiltInLaws() {
  std::vector<LawEntry> laws = {
      {.law = MakeControlLaw<PidController>(
           "independent PID per joint with anti-windup and filtered derivative (baseline)"),
       .tuning = {{"kp", 10.0, 3000.0, true, 300.0},
                  {"ki", 1.0, 1e4, true, 600.0},
                  {"kd", 0.05, 100.0, true, 5.0}},
       .label = "PID",
       .colour = "#d62728",
       .paper = PaperRole::kBaseline},
      {.law = MakeControlLaw<RcsmcController>(
           "continuous terminal sliding mode + extended state observer, ref. [34]"),
       .tuning = {{"c", 1.0, 100.0, true, 10.0},
                  {"k1", 0.5, 200.0, true, 10.0},
                  {"k2", 0.05, 100.0, true, 2.0},
                  {"observer_bandwidth", 5.0, 300.0, true, 40.0}},
       .label = "RCSMC",
       .colour = "#1f77b4",
       .paper = PaperRole::kBaseline},
      {.law = MakeControlLaw<AbftsmcController>(
           "adaptive backstepping fast-terminal sliding mode, eqs. (14)-(32)"),
       .tuning = {{"learning_rate", 0.1, 1e4, true, 20.0}},
       .label = "ABFTSMC",
       .colour = "#2ca02c",
       .paper = PaperRole::kProposed},
      // The worked example of controllers/README.md, not one of the paper's controllers.
      {.law = MakeControlLaw<ComputedTorqueController>(
           "computed-torque PD on the nominal model (README example)"),
       .tuning = {{"kp", 10.0, 5000.0, true, 400.0}, {"kd", 1.0, 200.0, true, 40.0}},
       .label = "CTPD",
       .colour = "#9467bd"},
      {.law = ReplayLaw(), .needs_schedule = true},
  };
  return laws;
}

std::vector<LawEntry>& Entries() {
  static std::vector<LawEntry> entries = BuiltInLaws();
  return entries;
}

bool IsColour(const std::string& colour) {
  return colour.size() == 7 && colour[0] == '#' &&
         std::all_of(colour.begin() + 1, colour.end(), [](char c) { return std::isxdigit(c); });
}

}  // namespace

std::span<const LawEntry> Catalog() { return Entries(); }

const LawEntry* FindInCatalog(std::string_view name) {
  for (const LawEntry& entry : Entries()) {
    if (entry.law.name == name) return &entry;
  }
  return nullptr;
}

void AppendToCatalog(std::vector<LawEntry> entries) {
  std::vector<std::string> names;
  for (const LawEntry& e : entries) {
    const std::string& name = e.law.name;
    if (!IsSafeName(name)) {
      throw std::invalid_argument("law name " + QuotedName(name) + ": expected " +
                                  std::string(SafeNameRule()));
    }
    if (FindInCatalog(name) != nullptr ||
        std::find(names.begin(), names.end(), name) != names.end()) {
      throw std::invalid_argument("a second law called '" + name + "'");
    }
    if (!e.law.make) throw std::invalid_argument("law '" + name + "' has no factory (make)");
    if (!e.law.defaults) throw std::invalid_argument("law '" + name + "' has no defaults()");
    if (!e.colour.empty() && !IsColour(e.colour)) {
      throw std::invalid_argument("law '" + name + "', colour: expected \"#rrggbb\", got \"" +
                                  e.colour + "\"");
    }
    try {
      ValidateTuningBox(e.tuning, e.law.defaults());
    } catch (const std::invalid_argument& x) {
      throw std::invalid_argument("law '" + name + "', tuning box: " + x.what());
    }
    names.push_back(name);
  }
  for (LawEntry& e : entries) Entries().push_back(std::move(e));
}

std::string CatalogNames() {
  std::vector<std::string> names;
  for (const LawEntry& entry : Entries()) names.push_back(entry.law.name);
  return JoinNames(names);
}

std::string JoinNames(std::span<const std::string> names) {
  std::string joined;
  for (const std::string& name : names) joined += (joined.empty() ? "" : ", ") + name;
  return joined;
}

std::string UnknownControllerText(std::string_view name, std::span<const std::string> expected) {
  std::vector<std::string> built_in = {expected.begin(), expected.end()};
  std::vector<std::string> from_plugins;  // "smc (plugin my_controller, libmy_controller.so)"
  for (const LoadedPlugin& plugin : LoadedPlugins()) {
    std::vector<std::string> laws;
    for (const std::string& law : plugin.laws) {
      const auto it = std::find(built_in.begin(), built_in.end(), law);
      if (it == built_in.end()) continue;
      built_in.erase(it);
      laws.push_back(law);
    }
    if (laws.empty()) continue;
    from_plugins.push_back(JoinNames(laws) + " (plugin " +
                           (plugin.name.empty() ? "" : plugin.name + ", ") +
                           plugin.library.filename().string() + ")");
  }
  std::string text = "unknown controller '" + std::string(name) + "'; expected one of " +
                     JoinNames(built_in) + " (built in";
  if (LoadedPlugins().empty()) {
    text += "; no plugin is loaded)";
  } else {
    text += ")";
    for (size_t k = 0; k < from_plugins.size(); ++k) {
      text += (k + 1 == from_plugins.size() ? " or " : ", ") + from_plugins[k];
    }
  }
  return text +
         "; a plugin's law is there once its library is loaded: --plugin lib.so (repeatable) or "
         "EODBENCH_PLUGIN_PATH=a.so:b.so";
}

std::string UnknownControllerText(std::string_view name) {
  std::vector<std::string> names;
  for (const LawEntry& entry : Entries()) names.push_back(entry.law.name);
  return UnknownControllerText(name, names);
}

std::vector<std::string> ClosedLoopLawNames() {
  std::vector<std::string> names;
  for (const LawEntry& entry : Entries()) {
    if (!entry.needs_schedule) names.push_back(entry.law.name);
  }
  return names;
}

}  // namespace eodbench
