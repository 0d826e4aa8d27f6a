#pragma once
// Reading what a trace was made with (its `# key: value` metadata, docs/traces.md) as the
// defaults of a command, with a warning when a flag says otherwise.
#include <optional>
#include <string>

#include "core/trace.hpp"

namespace handover::cli {

// The trace's `# object_mass_kg`, or none; throws InputError naming the file and key when it
// is not a number in [0, 100].
std::optional<double> recorded_mass(const Trace& trace, const std::string& file);

// Prints to stderr that `flag` `given` differs from the trace's `key` `recorded`, and that the
// flag wins.
void warn_conflict(const std::string& flag, const std::string& given, const std::string& file,
                   const std::string& key, const std::string& recorded);

}  // namespace handover::cli
