# rov_allocator — least-thrust allocation (DESIGN.md §5).
dds:
  domain_id: 0
  vehicle_id: 1
  loopback_only: true
rate_hz: 200                     # allocation rate [Hz]: each tick allocates the newest wrench
layout_file: ../thrusters.yaml
