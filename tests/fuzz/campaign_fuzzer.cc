// libFuzzer target: the campaign file. Bytes -> a file campaigns/fuzz.json in a scratch copy of
// the repository's layout -> ReadCampaign (what `eodbench sweep --campaign` does first), then
// the runs' header line.
//
// Expected outcomes: an InputError. A crash, a sanitizer report, any other exception, or an
// accepted campaign that breaks a promise of campaign.h (checked below: samples within
// kMaxSamples, laws of the catalog, safe labels, a SHA-256 hash for it and each scenario) is a
// finding.

#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "bench/campaign/campaign.h"
#include "bench/campaign/run_row.h"
#include "bench/catalog/control_laws.h"
#include "bench/io/input_error.h"
#include "bench/io/names.h"
#include "tests/fuzz/campaign_support.h"
#include "tests/fuzz/fuzz_support.h"

namespace eodbench {
namespace {

using fuzz::Finding;

void CheckCampaign(const Campaign& c) {
  if (c.scenarios.empty() || c.controllers.empty()) Finding("accepted no scenarios or controllers");
  if (c.samples < 1 || c.samples > kMaxSamples) Finding("samples outside [1, kMaxSamples]");
  for (const CampaignController& k : c.controllers) {
    if (FindInCatalog(k.law) == nullptr) Finding("accepted an unknown law '" + k.law + "'");
    if (!IsSafeName(k.label)) Finding("accepted an unsafe label");
  }
  if (c.hash.size() != 64) Finding("the hash is not a SHA-256 in hex");
  if (c.scenario_hashes.size() != c.scenarios.size()) Finding("a scenario without its hash");
  if (RunRowHeader(c).empty()) Finding("empty runs.csv header");
}

}  // namespace
}  // namespace eodbench

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path =
      eodbench::fuzz::WriteScratch("fuzz.json", eodbench::fuzz::Text(data, size)).string();
  try {
    eodbench::CheckCampaign(eodbench::ReadCampaign(path));
  } catch (const eodbench::InputError&) {
    // expected: a refused campaign
  } catch (const std::exception& e) {
    eodbench::fuzz::UnexpectedException(e);
  }
  return 0;
}
