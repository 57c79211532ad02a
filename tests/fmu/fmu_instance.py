"""One co-simulation FMU instance, FMI 2.0 or 3.0, through fmpy: the calls the test scripts make
(fmpy_loop.py's closed loop, fmu_checks.py's checks), in one place.

With `capture=True` the FMU's log messages are kept in MESSAGES (status, text) and CATEGORIES
instead of printed, for the checks that read them.
"""
import sys
from ctypes import byref

import private_tmpdir  # noqa: F401  (first: the importers' temporary files go into its directory)
from fmpy import extract, read_model_description
from fmpy.fmi2 import (FMU2Slave, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                       fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)
from fmpy.fmi3 import FMU3Slave

MESSAGES = []
CATEGORIES = []


def _log2(env, name, status, category, message):
    MESSAGES.append((status, message.decode() if message else ""))
    CATEGORIES.append(category.decode() if category else "")


def _log3(env, status, category, message):
    MESSAGES.append((status, message.decode() if message else ""))
    CATEGORIES.append(category.decode() if category else "")


_CALLBACKS2 = None


def _callbacks2():
    """FMI 2.0's callback struct with the capturing logger (made once: the FMUs keep its address)."""
    global _CALLBACKS2
    if _CALLBACKS2 is None:
        from fmpy import calloc, free
        from fmpy.logging import addLoggerProxy
        cb = fmi2CallbackFunctions()
        cb.logger = fmi2CallbackLoggerTYPE(_log2)
        cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(byref(cb))
        _CALLBACKS2 = cb
    return _CALLBACKS2


class Fmu:
    """One instance of the FMU at `path`, instantiated; its fmpy slave is `f`."""

    def __init__(self, path, name="instance", guid=None, logging=False, validate=True, capture=False):
        self.path, self.name = path, name
        self.options = dict(guid=guid, logging=logging, validate=validate, capture=capture)
        self.md = read_model_description(path, validate=validate)
        self.fmi3 = self.md.fmiVersion.startswith("3")
        self.dir = extract(path)
        cls = FMU3Slave if self.fmi3 else FMU2Slave
        self.f = cls(guid=guid or self.md.guid, unzipDirectory=self.dir,
                     modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        if not capture:
            self.f.instantiate(loggingOn=logging)
        elif self.fmi3:
            self.f.instantiate(loggingOn=logging, logMessage=_log3)
        else:
            self.f.instantiate(callbacks=_callbacks2(), loggingOn=logging)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.var = {v.name: v for v in self.md.modelVariables}
        self.t = 0.0

    def outputs(self):
        return [v.name for v in self.md.modelVariables if v.causality == "output"]

    def inputs(self):
        return [v.name for v in self.md.modelVariables if v.causality == "input"]

    def init(self, stop=None):
        if self.fmi3:
            self.f.enterInitializationMode(startTime=0.0, stopTime=stop)
        else:
            self.f.setupExperiment(startTime=0.0, stopTime=stop)
            self.f.enterInitializationMode()
        self.f.exitInitializationMode()

    def get_vr(self, vrs):
        return self.f.getFloat64(vrs) if self.fmi3 else self.f.getReal(vrs)

    def set_vr(self, vrs, values):
        (self.f.setFloat64 if self.fmi3 else self.f.setReal)(vrs, values)

    def get(self, names):
        return self.get_vr([self.vr[n] for n in names])

    def set(self, names, values):
        self.set_vr([self.vr[n] for n in names], values)

    def set_int(self, name, v):
        (self.f.setInt32 if self.fmi3 else self.f.setInteger)([self.vr[name]], [v])

    def set_parameters(self, values):
        """Sets every parameter `values` (name: value) names; `configuration` first, as the FMU
        wants it (the others then override it). Returns how many."""
        for name in sorted(values, key=lambda n: n != "configuration"):
            v = self.var.get(name)
            if v is None or v.causality != "parameter":
                sys.exit(f"{self.name}: no parameter {name}")
            value = values[name]
            if v.type in ("Real", "Float64"):
                self.set_vr([v.valueReference], [float(value)])
            elif v.type in ("Integer", "Int32"):
                self.set_int(v.name, int(value))
            elif v.type == "Boolean":
                self.f.setBoolean([v.valueReference], [bool(value)])
            else:
                sys.exit(f"{v.name}: parameter of type {v.type} not handled")
        return len(values)

    def step(self, h=1e-3):
        self.f.doStep(currentCommunicationPoint=self.t, communicationStepSize=h)
        self.t += h

    def get_state(self):
        return self.f.getFMUState() if self.fmi3 else self.f.getFMUstate()

    def set_state(self, s):
        (self.f.setFMUState if self.fmi3 else self.f.setFMUstate)(s)

    def free_state(self, s):
        (self.f.freeFMUState if self.fmi3 else self.f.freeFMUstate)(s)

    def serialize(self, s):
        return self.f.serializeFMUState(s) if self.fmi3 else self.f.serializeFMUstate(s)

    def deserialize(self, b):
        return self.f.deserializeFMUState(b) if self.fmi3 else self.f.deSerializeFMUstate(b)

    def serialized_state(self):
        """The instance's state now, serialised."""
        state = self.get_state()
        data = self.serialize(state)
        self.free_state(state)
        return data

    def restore(self, data):
        """Sets a serialised state."""
        state = self.deserialize(data)
        self.set_state(state)
        self.free_state(state)

    def restarted(self, stop):
        """A new instance of the same FMU in this one's serialised state; this one is freed."""
        data = self.serialized_state()
        self.f.terminate()
        self.f.freeInstance()
        fresh = Fmu(self.path, self.name, **self.options)
        fresh.init(stop)
        fresh.restore(data)
        return fresh

    def free(self):
        self.f.freeInstance()
