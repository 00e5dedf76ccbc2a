#!/usr/bin/env python3
"""Reference motions of HYOID 1.2 with its muscles acting, computed by
OpenSim's own forward simulation (its Manager), for neckload's muscle
dynamics (core::chain::muscle_dynamics, tests/hyoid_motion.rs).

Run once, by hand, with OpenSim 4.6 from PyPI (Python 3.11):

    python3.11 -m venv /tmp/osimenv
    /tmp/osimenv/bin/pip install opensim==4.6
    /tmp/osimenv/bin/python tests/reference/hyoid/make_muscle_dynamics_reference.py \
        ../shared/models/hyoid-1.2/HYOID_1.2_ScaledStrenght_UpdatedInertia.osim

It writes, committed, tests/reference/hyoid/muscle_dynamics.json: from
neutral at rest, the bushings on (stiffness and damping), every muscle a
Millard2012EquilibriumMuscle with a rigid tendon (ignore_tendon_compliance
true; the file asks for compliant ones) and its activation dynamics, its
excitation held by a PrescribedController, its activation starting at the
file's default_activation; every 5 ms the six independent coordinates and
every muscle's activation and tendon force, under

- "excitation_0.2": every excitation 0.2, gravity alone, 200 ms;
- "excitation_0.05_step_forward_3.6g": every excitation 0.05, T1
  accelerated forward at 3.6 G from t = 0 (a constant gravity of
  (-3.6 g, -g, 0) in ground), 100 ms.

Units are OpenSim's: seconds, radians, newtons. Gravity 9.80665 m/s².
"""
import json
import os
import sys

import opensim as osim

G = 9.80665
INDEPENDENT = ["pitch1", "roll1", "yaw1", "pitch2", "roll2", "yaw2"]
CASES = [
    ("excitation_0.2", 0.2, 0.0, 0.2),
    ("excitation_0.05_step_forward_3.6g", 0.05, 3.6, 0.1),
]
DT_OUT = 0.005
ACCURACY = 1e-9


def motion(path, excitation, forward_g, duration):
    model = osim.Model(path)
    model.setGravity(osim.Vec3(-forward_g * G, -G, 0.0))
    muscles = model.getMuscles()
    ctrl = osim.PrescribedController()
    names = []
    for i in range(muscles.getSize()):
        m = osim.Millard2012EquilibriumMuscle.safeDownCast(muscles.get(i))
        m.set_ignore_tendon_compliance(True)
        m.set_ignore_activation_dynamics(False)
        ctrl.addActuator(m)
        ctrl.prescribeControlForActuator(m.getName(), osim.Constant(excitation))
        names.append(m.getName())
    model.addController(ctrl)
    state = model.initSystem()
    cs = model.getCoordinateSet()
    for i in range(cs.getSize()):
        c = cs.get(i)
        if not c.getLocked(state):
            c.setValue(state, 0.0, False)
            c.setSpeedValue(state, 0.0)
    start = {}
    for i in range(muscles.getSize()):
        m = osim.Millard2012EquilibriumMuscle.safeDownCast(muscles.get(i))
        a0 = m.get_default_activation()
        m.setActivation(state, a0)
        start[m.getName()] = a0
    model.assemble(state)
    manager = osim.Manager(model)
    manager.setIntegratorAccuracy(ACCURACY)
    state.setTime(0.0)
    manager.initialize(state)
    times = []
    coords = {n: [] for n in INDEPENDENT}
    act = {n: [] for n in names}
    force = {n: [] for n in names}
    steps = int(round(duration / DT_OUT))
    for k in range(steps + 1):
        t = k * DT_OUT
        if k > 0:
            state = manager.integrate(t)
        model.realizeDynamics(state)
        times.append(t)
        for n in INDEPENDENT:
            coords[n].append(cs.get(n).getValue(state))
        for i in range(muscles.getSize()):
            m = muscles.get(i)
            act[m.getName()].append(m.getActivation(state))
            force[m.getName()].append(m.getTendonForce(state))
    return {"excitation": excitation, "forward_g": forward_g,
            "start_activation": start, "time_s": times,
            "coordinates_rad": coords, "activation": act,
            "tendon_force_n": force}


def main(path):
    out = {
        "source": "OpenSim " + osim.GetVersionAndDate() + ", Manager, accuracy "
                  + str(ACCURACY) + ", from " + os.path.basename(path)
                  + "; rigid tendons (ignore_tendon_compliance true)",
        "gravity_m_s2": G,
        "cases": {name: motion(path, u, g, d) for name, u, g, d in CASES},
    }
    here = os.path.dirname(os.path.abspath(__file__))
    with open(os.path.join(here, "muscle_dynamics.json"), "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main(sys.argv[1])
