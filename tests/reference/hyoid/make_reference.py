#!/usr/bin/env python3
"""Reference data for neckload's HYOID 1.2 model, computed by OpenSim itself.

Run once, by hand, with OpenSim 4.6 from PyPI (Python 3.11):

    python3.11 -m venv /tmp/osimenv
    /tmp/osimenv/bin/pip install opensim==4.6
    /tmp/osimenv/bin/python tests/reference/hyoid/make_reference.py \
        ../shared/models/hyoid-1.2/HYOID_1.2_ScaledStrenght_UpdatedInertia.osim

It writes, committed, so that `cargo test` needs no Python:

- tests/reference/hyoid/kinematics.json: at seeded poses of the six
  independent coordinates, OpenSim's placement of every body in ground,
  every muscle's length and its moment arm about each independent
  coordinate, and the generalised forces of gravity and of the bushings
  on every mobility;
- tests/reference/hyoid/static_optimisation.json: the active
  force-length curve sampled, and at a few poses OpenSim's
  StaticOptimization (sum of squared activations, muscle physiology on)
  and JointReaction analyses, with each muscle's force at full
  activation;
- tests/reference/hyoid/passive.json: the passive fibre force-length
  curve sampled, and every muscle's passive fibre force at the same
  poses with a rigid tendon.

Units are OpenSim's: metres, radians, newtons, newton-metres.
"""
import os
import tempfile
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
        json.dump(out, f, indent=0)
        f.write("\n")
    print("%d poses; OpenSim took %.2f ms per pose (placements, lengths, moment arms)"
          % (len(records), 1e3 * t_kin / len(records)))


# Poses for static optimisation: neutral, flexed, extended, bent, turned,
# and two combined (radians).
SO_POSES = [
    {},
    {"pitch2": -0.35, "pitch1": -0.1},
    {"pitch2": 0.4, "pitch1": 0.2},
    {"roll2": 0.3},
    {"yaw1": 0.4, "yaw2": 0.2},
    {"pitch2": -0.2, "roll2": 0.15, "yaw1": -0.3, "pitch1": 0.05},
    {"pitch2": 0.25, "roll2": -0.2, "yaw2": 0.3, "roll1": 0.05},
]


def write_motion(model, state, pose, path):
    """A motion that holds `pose` for a second (every coordinate, the
    dependent ones from their couplers)."""
    set_pose(model, state, dict(dict.fromkeys(INDEPENDENT, 0.0), **pose))
    cs = model.getCoordinateSet()
    names = [cs.get(i).getName() for i in range(cs.getSize())]
    values = [cs.get(n).getValue(state) for n in names]
    with open(path, "w") as f:
        f.write("pose\nversion=1\nnRows=11\nnColumns=%d\ninDegrees=no\nendheader\n" % (len(names) + 1))
        f.write("time\t" + "\t".join(names) + "\n")
        for i in range(11):
            f.write("%g\t" % (i * 0.1) + "\t".join("%.17g" % v for v in values) + "\n")
    return dict(zip(names, values))


def read_sto(path):
    """The first row of an OpenSim storage file, by column (the pose is
    the same in every row; the first is solved from a cold start)."""
    lines = open(path).read().split("endheader\n", 1)[1].strip().split("\n")
    header = lines[0].split("\t")
    rows = [[float(x) for x in l.split()] for l in lines[1:]]
    row = rows[0]
    return {h.strip(): v for h, v in zip(header, row)}


def joint_reactions(model, state, forces):
    """Every joint's reaction on its child (force, and moment about the
    child's joint frame origin; ground frame), with each muscle's force
    overridden to its static optimisation value and the model at rest
    (JointReaction's quantities, computed by Joint::calcReactionOnChild-
    ExpressedInGround). The JointReaction analysis itself, run from the
    forces file, computed the muscles' passive forces from fibre lengths
    left at their defaults (kilonewtons), so it is not used."""
    muscles = model.getMuscles()
    for i in range(muscles.getSize()):
        mu = muscles.get(i)
        mu.overrideActuation(state, True)
        mu.setOverrideActuation(state, forces[mu.getName()])
    model.realizeAcceleration(state)
    out = {}
    joints = model.getJointSet()
    for i in range(joints.getSize()):
        j = joints.get(i)
        sv = j.calcReactionOnChildExpressedInGround(state)
        m, f = sv.get(0), sv.get(1)
        p = j.getChildFrame().getPositionInGround(state)
        out[j.getName()] = {
            "force_n": [f.get(k) for k in range(3)],
            "moment_nm": [m.get(k) for k in range(3)],
            "at_m": [p.get(k) for k in range(3)],
        }
    udot = state.getUDot()
    out["max_udot"] = max(abs(udot.get(k)) for k in range(udot.size()))
    for i in range(muscles.getSize()):
        muscles.get(i).overrideActuation(state, False)
    return out


def static_optimisation(path):
    model = osim.Model(path)
    state = model.initSystem()
    muscles = model.getMuscles()
    curve = osim.Millard2012EquilibriumMuscle.safeDownCast(muscles.get(0)).getActiveForceLengthCurve()
    samples = [0.3 + 0.01 * i for i in range(171)]
    out = {
        "source": "OpenSim %s, %s" % (osim.GetVersionAndDate(), path.split("/")[-1]),
        "script": "tests/reference/hyoid/make_reference.py",
        "active_force_length": {"x": samples, "y": [curve.calcValue(x) for x in samples]},
        "min_control": muscles.get(0).getMinControl(),
        "poses": [],
    }
    seconds = 0.0
    for pose in SO_POSES:
        d = tempfile.mkdtemp()
        coords = write_motion(model, state, pose, d + "/pose.mot")
        full_force = {}
        for i in range(muscles.getSize()):
            mu = muscles.get(i)
            full_force[mu.getName()] = mu.calcInextensibleTendonActiveFiberForce(state, 1.0)
        tool = osim.AnalyzeTool()
        tool.setName("so")
        tool.setModelFilename(os.path.abspath(path))
        tool.setCoordinatesFileName(d + "/pose.mot")
        tool.setLowpassCutoffFrequency(-1)
        tool.setInitialTime(0.4)
        tool.setFinalTime(0.6)
        tool.setResultsDir(d)
        so = osim.StaticOptimization()
        so.setStartTime(0.4)
        so.setEndTime(0.6)
        so.setUseModelForceSet(True)
        so.setActivationExponent(2)
        so.setUseMusclePhysiology(True)
        so.setConvergenceCriterion(1e-10)
        so.setMaxIterations(1000)
        tool.getAnalysisSet().cloneAndAppend(so)
        tool.printToXML(d + "/setup.xml")
        t0 = time.perf_counter()
        osim.AnalyzeTool(d + "/setup.xml").run()
        seconds += time.perf_counter() - t0
        forces = read_sto(d + "/so_StaticOptimization_force.sto")
        reactions = joint_reactions(model, state, forces)
        out["poses"].append({
            "coordinates": coords,
            "full_activation_force_n": full_force,
            "activations": read_sto(d + "/so_StaticOptimization_activation.sto"),
            "forces_n": read_sto(d + "/so_StaticOptimization_force.sto"),
            "joint_reactions": reactions,
        })
    out["opensim_seconds_per_pose"] = seconds / len(SO_POSES)
    with open("tests/reference/hyoid/static_optimisation.json", "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")
    print("static optimisation: %d poses; OpenSim took %.0f ms per pose"
          % (len(SO_POSES), 1e3 * seconds / len(SO_POSES)))


def passive(path):
    """The passive fibre force: the curve sampled, and every muscle's passive
    force at the static-optimisation poses with a rigid tendon (each
    muscle's ignore_tendon_compliance on, so its fibre length follows from
    its path length, as neckload takes it)."""
    model = osim.Model(path)
    for i in range(model.getMuscles().getSize()):
        mu = osim.Millard2012EquilibriumMuscle.safeDownCast(model.getMuscles().get(i))
        mu.set_ignore_tendon_compliance(True)
    state = model.initSystem()
    muscles = model.getMuscles()
    curve = osim.Millard2012EquilibriumMuscle.safeDownCast(muscles.get(0)).getFiberForceLengthCurve()
    samples = [0.9 + 0.01 * i for i in range(111)]
    out = {
        "source": "OpenSim %s, %s" % (osim.GetVersionAndDate(), path.split("/")[-1]),
        "script": "tests/reference/hyoid/make_reference.py",
        "fiber_force_length": {"x": samples, "y": [curve.calcValue(x) for x in samples]},
        "poses": [],
    }
    for pose in SO_POSES:
        state = model.initializeState()
        set_pose(model, state, pose)
        cs = model.getCoordinateSet()
        coords = {n: cs.get(n).getValue(state) for n in INDEPENDENT}
        model.equilibrateMuscles(state)
        model.realizeDynamics(state)
        fibre, along = {}, {}
        for i in range(muscles.getSize()):
            mu = osim.Millard2012EquilibriumMuscle.safeDownCast(muscles.get(i))
            fibre[mu.getName()] = mu.getPassiveFiberForce(state)
            along[mu.getName()] = mu.getPassiveFiberForceAlongTendon(state)
        out["poses"].append({
            "coordinates": coords,
            "passive_fiber_force_n": fibre,
            "passive_fiber_force_along_tendon_n": along,
        })
    with open("tests/reference/hyoid/passive.json", "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")
    print("passive: %d poses" % len(SO_POSES))


if __name__ == "__main__":
    main(sys.argv[1])
    static_optimisation(sys.argv[1])
    passive(sys.argv[1])
