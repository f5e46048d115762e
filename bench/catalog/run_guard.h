#ifndef EODBENCH_BENCH_CATALOG_RUN_GUARD_H_
#define EODBENCH_BENCH_CATALOG_RUN_GUARD_H_

// Containment of control laws that misbehave: eodbench runs other people's code (plugins).
//
// Every simulation runs under a deadline (RunDeadlineSeconds) and tells its thread's RunProbe
// which law it runs, where (Reset or Update) and the simulated time reached. What a law can do
// wrong, and what becomes of it:
//   - an Update that returns after the deadline: Simulate stops at that sample and throws
//     LawFailure(kTimedOut), in any process;
//   - a Reset that throws: the plugin adapter (bench/catalog/plugins.cc) throws
//     LawFailure(kCrashed) with the law's message;
//   - a throw in Update (declared noexcept, so C++ calls std::terminate before any caller can
//     catch it), a crash (a signal), a call to exit(), or an Update that never returns: the
//     process cannot go on. The terminate handler (InstallLawFailureHandlers) writes the law's
//     message into the probe; a process that runs laws under a watcher (sweep --isolate,
//     or any verb with a plugin loaded: bench/runner/isolation.h) has its probes in memory
//     shared with the watcher, which reads them when the process ends or overruns, and kills
//     it with SIGKILL past the deadline.
// The probes use no lock: each is written by one thread and read by the watcher after the
// writer stopped, or as a hint (the deadline, the time reached) while it runs.

#include <atomic>
#include <stdexcept>
#include <string>

namespace eodbench {

// How a contained run ended (the row statuses "crashed" and "timed_out").
enum class LawFailureKind { kCrashed, kTimedOut };

// A run stopped because its law misbehaved; what() names the law and the simulated time, e.g.
// "law 'bad_throw' threw in Reset at t = 0 s: boom". Verbs report it as one line with exit 2; a
// sweep makes it the run's row.
class LawFailure : public std::runtime_error {
 public:
  LawFailure(LawFailureKind kind, const std::string& message)
      : std::runtime_error(message), kind_(kind) {}
  LawFailureKind kind() const { return kind_; }

 private:
  LawFailureKind kind_;
};

// The wall-clock allowance of a run that simulates `simulated_seconds`: with no --run-timeout,
// max(10 s, 2 x simulated seconds) (a 30 s exp1 simulates in about 0.5 s here, so a law
// ~100x slower than the built-ins still fits); with --run-timeout S, S; 0 means none.
double RunDeadlineSeconds(double simulated_seconds);
// --run-timeout: a negative value restores the rule. Call before any run starts.
void SetRunTimeout(double seconds);
// How long past its deadline a watcher lets a run go before it kills the process: a run whose
// Update returns late ends itself (LawFailure) at its next sample, first.
inline constexpr double kKillGraceSeconds = 0.5;

// Where in a law a thread is.
enum class LawPhase : int { kIdle = 0, kBuilding, kReset, kUpdate };

// What one thread is doing, for the watcher. Plain data: it may live in shared memory.
struct RunProbe {
  std::atomic<int> in_use{0};            // a thread holds it
  std::atomic<int> running{0};           // 1 while a simulation runs
  std::atomic<int> phase{0};             // LawPhase
  std::atomic<double> t{0.0};            // s, the simulated time of the last sample
  std::atomic<double> deadline_at{0.0};  // steady-clock seconds; 0: none
  double duration = 0.0;                 // s simulated in all
  double allowance = 0.0;                // s of wall time (RunDeadlineSeconds)
  char law[96] = {};                     // the law's name ("" before a plugin adapter names it)
  char message[1024] = {};               // the terminate handler's account, if it ran
};

// The probe of the calling thread: a slot of the shared table when this process is watched,
// else one of its own.
RunProbe& CurrentProbe();

// The table of probes a watcher reads: `slots` probes in memory shared with the children forked
// after this call. Threads take a free slot on their first run and give it back when they end.
struct ProbeTable;
ProbeTable* CreateProbeTable(int slots);
RunProbe& ProbeAt(ProbeTable* table, int slot);
int ProbeSlots(const ProbeTable* table);
// In a forked child: its threads' probes are `table`'s from now on (a watched process). With
// `slot` >= 0, the calling thread takes that slot (a sweep worker).
void UseProbeTable(ProbeTable* table, int slot = -1);
// Whether this process runs under a watcher.
bool IsWatched();

// Steady-clock seconds, comparable between the processes of one machine (CLOCK_MONOTONIC).
double SteadySeconds();

// A simulation's stay in its probe (Simulate): running from construction to destruction.
class RunGuard {
 public:
  explicit RunGuard(double simulated_seconds);
  ~RunGuard();
  RunGuard(const RunGuard&) = delete;
  RunGuard& operator=(const RunGuard&) = delete;

  void Enter(LawPhase phase, double t) {
    probe_.t.store(t, std::memory_order_relaxed);
    probe_.phase.store(static_cast<int>(phase), std::memory_order_relaxed);
  }
  void Leave() { probe_.phase.store(0, std::memory_order_relaxed); }
  // LawFailure(kTimedOut) if the run is past its deadline at `now` (SteadySeconds()).
  void CheckDeadline(double now) const {
    if (deadline_at_ > 0.0 && now > deadline_at_) ThrowTimedOut();
  }

 private:
  [[noreturn]] void ThrowTimedOut() const;
  RunProbe& probe_;
  double deadline_at_ = 0.0;
};

// Names the law of the calling thread's run in its probe (the plugin adapter, at Reset).
void NameRunLaw(const std::string& name);

// "law 'x'" or, before anything named the law, "the controller".
std::string LawOfProbe(const RunProbe& probe);
// The account of a run that overran: "law 'x' overran the run's deadline of 10 s of wall time at
// t = 1.5 s of its 30 s (--run-timeout sets the deadline)".
std::string TimedOutMessage(const RunProbe& probe);
// Where the probe's law was: "in Update at t = 1.5 s", "while its controller was built", ...
std::string WhereInLaw(const RunProbe& probe);

// std::set_terminate: an exception escaping a law's noexcept Update (the probe says a law is
// running) is written into the probe as "law 'x' threw in Update at t = T s: what()"; then a
// watched process ends with kLawFailedExit for its watcher to report, and one that is not prints
// "eodbench: error: " and the message and exits 2. Any other terminate is a bug: it aborts as
// before. Installed by main() and the tests' main.
void InstallLawFailureHandlers();
inline constexpr int kLawFailedExit = 70;

}  // namespace eodbench

#endif  // EODBENCH_BENCH_CATALOG_RUN_GUARD_H_
