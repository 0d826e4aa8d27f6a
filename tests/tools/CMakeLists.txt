# The CLI is run as a user runs it; run_process.cpp is compiled in to start it without a shell.
handover_test(test_tools
  SOURCES test_command_plot.cpp test_run_process.cpp ${PROJECT_SOURCE_DIR}/tools/run_process.cpp
  LIBRARIES handover::core)
target_compile_definitions(test_tools PRIVATE HANDOVER_CLI="$<TARGET_FILE:handover>"
  HANDOVER_PYTHON="${HANDOVER_PYTHON}" HANDOVER_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs"
  HANDOVER_PNG_COLOURS="${CMAKE_CURRENT_SOURCE_DIR}/png_colours.py")
add_dependencies(test_tools handover)

# A shell test of the real CLI, given the binary and the shipped configs; label unit.
function(handover_cli_test name script)
  add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script}
    $<TARGET_FILE:handover> ${PROJECT_SOURCE_DIR}/configs)
  set_tests_properties(${name} PROPERTIES LABELS unit)
endfunction()

# Bad user inputs through the real CLI: clear message, non-zero exit, no output file.
add_test(NAME cli_bad_inputs
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_bad_inputs.sh $<TARGET_FILE:handover>
    ${PROJECT_SOURCE_DIR}/configs ${CMAKE_CURRENT_SOURCE_DIR}/data)
set_tests_properties(cli_bad_inputs PROPERTIES LABELS unit)

# Issue 25: refused commands keep earlier results, outputs are checked first, check's reasons.
handover_cli_test(cli_trust test_trust.sh)

# Issue 21: requirements' verdicts, exit codes and the JUnit report through the real CLI.
handover_cli_test(cli_requirements test_requirements.sh)

# Issue 24: failing traces bounded, failures.tsv complete, --keep-traces and failure_traces.
handover_cli_test(cli_failure_traces test_failure_traces.sh)

# Issue 21: handover diff as a regression gate: seed-only pass, mis-set noise fails, refusals.
handover_cli_test(cli_diff test_diff.sh)

# simulate -> simulate --plant replay -> estimate -> check through the real CLI.
handover_cli_test(cli_replay_roundtrip test_replay_roundtrip.sh)

# handover fig14 and a kind: fig14 campaign: the same fig14.json; a killed campaign resumes to it.
add_test(NAME cli_fig14
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_fig14_cli.sh $<TARGET_FILE:handover>
    ${PROJECT_SOURCE_DIR}/configs)
set_tests_properties(cli_fig14 PROPERTIES LABELS unit PROCESSORS 2)

# The same campaign under mpirun -np 2 and in one process; it takes both cores.
if(HANDOVER_WITH_MPI)
  add_test(NAME cli_mpi_campaign
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_mpi_campaign.sh $<TARGET_FILE:handover>
      ${PROJECT_SOURCE_DIR}/configs ${MPIEXEC_EXECUTABLE})
  # Under the hardening preset, LeakSanitizer reports what OpenMPI's libmpi and its dlopen'd
  # components keep until exit (none of it handover's); leak checking stays on everywhere else.
  set_tests_properties(cli_mpi_campaign PROPERTIES LABELS unit PROCESSORS 2
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")

  # Issue 24: the docs/mpi.md Slurm batch script on a one-node Slurm cluster started by the test
  # (root, slurm-wlm and munge; skipped with the reason otherwise).
  add_test(NAME slurm_campaign
    COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/slurm_campaign_test.sh $<TARGET_FILE:handover>
      ${PROJECT_SOURCE_DIR}/configs)
  set_tests_properties(slurm_campaign PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 400
    PROCESSORS 2 RUN_SERIAL ON)
endif()

# Issue 21 item 3: the HTML report rendered by headless Chromium and checked in its DOM (skipped,
# exit 77, where Chromium is missing or cannot start).
handover_cli_test(cli_report test_report.sh)
set_tests_properties(cli_report PROPERTIES SKIP_RETURN_CODE 77 PROCESSORS 2)

# Issue 20: --falsify --repeat with a pagmo2 optimiser, the validation CSV and --validate.
handover_cli_test(cli_falsify test_falsify.sh)
