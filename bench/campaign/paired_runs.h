#ifndef EODBENCH_BENCH_CAMPAIGN_PAIRED_RUNS_H_
#define EODBENCH_BENCH_CAMPAIGN_PAIRED_RUNS_H_

// The rows of one or more runs.csv files (campaigns/README.md, "The outputs"), paired by
// (scenario, sample) between controllers: what `eodbench compare` compares. Columns are found
// by their header names, so columns this does not know (added later, or a campaign's drawn
// pointers) are carried along, not misread.

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "bench/campaign/paired_comparison.h"

namespace eodbench {

struct PairedScenario {
  std::string name;
  std::vector<long long> samples;        // sorted
  std::vector<std::size_t> controllers;  // indices into PairedRuns::controllers, in order
  // values[k][m][i]: controllers[k]'s metric m on samples[i], summed over the three joints
  // (q1 + q2 + q3, in that order); NaN unless the run is ok with a value on every joint.
  std::vector<std::vector<std::vector<double>>> values;
};

struct PairedRuns {
  std::vector<std::string> controllers;   // in order of first appearance
  std::vector<PairedScenario> scenarios;  // in order of first appearance
};

// Reads each input: a results folder (its runs.csv) or a runs.csv file. InputError (exit 2)
// naming the file and the field for: a missing or unreadable file; a header without sample,
// scenario, controller, status or a metric's _q1 … _q3; a row with the wrong number of cells,
// a sample that is not a whole number ≥ 0, an empty scenario or controller, an unknown status, a
// metric cell that is not a finite number; a second row for one (scenario, sample, controller);
// rows of one (scenario, sample) whose drawn values (the columns between controller and status that
// both files have) differ, i.e. runs not on the same draws; a (scenario, sample) that some
// controller of the scenario has no row for (unpaired rows); and fewer than two controllers in
// every scenario.
PairedRuns ReadPairedRuns(const std::vector<std::filesystem::path>& inputs,
                          std::span<const ComparedMetric> metrics);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_CAMPAIGN_PAIRED_RUNS_H_
