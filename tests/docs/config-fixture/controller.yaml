# Not a scenario: the keys no shipped scenario reads (tests/docs): a scheduled event.
schedule: [{at_s: 1, command: "hold"}]
