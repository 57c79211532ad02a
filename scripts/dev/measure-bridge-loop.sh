#!/usr/bin/env bash
# Measures the bridge's own loop (sensor packet in -> command out) against the virtual robot over a
# veth pair, in three conditions: idle; another process writing GB to the disk of the recording; and
# streaming live to a Rerun server (`rerun --serve-grpc`, the viewer's gRPC end) with --rerun.
# Prints, per condition, the loop's median / p99 / max, the deadline misses and the recorder's ring
# overflow, from the bridge's statistics file. Needs root (namespaces, raw sockets).
#
#   sudo scripts/dev/measure-bridge-loop.sh [ECOWALKER] [CONTROLLER.fmu] [SECONDS=20] [WRITE_GB=4]
set -euo pipefail
cd "$(dirname "$0")/../.."
exe=$(realpath "${1:-target/release/ecowalker}")
fmu=$(realpath "${2:-target/fmu/fmi2/EcoWalkerController.fmu}")
seconds=${3:-20}
write_gb=${4:-4}
rerun_bin=$(realpath .venv/bin/rerun 2>/dev/null || command -v rerun)
# The recording and the writer's file on the same disk: the repository's.
work=$(mktemp -d -p "$PWD/target" bridge-loop.XXXXXX)
a=ewma$$ b=ewmb$$
cleanup() {
    jobs -p | xargs -r kill 2>/dev/null || true
    ip netns del "$a" 2>/dev/null || true
    ip netns del "$b" 2>/dev/null || true
    if [ -n "${KEEP:-}" ]; then echo "kept $work"; else rm -rf "$work"; fi
}
trap cleanup EXIT
ip netns add "$a"
ip netns add "$b"
ip link add va netns "$a" type veth peer name vb netns "$b"
ip -n "$a" link set va up
ip -n "$b" link set vb up
ip -n "$a" link set lo up

session() { # label, extra bridge arguments...
    local label=$1
    shift
    ip netns exec "$b" "$exe" bridge virtual-robot --iface vb --duration "$((seconds + 4))" 2>"$work/$label.robot.log" &
    local robot=$!
    sleep 0.3
    ip netns exec "$a" "$exe" bridge run --fmu "$fmu" --iface va --duration "$seconds" \
        --out "$work/$label.csv" "$@" 2>"$work/$label.bridge.log" || true
    wait "$robot" || true
    python3 - "$label" "$work/$label.stats.json" <<'EOF'
import json, sys
label, path = sys.argv[1], sys.argv[2]
s = json.load(open(path))
c = s["compute"]
print(f"{label:<28} own loop median {c['median_us']:7.1f} us  p99 {c['p99_us']:7.1f} us  max {c['max_us']:8.1f} us"
      f"  deadline misses {s['deadline_misses']:3d}  ring overflow {s.get('ring_overflow_rows', 'n/a')}"
      f"  ending: {s.get('ending', 'n/a')}")
EOF
}

session idle
# Another process writing to the same disk, with the page cache flushed as it goes.
dd if=/dev/zero of="$work/big" bs=1M count="$((write_gb * 1024))" conv=fsync status=none &
writer=$!
session "writing ${write_gb} GB to the disk"
kill "$writer" 2>/dev/null || true
wait "$writer" 2>/dev/null || true
rm -f "$work/big"
if [ -n "$rerun_bin" ]; then
    ip netns exec "$a" "$rerun_bin" --serve-grpc --port 9876 >"$work/rerun.log" 2>&1 &
    server=$!
    sleep 3
    session "streaming to rerun" --rerun rerun+http://127.0.0.1:9876/proxy
    kill "$server" 2>/dev/null || true
    wait "$server" 2>/dev/null || true
else
    echo "no rerun program (.venv/bin/rerun): the streaming condition is skipped"
fi
