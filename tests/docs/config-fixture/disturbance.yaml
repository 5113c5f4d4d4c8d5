# Not a scenario: the keys no shipped scenario reads (tests/docs): preset custom's amplitude and
# a scheduled event.
model:
  preset: custom
  force_amplitude_n: 100
schedule: [{at_s: 1, command: "preset large"}]
