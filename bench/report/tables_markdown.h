#ifndef EODBENCH_BENCH_REPORT_TABLES_MARKDOWN_H_
#define EODBENCH_BENCH_REPORT_TABLES_MARKDOWN_H_

#include <span>
#include <string>

#include "bench/report/tables.h"

namespace eodbench {

// tables.md: the tables in the layout of the paper's Tables 4-9, ours beside the paper's, the
// further metrics, the note on the paper's IAE and the claims.
std::string TablesMarkdown(const Tables& tables);

// "Parameters: ...\n\n": the line saying where each of `controllers` took its parameters from
// (sources[c]: a protocol set's file, a --params file, or, missing or without a file, the
// scenario's own), as tables.md prints it under each section and sensitivity.md under its title.
std::string ParamsLineText(std::span<const std::string> controllers,
                           std::span<const ParamsSource> sources);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_REPORT_TABLES_MARKDOWN_H_
