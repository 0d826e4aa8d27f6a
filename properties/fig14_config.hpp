#pragma once
// A Fig. 14 campaign file (kind: fig14): the plant, task and model (the endpoint plant and the
// shipped files by default), the cells and trials per cell, the estimator. Paths in it are
// relative to the file.
//
//   kind: fig14
//   name: fig14
//   seed: 1
//   plant: endpoint          # plant_config, task, model: optional
//   scenarios: [transfer, missed, stuck]
//   masses_kg: [0.550, 1.175, 2.050]
//   trials: 1000             # per cell
//   estimator: kbest
//   k: 20
//   requirements:            # optional, on the mean MAP error (properties/fig14.hpp)
//     map_error_percent: {at_most: 5.0}
#include <string>
#include <vector>

#include "core/config.hpp"
#include "plants/plant_factory.hpp"
#include "properties/fig14.hpp"

namespace handover {

struct Fig14Config {
  std::string file;
  std::string name;
  std::string plant = "endpoint";
  std::string plant_config;  // empty: the shipped one
  std::string task;
  std::string model;
  PlantChoice built_plant;  // the plant, built from plant and plant_config when loading
  Fig14Options options;
  std::vector<Requirement> requirements;  // in file order
  std::string text;                       // the file's bytes, for the fingerprint

  static Fig14Config load(const std::string& path);
  // The campaign runner's fingerprint: the name, the seed and the file's bytes but for the
  // requirements, which judge the trials without changing them.
  std::string fingerprint() const;
};

const ConfigSchema<Fig14Config>& fig14_config_schema();

// Whether `root` is a Fig. 14 campaign file (kind: fig14).
bool is_fig14_config(const ConfigMap& root);

}  // namespace handover
