# rov_allocator — least-thrust allocation (DESIGN.md §5).
dds:
  domain_id: 0
  vehicle_id: 1
  loopback_only: true
  transport: default     # default: UDP + shared memory; udp: UDP only (all on the wire)
  security:              # DDS Security (README "Security"); off while dir is ""
    dir: ""              # folder written by scripts/secure-setup; --secure DIR overrides
    identity: allocator  # its allocator/ certificate, key and permissions
rate_hz: 200                     # allocation rate [Hz]: each tick allocates the newest wrench
layout_file: ../thrusters.yaml
