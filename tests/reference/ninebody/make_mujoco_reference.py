#!/usr/bin/env python3
"""Writes tests/reference/ninebody/mujoco_rear8.json: seed 001's nine-body
chain (assets/models/ninebody.toml) under the rear8 pulse, simulated by
MuJoCo from a model this script builds from the same file. tests/ninebody.rs
reads the data; it never runs MuJoCo.

    python3 -m venv /tmp/mjenv && /tmp/mjenv/bin/pip install mujoco==4.2.0 numpy
    /tmp/mjenv/bin/python tests/reference/ninebody/make_mujoco_reference.py

The model: T1 fixed (the pulse acts as a field, as in neckload: gravity less
T1's acceleration, 9.81 m/s² per G as the file's gravity), C7 … head on hinge
joints about −y (extension +) through each body's lower joint, each with its
bushing's stiffness and damping as the joint's `stiffness` and `damping`
(neckload's bushing is exactly −k q for a planar turn), each body's mass,
centre of mass and pitch moment of inertia (the only one that acts in the
plane). The seed's three dampers are spatial tendons
through their points; MuJoCo's own tendon damping pushes as well as pulls, so
their force, c × the lengthening speed and nothing while shortening, is added
in a passive-force callback (`mjcb_passive`) as −Jᵀ F. The integrator is
MuJoCo's RK4 at 10 µs, the field set at each step's middle.
"""

import json
import math
import tomllib
from pathlib import Path

import mujoco
import numpy as np

ROOT = Path(__file__).resolve().parents[3]
MODEL = tomllib.loads((ROOT / "assets/models/ninebody.toml").read_text())
OUT = Path(__file__).resolve().parent / "mujoco_rear8.json"
G = -MODEL["gravity_m_s2"][2]
DT = 1e-5
DURATION = 0.3
EVERY = 0.01


def pulse_g(t):
    """rear8: 3.6 G forward for 100 ms, a half-sine (neckload's REAR_8_KM_H)."""
    return 3.6 * math.sin(math.pi * t / 0.1) if 0.0 <= t <= 0.1 else 0.0


def mm(v):
    return " ".join(f"{x / 1000.0:.12g}" for x in v)


def build_xml():
    bodies = {b["name"]: b for b in MODEL["body"]}
    bushing = {b["child"]: b for b in MODEL["bushing"]}
    children = {b.get("parent"): b["name"] for b in MODEL["body"] if b.get("parent")}
    root = next(b["name"] for b in MODEL["body"] if "parent" not in b)
    sites = {n: [] for n in bodies}
    tendons = []
    for d in MODEL["damper"]:
        names = []
        for k, p in enumerate(d["path"]):
            name = f"{d['name']}_{k}"
            sites[p["body"]].append((name, p["xyz_mm"]))
            names.append(name)
        tendons.append((d["name"], names))

    def body_xml(name, parent_origin, depth):
        b = bodies[name]
        o = b["frame"]["origin_mm"]
        rel = [o[i] - parent_origin[i] for i in range(3)]
        com = [b["com_mm"][i] - o[i] for i in range(3)]
        # Only the pitch moment acts in the sagittal plane. The file's x and
        # z moments are HYOID's, whose vertebrae have Izz > Ixx + Iyy (no
        # rigid body can), which MuJoCo refuses: they are set to Iyy here.
        yy = b["inertia_kg_mm2"][1] / 1e6
        xx, zz, xy, xz, yz = yy, yy, 0.0, 0.0, 0.0
        assert all(v == 0.0 for v in b["inertia_kg_mm2"][3:]), "a product of inertia"

        pad = "  " * depth
        k = bushing[name]["rotational_stiffness_nm_per_rad"][1]
        c = bushing[name]["rotational_damping_nm_s_per_rad"][1]
        out = [f'{pad}<body name="{name}" pos="{mm(rel)}">']
        out.append(f'{pad}  <joint name="{b["joint"][0]["coordinate"]}" type="hinge" pos="0 0 0" axis="0 -1 0" stiffness="{k}" damping="{c}" springref="0"/>')
        out.append(f'{pad}  <inertial pos="{mm(com)}" mass="{b["mass_kg"]}" fullinertia="{xx:.12g} {yy:.12g} {zz:.12g} {xy:.12g} {xz:.12g} {yz:.12g}"/>')
        for s, p in sites[name]:
            out.append(f'{pad}  <site name="{s}" pos="{mm([p[i] - o[i] for i in range(3)])}"/>')
        if name in children:
            out.extend(body_xml(children[name], o, depth + 1))
        out.append(f"{pad}</body>")
        return out

    world_sites = [f'    <site name="{s}" pos="{mm(p)}"/>' for s, p in sites[root]]
    chain = body_xml(children[root], [0.0, 0.0, 0.0], 2)
    tendon_xml = []
    for name, names in tendons:
        tendon_xml.append(f'    <spatial name="{name}">')
        tendon_xml.extend(f'      <site site="{s}"/>' for s in names)
        tendon_xml.append("    </spatial>")
    return "\n".join(
        [
            '<mujoco model="ninebody">',
            f'  <option timestep="{DT}" integrator="RK4" gravity="0 0 {-G}"/>',
            "  <worldbody>",
            *world_sites,
            *chain,
            "  </worldbody>",
            "  <tendon>",
            *tendon_xml,
            "  </tendon>",
            "</mujoco>",
        ]
    )


def main():
    xml = build_xml()
    m = mujoco.MjModel.from_xml_string(xml)
    d = mujoco.MjData(m)
    c = np.array([dmp["damping_n_s_per_m"] for dmp in MODEL["damper"]])

    def passive(model, data):
        # The dampers pull c × their lengthening speed, never push.
        force = c * np.maximum(data.ten_velocity, 0.0)
        jac = np.zeros((model.ntendon, model.nv))
        mujoco.mju_sparse2dense(
            jac, data.ten_J, model.ten_J_rownnz, model.ten_J_rowadr, model.ten_J_colind
        )
        data.qfrc_passive[:] -= jac.T @ force

    mujoco.set_mjcb_passive(passive)
    names = [m.joint(i).name for i in range(m.njnt)]
    rows = []
    steps = round(DURATION / DT)
    every = round(EVERY / DT)
    for step in range(steps + 1):
        if step % every == 0:
            rows.append({"t_s": round(step * DT, 9), "q_rad": [float(x) for x in d.qpos]})
        if step == steps:
            break
        t_mid = (step + 0.5) * DT
        m.opt.gravity[:] = [-G * pulse_g(t_mid), 0.0, -G]
        mujoco.mj_step(m, d)
    mujoco.set_mjcb_passive(None)
    doc = {
        "what": "seed 001's nine-body chain under rear8 (3.6 G, 100 ms half-sine on T1), muscles none, bushings and dampers damping, no range limits",
        "program": f"MuJoCo {mujoco.__version__}, RK4 at {DT} s, the field at each step's middle",
        "model": "assets/models/ninebody.toml, built into MJCF by this script",
        "coordinates": names,
        "rows": rows,
    }
    OUT.write_text(json.dumps(doc, indent=1) + "\n")
    print(f"wrote {len(rows)} rows to {OUT}; head-C1 at 300 ms {math.degrees(rows[-1]['q_rad'][-1]):.3f}°")


if __name__ == "__main__":
    main()
