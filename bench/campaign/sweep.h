#ifndef EODBENCH_BENCH_CAMPAIGN_SWEEP_H_
#define EODBENCH_BENCH_CAMPAIGN_SWEEP_H_

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "bench/campaign/campaign.h"
#include "bench/campaign/run_row.h"

namespace eodbench {

// `eodbench sweep` and `eodbench merge` (campaigns/README.md).
//
// The results folder DIR:
//   campaign.json             which campaign (its file and hash) the folder belongs to
//   journal.tsv               rows as they finish, in any order (deleted when complete)
//   runs.csv                  every row, in run order (run_row.h has the columns)
//   summary.json, summary.md  the statistics (summary.h)
//   figures/                  box plots per scenario (FigureStep: the CLI's runs
//                             scripts/campaign_figures.py)
//   traces/                   with --traces: each run's trace CSV
//   shards/K-of-N/            with --shard K/N: journal.tsv, then rows.csv + complete.json
//
// Each finished run is one line "crc32<TAB>row" appended to the journal with one write(2), so
// a SIGKILL at any moment loses at most the runs in flight, and the same command later picks
// up where it stopped: lines whose CRC-32 does not match (a torn last line) are dropped, no
// finished run is computed again, and the outputs end byte-identical to an uninterrupted run.
// An advisory lock (flock on DIR/.lock) keeps a second writer out of the same DIR; a shard
// holds it only while it claims DIR, then DIR/shards/K-of-N/.lock, so that the shards of one
// split can run at once.

struct Shard {
  int index = 0;  // K, 0-based
  int count = 1;  // N
};

// The memory a sweep or a merge holds per run of its campaign, whatever it runs: two row
// indexes (RowLocation, journal.h) and two lists of run numbers. A campaign whose runs need more
// than kMemoryBudgetBytes (bench/runner/memory_budget.h) of it is refused up front (InputError
// naming the campaign's samples, exit 2) before its folder is claimed.
inline constexpr std::uint64_t kSweepBytesPerRun = 64;

// "K/N" with 0 <= K < N <= 100000; InputError naming --shard otherwise.
Shard ParseShard(const std::string& text);

// Draws DIR/figures from DIR/runs.csv (and campaign.file's name, campaign.score) once every row
// is in, while the sweep still holds DIR, before the journal goes: a sweep killed while it runs
// draws them again when resumed. Returns whether it drew them; a temporary it leaves in DIR is
// one of bench/io/temporaries.h's, removed by the next sweep. A step that fails throws
// OutputError naming DIR/figures (exit 2): runs.csv and the summaries are in place by then. The
// library starts no process: the CLI's step runs the figure script (bench/cli/sweep_command.cc).
using FigureStep = std::function<bool(const std::filesystem::path& out, const Campaign& campaign)>;

struct SweepOptions {
  std::filesystem::path campaign;
  std::filesystem::path out;
  int jobs = 0;  // 0: one per core
  bool traces = false;
  std::optional<Shard> shard;
  bool progress = false;  // a progress line on stderr (when it is a terminal)
  // Each run in a worker process (bench/runner/isolation.h) instead of a thread: a law that
  // crashes, exits or hangs makes its run's row "crashed" or "timed_out" and the sweep goes on.
  bool isolate = false;
  FigureStep figures;  // none: no figures
};

struct SweepReport {
  long long runs = 0;      // in this sweep's share (the campaign, or the shard)
  long long resumed = 0;   // found finished in the journal
  long long computed = 0;  // run now
  long long untraced = 0;  // with --traces: runs found finished whose trace is missing
  double seconds = 0.0;    // wall time
  int jobs = 1;
  bool isolated = false;  // whether the runs ran in worker processes
  bool figures = false;   // whether the figures were drawn
};

// Runs (or resumes) the campaign into options.out. InputError (exit 2) for a bad campaign,
// a folder made by another campaign, or a folder another eodbench is writing.
SweepReport RunSweep(const SweepOptions& options);

// Combines DIR/shards/*-of-N into the one-machine outputs. InputError naming the shard for a
// missing, partial or foreign one; nothing is written then. `figures` as SweepOptions::figures.
SweepReport MergeShards(const std::filesystem::path& out, const FigureStep& figures = {});

// The row of run `run` of the campaign, computed as a sweep does (for tests and tools); with
// `trace_csv`, also the run's trace (TraceCsv). A sample whose scenario or parameters are
// refused (InputError, ParameterError) is an invalid row saying why; a law that throws in Reset
// or overruns the deadline (LawFailure) a crashed or timed_out row; anything else it throws
// (a bug, std::bad_alloc) propagates and stops the sweep.
RunRow RunCampaignRow(const Campaign& campaign, long long run, std::string* trace_csv = nullptr);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_CAMPAIGN_SWEEP_H_
