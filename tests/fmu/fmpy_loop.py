"""Closed loop of EcoWalkerController + EcoWalkerPlant driven from Python with fmpy (an independent
FMI master): 1 ms communication steps; at each step the plant's angles go to the controller, the
controller's current commands (read after its inputs are set: its sample) go to the plant, then
both step. Writes a CSV with the columns of `ecowalker simulate` (so `ecowalker analyze` reads it).

usage: fmpy_loop.py PLANT.fmu CONTROLLER.fmu DURATION_S OUT.csv [--configuration N]
                    [--plant-parameters F] [--controller-parameters F]
                    [--stepping constant|grid] [--restart-at T]

--plant-parameters, --controller-parameters: JSON files of parameter name: value (what
`ecowalker fmu parameters --config FILE --component plant|controller` prints for a configuration
file), each set on its FMU before initialisation, as any importer would.
--stepping: `constant` passes the step h to every doStep; `grid` passes (k+1) h - k h, the difference of
the master's grid times, as masters that keep time as start + k h do (it differs from h in its last
bits on most steps).
--restart-at T: at the step nearest T, both FMUs' states are serialised, the instances freed, new
instances made from the same files and the states deserialised into them; the loop goes on with those.
"""
import argparse
import csv
import json
import sys

from fmu_instance import Fmu


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("plant")
    ap.add_argument("controller")
    ap.add_argument("duration", type=float)
    ap.add_argument("out")
    ap.add_argument("--configuration", type=int, default=1)
    ap.add_argument("--plant-parameters", help="JSON of the plant's parameters (name: value)")
    ap.add_argument("--controller-parameters", help="JSON of the controller's parameters (name: value)")
    ap.add_argument("--columns", help="comma-separated recording columns (default: every plant and controller output)")
    ap.add_argument("--stepping", choices=["constant", "grid"], default="constant")
    ap.add_argument("--restart-at", type=float, help="serialise both states at this time and go on in new instances")
    a = ap.parse_args()
    plant = Fmu(a.plant, "plant")
    ctrl = Fmu(a.controller, "controller")
    for s in (plant, ctrl):
        s.set_int("configuration", a.configuration)
    for s, path in ((plant, a.plant_parameters), (ctrl, a.controller_parameters)):
        if path:
            with open(path) as f:
                n = s.set_parameters(json.load(f))
            print(f"{s.name}: {n} parameters set from {path}", file=sys.stderr)
    # Connect by name, checking units.
    c_in = ctrl.inputs()
    p_in = plant.inputs()
    p_in_from_ctrl = [n for n in p_in if n in ctrl.vr]
    for n in c_in:
        assert plant.var[n].unit == ctrl.var[n].unit, n
    for n in p_in_from_ctrl:
        assert plant.var[n].unit == ctrl.var[n].unit, n
    h = 1e-3
    steps = int(round(a.duration / h))
    stop = steps * h
    plant.init(stop)
    ctrl.init(stop)
    columns = a.columns.split(",") if a.columns else None
    p_out = plant.outputs()
    c_out = [n for n in ctrl.outputs() if n not in p_in_from_ctrl]
    if columns is None:
        columns = ["time_s"] + p_out + c_out
    src = []
    for n in columns[1:]:
        if n in plant.vr and plant.var[n].causality in ("output", "input"):
            src.append(("p", plant.vr[n]))
        elif n in ctrl.vr and ctrl.var[n].causality == "output":
            src.append(("c", ctrl.vr[n]))
        else:
            sys.exit(f"no FMU output called {n}")
    p_rec = [vr for s, vr in src if s == "p"]
    c_rec = [vr for s, vr in src if s == "c"]
    order = [s for s, _ in src]
    p_angles = [plant.vr[n] for n in c_in]
    c_angles = [ctrl.vr[n] for n in c_in]
    c_currents = [ctrl.vr[n] for n in p_in_from_ctrl]
    p_currents = [plant.vr[n] for n in p_in_from_ctrl]
    restart = None if a.restart_at is None else int(round(a.restart_at / h))
    with open(a.out, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(columns)
        for k in range(steps):
            t = k * h
            if k == restart:
                plant, ctrl = plant.restarted(stop), ctrl.restarted(stop)
            ctrl.set_vr(c_angles, plant.get_vr(p_angles))
            plant.set_vr(p_currents, ctrl.get_vr(c_currents))
            pv = iter(plant.get_vr(p_rec))
            cv = iter(ctrl.get_vr(c_rec))
            w.writerow([repr(t)] + [repr(next(pv) if s == "p" else next(cv)) for s in order])
            step = (k + 1) * h - t if a.stepping == "grid" else h
            for s in (ctrl, plant):
                s.f.doStep(currentCommunicationPoint=t, communicationStepSize=step)
            if plant.get(["trunk_z_m"])[0] < 0.0:
                break
    for s in (plant, ctrl):
        s.f.terminate()
        s.f.freeInstance()


if __name__ == "__main__":
    main()
