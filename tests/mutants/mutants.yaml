# Hand-written mutants (issue 26), run by scripts/mutants.py: each replaces one exact snippet
# of a library file (it must occur exactly once), rebuilds `targets` in the default build and
# runs their tests (narrowed by the regex `tests` when given). Every mutant must be killed: one
# that survives is a property no test checks. Not run in CI; docs/testing.md has the last table.

- id: pha-eq6-wam1-spring
  library: pha
  file: pha/model.cpp
  description: eq. 6 loses WAM1's spring toward x_d1 (K_P1 x_d1)
  original: "      if (both) d.B(3 + i, i) = p.wam1_stiffness_N_per_m[i] / mass;  // K_P1 x_d1\n"
  replacement: ""
  targets: [test_pha]

- id: pha-eq5-gravity
  library: pha
  file: pha/model.cpp
  description: eq. 5 loses the object's weight (only `both` carries −m_obj g)
  original: "if (held) d.c(5) -= object_mass * p.gravity_m_per_s2 / mass;"
  replacement: "if (both) d.c(5) -= object_mass * p.gravity_m_per_s2 / mass;"
  targets: [test_pha]

- id: pha-table1-swap
  library: pha
  file: configs/pha_model.yaml
  description: Table 1, WAM2-CLOSE from empty, swaps its empty and WAM2 entries (0.8 ↔ 0.1)
  original: "WAM2-CLOSE: {empty: [0.8, 0.1, 0.1]"
  replacement: "WAM2-CLOSE: {empty: [0.1, 0.8, 0.1]"
  targets: [test_pha]

- id: pha-window-off-by-one
  library: pha
  file: pha/estimator.cpp
  description: the command window's hazard counts one step too few (outcome within N − 1 steps)
  original: "const int remaining = window_steps_ - step_in_run_;"
  replacement: "const int remaining = window_steps_ - step_in_run_ - 1;"
  targets: [test_pha]

- id: pha-imm-mixing
  library: pha
  file: pha/imm.cpp
  description: IMM mixing drops the transition probability π(from, to) from each weight
  original: "add_component(states_[from].log_weight + std::log(transition_(from, to)), *source,"
  replacement: "add_component(states_[from].log_weight, *source,"
  targets: [test_pha]

- id: pha-kbest-merge-weight
  library: pha
  file: pha/kbest.cpp
  description: a k-best merge keeps only its heaviest member's weight, not the group's sum
  original: "kept.log_weight = largest + std::log(weight_sum);"
  replacement: "kept.log_weight = largest;"
  targets: [test_pha]

- id: pha-gpb2-mixing
  library: pha
  file: pha/gpb2.cpp
  description: GPB2's merge drops the transition probability from each pair's weight
  original: "states_[from].log_weight + std::log(transition_(from, to)) + log_likelihoods_[pair],"
  replacement: "states_[from].log_weight + log_likelihoods_[pair],"
  targets: [test_pha]

- id: stl-window-last-sample
  library: stl
  file: stl/windows.cpp
  description: the sliding extremum leaves out each window's last sample (off by one)
  original: "    for (; next <= last[i]; ++next) {"
  replacement: "    for (; next < last[i]; ++next) {"
  targets: [test_stl, test_stl_random]

- id: stl-until-prefix
  library: stl
  file: stl/windows.cpp
  description: until's `left` must also hold at the window's first sample (prefix one too long)
  original: "workspace.prefix_last[i] = workspace.first[i] - 1;"
  replacement: "workspace.prefix_last[i] = workspace.first[i];"
  targets: [test_stl, test_stl_random]

- id: stl-maximum-flip
  library: stl
  file: stl/windows.cpp
  description: the sliding maximum's comparison flipped (it keeps minima)
  original: "[](double back, double incoming) { return back > incoming; });"
  replacement: "[](double back, double incoming) { return back < incoming; });"
  targets: [test_stl, test_stl_random]

- id: campaign-resume-last-line
  library: campaign
  file: campaign/trial_log.cpp
  description: resume skips the log's last complete line (and cuts it off the file)
  original: "    if (file.eof()) break;  // no newline: a line cut short by a kill"
  replacement: "    if (file.peek() == EOF) break;  // no newline: a line cut short by a kill"
  targets: [test_campaign]

- id: campaign-sprt-steps
  library: campaign
  file: campaign/sequential_test.cpp
  description: the sequential test swaps the success and failure steps of its log-likelihood ratio
  original: "log_likelihood_ratio_ += success ? success_step_ : failure_step_;"
  replacement: "log_likelihood_ratio_ += success ? failure_step_ : success_step_;"
  targets: [test_campaign_statistics]

- id: campaign-clopper-pearson-tail
  library: campaign
  file: campaign/statistics.cpp
  description: the Clopper-Pearson lower bound puts all of α in one tail
  original: "if (k > 0.0) interval.lower = boost::math::ibeta_inv(k, n - k + 1.0, alpha / 2.0);"
  replacement: "if (k > 0.0) interval.lower = boost::math::ibeta_inv(k, n - k + 1.0, alpha);"
  targets: [test_campaign_statistics]

- id: robot-impedance-rate-sign
  library: robot
  file: robot/impedance_controller.cpp
  description: the impedance law adds the set-point velocity instead of subtracting it
  original: "rate_error.head<3>() -= set_point.velocity_m_per_s;"
  replacement: "rate_error.head<3>() += set_point.velocity_m_per_s;"
  targets: [test_robot]

- id: robot-jacobian-lever
  library: robot
  file: robot/arm_model.cpp
  description: the position Jacobian's lever arm starts at the link's far end, not its axis
  original: "jacobian.col(j) = f.axis[j].cross(f.tool_position - f.axis_point[j]);"
  replacement: "jacobian.col(j) = f.axis[j].cross(f.tool_position - f.origin[j]);"
  targets: [test_robot]

- id: robot-executive-late
  library: robot
  file: robot/task_executive.cpp
  description: the executive waits one step past its decision time (comparison flipped)
  original: "if (time_s < options_.decision_time_s - kTimeTolerance_s) return;"
  replacement: "if (time_s <= options_.decision_time_s + kTimeTolerance_s) return;"
  targets: [test_robot]

- id: plants-endpoint-wam1-damping
  library: plants
  file: plants/endpoint/endpoint_plant.cpp
  description: the endpoint plant's `both` mode loses WAM1's damping (eq. 6's −K_D1 ẋ)
  original: "force += p.wam1_stiffness_N_per_m[i] * (xd1[i] - x) - p.wam1_damping_N_s_per_m[i] * v;"
  replacement: "force += p.wam1_stiffness_N_per_m[i] * (xd1[i] - x);"
  targets: [test_plants]

- id: plants-outcome-at-window-start
  library: plants
  file: plants/endpoint/endpoint_plant.cpp
  description: a command's outcome always falls at its window's start, not uniformly inside it
  original: "std::max(now, window.start_s + s.timing.uniform(0.0, window.duration_s));"
  replacement: "std::max(now, window.start_s + 0.0 * s.timing.uniform(0.0, window.duration_s));"
  targets: [test_plants]

- id: plants-encoder-floor
  library: plants
  file: plants/arm/encoder_observation.cpp
  description: encoder quantisation truncates instead of rounding (half a count of bias)
  original: "measured(j) = std::round((true_angles_rad(j) + offset_rad(j)) * counts) / counts;"
  replacement: "measured(j) = std::floor((true_angles_rad(j) + offset_rad(j)) * counts) / counts;"
  targets: [test_plants_arm]

- id: simulation-delayed-commands
  library: simulation
  file: simulation/online_trial.cpp
  description: with a command delay the trace records the late (acted) commands, not the issued
  original: "    if (delayed) s.command = plan.command_at(t);\n"
  replacement: ""
  targets: [test_simulation]

- id: simulation-glitch-sign
  library: simulation
  file: simulation/online_trial.cpp
  description: a position glitch pushes the reading up instead of down
  original: "s.position_m.z() -= faults.glitch_magnitude_m;"
  replacement: "s.position_m.z() += faults.glitch_magnitude_m;"
  targets: [test_simulation]

- id: core-trajectory-rate
  library: core
  file: core/trajectory.cpp
  description: the set point's velocity forgets to divide by the segment's duration
  original: "const double ds = 30.0 * tau2 * (1.0 - 2.0 * tau + tau2) / duration;"
  replacement: "const double ds = 30.0 * tau2 * (1.0 - 2.0 * tau + tau2);"
  targets: [test_core]

- id: properties-estimate-error-axis
  library: properties
  file: properties/estimate_signals.cpp
  description: the estimate error leaves out the z axis
  original: "for (const char* axis : {\"x\", \"y\", \"z\"}) {\n    const std::vector<double>& a = table.numeric(a_prefix + axis);"
  replacement: "for (const char* axis : {\"x\", \"y\"}) {\n    const std::vector<double>& a = table.numeric(a_prefix + axis);"
  targets: [test_properties_suite]
