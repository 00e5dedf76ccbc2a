#!/usr/bin/env python3
"""Reference data for neckload's HYOID 1.2 model, computed by OpenSim itself.

Run once, by hand, with OpenSim 4.6 from PyPI (Python 3.11):

    python3.11 -m venv /tmp/osimenv
    /tmp/osimenv/bin/pip install opensim==4.6
    /tmp/osimenv/bin/python tests/reference/hyoid/make_reference.py \
        ../shared/models/hyoid-1.2/HYOID_1.2_ScaledStrenght_UpdatedInertia.osim

It writes tests/reference/hyoid/kinematics.json (committed), so that
`cargo test` needs no Python: at seeded poses of the six independent
coordinates, OpenSim's placement of every body in ground, every muscle's
length and its moment arm about each independent coordinate, and the
generalised forces of gravity and of the bushings on every mobility.
Units are OpenSim's: metres, radians, newtons, newton-metres.
"""
import json
import random
import sys
import time

import opensim as osim

SEED = 1991
RANDOM_POSES = 24
INDEPENDENT = ["pitch1", "roll1", "yaw1", "pitch2", "roll2", "yaw2"]


def poses(model):
    """Neutral, each independent coordinate at each end of its range, and
    seeded uniform samples of all six at once."""
    cs = model.getCoordinateSet()
    ranges = {n: (cs.get(n).getRangeMin(), cs.get(n).getRangeMax()) for n in INDEPENDENT}
    out = [dict.fromkeys(INDEPENDENT, 0.0)]
    for n in INDEPENDENT:
        for end in ranges[n]:
            p = dict.fromkeys(INDEPENDENT, 0.0)
            p[n] = end
            out.append(p)
    rng = random.Random(SEED)
    for _ in range(RANDOM_POSES):
        out.append({n: rng.uniform(*ranges[n]) for n in INDEPENDENT})
    return out


def set_pose(model, state, pose):
    """The independent coordinates as given, every dependent one from its
    coupler (the constraint is then satisfied exactly), the locked ones at
    their defaults."""
    cs = model.getCoordinateSet()
    for n, v in pose.items():
        cs.get(n).setValue(state, v, False)
    constraints = model.getConstraintSet()
    for i in range(constraints.getSize()):
        c = osim.CoordinateCouplerConstraint.safeDownCast(constraints.get(i))
        if c is None:
            continue
        names = c.getIndependentCoordinateNames()
        x = osim.Vector(names.getSize(), 0.0)
        for k in range(names.getSize()):
            x.set(k, cs.get(names.get(k)).getValue(state))
        cs.get(c.getDependentCoordinateName()).setValue(
            state, c.getFunction().calcValue(x), False)
    model.realizeVelocity(state)


def generalised_forces(model, state):
    """The mobility forces OpenSim's inverse dynamics needs at zero speed and
    acceleration to hold the pose against the model's enabled forces."""
    solver = osim.InverseDynamicsSolver(model)
    udot = osim.Vector(state.getNU(), 0.0)
    tau = solver.solve(state, udot)
    return [tau.get(i) for i in range(tau.size())]


def with_forces(model, state, enabled):
    fs = model.getForceSet()
    for i in range(fs.getSize()):
        f = fs.get(i)
        kind = f.getConcreteClassName()
        if kind in ("PointActuator", "TorqueActuator"):
            continue
        f.setAppliesForce(state, kind in enabled)
    model.realizeVelocity(state)


def main(path):
    model = osim.Model(path)
    state = model.initSystem()
    cs = model.getCoordinateSet()
    mobilities = [cs.get(i).getName() for i in range(cs.getSize())]
    bodies = model.getBodySet()
    muscles = model.getMuscles()
    records = []
    t_kin = 0.0
    for pose in poses(model):
        set_pose(model, state, pose)
        t0 = time.perf_counter()
        placements = {}
        for i in range(bodies.getSize()):
            b = bodies.get(i)
            x = b.getTransformInGround(state)
            r = x.R()
            p = x.p()
            placements[b.getName()] = {
                "rotation": [[r.get(a, c) for c in range(3)] for a in range(3)],
                "origin_m": [p.get(a) for a in range(3)],
            }
        lengths = {}
        arms = {}
        for i in range(muscles.getSize()):
            mu = muscles.get(i)
            lengths[mu.getName()] = mu.getLength(state)
            arms[mu.getName()] = [mu.computeMomentArm(state, cs.get(n)) for n in INDEPENDENT]
        t_kin += time.perf_counter() - t0
        with_forces(model, state, ())
        tau_none = generalised_forces(model, state)
        with_forces(model, state, ("BushingForce",))
        tau_bushing = generalised_forces(model, state)
        with_forces(model, state, ("BushingForce", "Millard2012EquilibriumMuscle"))
        records.append({
            "coordinates": {n: cs.get(n).getValue(state) for n in mobilities},
            "placements": placements,
            "lengths_m": lengths,
            "moment_arms_m": arms,
            # Inverse dynamics at rest: the mobility forces that hold the pose
            # against gravity alone, and against gravity and the bushings.
            "held_gravity": tau_none,
            "held_gravity_bushings": tau_bushing,
        })
    out = {
        "source": "OpenSim %s, %s" % (osim.GetVersionAndDate(), path.split("/")[-1]),
        "script": "tests/reference/hyoid/make_reference.py",
        "seed": SEED,
        "independent": INDEPENDENT,
        "mobilities": mobilities,
        "muscles": [muscles.get(i).getName() for i in range(muscles.getSize())],
        "poses": records,
        "opensim_seconds_per_pose": t_kin / len(records),
    }
    with open("tests/reference/hyoid/kinematics.json", "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")
    print("%d poses; OpenSim took %.2f ms per pose (placements, lengths, moment arms)"
          % (len(records), 1e3 * t_kin / len(records)))


if __name__ == "__main__":
    main(sys.argv[1])
