#include "bench/catalog/run_guard.h"

#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <exception>
#include <new>

#include "bench/io/format.h"

namespace eodbench {

struct ProbeTable {
  int slots = 0;
  RunProbe* probes = nullptr;  // `slots` of them, right after the table in the same mapping
};

namespace {

std::atomic<double> run_timeout{-1.0};  // --run-timeout; negative: the rule
std::atomic<ProbeTable*> watched_table{nullptr};

// The calling thread's slot in the shared table, given back when the thread ends.
struct SlotHolder {
  RunProbe* probe = nullptr;
  RunProbe own;
  ~SlotHolder() {
    if (probe != nullptr && probe != &own) probe->in_use.store(0);
  }
};
thread_local SlotHolder slot;

RunProbe* ClaimSlot(ProbeTable* table) {
  for (int k = 0; k < table->slots; ++k) {
    int free = 0;
    if (table->probes[k].in_use.compare_exchange_strong(free, 1)) return &table->probes[k];
  }
  return nullptr;  // more threads than slots: that thread goes unwatched
}

void CopyName(char* out, std::size_t size, const std::string& text) {
  const std::size_t n = std::min(size - 1, text.size());
  std::memcpy(out, text.data(), n);
  out[n] = '\0';
}

std::terminate_handler previous_terminate = nullptr;

std::string CurrentExceptionText() {
  const std::exception_ptr error = std::current_exception();
  if (!error) return "an exception";
  try {
    std::rethrow_exception(error);
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "something that is not a std::exception";
  }
}

[[noreturn]] void OnTerminate() {
  RunProbe& probe = CurrentProbe();
  const auto phase = static_cast<LawPhase>(probe.phase.load());
  if (probe.running.load() != 0 && phase != LawPhase::kIdle) {
    const std::string message =
        LawOfProbe(probe) + " threw " + WhereInLaw(probe) + ": " + CurrentExceptionText();
    CopyName(probe.message, sizeof probe.message, message);
    if (!IsWatched()) {
      const std::string line = "eodbench: error: " + message + "\n";
      [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, line.data(), line.size());
      ::_exit(2);
    }
    ::_exit(kLawFailedExit);
  }
  if (previous_terminate != nullptr) previous_terminate();
  std::abort();
}

}  // namespace

double RunDeadlineSeconds(double simulated_seconds) {
  const double setting = run_timeout.load();
  if (setting >= 0.0) return setting;
  return std::max(10.0, 2.0 * simulated_seconds);
}

void SetRunTimeout(double seconds) { run_timeout.store(seconds); }

double SteadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

ProbeTable* CreateProbeTable(int slots) {
  // The probes first (their alignment is the mapping's), then the table.
  const std::size_t probes = sizeof(RunProbe) * static_cast<std::size_t>(slots);
  void* memory = ::mmap(nullptr, probes + sizeof(ProbeTable), PROT_READ | PROT_WRITE,
                        MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (memory == MAP_FAILED) throw std::bad_alloc();
  auto* first = static_cast<RunProbe*>(memory);
  for (int k = 0; k < slots; ++k) new (first + k) RunProbe;
  auto* table = new (static_cast<char*>(memory) + probes) ProbeTable;
  table->slots = slots;
  table->probes = first;
  return table;
}

RunProbe& ProbeAt(ProbeTable* table, int k) { return table->probes[k]; }
int ProbeSlots(const ProbeTable* table) { return table->slots; }

void UseProbeTable(ProbeTable* table, int k) {
  watched_table.store(table);
  slot.probe = nullptr;
  if (k >= 0) {
    table->probes[k].in_use.store(1);
    slot.probe = &table->probes[k];
  }
}

bool IsWatched() { return watched_table.load() != nullptr; }

RunProbe& CurrentProbe() {
  if (slot.probe == nullptr) {
    ProbeTable* table = watched_table.load();
    RunProbe* claimed = table != nullptr ? ClaimSlot(table) : nullptr;
    slot.probe = claimed != nullptr ? claimed : &slot.own;
  }
  return *slot.probe;
}

RunGuard::RunGuard(double simulated_seconds) : probe_(CurrentProbe()) {
  const double allowance = RunDeadlineSeconds(simulated_seconds);
  deadline_at_ = allowance > 0.0 ? SteadySeconds() + allowance : 0.0;
  probe_.law[0] = '\0';
  probe_.message[0] = '\0';
  probe_.duration = simulated_seconds;
  probe_.allowance = allowance;
  probe_.t.store(0.0);
  probe_.phase.store(0);
  probe_.deadline_at.store(deadline_at_);
  probe_.running.store(1);
}

RunGuard::~RunGuard() {
  probe_.running.store(0);
  probe_.deadline_at.store(0.0);
  probe_.phase.store(0);
}

void RunGuard::ThrowTimedOut() const {
  throw LawFailure(LawFailureKind::kTimedOut, TimedOutMessage(probe_));
}

void NameRunLaw(const std::string& name) {
  RunProbe& probe = CurrentProbe();
  CopyName(probe.law, sizeof probe.law, name);
}

std::string LawOfProbe(const RunProbe& probe) {
  return probe.law[0] != '\0' ? "law '" + std::string(probe.law) + "'" : "the controller";
}

std::string TimedOutMessage(const RunProbe& probe) {
  return LawOfProbe(probe) + " overran the run's deadline of " + FormatExact(probe.allowance) +
         " s of wall time at t = " + FormatExact(probe.t.load()) + " s of its " +
         FormatExact(probe.duration) + " s (--run-timeout sets the deadline)";
}

std::string WhereInLaw(const RunProbe& probe) {
  const std::string at = " at t = " + FormatExact(probe.t.load()) + " s";
  switch (static_cast<LawPhase>(probe.phase.load())) {
    case LawPhase::kUpdate:
      return "in Update" + at;
    case LawPhase::kReset:
      return "in Reset" + at;
    case LawPhase::kBuilding:
      return "while its controller was built";
    case LawPhase::kIdle:
      break;
  }
  return "outside its Reset and Update (last sample" + at + ")";
}

void InstallLawFailureHandlers() {
  std::terminate_handler previous = std::set_terminate(OnTerminate);
  if (previous != OnTerminate) previous_terminate = previous;
}

}  // namespace eodbench
