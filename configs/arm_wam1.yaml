# WAM1, the giver: a 4-DOF Barrett WAM (parameters from docs/wam4.md, Barrett's
# libbarrett wam4 configuration). World frame: z up; WAM1's base at the origin facing +x.
name: wam1
base: {position_m: [0.0, 0.0, 0.0], yaw_deg: 0.0}
gravity_m_per_s2: 9.81

# Standard DH, T_i = Rz(q_i)·Tz(d_i)·Tx(a_i)·Rx(alpha_i); ±1.5707963267948966 is ±π/2.
# Each link's centre of mass and inertia (about the centre of mass) are in its own DH frame.
# Limits are the WAM manual's; torque limits are Barrett's joint controllers' (N·m).
# Friction is not published: estimates sized so that the Coulomb friction seen at the tool is
# about 1 N (docs/model.md). Encoder resolution: 4096 motor counts per revolution times the
# joint-to-motor ratio (42, 28.25, 16.8155, 18); J2/J3 share a differential, taken at the
# coarser single-motor ratio.
joints:
  - dh: {alpha_rad: -1.5707963267948966, a_m: 0.0, d_m: 0.0}      # J1, base yaw
    link:
      mass_kg: 10.7677
      center_of_mass_m: [-0.00443, 0.12189, -0.00066]
      inertia_about_center_of_mass_kg_m2:
        - [0.13488033, -0.00213041, -0.00012485]
        - [-0.00213041, 0.11328369, 0.00068555]
        - [-0.00012485, 0.00068555, 0.09046330]
    limits_rad: [-2.6, 2.6]
    torque_limit_N_m: 25.0
    viscous_friction_N_m_s_per_rad: 0.2
    coulomb_friction_N_m: 0.5
    encoder_counts_per_rad: 27380.5
  - dh: {alpha_rad: 1.5707963267948966, a_m: 0.0, d_m: 0.0}       # J2, base pitch
    link:
      mass_kg: 3.8749
      center_of_mass_m: [-0.00237, 0.03106, 0.01542]
      inertia_about_center_of_mass_kg_m2:
        - [0.02140958, 0.00027172, 0.00002461]
        - [0.00027172, 0.01377875, -0.00181920]
        - [0.00002461, -0.00181920, 0.01558906]
    limits_rad: [-2.0, 2.0]
    torque_limit_N_m: 20.0
    viscous_friction_N_m_s_per_rad: 0.2
    coulomb_friction_N_m: 0.5
    encoder_counts_per_rad: 18416.7
  - dh: {alpha_rad: -1.5707963267948966, a_m: 0.045, d_m: 0.550}  # J3, twist (the paper's q3)
    link:
      mass_kg: 1.8023
      center_of_mass_m: [-0.03826, 0.20751, 0.00003]
      inertia_about_center_of_mass_kg_m2:
        - [0.05911077, -0.00249612, 0.00000738]
        - [-0.00249612, 0.00324550, -0.00001767]
        - [0.00000738, -0.00001767, 0.05927043]
    limits_rad: [-2.8, 2.8]
    torque_limit_N_m: 15.0
    viscous_friction_N_m_s_per_rad: 0.1
    coulomb_friction_N_m: 0.3
    encoder_counts_per_rad: 10962.2
  - dh: {alpha_rad: 1.5707963267948966, a_m: -0.045, d_m: 0.0}    # J4, elbow
    link:
      mass_kg: 1.0651
      center_of_mass_m: [0.01095, -0.00003, 0.14054]
      inertia_about_center_of_mass_kg_m2:
        - [0.01848577, 0.00000219, -0.00160868]
        - [0.00000219, 0.01891658, 0.00000515]
        - [-0.00160868, 0.00000515, 0.00197517]
    limits_rad: [-0.9, 3.1]
    torque_limit_N_m: 15.0
    viscous_friction_N_m_s_per_rad: 0.1
    coulomb_friction_N_m: 0.3
    encoder_counts_per_rad: 11734.2

tool: {alpha_rad: 0.0, a_m: 0.0, d_m: 0.36}   # the tool plate, fixed (θ = 0)

# The BarrettHand, in the tool-plate frame: about 1.2 kg (docs/wam4.md); centre of mass and inertia
# estimated as a solid cylinder 9 cm across and 12 cm long on the plate.
payload:
  mass_kg: 1.2
  center_of_mass_m: [0.0, 0.0, 0.06]
  inertia_about_center_of_mass_kg_m2:
    - [0.00205, 0.0, 0.0]
    - [0.0, 0.00205, 0.0]
    - [0.0, 0.0, 0.00122]
