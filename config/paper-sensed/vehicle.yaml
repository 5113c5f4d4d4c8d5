# The paper's ROV (Tables 1–2), one file for the whole vehicle: read by rov_plant (the true
# vehicle), rov_controller (its nominal model and the DOF it may steer), rov_allocator (the
# layout), rov_disturbance (thruster faults) and rov_monitor (thrust columns). A new vehicle is a
# copy of this file with its own numbers (config/bluerov2-heavy, config/bluerov2).
# Body frame at the body origin: x forward, y starboard, z down. Hydrodynamic derivatives use
# Fossen's sign convention (<= 0). Table 2 lost the dots of the added-mass symbols in print; its
# columns read: added mass, linear damping, quadratic damping (DESIGN.md §2).
name: paper-rov
size_m: [3.0, 2.0, 1.5]             # [m] length, width, height of the hull's box, for views: the
                                    # paper gives none; the thruster layout spans 2.4 × 1.6 m
mass_kg: 2500                       # m, Table 1
inertia_kg_m2: [440, 1300, 1250]    # Ix, Iy, Iz about the CG, Table 1
center_of_gravity_m: [0, 0, 0]      # r_g: the body origin is the CG (Table 1 gives r_b from it)
# X_u̇, Y_v̇, Z_ẇ [kg] and K_ṗ, M_q̇, N_ṙ [kg·m²], Table 2
added_mass: [-1636, -2140, -3000, -9810, -19620, -7848]
# X_u, Y_v, Z_w [N·s/m] and K_p, M_q, N_r [N·m·s/rad], Table 2
linear_damping: [-3610, -4660, -11772, -1664, -1947, -1524]
# X_|u|u, Y_|v|v, Z_|w|w [N·s²/m²] and K_|p|p, M_|q|q, N_|r|r [N·m·s²/rad²], Table 2
quadratic_damping: [-952, -1364, -3561, -890, -1876, -773]
weight_n: 24574                     # W, Table 1 (the vehicle is 49 N heavy)
buoyancy_n: 24525                   # B, Table 1
center_of_buoyancy_m: [0, 0, -0.5]  # Z_B = 0.5 m above the CG, Table 1
# Thrusters (DESIGN.md §5; the paper gives eight 5000 N thrusters, Table 1, but no geometry):
# 4 to 16 entries. position [m] from the body origin; direction: the thrust vector for positive
# thrust (normalised on load); max_forward_n / max_reverse_n [N]: the largest thrust each way.
# Column i of the configuration matrix is [d_i ; r_i × d_i]. c = √½ ≈ 0.7071068.
thrusters:
  # Horizontal, at the CG's height: surge, sway and yaw.
  - {position: [1.2, 0.8, 0.0], direction: [0.7071068, -0.7071068, 0], max_forward_n: 5000, max_reverse_n: 5000}
  - {position: [1.2, -0.8, 0.0], direction: [0.7071068, 0.7071068, 0], max_forward_n: 5000, max_reverse_n: 5000}
  - {position: [-1.2, 0.8, 0.0], direction: [0.7071068, 0.7071068, 0], max_forward_n: 5000, max_reverse_n: 5000}
  - {position: [-1.2, -0.8, 0.0], direction: [0.7071068, -0.7071068, 0], max_forward_n: 5000, max_reverse_n: 5000}
  # Vertical, 0.3 m above the CG: heave, roll and pitch.
  - {position: [1.0, 0.7, -0.3], direction: [0, 0, 1], max_forward_n: 5000, max_reverse_n: 5000}
  - {position: [1.0, -0.7, -0.3], direction: [0, 0, 1], max_forward_n: 5000, max_reverse_n: 5000}
  - {position: [-1.0, 0.7, -0.3], direction: [0, 0, 1], max_forward_n: 5000, max_reverse_n: 5000}
  - {position: [-1.0, -0.7, -0.3], direction: [0, 0, 1], max_forward_n: 5000, max_reverse_n: 5000}
# DOF the thrusters cannot control, left to the vehicle's passive stability (surge sway heave
# roll pitch yaw). Required, and exactly these, when the layout's configuration matrix has rank
# below 6 (the load error names them); the paper's eight control all six.
uncontrolled_dof: []
