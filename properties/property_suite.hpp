#pragma once
// A named list of STL properties, loaded and checked from YAML, and checked on one run.
//
//   name: estimator
//   description: ...
//   properties:
//     - name: map_settles_to_both
//       formula: always[1.5,60] (historically[0,1.5] (mode == both) implies map_mode == both)
//       description: ...
//       needs: [true_mode]        # optional: true_mode, estimates
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "stl/formula.hpp"
#include "stl/signals.hpp"

namespace handover {

// What a property can require of a run beyond the signals its formula names.
enum class PropertyNeed {
  true_mode,  // the trace's `mode` is known at every sample (simulated, not hardware)
  estimates,  // an est.csv was given (`map_mode` is a signal)
};

struct Property {
  std::string name;
  std::string description;
  Formula formula;
  std::vector<PropertyNeed> needs;
  int line = 0;  // of the formula in the suite file, for errors found when checking
};

struct PropertySuite {
  std::string name;
  std::string description;
  std::string file;
  std::vector<Property> properties;

  // Parses every formula now: a syntax error is an InputError naming the file, the formula's
  // line and the position in the formula. Property names must be unique.
  static PropertySuite load_file(const std::string& path);
  // The same from YAML text; `name` stands for the file in messages.
  static PropertySuite load_text(const std::string& text, const std::string& name);
};

enum class Verdict { holds, fails, not_applicable };
const char* to_string(Verdict verdict);

struct PropertyResult {
  std::string name;
  Verdict verdict = Verdict::not_applicable;
  // Both unset when not applicable; the violation time is set exactly when the verdict fails.
  std::optional<double> robustness_at_start;
  std::optional<double> first_violation_time_s;
  std::string reason_not_applicable;
};

struct SuiteSummary {
  std::string suite_name;
  std::vector<PropertyResult> results;

  int count(Verdict verdict) const;
  // Not applicable is never a pass, but neither is it a failure.
  bool any_failed() const { return count(Verdict::fails) > 0; }
  // One row per property: name, verdict, robustness at the start, first violation time.
  std::string BriefReport() const;
};

// A property is not applicable when a need is unmet, when its formula names an estimate
// signal (see is_estimate_signal) the table lacks, or when it names a mode signal that is
// unknown at every sample. Any other unknown name, or a mode/number mix-up, is an InputError
// naming the suite file, the formula's line and the position in the formula (listing the
// known signals). `estimates_from` says where the table's estimate signals came from (an
// est.csv, the trace's online estimate), for the reasons a property is not applicable.
SuiteSummary check_suite(const PropertySuite& suite, const SignalTable& table,
                         const std::string& estimates_from = "");

nlohmann::json to_json(const SuiteSummary& summary);

}  // namespace handover
