#pragma once
// Runs a helper program with an argument vector: no shell, so no argument is ever re-parsed or
// expanded, whatever characters file names contain.
#include <string>
#include <vector>

namespace handover::cli {

struct ProcessResult {
  int exit_code = 0;         // the program's exit status; 128 + N when killed by signal N
  int signal = 0;            // N when it was killed by signal N, else 0
  std::string error_output;  // everything it wrote to stderr
};

// Runs argv[0] (a path; PATH is not searched) with argv[1...]. The child inherits stdout and
// the environment; its stderr is captured. Throws std::runtime_error when it cannot be started.
ProcessResult run_process(const std::vector<std::string>& argv);

}  // namespace handover::cli
