#!/usr/bin/env bash
# The live view from outside: scripts/launch SCENARIO --foxglove PORT runs the loop in real time
# (--duration S of sim time) while check/live_client.mjs connects CLIENTS clients on
# @foxglove/ws-protocol (STALL of them stalled) and publishes PUBLISH through clientPublish (and
# "preset huge", which must be refused); then
# the client checks its decoded messages against the run's CSV record (live_client.mjs).
#   live_view_test.sh CHECK_DIR OUT_DIR DOMAIN PORT DURATION CLIENTS STALL PUBLISH [launch options]
# SCENARIO (default config/paper) picks the scenario; CLIENT_ARGS adds live_client.mjs options
# (--seabed ASC for one with a seabed).
set -uo pipefail
here="$(cd "$(dirname "$0")/../.." && pwd)"
check_dir="$1" out="$2" domain="$3" port="$4" duration="$5" clients="$6" stall="$7" publish="$8"
shift 8
rm -rf "$out"
mkdir -p "$out"
"$here/scripts/launch" "$here/${SCENARIO:-config/paper}" --domain "$domain" --out "$out" --foxglove "$port" "$@" \
  -- --duration "$duration" --timeout 60 >"$out/launch.log" 2>&1 &
launch_pid=$!
publish_args=()
[ -n "$publish" ] && publish_args=(--publish "$publish" --publish-refused "preset huge")
(cd "$check_dir" && node live_client.mjs "ws://127.0.0.1:$port" --clients "$clients" --stall "$stall" \
   "${publish_args[@]}" ${CLIENT_ARGS:-} --csv "$out/csv" --summary "$out/summary.json")
client_status=$?
wait "$launch_pid"
launch_status=$?
grep -h "rov_foxglove\]" "$out/logs/rov_foxglove.log" | tail -3
if [ $launch_status -ne 0 ]; then
  echo "FAIL: scripts/launch exited $launch_status"; tail -20 "$out/launch.log"
  exit 1
fi
exit $client_status
