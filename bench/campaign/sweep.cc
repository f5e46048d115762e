#include "bench/campaign/sweep.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "bench/campaign/sampler.h"
#include "bench/campaign/summary.h"
#include "bench/io/files.h"
#include "bench/io/format.h"
#include "bench/io/input_error.h"
#include "bench/io/json_reader.h"
#include "bench/io/temporaries.h"
#include "bench/runner/controller_setup.h"
#include "bench/runner/data_files.h"
#include "bench/runner/experiment.h"
#include "bench/runner/job_pool.h"
#include "bench/runner/memory_budget.h"
#include "bench/version.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr const char* kMetaFile = "campaign.json";
constexpr const char* kJournalFile = "journal.tsv";
constexpr const char* kShardRows = "rows.csv";
constexpr const char* kShardComplete = "complete.json";
// How long a shard waits for DIR's lock while another shard claims DIR (milliseconds' work).
constexpr std::chrono::milliseconds kClaimWait(60000);

std::string Errno() { return std::strerror(errno); }

std::string Crc(std::string_view text) {
  const uLong crc = crc32(0L, reinterpret_cast<const Bytef*>(text.data()),
                          static_cast<uInt>(text.size()));
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "%08lx", static_cast<unsigned long>(crc));
  return buffer;
}

// An exclusive advisory lock on DIR/.lock for the life of the object. With `wait`, a lock
// someone else holds is tried again until then, for locks that are only held briefly.
class FolderLock {
 public:
  explicit FolderLock(const fs::path& folder,
                      std::chrono::milliseconds wait = std::chrono::milliseconds(0)) {
    const fs::path path = folder / ".lock";
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
    if (fd_ < 0) throw InputError(folder.string(), "", "cannot create its lock file: " + Errno());
    const auto deadline = Clock::now() + wait;
    while (::flock(fd_, LOCK_EX | LOCK_NB) != 0 && Clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd_);
      throw InputError(folder.string(), "", "another eodbench is writing this folder (it holds "
                                            ".lock); wait for it or use another --out");
    }
  }
  ~FolderLock() { ::close(fd_); }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

// A file written in pieces to one of bench/io's temporaries beside it (a random name, created
// exclusively, removed on Ctrl-C, cleaned up by the next run if this one is killed), renamed
// into place by Commit(). For outputs too big to hold in memory (runs.csv).
class StreamedFile {
 public:
  explicit StreamedFile(fs::path path) : path_(std::move(path)) {
    const fs::path folder = path_.has_parent_path() ? path_.parent_path() : fs::path(".");
    fd_ = CreateTemporaryFile(folder, &temporary_);
    if (fd_ < 0) throw std::runtime_error(path_.string() + ": cannot create: " + Errno());
    guard_.Register(temporary_.c_str(), RegisteredTemporary::Kind::kFile);
    ::fchmod(fd_, NewFileMode());
  }
  ~StreamedFile() {
    if (fd_ >= 0) {
      ::close(fd_);
      ::unlink(temporary_.c_str());
    }
  }
  void Write(std::string_view text) {
    size_t done = 0;
    while (done < text.size()) {
      const ssize_t n = ::write(fd_, text.data() + done, text.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) throw std::runtime_error(path_.string() + ": cannot write: " + Errno());
      done += static_cast<size_t>(n);
    }
  }
  void Commit() {
    const bool ok = ::fsync(fd_) == 0;
    const bool closed = ::close(fd_) == 0;
    fd_ = -1;
    if (!ok || !closed || ::rename(temporary_.c_str(), path_.c_str()) != 0) {
      const std::string reason = Errno();
      ::unlink(temporary_.c_str());
      throw std::runtime_error(path_.string() + ": cannot write: " + reason);
    }
  }

 private:
  fs::path path_;
  std::string temporary_;
  RegisteredTemporary guard_;
  int fd_ = -1;
};

// Where each finished row's text is: a file and a byte range.
struct RowLocation {
  int file = -1;
  off_t offset = 0;
  size_t length = 0;
};

// Files opened for reading rows back, and the location of every run.
class RowIndex {
 public:
  explicit RowIndex(long long runs) : locations_(static_cast<size_t>(runs)) {}
  ~RowIndex() {
    for (int fd : files_) ::close(fd);
  }
  RowIndex(const RowIndex&) = delete;
  RowIndex& operator=(const RowIndex&) = delete;

  int Open(const fs::path& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw std::runtime_error(path.string() + ": cannot open: " + Errno());
    files_.push_back(fd);
    return static_cast<int>(files_.size() - 1);
  }
  bool Has(long long run) const { return locations_[static_cast<size_t>(run)].file >= 0; }
  void Set(long long run, RowLocation location) { locations_[static_cast<size_t>(run)] = location; }
  std::string Text(long long run) const {
    const RowLocation& at = locations_[static_cast<size_t>(run)];
    std::string text(at.length, '\0');
    size_t done = 0;
    while (done < at.length) {
      const ssize_t n = ::pread(files_[at.file], text.data() + done, at.length - done,
                                at.offset + static_cast<off_t>(done));
      if (n <= 0) throw std::runtime_error("cannot read a finished run back: " + Errno());
      done += static_cast<size_t>(n);
    }
    return text;
  }
  long long Count() const {
    return std::count_if(locations_.begin(), locations_.end(),
                         [](const RowLocation& l) { return l.file >= 0; });
  }

 private:
  std::vector<RowLocation> locations_;
  std::vector<int> files_;
};

// Reads a journal's valid lines into `index` (and their count); returns the byte length of
// the valid prefix, so that a torn last line can be cut off.
// Line by line, so that memory does not grow with the campaign.
off_t ScanJournal(const fs::path& path, const Campaign& campaign, RowIndex& index) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return 0;
  const int file = index.Open(path);
  std::ifstream in(path, std::ios::binary);
  std::string line;
  off_t position = 0, valid = 0;
  while (std::getline(in, line)) {
    if (in.eof()) break;  // torn: the last line has no line break yet
    const size_t tab = line.find('\t');
    if (tab == std::string::npos) break;
    const std::string_view row = std::string_view(line).substr(tab + 1);
    if (std::string_view(line).substr(0, tab) != Crc(row)) break;  // torn or corrupt
    try {
      const RunRow parsed = ParseRunRow(campaign, row);
      if (!index.Has(parsed.run)) {
        index.Set(parsed.run, {file, position + static_cast<off_t>(tab + 1), row.size()});
      }
    } catch (const std::invalid_argument&) {
      break;
    }
    position += static_cast<off_t>(line.size() + 1);
    valid = position;
  }
  return valid;
}

// The rows of a finished campaign's runs.csv (after its header), as far as they are valid.
void ScanRunsCsv(const fs::path& path, const Campaign& campaign, RowIndex& index) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return;
  const int file = index.Open(path);
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (!std::getline(in, line) || line != RunRowHeader(campaign)) return;
  off_t position = static_cast<off_t>(line.size() + 1);
  while (std::getline(in, line) && !in.eof()) {
    try {
      const RunRow parsed = ParseRunRow(campaign, line);
      if (!index.Has(parsed.run)) index.Set(parsed.run, {file, position, line.size()});
    } catch (const std::invalid_argument&) {
      return;
    }
    position += static_cast<off_t>(line.size() + 1);
  }
}

// DIR/campaign.json: whose folder this is. A folder with another campaign's hash, or a
// non-empty folder that is no campaign's, is refused before anything is touched.
void ClaimFolder(const fs::path& out, const Campaign& campaign) {
  std::error_code ec;
  const fs::path meta = out / kMetaFile;
  if (fs::exists(meta, ec)) {
    const nlohmann::json j = ReadJsonFile(meta);
    const std::string hash = j.is_object() && j.contains("hash") && j["hash"].is_string()
                                 ? j["hash"].get<std::string>()
                                 : "";
    if (hash != campaign.hash) {
      throw InputError(out.string(), kMetaFile,
                       "this folder holds another campaign's results (hash " +
                           hash.substr(0, 12) + "…, this campaign's is " +
                           campaign.hash.substr(0, 12) + "…); use another --out");
    }
    return;
  }
  if (fs::exists(out, ec) && !fs::is_directory(out, ec)) {
    throw InputError(out.string(), "--out", "expected a folder, found a file");
  }
  if (fs::exists(out, ec)) {
    // Shards claim a new DIR at the same moment: besides the lock, another shard's
    // campaign.json on its way in (a temporary of bench/io's) may be there, or the file
    // itself and what follows it may have arrived since the check above.
    for (const auto& entry : fs::directory_iterator(out, ec)) {
      const std::string name = entry.path().filename().string();
      if (name != ".lock" && TemporaryOwner(name) < 0) {
        if (fs::exists(meta, ec)) return ClaimFolder(out, campaign);  // arrived: check it
        throw InputError(out.string(), "--out", "expected a new or empty folder (or one of this "
                                                "campaign's), found other files in it");
      }
    }
  }
}

void WriteMeta(const fs::path& out, const Campaign& campaign) {
  const nlohmann::json meta = {{"campaign", fs::absolute(campaign.file).lexically_normal().string()},
                               {"hash", campaign.hash},
                               {"runs", campaign.Runs()},
                               {"eodbench", kVersion}};
  WriteFileAtomically(out / kMetaFile, meta.dump(2) + "\n");
}

std::optional<fs::path> FigureScript() { return FindDataFile("scripts/campaign_figures.py"); }

// Runs the figure script on runs.csv into DIR/figures (through a fresh temporary folder).
bool DrawFigures(const fs::path& out, const Campaign& campaign) {
  const std::optional<fs::path> script = FigureScript();
  if (!script) {
    std::fprintf(stderr, "eodbench sweep: scripts/campaign_figures.py not found (set "
                         "EODBENCH_DATA_DIR): no figures\n");
    return false;
  }
  const fs::path staging = CreateStagingFolder(out);
  if (staging.empty()) throw std::runtime_error(out.string() + ": cannot create a folder: " + Errno());
  const std::string staging_name = staging.string();
  RegisteredTemporary guard(staging_name.c_str(), RegisteredTemporary::Kind::kFolder);
  std::error_code ec;
  const pid_t parent = ::getpid();
  const pid_t child = ::fork();
  if (child == 0) {
    // Die with eodbench: a figure script outliving a killed sweep would write into a folder
    // the resumed sweep has already cleaned.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) std::_Exit(1);
    const std::string runs = (out / "runs.csv").string(), dest = staging.string();
    const std::string title = fs::path(campaign.file).filename().string();
    const int null_fd = ::open("/dev/null", O_RDONLY);
    if (null_fd >= 0) ::dup2(null_fd, STDIN_FILENO);
    // Debian's python3 has python3-matplotlib; EODBENCH_PYTHON names another.
    const char* env = std::getenv("EODBENCH_PYTHON");
    std::error_code exists;
    const std::string python =
        env != nullptr ? env : (fs::exists("/usr/bin/python3", exists) ? "/usr/bin/python3" : "python3");
    ::execlp(python.c_str(), python.c_str(), script->c_str(), "--runs", runs.c_str(), "--out",
             dest.c_str(), "--title", title.c_str(), "--score", campaign.score.c_str(),
             static_cast<char*>(nullptr));
    std::_Exit(127);
  }
  int status = 0;
  if (child < 0 || ::waitpid(child, &status, 0) < 0 || !WIFEXITED(status) ||
      WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "eodbench sweep: the figure script failed (python3 with matplotlib: "
                         "apt-get install python3-matplotlib): no figures\n");
    fs::remove_all(staging, ec);
    return false;
  }
  fs::remove_all(out / "figures", ec);
  fs::rename(staging, out / "figures");
  guard.Release();
  return true;
}

// runs.csv, summary.json, summary.md and the figures, from every run's row in `index`.
bool Finalize(const fs::path& out, const Campaign& campaign, const RowIndex& index) {
  StreamedFile runs(out / "runs.csv");
  runs.Write(RunRowHeader(campaign) + "\n");
  for (long long r = 0; r < campaign.Runs(); ++r) runs.Write(index.Text(r) + "\n");
  runs.Commit();
  const CampaignSummary summary = Summarize(
      campaign, [&](long long run) { return ParseRunRow(campaign, index.Text(run)); });
  WriteFileAtomically(out / "summary.json", SummaryJson(campaign, summary).dump(2) + "\n");
  WriteFileAtomically(out / "summary.md", SummaryMarkdown(campaign, summary));
  return DrawFigures(out, campaign);
}

// Appends finished rows to the journal: one write(2) per row, under a mutex.
class Journal {
 public:
  Journal(const fs::path& path, off_t valid_length) {
    fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | O_NOFOLLOW, 0644);
    if (fd_ < 0) throw std::runtime_error(path.string() + ": cannot open: " + Errno());
    if (::ftruncate(fd_, valid_length) != 0) {
      throw std::runtime_error(path.string() + ": cannot cut its torn last line: " + Errno());
    }
  }
  ~Journal() { ::close(fd_); }
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  void Append(const std::string& row) {
    const std::string line = Crc(row) + "\t" + row + "\n";
    std::lock_guard<std::mutex> lock(mutex_);
    size_t done = 0;
    while (done < line.size()) {
      const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) throw std::runtime_error("cannot append to the journal: " + Errno());
      done += static_cast<size_t>(n);
    }
  }
  void Sync() { ::fsync(fd_); }

 private:
  int fd_ = -1;
  std::mutex mutex_;
};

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
    std::fprintf(stderr, "\rsweep: %lld/%lld runs, %.1f runs/s, ETA %d:%02d   ", done, total_,
                 rate, static_cast<int>(left) / 60, static_cast<int>(left) % 60);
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

// The worker thread's compiled models: a campaign compiles each model (and each backlash
// shape) once per thread, not once per run.
ModelCache& WorkerModels() {
  thread_local ModelCache cache;
  return cache;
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
  const long long controllers = static_cast<long long>(campaign.controllers.size());
  const long long scenarios = static_cast<long long>(campaign.scenarios.size());
  RunRow row;
  row.run = run;
  row.controller = static_cast<size_t>(run % controllers);
  row.scenario = static_cast<size_t>((run / controllers) % scenarios);
  row.sample = run / controllers / scenarios;
  row.values = DrawSample(campaign, static_cast<std::uint64_t>(row.sample));
  row.metrics.assign(RunRowMetrics().size(), {});
  const CampaignScenario& base = campaign.scenarios[row.scenario];
  const CampaignController& c = campaign.controllers[row.controller];
  std::optional<PreparedScenario> prepared;
  std::unique_ptr<Controller> controller;
  try {
    Scenario scenario = ParseScenario(SampleScenario(campaign, row.scenario, row.values),
                                      base.path.string(), base.path.parent_path());
    prepared.emplace(PrepareScenario(std::move(scenario), WorkerModels()));
    const ControlLawEntry& entry = *FindInCatalog(c.law);
    ParameterList parameters = ResolveParameters(entry, prepared->scenario, std::nullopt);
    ApplyOverrides(parameters, c.parameters, campaign.file, "controllers." + c.label + ".params");
    controller = entry.law.make(parameters, prepared->Context());
    // A drawn duration or timestep can make one run too big to hold: that row is invalid.
    CheckMemoryBudget(prepared->scenario,
                      EstimateRunMemory(prepared->scenario, controller->SignalNames().size(),
                                        trace_csv != nullptr),
                      1);
  } catch (const std::exception& e) {
    row.status = RowStatus::kInvalid;
    row.reason = e.what();
    return row;
  }
  std::vector<JointMetrics> metrics;
  // Without --traces only what the metrics need is kept (same metrics: TraceDetail).
  const RunResult result = SimulateAndScore(
      *prepared, *controller, &metrics,
      trace_csv != nullptr ? TraceDetail::kFull : TraceDetail::kMetrics);
  if (trace_csv != nullptr) *trace_csv = TraceCsv(result.trace);
  if (result.status != RunStatus::kOk) {
    row.status = RowStatus::kDiverged;
    row.failed = true;
    row.reason = "at t = " + FormatExact(result.failure_time) + " s: " + result.failure_reason;
    return row;
  }
  FillRunRowMetrics(metrics, row);
  return row;
}

SweepReport RunSweep(const SweepOptions& options) {
  const auto start = Clock::now();
  const Campaign campaign = ReadCampaign(options.campaign);
  ClaimFolder(options.out, campaign);
  std::error_code ec;
  fs::create_directories(options.out, ec);
  if (ec) throw InputError(options.out.string(), "--out", "cannot create the folder: " + ec.message());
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
  const std::vector<long long> share = ShareOf(campaign, options.shard);
  SweepReport report;
  report.runs = static_cast<long long>(share.size());

  RowIndex index(campaign.Runs());
  if (options.shard && fs::exists(work / kShardComplete, ec)) {
    report.resumed = report.runs;
    report.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return report;  // this shard is done
  }
  // A campaign already complete: its runs.csv holds every row (the journal is gone).
  if (!options.shard) ScanRunsCsv(options.out / "runs.csv", campaign, index);
  const off_t valid = ScanJournal(work / kJournalFile, campaign, index);
  std::vector<long long> todo;
  for (long long r : share) {
    if (!index.Has(r)) todo.push_back(r);
  }
  report.resumed = report.runs - static_cast<long long>(todo.size());
  {
    Journal journal(work / kJournalFile, valid);
    Progress progress(options.progress, report.runs, report.resumed);
    report.jobs = JobThreads(options.jobs, todo.size());
    RunJobs(todo.size(), report.jobs, [&](size_t k) {
      std::string trace;
      const RunRow row = RunCampaignRow(campaign, todo[k], options.traces ? &trace : nullptr);
      if (options.traces) {
        const std::string name = campaign.scenarios[row.scenario].name + "-" +
                                 campaign.controllers[row.controller].label + "-sample" +
                                 std::to_string(row.sample) + ".csv";
        WriteFileAtomically(options.out / "traces" / name, trace);
      }
      journal.Append(FormatRunRow(campaign, row));
      progress.Tick();
    });
    journal.Sync();
    report.computed = static_cast<long long>(todo.size());
  }
  // Everything is in runs.csv or the journal now; read it back in run order.
  RowIndex finished(campaign.Runs());
  if (!options.shard) ScanRunsCsv(options.out / "runs.csv", campaign, finished);
  ScanJournal(work / kJournalFile, campaign, finished);
  for (long long r : share) {
    if (!finished.Has(r)) throw std::runtime_error("run " + std::to_string(r) + " is missing from the journal");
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
    report.figures = Finalize(options.out, campaign, finished);
    fs::remove(work / kJournalFile, ec);
  }
  report.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return report;
}

SweepReport MergeShards(const fs::path& out) {
  const auto start = Clock::now();
  std::error_code ec;
  if (!fs::is_regular_file(out / kMetaFile, ec)) {
    throw InputError(out.string(), kMetaFile, "is missing: not a campaign results folder");
  }
  const nlohmann::json meta = ReadJsonFile(out / kMetaFile);
  if (!meta.is_object() || !meta.contains("campaign") || !meta["campaign"].is_string()) {
    throw InputError((out / kMetaFile).string(), "campaign", "expected the campaign file's path");
  }
  const Campaign campaign = ReadCampaign(meta["campaign"].get<std::string>());
  if (!meta.contains("hash") || meta["hash"] != campaign.hash) {
    throw InputError((out / kMetaFile).string(), "hash",
                     "the campaign file has changed since this folder was made");
  }
  FolderLock lock(out);
  RemoveOrphans(out);
  // The shards: DIR/shards/K-of-N, every K of one N.
  int count = -1;
  std::vector<int> seen;
  for (const auto& entry : fs::directory_iterator(out / "shards", ec)) {
    const std::string name = entry.path().filename().string();
    const size_t of = name.find("-of-");
    int k = -1, n = -1;
    if (of == std::string::npos ||
        std::from_chars(name.data(), name.data() + of, k).ec != std::errc() ||
        std::from_chars(name.data() + of + 4, name.data() + name.size(), n).ec != std::errc()) {
      throw InputError((out / "shards" / name).string(), "", "expected a shard folder K-of-N");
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
      throw InputError(where, "", "shard " + std::to_string(k) + " of " + std::to_string(count) +
                                      " is missing: run sweep --shard " + std::to_string(k) +
                                      "/" + std::to_string(count));
    }
    if (!fs::is_regular_file(folder / kShardComplete, ec)) {
      throw InputError(where, "", "shard " + std::to_string(k) + " of " + std::to_string(count) +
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
    std::ifstream in(folder / kShardRows, std::ios::binary);
    std::string row;
    off_t position = 0;
    for (long long r : share) {
      if (!std::getline(in, row) || in.eof()) {
        throw InputError((folder / kShardRows).string(), "", "has fewer rows than its runs");
      }
      RunRow parsed;
      try {
        parsed = ParseRunRow(campaign, row);
      } catch (const std::invalid_argument& e) {
        throw InputError((folder / kShardRows).string(), "run " + std::to_string(r), e.what());
      }
      if (parsed.run != r) {
        throw InputError((folder / kShardRows).string(), "run " + std::to_string(r),
                         "found run " + std::to_string(parsed.run) + " in its place");
      }
      index.Set(r, {file, position, row.size()});
      position += static_cast<off_t>(row.size() + 1);
    }
    if (std::getline(in, row)) {
      throw InputError((folder / kShardRows).string(), "", "has more rows than its runs");
    }
  }
  SweepReport report;
  report.runs = campaign.Runs();
  report.resumed = report.runs;
  report.figures = Finalize(out, campaign, index);
  report.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return report;
}

}  // namespace eodbench
