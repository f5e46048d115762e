#include "bench/campaign/sweep.h"

#include <unistd.h>  // off_t

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "bench/campaign/journal.h"
#include "bench/campaign/results_folder.h"
#include "bench/campaign/sampler.h"
#include "bench/campaign/summary.h"
#include "bench/catalog/run_guard.h"
#include "bench/io/demand.h"
#include "bench/io/files.h"
#include "bench/io/format.h"
#include "bench/io/input_error.h"
#include "bench/io/json_reader.h"
#include "bench/io/output_set.h"
#include "bench/io/streamed_file.h"
#include "bench/io/temporaries.h"
#include "bench/runner/controller_setup.h"
#include "bench/runner/experiment.h"
#include "bench/runner/isolation.h"
#include "bench/runner/job_pool.h"
#include "bench/runner/memory_budget.h"
#include "bench/runner/run_report.h"
#include "controllers/common/parameters.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr const char* kJournalFile = "journal.tsv";
constexpr const char* kShardRows = "rows.csv";
constexpr const char* kShardComplete = "complete.json";
// How long a shard waits for DIR's lock while another shard claims DIR (milliseconds' work).
constexpr std::chrono::milliseconds kClaimWait(60000);

// runs.csv, summary.json, summary.md and the figures (if `figures` draws them), from every
// run's row in `index`; whether the figures were drawn. The three data files are one set
// (output_set.h): runs.csv is streamed into a staging folder, the summaries are put beside it,
// and all three are renamed into place together, so a full disk leaves the old set (or none:
// the journal stays, and the next sweep finishes the folder) and exit 2, never half a set.
bool Finalize(const fs::path& out, const Campaign& campaign, const RowIndex& index,
              const FigureStep& figures) {
  OutputSet set;
  set.AddFile(out / "runs.csv", "--out");
  const size_t json = set.AddFile(out / "summary.json", "--out");
  const size_t markdown = set.AddFile(out / "summary.md", "--out");
  const fs::path staging = set.StagingFolder(out);
  {
    StreamedFile runs(staging / "runs.csv");
    runs.Write(RunRowHeader(campaign) + "\n");
    for (long long r = 0; r < campaign.Runs(); ++r) runs.Write(index.Text(r) + "\n");
    runs.Commit();
  }
  const CampaignSummary summary =
      Summarize(campaign, [&](long long run) { return ParseRunRow(campaign, index.Text(run)); });
  set.Put(json, SummaryJson(campaign, summary).dump(2) + "\n");
  set.Put(markdown, SummaryMarkdown(campaign, summary));
  set.Commit();
  return figures ? figures(out, campaign) : false;
}

// done / total, runs per second and the time left, on one line of stderr.
class Progress {
 public:
  Progress(bool enabled, long long total, long long done)
      : enabled_(enabled), total_(total), start_done_(done), done_(done) {}
  void Tick() {
    const long long done = ++done_;
    if (!enabled_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    const auto now = Clock::now();
    if (now - last_ < std::chrono::milliseconds(250) && done < total_) return;
    last_ = now;
    const double seconds = std::chrono::duration<double>(now - start_).count();
    const double rate = seconds > 0 ? static_cast<double>(done - start_done_) / seconds : 0.0;
    const double left = rate > 0 ? static_cast<double>(total_ - done) / rate : 0.0;
    std::fprintf(stderr, "\rsweep: %lld/%lld runs, %.1f runs/s, ETA %d:%02d   ", done, total_, rate,
                 static_cast<int>(left) / 60, static_cast<int>(left) % 60);
    if (done == total_) std::fprintf(stderr, "\n");
  }

 private:
  bool enabled_;
  long long total_, start_done_;
  std::atomic<long long> done_;
  std::mutex mutex_;
  Clock::time_point start_ = Clock::now();
  Clock::time_point last_{};
};

// Temporaries that a killed eodbench left in `folder` (bench/io/temporaries.h: ours, of a dead
// process), the figures' staging folder included.
void RemoveOrphans(const fs::path& folder) { RemoveOrphanTemporaries(folder); }

fs::path ShardFolder(const fs::path& out, const Shard& shard) {
  return out / "shards" / (std::to_string(shard.index) + "-of-" + std::to_string(shard.count));
}

// The runs of `shard` (every run without one), in order.
std::vector<long long> ShareOf(const Campaign& campaign, const std::optional<Shard>& shard) {
  std::vector<long long> runs;
  for (long long r = 0; r < campaign.Runs(); ++r) {
    if (!shard || r % shard->count == shard->index) runs.push_back(r);
  }
  return runs;
}

// `row` as invalid, for `error`: the sample's own input was refused. Anything else a run throws
// (a bug, std::bad_alloc) is not a row: it stops the sweep.
RunRow InvalidRow(RunRow row, const std::exception& error) {
  row.status = RowStatus::kInvalid;
  row.reason = error.what();
  return row;
}

// `row` as crashed or timed out: its law misbehaved (bench/catalog/run_guard.h). Counted as
// failed, and never run again by a resume: the row is in the journal like any other.
RunRow ContainedRow(RunRow row, LawFailureKind kind, std::string reason) {
  row.status = kind == LawFailureKind::kTimedOut ? RowStatus::kTimedOut : RowStatus::kCrashed;
  row.failed = true;
  row.reason = std::move(reason);
  return row;
}

// The cells of run `run` that do not depend on how it went: its place and its drawn values.
RunRow RowOfRun(const Campaign& campaign, long long run) {
  const long long controllers = static_cast<long long>(campaign.controllers.size());
  const long long scenarios = static_cast<long long>(campaign.scenarios.size());
  RunRow row;
  row.run = run;
  row.controller = static_cast<size_t>(run % controllers);
  row.scenario = static_cast<size_t>((run / controllers) % scenarios);
  row.sample = run / controllers / scenarios;
  row.values = DrawSample(campaign, static_cast<std::uint64_t>(row.sample));
  row.metrics.assign(RunRowMetrics().size(), {});
  row.tool.assign(RunRowToolMetrics().size(), {});
  return row;
}

// The row of a run whose worker process did not send one back (sweep --isolate).
RunRow IsolatedFailureRow(const Campaign& campaign, long long run, const IsolatedOutcome& outcome) {
  return ContainedRow(RowOfRun(campaign, run),
                      outcome.kind == IsolatedOutcome::Kind::kTimedOut ? LawFailureKind::kTimedOut
                                                                       : LawFailureKind::kCrashed,
                      outcome.text);
}

// Refuses, before DIR is touched, a campaign whose bookkeeping alone would not fit the memory
// budget (bench/runner/memory_budget.h): the sweep keeps two row indexes (journal.h's
// RowLocation per run) and two lists of run numbers, whatever the shard.
static_assert(kSweepBytesPerRun >= 2 * sizeof(RowLocation) + 2 * sizeof(long long));
void CheckCampaignFits(const Campaign& campaign) {
  const std::uint64_t runs = static_cast<std::uint64_t>(campaign.Runs());
  if (runs <= kMemoryBudgetBytes / kSweepBytesPerRun) return;
  throw InputError(campaign.file, "samples",
                   std::to_string(runs) + " runs (samples x scenarios x controllers) need " +
                       std::to_string(runs * kSweepBytesPerRun >> 20) +
                       " MiB of bookkeeping, over the budget of " +
                       std::to_string(kMemoryBudgetBytes >> 20) + " MiB (at most " +
                       std::to_string(kMemoryBudgetBytes / kSweepBytesPerRun) +
                       " runs): use fewer samples or split the campaign");
}

// A run's file in DIR/traces/: SCENARIO-LABEL-sampleK.csv.
std::string TraceName(const Campaign& campaign, const RunRow& row) {
  return campaign.scenarios[row.scenario].name + "-" + campaign.controllers[row.controller].label +
         "-sample" + std::to_string(row.sample) + ".csv";
}

}  // namespace

Shard ParseShard(const std::string& text) {
  const size_t slash = text.find('/');
  int k = -1, n = -1;
  const auto parse = [](std::string_view s, int& v) {
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    return !s.empty() && r.ec == std::errc() && r.ptr == s.data() + s.size();
  };
  if (slash == std::string::npos || !parse(std::string_view(text).substr(0, slash), k) ||
      !parse(std::string_view(text).substr(slash + 1), n) || n < 1 || n > 100000 || k < 0 ||
      k >= n) {
    throw InputError("", "--shard", "expected K/N with 0 <= K < N <= 100000, got '" + text + "'");
  }
  return {k, n};
}

RunRow RunCampaignRow(const Campaign& campaign, long long run, std::string* trace_csv) {
  RunRow row = RowOfRun(campaign, run);
  const CampaignScenario& base = campaign.scenarios[row.scenario];
  const CampaignController& c = campaign.controllers[row.controller];
  std::optional<PreparedScenario> prepared;
  std::unique_ptr<Controller> controller;
  try {
    Scenario scenario = ParseScenario(SampleScenario(campaign, row.scenario, row.values),
                                      base.path.string(), base.path.parent_path());
    prepared.emplace(PrepareScenario(std::move(scenario), &WorkerModels()));
    // A drawn duration or timestep can make one run too big to hold: that row is invalid.
    ControllerRequest request = CampaignRequest(campaign, c);
    request.csv_trace = trace_csv != nullptr;
    controller = MakeRunPlan(*prepared, request).controller;
  } catch (const InputError& e) {  // this sample's scenario, as a file, would be refused
    return InvalidRow(std::move(row), e);
  } catch (const ParameterError& e) {  // the built-ins' and plugins' laws refuse a parameter
    return InvalidRow(std::move(row), e);
  }
  std::vector<JointMetrics> metrics;
  // Without --traces only what the metrics need is kept (same metrics: TraceDetail).
  RunResult result;
  try {
    result = SimulateAndScore(*prepared, *controller, &metrics,
                              trace_csv != nullptr ? TraceDetail::kFull : TraceDetail::kMetrics);
  } catch (const LawFailure& e) {  // the law threw in Reset, or overran the deadline
    return ContainedRow(std::move(row), e.kind(), e.what());
  }
  if (trace_csv != nullptr) *trace_csv = TraceCsv(result.trace, c.law);
  if (result.status != RunStatus::kOk) {
    row.status = RowStatus::kDiverged;
    row.failed = true;
    row.reason = "at t = " + FormatExact(result.failure_time) + " s: " + result.failure_reason;
    return row;
  }
  const std::optional<ToolMetrics> tool = ComputeRunToolMetrics(result, metrics);
  EODBENCH_DEMAND(tool.has_value(), "a finished run has tool metrics");
  FillRunRowMetrics(metrics, *tool, campaign.criterion, row);
  return row;
}

SweepReport RunSweep(const SweepOptions& options) {
  const auto start = Clock::now();
  const Campaign campaign = ReadCampaign(options.campaign);
  CheckCampaignFits(campaign);
  // Everything the bookkeeping holds, allocated before DIR is touched: a memory limit below
  // the budget fails here (std::bad_alloc, exit 2) and leaves no folder claimed.
  const std::vector<long long> share = ShareOf(campaign, options.shard);
  RowIndex index(campaign.Runs());
  RowIndex finished(campaign.Runs());
  std::vector<long long> todo;
  todo.reserve(share.size());
  ClaimFolder(options.out, campaign);
  std::error_code ec;
  fs::create_directories(options.out, ec);
  if (ec)
    throw InputError(options.out.string(), "--out", "cannot create the folder: " + ec.message());
  // A shard holds DIR's lock only while it claims DIR, then its own folder's: the shards of
  // one split run at once into one DIR (a Slurm job array starts them together).
  std::optional<FolderLock> lock;
  lock.emplace(options.out, options.shard ? kClaimWait : std::chrono::milliseconds(0));
  ClaimFolder(options.out, campaign);  // again, now that no one else can write it
  WriteMeta(options.out, campaign);
  RemoveOrphans(options.out);

  const fs::path work = options.shard ? ShardFolder(options.out, *options.shard) : options.out;
  fs::create_directories(work);
  if (options.shard) {
    lock.reset();
    lock.emplace(work);
  }
  RemoveOrphans(work);
  if (options.traces) fs::create_directories(options.out / "traces");
  SweepReport report;
  report.runs = static_cast<long long>(share.size());

  if (options.shard && fs::exists(work / kShardComplete, ec)) {
    report.resumed = report.runs;
    report.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return report;  // this shard is done
  }
  // A campaign already complete: its runs.csv holds every row (the journal is gone).
  if (!options.shard) ScanRunsCsv(options.out / "runs.csv", campaign, index);
  const off_t valid = ScanJournal(work / kJournalFile, campaign, index);
  for (long long r : share) {
    if (!index.Has(r)) todo.push_back(r);
  }
  report.resumed = report.runs - static_cast<long long>(todo.size());
  // Runs finished by an earlier sweep without --traces have no trace: they are not run again
  // for it, and the caller says how many lack one.
  if (options.traces) {
    for (long long r : share) {
      if (index.Has(r) &&
          !fs::exists(options.out / "traces" / TraceName(campaign, RowOfRun(campaign, r)), ec))
        ++report.untraced;
    }
  }
  {
    Journal journal(work / kJournalFile, valid);
    Progress progress(options.progress, report.runs, report.resumed);
    report.jobs = JobThreads(options.jobs, todo.size());
    report.isolated = options.isolate;
    // Run k of `todo`, its trace written, as the journal's line.
    const auto line_of = [&](size_t k) {
      std::string trace;
      const RunRow row = RunCampaignRow(campaign, todo[k], options.traces ? &trace : nullptr);
      if (options.traces)
        WriteFileAtomically(options.out / "traces" / TraceName(campaign, row), trace);
      return FormatRunRow(campaign, row);
    };
    if (options.isolate) {
      RunIsolatedJobs(
          todo.size(), report.jobs, line_of, [&](size_t k, const IsolatedOutcome& outcome) {
            journal.Append(
                outcome.kind == IsolatedOutcome::Kind::kDone
                    ? outcome.text
                    : FormatRunRow(campaign, IsolatedFailureRow(campaign, todo[k], outcome)));
            progress.Tick();
          });
    } else {
      RunJobs(todo.size(), report.jobs, [&](size_t k) {
        journal.Append(line_of(k));
        progress.Tick();
      });
    }
    journal.Sync();
    report.computed = static_cast<long long>(todo.size());
  }
  // Everything is in runs.csv or the journal now; read it back in run order.
  if (!options.shard) ScanRunsCsv(options.out / "runs.csv", campaign, finished);
  ScanJournal(work / kJournalFile, campaign, finished);
  for (long long r : share) {
    if (!finished.Has(r))
      throw std::runtime_error("run " + std::to_string(r) + " is missing from the journal");
  }
  if (options.shard) {
    StreamedFile rows(work / kShardRows);
    for (long long r : share) rows.Write(finished.Text(r) + "\n");
    rows.Commit();
    const nlohmann::json complete = {{"hash", campaign.hash},
                                     {"shard", options.shard->index},
                                     {"of", options.shard->count},
                                     {"runs", report.runs}};
    WriteFileAtomically(work / kShardComplete, complete.dump(2) + "\n");
    fs::remove(work / kJournalFile, ec);
  } else {
    report.figures = Finalize(options.out, campaign, finished, options.figures);
    fs::remove(work / kJournalFile, ec);
  }
  report.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return report;
}

SweepReport MergeShards(const fs::path& out, const FigureStep& figures) {
  const auto start = Clock::now();
  std::error_code ec;
  if (!fs::is_regular_file(out / kCampaignMetaFile, ec)) {
    throw InputError(out.string(), kCampaignMetaFile, "is missing: not a campaign results folder");
  }
  const nlohmann::json meta = ReadJsonFile(out / kCampaignMetaFile);
  if (!meta.is_object() || !meta.contains("campaign") || !meta["campaign"].is_string()) {
    throw InputError((out / kCampaignMetaFile).string(), "campaign",
                     "expected the campaign file's path");
  }
  const Campaign campaign = ReadCampaign(meta["campaign"].get<std::string>());
  if (!meta.contains("hash") || meta["hash"] != campaign.hash) {
    throw InputError((out / kCampaignMetaFile).string(), "hash",
                     "the campaign file has changed since this folder was made");
  }
  CheckCampaignFits(campaign);
  FolderLock lock(out);
  RemoveOrphans(out);
  // The shards: DIR/shards/K-of-N, every K of one N.
  int count = -1;
  std::vector<int> seen;
  for (const auto& entry : fs::directory_iterator(out / "shards", ec)) {
    const std::string name = entry.path().filename().string();
    const size_t of = name.find("-of-");
    int k = -1, n = -1;
    if (of != std::string::npos) {
      std::from_chars(name.data(), name.data() + of, k);
      std::from_chars(name.data() + of + 4, name.data() + name.size(), n);
    }
    // Only the exact name a sweep --shard K/N gives its folder: not "0-of-2.bak", not "7-of-2".
    if (k < 0 || n < 1 || k >= n || name != std::to_string(k) + "-of-" + std::to_string(n)) {
      throw InputError((out / "shards" / name).string(), "",
                       "expected only shard folders K-of-N, 0 <= K < N, in shards/");
    }
    if (n < 1 || n > 100000 || k < 0 || k >= n) {  // what ParseShard accepts
      throw InputError((out / "shards" / name).string(), "",
                       "expected a shard folder K-of-N with 0 <= K < N <= 100000");
    }
    if (count >= 0 && n != count) {
      throw InputError((out / "shards" / name).string(), "",
                       "a shard of a " + std::to_string(n) + "-way split beside a " +
                           std::to_string(count) + "-way one; merge one split at a time");
    }
    count = n;
    seen.push_back(k);
  }
  if (count < 0) throw InputError(out.string(), "shards", "no shards to merge (sweep --shard K/N)");
  std::sort(seen.begin(), seen.end());
  RowIndex index(campaign.Runs());
  for (int k = 0; k < count; ++k) {
    const Shard shard{k, count};
    const fs::path folder = ShardFolder(out, shard);
    const std::string where = folder.string();
    if (!std::binary_search(seen.begin(), seen.end(), k)) {
      throw InputError(where, "",
                       "shard " + std::to_string(k) + " of " + std::to_string(count) +
                           " is missing: run sweep --shard " + std::to_string(k) + "/" +
                           std::to_string(count));
    }
    if (!fs::is_regular_file(folder / kShardComplete, ec)) {
      throw InputError(where, "",
                       "shard " + std::to_string(k) + " of " + std::to_string(count) +
                           " is partial (no complete.json): run its sweep again to "
                           "finish it");
    }
    const nlohmann::json complete = ReadJsonFile(folder / kShardComplete);
    if (!complete.is_object() || !complete.contains("hash") || complete["hash"] != campaign.hash) {
      throw InputError((folder / kShardComplete).string(), "hash",
                       "this shard belongs to another campaign");
    }
    const std::vector<long long> share = ShareOf(campaign, shard);
    const int file = index.Open(folder / kShardRows);
    RowLines lines(index.Descriptor(file));
    std::string row;
    bool whole = false;  // the line has its line break
    off_t position = 0;
    for (long long r : share) {
      if (!lines.Next(&row, &whole) || !whole) {
        throw InputError((folder / kShardRows).string(), "", "has fewer rows than its runs");
      }
      const RunRow parsed = Translate<std::invalid_argument>(
          {(folder / kShardRows).string(), "run " + std::to_string(r), ""},
          [&] { return ParseRunRow(campaign, row); });
      if (parsed.run != r) {
        throw InputError((folder / kShardRows).string(), "run " + std::to_string(r),
                         "found run " + std::to_string(parsed.run) + " in its place");
      }
      index.Set(r, {file, position, row.size()});
      position += static_cast<off_t>(row.size() + 1);
    }
    if (lines.Next(&row, &whole)) {
      throw InputError((folder / kShardRows).string(), "", "has more rows than its runs");
    }
  }
  SweepReport report;
  report.runs = campaign.Runs();
  report.resumed = report.runs;
  report.figures = Finalize(out, campaign, index, figures);
  report.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return report;
}

}  // namespace eodbench
