"""Closed loop of the SSP archive (EcoWalker.ssp: controller + plant, FMI 2.0) run by ecospy, a
third-party co-simulation engine; the result is rewritten with the columns of `ecowalker simulate`
so that `ecowalker analyze` reads it.

ecos is a Jacobi master: it steps every FMU, then reads all outputs, then passes them on. The
controller's current commands therefore reach the plant one communication step late (and computed
with the previous step's angles), unlike the native loop, where the sample acts at once.

usage: ecospy_loop.py ECOWALKER.ssp DURATION_S OUT.csv COLUMNS(comma-separated) [--step S]
"""
import argparse
import csv
import os
import tempfile

import private_tmpdir  # noqa: F401  (first: the importers' temporary files go into its directory)
from ecospy import EcosSimulation


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("ssp")
    ap.add_argument("duration", type=float)
    ap.add_argument("out")
    ap.add_argument("columns")
    ap.add_argument("--step", type=float, default=1e-3)
    a = ap.parse_args()
    columns = a.columns.split(",")
    # Identifiers as ecos names them: instance::variable. Plant first (its inputs are the commands).
    plant_vars = None
    with tempfile.TemporaryDirectory() as tmp:
        raw = os.path.join(tmp, "ecos.csv")
        sim = EcosSimulation(ssp_path=a.ssp, step_size=a.step)
        sim.add_csv_writer(raw)
        sim.init()
        sim.step_until(a.duration)
        sim.terminate()
        del sim
        with open(raw) as f:
            rows = list(csv.reader(f))
    header = [h.strip() for h in rows[0]]
    index = {}
    for i, h in enumerate(header):
        if "::" in h:
            inst, var = h.split("::", 1)
            var = var.split("[")[0]
            # The plant's own values win (its inputs and outputs); the controller gives references and phases.
            if inst == "plant" or var not in index:
                index[var] = i
    time_col = header.index("time")
    with open(a.out, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(columns)
        for r in rows[1:]:
            if len(r) < len(header):
                continue
            out = []
            for c in columns:
                if c == "time_s":
                    out.append(r[time_col].strip())
                elif c in index:
                    out.append(r[index[c]].strip())
                else:
                    raise SystemExit(f"ecos recorded no variable called {c}")
            w.writerow(out)


if __name__ == "__main__":
    main()
