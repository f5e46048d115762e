// Every input a user gives, refused the same way: exit 2, one line naming the file and the
// field and what was expected, and nothing written. Output paths are part of the input: a bad
// one is refused before anything runs.
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "tests/build_paths.h"
#include "tests/cli/cli_helpers.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;
using testing::Eodbench;
using testing::ScenarioWith;

struct BadInput {
  std::string name;
  std::string file_name;  // written into the scratch folder; "" for none
  std::string contents;
  // {file} is replaced by the written file, {out} by the output folder (absent at the start),
  // {dir} by the scratch folder.
  std::string arguments;
  std::vector<std::string> expected;                         // substrings of the message
  std::function<void(const fs::path& dir)> setup = nullptr;  // special files, more inputs
};

// gtest prints the case by its name, not as bytes.
void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) {
    s.replace(at, from.size(), to);
  }
  return s;
}

const std::string kRun = "run --controller pid --out {out} --trace {out}/t.csv --scenario {file}";
const std::string kReplay = "run --controller replay --out {out} --trace {out}/t.csv --scenario " +
                            testing::RepoScenario("exp2") + " --voltages {file}";
const std::string kParams = "run --controller pid --out {out} --scenario " +
                            testing::RepoScenario("exp2") + " --params {file}";
const std::string kRepoTables = std::string(build_paths::SourceDir()) + "/reports/tables.json";
const std::string kRepoThresholds =
    std::string(build_paths::SourceDir()) + "/reports/thresholds.json";
const std::string kRepoPaper = std::string(build_paths::SourceDir()) + "/reports/paper.json";
// One short run (1 s of pid): what `tables` needs to get past its inputs.
const std::string kTables = "tables --controllers pid --scenarios {dir}/short.json";

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void MakeFifo(const fs::path& path) { ASSERT_EQ(::mkfifo(path.c_str(), 0644), 0) << path; }

// A socket file: bound, then closed (the file stays until it is removed).
void MakeSocket(const fs::path& path) {
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::strncpy(address.sun_path, path.c_str(), sizeof(address.sun_path) - 1);
  ASSERT_EQ(::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof(address)), 0) << path;
  ::close(fd);
}

void ShortScenario(const fs::path& dir) {
  testing::WriteText(dir / "short.json", testing::ScenarioWith(""));
}

// The repository's model with `extra` added inside <mujoco>, beside a scenario that uses it.
void ModelWith(const fs::path& dir, const std::string& extra) {
  std::string model = ReadFile(fs::path(build_paths::SourceDir()) / "models/eod3.xml");
  model.replace(model.find("<worldbody>"), 0, extra + "\n  ");
  testing::WriteText(dir / "arm.xml", model);
  testing::WriteText(dir / "arm.json", testing::ScenarioWith("\"model\": \"arm.xml\""));
}

const std::string kPaperRows = "{\"pid\": [1, 1, 1], \"rcsmc\": [1, 1, 1], \"abftsmc\": [1, 1, 1]}";

std::vector<BadInput> Cases() {
  return {
      // Scenario files.
      {"EmptyScenario", "s.json", "", kRun, {"s.json", "empty"}},
      {"TruncatedScenario",
       "s.json",
       "{\"duration\": 3, \"initial_",
       kRun,
       {"s.json: line 1", "expected valid JSON"}},
      {"NullScenario", "s.json", "null", kRun, {"s.json", "top level", "expected a JSON object"}},
      {"ArrayScenario", "s.json", "[1, 2]", kRun, {"s.json", "expected a JSON object"}},
      {"ZeroDuration",
       "s.json",
       ScenarioWith("\"duration\": 0"),
       kRun,
       {"s.json: duration: expected a number in [0.001, 600] s, got 0"}},
      {"NegativeDuration",
       "s.json",
       ScenarioWith("\"duration\": -1"),
       kRun,
       {"duration", "got -1"}},
      {"HugeDuration",
       "s.json",
       ScenarioWith("\"duration\": 1e300"),
       kRun,
       {"duration", "got 1e+300"}},
      {"HoursLongDuration",
       "s.json",
       ScenarioWith("\"duration\": 7200"),
       kRun,
       {"duration", "[0.001, 600] s"}},
      {"StringDuration",
       "s.json",
       ScenarioWith("\"duration\": \"20\""),
       kRun,
       {"duration", "got \"20\""}},
      {"NullDuration", "s.json", ScenarioWith("\"duration\": null"), kRun, {"duration", "null"}},
      {"ZeroTimestep", "s.json", ScenarioWith("\"timestep\": 0"), kRun, {"timestep", "got 0"}},
      {"ZeroControlPeriod",
       "s.json",
       ScenarioWith("\"control_period\": 0"),
       kRun,
       {"control_period"}},
      {"FractionalControlPeriod",
       "s.json",
       ScenarioWith("\"control_period\": 0.0025"),
       kRun,
       {"control_period: expected a whole multiple of timestep"}},
      {"NegativePayload",
       "s.json",
       ScenarioWith("\"payload_mass\": -10"),
       kRun,
       {"payload_mass", "[0, 50] kg", "got -10"}},
      {"ShortPose",
       "s.json",
       ScenarioWith("\"initial_pose\": [1, 2]"),
       kRun,
       {"initial_pose", "expected an array of 3 numbers"}},
      {"NonNumericPose",
       "s.json",
       ScenarioWith("\"initial_pose\": [1, \"x\", 3]"),
       kRun,
       {"initial_pose[1]", "got \"x\""}},
      {"HugeAngle",
       "s.json",
       ScenarioWith("\"initial_pose\": [1, 1e300, 3]"),
       kRun,
       {"initial_pose[1]", "[-720, 720] deg"}},
      {"UnknownKey",
       "s.json",
       ScenarioWith("\"payload\": 10"),
       kRun,
       {"payload: unknown key; known keys here are:", "payload_mass"}},
      {"UnknownReferenceType",
       "s.json",
       ScenarioWith("\"reference\": {\"type\": \"spline\"}"),
       kRun,
       {"reference.type", "\"analytic\", \"steps\""}},
      {"StepsNotFromZero",
       "s.json",
       ScenarioWith(
           "\"reference\": {\"type\": \"steps\", \"table\": [{\"t\": 1, \"q\": [1, 2, 3]}]}"),
       kRun,
       {"reference.table[0].t", "t = 0"}},
      {"StepsGoingBack",
       "s.json",
       ScenarioWith("\"reference\": {\"type\": \"steps\", \"table\": [{\"t\": 0, \"q\": [1, 2, "
                    "3]}, {\"t\": 0, \"q\": [1, 2, 3]}]}"),
       kRun,
       {"reference.table[1].t", "increase strictly"}},
      {"GrowingExponential",
       "s.json",
       ScenarioWith("\"reference\": {\"type\": \"analytic\", \"joints\": [{\"offset\": 1, "
                    "\"terms\": [{\"kind\": \"exp\", \"amplitude\": 1, \"rate\": 2}]}, "
                    "{\"offset\": 1}, {\"offset\": 1}]}"),
       kRun,
       {"reference.joints[0].terms[0].rate", "[-100, 0]"}},
      {"BadSensorMode",
       "s.json",
       ScenarioWith("\"sensors\": {\"mode\": \"perfect\"}"),
       kRun,
       {"sensors.mode", "\"realistic\", \"ideal\""}},
      {"CutoffAboveNyquist",
       "s.json",
       ScenarioWith("\"sensors\": {\"velocity_cutoff_hz\": 80}"),
       kRun,
       {"sensors.velocity_cutoff_hz", "[0.001, 50] Hz"}},
      {"NegativeNoise",
       "s.json",
       ScenarioWith("\"sensors\": {\"noise_std_deg\": -1}"),
       kRun,
       {"sensors.noise_std_deg"}},
      {"MissingModel",
       "s.json",
       ScenarioWith("\"model\": \"/nonexistent/arm.xml\""),
       kRun,
       {"/nonexistent/arm.xml", "no such model file"}},
      {"BadScenarioOverride",
       "s.json",
       ScenarioWith("\"controllers\": {\"pid\": {\"kp\": -5}}"),
       kRun,
       {"controllers.pid.kp", "[0, 10000]", "got -5"}},
      {"MissingScenario",
       "",
       "",
       "run --controller pid --scenario {out}/../absent.json",
       {"absent.json", "no such file"}},
      // The real arm's effects (plant.*, sensors.latency_samples, disturbances, payload_attach_at).
      {"WormEfficiencyTooLow",
       "s.json",
       ScenarioWith("\"plant\": {\"worm_efficiency\": 0.1}"),
       kRun,
       {"s.json: plant.worm_efficiency: expected a number in [0.2, 1] or an array of 3 such "
        "numbers",
        "got 0.1"}},
      {"WormEfficiencyAboveOne",
       "s.json",
       ScenarioWith("\"plant\": {\"worm_efficiency\": [1, 1.5, 1]}"),
       kRun,
       {"s.json: plant.worm_efficiency[1]: expected a number in [0.2, 1]", "got 1.5"}},
      {"NegativeDrag",
       "s.json",
       ScenarioWith("\"plant\": {\"drag_nm\": -1}"),
       kRun,
       {"s.json: plant.drag_nm", "[0, 200] N m", "got -1"}},
      {"HugeBacklash",
       "s.json",
       ScenarioWith("\"plant\": {\"backlash_deg\": [1, 20, 1]}"),
       kRun,
       {"s.json: plant.backlash_deg[1]", "[0, 10] deg", "got 20"}},
      {"DeadbandAsText",
       "s.json",
       ScenarioWith("\"plant\": {\"deadband_v\": \"1V\"}"),
       kRun,
       {"s.json: plant.deadband_v", "[0, 6] V", "got \"1V\""}},
      {"SupplyTooLow",
       "s.json",
       ScenarioWith("\"plant\": {\"supply_v\": 3}"),
       kRun,
       {"s.json: plant.supply_v", "[6, 14.4] V", "got 3"}},
      {"ZeroMassScale",
       "s.json",
       ScenarioWith("\"plant\": {\"mass_scale\": 0}"),
       kRun,
       {"s.json: plant.mass_scale", "[0.5, 2]", "got 0"}},
      {"HugeKtScale",
       "s.json",
       ScenarioWith("\"plant\": {\"kt_scale\": 5}"),
       kRun,
       {"s.json: plant.kt_scale", "[0.5, 2]", "got 5"}},
      {"ShortResistanceScale",
       "s.json",
       ScenarioWith("\"plant\": {\"resistance_scale\": [1.2, 1.2]}"),
       kRun,
       {"s.json: plant.resistance_scale", "expected an array of 3 numbers"}},
      {"NullRotorInertiaScale",
       "s.json",
       ScenarioWith("\"plant\": {\"rotor_inertia_scale\": null}"),
       kRun,
       {"s.json: plant.rotor_inertia_scale", "null"}},
      {"NegativeDampingScale",
       "s.json",
       ScenarioWith("\"plant\": {\"damping_scale\": -1}"),
       kRun,
       {"s.json: plant.damping_scale", "[0.5, 2]", "got -1"}},
      {"UnknownPlantKey",
       "s.json",
       ScenarioWith("\"plant\": {\"efficiency\": 0.4}"),
       kRun,
       {"s.json: plant.efficiency: unknown key; known keys here are:", "worm_efficiency",
        "backlash_deg"}},
      {"PlantNotAnObject",
       "s.json",
       ScenarioWith("\"plant\": 0.4"),
       kRun,
       {"s.json: plant: expected a JSON object"}},
      {"LatencyTooLong",
       "s.json",
       ScenarioWith("\"sensors\": {\"latency_samples\": 50}"),
       kRun,
       {"s.json: sensors.latency_samples", "[0, 20]", "got 50"}},
      {"FractionalLatency",
       "s.json",
       ScenarioWith("\"sensors\": {\"latency_samples\": 1.5}"),
       kRun,
       {"s.json: sensors.latency_samples", "whole number in [0, 20]"}},
      {"DisturbancesNotAnArray",
       "s.json",
       ScenarioWith("\"disturbances\": {}"),
       kRun,
       {"s.json: disturbances: expected an array"}},
      {"DisturbanceBadJoint",
       "s.json",
       ScenarioWith(
           "\"disturbances\": [{\"joint\": 4, \"t\": 0, \"duration\": 0.1, \"torque_nm\": 5}]"),
       kRun,
       {"s.json: disturbances[0].joint", "[1, 3]", "got 4"}},
      {"DisturbanceAfterTheEnd",
       "s.json",
       ScenarioWith(
           "\"disturbances\": [{\"joint\": 1, \"t\": 5, \"duration\": 0.1, \"torque_nm\": 5}]"),
       kRun,
       {"s.json: disturbances[0].t", "[0, 1] s", "got 5"}},
      {"DisturbanceShorterThanAStep",
       "s.json",
       ScenarioWith(
           "\"disturbances\": [{\"joint\": 1, \"t\": 0, \"duration\": 0, \"torque_nm\": 5}]"),
       kRun,
       {"s.json: disturbances[0].duration", "[0.001, 600] s", "got 0"}},
      {"DisturbanceHugeTorque",
       "s.json",
       ScenarioWith(
           "\"disturbances\": [{\"joint\": 1, \"t\": 0, \"duration\": 0.1, \"torque_nm\": 1e6}]"),
       kRun,
       {"s.json: disturbances[0].torque_nm", "[-2000, 2000] N m"}},
      {"DisturbanceUnknownKey",
       "s.json",
       ScenarioWith(
           "\"disturbances\": [{\"joint\": 1, \"t\": 0, \"duration\": 0.1, \"torque\": 5}]"),
       kRun,
       {"s.json: disturbances[0].torque_nm", "required"}},
      {"AttachAfterTheEnd",
       "s.json",
       ScenarioWith("\"payload_mass\": 10, \"payload_attach_at\": 5"),
       kRun,
       {"s.json: payload_attach_at", "[0, 1] s", "got 5"}},
      // --params files.
      {"UnknownParameter",
       "p.json",
       "{\"kq\": 1}",
       kParams,
       {"p.json: kq: unknown parameter; known parameters are:", "kp"}},
      {"ParameterOutOfRange", "p.json", "{\"kp\": 1e300}", kParams, {"p.json: kp", "got 1e+300"}},
      {"ParameterWrongShape",
       "p.json",
       "{\"kp\": [1, 2]}",
       kParams,
       {"p.json: kp", "an array of 3 numbers"}},
      {"ParameterWrongType", "p.json", "{\"kp\": \"fast\"}", kParams, {"p.json: kp"}},
      {"ParameterNull", "p.json", "{\"kp\": null}", kParams, {"p.json: kp"}},
      {"ParamsNotAnObject",
       "p.json",
       "[1]",
       kParams,
       {"p.json", "expected an object of parameter overrides"}},
      {"ParamsBrokenJson", "p.json", "{\"kp\": ", kParams, {"p.json: line 1", "valid JSON"}},
      // Voltage CSVs.
      {"EmptyVoltages", "v.csv", "", kReplay, {"v.csv", "empty"}},
      {"HeaderOnlyVoltages", "v.csv", "t,u1,u2,u3\n", kReplay, {"v.csv", "at least one data row"}},
      {"VoltagesNotNumbers",
       "v.csv",
       "t,u1,u2,u3\n0,1,nan,3\n",
       kReplay,
       {"v.csv: line 2, column 'u2'", "finite number"}},
      {"VoltagesShortRow",
       "v.csv",
       "t,u1,u2,u3\n0,1,2\n",
       kReplay,
       {"v.csv: line 2", "expected 4 cells, got 3"}},
      {"VoltagesGoBack",
       "v.csv",
       "t,u1,u2,u3\n0,1,2,3\n0,1,2,3\n",
       kReplay,
       {"v.csv", "row 2", "increase strictly"}},
      {"VoltagesNegativeTime", "v.csv", "t,u1,u2,u3\n-1,1,2,3\n", kReplay, {"v.csv", "t >= 0"}},
      {"VoltagesMissingColumn", "v.csv", "t,u1,u3\n0,1,3\n", kReplay, {"v.csv: column 'u2'"}},
      // Traces for `metrics`.
      {"TraceMissing",
       "",
       "",
       "metrics --trace {out}/../absent.csv",
       {"absent.csv", "no such file"}},
      {"TraceWithoutQ2",
       "t.csv",
       "t,qd1,qd2,qd3,q1,q3\n0,1,1,1,1,1\n0.1,1,1,1,1,1\n",
       "metrics --trace {file}",
       {"t.csv: column 'q2'"}},
      {"TraceTimeGoesBack",
       "t.csv",
       "t,qd1,qd2,qd3,q1,q2,q3\n0,1,1,1,1,1,1\n0,1,1,1,1,1,1\n",
       "metrics --trace {file}",
       {"t.csv"}},
      // Thresholds for `check`.
      {"ThresholdsMissing",
       "",
       "",
       "check --thresholds {out}/../absent.json",
       {"absent.json", "no such file"}},
      {"ThresholdsNotObject",
       "th.json",
       "[]",
       "check --thresholds {file} --results " + std::string(build_paths::SourceDir()) +
           "/reports/tables.json",
       {"th.json: thresholds"}},
      {"ThresholdNegative",
       "th.json",
       "{\"thresholds\": {\"exp1\": {\"pid\": {\"q1\": {\"rmse\": -1}}}}}",
       "check --thresholds {file} --results " + std::string(build_paths::SourceDir()) +
           "/reports/tables.json",
       {"th.json: thresholds.exp1.pid.q1.rmse", "got -1"}},
      {"ThresholdUnknownMetric",
       "th.json",
       "{\"thresholds\": {\"exp1\": {\"pid\": {\"q1\": {\"speed\": 1}}}}}",
       "check --thresholds {file} --results " + std::string(build_paths::SourceDir()) +
           "/reports/tables.json",
       {"th.json: thresholds.exp1.pid.q1.speed", "unknown metric"}},
      {"ThresholdBadJoint",
       "th.json",
       "{\"thresholds\": {\"exp1\": {\"pid\": {\"q7\": {\"rmse\": 1}}}}}",
       "check --thresholds {file} --results " + std::string(build_paths::SourceDir()) +
           "/reports/tables.json",
       {"th.json: thresholds.exp1.pid.q7", "q1, q2 or q3"}},
      // paper.json for `tables --paper` (once read unchecked: a heap-use-after-free under ASan).
      {"PaperMissingKeys",
       "p.json",
       "{\"experiments\": {\"exp1\": {}}}",
       kTables + " --out {out} --paper {file}",
       {"p.json: experiments.exp1.table_settling", "missing"},
       ShortScenario},
      {"PaperNotAnObject",
       "p.json",
       "[]",
       kTables + " --out {out} --paper {file}",
       {"p.json: top level", "expected a JSON object"},
       ShortScenario},
      {"PaperNoExperiments",
       "p.json",
       "{\"source\": \"x\"}",
       kTables + " --out {out} --paper {file}",
       {"p.json: experiments", "missing"},
       ShortScenario},
      {"PaperShortRow",
       "p.json",
       "{\"experiments\": {\"exp1\": {\"table_settling\": 4, \"table_errors\": 5, "
       "\"settling_time\": " +
           kPaperRows +
           ", \"rmse\": {\"pid\": [1, 2], \"rcsmc\": [1, 1, 1], \"abftsmc\": [1, 1, 1]}, "
           "\"iae\": " +
           kPaperRows + "}}}",
       kTables + " --out {out} --paper {file}",
       {"p.json: experiments.exp1.rmse.pid", "3 values"},
       ShortScenario},
      {"PaperNullRmse",
       "p.json",
       "{\"experiments\": {\"exp1\": {\"table_settling\": 4, \"table_errors\": 5, "
       "\"settling_time\": " +
           kPaperRows +
           ", \"rmse\": {\"pid\": [1, null, 1], \"rcsmc\": [1, 1, 1], \"abftsmc\": [1, 1, 1]}, "
           "\"iae\": " +
           kPaperRows + "}}}",
       kTables + " --out {out} --paper {file}",
       {"p.json: experiments.exp1.rmse.pid[1]", "got null"},
       ShortScenario},
      {"PaperBrokenJson",
       "p.json",
       "{\"experiments\": ",
       kTables + " --out {out} --paper {file}",
       {"p.json: line 1", "valid JSON"},
       ShortScenario},
      // tables.json for `check` and `thresholds --results`: named by its file, like any input.
      {"ResultsWithoutJoints",
       "r.json",
       "{\"experiments\": {\"exp1\": {\"pid\": {\"status\": \"ok\"}}}}",
       "check --thresholds " + kRepoThresholds + " --results {file}",
       {"r.json: experiments.exp1.pid.joints", "missing"}},
      {"ResultsRunNotAnObject",
       "r.json",
       "{\"experiments\": {\"exp1\": [1]}}",
       "check --thresholds " + kRepoThresholds + " --results {file}",
       {"r.json: experiments.exp1", "expected an object"}},
      {"ResultsJointWithoutRmse",
       "r.json",
       "{\"experiments\": {\"exp1\": {\"pid\": {\"status\": \"ok\", \"joints\": [{\"joint\": 1}, "
       "{\"joint\": 2}, {\"joint\": 3}]}}}}",
       "thresholds --results {file} --out {out}/th.json",
       {"r.json: experiments.exp1.pid.joints[0].rmse", "missing"}},
      {"ResultsStatusNotAString",
       "r.json",
       "{\"experiments\": {\"exp1\": {\"pid\": {\"status\": 1}}}}",
       "thresholds --results {file} --out {out}/th.json",
       {"r.json: experiments.exp1.pid.status", "expected a string"}},
      {"RelativeNaN",
       "",
       "",
       "thresholds --relative nan --results " + kRepoTables + " --out {out}/th.json",
       {"--relative", "[0, 10]", "got nan"}},
      // Output paths, checked before anything runs.
      {"TraceIsAFolder",
       "s.json",
       ScenarioWith(""),
       "run --controller pid --scenario {file} --trace {dir}",
       {"--trace: expected a file to write, found a folder"}},
      {"TraceIsASocket",
       "s.json",
       ScenarioWith(""),
       "run --controller pid --scenario {file} --trace {dir}/socket",
       {"socket: --trace", "found a socket"},
       [](const fs::path& d) { MakeSocket(d / "socket"); }},
      {"TraceNameEmpty",
       "s.json",
       ScenarioWith(""),
       "run --controller pid --scenario {file} --trace ''",
       {"--trace: expected a file name, got an empty one"}},
      {"TraceNameTooLong",
       "s.json",
       ScenarioWith(""),
       "run --controller pid --scenario {file} --trace {out}/" + std::string(300, 'a') + ".csv",
       {"--trace: a name on the path is 304 bytes long; at most 255"}},
      {"TraceUnderAFile",
       "s.json",
       ScenarioWith(""),
       "run --controller pid --scenario {file} --trace {file}/t.csv",
       {"s.json: --trace: expected a folder, found a regular file"}},
      {"OutIsAFile",
       "s.json",
       ScenarioWith(""),
       "run --controller pid --scenario {file} --trace {out}/t.csv --out {file}",
       {"s.json: --out: expected a folder, found a regular file"}},
      {"OutUnderAFile",
       "s.json",
       ScenarioWith(""),
       "run --controller pid --scenario {file} --trace {out}/t.csv --out {file}/runs",
       {"s.json: --out: expected a folder, found a regular file"}},
      {"TablesOutIsAFile",
       "o",
       "",
       kTables + " --paper " + kRepoPaper + " --traces {out}/traces --out {file}",
       {"--out: expected a folder, found a regular file"},
       ShortScenario},
      {"TraceAndReportAreOneFile",
       "s.json",
       ScenarioWith(""),
       "run --controller pid --scenario {file} --out {out} --trace {out}/s-pid.json",
       {"--out: is also the output of --trace"}},
      // Outputs that are inputs.
      {"TraceIsTheScenario",
       "s.json",
       ScenarioWith(""),
       "run --controller pid --scenario {file} --trace {file}",
       {"s.json: --trace: is also an input of this command"}},
      {"TraceIsTheParams",
       "p.json",
       "{}",
       "run --controller pid --scenario " + testing::RepoScenario("exp2") +
           " --params {file} --trace {file}",
       {"p.json: --trace: is also an input"}},
      {"TraceIsAHardLinkOfTheScenario",
       "s.json",
       ScenarioWith(""),
       "run --controller pid --scenario {file} --trace {dir}/link.csv",
       {"link.csv: --trace: is also an input"},
       [](const fs::path& d) { fs::create_hard_link(d / "s.json", d / "link.csv"); }},
      {"ThresholdsOutIsResults",
       "r.json",
       ReadFile(kRepoTables),
       "thresholds --results {file} --out {file}",
       {"r.json: --out: is also an input"}},
      {"TablesOutHoldsThePaper",
       "tables.json",
       ReadFile(kRepoPaper),
       kTables + " --paper {file} --out {dir}",
       {"tables.json: --out: is also an input"},
       ShortScenario},
      // Results are keyed by the scenario's name (its "name", else its file stem) and the
      // controller's.
      {"ScenariosShareAStem",
       "",
       "",
       "tables --controllers pid --paper " + kRepoPaper +
           " --out {out} --scenarios {dir}/a/x.json {dir}/b/x.json",
       {"b/x.json: name:", "has the name 'x'"},
       [](const fs::path& d) {
         fs::create_directories(d / "a");
         fs::create_directories(d / "b");
         testing::WriteText(d / "a/x.json", testing::ScenarioWith(""));
         testing::WriteText(d / "b/x.json", testing::ScenarioWith("\"duration\": 2"));
       }},
      {"ControllerTwice",
       "",
       "",
       "tables --controllers pid pid --paper " + kRepoPaper +
           " --out {out} --scenarios {dir}/short.json",
       {"--controllers", "'pid' is given twice"},
       ShortScenario},
      // FIFOs and other non-regular inputs: refused before they are opened (opening blocks).
      {"ScenarioIsAFifo",
       "",
       "",
       "run --controller pid --scenario {dir}/fifo.json",
       {"fifo.json", "found a FIFO"},
       [](const fs::path& d) { MakeFifo(d / "fifo.json"); }},
      {"ParamsIsAFifo",
       "",
       "",
       kParams.substr(0, kParams.size() - 6) + "{dir}/fifo.json",
       {"fifo.json", "found a FIFO"},
       [](const fs::path& d) { MakeFifo(d / "fifo.json"); }},
      {"VoltagesIsAFifo",
       "",
       "",
       kReplay.substr(0, kReplay.size() - 6) + "{dir}/fifo.csv",
       {"fifo.csv", "found a FIFO"},
       [](const fs::path& d) { MakeFifo(d / "fifo.csv"); }},
      {"TraceForMetricsIsAFifo",
       "",
       "",
       "metrics --trace {dir}/fifo.csv",
       {"fifo.csv", "found a FIFO"},
       [](const fs::path& d) { MakeFifo(d / "fifo.csv"); }},
      {"ThresholdsIsAFifo",
       "",
       "",
       "check --thresholds {dir}/fifo.json --results " + kRepoTables,
       {"fifo.json", "found a FIFO"},
       [](const fs::path& d) { MakeFifo(d / "fifo.json"); }},
      {"ResultsIsAFifo",
       "",
       "",
       "check --thresholds " + kRepoThresholds + " --results {dir}/fifo.json",
       {"fifo.json", "found a FIFO"},
       [](const fs::path& d) { MakeFifo(d / "fifo.json"); }},
      {"PaperIsAFifo",
       "",
       "",
       kTables + " --out {out} --paper {dir}/fifo.json",
       {"fifo.json", "found a FIFO"},
       [](const fs::path& d) {
         ShortScenario(d);
         MakeFifo(d / "fifo.json");
       }},
      {"ModelIsAFifo",
       "s.json",
       ScenarioWith("\"model\": \"fifo.xml\""),
       kRun,
       {"fifo.xml", "found a FIFO"},
       [](const fs::path& d) { MakeFifo(d / "fifo.xml"); }},
      {"ModelMeshIsAFifo",
       "",
       "",
       "run --controller pid --scenario {dir}/arm.json",
       {"arm.xml: file \"part.stl\"", "found a FIFO"},
       [](const fs::path& d) {
         ModelWith(d, "<asset><mesh name=\"part\" file=\"part.stl\"/></asset>");
         MakeFifo(d / "part.stl");
       }},
      {"ModelIncludeIsAFifo",
       "",
       "",
       "run --controller pid --scenario {dir}/arm.json",
       {"arm.xml: file \"more.xml\"", "found a FIFO"},
       [](const fs::path& d) {
         ModelWith(d, "<include file=\"more.xml\"/>");
         MakeFifo(d / "more.xml");
       }},
      {"ModelIsAFolder",
       "s.json",
       ScenarioWith("\"model\": \".\""),
       kRun,
       {"expected a file, found a folder"}},
      {"ScenarioOverTheSizeCap",
       "",
       "",
       "run --controller pid --scenario {dir}/huge.json",
       {"huge.json", "at most 64 MiB", "65 MiB"},
       [](const fs::path& d) {
         testing::WriteText(d / "huge.json", "{}");
         fs::resize_file(d / "huge.json", 65u << 20);
       }},
      // MuJoCo's compile errors, on one line.
      {"ModelDoesNotCompile",
       "s.json",
       ScenarioWith("\"model\": \"broken.xml\""),
       kRun,
       {"broken.xml: MuJoCo could not compile it: XML parse error"},
       [](const fs::path& d) {
         testing::WriteText(d / "broken.xml", "<mujoco>\n  <worldbody>\n    <body>\n</mujoco>\n");
       }},
      // Mistakes that were once ignored.
      {"ControllerTypoInScenario",
       "s.json",
       ScenarioWith("\"controllers\": {\"pdi\": {\"kp\": 5}}"),
       kRun,
       {"s.json: controllers.pdi: unknown controller 'pdi'; expected one of pid"}},
      {"DuplicateScenarioKey",
       "s.json",
       ScenarioWith("").insert(1, "\"duration\": 2, "),
       kRun,
       {"s.json: duration: appears twice in one object"}},
      {"DuplicateNestedKey",
       "s.json",
       ScenarioWith("\"sensors\": {\"mode\": \"ideal\"}")
           .replace(ScenarioWith("\"sensors\": {\"mode\": \"ideal\"}").find("\"mode\""), 0,
                    "\"mode\": \"realistic\", "),
       kRun,
       {"s.json: sensors.mode: appears twice"}},
      {"DuplicateParameter",
       "p.json",
       "{\"kp\": 1, \"kp\": 2}",
       kParams,
       {"p.json: kp: appears twice"}},
      {"ParamsForReplay",
       "s.json",
       ScenarioWith("\"voltages\": [[0, 1, 2, 3]]"),
       "run --controller replay --scenario {file} --params {dir}/p.json",
       {"--params", "replay controller has no parameters"},
       [](const fs::path& d) { testing::WriteText(d / "p.json", "{}"); }},
      {"VoltagesForPid",
       "v.csv",
       "t,u1,u2,u3\n0,1,2,3\n",
       "run --controller pid --scenario " + testing::RepoScenario("exp2") + " --voltages {file}",
       {"--voltages", "only --controller replay takes a voltage schedule"}},
      // Flags.
      {"UnknownController",
       "",
       "",
       "run --scenario " + testing::RepoScenario("exp2") + " --controller lqr --out {out}",
       {"unknown controller 'lqr'; expected one of pid, rcsmc, abftsmc"}},
      {"NegativeJobs", "", "", "tables --jobs -1 --out {out}", {"--jobs"}},
      {"MissingRequiredFlag", "", "", "run --controller pid", {"--scenario"}},
      {"ZeroBudget", "", "", "tune --controller pid --budget 0", {"--budget"}},
  };
}

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, ExitsTwoWithOneLineNamingFileAndFieldAndWritesNothing) {
  const BadInput& c = GetParam();
  const fs::path dir = testing::ScratchFolder("bad_" + c.name);
  const fs::path out = dir / "out";
  fs::path file;
  if (!c.file_name.empty()) file = testing::WriteText(dir / c.file_name, c.contents);
  if (c.setup) c.setup(dir);
  const std::string arguments =
      Replace(Replace(Replace(c.arguments, "{file}", file.string()), "{out}", out.string()),
              "{dir}", dir.string());
  const testing::Outcome r = Eodbench(arguments);
  EXPECT_EQ(r.code, 2) << r.output;
  for (const std::string& e : c.expected) {
    EXPECT_NE(r.output.find(e), std::string::npos) << "expected '" << e << "' in: " << r.output;
  }
  // One line (CLI11's own usage errors are one line too, ended by our hint).
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_TRUE(!fs::exists(out) || fs::is_empty(out)) << "something was written";
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Inputs, BadInputTest, ::testing::ValuesIn(Cases()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace eodbench
