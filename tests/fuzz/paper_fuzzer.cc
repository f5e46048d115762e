// libFuzzer target: the paper.json reader of `eodbench tables --paper`. Bytes -> ParseJsonText
// (what ReadJsonFile does) -> ParsePaperTables (what ReadPaperTables does), then everything
// `tables` does with an accepted paper: PaperExperimentsJson, MakePaperIaeNote, PaperScores and
// the claims on them. A paper.json that lacked a key once made `tables` read a missing key of
// a const json (a heap-use-after-free under ASan); this target keeps that class closed.
//
// Expected outcomes: JSON that ReadJsonFile refuses (the input is then kept out of the corpus)
// or an InputError. A crash, a sanitizer report, any other exception (std::out_of_range from a
// map lookup, a nlohmann type_error), or an accepted paper whose own rendering
// (PaperExperimentsJson) ParsePaperTables refuses or reads back differently, is a finding.

#include <cstddef>
#include <cstdint>
#include <exception>
#include <nlohmann/json.hpp>
#include <string>

#include "bench/io/input_error.h"
#include "bench/report/claims.h"
#include "bench/report/paper.h"
#include "bench/report/tables.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace eodbench;
  nlohmann::json json;
  if (!fuzz::ParseJson(fuzz::Text(data, size), json)) return -1;  // refused by ReadJsonFile
  try {
    PaperTables paper;
    try {
      paper = ParsePaperTables(json, "fuzz-paper.json");
    } catch (const InputError&) {
      return 0;  // expected: not a paper.json
    }
    const nlohmann::json rendered = {{"source", paper.source},
                                     {"experiments", PaperExperimentsJson(paper)}};
    PaperTables again;
    try {
      again = ParsePaperTables(rendered, "rendered-paper.json");
    } catch (const InputError& e) {
      fuzz::Finding(std::string("ParsePaperTables refuses its own rendering: ") + e.what());
    }
    if (PaperExperimentsJson(again) != rendered["experiments"]) {
      fuzz::Finding("paper.json does not read back as it was rendered");
    }
    (void)MakePaperIaeNote(paper);
    (void)EvaluateClaims(PaperClaims(), PaperScores(paper));
  } catch (const std::exception& e) {
    fuzz::UnexpectedException(e);
  }
  return 0;
}
