# rov_controller — the ASM law (eq. 7–18) in the NED frame, or the traditional SMC baseline.
dds:
  domain_id: 0
  vehicle_id: 1
  loopback_only: true
rate_hz: 200                     # control rate [Hz]
law: asm                         # asm (eq. 7–18) | smc (same surface, K sgn(s), no d̂)
gains: tuned                     # which preset below: tuned | paper_table3
# Gains act on accelerations (DESIGN.md §4): Λ, R in 1/s; g, smc_k, d_hat_max in m/s² (rad/s²);
# ε in m/s (rad/s); σ in 1/s². Order: x y z φ θ ψ.
presets:
  tuned:                         # ours: see README "Gains"
    lambda: [1.5, 1.5, 1.5, 2.0, 2.0, 1.5]
    g: [0.5, 0.5, 0.5, 0.5, 0.5, 0.5]
    r: [4.0, 4.0, 4.0, 4.0, 4.0, 4.0]
    alpha: 2.0                   # Table 3
    gamma0: 0.1                  # Table 3
    epsilon: [0.1, 0.1, 0.1, 0.1, 0.1, 0.1]
    sigma: [30.0, 30.0, 30.0, 30.0, 30.0, 30.0]
    d_hat_max: [2.0, 2.0, 2.0, 2.0, 2.0, 2.0]
    smc_k: [0.6, 0.6, 0.6, 0.6, 0.6, 0.6]
  paper_table3:                  # Table 3 read literally in this formulation; ε, σ, d̂_max and
    lambda: [250, 250, 275, 0, 0, 200]        # smc_k are not in the paper and come from `tuned`
    g: [1350, 1300, 2400, 10, 10, 135]        # Table 3 "K_i" = g_i of eq. 9
    r: [2, 2, 2, 1, 1, 2]
    alpha: 2
    gamma0: 0.1
reference:
  kind: spiral                   # spiral (eq. 21–22) | hold
  spiral:
    omega_rad_s: 0.15707963267948966   # ω = 0.05π, eq. 21
    radius_sq_base_m2: 25              # eq. 21
    radius_sq_wave_m2: 10              # eq. 21
    vertical_rate_m_s: 0.25            # eq. 21, + = deeper (the paper prints −0.25 t: see README)
    yaw_rate_rad_s: 0.15707963267948966  # ψ_d = 0.05π t, eq. 22
  hold:
    pose: [0, 0, 0, 0, 0, 0]           # x y z [m] φ θ ψ [rad], NED
model_file: ../vehicle.yaml      # the controller's nominal model
model_error:                     # scale the nominal model against the file (1 = exact)
  mass_scale: 1.0                # mass, inertia and added mass
  damping_scale: 1.0             # linear and quadratic damping
