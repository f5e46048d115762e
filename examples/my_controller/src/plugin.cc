// The plugin's one entry point: it registers the law as a catalog entry, like a built-in's
// (bench/catalog/law_entry.h): its factory, what `eodbench tune` may search, and how the
// figures draw it.
#include "bench/plugin/plugin_api.h"
#include "controllers/registry.h"
#include "sliding_mode.h"

namespace {

void RegisterLaws(eodbench::PluginRegistry& registry) {
  registry.Add({.law = eodbench::MakeControlLaw<my_controller::SlidingModeController>(
                    "sliding mode with a boundary layer and gravity compensation (example plugin)"),
                // name, lower, upper, log scale, start: one value for all three joints
                .tuning = {{"lambda", 2.0, 200.0, true, 20.0}, {"k", 0.5, 12.0, true, 6.0}},
                .label = "SMC",         // its name in figure legends (empty: "smc")
                .colour = "#ff7f0e"});  // "#rrggbb" (empty: the figures pick a free one)
}

}  // namespace

EODBENCH_PLUGIN("my_controller", RegisterLaws)
