"""The Python package against the command line (the same core, two ways in).

Run by ./check (python/check): the wheel built by `pip install ./python`
into a fresh venv; NECKLOAD_BIN names the CLI to compare with.
"""

import json
import math
import os
import pickle
import random
import subprocess
from pathlib import Path

import numpy as np
import pytest

import neckload

ROOT = Path(__file__).resolve().parents[2]
BIN = os.environ.get("NECKLOAD_BIN", str(ROOT / "target" / "debug" / "neckload"))


def cli(*args):
    """The CLI's stdout (it must succeed)."""
    p = subprocess.run([BIN, *args], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    return p.stdout


def close(a, b, path="", tol=1e-9):
    """Two JSON values equal, numbers to `tol` (absolute, or relative above 1)."""
    if isinstance(a, dict):
        assert isinstance(b, dict) and set(a) == set(b), f"{path}: keys {set(a) ^ set(b)}"
        for k in a:
            close(a[k], b[k], f"{path}.{k}", tol)
    elif isinstance(a, list):
        assert isinstance(b, list) and len(a) == len(b), f"{path}: lengths"
        for i, (x, y) in enumerate(zip(a, b)):
            close(x, y, f"{path}[{i}]", tol)
    elif isinstance(a, float) or isinstance(b, float):
        assert abs(a - b) <= tol * max(1.0, abs(a), abs(b)), f"{path}: {a} vs {b}"
    else:
        assert a == b, f"{path}: {a!r} vs {b!r}"


def seeded_poses(model, n, seed):
    """n random head postures within 80 % of the model's ranges."""
    rng = random.Random(seed)
    r = model.head_ranges_deg
    return [
        tuple(round(0.8 * rng.uniform(*r[a]), 3) for a in ("beta", "alpha", "gamma"))
        for _ in range(n)
    ]


@pytest.fixture(scope="module")
def snijders():
    return neckload.Model.builtin("snijders1991")


@pytest.fixture(scope="module")
def hyoid():
    return neckload.Model.builtin("hyoid12")


def test_builtin_names_and_model_facts(snijders, hyoid):
    assert neckload.builtin_names() == ["snijders1991", "hyoid12", "ninebody"]
    assert [c.name for c in snijders.coordinates] == ["beta", "alpha", "gamma"]
    assert snijders.head_ranges_deg["beta"] == (-89.0, 45.0)
    assert len(snijders.muscles) == 14 and snijders.joints == ["FN", "FK", "FR"]
    assert len(hyoid.muscles) == 72 and hyoid.joints[0] == "C7-T1"
    assert hyoid.coordinates[0].name == "pitch2"
    nine = neckload.Model.builtin("ninebody")
    assert nine.muscles == [] and len(nine.coordinates) == 8


@pytest.mark.parametrize("name,seed", [("snijders1991", 1), ("hyoid12", 2)])
def test_solve_equals_the_cli_json(name, seed):
    m = neckload.Model.builtin(name)
    for beta, alpha, gamma in seeded_poses(m, 4, seed):
        got = m.solve(beta, alpha, gamma, gz=1.5).to_dict()
        if got["status"] == "beyond-strength":
            continue
        want = json.loads(cli("--model-name", name, "solve", "--json", "--beta", str(beta),
                              "--alpha", str(alpha), "--gamma", str(gamma), "--gz", "1.5"))
        close(got, want, f"{name} {beta},{alpha},{gamma}")


def test_solve_options_and_loads_equal_the_cli(snijders, hyoid):
    got = snijders.solve(-20, 10, 0, helmet=1.5, criterion="min-stress2", paths="wrapped").to_dict()
    want = json.loads(cli("solve", "--json", "--beta", "-20", "--alpha", "10", "--helmet-mass", "1.5",
                          "--criterion", "min-stress2", "--paths", "wrapped"))
    close(got, want)
    got = hyoid.solve(coordinates={"pitch1": 5.0}, passive=True).to_dict()
    want = json.loads(cli("--model-name", "hyoid12", "solve", "--json", "--coordinate", "pitch1=5",
                          "--passive"))
    close(got, want)


def test_solution_attributes_are_the_json_fields(snijders):
    s = snijders.solve(beta=20)
    d = s.to_dict()
    assert s.schema == 2 and s.status == "ok" and s.ok
    assert s.pose == d["pose"] and s.forces == d["forces"]
    assert s.forces_n()["FR"] == next(f["value_n"] for f in d["forces"] if f["name"] == "FR")
    with pytest.raises(AttributeError, match="no field 'nonsense'"):
        s.nonsense
    d["status"] = "changed"
    assert s.status == "ok", "to_dict is a copy"


def test_batch_equals_solve_row_by_row(snijders, hyoid):
    for m, n in ((snijders, 12), (hyoid, 4)):
        poses = seeded_poses(m, n, 7)
        gz = np.linspace(1.0, 2.0, n)
        b = m.solve_batch(poses, gz=gz, helmet=0.5)
        assert b.muscle_force_n.shape == (n, len(m.muscles))
        assert b.joint_load_n.shape == (n, len(m.joints), 3)
        assert b.status.shape == (n,) and b.status.dtype == np.int8
        assert b.muscles == m.muscles and b.joints == m.joints
        for i, (beta, alpha, gamma) in enumerate(poses):
            s = m.solve(beta, alpha, gamma, gz=gz[i], helmet=0.5)
            assert b.status[i] == (0 if s.ok else 1)
            if not s.ok:
                continue
            forces = s.forces_n()
            np.testing.assert_array_equal(b.muscle_force_n[i], [forces[k] for k in m.muscles])
            d = s.to_dict()
            caps = ({c["name"]: c["capacity_n"] for c in d["capacity"]} if "capacity" in d
                    else {x["name"]: x["full_activation_force_n"] for x in d["muscles"]})
            np.testing.assert_array_equal(b.muscle_capacity_n[i], [caps.get(k, np.nan) for k in m.muscles])
            loads = s.joint_loads_n()
            np.testing.assert_array_equal(b.joint_load_n[i], [loads[k] for k in m.joints])


def test_batch_by_coordinates_and_threads(snijders, hyoid):
    a = np.array([[10.0, 0, 0], [-20, 5, 5]])
    by_angles = snijders.solve_batch(a)
    by_coords = snijders.solve_batch(coordinates=a, threads=1)
    np.testing.assert_array_equal(by_angles.joint_load_n, by_coords.joint_load_n)
    q = np.zeros((2, len(hyoid.coordinates)))
    q[1, 0] = 10.0
    b = hyoid.solve_batch(coordinates=q)
    s = hyoid.solve(coordinates={hyoid.coordinates[0].name: 10.0})
    np.testing.assert_array_equal(b.joint_load_n[1], [s.joint_loads_n()[k] for k in hyoid.joints])


def test_capacity_factor_is_the_json_validity(snijders, hyoid):
    poses = seeded_poses(snijders, 6, 11)
    b = snijders.solve_batch(poses, gz=3, capacity=True)
    for i, p in enumerate(poses):
        k = snijders.solve(*p, gz=3).validity["capacity_factor"]
        assert (k is None and np.isnan(b.capacity_factor[i])) or b.capacity_factor[i] == k
    assert np.isnan(hyoid.solve_batch([[0, 0, 0]], capacity=True).capacity_factor).all()
    assert "capacity_factor" not in snijders.solve_batch(poses)


def test_a_posture_beyond_the_muscles_is_a_status_not_an_error(snijders, hyoid):
    s = hyoid.solve(beta=40, gz=9)
    assert s.status == "beyond-strength" and "strength" in s.message
    b = hyoid.solve_batch([[40, 0, 0], [0, 0, 0]], gz=[9, 1])
    assert list(b.status) == [1, 0]
    assert np.isnan(b.muscle_force_n[0]).all() and not np.isnan(b.muscle_force_n[1]).any()


def test_sweep_equals_the_cli(snijders):
    sw = snijders.sweep("beta", -30, 30, 10, gz=2)
    assert sw.csv == cli("sweep", "--angle", "beta", "--from", "-30", "--to", "30", "--step", "10",
                         "--gz", "2")
    assert sw.poses == 7 and sw.failed == 0
    np.testing.assert_array_equal(sw["beta_deg"], np.arange(-30.0, 31.0, 10.0))


def test_simulate_equals_the_cli(hyoid):
    sim = hyoid.simulate("rear8", duration=0.04, dt_out=0.002)
    want = json.loads(cli("--model-name", "hyoid12", "simulate", "--scenario", "rear8", "--json",
                          "--duration", "0.04", "--dt-out", "0.002"))
    close(sim.to_dict(), want)
    assert isinstance(sim.time_s, np.ndarray) and sim.time_s.shape == (21,)
    assert sim.q_deg.shape == (21, len(hyoid.coordinates))
    assert sim.nic["values"].shape == (21,)


def test_simulate_a_pulse_array_equals_its_file(tmp_path):
    nine = neckload.Model.builtin("ninebody")
    t = np.linspace(0.0, 0.1, 11)
    table = np.column_stack([t, 3.6 * np.sin(np.pi * t / 0.1), np.zeros_like(t)])
    f = tmp_path / "pulse.csv"
    f.write_text("t_s,forward_g,up_g\n" + "".join(f"{float(r[0])!r},{float(r[1])!r},{float(r[2])!r}\n" for r in table))
    a = nine.simulate(pulse=table, duration=0.05).to_dict()
    b = nine.simulate(pulse=f, duration=0.05).to_dict()
    close(a, b)
    c = json.loads(cli("--model-name", "ninebody", "simulate", "--pulse", str(f), "--json",
                       "--duration", "0.05"))
    close(nine.simulate(pulse=f, duration=0.05).to_dict(), c)


def test_pickling_round_trip(snijders, hyoid, tmp_path):
    for m in (snijders, hyoid):
        back = pickle.loads(pickle.dumps(m))
        assert back.name == m.name
        assert back.solve(beta=10).to_dict() == m.solve(beta=10).to_dict()
    text = (ROOT / "assets" / "models" / "snijders1991.toml").read_text()
    f = tmp_path / "mine.toml"
    f.write_text(text.replace("head_weight_n = { value = 45.0,", "head_weight_n = { value = 50.0,"))
    mine = neckload.Model.from_file(f)
    back = pickle.loads(pickle.dumps(mine))
    assert back.name == mine.name == f"file:{f}"
    assert back.solve(beta=5).loads["head_weight_n"] == 50.0


def test_errors_are_python_exceptions_with_the_core_messages(snijders, hyoid, tmp_path):
    with pytest.raises(ValueError, match=r"choose a value from -89° to 45°"):
        snijders.solve(beta=99)
    with pytest.raises(ValueError, match="choose one of snijders1991, hyoid12, ninebody"):
        neckload.Model.builtin("nonsense")
    with pytest.raises(ValueError, match='criterion "best": choose one of'):
        snijders.solve(criterion="best")
    with pytest.raises(ValueError, match="simulate takes a chain model"):
        snijders.simulate("rear8")
    with pytest.raises(ValueError, match="no scenario|rear8"):
        hyoid.simulate("rear99")
    with pytest.raises(ValueError, match="row 1: β = 120°"):
        snijders.solve_batch([[0, 0, 0], [120, 0, 0]])
    with pytest.raises(ValueError, match="N × 3"):
        snijders.solve_batch(coordinates=np.zeros((2, 4)))
    with pytest.raises(ValueError, match="a half-sine of 99 G"):
        hyoid.simulate(half_sine=(99, 0.1))
    bad = tmp_path / "bad.toml"
    bad.write_text("name = 3\n")
    with pytest.raises(ValueError, match=r"bad\.toml:1:\d+"):
        neckload.Model.from_file(bad)
    with pytest.raises(OSError, match="cannot read the model file"):
        neckload.Model.from_file(tmp_path / "missing.toml")


def test_the_stubs_name_every_native_method():
    stub = (Path(neckload.__file__).parent / "_neckload.pyi").read_text()
    native = [n for n in dir(neckload._neckload.Model) if not n.startswith("__")]
    missing = [n for n in native if f"def {n}(" not in stub]
    assert not missing, missing
    assert (Path(neckload.__file__).parent / "py.typed").exists()


def test_the_module_docstring_example_runs():
    import doctest

    failed, tried = doctest.testmod(neckload)
    assert tried >= 3 and failed == 0


def test_the_readme_example_runs(capsys):
    text = (ROOT / "README.md").read_text()
    section = text.split("## Python", 1)[1]
    code = section.split("```python\n", 1)[1].split("```", 1)[0]
    exec(compile(code, "README.md (## Python)", "exec"), {})
    out = capsys.readouterr().out.split()
    assert out[0] == "ok" and float(out[1]) > 0, out


def test_read_sto_reads_the_clis_storage_files(snijders, hyoid, tmp_path):
    f = tmp_path / "sweep.sto"
    cli("sweep", "--angle", "beta", "--from", "-20", "--to", "20", "--step", "10", "--csv", str(f))
    header, cols = neckload.read_sto(f)
    assert header["inDegrees"] == "yes" and header["nRows"] == "5"
    sw = snijders.sweep("beta", -20, 20, 10)
    np.testing.assert_array_equal(cols["time"], sw["beta_deg"])
    np.testing.assert_array_equal(cols["FR_n"], sw["FR_n"])
    assert "status" not in cols, "words are left out of a storage file"
    mot = tmp_path / "rear8.mot"
    cli("--model-name", "hyoid12", "simulate", "--scenario", "rear8", "--duration", "0.02",
        "--csv", str(mot))
    header, cols = neckload.read_sto(mot)
    assert header["inDegrees"] == "no" and list(cols)[1:] == [c.name for c in hyoid.coordinates]
    sim = hyoid.simulate("rear8", duration=0.02)
    np.testing.assert_allclose(cols["pitch2"], np.radians(sim.q_deg[:, 0]), rtol=1e-12, atol=1e-15)
    bad = tmp_path / "bad.sto"
    bad.write_text("no header\n1\t2\n")
    with pytest.raises(ValueError, match="no 'endheader' line"):
        neckload.read_sto(bad)


def test_strength_equals_the_cli_and_batch_equals_strength(snijders, hyoid):
    got = snijders.strength(20, 0, -30, directions=8, gz=2).to_dict()
    want = json.loads(cli("strength", "--at", "20,0,-30", "--directions", "8", "--gz", "2", "--json"))
    close(got, want)
    pad = snijders.strength(0, 0, 0, directions=0, pad=(71, 0, 162)).to_dict()
    close(pad, json.loads(cli("strength", "--pad", "71,0,162", "--directions", "0", "--json")))
    poses = seeded_poses(snijders, 4, 5)
    b = snijders.strength_batch(poses, gz=[1, 1.5, 2, 1])
    assert b.strength.shape == (4, 6) and b.limited_at_step.shape == (4, 6)
    assert b.directions[0] == "flexion" and b.unit == "N·m" and b.steps == ["FN", "FK", "FR"]
    for i, p in enumerate(poses):
        s = snijders.strength(*p, directions=0, gz=[1, 1.5, 2, 1][i])
        for k, d in enumerate(s.principal):
            if d["strength"] is None:
                assert np.isnan(b.strength[i, k])
                continue
            # The JSON gives strengths to 1e-3 (N·m).
            assert abs(b.strength[i, k] - d["strength"]) <= 5e-4 + 1e-12
            limited = d["limited_at"]
            assert (b.steps[b.limited_at_step[i, k]] if b.limited_at_step[i, k] >= 0 else None) == limited
    with pytest.raises(ValueError, match="strength in Python takes the 1991 model"):
        hyoid.strength()
    with pytest.raises(ValueError, match="stress 47: give 50"):
        snijders.strength(stress=47)
