"""The Dask population study (python/examples/population_study.py), small:
on its default LocalCluster, and pointed at a running scheduler by its
--scheduler argument; the cluster's summary equals the same tasks run
serially here."""

import importlib.util
import json
from pathlib import Path

import numpy as np
import pytest

import neckload

distributed = pytest.importorskip("dask.distributed")

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "population_study.py"


def load_example():
    spec = importlib.util.spec_from_file_location("population_study", EXAMPLE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def without_timings(summary):
    return {k: v for k, v in summary.items() if k not in ("wall_s", "task_s", "samples_per_s")}


@pytest.mark.parametrize("model,samples,chunk", [("snijders1991", 3000, 1000), ("hyoid12", 300, 100)])
def test_the_study_on_a_local_cluster_equals_the_serial_tasks(tmp_path, model, samples, chunk):
    study = load_example()
    out = tmp_path / "out.json"
    assert study.main(["--model", model, "--samples", str(samples), "--chunk", str(chunk),
                       "--workers", "2", "--json", str(out)]) == 0
    got = json.loads(out.read_text())
    assert got["samples"] == samples and got["workers"] == 2
    assert 0.0 <= got["beyond_muscles_share"] <= 1.0 and 0.0 < got["held_share"] <= 1.0
    c = got["c7t1_compression_n"]
    assert 0.0 < c["p5"] <= c["p50"] <= c["p95"] <= c["p99"]
    m = neckload.Model.builtin(model)
    serial = study.summarise([study.run_task(m, chunk, 1, i) for i in range(samples // chunk)], 1.0)
    want = without_timings(serial)
    have = without_timings({k: v for k, v in got.items() if k not in ("model", "seed", "workers")})
    assert json.dumps(have, sort_keys=True) == json.dumps(want, sort_keys=True)


def test_the_same_script_runs_on_a_running_scheduler(tmp_path):
    study = load_example()
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, dashboard_address=None) as cluster:
        out = tmp_path / "out.json"
        assert study.main(["--samples", "2000", "--chunk", "1000", "--scheduler",
                           cluster.scheduler_address, "--json", str(out)]) == 0
        got = json.loads(out.read_text())
    assert got["workers"] == 1 and got["samples"] == 2000


def test_the_samples_are_the_same_for_the_same_seed_and_task():
    study = load_example()
    m = neckload.Model.builtin("snijders1991")
    a, b = study.draw(m, 50, 3, 7), study.draw(m, 50, 3, 7)
    np.testing.assert_array_equal(a["angles"], b["angles"])
    assert not np.array_equal(a["angles"], study.draw(m, 50, 3, 8)["angles"])
    lo, hi = m.head_ranges_deg["beta"]
    assert (a["angles"][:, 0] >= lo).all() and (a["angles"][:, 0] <= hi).all()
