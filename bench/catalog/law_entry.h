#ifndef EODBENCH_BENCH_CATALOG_LAW_ENTRY_H_
#define EODBENCH_BENCH_CATALOG_LAW_ENTRY_H_

#include <string>

#include "bench/catalog/tuning_box.h"
#include "controllers/registry.h"

namespace eodbench {

// The part a law plays in the paper's comparison: its tables and figures name the paper's
// laws by the paper's names, and mark the one it proposes.
enum class PaperRole { kNone, kBaseline, kProposed };

// Everything eodbench knows about one control law, described once: built-ins (catalog.cc's
// list) and plugins (bench/plugin/plugin_api.h) fill the same struct. Header-only, so that a
// plugin needs no eodbench library but controllers.
struct LawEntry {
  ControlLaw law{};      // name, one-line summary, defaults and factory (controllers/registry.h)
  TuningBox tuning{};    // what `eodbench tune` may search; empty: nothing
  std::string label{};   // the name in tables and figure legends; empty: law.name
  std::string colour{};  // "#rrggbb", the law's colour in every figure; empty: the figures pick one
  PaperRole paper = PaperRole::kNone;
  // Built from a voltage schedule (ControllerContext::schedule) rather than closed-loop
  // parameters: it takes --voltages, no --params, and comparisons (tables, tune, conform,
  // sensitivity) leave it out.
  bool needs_schedule = false;

  const std::string& Label() const { return label.empty() ? law.name : label; }
};

}  // namespace eodbench

#endif  // EODBENCH_BENCH_CATALOG_LAW_ENTRY_H_
