#include "tools/trace_metadata.hpp"

#include <charconv>
#include <cmath>
#include <iostream>

#include "core/error.hpp"

namespace handover::cli {

std::optional<double> recorded_mass(const Trace& trace, const std::string& file) {
  const std::string* text = trace.metadata_value("object_mass_kg");
  if (!text) return std::nullopt;
  double value = 0.0;
  const auto [end, error] = std::from_chars(text->data(), text->data() + text->size(), value);
  if (error != std::errc() || end != text->data() + text->size() || !std::isfinite(value) ||
      value < 0.0 || value > 100.0)
    throw InputError(file, 0, "# object_mass_kg",
                     "expected a mass in kg in [0, 100], found '" + *text + "'");
  return value;
}

void warn_conflict(const std::string& flag, const std::string& given, const std::string& file,
                   const std::string& key, const std::string& recorded) {
  std::cerr << "Warning: " << flag << " " << given << " differs from the trace's " << key << " "
            << recorded << " (" << file << ", # " << key << "); using " << given << ".\n";
}

}  // namespace handover::cli
