// Plugins that are wrong in one way each, for the loader's tests (plugin_cli_test.cc). One
// BAD_PLUGIN_<fault> macro is defined per build.
#include <stdexcept>

#include "bench/plugin/plugin_api.h"
#include "controllers/pid/pid.h"

namespace {

[[maybe_unused]] void Register(eodbench::PluginRegistry& registry) {
#if defined(BAD_PLUGIN_throws)
  (void)registry;
  throw std::runtime_error("the plugin's own registration failed");
#elif defined(BAD_PLUGIN_duplicate)
  registry.Add({eodbench::MakeControlLaw<eodbench::PidController>("a second pid"), {}});
#elif defined(BAD_PLUGIN_empty)
  (void)registry;
#elif defined(BAD_PLUGIN_path_name)
  // A law name that would walk out of an output folder once it is part of a file name.
  eodbench::ControlLaw law = eodbench::MakeControlLaw<eodbench::PidController>("renamed pid");
  law.name = "a/../../../../x";
  registry.Add({law, {}});
#elif defined(BAD_PLUGIN_line_break_name)
  // A law name that would break the tables' lines and a CSV's rows.
  eodbench::ControlLaw law = eodbench::MakeControlLaw<eodbench::PidController>("renamed pid");
  law.name = "pid\ncopy";
  registry.Add({law, {}});
#elif defined(BAD_PLUGIN_bad_start)
  // What a box written without its start used to become: a search from 0, outside the box.
  eodbench::ControlLaw law = eodbench::MakeControlLaw<eodbench::PidController>("renamed pid");
  law.name = "pid_copy";
  registry.Add({law, {{"kp", 10.0, 3000.0, true, 0.0}}});
#else
  eodbench::ControlLaw law = eodbench::MakeControlLaw<eodbench::PidController>("renamed pid");
  law.name = "pid_copy";
  registry.Add({law, {}});
#endif
}

}  // namespace

#if defined(BAD_PLUGIN_abi)
extern "C" __attribute__((visibility("default"))) const EodbenchPlugin* eodbench_plugin_v1() {
  static const EodbenchPlugin record = {99,  // no eodbench loads ABI 99
                                        sizeof(eodbench::LawEntry),
                                        sizeof(eodbench::PluginRegistry), "abi", Register};
  return &record;
}
#elif defined(BAD_PLUGIN_missing_symbol)
extern "C" __attribute__((visibility("default"))) int not_an_eodbench_plugin() { return 0; }
#else
EODBENCH_PLUGIN("bad", Register)
#endif
