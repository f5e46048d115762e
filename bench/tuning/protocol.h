#ifndef EODBENCH_BENCH_TUNING_PROTOCOL_H_
#define EODBENCH_BENCH_TUNING_PROTOCOL_H_

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bench/catalog/tuning_box.h"
#include "bench/tuning/tuner.h"

namespace eodbench {

// The fair-comparison protocol (controllers/COMPARING.md): every controller is tuned on every
// plant profile by the one tuning procedure (Tune, tuner.h) with the same budget and seed, and
// the tuned gains are written as one parameter set per profile, which `tables --params-set`
// runs each section of the tables with.
//
// A profile is a plant and the exp1 scenario the controllers are tuned on there.
struct ProtocolProfile {
  std::string name;                // a safe name (bench/io/names.h): it names a folder
  std::filesystem::path scenario;  // the scenario tuned on
};

// The two built-in profiles, with their scenarios under `scenarios` (scenarios/ here or in the
// data folder): "ideal" (exp1.json) and "real-arm" (real-arm/exp1.json).
std::vector<ProtocolProfile> BuiltInProfiles(const std::filesystem::path& scenarios);

// The laws the protocol tunes by default: every closed-loop law of the catalog (plugins
// included) that has a tuning box, in catalog order.
std::vector<std::string> TunableLawNames();

struct ProtocolOptions {
  std::vector<std::string> controllers;   // catalog names, each with a tuning box, each once
  std::vector<ProtocolProfile> profiles;  // each name once
  int budget = 150;                       // simulations per (controller, profile)
  std::uint64_t seed = 1;
  int jobs = 0;  // worker threads over the (controller, profile) pairs; 0: one per core
  // Optional: the TuningOptions::progress of each (profile, controller)'s search, made once per
  // pair before it starts (the pairs run on `jobs` threads at once). It changes no result.
  std::function<std::function<void(const TuningProgress&)>(const std::string& profile,
                                                           const std::string& controller)>
      progress;
};

// One (controller, profile) of the protocol.
struct ProtocolEntry {
  std::string controller;
  std::string profile;
  TuningBox box;                      // the law's catalog box, as searched
  TuningResult result;                // Tune's
  std::vector<std::string> warnings;  // TuningWarnings
  double wall_seconds = 0.0;          // varies from run to run: protocol.json's "timing" only
};

struct ProtocolResult {
  ProtocolOptions options;
  std::vector<ProtocolEntry> entries;  // profile-major: entries[p * controllers + c]
  int jobs = 1;                        // threads used ("timing" only)
  double wall_seconds = 0.0;           // the whole protocol ("timing" only)
};

// Checks the options (InputError naming the flag: an unknown law, a law without a tuning box,
// a law or profile given twice, a profile name that is not a safe name, a bad scenario), then
// tunes every controller on every profile. Each profile's scenario is tuned on from a clean
// slate: its "controllers" overrides are ignored, so every law starts from its catalog defaults
// and its box's start values, as `eodbench tune` does on a scenario without overrides. The
// pairs run on `jobs` threads; the result does not depend on it (wall times aside).
ProtocolResult RunProtocol(const ProtocolOptions& options);

// The checks of RunProtocol alone (nothing is simulated), for a command to run before it
// checks its outputs.
void CheckProtocolOptions(const ProtocolOptions& options);

// Paths inside the protocol's folder, relative to it: the tuned set's "<profile>/<law>.json"
// and, for the law the paper proposes (ABFTSMC), its published gains "<profile>/paper/<law>.json".
std::filesystem::path ProtocolParamsPath(const std::string& profile, const std::string& law);
std::filesystem::path ProtocolPaperParamsPath(const std::string& profile, const std::string& law);

// True for a law whose catalog defaults are the paper's published gains (PaperRole::kProposed):
// its defaults are kept as the named set "paper" beside the tuned one.
bool HasPaperSet(const std::string& law);

// The --params file of an entry: every parameter of the law as tuned (the box's values and the
// law's defaults for the rest), so the file alone fixes the controller whatever a scenario's
// own "controllers" hold.
nlohmann::json ProtocolParamsJson(const ProtocolEntry& entry);
// The "paper" set's file: the law's catalog defaults, every parameter.
nlohmann::json ProtocolPaperParamsJson(const std::string& law);

// protocol.json (controllers/COMPARING.md has every key). Reproducible bit for bit for any
// --jobs except the "timing" members (wall clock), which vary from run to run.
nlohmann::json ProtocolJson(const ProtocolResult& result);

// A protocol's folder as `tables --params-set` reads it: protocol.json's entries and the file
// of each (profile, controller).
class ProtocolSet {
 public:
  // Reads DIR/protocol.json; InputError naming `flag` and the folder if it is missing, or the
  // file and the field if it is malformed.
  static ProtocolSet Read(const std::filesystem::path& folder, const std::string& flag);

  const std::filesystem::path& folder() const { return folder_; }
  std::vector<std::string> Profiles() const;
  // DIR/<profile>/<law>.json; InputError naming the folder, the profile and the law if the set
  // has no such entry or the file is missing.
  std::filesystem::path File(const std::string& profile, const std::string& law) const;

 private:
  std::filesystem::path folder_;
  std::string flag_;
  std::map<std::pair<std::string, std::string>, std::filesystem::path> files_;
  std::vector<std::string> profiles_;
};

}  // namespace eodbench

#endif  // EODBENCH_BENCH_TUNING_PROTOCOL_H_
