# The online trial loop: a plant, the estimator and the task executive, sample by sample.
add_library(handover_simulation online_trial.cpp)
add_library(handover::simulation ALIAS handover_simulation)
target_link_libraries(handover_simulation PUBLIC handover::plants handover::robot handover::pha)
