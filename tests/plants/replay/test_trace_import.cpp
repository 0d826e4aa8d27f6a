#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/csv.hpp"
#include "core/error.hpp"
#include "plants/endpoint/endpoint_plant.hpp"
#include "plants/replay/trace_import.hpp"
#include "support/kdl_arm.hpp"
#include "support/libbarrett_log.hpp"
#include "support/temp_dir.hpp"

namespace handover {
namespace {

const std::string kConfigDir = HANDOVER_CONFIG_DIR;

Trace original() {
  Trace trace;
  for (int k = 0; k <= 50; ++k) {
    TraceSample s;
    s.time_s = 0.1 * k;
    s.position_m = {0.5 + 0.01 * std::sin(k), -0.02 * k, 0.4};
    s.velocity_m_per_s = {0.1 * std::cos(k), -0.2, 0.003 * k};
    s.setpoint1_m = {0.5, 0.0, 0.4 + 0.001 * k};
    s.setpoint2_m = {0.51, 0.01, 0.41};
    if (k >= 10 && k < 20) s.command = HandCommand::WAM2_CLOSE;
    s.mode = k < 15 ? GraspMode::empty : GraspMode::both;
    trace.samples.push_back(s);
  }
  return trace;
}

// The trace as a lab logger might write it: other names, other order, mm and ms, a clock that
// does not start at zero.
std::string logged_csv(const Trace& trace) {
  std::string text = "truth,stamp_ms,cmd";
  for (const char* prefix : {"x", "v", "a", "b"})
    for (const char* axis : {"X", "Y", "Z"}) text += std::string(",") + prefix + axis;
  text += '\n';
  for (const TraceSample& s : trace.samples) {
    text += std::string(to_string(*s.mode)) + "," + format_number(1000.0 * s.time_s + 250000.0) +
            "," + (s.command ? std::string(to_string(*s.command)) : "");
    for (const Vec3* v : {&s.position_m, &s.velocity_m_per_s, &s.setpoint1_m, &s.setpoint2_m})
      for (int i = 0; i < 3; ++i) text += "," + format_number(1000.0 * (*v)[i]);
    text += '\n';
  }
  return text;
}

const char* kLoggedMapping = R"(source: {header: true}
time: {column: stamp_ms, scale: 0.001, start_at_zero: true}
columns:
  pos_x: {column: xX, scale: 0.001}
  pos_y: {column: xY, scale: 0.001}
  pos_z: {column: 6, scale: 0.001}  # by index: xZ
  vel_x: {column: vX, scale: 0.001}
  vel_y: {column: vY, scale: 0.001}
  vel_z: {column: vZ, scale: 0.001}
  xd1_x: {column: aX, scale: 0.001}
  xd1_y: {column: aY, scale: 0.001}
  xd1_z: {column: aZ, scale: 0.001}
  xd2_x: {column: bX, scale: 0.001}
  xd2_y: {column: bY, scale: 0.001}
  xd2_z: {column: bZ, scale: 0.001}
  command: {column: cmd}
  mode: {column: truth}
)";

void expect_same(const Trace& a, const Trace& b, double tolerance) {
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (size_t k = 0; k < a.samples.size(); ++k) {
    const TraceSample &x = a.samples[k], &y = b.samples[k];
    EXPECT_NEAR(x.time_s, y.time_s, tolerance);
    EXPECT_LT((x.position_m - y.position_m).lpNorm<Eigen::Infinity>(), tolerance) << "row " << k;
    EXPECT_LT((x.velocity_m_per_s - y.velocity_m_per_s).lpNorm<Eigen::Infinity>(), tolerance);
    EXPECT_LT((x.setpoint1_m - y.setpoint1_m).lpNorm<Eigen::Infinity>(), tolerance);
    EXPECT_LT((x.setpoint2_m - y.setpoint2_m).lpNorm<Eigen::Infinity>(), tolerance);
    EXPECT_EQ(x.command, y.command) << "row " << k;
    EXPECT_EQ(x.mode, y.mode) << "row " << k;
  }
}

TEST(TraceImport, RenamedAndScaledColumnsGiveBackTheOriginal) {
  testing::TempDir dir;
  const std::string source = dir.write("logged.csv", logged_csv(original()));
  const ImportMapping mapping =
      ImportMapping::read(ConfigMap::load_text(kLoggedMapping, "map.yaml"));
  expect_same(import_trace(mapping, source), original(), 1e-6);
}

TEST(TraceImport, ResamplesAndDifferencesPositionsWithoutVelocities) {
  testing::TempDir dir;
  const std::string source =
      dir.write("raw.csv", "3,0\n3.05,0.005\n3.1,0.01\n3.15,0.015\n3.2,0.02\n");
  const ImportMapping mapping = ImportMapping::read(
      ConfigMap::load_text("source: {header: false}\ntime: {column: 1}\nresample_period_s: 0.1\n"
                           "columns: {pos_x: {column: 2}, pos_y: {column: 2, scale: 2}, pos_z: "
                           "{column: 2, offset: 0.4},\n"
                           "  xd1_x: {column: 2}, xd1_y: {column: 2}, xd1_z: {column: 2},\n"
                           "  xd2_x: {column: 2}, xd2_y: {column: 2}, xd2_z: {column: 2}}\n",
                           "map.yaml"));
  const Trace trace = import_trace(mapping, source);
  ASSERT_EQ(trace.samples.size(), 3u);
  EXPECT_NEAR(trace.samples[1].time_s, 0.1, 1e-12);
  EXPECT_NEAR(trace.samples[1].position_m.x(), 0.01, 1e-12);
  EXPECT_NEAR(trace.samples[1].position_m.y(), 0.02, 1e-12);
  EXPECT_NEAR(trace.samples[1].position_m.z(), 0.41, 1e-12);
  EXPECT_NEAR(trace.samples[1].velocity_m_per_s.x(), 0.1, 1e-9);  // central differences
  EXPECT_NEAR(trace.samples[2].velocity_m_per_s.y(), 0.2, 1e-9);  // one-sided at the end
}

// The error a mapping gives, as "file:line:field".
std::string mapping_error(const std::string& yaml,
                          const std::string& source_text = "1,2,3\n2,3,4\n") {
  testing::TempDir dir;
  const std::string source = dir.write("raw.csv", source_text);
  try {
    const ImportMapping mapping = ImportMapping::read(ConfigMap::load_text(yaml, "map.yaml"));
    import_trace(mapping, source);
  } catch (const InputError& e) {
    return std::filesystem::path(e.file()).filename().string() + ":" + std::to_string(e.line()) +
           ":" + e.field();
  }
  return "no error";
}

TEST(TraceImport, BadMappingsNameFileLineAndField) {
  const std::string head = "source: {header: false}\ntime: {column: 1}\n";
  const std::string xd =
      "  xd1_x: {column: 1}\n  xd1_y: {column: 1}\n  xd1_z: {column: 1}\n"
      "  xd2_x: {column: 1}\n  xd2_y: {column: 1}\n  xd2_z: {column: 1}\n";
  EXPECT_EQ(mapping_error(head + "columns:\n  pos_q: {column: 2}\n"), "map.yaml:4:columns.pos_q");
  EXPECT_EQ(mapping_error(head + "columns:\n  pos_x: {column: 2}\n"), "map.yaml:4:columns.pos_x");
  EXPECT_EQ(
      mapping_error(head +
                    "columns:\n  pos_x: {column: 9}\n  pos_y: {column: 2}\n  pos_z: {column: 2}\n" +
                    xd),
      "map.yaml:4:columns.pos_x.column");
  EXPECT_EQ(
      mapping_error(head +
                    "columns:\n  pos_x: {column: x}\n  pos_y: {column: 2}\n  pos_z: {column: 2}\n" +
                    xd),
      "map.yaml:4:columns.pos_x.column");
  EXPECT_EQ(mapping_error(head + "columns:\n  pos_x: {column: 2, scale: 0}\n"),
            "map.yaml:4:columns.pos_x.scale");
  EXPECT_EQ(mapping_error(head + "columns:\n  pos_x: {column: 2, unit: mm}\n"),
            "map.yaml:4:columns.pos_x.unit");
  EXPECT_EQ(
      mapping_error(head +
                    "columns:\n  pos_x: {column: 2}\n  pos_y: {column: 2}\n  pos_z: {column: 2}\n"),
      "map.yaml:0:columns.xd1_x");  // no set points and no task
  EXPECT_EQ(
      mapping_error(head +
                    "columns:\n  pos_x: {column: 2}\n  pos_y: {column: 2}\n  pos_z: {column: 2}\n" +
                    "joint_angles: {columns: [1, 2, 3, 1], arm: a.yaml}\n"),
      "map.yaml:7:joint_angles.columns");
  EXPECT_EQ(mapping_error(head + "joint_angles: {columns: [1, 2, 3], arm: a.yaml}\n"),
            "map.yaml:3:joint_angles.columns");
  // The source's own errors name the source.
  const std::string full =
      head + "columns:\n  pos_x: {column: 2}\n  pos_y: {column: 2}\n  pos_z: {column: 2}\n" + xd;
  EXPECT_EQ(mapping_error(full, "1,2,3\n2,x,4\n"), "raw.csv:2:column 2");
  EXPECT_EQ(mapping_error(full, "1,2,3\n0.5,3,4\n"), "raw.csv:2:time");  // time goes back
}

Trace simulated_transfer(const Task& task) {
  const EndpointPlant plant(EndpointPlantConfig::load(kConfigDir + "/plant_endpoint.yaml"));
  return simulate(plant, task, {2.05, 3, 0},
                  0.1);  // seed 3: another trial than the README's seed 7
}

// A libbarrett log's rows as numbers (no header, comma-separated).
std::vector<std::vector<double>> read_log(const std::string& path) {
  std::vector<std::vector<double>> rows;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    std::vector<double>& row = rows.emplace_back();
    std::istringstream fields(line);
    for (std::string field; std::getline(fields, field, ',');) row.push_back(std::stod(field));
  }
  return rows;
}

// docs/examples/wam4_log.csv is this run written as WAM2's libbarrett log; set
// HANDOVER_WRITE_EXAMPLE=1 to write it anew. The shipped mapping gives the run back. The log is
// written with the project's inverse kinematics and read with its forward kinematics, so a
// wrong link would cancel out: orocos-kdl's own solvers check that the logged joints put the
// tool where the run was, at the run's speed.
TEST(TraceImport, TheLibbarrettExampleGivesBackTheSimulatedRun) {
  testing::TempDir dir;
  const Task task = TaskConfig::load(kConfigDir + "/task.yaml").task("transfer");
  const Trace run = simulated_transfer(task);
  const ArmModel arm(load_wam4_parameters(kConfigDir + "/arm_wam2.yaml"));
  const std::string example = kConfigDir + "/../docs/examples/wam4_log.csv";
  const bool regenerate = std::getenv("HANDOVER_WRITE_EXAMPLE") != nullptr;
  const std::string log = regenerate ? example : dir.file("wam4_log.csv");
  testing::write_libbarrett_log(run, task, arm, 12.5, log);

  testing::KdlArm kdl(arm.parameters());
  const std::vector<std::vector<double>> rows = read_log(log);
  ASSERT_EQ(rows.size(), run.samples.size());
  for (size_t k = 0; k < rows.size(); ++k) {
    ASSERT_EQ(rows[k].size(), 20u);
    const JointVector q(rows[k][1], rows[k][2], rows[k][3], rows[k][4]);
    const JointVector rates(rows[k][5], rows[k][6], rows[k][7], rows[k][8]);
    const TraceSample& truth = run.samples[k];
    EXPECT_LT((kdl.tool_pose(q).translation() - truth.position_m).norm(), 2e-5)
        << "at " << truth.time_s << " s";
    EXPECT_LT((kdl.position_jacobian(q) * rates - truth.velocity_m_per_s).norm(), 2e-4)
        << "at " << truth.time_s << " s";
  }

  const ImportMapping mapping = ImportMapping::load(kConfigDir + "/import/libbarrett_wam4.yaml");
  const Trace imported = import_trace(mapping, log, &task.plan);
  ASSERT_EQ(imported.samples.size(), run.samples.size());
  EXPECT_EQ(imported.extra_columns.size(), 4u);
  for (size_t k = 0; k < run.samples.size(); ++k) {
    const TraceSample &a = imported.samples[k], &b = run.samples[k];
    EXPECT_NEAR(a.time_s, b.time_s, 1e-9);
    EXPECT_LT((a.position_m - b.position_m).norm(), 2e-5) << "at " << b.time_s << " s";  // 6 digits
    EXPECT_LT((a.velocity_m_per_s - b.velocity_m_per_s).norm(), 2e-4) << "at " << b.time_s << " s";
    EXPECT_EQ(a.setpoint1_m, b.setpoint1_m);
    EXPECT_EQ(a.setpoint2_m, b.setpoint2_m);
    EXPECT_EQ(a.command, b.command);
    EXPECT_FALSE(a.mode);  // a log knows no true mode
  }
  std::ifstream shipped(example), generated(log);
  const std::string shipped_text((std::istreambuf_iterator<char>(shipped)), {});
  const std::string generated_text((std::istreambuf_iterator<char>(generated)), {});
  EXPECT_EQ(shipped_text, generated_text) << "docs/examples/wam4_log.csv is stale";
}

}  // namespace
}  // namespace handover
