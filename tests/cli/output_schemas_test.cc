// The JSON Schemas of docs/schemas/ against what the verbs write: every verb that writes JSON is
// run on a small case and its output validated; the committed reports are validated too; a
// mutated document fails; and docs/formats.md names every schema and every built-in law's
// signal columns, so that the page, the schemas and the code cannot drift apart unnoticed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validation_results.hpp>
#include <valijson/validator.hpp>
#include <vector>

#include "bench/catalog/control_laws.h"
#include "bench/io/json_reader.h"
#include "bench/metrics/metric_table.h"
#include "bench/runner/prepared_scenario.h"
#include "tests/bench/test_paths.h"
#include "tests/cli/cli_helpers.h"

namespace eodbench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::Eodbench;

fs::path SchemaFolder() { return testing::SourceDir() / "docs" / "schemas"; }

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The schemas of docs/schemas/, each parsed once, with the `$ref`s to common.schema.json (or any
// other file of the folder) resolved from the folder.
class Schemas {
 public:
  static const Schemas& Get() {
    static const Schemas schemas;
    return schemas;
  }
  const valijson::Schema& operator[](const std::string& file) const {
    const auto it = schemas_.find(file);
    if (it == schemas_.end()) throw std::runtime_error("no schema docs/schemas/" + file);
    return *it->second;
  }
  const std::map<std::string, std::unique_ptr<valijson::Schema>>& all() const { return schemas_; }

 private:
  Schemas() {
    for (const auto& entry : fs::directory_iterator(SchemaFolder())) {
      const std::string name = entry.path().filename().string();
      documents_[name] = std::make_unique<json>(ReadJsonFile(entry.path()));
    }
    // Documents live as long as this object: fetching one hands out the parsed file, and freeing
    // it does nothing.
    auto fetch = [this](const std::string& uri) -> const json* {
      const std::string name = uri.substr(uri.find_last_of('/') + 1);
      const auto it = documents_.find(name);
      return it == documents_.end() ? nullptr : it->second.get();
    };
    auto free = [](const json*) {};
    for (const auto& [name, document] : documents_) {
      auto schema = std::make_unique<valijson::Schema>();
      valijson::SchemaParser parser(valijson::SchemaParser::kDraft7);
      valijson::adapters::NlohmannJsonAdapter adapter(*document);
      parser.populateSchema(adapter, *schema, fetch, free);
      schemas_[name] = std::move(schema);
    }
  }
  std::map<std::string, std::unique_ptr<json>> documents_;
  std::map<std::string, std::unique_ptr<valijson::Schema>> schemas_;
};

// "" if `document` is valid against `schema_file`, else its errors, one per line, with where.
std::string Errors(const json& document, const std::string& schema_file) {
  valijson::Validator validator;
  valijson::ValidationResults results;
  valijson::adapters::NlohmannJsonAdapter target(document);
  if (validator.validate(Schemas::Get()[schema_file], target, &results)) return "";
  std::string text;
  valijson::ValidationResults::Error error;
  for (int shown = 0; shown < 12 && results.popError(error); ++shown) {
    std::string where;
    for (const std::string& part : error.context) where += part;
    text += where + ": " + error.description + "\n";
  }
  return text.empty() ? "invalid\n" : text;
}

// Expects `file` to be valid against `schema_file`.
void ExpectValid(const fs::path& file, const std::string& schema_file) {
  ASSERT_TRUE(fs::is_regular_file(file)) << file;
  EXPECT_EQ(Errors(ReadJsonFile(file), schema_file), "") << file << " against " << schema_file;
}

// Every object key anywhere in `j` that is a metric key of the metric table.
void CollectMetricKeys(const json& j, std::set<std::string>* keys) {
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) {
      if (FindMetric(key)) keys->insert(key);
      CollectMetricKeys(value, keys);
    }
  } else if (j.is_array()) {
    for (const json& v : j) CollectMetricKeys(v, keys);
  }
}

// A short scenario (ScenarioWith) written to `dir/<name>.json`; `extra` as ScenarioWith's.
std::string WriteScenario(const fs::path& dir, const std::string& name, const std::string& extra) {
  const fs::path path = dir / (name + ".json");
  std::ofstream(path) << testing::ScenarioWith("\"name\": \"" + name + "\"" +
                                               (extra.empty() ? "" : ", " + extra));
  return path.string();
}

class OutputSchemas : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::ScratchFolder("output_schemas"); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST(OutputSchemasFolder, EverySchemaIsDraft07AndTheFormatsPageNamesIt) {
  const std::string page = ReadText(testing::SourceDir() / "docs" / "formats.md");
  size_t count = 0;
  for (const auto& [name, schema] : Schemas::Get().all()) {
    ++count;
    EXPECT_TRUE(name.ends_with(".schema.json")) << name;
    EXPECT_EQ(ReadJsonFile(SchemaFolder() / name)["$schema"],
              "http://json-schema.org/draft-07/schema#")
        << name;
    EXPECT_NE(page.find("(schemas/" + name + ")"), std::string::npos)
        << name << " is not linked from docs/formats.md";
  }
  EXPECT_EQ(count, 12u);  // common + 11 formats: a new schema is a new line of the page
}

// C1: each signal column of every built-in law, `<law>.<name><i>[<unit>]`, on the formats page.
TEST(OutputSchemasFolder, TheFormatsPageListsEveryBuiltInLawsSignalColumns) {
  const std::string page = ReadText(testing::SourceDir() / "docs" / "formats.md");
  const PreparedScenario prepared = PrepareScenario(testing::ScenarioPath("exp2"));
  for (const std::string& law : ClosedLoopLawNames()) {
    const LawEntry* entry = FindInCatalog(law);
    ASSERT_NE(entry, nullptr);
    const auto controller = entry->law.make(entry->law.defaults(), prepared.Context());
    for (const SignalInfo& s : controller->Signals()) {
      const std::string group = s.name.substr(0, s.name.size() - 1);  // without the joint
      const std::string column = "`" + law + "." + group + "<i>[" + s.unit + "]`";
      EXPECT_NE(page.find(column), std::string::npos) << column << " is not in docs/formats.md";
    }
  }
}

// `run --out` and `metrics --trace` on a short run.
TEST_F(OutputSchemas, ARunsJsonAndTheMetricsOfItsTraceValidate) {
  const std::string scenario = WriteScenario(dir_, "short", "");
  const testing::Outcome r =
      Eodbench("run --scenario " + scenario + " --controller abftsmc --out " +
               (dir_ / "out").string() + " --trace " + (dir_ / "trace.csv").string());
  ASSERT_EQ(r.code, 0) << r.output;
  ExpectValid(dir_ / "out" / "short-abftsmc.json", "run.schema.json");
  const testing::Outcome m = Eodbench("metrics --trace " + (dir_ / "trace.csv").string() + " > " +
                                      (dir_ / "metrics.json").string());
  ASSERT_EQ(m.code, 0) << m.output;
  ExpectValid(dir_ / "metrics.json", "trace-metrics.schema.json");
}

// `tables` on two short scenarios, one with a torque pulse, then `thresholds` on its results;
// and C2: the top-level "metrics" gives a unit for exactly the metric keys in the file.
TEST_F(OutputSchemas, TablesTimingAndThresholdsValidateAndTheMetricsMapIsExact) {
  const std::string plain = WriteScenario(dir_, "plain", "");
  const std::string knock = WriteScenario(
      dir_, "knock",
      "\"disturbances\": [{\"joint\": 2, \"t\": 0.6, \"duration\": 0.1, \"torque_nm\": 5}]");
  const fs::path out = dir_ / "out";
  testing::Outcome r = Eodbench("tables --controllers pid rcsmc --scenarios " + plain + " " +
                                knock + " --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  ExpectValid(out / "tables.json", "tables.schema.json");
  ExpectValid(out / "timing.json", "timing.schema.json");

  const json tables = ReadJsonFile(out / "tables.json");
  std::set<std::string> present;
  for (const auto& [key, value] : tables.items()) {
    if (key != "metrics") CollectMetricKeys(value, &present);
  }
  std::set<std::string> mapped;
  for (const auto& [key, unit] : tables["metrics"].items()) {
    mapped.insert(key);
    EXPECT_EQ(unit["unit"], std::string(MetricInfoOf(*FindMetric(key)).unit)) << key;
  }
  EXPECT_EQ(mapped, present);
  EXPECT_TRUE(mapped.count("peak_deviation") && mapped.count("tool_limit_cycle"));
  EXPECT_EQ(tables["metrics"]["iae"]["unit"], "deg·s");

  r = Eodbench("thresholds --results " + (out / "tables.json").string() + " --out " +
               (dir_ / "thresholds.json").string());
  ASSERT_EQ(r.code, 0) << r.output;
  ExpectValid(dir_ / "thresholds.json", "thresholds.schema.json");
  r = Eodbench("check --thresholds " + (dir_ / "thresholds.json").string() + " --results " +
               (out / "tables.json").string());
  EXPECT_EQ(r.code, 0) << r.output;
}

// A shard of a tiny campaign (complete.json, campaign.json), its merge (summary.json) and
// `compare --json` of the folder; C2 for summary.json.
TEST_F(OutputSchemas, ACampaignFolderAndItsComparisonValidate) {
  WriteScenario(dir_, "step", "");
  std::ofstream(dir_ / "tiny.json") << R"({
    "scenarios": ["step.json"], "controllers": ["pid", "rcsmc"], "samples": 3, "seed": 5,
    "vary": {"/payload_mass": {"uniform": [0, 5]}}})";
  const fs::path out = dir_ / "out";
  testing::Outcome r = Eodbench("sweep --campaign " + (dir_ / "tiny.json").string() + " --out " +
                                out.string() + " --shard 0/1");
  ASSERT_EQ(r.code, 0) << r.output;
  ExpectValid(out / "shards" / "0-of-1" / "complete.json", "shard-complete.schema.json");
  ExpectValid(out / "campaign.json", "campaign-meta.schema.json");
  r = Eodbench("merge --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  ExpectValid(out / "summary.json", "summary.schema.json");

  const json summary = ReadJsonFile(out / "summary.json");
  std::set<std::string> present;  // the base keys of the cells' columns and the paired metrics
  for (const json& cell : summary["cells"]) {
    for (const auto& [column, value] : cell["metrics"].items()) {
      present.insert(FindMetric(column) ? column : column.substr(0, column.size() - 3));
    }
  }
  for (const json& pair : summary["pairs"]) {
    for (const json& block : pair["paired"]) present.insert(block["metric"].get<std::string>());
  }
  present.insert(summary["campaign"]["score"].get<std::string>());
  std::set<std::string> mapped;
  for (const auto& [key, unit] : summary["metrics"].items()) mapped.insert(key);
  EXPECT_EQ(mapped, present);

  r = Eodbench("compare " + out.string() + " --json " + (dir_ / "compare.json").string());
  ASSERT_EQ(r.code, 0) << r.output;
  ExpectValid(dir_ / "compare.json", "compare.schema.json");
}

// A tiny sensitivity study (2 effects x 2 ends + the baseline, 2 controllers, 2 scenarios).
TEST_F(OutputSchemas, ATinySensitivityStudyValidates) {
  const std::string step = WriteScenario(dir_, "step", "");
  const std::string hold =
      WriteScenario(dir_, "hold", "\"initial_pose\": [100, 130, 100], \"payload_mass\": 10");
  const testing::Outcome r = Eodbench(
      "sensitivity --controllers pid,rcsmc --effects deadband_v,latency_samples "
      "--paper-scenarios " +
      step + " --precision-scenarios " + hold + " --out " + (dir_ / "out").string());
  ASSERT_EQ(r.code, 0) << r.output;
  ExpectValid(dir_ / "out" / "sensitivity.json", "sensitivity.schema.json");
}

// The smallest identification that still searches, on the real-arm scenarios cut to 2 s.
TEST_F(OutputSchemas, AShortIdentificationValidates) {
  const fs::path scenarios = dir_ / "real-arm";
  fs::create_directories(scenarios);
  for (const char* e : {"exp1.json", "exp2.json", "exp3.json"}) {
    json scenario = ReadJsonFile(testing::SourceDir() / "scenarios" / "real-arm" / e);
    const double scale = 2.0 / scenario["duration"].get<double>();
    if (scenario["reference"]["type"] == "steps") {
      for (json& step : scenario["reference"]["table"]) step["t"] = step["t"].get<double>() * scale;
    }
    scenario["duration"] = 2.0;
    scenario["model"] = (testing::SourceDir() / "models" / "eod3.xml").string();
    std::ofstream(scenarios / e) << scenario.dump(2);
  }
  std::ofstream(dir_ / "bounds.json") << R"({"latency_samples": [1]})";
  const testing::Outcome r =
      Eodbench("identify --fit-only --scenarios " + scenarios.string() + " --paper " +
               (testing::SourceDir() / "reports" / "paper.json").string() + " --bounds " +
               (dir_ / "bounds.json").string() + " --out " + (dir_ / "out").string() +
               " --starts 1 --budget 1 --finalists 0 --profile-points 2 --profile-budget 0 "
               "--refine 0");
  ASSERT_EQ(r.code, 0) << r.output;
  ExpectValid(dir_ / "out" / "identification.json", "identification.schema.json");
}

// The committed reports (scripts/reproduce.sh regenerates them; CI checks they are what the code
// writes): every one of them is valid too.
TEST(OutputSchemasReports, TheCommittedReportsValidate) {
  const fs::path reports = testing::SourceDir() / "reports";
  ExpectValid(reports / "identification.json", "identification.schema.json");
  ExpectValid(reports / "sensitivity.json", "sensitivity.schema.json");
  ExpectValid(reports / "thresholds.json", "thresholds.schema.json");
  ExpectValid(reports / "tables.json", "tables.schema.json");
}

// The schemas can fail: a required key missing, a wrong type, an unknown key where the key set is
// fixed, a metric that is not one, and a null where a number must be.
TEST_F(OutputSchemas, AMutatedDocumentFailsNamingWhere) {
  const std::string scenario = WriteScenario(dir_, "short", "");
  const testing::Outcome r =
      Eodbench("run --scenario " + scenario + " --controller pid --out " + (dir_ / "out").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const json run = ReadJsonFile(dir_ / "out" / "short-pid.json");
  ASSERT_EQ(Errors(run, "run.schema.json"), "");
  const std::vector<std::pair<std::string, json>> mutations = {
      {"/scenario", 3},
      {"/status", "finished"},
      {"/metrics/joints/0/rmse", nullptr},
      {"/metrics/joints/0/rmse", "0.1"},
      {"/metrics/joints/1/speed", 1.0},
      {"/metrics/tool/tool_rmse", -1.0},
      {"/timing/wall_time_s", nullptr},
      {"/provenance/build/git", 7},
      {"/provenance/files/0/sha256", "not a digest"},
      {"/parameters/kp", json::array({1, 2})},
  };
  for (const auto& [pointer, value] : mutations) {
    json bad = run;
    bad[json::json_pointer(pointer)] = value;
    EXPECT_NE(Errors(bad, "run.schema.json"), "") << pointer << " = " << value;
  }
  for (const char* key : {"status", "metrics", "provenance"}) {
    json bad = run;
    bad.erase(key);
    EXPECT_NE(Errors(bad, "run.schema.json"), "") << "without " << key;
  }
  json bad = run;
  bad["metrics"]["joints"].erase(2);  // two joints
  EXPECT_NE(Errors(bad, "run.schema.json"), "");
  // ok with a failure, and diverged with metrics, are each refused.
  bad = run;
  bad["failure"] = {{"time", 1.0}, {"reason", "x"}};
  EXPECT_NE(Errors(bad, "run.schema.json"), "");
  bad = run;
  bad["status"] = "diverged";
  EXPECT_NE(Errors(bad, "run.schema.json"), "");
  bad["failure"] = {{"time", 1.0}, {"reason", "x"}};
  bad["metrics"] = nullptr;
  EXPECT_EQ(Errors(bad, "run.schema.json"), "");  // what a diverged run looks like

  const json sensitivity = ReadJsonFile(testing::SourceDir() / "reports" / "sensitivity.json");
  json no_findings = sensitivity;
  no_findings.erase("findings");
  const std::string why = Errors(no_findings, "sensitivity.schema.json");
  EXPECT_NE(why.find("findings"), std::string::npos) << why;
  json unknown_metric = sensitivity;
  unknown_metric["design"]["metrics"]["paper"][0] = "speed";
  EXPECT_NE(Errors(unknown_metric, "sensitivity.schema.json"), "");
  json identification = ReadJsonFile(testing::SourceDir() / "reports" / "identification.json");
  identification["fit"]["values"]["latency_samples"] = 1.5;
  EXPECT_NE(Errors(identification, "identification.schema.json"), "");
}

}  // namespace
}  // namespace eodbench
