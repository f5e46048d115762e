#include "bench/catalog/control_laws.h"

#include <algorithm>
#include <stdexcept>

#include "bench/catalog/plugins.h"

namespace eodbench {
namespace {

std::vector<ControlLawEntry>& Entries() {
  static std::vector<ControlLawEntry> entries = [] {
    std::vector<ControlLawEntry> built_in;
    for (const ControlLaw& law : ControlLaws()) {
      built_in.push_back({law, BuiltinTuningBox(law.name)});
    }
    return built_in;
  }();
  return entries;
}

// The plugins of EODBENCH_PLUGIN_PATH join the catalog the first time anyone looks at it, so
// that every program (the CLI, the tests) sees them; a bad one throws InputError from there.
void LoadPluginPathOnce() {
  static bool loaded = false;
  if (loaded) return;
  loaded = true;
  for (const auto& library : PluginPathLibraries()) LoadPlugin(library);
}

}  // namespace

std::span<const ControlLawEntry> Catalog() {
  LoadPluginPathOnce();
  return Entries();
}

const ControlLawEntry* FindInCatalog(std::string_view name) {
  LoadPluginPathOnce();
  for (const ControlLawEntry& entry : Entries()) {
    if (entry.law.name == name) return &entry;
  }
  return nullptr;
}

void AppendToCatalog(std::vector<ControlLawEntry> entries) {
  std::vector<std::string> names;
  for (const ControlLawEntry& e : entries) {
    const std::string& name = e.law.name;
    if (name.empty()) throw std::invalid_argument("a law without a name");
    if (name == "replay") throw std::invalid_argument("'replay' is eodbench's own; pick another name");
    const bool taken = std::any_of(Entries().begin(), Entries().end(),
                                   [&](const ControlLawEntry& x) { return x.law.name == name; });
    if (taken || std::find(names.begin(), names.end(), name) != names.end()) {
      throw std::invalid_argument("a second law called '" + name + "'");
    }
    if (!e.law.make) throw std::invalid_argument("law '" + name + "' has no factory (make)");
    if (!e.law.defaults) throw std::invalid_argument("law '" + name + "' has no defaults()");
    try {
      ValidateTuningBox(e.tuning, e.law.defaults());
    } catch (const std::invalid_argument& x) {
      throw std::invalid_argument("law '" + name + "', tuning box: " + x.what());
    }
    names.push_back(name);
  }
  for (ControlLawEntry& e : entries) Entries().push_back(std::move(e));
}

std::string CatalogNames() {
  LoadPluginPathOnce();
  std::string names;
  for (const ControlLawEntry& entry : Entries()) {
    names += (names.empty() ? "" : ", ") + entry.law.name;
  }
  return names;
}

}  // namespace eodbench
