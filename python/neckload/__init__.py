"""neckload: the forces in the human neck, from Python.

The physics core of neckload (Rust) behind one class, :class:`Model`:

>>> import neckload
>>> m = neckload.Model.builtin("snijders1991")
>>> s = m.solve(beta=20)              # 20° of head flexion, 1 G
>>> round(s.forces_n()["FR"])         # the C7-T1 joint reaction, N
176

Every result carries the same fields as the command line's JSON
(``neckload solve --json``, docs/json.md), as attributes and as
``to_dict()``. Units are in the names: ``_n`` newtons, ``_mm``
millimetres, ``_deg`` degrees, ``_nm`` N·m, ``_kg``, ``_s``; accelerations
in G (x ventral, y left, z cranial; 1 G of gravity is ``gz=1``).

Bad input raises ``ValueError`` with the core's message (the CLI's words);
a posture beyond the muscles is a result whose ``status`` says so.
"""

from __future__ import annotations

import copy
import csv
import io
import json
import os
from typing import Any, Dict, Iterable, List, NamedTuple, Optional, Sequence, Tuple, Union

import numpy as np

from . import _neckload

__version__: str = _neckload.__version__
__all__ = ["Model", "Solution", "Batch", "Sweep", "Simulation", "Strength", "Coordinate",
           "builtin_names", "read_sto"]

ArrayLike = Union[float, Sequence[float], np.ndarray]


def builtin_names() -> List[str]:
    """The names of the built-in models ("snijders1991", "hyoid12", "ninebody")."""
    return _neckload.Model.builtin_names()


def read_sto(path: Union[str, "os.PathLike[str]"]) -> Tuple[Dict[str, str], Dict[str, np.ndarray]]:
    """An OpenSim storage or motion file (``.sto``, ``.mot``; as ``neckload
    sweep --csv F.sto``, ``simulate --csv F.sto`` or ``F.mot`` and
    ``inverse --out F.sto`` write them, or OpenSim's own tools): its header
    (the title under ``"name"``, then every ``key=value`` line) and its
    columns by label as float arrays (NaN kept), ``time`` first."""
    with open(os.fspath(path)) as f:
        lines = f.read().splitlines()
    try:
        end = next(i for i, l in enumerate(lines) if l.strip() == "endheader")
    except StopIteration:
        raise ValueError(f"{os.fspath(path)}: no 'endheader' line: not an OpenSim storage file") from None
    header: Dict[str, str] = {"name": lines[0].strip()} if end > 0 and "=" not in lines[0] else {}
    for l in lines[:end]:
        if "=" in l:
            k, v = l.split("=", 1)
            header[k.strip()] = v.strip()
    labels = lines[end + 1].split("\t")
    rows = [l.split("\t") for l in lines[end + 2:] if l.strip()]
    for i, r in enumerate(rows):
        if len(r) != len(labels):
            raise ValueError(f"{os.fspath(path)}:{end + 3 + i}: {len(r)} cells for {len(labels)} columns")
    data = np.asarray(rows, dtype=float).reshape(len(rows), len(labels))
    return header, {name: data[:, i] for i, name in enumerate(labels)}


class Coordinate(NamedTuple):
    """One of a model's coordinates: its name, label and range in degrees."""

    name: str
    label: str
    min_deg: float
    max_deg: float


class _Document:
    """A JSON document of the core, its top-level fields as attributes."""

    def __init__(self, doc: Dict[str, Any]):
        object.__setattr__(self, "_doc", doc)

    def __getattr__(self, name: str) -> Any:
        try:
            return self._doc[name]
        except KeyError:
            raise AttributeError(
                f"{type(self).__name__} has no field {name!r}; its fields: {', '.join(self._doc)}"
            ) from None

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError(f"{type(self).__name__} is read-only")

    def __dir__(self) -> Iterable[str]:
        return list(super().__dir__()) + list(self._doc)

    def to_dict(self) -> Dict[str, Any]:
        """The document as the CLI's JSON gives it (a deep copy)."""
        return copy.deepcopy(self._doc)

    def to_json(self) -> str:
        """The document as JSON text."""
        return json.dumps(self._doc, indent=2)

    def __eq__(self, other: object) -> bool:
        return type(other) is type(self) and other._doc == self._doc  # type: ignore[attr-defined]

    def __repr__(self) -> str:
        return f"<{type(self).__name__} {self._doc.get('model')!r} status={self._doc.get('status')!r}>"


class Solution(_Document):
    """One solved posture: the fields of ``neckload solve --json`` (docs/json.md)."""

    @property
    def ok(self) -> bool:
        """Whether the muscles hold the posture (``status == "ok"``)."""
        return self._doc.get("status") == "ok"

    def forces_n(self) -> Dict[str, Optional[float]]:
        """Every force by name, N: the 1991 model's ``forces`` (muscles, FT,
        FN, FK, FR), or a chain model's muscles (``force_n``); ``None``
        where its step was not solved."""
        if "forces" in self._doc:
            return {f["name"]: f["value_n"] for f in self._doc["forces"]}
        return {m["name"]: m["force_n"] for m in self._doc.get("muscles", [])}

    def joint_loads_n(self) -> Dict[str, Optional[Tuple[float, float, float]]]:
        """Each framed joint's load, N: (compression, AP shear, lateral shear)."""
        out: Dict[str, Optional[Tuple[float, float, float]]] = {}
        for s in self._doc.get("steps", []):
            j = s.get("joint_load")
            if "joint_load" in s:
                out[s["reaction"]] = None if j is None else (j["compression_n"], j["shear_ap_n"], j["shear_lateral_n"])
        for j in self._doc.get("joints", []):
            l = j["joint_load"]
            out[j["joint"].replace("\u2013", "-").split(" ")[0]] = (l["compression_n"], l["shear_ap_n"], l["shear_lateral_n"])
        return out


class Strength(_Document):
    """The 1991 model's neck strength at one posture: the fields of
    ``neckload strength --json`` (docs/json.md §Strength)."""

    def principal_strengths(self) -> Dict[str, Optional[float]]:
        """The six principal strengths by direction (N·m, or N for a pad)."""
        return {d["direction"]: d["strength"] for d in self._doc["principal"]}

    def __repr__(self) -> str:
        return f"<Strength at {self._doc.get('pose_deg')} push={self._doc.get('push')!r}>"


def _arrays(value: Any) -> Any:
    """Lists of numbers (or of lists of numbers) as NumPy arrays, recursively."""
    if isinstance(value, dict):
        return {k: _arrays(v) for k, v in value.items()}
    if isinstance(value, list) and value:
        if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value):
            return np.asarray(value, dtype=float)
        if all(isinstance(v, bool) for v in value):
            return np.asarray(value, dtype=bool)
        if all(isinstance(v, list) for v in value):
            try:
                return np.asarray(value, dtype=float)
            except (TypeError, ValueError):
                pass
        return [_arrays(v) for v in value]
    return value


class Simulation(_Document):
    """A chain model's motion: the fields of ``neckload simulate --json``
    (docs/json.md §Simulation), every series a NumPy array against
    ``time_s`` (``q_deg``: times × coordinates)."""

    def __init__(self, doc: Dict[str, Any]):
        super().__init__(doc)
        object.__setattr__(self, "_arrays", _arrays(doc))

    def __getattr__(self, name: str) -> Any:
        arrays = object.__getattribute__(self, "_arrays")
        if name in arrays:
            return arrays[name]
        return super().__getattr__(name)


class Batch(dict):
    """Many postures solved at once (``Model.solve_batch``), a dict of arrays:

    - ``muscle_force_n``: N × muscles, N (NaN where a step was not solved);
    - ``muscle_capacity_n``: N × muscles, each muscle's force at full
      activation in that posture, N (the 1991 model's ``capacity_n``, a
      chain's ``full_activation_force_n``): force / capacity is the share
      of its strength a muscle uses;
    - ``joint_load_n``: N × joints × 3, N: (compression, AP shear, lateral
      shear) per framed joint, as the JSON's ``joint_load``;
    - ``status``: N, int8: 0 the muscles hold the posture, 1 they do not
      (the 1991 model's ``infeasible``, a chain's ``beyond-strength``);
    - ``muscles``, ``joints``: the column names;
    - ``capacity_factor``: N, only with ``capacity=True``.
    """

    def __getattr__(self, name: str) -> Any:
        try:
            return self[name]
        except KeyError:
            raise AttributeError(name) from None


class Sweep:
    """One head angle stepped over its range (``Model.sweep``): the CSV of
    ``neckload sweep`` (``csv``) and its columns as arrays (``columns``:
    numbers as float arrays, with NaN in empty cells; words as lists)."""

    def __init__(self, text: str, poses: int, failed: int):
        self.csv = text
        self.poses = poses
        self.failed = failed
        rows = list(csv.reader(io.StringIO(text)))
        header, body = rows[0], rows[1:]
        self.columns: Dict[str, Any] = {}
        for i, name in enumerate(header):
            cells = [r[i] if i < len(r) else "" for r in body]
            try:
                self.columns[name] = np.asarray([float(c) if c != "" else np.nan for c in cells])
            except ValueError:
                self.columns[name] = cells

    def __getitem__(self, name: str) -> Any:
        return self.columns[name]

    def __repr__(self) -> str:
        return f"<Sweep {self.poses} poses, {self.failed} failed, {len(self.columns)} columns>"


def _loads(gx: float, gy: float, gz: float, head_weight: Optional[float], helmet: Optional[float],
           helmet_com: Optional[Sequence[float]], segment_weights: bool) -> Dict[str, Any]:
    return {
        "gx": float(gx), "gy": float(gy), "gz": float(gz),
        "head_weight": None if head_weight is None else float(head_weight),
        "helmet": None if helmet is None else float(helmet),
        "helmet_com": None if helmet_com is None else [float(v) for v in helmet_com],
        "segment_weights": bool(segment_weights),
    }


def _options(criterion: Optional[str], paths: Optional[str], muscle_curve: Optional[str],
             bounded: bool, passive: bool, fibre_force: Optional[str]) -> Dict[str, Any]:
    return {
        "criterion": criterion, "paths": paths, "muscle_curve": muscle_curve,
        "bounded": bool(bounded), "passive": bool(passive), "fibre_force": fibre_force,
    }


def _column(value: Optional[ArrayLike], n: int, name: str) -> Optional[np.ndarray]:
    """A per-row load: a scalar for every row, or N values."""
    if value is None:
        return None
    a = np.asarray(value, dtype=np.float64)
    if a.ndim == 0:
        return np.full(n, float(a))
    if a.shape != (n,):
        raise ValueError(f"{name} has shape {a.shape}: give one value, or one per posture ({n})")
    return np.ascontiguousarray(a)


def _batch_loads(n: int, gx: ArrayLike, gy: ArrayLike, gz: ArrayLike,
                 head_weight: Optional[ArrayLike], helmet: Optional[ArrayLike],
                 helmet_com: Optional[Sequence[float]], segment_weights: bool) -> Dict[str, Any]:
    """A batch's per-row loads, each broadcast to N values (or None)."""
    return {
        "gx": _column(gx, n, "gx"), "gy": _column(gy, n, "gy"), "gz": _column(gz, n, "gz"),
        "head_weight": _column(head_weight, n, "head_weight"),
        "helmet": _column(helmet, n, "helmet"),
        "helmet_com": None if helmet_com is None else [float(v) for v in helmet_com],
        "segment_weights": bool(segment_weights),
    }


class Model:
    """A neck model: the 1991 model (``"snijders1991"``), HYOID 1.2
    (``"hyoid12"``), seed 001's nine-body chain (``"ninebody"``), or a
    model file. Picklable: a pickle carries the built-in name or the file's
    text, so a model travels to worker processes (multiprocessing, Dask)."""

    def __init__(self, native: "_neckload.Model"):
        self._m = native

    @staticmethod
    def builtin(name: str) -> "Model":
        """A built-in model by name (see :func:`builtin_names`)."""
        return Model(_neckload.Model.builtin(name))

    @staticmethod
    def from_file(path: Union[str, "os.PathLike[str]"]) -> "Model":
        """A model file (TOML, ``kind = "chain"`` or the 1991 model's
        layout); a bad file raises ``ValueError`` naming FILE:LINE:COL."""
        return Model(_neckload.Model.from_file(os.fspath(path)))

    @staticmethod
    def from_text(text: str, origin: str = "<text>") -> "Model":
        """A model file's text; ``origin`` names it in errors."""
        return Model(_neckload.Model.from_text(text, origin))

    @property
    def name(self) -> str:
        """Its name (``--model-name``), ``file:PATH`` for a file."""
        return self._m.name

    @property
    def label(self) -> str:
        return self._m.label

    @property
    def coordinates(self) -> List[Coordinate]:
        """Its coordinates and their ranges, degrees (the head angles β,
        α, γ for the 1991 model; a chain's own, e.g. pitch1 … pitch7)."""
        return [Coordinate(*c) for c in self._m.coordinates]

    @property
    def head_ranges_deg(self) -> Dict[str, Tuple[float, float]]:
        """The head angles' ranges, degrees: {"beta": (min, max), …}."""
        return dict(self._m.head_ranges_deg)

    @property
    def muscles(self) -> List[str]:
        """The muscles, in the order of a batch's ``muscle_force_n`` columns."""
        return self._m.muscles

    @property
    def joints(self) -> List[str]:
        """The framed joints, in the order of a batch's ``joint_load_n``."""
        return self._m.joints

    def solve(self, beta: float = 0.0, alpha: float = 0.0, gamma: float = 0.0, *,
              coordinates: Optional[Dict[str, float]] = None,
              gx: float = 0.0, gy: float = 0.0, gz: float = 1.0,
              head_weight: Optional[float] = None, helmet: Optional[float] = None,
              helmet_com: Optional[Sequence[float]] = None, segment_weights: bool = False,
              criterion: Optional[str] = None, paths: Optional[str] = None,
              muscle_curve: Optional[str] = None, bounded: bool = False,
              passive: bool = False, fibre_force: Optional[str] = None) -> Solution:
        """One posture, every muscle and joint force: ``neckload solve --json``.

        beta, alpha, gamma: head flexion (+), lateral flexion (+ left) and
        axial rotation (+ left), degrees. coordinates: a chain model's own
        coordinates set after the head angles are split, {name: degrees}.
        gx, gy, gz: the acceleration in G (gz=1: gravity). head_weight: N
        (the 1991 model). helmet: kg, at helmet_com (mm; the model's
        default point). criterion, paths, muscle_curve, bounded, passive,
        fibre_force: as the CLI's flags of the same names.
        """
        coords = [(str(k), float(v)) for k, v in (coordinates or {}).items()]
        doc = self._m._solve(
            [float(beta), float(alpha), float(gamma)], coords,
            _loads(gx, gy, gz, head_weight, helmet, helmet_com, segment_weights),
            _options(criterion, paths, muscle_curve, bounded, passive, fibre_force),
        )
        return Solution(json.loads(doc))

    def solve_batch(self, angles: Optional[Any] = None, *, coordinates: Optional[Any] = None,
                    gx: ArrayLike = 0.0, gy: ArrayLike = 0.0, gz: ArrayLike = 1.0,
                    head_weight: Optional[ArrayLike] = None, helmet: Optional[ArrayLike] = None,
                    helmet_com: Optional[Sequence[float]] = None, segment_weights: bool = False,
                    criterion: Optional[str] = None, paths: Optional[str] = None,
                    muscle_curve: Optional[str] = None, bounded: bool = False,
                    passive: bool = False, fibre_force: Optional[str] = None,
                    threads: Optional[int] = None, capacity: bool = False) -> Batch:
        """Many postures at once, solved in Rust on every core (``threads``
        to limit them) with the GIL released.

        angles: N × 3 (β, α, γ, degrees), or coordinates: N × k (the
        model's coordinates in ``Model.coordinates`` order, degrees). gx,
        gy, gz, head_weight, helmet: one value for every row or N values.
        capacity: also compute each row's ``capacity_factor`` (the 1991
        model: the smallest multiple of the muscles' capacities that holds
        the posture, the JSON's ``validity.capacity_factor``; a linear
        programme per row; NaN where none holds it, and for the chain
        models, whose statics bounds every activation by 1 itself).
        Returns a :class:`Batch`; a bad row raises ``ValueError`` naming it
        ("row 17: …"). The same numbers as ``solve`` row by row.
        """
        a = None if angles is None else np.ascontiguousarray(np.asarray(angles, dtype=np.float64).reshape(-1, 3))
        c = None
        if coordinates is not None:
            c = np.ascontiguousarray(np.asarray(coordinates, dtype=np.float64))
            if c.ndim == 1:
                c = c.reshape(1, -1)
        n = len(a) if a is not None else (len(c) if c is not None else 0)
        loads = _batch_loads(n, gx, gy, gz, head_weight, helmet, helmet_com, segment_weights)
        out = self._m._solve_batch(a, c, loads,
                                   _options(criterion, paths, muscle_curve, bounded, passive, fibre_force),
                                   {"threads": threads, "capacity": bool(capacity)})
        return Batch(out)

    def sweep(self, angle: str = "beta", start: Optional[float] = None, stop: Optional[float] = None,
              step: float = 1.0, *, beta: float = 0.0, alpha: float = 0.0, gamma: float = 0.0,
              gx: float = 0.0, gy: float = 0.0, gz: float = 1.0,
              head_weight: Optional[float] = None, helmet: Optional[float] = None,
              helmet_com: Optional[Sequence[float]] = None, segment_weights: bool = False,
              criterion: Optional[str] = None, paths: Optional[str] = None,
              muscle_curve: Optional[str] = None, bounded: bool = False,
              passive: bool = False, fibre_force: Optional[str] = None) -> Sweep:
        """``angle`` ("beta", "alpha" or "gamma") from ``start`` to ``stop``
        (its range's ends where left out) by ``step`` degrees, the other
        angles held: ``neckload sweep``'s CSV as a :class:`Sweep`."""
        text, poses, failed = self._m._sweep(
            angle, start, stop, float(step), [float(beta), float(alpha), float(gamma)],
            _loads(gx, gy, gz, head_weight, helmet, helmet_com, segment_weights),
            _options(criterion, paths, muscle_curve, bounded, passive, fibre_force),
        )
        return Sweep(text, poses, failed)

    def strength(self, beta: float = 0.0, alpha: float = 0.0, gamma: float = 0.0, *,
                 directions: int = 26, pad: Optional[Sequence[float]] = None, stress: int = 50,
                 gx: float = 0.0, gy: float = 0.0, gz: float = 1.0,
                 head_weight: Optional[float] = None, helmet: Optional[float] = None,
                 helmet_com: Optional[Sequence[float]] = None, segment_weights: bool = False,
                 paths: Optional[str] = None, muscle_curve: Optional[str] = None) -> Strength:
        """The 1991 model's neck strength as a dynamometer measures it:
        the largest push of the muscles on the head in each of six principal
        directions and ``directions`` more over the sphere, every joint in
        balance; ``neckload strength --json`` (docs/json.md §Strength).

        pad: a pad's point on the head (mm, head coordinates) to push with a
        force (N) instead of a pure moment (N·m). stress: 50 or 46 N/cm².
        """
        doc = self._m._strength(
            [float(beta), float(alpha), float(gamma)],
            _loads(gx, gy, gz, head_weight, helmet, helmet_com, segment_weights),
            _options(None, paths, muscle_curve, False, False, None),
            {"directions": int(directions), "stress": int(stress),
             "pad": None if pad is None else [float(v) for v in pad]},
        )
        return Strength(json.loads(doc))

    def strength_batch(self, angles: Any, *, pad: Optional[Sequence[float]] = None, stress: int = 50,
                       gx: ArrayLike = 0.0, gy: ArrayLike = 0.0, gz: ArrayLike = 1.0,
                       head_weight: Optional[ArrayLike] = None, helmet: Optional[ArrayLike] = None,
                       helmet_com: Optional[Sequence[float]] = None, segment_weights: bool = False,
                       paths: Optional[str] = None, muscle_curve: Optional[str] = None,
                       threads: Optional[int] = None) -> Batch:
        """The six principal strengths at N postures (N × 3 angles, per-row
        loads as ``solve_batch``), in Rust on every core: a :class:`Batch`
        with ``strength`` (N × 6, N·m or N for a pad; NaN where the muscles
        cannot hold the posture's own loads), ``limited_at_step`` (N × 6:
        the index into ``steps`` of the joint whose ceiling limits, −1
        where the chain as a whole does), ``directions``, ``steps``,
        ``unit``. The same numbers as ``strength`` row by row."""
        a = np.ascontiguousarray(np.asarray(angles, dtype=np.float64).reshape(-1, 3))
        n = len(a)
        loads = _batch_loads(n, gx, gy, gz, head_weight, helmet, helmet_com, segment_weights)
        out = self._m._strength_batch(
            a, loads, _options(None, paths, muscle_curve, False, False, None),
            {"directions": 0, "stress": int(stress),
             "pad": None if pad is None else [float(v) for v in pad]},
            threads)
        return Batch(out)

    def simulate(self, scenario: Optional[str] = None, *,
                 half_sine: Optional[Tuple[float, float]] = None,
                 pulse: Optional[Union[Any, str, "os.PathLike[str]"]] = None,
                 start: Optional[str] = None, excitation: Optional[float] = None,
                 helmet: Optional[float] = None, duration: Optional[float] = None,
                 dt_out: float = 0.001, damping: bool = True, limits: bool = True,
                 limit_stiffness: Optional[float] = None,
                 restraint: Optional[Tuple[float, float]] = None) -> Simulation:
        """A chain model's forward dynamics: ``neckload simulate --json``.

        scenario: "rear8", "rear6", "rear4", "frontal8", "gz9",
        "gz9-helmet" or "ejection"; or half_sine=(peak_g, duration_s) (T1
        forward; a negative peak is frontal); or pulse: an N × 2…4 array
        (t_s, forward_g[, up_g[, t1_extension_rad_s2]]) or a pulse CSV
        file's path. start: "excited" (default), "balanced" or "rest".
        excitation: every muscle held at 0…1. helmet: kg. duration, dt_out:
        s. restraint: (backset_mm, height_mm).
        """
        table, path = None, None
        if isinstance(pulse, (str, os.PathLike)):
            path = os.fspath(pulse)
        elif pulse is not None:
            table = np.ascontiguousarray(np.asarray(pulse, dtype=np.float64))
            if table.ndim != 2:
                raise ValueError(f"pulse has shape {table.shape}: give N × 2, 3 or 4 (t_s, forward_g, up_g, t1_extension_rad_s2)")
        arg = {
            "scenario": scenario,
            "half_sine": None if half_sine is None else (float(half_sine[0]), float(half_sine[1])),
            "pulse": table, "pulse_file": path, "start": start,
            "excitation": None if excitation is None else float(excitation),
            "helmet": None if helmet is None else float(helmet),
            "duration": None if duration is None else float(duration),
            "dt_out": float(dt_out), "damping": bool(damping), "limits": bool(limits),
            "limit_stiffness": None if limit_stiffness is None else float(limit_stiffness),
            "restraint": None if restraint is None else (float(restraint[0]), float(restraint[1])),
        }
        return Simulation(json.loads(self._m._simulate(arg)))

    def __reduce__(self) -> Tuple[Any, Tuple[Any, ...]]:
        return (Model, (self._m,))

    def __repr__(self) -> str:
        return f"<neckload.Model {self.name!r}: {self.label}>"
