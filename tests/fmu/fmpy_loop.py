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

import scratch  # noqa: F401  (first: the importers' temporary files go into its directory)
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave


class Slave:
    def __init__(self, path, name):
        self.path, self.name = path, name
        self.md = read_model_description(path)
        self.dir = extract(path)
        cls = FMU3Slave if self.md.fmiVersion.startswith("3") else FMU2Slave
        self.fmi3 = cls is FMU3Slave
        self.fmu = cls(guid=self.md.guid, unzipDirectory=self.dir,
                       modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.var = {v.name: v for v in self.md.modelVariables}
        self.fmu.instantiate()

    def outputs(self):
        return [v.name for v in self.md.modelVariables if v.causality == "output"]

    def inputs(self):
        return [v.name for v in self.md.modelVariables if v.causality == "input"]

    def set_int(self, name, value):
        if self.fmi3:
            self.fmu.setInt32([self.vr[name]], [value])
        else:
            self.fmu.setInteger([self.vr[name]], [value])

    def set_parameters(self, values):
        """Sets every parameter `values` (name: value) names; `configuration` first, as the FMU
        wants it (the others then override it). Returns how many."""
        for name in sorted(values, key=lambda n: n != "configuration"):
            v = self.var.get(name)
            if v is None or v.causality != "parameter":
                sys.exit(f"{self.name}: no parameter {name}")
            value = values[name]
            if v.type in ("Real", "Float64"):
                self.set([v.valueReference], [float(value)])
            elif v.type in ("Integer", "Int32"):
                self.set_int(v.name, int(value))
            elif v.type == "Boolean":
                self.fmu.setBoolean([v.valueReference], [bool(value)])
            else:
                sys.exit(f"{v.name}: parameter of type {v.type} not handled")
        return len(values)

    def get(self, vrs):
        return self.fmu.getFloat64(vrs) if self.fmi3 else self.fmu.getReal(vrs)

    def set(self, vrs, values):
        if self.fmi3:
            self.fmu.setFloat64(vrs, values)
        else:
            self.fmu.setReal(vrs, values)

    def serialized_state(self):
        if self.fmi3:
            state = self.fmu.getFMUState()
            data = self.fmu.serializeFMUState(state)
            self.fmu.freeFMUState(state)
        else:
            state = self.fmu.getFMUstate()
            data = self.fmu.serializeFMUstate(state)
            self.fmu.freeFMUstate(state)
        return data

    def restore(self, data):
        if self.fmi3:
            state = self.fmu.deserializeFMUState(data)
            self.fmu.setFMUState(state)
            self.fmu.freeFMUState(state)
        else:
            state = self.fmu.deSerializeFMUstate(data)
            self.fmu.setFMUstate(state)
            self.fmu.freeFMUstate(state)

    def restarted(self, stop):
        """A new instance of the same FMU in this one's serialised state; this one is freed."""
        data = self.serialized_state()
        self.fmu.terminate()
        self.fmu.freeInstance()
        fresh = Slave(self.path, self.name)
        fresh.init(stop)
        fresh.restore(data)
        return fresh

    def init(self, stop):
        if self.fmi3:
            self.fmu.enterInitializationMode(startTime=0.0, stopTime=stop)
        else:
            self.fmu.setupExperiment(startTime=0.0, stopTime=stop)
            self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()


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
    plant = Slave(a.plant, "plant")
    ctrl = Slave(a.controller, "controller")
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
            ctrl.set(c_angles, plant.get(p_angles))
            plant.set(p_currents, ctrl.get(c_currents))
            pv = iter(plant.get(p_rec))
            cv = iter(ctrl.get(c_rec))
            w.writerow([repr(t)] + [repr(next(pv) if s == "p" else next(cv)) for s in order])
            step = (k + 1) * h - t if a.stepping == "grid" else h
            for s in (ctrl, plant):
                s.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=step)
            if plant.get([plant.vr["trunk_z_m"]])[0] < 0.0:
                break
    for s in (plant, ctrl):
        s.fmu.terminate()
        s.fmu.freeInstance()


if __name__ == "__main__":
    main()
