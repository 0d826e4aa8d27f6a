// handover config-reference: every declared config key (core/config_schema.hpp) with its type,
// unit, allowed range and default, as Markdown. docs/configuration.md is this output, and the
// docs_configuration test fails when the two differ, so the reference cannot drift from the code.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "core/task.hpp"
#include "pha/model.hpp"
#include "plants/plant_factory.hpp"
#include "plants/wam_driver/simulated_wam/simulated_wam_config.hpp"
#include "plants/wam_driver/wam_driver_config.hpp"
#include "properties/campaign_config.hpp"
#include "properties/fig14_config.hpp"
#include "robot/impedance_controller.hpp"
#include "robot/wam4_model.hpp"
#include "tools/commands.hpp"

namespace handover::cli {
namespace {

struct Reference {
  std::string title;
  std::string files;
  std::vector<FieldDescription> fields;
};

void print_reference() {
  const std::vector<Reference> references = {
      {"Endpoint plant", "configs/plant_endpoint.yaml", plant_config_fields("endpoint")},
      {"Two-arm plant", "configs/plant_arm.yaml", plant_config_fields("arm")},
      {"Bullet contact plant", "configs/plant_bullet.yaml", plant_config_fields("bullet")},
      {"WAM4 arm", "configs/arm_wam1.yaml, configs/arm_wam2.yaml",
       wam4_parameters_schema().fields()},
      {"Impedance controller", "configs/impedance_controller.yaml",
       impedance_controller_config_schema().fields()},
      {"WAM driver", "configs/wam_driver.yaml, configs/wam_driver_simulated.yaml",
       wam_driver_config_schema().fields()},
      {"Simulated WAM", "configs/simulated_wam.yaml", simulated_wam_config_schema().fields()},
      {"PHA model, impedance dynamics", "the `dynamics:` block of configs/pha_model*.yaml",
       impedance_dynamics_fields()},
      {"Task executive", "the `executive:` block of configs/task*.yaml", executive_fields()},
      {"Campaign", "configs/campaigns/*.yaml (kind: handover)", campaign_config_schema().fields()},
      {"Fig. 14 campaign", "configs/campaigns/*fig14*.yaml (kind: fig14)",
       fig14_config_schema().fields()},
  };
  std::cout << "# Configuration reference\n\n"
               "Every key the config files below may hold, as the code declares it "
               "(`core/config_schema.hpp`): its type, its unit (the key's suffix), the values "
               "allowed, and the default a key left out takes. Unknown keys are errors, named with "
               "file and line. This page is the output of `handover config-reference`; the "
               "`docs_configuration` test fails when they differ. The name-keyed parts of a file "
               "(a model's modes, transitions and linear matrices, a task's outcomes and "
               "scenarios, a campaign's parameter distributions, an import mapping's columns) "
               "take their keys from the file itself and are described in docs/model.md, "
               "docs/campaigns.md and docs/hardware.md.\n";
  for (const Reference& reference : references)
    std::cout << "\n## " << reference.title << "\n\n"
              << reference.files << "\n\n"
              << markdown_table(reference.fields);
}

}  // namespace

void add_config_reference_command(CLI::App& app) {
  CLI::App* command = app.add_subcommand(
      "config-reference", "Print every config key with its type, unit, range and default");
  command->callback(print_reference);
}

}  // namespace handover::cli
