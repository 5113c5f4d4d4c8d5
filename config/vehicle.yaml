# The paper's ROV (Tables 1–2), read by rov_plant (the true vehicle) and by rov_controller
# (its nominal model). Body frame at the centre of gravity: x forward, y starboard, z down.
# Hydrodynamic derivatives use Fossen's sign convention (<= 0). Table 2 lost the dots of the
# added-mass symbols in print; the columns read: added mass, linear damping, quadratic damping.

mass_kg: 2500                       # m, Table 1
inertia_kg_m2: [440, 1300, 1250]    # Ix, Iy, Iz about the CG, Table 1
# X_u̇, Y_v̇, Z_ẇ [kg] and K_ṗ, M_q̇, N_ṙ [kg·m²], Table 2
added_mass: [-1636, -2140, -3000, -9810, -19620, -7848]
# X_u, Y_v, Z_w [N·s/m] and K_p, M_q, N_r [N·m·s/rad], Table 2
linear_damping: [-3610, -4660, -11772, -1664, -1947, -1524]
# X_|u|u, Y_|v|v, Z_|w|w [N·s²/m²] and K_|p|p, M_|q|q, N_|r|r [N·m·s²/rad²], Table 2
quadratic_damping: [-952, -1364, -3561, -890, -1876, -773]
weight_n: 24574                     # W, Table 1 (the vehicle is 49 N heavy)
buoyancy_n: 24525                   # B, Table 1
center_of_buoyancy_m: [0, 0, -0.5]  # Z_B = 0.5 m above the CG, Table 1
