#ifndef EODBENCH_BENCH_RUNNER_ISOLATION_H_
#define EODBENCH_BENCH_RUNNER_ISOLATION_H_

// Runs in child processes, so that a law that crashes, exits or hangs ends its process and not
// eodbench (bench/catalog/run_guard.h says what each misbehaviour becomes). Linux: fork(2),
// pipes, and probes in shared memory. Fork without exec: a child starts as a copy of eodbench
// with the plugins loaded and the models compiled, so it must be forked while this process runs
// one thread (the job pool's threads have ended; nothing else here starts threads).

#include <cstddef>
#include <functional>
#include <string>

#include "bench/catalog/run_guard.h"

namespace eodbench {

// How a job run in a child ended.
struct IsolatedOutcome {
  enum class Kind { kDone, kCrashed, kTimedOut } kind = Kind::kDone;
  std::string text;  // kDone: what the job returned; else the account of the failure
};

// Runs job(k) once for every k in [0, count) in `workers` (>= 1) forked worker processes, which
// get the indices through a pipe and send back job(k)'s string; done(k, outcome) is called in
// this process, one call at a time, in the order the jobs end. A worker that dies (a signal, an
// exit, a throw from a law's noexcept Update) or overruns its run's deadline (killed with
// SIGKILL kKillGraceSeconds past it) gives kCrashed or kTimedOut with the account of its probe,
// and a fresh worker takes its place. An exception job(k) throws in the worker (a bug) stops
// every worker and is rethrown here as std::runtime_error with its message.
void RunIsolatedJobs(std::size_t count, int workers,
                     const std::function<std::string(std::size_t)>& job,
                     const std::function<void(std::size_t, const IsolatedOutcome&)>& done);

// Whether main() should run the verb in argv in a watched child: when a plugin is loaded (or
// --isolate is on the command line) and the verb is not sweep or merge, which isolate their
// runs themselves (--no-isolate there turns it off).
bool ShouldWatchVerb(int argc, const char* const* argv);

// Forks: returns in the child (which runs the verb, and calls VerbFinished(code) with its exit
// code before it returns from main); the parent never returns from here: it waits for the
// child, kills it when one of its runs overruns its deadline, and exits with the child's code,
// or with 2 after one line "eodbench: error: law 'x' crashed (signal 11: Segmentation fault)
// in Update at t = 1.5 s" when the child was killed, crashed, or ended before VerbFinished.
void WatchVerbInChild();
// The watched child's exit code, told to the parent; a no-op when not watched.
void VerbFinished(int code);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_RUNNER_ISOLATION_H_
