#include "bench/runner/memory_budget.h"

#include <gtest/gtest.h>

#include "bench/io/input_error.h"

namespace eodbench {
namespace {

Scenario Of(double duration, double timestep) {
  Scenario s;
  s.file = "s.json";
  s.duration = duration;
  s.timestep = timestep;
  s.control_period = 0.01;
  return s;
}

TEST(MemoryBudget, RowsAndValuesFollowTheDocumentedFormula) {
  const RunMemory m = EstimateRunMemory(Of(20, 0.001), 9, false);
  EXPECT_EQ(m.rows, 20001u);
  EXPECT_EQ(m.values_per_row, 19u + 2u + 9u + 1u);
  EXPECT_EQ(m.bytes, 20001u * 31u * 8u + 2001u * 32u);
  EXPECT_EQ(m.csv_bytes, 0u);
  EXPECT_EQ(EstimateRunMemory(Of(20, 0.001), 9, true).csv_bytes, 20001u * 29u * 32u);
}

TEST(MemoryBudget, PaperExperimentsFitLegalExtremesDoNot) {
  EXPECT_NO_THROW(CheckMemoryBudget(Of(30, 0.001), EstimateRunMemory(Of(30, 0.001), 20, true), 16));
  EXPECT_NO_THROW(
      CheckMemoryBudget(Of(600, 0.001), EstimateRunMemory(Of(600, 0.001), 20, true), 2));
  EXPECT_THROW(CheckMemoryBudget(Of(600, 1e-5), EstimateRunMemory(Of(600, 1e-5), 0, false), 1),
               InputError);
  try {
    CheckMemoryBudget(Of(600, 0.001), EstimateRunMemory(Of(600, 0.001), 20, true), 16, "--jobs");
    FAIL() << "16 long runs at once fit";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("s.json: duration, timestep"), std::string::npos) << what;
    EXPECT_NE(what.find("16 at once need"), std::string::npos) << what;
    EXPECT_NE(what.find("memory budget of 4 GiB"), std::string::npos) << what;
    EXPECT_NE(what.find("or --jobs 4"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace eodbench
