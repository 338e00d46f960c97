#!/usr/bin/env bash
# scripts/demo's robot part, run where a virtual CAN interface exists (tests/vcan/run-in-vcan sets
# $BIRP_CAN_IF): candump records the bus, birp-sim-arm is CURI's right arm, birp-runtime follows
# the cup that birp-leader streams, until the motion is finished.
#   demo-robot.sh BIN DIR   (DIR: pouring.birp, pouring.task.json, pouring-leader.csv, robot/)
set -euo pipefail
bin=$1 dir=$2 robot=$2/robot
bus=${BIRP_CAN_IF:?run through tests/vcan/run-in-vcan}
pids=()
trap 'kill "${pids[@]}" 2>/dev/null || true' EXIT
candump -L "$bus" > "$robot/candump.log" & pids+=($!)
"$bin/birp-sim-arm" --interface "$bus" --limits "$robot/limits.csv" > "$robot/sim.log" 2>&1 &
pids+=($!)
# The follower's frames: its start (where the simulated arm stands) from the task file, the
# relative frame from the leader's live pose. --stale-ms 200: an emulated VM (no KVM) delays
# whole cycles by tens of ms.
"$bin/birp-runtime" "$dir/pouring.birp" --task "$dir/pouring.task.json" --arm right \
  --follower-bus "$bus" --leader-bus "$bus" --until-finished --duration 60 --no-realtime \
  --stale-ms 200 --log "$robot/run.csv" > "$robot/runtime.out" 2>&1 &
runtime=$!
for _ in $(seq 600); do
  grep -q "state: controlling" "$robot/runtime.out" && break
  kill -0 "$runtime" 2>/dev/null || break
  sleep 0.1
done
# The cup's poses at 100 Hz, then the last one held for 20 s (the leader stays where it put the
# cup) while the bottle settles: one stream, so that no gap between two makes the leader stale.
awk -F, 'NR == 1 || !/^time/ { print } END { $0 = last; for (k = 1; k <= 200; ++k) { $1 = t + 0.1 * k;
  print } } { last = $0; t = $1 }' OFS=, "$dir/pouring-leader.csv" > "$robot/leader.csv"
"$bin/birp-leader" --interface "$bus" --file "$robot/leader.csv" --rate 100 \
  > "$robot/leader.log" 2>&1 &
pids+=($!)
status=0
wait "$runtime" || status=$?
cat "$robot/runtime.out"
exit "$status"
