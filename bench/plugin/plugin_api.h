#ifndef EODBENCH_BENCH_PLUGIN_PLUGIN_API_H_
#define EODBENCH_BENCH_PLUGIN_PLUGIN_API_H_

// The controller plugin interface: a shared library that `eodbench --plugin lib.so ...` (or
// EODBENCH_PLUGIN_PATH=lib1.so:lib2.so) loads, and whose control laws then work in every verb
// exactly like the built-in ones. Header-only; a plugin links eodbench::controllers.
//
//   #include "bench/plugin/plugin_api.h"
//   void RegisterLaws(eodbench::PluginRegistry& registry) {
//     registry.Add({.law = eodbench::MakeControlLaw<MyController>("my law, one line"),
//                   .tuning = {{"kp", 10.0, 5000.0, true, 400.0}},   // its tuning box
//                   .label = "My law", .colour = "#ff7f0e"});       // optional
//   }
//   EODBENCH_PLUGIN("my_plugin", RegisterLaws)
//
// The one entry point is the C function eodbench_plugin_v1(); it returns the plugin's
// EodbenchPlugin record. eodbench refuses (exit 2, one line naming the library) a library
// without that symbol, one built for another ABI version or against other headers (the
// record's sizes), one whose RegisterLaws throws, and a law whose name is empty or already
// taken (by a built-in or another plugin). A plugin's law is a LawEntry like a built-in's
// (bench/catalog/law_entry.h), so it has the same fields and is checked the same way. The types
// that cross the boundary are C++ (ControlLaw holds std::function and std::string), so a plugin
// must be built with the same compiler and standard library as eodbench, against the headers of the
// same eodbench version: find_package(eodbench <version> EXACT) gives both. A loaded library stays
// loaded until the process ends.

#include <cstddef>
#include <vector>

#include "bench/catalog/law_entry.h"

// Bumped whenever Controller, ControlLaw, ControllerContext, LawEntry, TuningBox, PluginRegistry
// or EodbenchPlugin change. 2: LawEntry (label, colour, role, needs_schedule) replaced PluginLaw,
// and ControllerContext has a schedule. 3: Controller::Signals() (name, unit, description of
// each signal; controllers/common/signals.h) replaced SignalNames(), so the vtable changed
// while no size did; a law's signal units are checked when it is built.
#define EODBENCH_PLUGIN_ABI_VERSION 3

namespace eodbench {

// What a plugin's registration function is given: it adds its laws here.
class PluginRegistry {
 public:
  virtual ~PluginRegistry() = default;
  virtual void Add(LawEntry law) = 0;
};

}  // namespace eodbench

extern "C" {

// The record a plugin's eodbench_plugin_v1() returns (static storage).
struct EodbenchPlugin {
  int abi_version;            // EODBENCH_PLUGIN_ABI_VERSION when the plugin was built
  std::size_t law_size;       // sizeof(eodbench::LawEntry) then
  std::size_t registry_size;  // sizeof(eodbench::PluginRegistry) then
  const char* name;           // for messages
  void (*register_laws)(eodbench::PluginRegistry& registry);
};

}  // extern "C"

// Defines the entry point: EODBENCH_PLUGIN("name", RegisterFunction).
#define EODBENCH_PLUGIN(plugin_name, register_function)                                            \
  extern "C" __attribute__((visibility("default"))) const EodbenchPlugin* eodbench_plugin_v1() {   \
    static const EodbenchPlugin record = {EODBENCH_PLUGIN_ABI_VERSION, sizeof(eodbench::LawEntry), \
                                          sizeof(eodbench::PluginRegistry), plugin_name,           \
                                          register_function};                                      \
    return &record;                                                                                \
  }

#endif  // EODBENCH_BENCH_PLUGIN_PLUGIN_API_H_
