#ifndef EODBENCH_BENCH_CLI_LIST_LAWS_H_
#define EODBENCH_BENCH_CLI_LIST_LAWS_H_

namespace eodbench {

// `eodbench --list-laws`: the catalog, one law a line (name, label, summary), after the plugins
// loaded. With `json`, {"laws": [{"name", "label", "colour" (null: none), "paper"
// ("baseline", "proposed" or "none"), "needs_schedule", "summary", "tuning": [{"name",
// "lower", "upper", "log", "start"}]}]}, in report order: what scripts/figures.py reads for its
// labels and colours.
void PrintLaws(bool json);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_CLI_LIST_LAWS_H_
