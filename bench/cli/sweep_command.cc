// eodbench sweep / merge: robustness campaigns (campaigns/README.md), on one machine or as
// shards of a Slurm job array (scripts/slurm/).
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <stdexcept>

#include "bench/campaign/results_folder.h"
#include "bench/campaign/sweep.h"
#include "bench/catalog/plugins.h"
#include "bench/cli/commands.h"
#include "bench/io/data_files.h"
#include "bench/io/files.h"
#include "bench/io/format.h"
#include "bench/io/input_error.h"
#include "bench/io/output_set.h"
#include "bench/io/subprocess.h"
#include "bench/io/temporaries.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;

// The sweep's FigureStep: scripts/campaign_figures.py on DIR/runs.csv, into a fresh temporary
// folder that becomes DIR/figures when the script succeeds. Without the script or without
// matplotlib (the script's exit code 4), one line on stderr and no figures. Any other failure
// (a full disk, a crash) is OutputError naming the figures (exit 2); the data files are
// complete by then.
bool DrawFigures(const fs::path& out, const Campaign& campaign) {
  const std::optional<fs::path> script = FindDataFile("scripts/campaign_figures.py");
  if (!script) {
    std::fprintf(stderr,
                 "eodbench sweep: scripts/campaign_figures.py not found (set "
                 "EODBENCH_DATA_DIR): no figures\n");
    return false;
  }
  const std::string figures = (out / "figures").string();
  const std::string complete = "; runs.csv and the summary are complete";
  const fs::path staging = CreateStagingFolder(out);
  if (staging.empty())
    throw OutputError(figures, "", "cannot create a staging folder: " + Errno() + complete);
  const std::string staging_name = staging.string();
  RegisteredTemporary guard(staging_name.c_str(), RegisteredTemporary::Kind::kFolder);
  // The one Python (scripts/python.sh, README.md "One Python"): EODBENCH_PYTHON when set and not
  // empty, else Debian's /usr/bin/python3 (which has python3-matplotlib), else python3 on PATH.
  const char* env = std::getenv("EODBENCH_PYTHON");
  std::error_code ec;
  const std::string python =
      env != nullptr && *env != '\0'
          ? env
          : (fs::exists("/usr/bin/python3", ec) ? "/usr/bin/python3" : "python3");
  const ProcessResult result =
      RunProcess({python, script->string(), "--runs", (out / "runs.csv").string(), "--out",
                  staging_name, "--title", fs::path(campaign.file).filename().string(), "--score",
                  std::string(MetricKey(campaign.score))});
  if (!result.ok()) {
    fs::remove_all(staging, ec);
    if (!result.started || result.exit_code == 4) {
      std::fprintf(stderr,
                   "eodbench sweep: %s cannot draw the figures (it needs matplotlib: apt-get "
                   "install python3-matplotlib, or set EODBENCH_PYTHON): no figures\n",
                   python.c_str());
      return false;
    }
    throw OutputError(figures, "", "the figure script failed (" + result.failure + ")" + complete);
  }
  // The staging folder is 0700; figures/ gets the mode of any new folder, like its siblings.
  ::chmod(staging_name.c_str(), NewFolderMode());
  fs::remove_all(out / "figures", ec);
  fs::rename(staging, out / "figures", ec);
  if (ec)
    throw OutputError(figures, "", "cannot put the figures in place: " + ec.message() + complete);
  guard.Release();
  return true;
}

void Print(const SweepReport& r, const std::string& out, bool merged) {
  std::cout << (merged ? "merge: " : "sweep: ") << out << ": " << r.runs << " runs";
  if (!merged) {
    std::cout << " (" << r.resumed << " already done, " << r.computed << " run now on " << r.jobs
              << (r.isolated ? (r.jobs == 1 ? " worker process" : " worker processes")
                             : (r.jobs == 1 ? " thread" : " threads"))
              << ")";
  }
  std::cout << " in " << FormatFixed(r.seconds, 1) << " s"
            << (r.figures                                    ? ""
                : merged || r.computed + r.resumed == r.runs ? "; no figures"
                                                             : "")
            << "\n";
}

// sweep --check: what a sweep refuses before it runs anything, without running or writing
// anything: the campaign (its scenarios, its controllers among the loaded laws, its fields) and
// the --out folder (a new or empty folder that can be created, or this campaign's, with the
// same identity). scripts/slurm/submit.sh runs it on the submitting host before any sbatch.
void CheckSweep(const SweepOptions& options) {
  const Campaign campaign = ReadCampaign(options.campaign);
  ClaimFolder(options.out, campaign);
  OutputSet().AddFolder(options.out, "--out");
  std::error_code ec;
  const bool resumed = std::filesystem::exists(options.out / kCampaignMetaFile, ec);
  std::cout << "sweep --check: " << options.campaign.string() << ": " << campaign.Runs()
            << " runs; --out " << options.out.string() << ": "
            << (resumed ? "this campaign's folder (a sweep resumes it)" : "a new or empty folder")
            << "\n";
}

}  // namespace

void AddSweepCommand(CLI::App& app) {
  struct Args {
    SweepOptions options;
    std::string shard;
    bool check = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sweep = app.add_subcommand(
      "sweep",
      "Run a robustness campaign (Monte Carlo over scenario fields) into a folder; "
      "resumes where it stopped");
  sweep->add_option("--campaign", args->options.campaign, "Campaign JSON (campaigns/*.json)")
      ->required();
  sweep->add_option("--out", args->options.out, "Results folder")->required();
  sweep
      ->add_option("--jobs", args->options.jobs,
                   "Worker threads (default: one per core); results do not depend on it")
      ->check(CLI::Range(0, 256));
  sweep->add_flag("--traces", args->options.traces, "Also write every run's trace CSV");
  sweep->add_option("--shard", args->shard,
                    "K/N: run only shard K of N into DIR/shards/ (then eodbench merge)");
  sweep->add_flag("--check", args->check,
                  "Run nothing: check the campaign and the --out folder as a sweep would, "
                  "print the number of runs and exit");
  sweep->callback([args] {
    SweepOptions options = args->options;
    if (!args->shard.empty()) options.shard = ParseShard(args->shard);
    if (args->check) return CheckSweep(options);
    options.progress = ::isatty(STDERR_FILENO) != 0;
    // Other people's code runs in worker processes unless told otherwise (campaigns/README.md
    // has the cost).
    options.isolate = IsolateFlag().value_or(!LoadedPlugins().empty());
    options.figures = DrawFigures;
    const SweepReport report = RunSweep(options);
    if (report.untraced > 0) {
      std::fprintf(stderr,
                   "eodbench sweep: %lld of the runs finished before have no trace (swept "
                   "without --traces); only the runs done now have one in %s\n",
                   report.untraced, (options.out / "traces").string().c_str());
    }
    Print(report, options.out.string(), false);
  });

  auto out = std::make_shared<std::filesystem::path>();
  CLI::App* merge = app.add_subcommand(
      "merge",
      "Combine the shards of a campaign (sweep --shard K/N) into runs.csv and the summary");
  merge->add_option("--out", *out, "Results folder holding shards/")->required();
  merge->callback([out] { Print(MergeShards(*out, DrawFigures), out->string(), true); });
}

}  // namespace eodbench
