#include "bench/runner/memory_budget.h"

#include <algorithm>

#include "bench/io/format.h"
#include "bench/io/input_error.h"

namespace eodbench {

RunMemory EstimateRunMemory(const Scenario& scenario, std::size_t signals, bool csv) {
  RunMemory m;
  const std::uint64_t steps =
      static_cast<std::uint64_t>(std::max<long long>(scenario.PhysicsSteps(), 0));
  const std::uint64_t per_sample =
      static_cast<std::uint64_t>(std::max(scenario.StepsPerSample(), 1));
  m.rows = steps + 1;
  m.values_per_row = 19 + 2 + signals + 1;
  m.bytes = m.rows * m.values_per_row * 8 + (steps / per_sample + 1) * 4 * 8;
  m.csv_bytes = csv ? m.rows * (20 + signals) * 32 : 0;
  return m;
}

void CheckMemoryBudget(const Scenario& scenario, const RunMemory& run, int runs_at_once,
                       const std::string& flag_hint) {
  const int n = std::max(runs_at_once, 1);
  const double need = static_cast<double>(run.total()) * n;
  if (need <= static_cast<double>(kMemoryBudgetBytes)) return;
  std::string what = "a run of " + FormatExact(scenario.duration) + " s at " +
                     FormatExact(scenario.timestep) + " s keeps " + std::to_string(run.rows) +
                     " rows x " + std::to_string(run.values_per_row) + " values, about " +
                     FormatBytes(static_cast<double>(run.bytes));
  if (run.csv_bytes > 0)
    what += ", plus " + FormatBytes(static_cast<double>(run.csv_bytes)) + " of CSV text";
  if (n > 1) what += "; " + std::to_string(n) + " at once need " + FormatBytes(need);
  std::string advice = "expected a shorter duration or a larger timestep";
  if (n > 1 && !flag_hint.empty()) {
    const auto fit =
        static_cast<long long>(static_cast<double>(kMemoryBudgetBytes) /
                               static_cast<double>(std::max<std::uint64_t>(run.total(), 1)));
    if (fit >= 1) advice += ", or " + flag_hint + " " + std::to_string(fit);
  }
  throw InputError(scenario.file, "duration, timestep",
                   what + ", over the memory budget of " +
                       FormatBytes(static_cast<double>(kMemoryBudgetBytes)) + "; " + advice);
}

}  // namespace eodbench
