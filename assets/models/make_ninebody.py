#!/usr/bin/env python3
"""Writes assets/models/ninebody.toml: the nine-body head-neck chain of seed 001
(`../shared/seeds/001_…txt` §4.1-4.2, after Himmetoglu et al. [8]) as a chain
model file. Run from the repository root:

    python3 assets/models/make_ninebody.py

Every number's source is written beside it in the file; the choices (where
the seed's text is silent: its figures are not in the text) are in
docs/model.md §The nine-body chain. What it takes from HYOID 1.2 (the
bushings' stiffness by level, the head's and a vertebra's inertia, the
direction of the head's centre of mass from the occipital condyles, the
neck's inclination and the muscles' attachments) it reads from
assets/models/hyoid12.toml.
"""

import math
import tomllib
from pathlib import Path

HERE = Path(__file__).resolve().parent
HYOID = tomllib.loads((HERE / "hyoid12.toml").read_text())

# Table 4.1 (kg): m0 head, m1 … m7 C1 … C7, m8 T1.
MASS_KG = [4.6, 0.22, 0.25, 0.24, 0.23, 0.23, 0.24, 0.22, 1.0235]
# Table 4.2 (mm): r0 (occipital condyle to the head's centre of mass),
# b1 … b8. Its b3 cell reads "0.24 kg" (the mass column's C3 value, pasted);
# b3 = 17.4 mm, as b1 and b4 … b7: then C7 … C1 are 122.63 mm long in all,
# the 37° arc of radius 190 mm of Fig. 4.3 (190 × 37π/180 = 122.70 mm),
# where b3 = 18.23 mm would make it 37.25°.
R0_MM = 59.61
B_MM = [None, 17.4, 18.23, 17.4, 17.4, 17.4, 17.4, 17.4, 16.6]
ARC_RADIUS_MM = 190.0  # Fig. 4.3 (§4.1)

NAMES = ["head", "c1", "c2", "c3", "c4", "c5", "c6", "c7", "t1"]
LABELS = ["head", "C1 (atlas)", "C2 (axis)", "C3", "C4", "C5", "C6", "C7", "T1"]
HYOID_BODY = ["skull", "cerv1", "cerv2", "cerv3", "cerv4", "cerv5", "cerv6", "cerv7", "spine"]
# White and Panjabi (1990), Clinical Biomechanics of the Spine, 2nd ed.,
# representative flexion + extension of each level (degrees): C0-C1 25,
# C1-C2 20, C2-C3 10, C3-C4 15, C4-C5 20, C5-C6 20, C6-C7 17, C7-T1 9;
# the range here is half of it each way.
ROM_DEG = [25, 20, 10, 15, 20, 20, 17, 9]


def hyoid_body(name):
    return next(b for b in HYOID["body"] if b["name"] == name)


def hyoid_joint_mm(name):
    """A HYOID body's joint centre with its parent (its first rotation's point)."""
    b = hyoid_body(name)
    return b["joint"][0]["rotation"]["through_mm"] if b.get("joint") else [0.0, 0.0, 0.0]


def hyoid_pitch_stiffness(child):
    bushing = next(b for b in HYOID["bushing"] if b["child"] == child)
    # HYOID's bushing axes: x, z, −y of this frame; pitch is the third.
    return bushing["rotational_stiffness_nm_per_rad"][2], bushing["name"]


def geometry():
    """The joint points (x, z; mm) from T1's lower end up to the condyles.

    The neck C7 … C1 is an arc of radius 190 mm (Fig. 4.3), each segment a
    chord of its length, concave dorsally (the lordosis); T1 continues the
    arc below. The chord from C7's lower end plate to the condyles leans
    forward as HYOID's does from its T1–C7 to its C1–skull joint centre.
    """
    phi = {i: 2 * math.asin(B_MM[i] / (2 * ARC_RADIUS_MM)) for i in range(1, 9)}
    sector = sum(phi[i] for i in range(1, 8))
    oc = hyoid_joint_mm("skull")
    lean = math.atan2(oc[0], oc[2])
    chord = 2 * ARC_RADIUS_MM * math.sin(sector / 2)
    d = (math.sin(lean), math.cos(lean))
    n = (-math.cos(lean), math.sin(lean))  # dorsal normal
    h = ARC_RADIUS_MM * math.cos(sector / 2)
    cx, cz = chord / 2 * d[0] + h * n[0], chord / 2 * d[1] + h * n[1]
    a = math.atan2(-cz, -cx)  # the origin (C7's lower end plate) about the centre
    points = {8: (0.0, 0.0)}  # joint i: the lower end of body i-1 (8: C7/T1)
    angle = a
    for i in range(7, 0, -1):  # C7 … C1: each one's upper end
        angle += phi[i]
        points[i] = (cx + ARC_RADIUS_MM * math.cos(angle), cz + ARC_RADIUS_MM * math.sin(angle))
    a_low = a - phi[8]
    t1_low = (cx + ARC_RADIUS_MM * math.cos(a_low), cz + ARC_RADIUS_MM * math.sin(a_low))
    return points, t1_low, math.degrees(sector), chord


def fmt(v):
    return "[" + ", ".join(f"{x:.9f}" if isinstance(x, float) else str(x) for x in v) + "]"


def unit(x, z):
    length = math.hypot(x, z)
    return (x / length, z / length)


def main():
    pts, t1_low, sector_deg, chord = geometry()
    # lower end (x, z) of body i: joint i+1 (T1: its lower end); upper end:
    # joint i (the head's: the condyles, its centre of mass r0 along HYOID's
    # direction from its condyles to its skull's centre of mass).
    lower = {i: pts[i + 1] for i in range(1, 8)}
    lower[0] = pts[1]
    lower[8] = t1_low
    upper = {i: pts[i] for i in range(1, 8)}
    upper[8] = pts[8]
    skull = hyoid_body("skull")
    oc_h = hyoid_joint_mm("skull")
    hx, hz = unit(skull["com_mm"][0] - oc_h[0], skull["com_mm"][2] - oc_h[2])
    com = {i: ((lower[i][0] + upper[i][0]) / 2, (lower[i][1] + upper[i][1]) / 2) for i in range(1, 9)}
    com[0] = (pts[1][0] + R0_MM * hx, pts[1][1] + R0_MM * hz)
    theta0 = math.degrees(math.atan2(hz, hx))
    direction = {i: unit(upper[i][0] - lower[i][0], upper[i][1] - lower[i][1]) for i in range(1, 9)}
    direction[0] = (hx, hz)

    out = []
    w = out.append
    w("# neckload model file (chain kind), written by `python3 assets/models/make_ninebody.py`:")
    w("# do not edit; edit the script and regenerate.")
    w("# The nine-body head-neck chain of seed 001 (§4.1-4.2, after Himmetoglu et al. [8]):")
    w("# head, C1-C7 and T1 joined by revolute joints with rotational springs and")
    w("# dampers, in the sagittal plane. Units: mm, radians, kg, N. Frame: x ventral,")
    w("# y left, z cranial, origin the C7/T1 joint (the lowest joint that moves).")
    w("# Its choices: docs/model.md §The nine-body chain.")
    w("")
    w("schema = 1")
    w('kind = "chain"')
    w('name = "Nine-body chain (seed 001, after Himmetoglu et al.)"')
    w('source = "seed 001 §4.1-4.2: Tables 4.1, 4.2, Fig. 4.3, eqs. 4.1-4.41; HYOID 1.2 where the text is silent"')
    w("# Not an OpenSim model: its frame is the model frame.")
    w("opensim_origin_m = [0.0, 0.0, 0.0]")
    w("gravity_m_s2 = [0.0, 0.0, -9.81]  # seed 001 §4.2: g = 9.81 m/s²")
    w("")
    w(f"# Fig. 4.3: C7's lower end plate to the condyles an arc of radius {ARC_RADIUS_MM:.0f} mm")
    w(f"# over {sector_deg:.2f}° (the seed: 37°), chord {chord:.2f} mm; the head's centre of")
    w(f"# mass r0 = {R0_MM} mm from the condyles at {theta0:.2f}° above the horizontal.")
    w("")
    joints = ["c0c1", "c1c2", "c2c3", "c3c4", "c4c5", "c5c6", "c6c7", "c7t1"]
    jlabel = ["C0-C1", "C1-C2", "C2-C3", "C3-C4", "C4-C5", "C5-C6", "C6-C7", "C7-T1"]
    for j in range(7, -1, -1):
        half = math.radians(ROM_DEG[j] / 2)
        w("[[coordinate]]")
        w(f'name = "{joints[j]}"')
        w(f'label = "{jlabel[j]}: extension (+) / flexion (−)"')
        w(f"range_rad = [{-half:.12f}, {half:.12f}]")
        w(f'source = "White and Panjabi 1990: {ROM_DEG[j]}° of flexion and extension, half each way"')
        w("")
    c4 = hyoid_body("cerv4")
    for i in range(8, -1, -1):
        hb = hyoid_body(HYOID_BODY[i])
        if i == 0:
            inertia = hb["inertia_kg_mm2"]
            isrc = "HYOID's skull"
        else:
            s = MASS_KG[i] / c4["mass_kg"]
            inertia = [s * v for v in c4["inertia_kg_mm2"]]
            isrc = "HYOID's C4 scaled by the mass"
        w("[[body]]")
        w(f'name = "{NAMES[i]}"')
        w(f'label = "{LABELS[i]}"' if i != 8 else 'label = "T1 (driven: the pulse moves it)"')
        if i != 8:
            w(f'parent = "{NAMES[i + 1]}"')
        w(f"mass_kg = {MASS_KG[i]}  # Table 4.1: m{i}")
        w(f"com_mm = {fmt([com[i][0], 0.0, com[i][1]])}")
        w(f"inertia_kg_mm2 = {fmt(inertia)}  # {isrc}")
        lo = lower[i] if i != 0 else pts[1]
        w(f"frame = {{ origin_mm = {fmt([lo[0], 0.0, lo[1]])}, x = [1.0, 0.0, 0.0], y = [0.0, 1.0, 0.0], z = [0.0, 0.0, 1.0] }}")
        if i != 8:
            w("joint = [")
            w(f'  {{ coordinate = "{joints[i]}", rotation = {{ through_mm = {fmt([lo[0], 0.0, lo[1]])}, direction = [0.0, -1.0, 0.0] }}, scale = 1.0, offset = 0.0, source = "revolute joint {jlabel[i]}" }},')
            w("]")
            px, pz = direction[i + 1]
            cx, cz = direction[i] if i != 0 else direction[1]
            ax, az = unit(px + cx, pz + cz)
            w("# The compression axis: the mean of its own and its parent's link directions.")
            w(f"compression_axis = {fmt([ax, 0.0, az])}")
        length = f"r0 = {R0_MM} mm" if i == 0 else f"b{i} = {B_MM[i]} mm"
        w(f'source = "seed 001 body {i}: Table 4.1 m{i}, Table 4.2 {length}"')
        w("")
    for i in range(7, -1, -1):
        k, name = hyoid_pitch_stiffness(HYOID_BODY[i])
        w("[[bushing]]")
        w(f'name = "{jlabel[i]}"')
        w(f'parent = "{NAMES[i + 1]}"')
        w(f'child = "{NAMES[i]}"')
        w("axes = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]")
        w(f"rotational_stiffness_nm_per_rad = [0.0, {k}, 0.0]")
        w(f"rotational_damping_nm_s_per_rad = [0.0, {0.1 * k:.6g}, 0.0]")
        w(f'source = "pitch stiffness of HYOID 1.2 {name} at the same level; damping 10 % of it, as HYOID"')
        w("")
    write_dampers(w, pts)
    (HERE / "ninebody.toml").write_text("\n".join(out))


# The seed's three muscles (§4, Figs. 4.73-4.75) as dampers F = c·v along
# their lines, pulling only (steel cables through pistons, §4). The seed's
# example: splenius 140 N at 0.4 m/s, c = 350 kg/s; the flexors' curves are
# not in the text: c scaled from the splenius by the physiological
# cross-section (seed 003 Table B3: splenius capitis 3.09 cm²,
# sternocleidomastoid 4.92, sternohyoid 1.18). Each attachment is HYOID's
# (its right muscle, moved to the mid-sagittal plane), kept where it lies
# relative to its bone's lower joint.
DAMPERS = [
    ("splenius", "splenius (extensor)", "splen_cap_sklthx", 350.0, "the seed's example: 140 N at 0.4 m/s"),
    ("sternocleidomastoid", "sternocleidomastoid (flexor)", "stern_mast", 350.0 * 4.92 / 3.09,
     "350 kg/s × 4.92 / 3.09 cm² (seed 003 Table B3)"),
    ("sternohyoid", "sternohyoid (flexor)", "Sterno_hyoid", 350.0 * 1.18 / 3.09,
     "350 kg/s × 1.18 / 3.09 cm² (seed 003 Table B3)"),
]
FIXED = {"spine", "ribcage", "rscapula", "rclavicle", "lscapula", "lclavicle"}


def write_dampers(w, pts):
    ours = {HYOID_BODY[i]: i for i in range(9)}
    lower = {i: pts[i + 1] for i in range(0, 8)}
    for name, label, hyoid_name, c, why in DAMPERS:
        m = next(m for m in HYOID["muscle"] if m["name"] == hyoid_name)
        w("[[damper]]")
        w(f'name = "{name}"')
        w(f'label = "{label}"')
        w(f"damping_n_s_per_m = {c:.4f}  # {why}")
        w("path = [")
        for p in m["path"]:
            body = p["body"]
            if body in FIXED:
                i, j_h, j_9 = 8, (0.0, 0.0), (0.0, 0.0)
            else:
                i = ours[body]
                jh = hyoid_joint_mm(body)
                j_h, j_9 = (jh[0], jh[2]), lower[i]
            x = j_9[0] + p["xyz_mm"][0] - j_h[0]
            z = j_9[1] + p["xyz_mm"][2] - j_h[1]
            w(f'  {{ body = "{NAMES[i]}", xyz_mm = {fmt([x, 0.0, z])} }},')
        w("]")
        w(f'source = "HYOID 1.2 {hyoid_name}\'s attachments; c: {why}"')
        w("")


if __name__ == "__main__":
    main()
