#!/usr/bin/env bash
# The twin searches of docs/calibration.md (sweeps/calibration/twin-NAME.json): by default the five
# of the rocker sole (rocker, rocker-cot, then rocker-knee, rocker-knee2 and rocker-sym, each from
# the one before), whose last gave the defaults; the seven flat-foot searches of before (heel, mid,
# fore, knee, cot, balance, fore-toe) when named. Then one line per search of what the issue on the
# twin asks of the paper's figures, before (the spec's start, pinned in its sets) and after (the
# fitted values, each base's 120 s protocol, from the calibration's report).
#
#   scripts/dev/twin-searches.sh [OUT=twin-searches-out] [NAME...]   (3-6 minutes per search on 2 cores;
#                                                                 a finished search is read back, not walked)
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-twin-searches-out}
bin=${ECOWALKER:-target/release/ecowalker}
[[ -x $bin ]] || cargo build --release -p ecowalker
shift $(( $# > 0 ? 1 : 0 ))
names=${*:-rocker rocker-cot rocker-knee rocker-knee2 rocker-sym}
for name in $names; do
  echo "twin-searches: $name" >&2
  "$bin" calibrate --spec "sweeps/calibration/twin-$name.json" --out-dir "$out/$name" >"$out-$name.log" 2>&1 \
    || { cat "$out-$name.log" >&2; exit 1; }
done
python3 - "$out" $names <<'EOF'
import json, sys
out, names = sys.argv[1], sys.argv[2:]
configs = ("gas-sol", "sol", "gas")
table_iv = ("speed_mps", "cot_total", "cot_net", "ankle_power_amplification", "mean_power_w")
knee_paper = (15.0, 5.0, 20.0)
print("| search | set | score | Table IV within 15 % | CoT GAS+SOL vs SOL | knee at push-off [deg] (within 5) "
      "| positive peak [% cycle] (within 5 of 54.5) | orderings of the issue | speed [m/s] | amplification | CoT |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
for name in names:
    r = json.load(open(f"{out}/{name}/calibration-report.json"))
    for when in ("before", "after"):
        v = {t["name"]: t[when] for t in r["terms"]}
        score = r["score_" + when]
        score = f"{score:.2f}" if score is not None else f"failed ({r['constraint_' + when]})"
        g = lambda c, f: v.get(f"{c} {f}")
        needed = table_iv + ("knee_at_push_off_start_deg", "positive_ankle_power_peak_percent")
        if any(g(c, f) is None for c in configs for f in needed):
            print(f"| {name} | {when} | {score} | (a figure is missing) | | | | | | | |")
            continue
        within = sum(abs(g(c, f) / t["target"] - 1) <= 0.15 + 1e-12
                     for c in configs for f in table_iv
                     for t in r["terms"] if t["name"] == f"{c} {f}")
        sp = [g(c, "speed_mps") for c in configs]
        amp = [g(c, "ankle_power_amplification") for c in configs]
        cot = [g(c, "cot_total") for c in configs]
        knee = [g(c, "knee_at_push_off_start_deg") for c in configs]
        peak = [g(c, "positive_ankle_power_peak_percent") for c in configs]
        orders = [sp[1] >= sp[0], sp[0] > sp[2], amp[1] > amp[0], amp[0] > 1, 1 > amp[2], cot[2] > max(cot[:2])]
        gap = abs(cot[0] / cot[1] - 1) * 100
        f = lambda xs, d: " / ".join(f"{x:.{d}f}" for x in xs)
        print(f"| {name} | {when} | {score} | {within} of 15 | {gap:.1f} % | {f(knee, 1)} "
              f"({sum(abs(k - p) <= 5 for k, p in zip(knee, knee_paper))} of 3) | {f(peak, 0)} "
              f"({sum(abs(p - 54.5) <= 5 for p in peak)} of 3) | {sum(orders)} of 6 | {f(sp, 3)} | {f(amp, 2)} | {f(cot, 2)} |")
EOF
