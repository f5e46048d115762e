#ifndef EODBENCH_BENCH_CATALOG_PLUGINS_H_
#define EODBENCH_BENCH_CATALOG_PLUGINS_H_

#include <filesystem>
#include <string>
#include <vector>

namespace eodbench {

// Loads a controller plugin (bench/plugin/plugin_api.h) and adds its laws to the catalog
// (control_laws.h), after the built-ins and the plugins loaded before it. Returns the names
// of the laws it added. InputError naming the library for anything wrong: not a loadable
// shared library, no eodbench_plugin_v1, another ABI version or other headers, a
// registration that throws, a law with an empty name, no factory, a name already taken, or
// defaults() that throws. Nothing is added when it fails. Call before any command runs.
std::vector<std::string> LoadPlugin(const std::filesystem::path& library);

// LoadPlugin() of each, in order: what main() does with PluginPathLibraries() and then
// PluginsToLoad(), before any command runs, and the tests' main with PluginPathLibraries().
void LoadPlugins(const std::vector<std::filesystem::path>& libraries);

// The libraries named by --plugin options in argv (--plugin X or --plugin=X), in order.
std::vector<std::filesystem::path> PluginsToLoad(int argc, const char* const* argv);

// The libraries of EODBENCH_PLUGIN_PATH (colon-separated), loaded before any --plugin.
std::vector<std::filesystem::path> PluginPathLibraries();

// The plugins loaded so far and the laws each added, for --help and the reports.
struct LoadedPlugin {
  std::filesystem::path library;  // absolute, as loaded
  std::string name;
  std::vector<std::string> laws;
  std::string sha256;  // of the library's bytes, read just before it was loaded
  int abi = 0;         // the plugin ABI it was built for (EODBENCH_PLUGIN_ABI_VERSION)
};
const std::vector<LoadedPlugin>& LoadedPlugins();

}  // namespace eodbench

#endif  // EODBENCH_BENCH_CATALOG_PLUGINS_H_
