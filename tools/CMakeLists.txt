add_executable(handover
  main.cpp
  command_calibrate.cpp
  command_check.cpp
  command_campaign.cpp
  command_compare.cpp
  command_config_reference.cpp
  command_diff.cpp
  command_falsify.cpp
  command_estimate.cpp
  command_fig14.cpp
  command_import.cpp
  command_plot.cpp
  command_plot_frames.cpp
  command_report.cpp
  command_simulate.cpp
  plot_script.cpp
  run_process.cpp
  trace_metadata.cpp
  version.cpp
)
target_link_libraries(handover PRIVATE handover::properties
  CLI11::CLI11)
# The commit is read at configure time (rerun cmake to refresh it) and only version.cpp sees it,
# so a new commit recompiles one file.
execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} rev-parse --short=12 HEAD
  OUTPUT_VARIABLE HANDOVER_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET
  RESULT_VARIABLE git_failed)
if(git_failed OR NOT HANDOVER_GIT_COMMIT)
  set(HANDOVER_GIT_COMMIT unknown)
endif()
set_source_files_properties(version.cpp PROPERTIES COMPILE_DEFINITIONS
  "HANDOVER_VERSION=\"${PROJECT_VERSION}\";HANDOVER_GIT_COMMIT=\"${HANDOVER_GIT_COMMIT}\"")

# Plots are drawn by tools/plot/*.py with Debian's python3-matplotlib, so prefer the system
# interpreter to any python3 earlier on PATH (pyenv, a venv) that may lack matplotlib.
find_program(HANDOVER_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH
  DOC "Python 3 with matplotlib, for handover plot")
find_program(HANDOVER_PYTHON python3 DOC "Python 3 with matplotlib, for handover plot")
if(NOT HANDOVER_PYTHON)
  set(HANDOVER_PYTHON /usr/bin/python3 CACHE FILEPATH "Python 3 with matplotlib" FORCE)
endif()
execute_process(COMMAND ${HANDOVER_PYTHON} -c "import matplotlib"
  RESULT_VARIABLE matplotlib_missing OUTPUT_QUIET ERROR_QUIET)
if(matplotlib_missing)
  message(WARNING "${HANDOVER_PYTHON} cannot import matplotlib; 'handover plot' will fail until "
    "it can (Debian: apt-get install python3-matplotlib)")
endif()
if(HANDOVER_WITH_BULLET)
  target_compile_definitions(handover PRIVATE HANDOVER_WITH_BULLET)
endif()
target_compile_definitions(handover PRIVATE
  HANDOVER_PYTHON="${HANDOVER_PYTHON}"
  HANDOVER_PLOT_DIR="${PROJECT_SOURCE_DIR}/tools/plot")

# WAM2 through libbarrett: the real one with HANDOVER_WITH_LIBBARRETT (GPL-3.0: README.md),
# else the simulated WAM (plants/wam_driver/simulated_wam).
add_executable(handover-wam wam/run_on_wam.cpp)
target_link_libraries(handover-wam PRIVATE handover::wam_driver handover::simulation CLI11::CLI11)
