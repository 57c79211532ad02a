"""Checks the downloadable FMU set the way a user of the FMUs would meet it, in a virtual environment
with only fmpy installed: every FMU validates and carries every platform; the SSP names both FMUs;
and the FMI 2.0 and FMI 3.0 pairs each walk a closed loop.

usage: dist_check.py DIST_DIR SECONDS
Prints one line per check; exits non-zero on the first failure.
"""
import sys
import tempfile
import zipfile

from fmpy import extract, instantiate_fmu, read_model_description
from fmpy.ssp.ssd import read_ssd
from fmpy.validation import validate_fmu

dist, seconds = sys.argv[1], float(sys.argv[2])
# The FMUs' unpacked files (and fmpy's validation's), removed when the script ends.
unpacked = tempfile.TemporaryDirectory()
tempfile.tempdir = unpacked.name
BINARIES = {"2": {"linux64", "win64"}, "3": {"x86_64-linux", "x86_64-windows", "aarch64-linux"}}

for standard in ("2", "3"):
    for name in ("EcoWalkerPlant", "EcoWalkerController"):
        path = f"{dist}/fmi{standard}/{name}.fmu"
        problems = validate_fmu(path)
        assert not problems, f"{path}: {problems}"
        with zipfile.ZipFile(path) as z:
            folders = {n.split("/")[1] for n in z.namelist() if n.startswith("binaries/") and n.count("/") >= 2}
        assert folders == BINARIES[standard], f"{path}: binaries for {sorted(folders)}"
        print(f"fmi{standard}/{name}.fmu: valid, binaries for {', '.join(sorted(folders))}")

ssd = read_ssd(f"{dist}/EcoWalker.ssp")
sources = sorted(c.source for c in ssd.system.elements)
assert sources == ["resources/EcoWalkerController.fmu", "resources/EcoWalkerPlant.fmu"], sources
print(f"EcoWalker.ssp: {len(ssd.system.connections)} connections between {', '.join(sources)}")


def load(standard, name):
    path = f"{dist}/fmi{standard}/EcoWalker{name}.fmu"
    md = read_model_description(path)
    fmu = instantiate_fmu(extract(path, f"{unpacked.name}/fmi{standard}-{name}"), md)
    if standard == "2":
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
    else:
        fmu.enterInitializationMode(startTime=0.0)
    fmu.exitInitializationMode()
    inputs = {v.name for v in md.modelVariables if v.causality == "input"}
    return fmu, {v.name: v.valueReference for v in md.modelVariables}, inputs


for standard in ("2", "3"):
    (ctrl, c_vr, c_in), (plant, p_vr, p_in) = load(standard, "Controller"), load(standard, "Plant")
    get = (lambda f, v: f.getReal(v)) if standard == "2" else (lambda f, v: f.getFloat64(v))
    put = (lambda f, v, x: f.setReal(v, x)) if standard == "2" else (lambda f, v, x: f.setFloat64(v, x))
    sensed, commanded = sorted(c_in), sorted(p_in & set(c_vr))
    assert sensed and commanded, (sensed, commanded)
    lowest = 1.0
    for k in range(int(round(seconds * 1000))):
        put(ctrl, [c_vr[n] for n in sensed], get(plant, [p_vr[n] for n in sensed]))
        put(plant, [p_vr[n] for n in commanded], get(ctrl, [c_vr[n] for n in commanded]))
        for fmu in (ctrl, plant):
            fmu.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)
        lowest = min(lowest, get(plant, [p_vr["trunk_z_m"]])[0])
    x = get(plant, [p_vr["trunk_x_m"]])[0]
    for fmu in (ctrl, plant):
        fmu.terminate()
        fmu.freeInstance()
    print(f"fmi{standard} closed loop: {seconds:g} s, trunk x {x:.3f} m, lowest trunk height {lowest:.3f} m")
