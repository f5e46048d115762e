// eodbench --list-effects [--json]: the real-arm effects of bench/plant/effect_table.h, for
// people and for scripts (.ci/run asks it where each identified value lives in a scenario).
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "bench/cli/commands.h"
#include "bench/io/files.h"
#include "bench/io/format.h"
#include "bench/plant/effect_table.h"

namespace eodbench {
namespace {

nlohmann::json RangeJson(const EffectRange& range) { return {range.min, range.max}; }

nlohmann::json EffectsJson() {
  nlohmann::json effects = nlohmann::json::array();
  for (const EffectEntry& e : Effects()) {
    effects.push_back({{"key", e.key},
                       {"section", EffectSectionKey(e.section)},
                       {"pointer", e.Pointer()},
                       {"unit", e.unit},
                       {"legal", RangeJson(e.legal)},
                       {"prior", RangeJson(e.prior)},
                       {"physical", RangeJson(e.physical)},
                       {"off", e.off},
                       {"absent_is_off", e.optional()},
                       {"per_joint", e.per_joint()},
                       {"whole", e.whole()},
                       {"meaning", e.meaning}});
  }
  return {{"effects", effects}};
}

void PrintEffectsText() {
  std::cout << "The real arm's effects (bench/plant/effect_table.h). A plant key takes one number "
               "for every joint or [q1, q2, q3]; legal: what a scenario accepts; prior: the real "
               "arm's plausible range before any data; physical: what physics allows (the "
               "identification's search bounds).\n\n";
  auto column = [](const std::string& text, int width) {
    std::cout << std::left << std::setw(width) << text;
  };
  column("key", 29), column("unit", 9), column("off", 14), column("legal", 13), column("prior", 14);
  column("physical", 14);
  std::cout << "meaning\n";
  for (const EffectEntry& e : Effects()) {
    column(e.Path(), 29);
    column(e.unit.empty() ? "-" : std::string(e.unit), 9);
    column(FormatExact(e.off) + (e.optional() ? " (absent)" : ""), 14);
    column(FormatRange(e.legal.min, e.legal.max, ""), 13);
    column(FormatRange(e.prior.min, e.prior.max, ""), 14);
    column(FormatRange(e.physical.min, e.physical.max, ""), 14);
    std::cout << e.meaning << (e.whole() ? " (whole numbers)" : "") << "\n";
  }
}

}  // namespace

void AddListEffectsFlag(CLI::App& app) {
  // --json may be shared with other listing flags: whichever comes first adds it.
  if (app.get_option_no_throw("--json") == nullptr) {
    app.add_flag("--json")->description("With a --list-* flag: print JSON instead of a table");
  }
  app.add_flag_callback(
      "--list-effects",
      [&app] {
        if (app.count("--json") > 0) {
          std::cout << EffectsJson().dump(2) << "\n";
        } else {
          PrintEffectsText();
        }
        FlushStdout();
        throw CLI::Success();
      },
      "List the real-arm effects (plant and sensors.latency_samples keys, units, legal and prior "
      "ranges, off values) and exit; with --json as JSON");
}

}  // namespace eodbench
