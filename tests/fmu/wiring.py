"""Writes the wiring file of tests/fmu/c-importer/closed_loop.c from the two FMUs' modelDescription.xml
(read by fmpy, not by our code): the instantiation tokens, the configuration, the connections by name
(the plant's outputs the controller takes as inputs, then the controller's outputs the plant takes)
and the recorded outputs (every output of the plant, then those of the controller that are not
plant inputs).

usage: wiring.py PLANT.fmu CONTROLLER.fmu CONFIGURATION OUT
"""
import sys

from fmpy import read_model_description


def main():
    plant_path, ctrl_path, configuration, out = sys.argv[1:5]
    plant, ctrl = read_model_description(plant_path), read_model_description(ctrl_path)
    pv = {v.name: v for v in plant.modelVariables}
    cv = {v.name: v for v in ctrl.modelVariables}
    lines = [f"token p {plant.guid}", f"token c {ctrl.guid}"]
    for side, var in (("p", pv), ("c", cv)):
        lines.append(f"int {side} {var['configuration'].valueReference} {int(configuration)}")
    c_in = [v for v in ctrl.modelVariables if v.causality == "input"]
    p_in = [v for v in plant.modelVariables if v.causality == "input" and v.name in cv]
    for v in c_in:
        assert pv[v.name].causality == "output" and pv[v.name].unit == v.unit, v.name
        lines.append(f"link p2c {pv[v.name].valueReference} {v.valueReference}")
    for v in p_in:
        assert cv[v.name].causality == "output" and cv[v.name].unit == v.unit, v.name
        lines.append(f"link c2p {cv[v.name].valueReference} {v.valueReference}")
    p_in_names = {v.name for v in p_in}
    for v in plant.modelVariables:
        if v.causality == "output":
            lines.append(f"record p {v.valueReference} {v.name}")
    for v in ctrl.modelVariables:
        if v.causality == "output" and v.name not in p_in_names:
            lines.append(f"record c {v.valueReference} {v.name}")
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
