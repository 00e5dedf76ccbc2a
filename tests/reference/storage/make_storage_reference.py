#!/usr/bin/env python3
"""What OpenSim 4.6 reads from neckload's storage files (.sto, .mot).

Run once, by hand, with OpenSim 4.6 from PyPI (Python 3.11), after
`cargo build`:

    python3.11 -m venv /tmp/osimenv && /tmp/osimenv/bin/pip install opensim==4.6
    /tmp/osimenv/bin/python tests/reference/storage/make_storage_reference.py \\
        target/debug/neckload \\
        ../shared/models/hyoid-1.2/HYOID_1.2_ScaledStrenght_UpdatedInertia.osim

It writes neckload's files with the CLI (the commands are in COMMANDS, and
tests/storage.rs writes the same ones), reads each with OpenSim's
TimeSeriesTable and Storage, and records, committed in
tests/reference/storage/opensim_read.json:

- per file: the column labels, the times and every value as OpenSim read
  them, and whether Storage says inDegrees;
- for the HYOID motion (.mot): HYOID's .osim model driven by it — the
  Storage converted to radians by the model, its last row set on the
  model's coordinates, the model assembled (its coupler constraints), and
  the skull's origin in ground (m) — and the coordinates' values OpenSim
  then holds.

`cargo test --test storage` compares neckload's files, written afresh,
with these: OpenSim reads from them what neckload means.
"""
import json
import os
import subprocess
import sys
import tempfile

import opensim as osim

COMMANDS = {
    "sweep.sto": ["sweep", "--angle", "beta", "--from", "-30", "--to", "30", "--step", "10"],
    "rear8.sto": ["--model-name", "hyoid12", "simulate", "--scenario", "rear8", "--duration", "0.02",
                  "--dt-out", "0.005"],
    "rear8.mot": ["--model-name", "hyoid12", "simulate", "--scenario", "rear8", "--duration", "0.02",
                  "--dt-out", "0.005"],
}


def read(path):
    table = osim.TimeSeriesTable(path)
    labels = list(table.getColumnLabels())
    times = list(table.getIndependentColumn())
    values = [[table.getDependentColumnAtIndex(c)[r] for c in range(len(labels))]
              for r in range(len(times))]
    storage = osim.Storage(path)
    return {"labels": labels, "times": times, "values": values,
            "in_degrees": bool(storage.isInDegrees()), "storage_rows": storage.getSize()}


def drive(osim_path, mot_path):
    model = osim.Model(osim_path)
    state = model.initSystem()
    storage = osim.Storage(mot_path)
    model.getSimbodyEngine().convertDegreesToRadians(storage)
    a = storage.getColumnLabels()
    labels = [a.get(i) for i in range(1, a.getSize())]
    last = storage.getStateVector(storage.getSize() - 1).getData()
    for i, name in enumerate(labels):
        model.updCoordinateSet().get(name).setValue(state, last.get(i), False)
    model.assemble(state)
    model.realizePosition(state)
    skull = model.getBodySet().get("skull").getPositionInGround(state)
    return {
        "radians": {name: last.get(i) for i, name in enumerate(labels)},
        "held": {name: model.getCoordinateSet().get(name).getValue(state) for name in labels},
        "skull_origin_in_ground_m": [skull.get(k) for k in range(3)],
    }


def main(cli, osim_path):
    out = {"opensim": osim.GetVersionAndDate(), "commands": COMMANDS, "files": {}}
    with tempfile.TemporaryDirectory() as d:
        for name, args in COMMANDS.items():
            path = os.path.join(d, name)
            subprocess.run([cli, *args, "--csv", path], check=True, capture_output=True)
            out["files"][name] = read(path)
        out["drive"] = drive(osim_path, os.path.join(d, "rear8.mot"))
    here = os.path.dirname(os.path.abspath(__file__))
    with open(os.path.join(here, "opensim_read.json"), "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
