#include "bench/runner/isolation.h"

#include <poll.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "bench/catalog/plugins.h"

namespace eodbench {
namespace {

// How often a watcher looks at its children's deadlines.
constexpr int kPollMilliseconds = 20;
// Probes of a watched verb: one per thread it may run at once (--jobs is at most 256).
constexpr int kVerbProbes = 260;

bool WriteAll(int fd, const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

// Whether all `size` bytes came (false at end of file: the writer died).
bool ReadAll(int fd, void* data, std::size_t size) {
  char* p = static_cast<char*>(data);
  while (size > 0) {
    const ssize_t n = ::read(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

// A message on a worker's pipe: a tag, a length, the text.
bool SendMessage(int fd, char tag, std::string_view text) {
  const std::uint64_t size = text.size();
  return WriteAll(fd, &tag, 1) && WriteAll(fd, &size, sizeof size) &&
         WriteAll(fd, text.data(), text.size());
}

std::string SignalText(int signal) {
  const char* name = ::strsignal(signal);
  return "signal " + std::to_string(signal) + (name != nullptr ? std::string(": ") + name : "");
}

// What became of a child that ended with wait status `status` (or that we killed, `killed`), from
// its probe; `in_law` says whether a law was running. Outside a law's run it is told of as
// `process` ("the run's process crashed (signal 11: Segmentation fault) ...").
IsolatedOutcome Account(const RunProbe& probe, int status, bool killed, const std::string& process,
                        bool* in_law) {
  using Kind = IsolatedOutcome::Kind;
  *in_law = true;
  if (killed) return {Kind::kTimedOut, TimedOutMessage(probe)};
  if (probe.message[0] != '\0') return {Kind::kCrashed, probe.message};
  const std::string how = WIFSIGNALED(status) ? "crashed (" + SignalText(WTERMSIG(status)) + ")"
                                              : "ended its process (exit status " +
                                                    std::to_string(WEXITSTATUS(status)) + ")";
  if (probe.running.load() != 0) {
    return {Kind::kCrashed, LawOfProbe(probe) + " " + how + " " + WhereInLaw(probe)};
  }
  *in_law = false;
  return {Kind::kCrashed, process + " " + how + " outside any control law's run"};
}

void ClearProbe(RunProbe& probe) {
  probe.running.store(0);
  probe.phase.store(0);
  probe.deadline_at.store(0.0);
  probe.t.store(0.0);
  probe.law[0] = '\0';
  probe.message[0] = '\0';
}

bool PastDeadline(const RunProbe& probe, double now) {
  const double at = probe.deadline_at.load();
  return probe.running.load() != 0 && at > 0.0 && now > at + kKillGraceSeconds;
}

class WorkerPool {
 public:
  WorkerPool(int workers, const std::function<std::string(std::size_t)>& job)
      : job_(job), table_(CreateProbeTable(workers)), workers_(static_cast<std::size_t>(workers)) {}
  ~WorkerPool() {
    for (Worker& w : workers_) Stop(w, /*kill=*/true);
  }

  // Runs every job, calling done() as they end.
  void Run(std::size_t count,
           const std::function<void(std::size_t, const IsolatedOutcome&)>& done) {
    std::size_t next = 0, finished = 0;
    while (finished < count) {
      for (std::size_t k = 0; k < workers_.size() && next < count; ++k) {
        Worker& w = workers_[k];
        if (w.busy) continue;
        if (w.pid < 0) Spawn(k);
        const std::uint64_t index = next;
        if (!WriteAll(w.to, &index, sizeof index)) {
          throw std::runtime_error("cannot give a run to a worker process: " +
                                   std::string(std::strerror(errno)));
        }
        w.busy = true;
        w.job = next++;
      }
      std::vector<pollfd> fds;
      std::vector<std::size_t> owner;
      for (std::size_t k = 0; k < workers_.size(); ++k) {
        if (!workers_[k].busy) continue;
        fds.push_back({workers_[k].from, POLLIN, 0});
        owner.push_back(k);
      }
      const int ready = ::poll(fds.data(), fds.size(), kPollMilliseconds);
      if (ready < 0 && errno != EINTR) {
        throw std::runtime_error("poll on the worker processes: " +
                                 std::string(std::strerror(errno)));
      }
      for (std::size_t f = 0; ready > 0 && f < fds.size(); ++f) {
        if (fds[f].revents == 0) continue;
        Worker& w = workers_[owner[f]];
        const std::size_t job = w.job;
        char tag = 0;
        std::uint64_t size = 0;
        std::string text;
        bool whole = ReadAll(w.from, &tag, 1) && ReadAll(w.from, &size, sizeof size);
        if (whole) {
          text.resize(size);
          whole = ReadAll(w.from, text.data(), size);
        }
        w.busy = false;
        if (!whole) {  // the worker died: its probe says how far it got
          done(job, Reap(owner[f], /*killed=*/false));
        } else if (tag == 'E') {
          throw std::runtime_error(text);
        } else {
          done(job, {IsolatedOutcome::Kind::kDone, std::move(text)});
        }
        ++finished;
      }
      const double now = SteadySeconds();
      for (std::size_t k = 0; k < workers_.size(); ++k) {
        Worker& w = workers_[k];
        if (!w.busy || !PastDeadline(ProbeAt(table_, static_cast<int>(k)), now)) continue;
        const std::size_t job = w.job;
        ::kill(w.pid, SIGKILL);
        w.busy = false;
        done(job, Reap(k, /*killed=*/true));
        ++finished;
      }
    }
  }

 private:
  struct Worker {
    pid_t pid = -1;
    int to = -1;    // run indices, to the worker
    int from = -1;  // messages, from the worker
    bool busy = false;
    std::size_t job = 0;
  };

  void Spawn(std::size_t k) {
    int to[2], from[2];
    if (::pipe(to) != 0 || ::pipe(from) != 0) {
      throw std::runtime_error("cannot make a pipe for a worker process: " +
                               std::string(std::strerror(errno)));
    }
    ClearProbe(ProbeAt(table_, static_cast<int>(k)));
    std::fflush(nullptr);  // nothing buffered here is written twice
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid < 0) {
      throw std::runtime_error("cannot fork a worker process: " +
                               std::string(std::strerror(errno)));
    }
    if (pid == 0) {
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != parent) ::_exit(0);
      ::close(to[1]);
      ::close(from[0]);
      for (const Worker& w : workers_) {  // the other workers' pipes stay theirs
        if (w.to >= 0) ::close(w.to);
        if (w.from >= 0) ::close(w.from);
      }
      UseProbeTable(table_, static_cast<int>(k));
      Serve(to[0], from[1]);
    }
    ::close(to[0]);
    ::close(from[1]);
    workers_[k] = {pid, to[1], from[0], false, 0};
  }

  // The worker's loop: an index in, a message out, until the pipe closes.
  [[noreturn]] void Serve(int in, int out) {
    std::uint64_t index = 0;
    while (ReadAll(in, &index, sizeof index)) {
      bool sent = false;
      try {
        const std::string text = job_(static_cast<std::size_t>(index));
        sent = SendMessage(out, 'R', text);
      } catch (const std::exception& e) {
        sent = SendMessage(out, 'E', e.what());
      } catch (...) {
        sent = SendMessage(out, 'E', "a run threw something that is not a std::exception");
      }
      if (!sent) break;
    }
    ::_exit(0);  // no atexit handler or destructor of the parent's state runs here
  }

  IsolatedOutcome Reap(std::size_t k, bool killed) {
    Worker& w = workers_[k];
    int status = 0;
    while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
    }
    ::close(w.to);
    ::close(w.from);
    w = Worker{};
    bool in_law = false;
    return Account(ProbeAt(table_, static_cast<int>(k)), status, killed, "the run's process",
                   &in_law);
  }

  void Stop(Worker& w, bool kill) {
    if (w.pid < 0) return;
    ::close(w.to);  // end of input: an idle worker leaves
    if (kill && w.busy) ::kill(w.pid, SIGKILL);
    int status = 0;
    while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
    }
    ::close(w.from);
    w = Worker{};
  }

  const std::function<std::string(std::size_t)>& job_;
  ProbeTable* table_;  // shared with the workers; lives as long as the process
  std::vector<Worker> workers_;
};

// What the watched child of a verb tells its parent besides its probes.
struct VerbState {
  std::atomic<int> finished{0};
  std::atomic<int> code{0};
};
VerbState* verb_state = nullptr;

}  // namespace

void RunIsolatedJobs(std::size_t count, int workers,
                     const std::function<std::string(std::size_t)>& job,
                     const std::function<void(std::size_t, const IsolatedOutcome&)>& done) {
  if (count == 0) return;
  WorkerPool pool(std::max(1, workers), job);
  pool.Run(count, done);
}

bool ShouldWatchVerb(int argc, const char* const* argv) {
  bool isolate = !LoadedPlugins().empty();
  std::string verb;
  for (int k = 1; k < argc; ++k) {
    const std::string_view arg = argv[k];
    if (arg == "--isolate") isolate = true;
    if (arg == "--no-isolate") isolate = false;
    if (arg == "--plugin") ++k;
    if (verb.empty() && !arg.empty() && arg[0] != '-') verb = arg;
  }
  if (verb.empty() || verb == "sweep" || verb == "merge") return false;
  return isolate;
}

void WatchVerbInChild() {
  ProbeTable* table = CreateProbeTable(kVerbProbes);
  void* memory =
      ::mmap(nullptr, sizeof(VerbState), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (memory == MAP_FAILED) throw std::bad_alloc();
  auto* state = new (memory) VerbState;
  std::fflush(nullptr);
  const pid_t parent = ::getpid();
  const pid_t child = ::fork();
  if (child < 0) {
    throw std::runtime_error("cannot fork the command's process: " +
                             std::string(std::strerror(errno)));
  }
  if (child == 0) {
    // A parent killed with SIGKILL leaves no child running; SIGTERM lets it clean up.
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(2);
    UseProbeTable(table);
    verb_state = state;
    return;
  }
  // Interrupts reach the child too (the terminal's process group); the parent only waits.
  ::signal(SIGINT, SIG_IGN);
  ::signal(SIGHUP, SIG_IGN);
  int status = 0;
  bool killed = false;
  int overran = -1;
  while (true) {
    const pid_t r = ::waitpid(child, &status, WNOHANG);
    if (r == child) break;
    if (r < 0 && errno != EINTR) std::_Exit(3);
    const double now = SteadySeconds();
    for (int k = 0; k < kVerbProbes && !killed; ++k) {
      if (!PastDeadline(ProbeAt(table, k), now)) continue;
      overran = k;
      killed = true;
      ::kill(child, SIGKILL);
    }
    ::usleep(kPollMilliseconds * 1000);
  }
  if (!killed && state->finished.load() != 0) {
    std::exit(WIFEXITED(status) ? WEXITSTATUS(status) : 3);
  }
  // The probe to tell of: the one that overran, else one with a message, else a law that ran.
  int chosen = overran;
  for (int k = 0; k < kVerbProbes && chosen < 0; ++k) {
    if (ProbeAt(table, k).message[0] != '\0') chosen = k;
  }
  for (int k = 0; k < kVerbProbes && chosen < 0; ++k) {
    const RunProbe& p = ProbeAt(table, k);
    if (p.running.load() != 0 && p.phase.load() != 0) chosen = k;
  }
  for (int k = 0; k < kVerbProbes && chosen < 0; ++k) {
    if (ProbeAt(table, k).running.load() != 0) chosen = k;
  }
  RunProbe none;
  bool in_law = false;
  const IsolatedOutcome outcome = Account(chosen >= 0 ? ProbeAt(table, chosen) : none, status,
                                          killed, "the command's process", &in_law);
  if (!in_law) {
    if (WIFSIGNALED(status) && WTERMSIG(status) == SIGINT) std::exit(130);
    std::fprintf(stderr, "eodbench: internal error: %s\n", outcome.text.c_str());
    std::exit(3);
  }
  std::fprintf(stderr, "eodbench: error: %s\n", outcome.text.c_str());
  std::exit(2);
}

void VerbFinished(int code) {
  if (verb_state == nullptr) return;
  verb_state->code.store(code);
  verb_state->finished.store(1);
}

}  // namespace eodbench
