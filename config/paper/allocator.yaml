# rov_allocator — least-thrust allocation (DESIGN.md §5).
dds:
  domain_id: 0
  vehicle_id: 1
  loopback_only: true
rate_hz: 200                     # wrench commands expected [Hz] (the controller's): its timer; each command is allocated as it arrives
layout_file: ../thrusters.yaml
