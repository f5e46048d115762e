#ifndef EODBENCH_BENCH_CATALOG_CONTROL_LAWS_H_
#define EODBENCH_BENCH_CATALOG_CONTROL_LAWS_H_

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "bench/catalog/law_entry.h"

namespace eodbench {

// Every control law the CLI, the tables, the tuner and the tests can use, in report order:
// the built-ins (control_laws.cc, one entry each), then the laws of the plugins loaded so far
// (plugins.h). The one list the CLI's choices, the tables' labels and the figures' colours
// come from. Reading it loads nothing: main() and the tests' main load plugins explicitly.
std::span<const LawEntry> Catalog();

// Appends laws to the catalog (plugins.cc, and tests that add a law). Throws
// std::invalid_argument, adding none, if a name is empty or taken, a law has no factory or
// no defaults, its tuning box does not fit its parameters (ValidateTuningBox), or its colour
// is not "#rrggbb". Not thread-safe: call before any command runs.
void AppendToCatalog(std::vector<LawEntry> entries);

// The entry called `name`, or nullptr.
const LawEntry* FindInCatalog(std::string_view name);

// The names of the catalog, in order, joined by ", " (for messages and --help).
std::string CatalogNames();

// The names of the closed-loop laws (every entry but those that need a schedule), in order:
// what tables, tune, conform and sensitivity compare by default.
std::vector<std::string> ClosedLoopLawNames();

// `names` joined by ", ", for messages.
std::string JoinNames(std::span<const std::string> names);

// The one message for a controller name that is no law of the catalog (every verb, the scenarios'
// "controllers" and the campaigns say it alike): the `expected` names, the built-ins' first and
// then each loaded plugin's with its library, and how a plugin's law is loaded, e.g.
//   unknown controller 'stsmc'; expected one of pid, rcsmc (built in) or smc (plugin
//   my_controller, libmy_controller.so); a plugin's law is there once its library is loaded:
//   --plugin lib.so (repeatable) or EODBENCH_PLUGIN_PATH=a.so:b.so
std::string UnknownControllerText(std::string_view name, std::span<const std::string> expected);
// The same, expecting any law of the catalog.
std::string UnknownControllerText(std::string_view name);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_CATALOG_CONTROL_LAWS_H_
