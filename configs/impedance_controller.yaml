# The impedance controller on a = [x, y, z, q3] (paper Sec. 3.1), the same for both arms.
# K_p, K_d as docs/model.md: 500 N/m ("relatively high"; 2 kg sags 4 cm), 50 N·s/m.
stiffness_N_per_m: [500.0, 500.0, 500.0]
damping_N_s_per_m: [50.0, 50.0, 50.0]
# q3 (elbow twist): with the forearm bent 90° and the hand on, J3 sees about 0.25 kg·m², so
# 10 N·m/rad and 2 N·m·s/rad give about 1 Hz with damping ratio about 0.6, and J3's 0.3 N·m
# Coulomb friction leaves under 0.03 rad of steady error.
q3_stiffness_N_m_per_rad: 10.0
q3_damping_N_m_s_per_rad: 2.0
# The controller's model has every mass 3 % high, so its gravity compensation pushes the tool
# up by about 0.5–0.8 N over the task's set points (a 1–2 mm offset at 500 N/m); docs/model.md's
# endpoint plants draw σ = 2 N per axis, which would take about ±10 %. 1.0 is exact.
model_mass_scale: 1.03
