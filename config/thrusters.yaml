# Thruster layout (DESIGN.md §5; the paper gives eight 5000 N thrusters but no geometry), read
# by rov_plant (thrust → body wrench) and rov_allocator. Body axes from the CG [m]; direction is
# the unit thrust vector for positive thrust (normalised on load); c = √½ ≈ 0.7071068.
# Column i of the configuration matrix is [d_i ; r_i × d_i]. Exactly eight entries.
thrusters:
  # Horizontal, at the CG's height: surge, sway and yaw.
  - {position: [1.2, 0.8, 0.0], direction: [0.7071068, -0.7071068, 0], max_thrust_n: 5000}
  - {position: [1.2, -0.8, 0.0], direction: [0.7071068, 0.7071068, 0], max_thrust_n: 5000}
  - {position: [-1.2, 0.8, 0.0], direction: [0.7071068, 0.7071068, 0], max_thrust_n: 5000}
  - {position: [-1.2, -0.8, 0.0], direction: [0.7071068, -0.7071068, 0], max_thrust_n: 5000}
  # Vertical, 0.3 m above the CG: heave, roll and pitch.
  - {position: [1.0, 0.7, -0.3], direction: [0, 0, 1], max_thrust_n: 5000}
  - {position: [1.0, -0.7, -0.3], direction: [0, 0, 1], max_thrust_n: 5000}
  - {position: [-1.0, 0.7, -0.3], direction: [0, 0, 1], max_thrust_n: 5000}
  - {position: [-1.0, -0.7, -0.3], direction: [0, 0, 1], max_thrust_n: 5000}
