// libFuzzer target: the thresholds reader and writer. The input is one or two JSON
// documents, split at the first NUL byte:
//   "<thresholds>\0<tables>"  both fuzzed;
//   "<thresholds>"            checked against the committed reports/tables.json (or the file
//                             named by $EODBENCH_FUZZ_TABLES), so that deep paths of
//                             CheckThresholds are reached from a small input.
// CheckThresholds(thresholds, tables) is what `eodbench check` does; MakeThresholds on every
// fuzzed document, then dump(), is what `eodbench thresholds --results FILE` does.
//
// Expected outcomes: JSON that ReadJsonFile refuses (the input is then kept out of the
// corpus) or an InputError. A crash, a sanitizer report, any other exception (a nlohmann
// type_error from an unchecked field, say), or thresholds derived from a tables document
// that fail on that same document, is a finding.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "bench/io/input_error.h"
#include "bench/io/json_reader.h"
#include "bench/report/thresholds.h"
#include "tests/fuzz/fuzz_support.h"

namespace eodbench {
namespace {

const nlohmann::json& CommittedTables() {
  static const nlohmann::json tables = [] {
    const char* env = std::getenv("EODBENCH_FUZZ_TABLES");
    const std::filesystem::path path =
        env != nullptr ? std::filesystem::path(env)
                       : std::filesystem::path(EODBENCH_SOURCE_DIR) / "reports" / "tables.json";
    try {
      return ReadJsonFile(path);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "thresholds_fuzzer: cannot read the fixed tables: %s\n", e.what());
      std::exit(1);
    }
  }();
  return tables;
}

// What `eodbench thresholds` writes from `tables` must pass `eodbench check` on the same
// tables: every bound is at least the measured value.
void Derive(const nlohmann::json& tables) {
  nlohmann::json made;
  try {
    made = MakeThresholds(tables, ThresholdRule{});
  } catch (const InputError&) {
    return;  // expected: not a tables.json
  }
  (void)made.dump(2);
  std::vector<std::string> failures;
  try {
    failures = CheckThresholds(made, tables, "made-thresholds.json");
  } catch (const InputError& e) {
    fuzz::Finding(std::string("CheckThresholds refuses what MakeThresholds wrote: ") + e.what());
  }
  if (!failures.empty()) {
    fuzz::Finding("MakeThresholds' own tables fail its bounds: " + failures.front());
  }
}

void Check(const nlohmann::json& thresholds, const nlohmann::json& tables) {
  try {
    (void)CheckThresholds(thresholds, tables, "fuzz-thresholds.json");
    (void)UngatedRuns(thresholds, tables, "fuzz-thresholds.json");
  } catch (const InputError&) {
    // expected: a refused thresholds or tables file
  }
}

}  // namespace
}  // namespace eodbench

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  (void)eodbench::CommittedTables();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view input = eodbench::fuzz::Text(data, size);
  const size_t nul = input.find('\0');
  const bool pair = nul != std::string_view::npos;
  nlohmann::json thresholds, tables;
  // Refused by ReadJsonFile: keep it out of the corpus.
  if (!eodbench::fuzz::ParseJson(input.substr(0, nul), thresholds)) return -1;
  if (pair && !eodbench::fuzz::ParseJson(input.substr(nul + 1), tables)) return -1;
  try {
    eodbench::Derive(thresholds);
    if (pair) {
      eodbench::Derive(tables);
      eodbench::Check(thresholds, tables);
    } else {
      eodbench::Check(thresholds, eodbench::CommittedTables());
    }
  } catch (const std::exception& e) {
    eodbench::fuzz::UnexpectedException(e);
  }
  return 0;
}
