"""A population study on Dask: many necks, postures and G loads at once.

Each sample is a posture (β, α, γ uniform over the model's ranges), a
head mass, a muscle strength and a +Gz load. The study reports the share of
samples beyond the muscles and the distribution of the C7–T1 compression
among those the muscles hold (docs/python.md §A population study on Dask).

    python population_study.py                          # 10⁶ samples, 1991 model, a LocalCluster of 2 workers
    python population_study.py --model hyoid12 --samples 100000
    python population_study.py --scheduler tcp://10.0.0.5:8786   # the same study on a running cluster
    python population_study.py --measure                # throughput serial vs the cluster, overhead per task

Written once with dask.distributed: the default is a LocalCluster on this
machine (no set-up); ``--scheduler ADDRESS`` points the same script at a
running scheduler (``dask scheduler`` and ``dask worker ADDRESS`` on the
machines). Each task draws its own samples from (seed, task index), so
only the model (pickled once, scattered to every worker) and each task's
small summary travel.
"""

from __future__ import annotations

import argparse
import json
import sys
import time

import numpy as np

import neckload

# The C7–T1 compression histogram: 0 … 20 kN by 25 N.
BIN_N = 25.0
BINS = 800

# The 1991 model's head weight (its §3: 45 N, Williams and Lissner 1962),
# varied ±10 % (1 SD), as the paper's sensitivity analysis varies it.
HEAD_WEIGHT_N = (45.0, 4.5)
# The muscles' strength: a multiple of the model's capacities (50 N/cm²).
STRENGTH = (0.7, 1.3)
# +Gz: from standing (1 G) to a fighter's sustained 9 G.
GZ = (1.0, 9.0)
# HYOID carries its own head mass: an added mass (a helmet) instead, kg.
ADDED_KG = (0.0, 2.0)


def draw(model: neckload.Model, n: int, seed: int, task: int) -> dict:
    """Task `task`'s n samples: the same for the same (seed, task) on any machine."""
    rng = np.random.default_rng([seed, task])
    r = model.head_ranges_deg
    angles = np.column_stack([rng.uniform(*r[a], n) for a in ("beta", "alpha", "gamma")])
    s = {"angles": angles, "gz": rng.uniform(*GZ, n)}
    if model.name == "snijders1991":
        s["head_weight"] = np.clip(rng.normal(*HEAD_WEIGHT_N, n), 30.0, 60.0)
        s["strength"] = rng.uniform(*STRENGTH, n)
    else:
        s["helmet"] = rng.uniform(*ADDED_KG, n)
    return s


def run_task(model: neckload.Model, n: int, seed: int, task: int) -> dict:
    """Solves one task's samples on one thread; returns its summary."""
    t0 = time.perf_counter()
    s = draw(model, n, seed, task)
    if model.name == "snijders1991":
        b = model.solve_batch(s["angles"], gz=s["gz"], head_weight=s["head_weight"],
                              threads=1, capacity=True)
        k = b.capacity_factor
        # Beyond the muscles: no way of sharing the load (all bodies at
        # once, any criterion) within this neck's strength × the model's
        # capacities.
        within = np.isfinite(k) & (k <= s["strength"])
        # Held as the paper's statics shares the load: a tension-only
        # balance body by body whose every muscle is within this neck's
        # strength (its forces, and so its compression, are this neck's).
        used = np.nanmax(b.muscle_force_n / b.muscle_capacity_n, axis=1, initial=0.0)
        held = (b.status == 0) & (used <= s["strength"])
    else:
        b = model.solve_batch(s["angles"], gz=s["gz"], helmet=s["helmet"], threads=1)
        # HYOID's static optimisation keeps every activation within 1: a
        # solved posture is one its muscles hold.
        held = within = b.status == 0
    c7t1 = b.joints.index("FR" if "FR" in b.joints else "C7-T1")
    compression = b.joint_load_n[held, c7t1, 0]
    hist = np.bincount(np.clip((compression / BIN_N).astype(int), 0, BINS - 1), minlength=BINS)
    return {"task": task, "n": n, "held": int(held.sum()), "within": int(within.sum()), "hist": hist, "sum": float(compression.sum()),
            "max": float(compression.max(initial=0.0)), "seconds": time.perf_counter() - t0}


def percentile(hist: np.ndarray, q: float) -> float:
    """The q-th percentile read from the histogram (the bin's upper edge)."""
    c = np.cumsum(hist)
    return float((np.searchsorted(c, q / 100.0 * c[-1]) + 1) * BIN_N)


def summarise(parts: list, wall_s: float) -> dict:
    # In task order, so that the sums do not depend on which task ended first.
    parts = sorted(parts, key=lambda p: p["task"])
    hist = sum(p["hist"] for p in parts)
    n = sum(p["n"] for p in parts)
    held = sum(p["held"] for p in parts)
    within = sum(p["within"] for p in parts)
    return {
        "samples": n,
        # No sharing of the load within this neck's strength holds it.
        "beyond_muscles_share": 1.0 - within / n,
        # Held by the model's own statics, every muscle within strength:
        # the postures whose compression is reported.
        "held_share": held / n,
        "c7t1_compression_n": {
            "mean": sum(p["sum"] for p in parts) / max(held, 1),
            "p5": percentile(hist, 5), "p50": percentile(hist, 50), "p95": percentile(hist, 95),
            "p99": percentile(hist, 99), "max": max(p["max"] for p in parts),
        },
        "wall_s": wall_s, "task_s": sum(p["seconds"] for p in parts),
        "samples_per_s": n / wall_s,
    }


def client_for(scheduler: str | None, workers: int):
    """A client of the running scheduler, or of a new LocalCluster."""
    from dask.distributed import Client, LocalCluster

    if scheduler:
        return Client(scheduler), None
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                           dashboard_address=None)
    return Client(cluster), cluster


def study(model: neckload.Model, samples: int, chunk: int, seed: int, client) -> dict:
    """The study on the cluster: one task per chunk, the model scattered once."""
    tasks = [(i, min(chunk, samples - i * chunk)) for i in range((samples + chunk - 1) // chunk)]
    t0 = time.perf_counter()
    m = client.scatter(model, broadcast=True)
    futures = [client.submit(run_task, m, n, seed, i, pure=False) for i, n in tasks]
    done, parts = 0, []
    from dask.distributed import as_completed

    for f in as_completed(futures):
        parts.append(f.result())
        done += 1
        print(f"\r  {done}/{len(tasks)} tasks", end="", file=sys.stderr, flush=True)
    print(file=sys.stderr)
    return summarise(parts, time.perf_counter() - t0)


def measure(model: neckload.Model, chunk: int, seed: int, client, workers: int) -> dict:
    """Samples per second per core serially and on the cluster, and the
    cluster's overhead per task (no-op tasks, and the study's own)."""
    serial_tasks = 4
    t0 = time.perf_counter()
    parts = [run_task(model, chunk, seed, i) for i in range(serial_tasks)]
    serial_s = time.perf_counter() - t0
    serial_rate = serial_tasks * chunk / serial_s
    n_tasks = 8 * workers
    on_cluster = study(model, n_tasks * chunk, chunk, seed, client)
    t0 = time.perf_counter()
    client.gather(client.map(lambda i: i, range(400), pure=False))
    noop_s = (time.perf_counter() - t0) / 400
    return {
        "serial_samples_per_s_per_core": serial_rate,
        "cluster_workers": workers,
        "cluster_samples_per_s": on_cluster["samples_per_s"],
        "cluster_samples_per_s_per_core": on_cluster["samples_per_s"] / workers,
        "efficiency": on_cluster["samples_per_s"] / (workers * serial_rate),
        "noop_task_overhead_ms": noop_s * 1000.0,
        "study_overhead_per_task_ms": 1000.0 * (on_cluster["wall_s"] - on_cluster["task_s"] / workers) / n_tasks,
        "chunk": chunk,
        "serial_check_samples": sum(p["n"] for p in parts),
    }


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--model", default="snijders1991", choices=neckload.builtin_names()[:2])
    p.add_argument("--samples", type=int, default=None,
                   help="samples in all (default 10⁶ for the 1991 model, 10⁵ for HYOID)")
    p.add_argument("--chunk", type=int, default=20000, help="samples per task")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--scheduler", default=None,
                   help="a running Dask scheduler's address (default: a LocalCluster here)")
    p.add_argument("--workers", type=int, default=2, help="the LocalCluster's workers (one thread each)")
    p.add_argument("--measure", action="store_true",
                   help="time serial vs the cluster and the overhead per task instead")
    p.add_argument("--json", default=None, help="write the result as JSON to this file")
    a = p.parse_args(argv)
    if a.samples is not None and a.samples < 1 or a.chunk < 1:
        p.error("--samples and --chunk must be at least 1")
    model = neckload.Model.builtin(a.model)
    samples = a.samples or (1_000_000 if a.model == "snijders1991" else 100_000)
    client, cluster = client_for(a.scheduler, a.workers)
    try:
        workers = len(client.scheduler_info()["workers"])
        if a.measure:
            out = measure(model, a.chunk, a.seed, client, workers)
        else:
            out = study(model, samples, a.chunk, a.seed, client)
        out.update({"model": a.model, "seed": a.seed, "workers": workers})
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    print(json.dumps(out, indent=2))
    if a.json:
        with open(a.json, "w") as f:
            json.dump(out, f, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
