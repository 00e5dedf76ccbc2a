#!/usr/bin/env python3
"""Reference motions of HYOID 1.2 computed by OpenSim's own forward
simulation (its Manager), for neckload's chain dynamics
(core::chain::dynamics, tests/hyoid_dynamics.rs).

Run once, by hand, with OpenSim 4.6 from PyPI (Python 3.11):

    python3.11 -m venv /tmp/osimenv
    /tmp/osimenv/bin/pip install opensim==4.6
    /tmp/osimenv/bin/python tests/reference/hyoid/make_dynamics_reference.py \
        ../shared/models/hyoid-1.2/HYOID_1.2_ScaledStrenght_UpdatedInertia.osim

It writes, committed, tests/reference/hyoid/dynamics.json: from neutral at
rest, with every muscle's force off (appliesForce false) and the bushings
on (stiffness and damping), the six independent coordinates every 5 ms
under

- "gravity": the file's gravity alone, for 200 ms;
- "step_forward_3.6g": T1 accelerated forward at 3.6 G from t = 0 — a
  rear impact's pulse as a step, which OpenSim takes as a constant
  gravity of (-3.6 g, -g, 0) in ground (x forward, y up) — for 100 ms.

Units are OpenSim's: seconds, radians. Standard gravity 9.80665 m/s².
"""
import json
import os
import sys

import opensim as osim

G = 9.80665
INDEPENDENT = ["pitch1", "roll1", "yaw1", "pitch2", "roll2", "yaw2"]
CASES = [
    ("gravity", 0.0, 0.2),
    ("step_forward_3.6g", 3.6, 0.1),
]
DT_OUT = 0.005
ACCURACY = 1e-9


def motion(path, forward_g, duration):
    model = osim.Model(path)
    model.setGravity(osim.Vec3(-forward_g * G, -G, 0.0))
    state = model.initSystem()
    fs = model.getForceSet()
    kept = []
    for i in range(fs.getSize()):
        f = fs.get(i)
        on = f.getConcreteClassName() == "BushingForce"
        f.setAppliesForce(state, on)
        if on:
            kept.append(f.getName())
    cs = model.getCoordinateSet()
    for i in range(cs.getSize()):
        c = cs.get(i)
        if not c.getLocked(state):
            c.setValue(state, 0.0, False)
            c.setSpeedValue(state, 0.0)
    model.assemble(state)
    model.realizeVelocity(state)
    manager = osim.Manager(model)
    manager.setIntegratorAccuracy(ACCURACY)
    state.setTime(0.0)
    manager.initialize(state)
    times, coords = [], {n: [] for n in INDEPENDENT}
    steps = int(round(duration / DT_OUT))
    for k in range(steps + 1):
        t = k * DT_OUT
        if k > 0:
            state = manager.integrate(t)
        times.append(t)
        for n in INDEPENDENT:
            coords[n].append(cs.get(n).getValue(state))
    return {"forward_g": forward_g, "time_s": times, "coordinates_rad": coords,
            "forces_on": kept}


def main(path):
    out = {
        "source": "OpenSim " + osim.GetVersionAndDate() + ", Manager, accuracy "
                  + str(ACCURACY) + ", from " + os.path.basename(path),
        "gravity_m_s2": G,
        "cases": {name: motion(path, g, d) for name, g, d in CASES},
    }
    here = os.path.dirname(os.path.abspath(__file__))
    with open(os.path.join(here, "dynamics.json"), "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main(sys.argv[1])
