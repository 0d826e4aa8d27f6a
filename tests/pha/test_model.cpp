#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "core/error.hpp"
#include "core/text_file.hpp"
#include "pha/model.hpp"

namespace handover {
namespace {

const std::string kModelFile = std::string(HANDOVER_CONFIG_DIR) + "/pha_model.yaml";

TEST(PhaModel, ShippedModelIsEqs4To6AndTable1) {
  const PhaModel model = PhaModel::load(kModelFile, 1.175);
  ASSERT_EQ(model.mode_count(), 3);
  // Mode both, z axis: ẍ = [−m g + K_P2 (x_d2 − x) − K_D2 ẋ + K_P1 (x_d1 − x) − K_D1 ẋ] /
  // (m1+m2+m).
  const ModeDynamics& both = model.dynamics[2];
  const double mass = 3.0 + 3.0 + 1.175;
  EXPECT_DOUBLE_EQ(both.A(5, 2), -1000.0 / mass);
  EXPECT_DOUBLE_EQ(both.A(5, 5), -100.0 / mass);
  EXPECT_DOUBLE_EQ(both.B(5, 2), 500.0 / mass);  // x_d1 (the erratum: not x_d2 twice)
  EXPECT_DOUBLE_EQ(both.B(5, 5), 500.0 / mass);
  EXPECT_DOUBLE_EQ(both.c(5), -1.175 * 9.81 / mass);
  EXPECT_DOUBLE_EQ(model.dynamics[0].c(5), 0.0);
  EXPECT_DOUBLE_EQ(model.transitions[model.command_index("WAM1-OPEN")](2, 0), 0.1);
  EXPECT_DOUBLE_EQ(model.transitions[model.command_index("WAM2-CLOSE")](0, 0), 0.8);
}

std::string error_for(const std::string& edit_from, const std::string& edit_to) {
  const std::string edited = std::regex_replace(read_text_file(kModelFile), std::regex(edit_from),
                                                edit_to, std::regex_constants::format_first_only);
  try {
    PhaModel::read(ConfigMap::load_text(edited, "model.yaml"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(PhaModel, RejectsBadFilesNamingTheField) {
  EXPECT_EQ(error_for(R"(both: \[0\.1, 0\.1, 0\.8\])", "both: [0.1, 0.2, 0.8]"),
            "model.yaml:31: field 'transitions.WAM1-OPEN.both': transition probabilities must "
            "sum to 1, they sum to 1.100000");
  EXPECT_EQ(error_for("WAM1-CLOSE: \\{", "WAM1-SHUT: {"),
            "model.yaml:32: field 'transitions.WAM1-SHUT': unknown command 'WAM1-SHUT'; known: "
            "WAM1-OPEN, WAM1-CLOSE, WAM2-OPEN, WAM2-CLOSE");
  EXPECT_EQ(error_for("\\{empty: 1\\.0\\}", "{full: 1.0}"),
            "model.yaml:37: field 'initial_mode_probabilities.full': unknown mode 'full'; known: "
            "empty, WAM2, both");
  EXPECT_EQ(error_for("position_sigma_m: 0\\.006", "position_sigma_m: -0.006"),
            "model.yaml:23: field 'dynamics.observation_noise.position_sigma_m': value -0.006 "
            "outside the allowed range (0, inf)");
}

// A force disturbance density q_F (N²·s) reaches each mode's velocity states as q_F / M², M the
// mass that mode moves: 3 kg empty, 3 + 1.175 kg holding, 3 + 3 + 1.175 kg when both hold.
TEST(PhaModel, AForceDensityBecomesEachModesAccelerationDensity) {
  const std::string text = std::regex_replace(
      read_text_file(kModelFile), std::regex(R"(process_acceleration_density_m2_per_s3: [0-9.]+)"),
      "process_force_density_N2_s: 0.9");
  const PhaModel model = PhaModel::read(ConfigMap::load_text(text, "model.yaml"), 1.175);
  const double masses[] = {3.0, 3.0 + 1.175, 3.0 + 3.0 + 1.175};
  for (int mode = 0; mode < 3; ++mode)
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_DOUBLE_EQ(model.process_noise_density[mode](3 + axis, 3 + axis),
                       0.9 / (masses[mode] * masses[mode]))
          << model.modes[mode] << " axis " << axis;
      EXPECT_EQ(model.process_noise_density[mode](axis, axis), 0.0);  // positions: none
    }
  EXPECT_NE(error_for("process_acceleration_density_m2_per_s3",
                      "process_force_density_N2_s: 0.9\n  process_acceleration_density_m2_per_s3")
                .find("give exactly one of process_acceleration_density_m2_per_s3"),
            std::string::npos);
  EXPECT_NE(
      error_for("process_acceleration_density_m2_per_s3: [0-9.]+", "").find("give exactly one of"),
      std::string::npos);
}

// Seven independent states are one block more than the estimators store: the model file is
// told at read, with its name and key, not later by the discretisation without either.
TEST(PhaModel, RejectsMoreBlocksThanTheEstimatorsSupportAtRead) {
  auto list = [](const std::string& prefix) {
    std::string names;
    for (int i = 0; i < 7; ++i) names += (i ? ", " : "") + prefix + std::to_string(i);
    return "[" + names + "]";
  };
  auto identity = [](double value) {
    std::string rows;
    for (int i = 0; i < 7; ++i) {
      std::string row;
      for (int j = 0; j < 7; ++j) row += (j ? ", " : "") + std::string(i == j ? "V" : "0");
      rows += (i ? ", " : "") + ("[" + row + "]");
    }
    return std::regex_replace("[" + rows + "]", std::regex("V"), std::to_string(value));
  };
  const std::string text =
      "step_s: 0.1\nmodes: [only]\ndynamics:\n  type: linear\n  states: " + list("s") +
      "\n  observations: " + list("o") + "\n  modes:\n    only: {A: " + identity(-1.0) +
      "}\n  C: " + identity(1.0) + "\n  process_noise_density: " + identity(0.01) +
      "\n  observation_noise: " + identity(1.0) +
      "\n  initial_state_mean: [0, 0, 0, 0, 0, 0, 0]\n"
      "  initial_state_covariance: " +
      identity(1.0) + "\ntransitions: {}\ninitial_mode_probabilities: {only: 1.0}\n";
  try {
    PhaModel::read(ConfigMap::load_text(text, "seven.yaml"));
    FAIL() << "accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), "seven.yaml");
    EXPECT_EQ(error.field(), "dynamics");
    EXPECT_NE(std::string(error.what()).find("7 independent blocks; at most 6"), std::string::npos)
        << error.what();
  }
}

const std::string kLinear = R"(
step_s: 0.5
modes: [slow, fast]
commands: [go]
dynamics:
  type: linear
  states: [x]
  inputs: [xd2_x]
  observations: [pos_x]
  modes:
    slow: {A: [[-1]], B: [[1]]}
    fast: {A: [[-5]], B: [[5]], c: [0.1]}
  C: [[1]]
  process_noise_density: [[0.01]]
  observation_noise: [[COV]]
  initial_state_mean: [0]
  initial_state_covariance: [[1]]
transitions:
  go: {slow: [0, 1]}
  no_command: {slow: [0.9, 0.1], fast: [0.2, 0.8]}
initial_mode_probabilities: {slow: 0.5, fast: 0.5}
)";

TEST(PhaModel, LinearModelsWithTheirOwnDynamicsLoad) {
  const std::string text = std::regex_replace(kLinear, std::regex("COV"), "0.04");
  const PhaModel model = PhaModel::read(ConfigMap::load_text(text, "linear.yaml"));
  EXPECT_EQ(model.dynamics[1].c[0], 0.1);
  EXPECT_EQ(model.no_command_transition(1, 0), 0.2);
  EXPECT_EQ(model.transitions[0](0, 1), 1.0);
}

TEST(PhaModel, RejectsNonPositiveDefiniteCovariance) {
  const std::string text = std::regex_replace(kLinear, std::regex("COV"), "-1");
  try {
    PhaModel::read(ConfigMap::load_text(text, "linear.yaml"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(
        std::string(e.what()).find("observation_noise': covariance must be positive definite"),
        std::string::npos)
        << e.what();
  }
}

// Inputs the fuzzers (tests/fuzz) crashed on, each now an InputError naming file and line.
TEST(PhaModel, FuzzCrashersAreRejectedAsInputErrors) {
  for (const char* name : {"model_list_as_key.yaml"}) {
    const std::string path = std::string(HANDOVER_TEST_DATA_DIR) + "/crashers/" + name;
    EXPECT_THROW(PhaModel::read(ConfigMap::load_file(path)), InputError) << name;
  }
}

}  // namespace
}  // namespace handover
