#!/usr/bin/env python3
"""The 1991 model exported to OpenSim, measured by OpenSim 4.6.

Run once, by hand, with OpenSim 4.6 from PyPI (Python 3.11), after
`cargo build`:

    python3.11 -m venv /tmp/osimenv && /tmp/osimenv/bin/pip install opensim==4.6
    /tmp/osimenv/bin/python tests/reference/osim_export/make_export_reference.py target/debug/neckload

It exports the model twice (`neckload export-osim`, and `--paths paper`
without the wrap surfaces), loads each with OpenSim, and at seeded poses
sets β, α, γ, every coupled coordinate to its CoordinateCouplerConstraint's
function of them (OpenSim's own evaluation), and records in
tests/reference/osim_export/opensim.json: each body's origin and rotation
in ground, each muscle's length and its moment arm about β, α and γ
(OpenSim's computeMomentArm, which takes the coupler constraints into
account). The exported files are committed beside it
(snijders1991_wrapped.osim, snijders1991_paper.osim): tests/osim_export.rs
checks that export-osim still writes those bytes, then compares neckload's
own kinematics and paths with these numbers. Units: metres, radians.
"""
import shutil
import json
import math
import os
import random
import subprocess
import sys

import opensim as osim

SEED = 1991
POSES = 16
ANGLES = ["beta", "alpha", "gamma"]
# The model's own bodies (the massless ones between a joint's motions left out).
MODEL_BODIES = ["thorax", "OE", "C2", "C1", "C0"]
# Breakpoints of the coupling laws in β (degrees): poses keep 1° from them,
# where the laws' slopes jump and a moment arm has two values.
BREAKS = [0.0, 8.0]


def poses(ranges):
    rng = random.Random(SEED)
    out = [(0.0, 0.0, 0.0), (30.0, 0.0, 0.0), (-40.0, 0.0, 0.0), (4.0, 20.0, 0.0), (-20.0, 0.0, 50.0)]
    while len(out) < POSES:
        p = tuple(round(0.8 * rng.uniform(*ranges[a]), 3) for a in ANGLES)
        if all(abs(p[0] - b) > 1.0 for b in BREAKS):
            out.append(p)
    return out


def measure(path, pose_list):
    model = osim.Model(path)
    state = model.initSystem()
    coords = model.getCoordinateSet()
    couplers = []
    cs = model.getConstraintSet()
    for i in range(cs.getSize()):
        c = osim.CoordinateCouplerConstraint.safeDownCast(cs.get(i))
        couplers.append((c.getDependentCoordinateName(), c.getIndependentCoordinateNames().get(0),
                         c.getFunction()))
    out = []
    for p in pose_list:
        for a, v in zip(ANGLES, p):
            coords.get(a).setValue(state, math.radians(v), False)
        for dep, ind, f in couplers:
            x = osim.Vector(1, coords.get(ind).getValue(state))
            coords.get(dep).setValue(state, f.calcValue(x), False)
        model.realizePosition(state)
        bodies = {}
        for i in range(model.getBodySet().getSize()):
            b = model.getBodySet().get(i)
            t = b.getTransformInGround(state)
            r = t.R()
            if b.getName() not in MODEL_BODIES:
                continue
            bodies[b.getName()] = {
                "origin_m": [t.p().get(k) for k in range(3)],
                "rotation": [[r.get(row, col) for col in range(3)] for row in range(3)],
            }
        muscles = {}
        for i in range(model.getMuscles().getSize()):
            mu = model.getMuscles().get(i)
            muscles[mu.getName()] = {
                "length_m": mu.getLength(state),
                "moment_arm_m": {a: mu.computeMomentArm(state, coords.get(a)) for a in ANGLES},
            }
        out.append({"pose_deg": list(p), "bodies": bodies, "muscles": muscles})
    return out


def main(cli):
    ranges = {"beta": (-89.0, 45.0), "alpha": (-55.0, 55.0), "gamma": (-98.0, 98.0)}
    pose_list = poses(ranges)
    result = {"opensim": osim.GetVersionAndDate(), "files": {}}
    here = os.path.dirname(os.path.abspath(__file__))
    for name, args in (("wrapped", []), ("paper", ["--paths", "paper"])):
        file = f"snijders1991_{name}.osim"
        path = os.path.join(here, file)
        subprocess.run([cli, *args, "export-osim", path], check=True, capture_output=True)
        result["files"][name] = {"args": args, "file": file, "poses": measure(path, pose_list)}
    with open(os.path.join(here, "opensim.json"), "w") as f:
        json.dump(result, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main(sys.argv[1])
