#ifndef EODBENCH_BENCH_SCENARIO_SCENARIO_H_
#define EODBENCH_BENCH_SCENARIO_SCENARIO_H_

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/plant/plant_effects.h"
#include "bench/scenario/reference.h"
#include "bench/sensors/sensor_model.h"
#include "controllers/replay/replay.h"

namespace eodbench {

// Documented bounds of a scenario (scenarios/README.md repeats them).
inline constexpr double kMaxDuration = 600.0;        // s: 6e5 steps at 1 ms, about a minute
inline constexpr double kMinTimestep = 1e-5;         // s
inline constexpr double kMaxTimestep = 0.01;         // s
inline constexpr double kMaxControlPeriod = 1.0;     // s
inline constexpr double kMaxAbsAngle = 720.0;        // deg, initial pose and references
inline constexpr double kMaxPayload = 50.0;          // kg
inline constexpr double kMaxAbsVoltage = 1000.0;     // V, entries of a replayed schedule
inline constexpr double kMaxPulseTorqueNm = 2000.0;  // N m, five stall torques, `disturbances`
// The real-arm effects' (`plant`, `sensors.latency_samples`) are in their table,
// bench/plant/effect_table.h.

// One experiment, as read from scenarios/*.json. Angles in degrees, times in seconds.
struct Scenario {
  std::string name;   // "name", else the file's stem, e.g. "exp2": the key of its results
  std::string paper;  // "paper", else the name: the paper's experiment it is set beside
  std::string file;   // as given, for messages
  std::string description;
  std::filesystem::path model;   // MJCF, resolved against the scenario's folder; without "model",
                                 // DefaultModel(folder)
  double duration = 0.0;         // s
  double timestep = 0.001;       // s, physics
  double control_period = 0.01;  // s, a whole multiple of timestep
  Vec3 initial_pose_deg = Vec3::Zero();
  double payload_mass = 0.0;  // kg, unknown to the controllers
  PlantEffects plant;         // the real arm's effects, unknown to the controllers
  SensorConfig sensors;
  ReferenceTrajectory reference;
  std::vector<VoltageRow> voltages;  // optional schedule for the replay controller (V)
  nlohmann::json controllers = nlohmann::json::object();  // name -> parameter overrides
  nlohmann::json source;                                  // the file as read, echoed into results

  long long PhysicsSteps() const;  // duration / timestep, rounded
  int StepsPerSample() const;      // control_period / timestep, rounded
};

// The MJCF of a scenario without "model": ../models/eod3.xml beside the scenario's folder (the
// layout of scenarios/ in the source tree and in an installed data folder), else
// models/eod3.xml in eodbench's data folder (data_files.h), so that a scenario anywhere finds
// the arm; else the first path, for the error message to name.
std::filesystem::path DefaultModel(const std::filesystem::path& folder);

// Reads and validates a scenario file; InputError naming the file, the field and what was
// expected for anything wrong. Nothing is run before the whole file has been checked.
Scenario ReadScenario(const std::filesystem::path& path);
Scenario ParseScenario(const nlohmann::json& json, const std::string& file,
                       const std::filesystem::path& folder);

// Rows t,u1,u2,u3 (s, V) from a voltage CSV, validated (t >= 0, strictly increasing).
std::vector<VoltageRow> ReadVoltageCsv(const std::filesystem::path& path);
// The same from the file's text; `file` names it in messages.
std::vector<VoltageRow> ParseVoltageCsv(std::string_view text, const std::string& file);

}  // namespace eodbench

#endif  // EODBENCH_BENCH_SCENARIO_SCENARIO_H_
