#!/usr/bin/env python3
"""A rear impact of HYOID 1.2 computed by OpenSim's own forward simulation
(its Manager), for neckload's dynamics under a pulse on T1
(tests/hyoid_muscles.rs).

Run once, by hand, with OpenSim 4.6 from PyPI (Python 3.11):

    python3.11 -m venv /tmp/osimenv
    /tmp/osimenv/bin/pip install opensim==4.6
    /tmp/osimenv/bin/python tests/reference/hyoid/make_pulse_reference.py \
        ../shared/models/hyoid-1.2/HYOID_1.2_ScaledStrenght_UpdatedInertia.osim

It writes, committed, tests/reference/hyoid/pulse.json. T1 (welded to
ground in the file) accelerated forward by a half-sine of 3.6 G for
100 ms (Δv 8.1 km/h, JARI's sled) is, in T1's frame, a uniform field: on
every body with mass a PrescribedForce of −m a(t) along ground x at its
centre of mass (a(t) a PiecewiseLinearFunction sampled every 0.1 ms), with
gravity as the file has it. From neutral at rest, the bushings on, for
300 ms, every 5 ms the six independent coordinates, under

- "rear8_muscles_off": every muscle's force off;
- "rear8_excitation_0.05": every muscle a Millard2012EquilibriumMuscle
  with a rigid tendon (ignore_tendon_compliance true) and its activation
  dynamics, its excitation held at 0.05 (its default activation) by a
  PrescribedController.

Units are OpenSim's: seconds, radians. Gravity 9.80665 m/s².
"""
import json
import math
import os
import sys

import opensim as osim

G = 9.80665
INDEPENDENT = ["pitch1", "roll1", "yaw1", "pitch2", "roll2", "yaw2"]
PEAK_G, PULSE_S, DURATION_S = 3.6, 0.1, 0.3
SAMPLE_S = 1e-4
DT_OUT = 0.005
ACCURACY = 1e-9


def pulse_function(mass):
    """−m a(t) along x (N), sampled every 0.1 ms, 0 after the pulse."""
    f = osim.PiecewiseLinearFunction()
    n = int(round(PULSE_S / SAMPLE_S))
    for k in range(n + 1):
        t = k * SAMPLE_S
        f.addPoint(t, -mass * PEAK_G * G * math.sin(math.pi * t / PULSE_S))
    f.addPoint(DURATION_S + 1.0, 0.0)
    return f


def motion(path, excitation):
    model = osim.Model(path)
    bodies = model.getBodySet()
    for i in range(bodies.getSize()):
        b = bodies.get(i)
        if b.getMass() <= 0.0:
            continue
        pf = osim.PrescribedForce("pulse_" + b.getName(), b)
        pf.setForceIsInGlobalFrame(True)
        pf.setPointIsInGlobalFrame(False)
        c = b.getMassCenter()
        pf.setForceFunctions(pulse_function(b.getMass()), osim.Constant(0.0), osim.Constant(0.0))
        pf.setPointFunctions(osim.Constant(c.get(0)), osim.Constant(c.get(1)), osim.Constant(c.get(2)))
        model.addForce(pf)
    muscles = model.getMuscles()
    if excitation is not None:
        ctrl = osim.PrescribedController()
        for i in range(muscles.getSize()):
            m = osim.Millard2012EquilibriumMuscle.safeDownCast(muscles.get(i))
            m.set_ignore_tendon_compliance(True)
            m.set_ignore_activation_dynamics(False)
            ctrl.addActuator(m)
            ctrl.prescribeControlForActuator(m.getName(), osim.Constant(excitation))
        model.addController(ctrl)
    state = model.initSystem()
    if excitation is None:
        for i in range(muscles.getSize()):
            muscles.get(i).setAppliesForce(state, False)
    else:
        for i in range(muscles.getSize()):
            muscles.get(i).setActivation(state, excitation)
    cs = model.getCoordinateSet()
    for i in range(cs.getSize()):
        c = cs.get(i)
        if not c.getLocked(state):
            c.setValue(state, 0.0, False)
            c.setSpeedValue(state, 0.0)
    model.assemble(state)
    manager = osim.Manager(model)
    manager.setIntegratorAccuracy(ACCURACY)
    state.setTime(0.0)
    manager.initialize(state)
    times, coords = [], {n: [] for n in INDEPENDENT}
    for k in range(int(round(DURATION_S / DT_OUT)) + 1):
        t = k * DT_OUT
        if k > 0:
            state = manager.integrate(t)
        times.append(t)
        for n in INDEPENDENT:
            coords[n].append(cs.get(n).getValue(state))
    return {"excitation": excitation, "peak_g": PEAK_G, "pulse_s": PULSE_S,
            "time_s": times, "coordinates_rad": coords}


def main(path):
    out = {
        "source": "OpenSim " + osim.GetVersionAndDate() + ", Manager, accuracy "
                  + str(ACCURACY) + ", from " + os.path.basename(path)
                  + "; the pulse as PrescribedForces, sampled every 0.1 ms",
        "gravity_m_s2": G,
        "cases": {
            "rear8_muscles_off": motion(path, None),
            "rear8_excitation_0.05": motion(path, 0.05),
        },
    }
    here = os.path.dirname(os.path.abspath(__file__))
    with open(os.path.join(here, "pulse.json"), "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main(sys.argv[1])
