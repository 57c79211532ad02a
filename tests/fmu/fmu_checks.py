"""Checks of EcoWalker's FMUs through fmpy, a real importer (never by calling Rust directly).

usage: fmu_checks.py state|bad-calls|instances FMU_DIR
  state      save at 5 s, run to 10 s, restore, run to 10 s again: identical outputs; the serialised
             state continues identically in a new instance (FMI 2.0 and 3.0, plant and controller)
  bad-calls  every misuse of the bad-call list returns the error status with a logged message
             and leaves the host running
  instances  several instances in one process at once do not share state
  steps      variable communication steps (plant sub-stepping, controller samples inside a step)
  logging    with logging on, initialisation logs its set-up in its declared category
  dependencies  each output's declared dependencies equal what a scan finds: mid-walk, right after a
             step, each input alone is set and the outputs that move are its dependants
Exits non-zero with a message on the first failed check.
"""
import functools
import math
import os
import sys

import fmu_instance
from fmu_instance import CATEGORIES, MESSAGES


def fail(msg):
    sys.exit(f"FAILED: {msg}")


# Every instance of the checks reads its log, and the wrong platforms' FMUs are not validated.
Fmu = functools.partial(fmu_instance.Fmu, validate=False, capture=True)


STATES = {}


def expect_quiet_error(what, call):
    """`call` must fail with the error status and log a message (not printed: called many times)."""
    before = len(MESSAGES)
    try:
        call()
    except Exception as e:
        if "status 3" not in str(e):
            fail(f"{what}: unexpected exception {e}")
    else:
        fail(f"{what}: the call succeeded")
    if len(MESSAGES) == before:
        fail(f"{what}: no message was logged")


def expect_error(what, call, needle=None):
    """`call` must fail with the error status and log a message (containing `needle`)."""
    before = len(MESSAGES)
    try:
        call()
    except Exception as e:  # fmpy raises on a status above warning
        if "status 3" not in str(e) and "Failed to instantiate" not in str(e):
            fail(f"{what}: unexpected exception {e}")
    else:
        fail(f"{what}: the call succeeded")
    new = [m for s, m in MESSAGES[before:]]
    if not new:
        fail(f"{what}: no message was logged")
    if needle and not any(needle in m for m in new):
        fail(f"{what}: logged {new!r}, expected a message about {needle!r}")
    print(f"ok  {what}: {new[-1]}")


PLANT_OUT = ["left_hip_angle_rad", "right_knee_angle_rad", "left_ankle_angle_rad", "trunk_x_m",
             "left_sol_force_n", "total_electrical_power_w"]
CURRENTS = ["left_hip_current_command_a", "left_knee_current_command_a",
            "right_hip_current_command_a", "right_knee_current_command_a"]
ANGLES = ["left_hip_angle_rad", "left_knee_angle_rad", "right_hip_angle_rad", "right_knee_angle_rad"]


def loop(plant, ctrl, until):
    """The closed loop of two Fmu objects up to `until` s; returns the plant outputs at every step."""
    rows = []
    while plant.t < until - 1e-9:
        ctrl.set(ANGLES, plant.get(ANGLES))
        plant.set(CURRENTS, ctrl.get(CURRENTS))
        rows.append(plant.get(PLANT_OUT) + ctrl.get(CURRENTS))
        ctrl.step()
        plant.step()
    return rows


def initialised_pair(d, v, controller_parameters=None):
    """The plant and the controller of standard `v`, instantiated and initialised (the controller
    with `controller_parameters`, {name: value}, set first)."""
    plant = Fmu(os.path.join(d, v, "EcoWalkerPlant.fmu"), "plant")
    ctrl = Fmu(os.path.join(d, v, "EcoWalkerController.fmu"), "controller")
    for name, value in (controller_parameters or {}).items():
        ctrl.set([name], [value])
    plant.init()
    ctrl.init()
    return plant, ctrl


def check_state(d):
    for v in ("fmi2", "fmi3"):
        plant, ctrl = initialised_pair(d, v)
        loop(plant, ctrl, 5.0)
        sp, sc = plant.get_state(), ctrl.get_state()
        bp, bc = plant.serialize(sp), ctrl.serialize(sc)
        first = loop(plant, ctrl, 10.0)
        plant.set_state(sp)
        ctrl.set_state(sc)
        plant.t = ctrl.t = 5.0
        second = loop(plant, ctrl, 10.0)
        if first != second:
            fail(f"{v}: restoring the state at 5 s did not repeat the run to 10 s")
        print(f"ok  {v}: save at 5 s, run to 10 s, restore, run to 10 s: {len(first)} identical samples")
        # Round trip into new instances.
        plant2 = Fmu(os.path.join(d, v, "EcoWalkerPlant.fmu"), "plant2")
        ctrl2 = Fmu(os.path.join(d, v, "EcoWalkerController.fmu"), "controller2")
        plant2.init()
        ctrl2.init()
        plant2.set_state(plant2.deserialize(bp))
        ctrl2.set_state(ctrl2.deserialize(bc))
        plant2.t = ctrl2.t = 5.0
        third = loop(plant2, ctrl2, 10.0)
        if third != first:
            fail(f"{v}: the serialised state did not continue identically in a new instance")
        print(f"ok  {v}: serialised state ({len(bp)} + {len(bc)} bytes) continues identically in new instances")
        # A state is checked: a byte flipped anywhere, another component's state, a shortened one.
        refused = 0
        for k in range(len(bp)):
            bad = bytearray(bp)
            bad[k] ^= 0x5A
            expect_quiet_error(f"{v} plant state with byte {k} flipped", lambda: plant2.deserialize(bytes(bad)))
            refused += 1
        expect_error(f"{v} a controller's state into the plant", lambda: plant2.deserialize(bc), "not of EcoWalkerPlant")
        expect_error(f"{v} a shortened state", lambda: plant2.deserialize(bp[:-9]), "corrupt")
        print(f"ok  {v}: each of the {refused} one-byte corruptions of the plant's state is refused")
        STATES[v] = (bp, bc)
        for f in (plant, ctrl, plant2, ctrl2):
            f.free()
    # A state of one FMI version is refused by the other.
    for v, other in (("fmi2", "fmi3"), ("fmi3", "fmi2")):
        p = Fmu(os.path.join(d, other, "EcoWalkerPlant.fmu"), "plant3")
        p.init()
        expect_error(f"an {v} state into an {other} plant", lambda: p.deserialize(STATES[v][0]),
                     f"cannot be restored by an FMI {other[-1]}.0 instance")
        p.free()


def check_instances(d):
    for v in ("fmi2", "fmi3"):
        path_p = os.path.join(d, v, "EcoWalkerPlant.fmu")
        path_c = os.path.join(d, v, "EcoWalkerController.fmu")
        a, b = Fmu(path_p, "a"), Fmu(path_p, "b")
        ca, cb = Fmu(path_c, "ca"), Fmu(path_c, "cb")
        b.set_int("configuration", 2)
        cb.set_int("configuration", 2)
        for f in (a, b, ca, cb):
            f.init()
        # Interleaved: a and b step alternately; a must equal a lone run.
        ra, rb = [], []
        for _ in range(2000):
            ra += loop(a, ca, a.t + 1e-3)
            rb += loop(b, cb, b.t + 1e-3)
        lone, lc = Fmu(path_p, "lone"), Fmu(path_c, "lonec")
        lone.init()
        lc.init()
        rl = loop(lone, lc, 2.0)
        if ra != rl:
            fail(f"{v}: an instance run beside another differs from a lone run")
        if ra == rb:
            fail(f"{v}: instances with different configurations gave the same outputs")
        print(f"ok  {v}: 4 instances in one process, interleaved, do not share state")
        for f in (a, b, ca, cb, lone, lc):
            f.free()


def check_steps(d):
    """Variable communication steps: the plant sub-steps any step length; the controller commits every
    sample inside a long step. Uneven steps (0.4 ms / 1.6 ms: physics steps of 0.4 ms) are at least
    as close to a fine-step reference (25 us) as 1 ms steps (physics steps of 0.5 ms) after 0.2 s."""
    for v in ("fmi2", "fmi3"):
        path = os.path.join(d, v, "EcoWalkerPlant.fmu")
        runs = []
        for steps, dt in (([1e-3], None), ([4e-4, 1.6e-3], None), ([1e-3], 2.5e-5)):
            p = Fmu(path, "steps")
            if dt is not None:
                p.set(["protocol.physics_dt_s"], [dt])
            p.init()
            p.set(CURRENTS, [1.0, -0.5, 0.5, 0.2])
            k = 0
            while p.t < 0.2 - 1e-9:
                h = steps[k % len(steps)]
                p.f.doStep(currentCommunicationPoint=p.t, communicationStepSize=h)
                p.t += h
                k += 1
            runs.append(p.get(PLANT_OUT))
            p.free()
        err = [max(abs(a - b) for a, b in zip(r[:4], runs[2][:4])) for r in runs[:2]]
        if not all(math.isfinite(x) for x in runs[1]) or err[1] > err[0]:
            fail(f"{v}: uneven communication steps are {err[1]} from the fine reference, 1 ms steps {err[0]}")
        print(f"ok  {v}: 0.4/1.6 ms steps {err[1]:.2e} from a 25 us reference after 0.2 s, 1 ms steps {err[0]:.2e}")
        c = Fmu(os.path.join(d, v, "EcoWalkerController.fmu"), "ctrl")
        c.init()
        c.set(ANGLES, [0.0] * 4)
        c.f.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.01)
        c.t = 0.01
        # The held output is the last sample committed (at 9 ms); a new measurement at 10 ms samples anew.
        held = c.get(["left_cpg_phase_rad"])[0]
        c.set(ANGLES, [0.0] * 4)
        now = c.get(["left_cpg_phase_rad"])[0]
        omega = 2 * math.pi * 1.0
        if abs(held - 9e-3 * omega) > 1e-9 or abs(now - 10e-3 * omega) > 1e-9:
            fail(f"{v}: after one 10 ms step the phases are {held} (held) and {now} (new sample), "
                 f"expected {9e-3 * omega} and {10e-3 * omega}")
        print(f"ok  {v}: a 10 ms step commits 10 controller samples (phase {held:.5f} held, {now:.5f} at the new sample)")
        c.free()


def check_bad_calls(d):
    for v in ("fmi2", "fmi3"):
        path = os.path.join(d, v, "EcoWalkerPlant.fmu")
        cpath = os.path.join(d, v, "EcoWalkerController.fmu")
        expect_error(f"{v} wrong GUID / instantiation token", lambda: Fmu(path, "x", guid="{00000000-0000-0000-0000-000000000000}"), "neither")
        p = Fmu(path, "bad")
        expect_error(f"{v} doStep before initialisation", lambda: p.step(), "not allowed")
        expect_error(f"{v} configuration out of range", lambda: p.set_int("configuration", 7), "configuration")
        expect_error(f"{v} parameter out of range", lambda: p.set(["springs.k_sol_n_per_mm"], [-1.0]), "springs.k_sol_n_per_mm")
        expect_error(f"{v} NaN parameter", lambda: p.set(["contact.stiffness_n_per_m"], [math.nan]), "finite")
        expect_error(f"{v} exit initialisation before entering", lambda: p.f.exitInitializationMode(), "not allowed")
        p.init(stop=1.0)
        expect_error(f"{v} parameter set after initialisation", lambda: p.set(["springs.k_sol_n_per_mm"], [5.0]), "after initialisation")
        expect_error(f"{v} NaN input", lambda: p.set(["left_hip_current_command_a"], [math.nan]), "finite")
        expect_error(f"{v} infinite input", lambda: p.set(["belt_speed_mps"], [math.inf]), "finite")
        expect_error(f"{v} setting an output", lambda: p.set(["trunk_x_m"], [1.0]), "output")
        expect_error(f"{v} unknown value reference", lambda: (p.f.getFloat64 if p.fmi3 else p.f.getReal)([99999]), "unknown value reference")
        expect_error(f"{v} negative step", lambda: p.f.doStep(currentCommunicationPoint=0.0, communicationStepSize=-1e-3), "positive")
        expect_error(f"{v} zero step", lambda: p.f.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.0), "positive")
        expect_error(f"{v} wrong communication point", lambda: p.f.doStep(currentCommunicationPoint=0.5, communicationStepSize=1e-3), "not the instance's time")
        expect_error(f"{v} step past the stop time", lambda: p.f.doStep(currentCommunicationPoint=0.0, communicationStepSize=2.0), "stop time")
        # Null pointers where the standard forbids them.
        if p.fmi3:
            expect_error(f"{v} null value array", lambda: p.f.fmi3GetFloat64(p.f.component, None, 1, None, 1), "null")
            expect_error(f"{v} null FMU state", lambda: p.f.fmi3SetFMUState(p.f.component, None), "null")
            expect_error(f"{v} null doStep out-pointers", lambda: p.f.fmi3DoStep(p.f.component, 0.0, 1e-3, False, None, None, None, None), "must not be null")
        else:
            expect_error(f"{v} null value array", lambda: p.f.fmi2GetReal(p.f.component, None, 1, None), "null")
            expect_error(f"{v} null FMU state", lambda: p.f.fmi2SetFMUstate(p.f.component, None), "null")
        expect_error(f"{v} foreign serialised state", lambda: p.deserialize(b"not a state"), "not an EcoWalker FMU state")
        # The instance still works after refused calls.
        p.step()
        print(f"ok  {v} the instance still steps after the refused calls")
        p.free()
        # A diverging state: a 1 MA current limit (and a bus to drive it) and a 1 MA command spin the hip
        # beyond any physics (the integrator is implicit in every stiff element, so stiff values alone no
        # longer blow up).
        q = Fmu(path, "diverge")
        q.set(["motor.current_limit_a", "motor.bus_voltage_v"], [1e6, 1e9])
        q.init()
        q.set(["left_hip_current_command_a"], [1e6])
        def run_until_error():
            for _ in range(5000):
                q.step()
        expect_error(f"{v} diverging state", run_until_error, "diverged")
        expect_error(f"{v} doStep after the error", lambda: q.step(), "not allowed")
        q.free()


def declared_dependencies(fmu):
    """{output name: set of input names} as the model description declares them."""
    by_index = {i + 1: v for i, v in enumerate(fmu.md.modelVariables)}
    by_vr = {v.valueReference: v for v in fmu.md.modelVariables}
    out = {}
    for u in fmu.md.outputs:
        deps = u.dependencies or []
        names = set()
        for d in deps:
            # fmpy resolves dependencies to variables; older versions give indices.
            v = d if hasattr(d, "name") else (by_vr.get(d) if fmu.fmi3 else by_index.get(d))
            names.add(v.name)
        out[u.variable.name] = names
    return out


def scan(fmu, inputs, outputs, base, prepare):
    """{output: set of inputs} found by moving each input alone right after a step."""
    found = {o: set() for o in outputs}
    for name in inputs:
        prepare()
        fmu.set(inputs, [base[i] for i in inputs])
        fmu.step()
        before = fmu.get(outputs)
        value = base[name]
        fmu.set([name], [value + (0.05 if abs(value) < 1 else 0.05 * abs(value))])
        after = fmu.get(outputs)
        for o, a, b in zip(outputs, before, after):
            if a != b:
                found[o].add(name)
    return found


# A gain schedule whose factors move at every sample (one raised-cosine window over the whole cycle,
# gains down to 90 % at its middle), so that the scan sees the gain factors follow the sample that
# setting the angles takes, as it sees the references and phases do; the robot walks as with none.
MOVING_SCHEDULE = {
    f"controller.{joint}_low_gain_{key}": value
    for joint in ("hip", "knee")
    for key, value in (("start_cycles", 0.001), ("end_cycles", 0.999), ("kp_factor", 0.9), ("kd_factor", 0.9))
} | {"controller.gain_transition_cycles": 0.499}


def check_dependencies(d):
    for v in ("fmi2", "fmi3"):
        plant, ctrl = initialised_pair(d, v, MOVING_SCHEDULE)
        found = {}
        # Mid-walk, at four instants of one cycle (each foot in stance at one of them at least).
        for until in (12.0, 12.25, 12.5, 12.75):
            loop(plant, ctrl, until)
            state_p, state_c = plant.get_state(), ctrl.get_state()
            t0 = plant.t
            for fmu, state, inputs, base in (
                (plant, state_p, CURRENTS + ["belt_speed_mps"],
                 dict(zip(CURRENTS, ctrl.get(CURRENTS)), belt_speed_mps=0.3)),
                (ctrl, state_c, ANGLES, dict(zip(ANGLES, plant.get(ANGLES)))),
            ):
                outputs = [u.variable.name for u in fmu.md.outputs]

                def prepare(fmu=fmu, state=state):
                    fmu.set_state(state)
                    fmu.t = t0

                for o, ins in scan(fmu, inputs, outputs, base, prepare).items():
                    found.setdefault((fmu.md.modelName, o), set()).update(ins)
                prepare()
            plant.set(CURRENTS, [0.0] * 4)
            plant.set(["belt_speed_mps"], [0.0])
        for fmu in (plant, ctrl):
            declared = declared_dependencies(fmu)
            outputs = [u.variable.name for u in fmu.md.outputs]
            mine = {o: found[(fmu.md.modelName, o)] for o in outputs}
            wrong = {o: (sorted(declared[o]), sorted(mine[o])) for o in outputs if declared[o] != mine[o]}
            if wrong:
                fail(f"{v} {fmu.md.modelName}: declared dependencies differ from the scan (declared, found): {wrong}")
            moved = sum(1 for o in outputs if mine[o])
            print(f"ok  {v} {fmu.md.modelName}: {len(outputs)} outputs, {moved} depend on inputs, as declared")


def check_logging(d):
    """With logging on, initialisation says what it set up, in its declared category."""
    for v in ("fmi2", "fmi3"):
        for component, sets, needles in (
            ("EcoWalkerPlant", {"springs.k_sol_n_per_mm": 5.0},
             ["configuration 2 (sol)", "springs.k_sol_n_per_mm = 5 (the configuration's 6.1)",
              "physics step 0.0005 s"]),
            ("EcoWalkerController", {"controller.hip_amplitude_deg": 25.0},
             ["configuration 2 (sol)", "controller.hip_amplitude_deg = 25 (the configuration's 30)",
              "samples every 0.001 s"]),
        ):
            f = Fmu(os.path.join(d, v, f"{component}.fmu"), "logged", logging=True)
            declared = [c.name for c in f.md.logCategories]
            if "logInitialization" not in declared:
                fail(f"{v} {component}: logInitialization is not declared ({declared})")
            f.set_int("configuration", 2)
            f.set(list(sets), list(sets.values()))
            before = len(MESSAGES)
            f.init()
            said = [(c, m) for c, (s, m) in zip(CATEGORIES[before:], MESSAGES[before:])]
            setup = [m for c, m in said if c == "logInitialization"]
            if len(setup) != 1 or not all(n in setup[0] for n in needles):
                fail(f"{v} {component}: initialisation logged {said!r}, expected {needles!r}")
            print(f"ok  {v} {component}: {setup[0]}")
            f.free()
        # Without logging on, nothing but errors is said.
        f = Fmu(os.path.join(d, v, "EcoWalkerPlant.fmu"), "quiet")
        before = len(MESSAGES)
        f.init()
        if len(MESSAGES) != before:
            fail(f"{v}: logging off, yet initialisation logged {MESSAGES[before:]!r}")
        f.free()


def main():
    mode, d = sys.argv[1], sys.argv[2]
    {"state": check_state, "bad-calls": check_bad_calls, "instances": check_instances, "steps": check_steps,
     "dependencies": check_dependencies, "logging": check_logging}[mode](d)


if __name__ == "__main__":
    main()
