#include "bench/scenario/scenario.h"

#include <cmath>
#include <optional>

#include "bench/io/csv.h"
#include "bench/io/data_files.h"
#include "bench/io/files.h"
#include "bench/io/format.h"
#include "bench/io/input_error.h"
#include "bench/io/json_reader.h"
#include "bench/io/names.h"
#include "bench/plant/effect_table.h"

namespace eodbench {
namespace {

Vec3 ReadTriple(const nlohmann::json& value, const std::string& file, const std::string& field,
                double min, double max, const std::string& unit) {
  if (!value.is_array() || value.size() != static_cast<size_t>(kJoints)) {
    throw InputError(file, field,
                     "expected an array of 3 numbers (" + unit + "), got " + Describe(value));
  }
  Vec3 v;
  for (int i = 0; i < kJoints; ++i) {
    v[i] = CheckedNumber(value[i], file, field + "[" + std::to_string(i) + "]", min, max, unit);
  }
  return v;
}

// A per-joint value: one number for every joint, or [q1, q2, q3]. nullopt if the key is absent.
std::optional<Vec3> ReadPerJoint(JsonObjectReader& r, const std::string& key, double min,
                                 double max, const std::string& unit) {
  const nlohmann::json* value = r.Optional(key);
  if (value == nullptr) return std::nullopt;
  if (value->is_array()) return ReadTriple(*value, r.file(), r.FieldPath(key), min, max, unit);
  const double x = value->is_number() ? value->get<double>() : std::nan("");
  if (!std::isfinite(x) || x < min || x > max) {
    r.Fail(key, "expected a number in " + FormatRange(min, max, unit) +
                    " or an array of 3 such numbers (q1, q2, q3), got " + Describe(*value));
  }
  return Vec3::Constant(x);
}

// The `plant` object: every plant effect of the table (bench/plant/effect_table.h), each one
// number or [q1, q2, q3] in its legal range.
PlantEffects ReadPlant(const nlohmann::json& value, const std::string& file) {
  PlantEffects p;
  JsonObjectReader r(value, file, "plant");
  for (const EffectEntry& e : Effects()) {
    if (e.section != EffectSection::kPlant) continue;
    if (std::optional<Vec3> v =
            ReadPerJoint(r, std::string(e.key), e.legal.min, e.legal.max, std::string(e.unit))) {
      SetEffect(e.effect, *v, p);
    }
  }
  r.Finish();
  return p;
}

std::vector<TorquePulse> ReadDisturbances(const nlohmann::json& value, const std::string& file,
                                          double duration, double timestep) {
  if (!value.is_array()) {
    throw InputError(file, "disturbances",
                     "expected an array of {\"joint\": 1-3, \"t\": s, \"duration\": s, "
                     "\"torque_nm\": N m}, got " +
                         Describe(value));
  }
  std::vector<TorquePulse> pulses;
  for (size_t k = 0; k < value.size(); ++k) {
    JsonObjectReader r(value[k], file, "disturbances[" + std::to_string(k) + "]");
    TorquePulse p;
    p.joint = static_cast<int>(r.Integer("joint", 1, kJoints)) - 1;
    p.t = r.Number("t", 0.0, duration, "s");
    p.duration = r.Number("duration", timestep, kMaxDuration, "s");
    p.torque = r.Number("torque_nm", -kMaxPulseTorqueNm, kMaxPulseTorqueNm, "N m");
    r.Finish();
    pulses.push_back(p);
  }
  return pulses;
}

SensorConfig ReadSensors(const nlohmann::json& value, const std::string& file,
                         double control_period) {
  SensorConfig config;
  if (value.is_string()) {
    // Shorthand: "sensors": "ideal" or "realistic".
    const std::string mode = value.get<std::string>();
    if (mode != "ideal" && mode != "realistic") {
      throw InputError(file, "sensors",
                       "expected \"ideal\", \"realistic\" or an object, got \"" + mode + "\"");
    }
    config.mode = mode == "ideal" ? SensorConfig::Mode::kIdeal : SensorConfig::Mode::kRealistic;
    return config;
  }
  JsonObjectReader r(value, file, "sensors");
  const std::string mode = r.Choice("mode", {"realistic", "ideal"}, "realistic");
  config.mode = mode == "ideal" ? SensorConfig::Mode::kIdeal : SensorConfig::Mode::kRealistic;
  config.encoder_bits = static_cast<int>(r.IntegerOr("encoder_bits", 12, 6, 24));
  const double nyquist = 0.5 / control_period;
  config.velocity_cutoff_hz = r.NumberOr("velocity_cutoff_hz", 15.0, 1e-3, nyquist, "Hz");
  config.noise_std_deg = r.NumberOr("noise_std_deg", 0.0, 0.0, 10.0, "deg");
  config.seed = static_cast<std::uint64_t>(r.IntegerOr("seed", 1, 0, 4294967295LL));
  // The sensing chain's effects of the table (bench/plant/effect_table.h): whole numbers.
  for (const EffectEntry& e : Effects()) {
    if (e.section != EffectSection::kSensors) continue;
    config.*std::get<int SensorConfig::*>(e.field) = static_cast<int>(
        r.IntegerOr(std::string(e.key), static_cast<long long>(e.off),
                    static_cast<long long>(e.legal.min), static_cast<long long>(e.legal.max)));
  }
  r.Finish();
  return config;
}

ReferenceTrajectory ReadReference(const nlohmann::json& value, const std::string& file,
                                  double duration) {
  JsonObjectReader r(value, file, "reference");
  const std::string type = r.Choice("type", {"analytic", "steps"}, "");
  if (type == "steps") {
    const nlohmann::json& table = r.Required("table");
    if (!table.is_array() || table.empty()) {
      r.Fail("table", "expected a non-empty array of {\"t\": s, \"q\": [deg, deg, deg]}");
    }
    StepTable steps;
    for (size_t k = 0; k < table.size(); ++k) {
      const std::string path = "reference.table[" + std::to_string(k) + "]";
      JsonObjectReader row(table[k], file, path);
      const double t = row.Number("t", 0.0, duration, "s");
      if (k == 0 && t != 0.0)
        row.Fail("t", "expected the first row at t = 0, got " + FormatExact(t));
      if (k > 0 && !(t > steps.times.back())) {
        row.Fail("t", "expected times to increase strictly, got " + Describe(table[k]["t"]) +
                          " after " + Describe(table[k - 1]["t"]));
      }
      steps.times.push_back(t);
      steps.values.push_back(
          ReadTriple(row.Required("q"), file, path + ".q", -kMaxAbsAngle, kMaxAbsAngle, "deg"));
      row.Finish();
    }
    r.Finish();
    return ReferenceTrajectory::Steps(std::move(steps));
  }
  const nlohmann::json& joints = r.Required("joints");
  if (!joints.is_array() || joints.size() != static_cast<size_t>(kJoints)) {
    r.Fail("joints", "expected an array of 3 joint objects {\"offset\": deg, \"terms\": [...]}");
  }
  std::vector<AnalyticJoint> result;
  for (int i = 0; i < kJoints; ++i) {
    const std::string path = "reference.joints[" + std::to_string(i) + "]";
    JsonObjectReader joint(joints[i], file, path);
    AnalyticJoint a;
    a.offset = joint.Number("offset", -kMaxAbsAngle, kMaxAbsAngle, "deg");
    if (const nlohmann::json* terms = joint.Optional("terms")) {
      if (!terms->is_array()) joint.Fail("terms", "expected an array of terms");
      for (size_t k = 0; k < terms->size(); ++k) {
        JsonObjectReader t((*terms)[k], file, path + ".terms[" + std::to_string(k) + "]");
        ReferenceTerm term;
        const std::string kind = t.Choice("kind", {"cos", "sin", "exp"}, "");
        term.amplitude = t.Number("amplitude", -kMaxAbsAngle, kMaxAbsAngle, "deg");
        if (kind == "exp") {
          term.kind = ReferenceTerm::Kind::kExp;
          // Decaying or constant only: a growing exponential leaves any sane range.
          term.rate = t.Number("rate", -100.0, 0.0, "1/s");
        } else {
          term.kind = kind == "cos" ? ReferenceTerm::Kind::kCos : ReferenceTerm::Kind::kSin;
          term.omega = t.Number("omega", 0.0, 100.0, "rad/s");
          term.phase = t.NumberOr("phase", 0.0, -100.0, 100.0, "rad");
        }
        t.Finish();
        a.terms.push_back(term);
      }
    }
    joint.Finish();
    result.push_back(std::move(a));
  }
  r.Finish();
  return ReferenceTrajectory::Analytic(std::move(result));
}

std::vector<VoltageRow> CheckSchedule(std::vector<VoltageRow> rows, const std::string& file,
                                      const std::string& field) {
  for (size_t k = 0; k < rows.size(); ++k) {
    if (rows[k].t < 0) {
      throw InputError(file, field + " row " + std::to_string(k + 1),
                       "expected t >= 0 s, got " + FormatExact(rows[k].t));
    }
    if (k > 0 && !(rows[k].t > rows[k - 1].t)) {
      throw InputError(file, field + " row " + std::to_string(k + 1),
                       "expected t to increase strictly from row to row");
    }
    for (int i = 0; i < kJoints; ++i) {
      if (std::abs(rows[k].u[i]) > kMaxAbsVoltage) {
        throw InputError(file,
                         field + " row " + std::to_string(k + 1) + " u" + std::to_string(i + 1),
                         "expected a voltage within +-1000 V");
      }
    }
  }
  return rows;
}

}  // namespace

long long Scenario::PhysicsSteps() const { return std::llround(duration / timestep); }

int Scenario::StepsPerSample() const {
  return static_cast<int>(std::llround(control_period / timestep));
}

std::filesystem::path DefaultModel(const std::filesystem::path& folder) {
  const std::filesystem::path beside = folder / "../models/eod3.xml";
  std::error_code ec;
  if (std::filesystem::is_regular_file(beside, ec)) return beside;
  return FindDataFile("models/eod3.xml").value_or(beside);
}

Scenario ParseScenario(const nlohmann::json& json, const std::string& file,
                       const std::filesystem::path& folder) {
  Scenario s;
  s.file = file;
  s.name = std::filesystem::path(file).stem().string();
  s.source = json;
  JsonObjectReader r(json, file, "");
  s.description = r.StringOr("description", "");
  if (const nlohmann::json* name = r.Optional("name")) {
    const std::string text = name->is_string() ? name->get<std::string>() : "";
    if (!IsSafeName(text)) {
      r.Fail("name", "expected " + std::string(SafeNameRule()) + ", got " +
                         (name->is_string() ? QuotedName(text) : Describe(*name)));
    }
    s.name = text;
  } else if (!IsSafeName(s.name)) {
    // Without a "name", the file's stem names the scenario's results and trace files.
    r.Fail("name", "absent, so the file's stem " + QuotedName(s.name) +
                       " would name the scenario: expected " + std::string(SafeNameRule()) +
                       "; give the scenario a \"name\" or rename the file");
  }
  s.paper = r.StringOr("paper", s.name);
  if (const nlohmann::json* model = r.Optional("model")) {
    if (!model->is_string() || model->get<std::string>().empty()) {
      r.Fail("model", "expected the path of an MJCF file, got " + Describe(*model));
    }
    s.model = folder / model->get<std::string>();
  } else {
    s.model = DefaultModel(folder);
  }
  s.duration = r.Number("duration", 1e-3, kMaxDuration, "s");
  s.timestep = r.NumberOr("timestep", 0.001, kMinTimestep, kMaxTimestep, "s");
  s.control_period = r.NumberOr("control_period", 0.01, s.timestep, kMaxControlPeriod, "s");
  const double ratio = s.control_period / s.timestep;
  if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio) {
    r.Fail("control_period", "expected a whole multiple of timestep (" + FormatExact(s.timestep) +
                                 " s), got " + FormatExact(s.control_period));
  }
  if (s.duration < s.control_period) {
    r.Fail("duration",
           "expected at least one control period (" + FormatExact(s.control_period) + " s)");
  }
  s.initial_pose_deg = ReadTriple(r.Required("initial_pose"), file, "initial_pose", -kMaxAbsAngle,
                                  kMaxAbsAngle, "deg");
  s.payload_mass = r.NumberOr("payload_mass", 0.0, 0.0, kMaxPayload, "kg");
  if (const nlohmann::json* plant = r.Optional("plant")) s.plant = ReadPlant(*plant, file);
  if (const nlohmann::json* disturbances = r.Optional("disturbances")) {
    s.plant.disturbances = ReadDisturbances(*disturbances, file, s.duration, s.timestep);
  }
  if (const nlohmann::json* attach = r.Optional("payload_attach_at")) {
    // With payload_mass 0 there is nothing to attach and the run is the payload-free one: a
    // campaign may draw the mass down to 0 and still vary when the package is grabbed.
    s.plant.payload_attach_at =
        CheckedNumber(*attach, file, "payload_attach_at", 0.0, s.duration, "s");
  }
  if (const nlohmann::json* sensors = r.Optional("sensors")) {
    s.sensors = ReadSensors(*sensors, file, s.control_period);
  }
  s.reference = ReadReference(r.Required("reference"), file, s.duration);
  if (const nlohmann::json* voltages = r.Optional("voltages")) {
    if (!voltages->is_array() || voltages->empty()) {
      r.Fail("voltages", "expected a non-empty array of [t, u1, u2, u3] rows (s, V)");
    }
    std::vector<VoltageRow> rows;
    for (size_t k = 0; k < voltages->size(); ++k) {
      const nlohmann::json& row = (*voltages)[k];
      const std::string field = "voltages[" + std::to_string(k) + "]";
      if (!row.is_array() || row.size() != 4) {
        throw InputError(file, field, "expected [t, u1, u2, u3], got " + Describe(row));
      }
      VoltageRow v;
      v.t = CheckedNumber(row[0], file, field + "[0]", 0.0, kMaxDuration, "s");
      for (int i = 0; i < kJoints; ++i) {
        v.u[i] = CheckedNumber(row[i + 1], file, field + "[" + std::to_string(i + 1) + "]",
                               -kMaxAbsVoltage, kMaxAbsVoltage, "V");
      }
      rows.push_back(v);
    }
    s.voltages = CheckSchedule(std::move(rows), file, "voltages");
  }
  if (const nlohmann::json* controllers = r.Optional("controllers")) {
    if (!controllers->is_object()) {
      r.Fail("controllers", "expected an object {\"<controller>\": {parameter overrides}}");
    }
    s.controllers = *controllers;
  }
  r.Finish();
  return s;
}

Scenario ReadScenario(const std::filesystem::path& path) {
  return ParseScenario(ReadJsonFile(path), path.string(), path.parent_path());
}

std::vector<VoltageRow> ReadVoltageCsv(const std::filesystem::path& path) {
  return ParseVoltageCsv(ReadTextFile(path), path.string());
}

std::vector<VoltageRow> ParseVoltageCsv(std::string_view text, const std::string& file) {
  const CsvTable table = CsvTable::Parse(text, file);
  const std::vector<double>& t = table.Column("t");
  const std::vector<double>* u[kJoints] = {&table.Column("u1"), &table.Column("u2"),
                                           &table.Column("u3")};
  std::vector<VoltageRow> rows(table.rows());
  for (size_t k = 0; k < rows.size(); ++k) {
    rows[k].t = t[k];
    for (int i = 0; i < kJoints; ++i) rows[k].u[i] = (*u[i])[k];
  }
  return CheckSchedule(std::move(rows), file, "t,u1,u2,u3");
}

}  // namespace eodbench
