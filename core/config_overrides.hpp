#pragma once
// Changes to a YAML config's numbers before it is read (a campaign's per-trial plant
// parameters): the numbers are replaced in the text itself, so the config's reader validates
// them as usual and its messages keep naming the file's own lines.
#include <string>
#include <vector>

namespace handover {

// Every number at `field` (a dotted path to a number, a list of numbers or a mapping of them)
// set to `value`, or multiplied by it when `scale`.
struct NumberOverride {
  std::string field;
  double value = 0.0;
  bool scale = false;
};

// `text` (the YAML of file `name`) with `overrides` applied in order. A field that holds no
// number is an InputError that lists the fields that do.
std::string override_numbers(const std::string& text, const std::string& name,
                             const std::vector<NumberOverride>& overrides);

// Dotted paths of the numbers of a YAML mapping; a list of numbers is one field.
std::vector<std::string> number_fields(const std::string& text, const std::string& name);

}  // namespace handover
