"""EcoWalker's controller and plant FMUs (FMI 2.0) in a closed loop with fmpy, 20 s in 1 ms steps.
Usage: python3 fmpy_closed_loop.py FOLDER (the one holding EcoWalkerController.fmu and EcoWalkerPlant.fmu)"""
import sys, tempfile
from fmpy import extract, instantiate_fmu, read_model_description
unpacked = tempfile.TemporaryDirectory()  # the FMUs' files, removed when the script ends
def load(name):
    md = read_model_description(f"{sys.argv[1]}/EcoWalker{name}.fmu")
    fmu = instantiate_fmu(extract(f"{sys.argv[1]}/EcoWalker{name}.fmu", f"{unpacked.name}/{name}"), md)
    fmu.setupExperiment(startTime=0.0); fmu.enterInitializationMode(); fmu.exitInitializationMode()
    return fmu, {v.name: v.valueReference for v in md.modelVariables}, {v.name for v in md.modelVariables if v.causality == "input"}
(ctrl, c_vr, c_in), (plant, p_vr, p_in) = load("Controller"), load("Plant")
sensed, commanded = sorted(c_in), sorted(p_in & set(c_vr))  # the joints' angles and rates; the motors' currents
trunk_x = []
for k in range(20000):
    ctrl.setReal([c_vr[n] for n in sensed], plant.getReal([p_vr[n] for n in sensed]))
    plant.setReal([p_vr[n] for n in commanded], ctrl.getReal([c_vr[n] for n in commanded]))
    for fmu in (ctrl, plant):
        fmu.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)
    trunk_x.append(plant.getReal([p_vr["trunk_x_m"]])[0])
print(f"walked {trunk_x[-1] - trunk_x[9999]:.2f} m in the last 10 s ({(trunk_x[-1] - trunk_x[9999]) / 10:.3f} m/s)")
