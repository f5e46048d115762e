#include "bench/metrics/trace_metrics.h"

#include <gtest/gtest.h>

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/io/csv.h"
#include "bench/io/input_error.h"
#include "bench/metrics/metrics_json.h"
#include "tests/build_paths.h"

namespace eodbench {
namespace {

TraceMetrics FromText(const std::string& text) {
  return ComputeTraceMetrics(CsvTable::Parse(text, "trace.csv"), "trace.csv");
}

std::string InputErrorMessage(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no InputError>";
}

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Columns shuffled, an unknown column `x`, control every other row.
const char kShuffled[] =
    "q3,t,x,qd1,q1,qd2,q2,qd3,u2,u1,u3,sample\n"
    "1,0,7,10,0,20,25,0,3,12,0,1\n"
    "0.5,0.5,7,10,8,20,21,0,3,12,0,0\n"
    "0.2,1,7,10,9.9,20,20.5,0,-3,-4,1,1\n"
    "0,1.5,7,10,10,20,20,0,-3,-4,1,0\n";

TEST(TraceMetricsTest, ColumnsAreFoundByNameInAnyOrder) {
  const TraceMetrics m = FromText(kShuffled);
  EXPECT_EQ(m.rows, 4u);
  EXPECT_EQ(m.t_start, 0.0);
  EXPECT_EQ(m.t_end, 1.5);
  ASSERT_EQ(m.joints.size(), 3u);

  const std::vector<double> t = {0, 0.5, 1, 1.5};
  const std::vector<std::vector<double>> qd = {{10, 10, 10, 10}, {20, 20, 20, 20}, {0, 0, 0, 0}};
  const std::vector<std::vector<double>> q = {
      {0, 8, 9.9, 10}, {25, 21, 20.5, 20}, {1, 0.5, 0.2, 0}};
  for (int j = 0; j < 3; ++j) {
    SCOPED_TRACE("joint " + std::to_string(j + 1));
    const JointTrackingMetrics expected = ComputeTrackingMetrics(j + 1, t, qd[j], q[j]);
    const JointTrackingMetrics& got = m.joints[j].tracking;
    EXPECT_EQ(got.joint, j + 1);
    EXPECT_EQ(got.rmse, expected.rmse);
    EXPECT_EQ(got.iae, expected.iae);
    EXPECT_EQ(got.settling_time, expected.settling_time);
    EXPECT_EQ(got.segments.size(), expected.segments.size());
  }
  // Joint 1 by hand: |e| = 10, 2, 0.1, 0; band 0.25 reached for good at t = 1.
  EXPECT_NEAR(m.joints[0].tracking.iae, 0.5 * (6.0 + 1.05 + 0.05), 1e-12);
  EXPECT_EQ(m.joints[0].tracking.settling_time, 1.0);

  // Control samples are the rows at t = 0 and t = 1, each held for 1 and 0.5 s.
  ASSERT_TRUE(m.control_samples.has_value());
  EXPECT_EQ(*m.control_samples, 2u);
  EXPECT_TRUE(m.control_samples_from_column);
  const JointControlMetrics& u1 = *m.joints[0].control;
  EXPECT_DOUBLE_EQ(u1.effort, 144.0 * 1.0 + 16.0 * 0.5);
  EXPECT_DOUBLE_EQ(u1.saturation_fraction, 0.5);
  EXPECT_DOUBLE_EQ(u1.chattering, 16.0 / 1.5);
  const JointControlMetrics& u2 = *m.joints[1].control;
  EXPECT_DOUBLE_EQ(u2.effort, 9.0 * 1.5);
  EXPECT_DOUBLE_EQ(u2.chattering, 6.0 / 1.5);
  EXPECT_EQ(u2.saturation_fraction, 0.0);
  EXPECT_DOUBLE_EQ(m.joints[2].control->effort, 0.5);
}

TEST(TraceMetricsTest, WithoutSampleColumnEveryRowIsAControlSample) {
  const TraceMetrics m = FromText(
      "t,qd1,qd2,qd3,q1,q2,q3,u1,u2,u3\n"
      "0,1,1,1,0,0,0,12,12,0\n"
      "0.5,1,1,1,0,0,0,12,-12,0\n"
      "1,1,1,1,0,0,0,0,-12,0\n");
  ASSERT_TRUE(m.control_samples.has_value());
  EXPECT_EQ(*m.control_samples, 3u);
  EXPECT_FALSE(m.control_samples_from_column);
  const JointControlMetrics& u1 = *m.joints[0].control;
  EXPECT_DOUBLE_EQ(u1.effort, 144.0);  // the last row is held for no time
  EXPECT_DOUBLE_EQ(u1.saturation_fraction, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(u1.chattering, 12.0);
  EXPECT_DOUBLE_EQ(m.joints[1].control->chattering, 24.0);
  EXPECT_DOUBLE_EQ(m.joints[1].control->saturation_fraction, 1.0);
}

TEST(TraceMetricsTest, WithoutVoltagesThereAreNoControlMetrics) {
  const TraceMetrics m = FromText(
      "t,qd1,qd2,qd3,q1,q2,q3,sample\n"
      "0,1,1,1,0,0,0,1\n"
      "1,1,1,1,1,1,1,0\n");
  EXPECT_FALSE(m.control_samples.has_value());
  for (const JointMetrics& joint : m.joints) EXPECT_FALSE(joint.control.has_value());
  const nlohmann::json j = m;
  EXPECT_TRUE(j.at("control_samples").is_null());
  EXPECT_TRUE(j.at("control_sample_source").is_null());
  EXPECT_TRUE(j.at("joints")[0].at("effort").is_null());
  EXPECT_DOUBLE_EQ(j.at("joints")[2].at("iae").get<double>(), 0.5);
}

TEST(TraceMetricsTest, MissingRequiredColumnIsNamed) {
  const std::string message =
      InputErrorMessage([] { FromText("t,qd1,qd2,qd3,q1,q3\n0,1,1,1,0,0\n1,1,1,1,0,0\n"); });
  EXPECT_TRUE(Contains(message, "trace.csv")) << message;
  EXPECT_TRUE(Contains(message, "'q2'")) << message;
}

TEST(TraceMetricsTest, NonNumericCellNamesLineAndColumn) {
  const std::string message = InputErrorMessage(
      [] { FromText("t,qd1,qd2,qd3,q1,q2,q3\n0,1,1,1,0,0,0\n1,1,1,1,abc,0,0\n"); });
  EXPECT_TRUE(Contains(message, "trace.csv")) << message;
  EXPECT_TRUE(Contains(message, "line 3")) << message;
  EXPECT_TRUE(Contains(message, "'q1'")) << message;
}

TEST(TraceMetricsTest, SomeButNotAllVoltagesIsAnError) {
  const std::string message = InputErrorMessage(
      [] { FromText("t,qd1,qd2,qd3,q1,q2,q3,u1,u2\n0,1,1,1,0,0,0,1,1\n1,1,1,1,0,0,0,1,1\n"); });
  EXPECT_TRUE(Contains(message, "'u3'")) << message;
}

TEST(TraceMetricsTest, BadSampleColumnIsNamed) {
  const std::string not_a_flag = InputErrorMessage([] {
    FromText(
        "t,qd1,qd2,qd3,q1,q2,q3,u1,u2,u3,sample\n"
        "0,1,1,1,0,0,0,1,1,1,1\n"
        "1,1,1,1,0,0,0,1,1,1,2\n");
  });
  EXPECT_TRUE(Contains(not_a_flag, "column 'sample', data row 2")) << not_a_flag;
  const std::string late_start = InputErrorMessage([] {
    FromText(
        "t,qd1,qd2,qd3,q1,q2,q3,u1,u2,u3,sample\n"
        "0,1,1,1,0,0,0,1,1,1,0\n"
        "1,1,1,1,0,0,0,1,1,1,1\n");
  });
  EXPECT_TRUE(Contains(late_start, "column 'sample', data row 1")) << late_start;
}

TEST(TraceMetricsTest, TimeMustIncrease) {
  const std::string message = InputErrorMessage(
      [] { FromText("t,qd1,qd2,qd3,q1,q2,q3\n0,1,1,1,0,0,0\n1,1,1,1,0,0,0\n1,1,1,1,0,0,0\n"); });
  EXPECT_TRUE(Contains(message, "trace.csv")) << message;
  EXPECT_TRUE(Contains(message, "column 't', data row 3")) << message;
}

TEST(TraceMetricsTest, OneRowIsNotARun) {
  const std::string message =
      InputErrorMessage([] { FromText("t,qd1,qd2,qd3,q1,q2,q3\n0,1,1,1,0,0,0\n"); });
  EXPECT_TRUE(Contains(message, "at least 2 data rows")) << message;
}

TEST(TraceMetricsTest, ReadsAFileAndWritesJson) {
  const std::string path =
      std::string(build_paths::SourceDir()) + "/tests/bench/data/metrics_trace.csv";
  const TraceMetrics m = ReadTraceMetrics(path);
  const nlohmann::json j = m;
  EXPECT_EQ(j.at("rows"), 4);
  EXPECT_EQ(j.at("control_samples"), 2);
  EXPECT_EQ(j.at("control_sample_source"), "sample");
  EXPECT_EQ(j.at("voltage_limit").get<double>(), 12.0);
  const nlohmann::json& q1 = j.at("joints")[0];
  EXPECT_EQ(q1.at("joint"), 1);
  // |e| = 10, 4, 0.1, 0 every 0.25 s.
  EXPECT_NEAR(q1.at("iae").get<double>(), 0.25 * (7.0 + 2.05 + 0.05), 1e-12);
  EXPECT_EQ(q1.at("settling_time").get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(q1.at("effort").get<double>(), 144.0 * 0.5 + 4.0 * 0.25);
  EXPECT_DOUBLE_EQ(q1.at("chattering").get<double>(), 10.0 / 0.75);
  // Joint 2 is on its reference throughout: its only segment is skipped.
  const nlohmann::json& q2 = j.at("joints")[1];
  EXPECT_EQ(q2.at("rmse").get<double>(), 0.0);
  EXPECT_TRUE(q2.at("settling_time").is_null());
  EXPECT_EQ(q2.at("segments")[0].at("skipped"), true);
  EXPECT_DOUBLE_EQ(j.at("joints")[2].at("effort").get<double>(), 0.75);
  EXPECT_FALSE(Contains(j.dump(), "NaN"));
}

TEST(TraceMetricsTest, MissingFileIsNamed) {
  const std::string message =
      InputErrorMessage([] { ReadTraceMetrics("/nonexistent/trace_404.csv"); });
  EXPECT_TRUE(Contains(message, "/nonexistent/trace_404.csv")) << message;
}

}  // namespace
}  // namespace eodbench
