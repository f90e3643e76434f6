"""packsim from Python: scenarios, runs, dumps, analysis and pictures as numpy arrays.

Every call is a thin layer over the C++ code the ``packsim`` program runs (the native
module ``packsim._packsim``); nothing is computed twice. Units are SI as in the dumps:
positions, radii and half extents in metres, quaternions ``(w, x, y, z)`` body -> world.
See docs/python.md.

>>> import packsim
>>> s = packsim.Scenario.load("scenarios/hsp-spheres.toml", overrides={"particles.count": 20})
>>> run = packsim.run(s)
>>> run.positions.shape
(20, 3)
"""

from __future__ import annotations

import csv
import json
import operator
import os
import signal
import subprocess
import tempfile
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Dict, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _packsim
from ._packsim import InputError
from ._toml import toml_value

__all__ = [
    "InputError", "Scenario", "Frame", "Run", "Analysis", "Sweep",
    "run", "resume", "load_run", "read_dump", "read_trajectory", "write_dump", "analyze", "render", "sweep",
    "program", "known_scenario_keys", "__version__", "bullet_version",
]

__version__: str = _packsim.version
bullet_version: int = _packsim.bullet_version

PathLike = Union[str, os.PathLike]
Progress = Callable[[int, float], Any]


# --- scenarios -------------------------------------------------------------------------------

class Scenario:
    """A scenario read from a TOML file or text, with ``--set``-style overrides applied.

    Reading checks syntax, keys and types (``InputError`` with file:line:column, as the CLI);
    ``validate()`` also checks ranges and geometry, as ``packsim validate`` does.
    """

    def __init__(self, native: Any, source: Tuple[str, str], name: str, overrides: Dict[str, Any]):
        self._native = native
        self._source = source  # ("path", path) or ("text", text)
        self._name = name
        self._overrides = dict(overrides)

    @classmethod
    def load(cls, path: PathLike, overrides: Optional[Mapping[str, Any]] = None) -> "Scenario":
        """Reads a scenario file; ``overrides`` maps dotted keys to values, as ``--set KEY=VALUE``
        (``{"feed.batch": 5, "container.kind": "box"}``)."""
        overrides = dict(overrides or {})
        native = _packsim.NativeScenario.read(os.fspath(path), _override_pairs(overrides))
        return cls(native, ("path", os.fspath(path)), os.fspath(path), overrides)

    @classmethod
    def from_toml(cls, text: str, name: str = "<string>.toml",
                  overrides: Optional[Mapping[str, Any]] = None) -> "Scenario":
        """Reads a scenario from TOML text; ``name`` stands for the file: it appears in messages,
        names the default run directory, and its folder is where relative paths inside the text
        (``container.file``) are found."""
        overrides = dict(overrides or {})
        native = _packsim.NativeScenario.read_text(text, name, _override_pairs(overrides))
        return cls(native, ("text", text), name, overrides)

    def with_overrides(self, overrides: Mapping[str, Any]) -> "Scenario":
        """The same scenario with more overrides (later ones win)."""
        merged = {**self._overrides, **dict(overrides)}
        if self._source[0] == "path":
            return Scenario.load(self._source[1], merged)
        return Scenario.from_toml(self._source[1], self._name, merged)

    def validate(self) -> "Scenario":
        """Checks every range and the geometry, as ``packsim validate``; raises InputError."""
        self._native.resolved_toml()
        return self

    def to_toml(self) -> str:
        """The scenario.resolved.toml a run of it writes: every value used, defaults included."""
        return self._native.resolved_toml()

    @property
    def settings(self) -> Dict[str, Any]:
        """The resolved settings as a nested dict (``settings["feed"]["batch"]``)."""
        import tomllib
        return tomllib.loads(self.to_toml())

    @property
    def name(self) -> str:
        return self._name

    @property
    def overrides(self) -> Dict[str, Any]:
        return dict(self._overrides)

    @property
    def precision(self) -> str:
        """solver.precision: "float" or "double"."""
        return self._native.precision

    def __repr__(self) -> str:
        extra = f", overrides={self._overrides!r}" if self._overrides else ""
        return f"Scenario({self._name!r}{extra})"

    def __reduce__(self):
        # Pickled as what it was read from, so that it crosses to other processes (multiprocessing).
        return (_rebuild_scenario, (self._source, self._name, self._overrides))


def _rebuild_scenario(source: Tuple[str, str], name: str, overrides: Dict[str, Any]) -> Scenario:
    if source[0] == "path":
        return Scenario.load(source[1], overrides)
    return Scenario.from_toml(source[1], name, overrides)


def known_scenario_keys() -> list:
    """Every dotted key a scenario may set (materials.<name>.* for each material)."""
    return list(_packsim.known_scenario_keys())


def _override_pairs(overrides: Mapping[str, Any]) -> list:
    return [(str(k), toml_value(v)) for k, v in overrides.items()]


def _scenario(s: Union[Scenario, PathLike]) -> Scenario:
    return s if isinstance(s, Scenario) else Scenario.load(s)


# --- packings --------------------------------------------------------------------------------

@dataclass
class Frame:
    """One frame of a packing, as a LAMMPS dump holds it (SI units)."""
    ids: np.ndarray           # (N,) int64, 1-based in feed order
    types: np.ndarray         # (N,) int32, material index from 1
    positions: np.ndarray     # (N, 3) float64, m
    quaternions: np.ndarray   # (N, 4) float64, (w, x, y, z), body -> world
    radii: np.ndarray         # (N,) float64, m; 0 for dice
    half_extents: np.ndarray  # (N, 3) float64, m; 0 for spheres
    step: int = 0             # the dump's TIMESTEP (LAMMPS dumps hold no time: see summary.json)
    box_lo: np.ndarray = field(default_factory=lambda: np.zeros(3))
    box_hi: np.ndarray = field(default_factory=lambda: np.zeros(3))
    columns: Dict[str, np.ndarray] = field(default_factory=dict)  # extra dump columns (analysis labels)

    def __len__(self) -> int:
        return len(self.ids)

    @classmethod
    def _from_native(cls, d: Dict[str, Any]) -> "Frame":
        return cls(**d)


def _frame_of(packing: Union[Frame, "Run"], **arrays) -> Frame:
    """The Frame of a Frame or Run; arrays given beside it would be ignored, so they are refused."""
    given = [k for k, v in arrays.items() if v is not None]
    if given:
        raise ValueError(f"give either a Frame/Run or arrays, not both (got {', '.join(given)} too)")
    return packing.frame if isinstance(packing, Run) else packing


def read_dump(path: PathLike, frame: int = -1) -> Frame:
    """Frame ``frame`` of a LAMMPS text dump (0 the first, -1 the last, as in Python; IndexError
    when out of range)."""
    return Frame._from_native(_packsim.read_dump(os.fspath(path), operator.index(frame)))


def read_trajectory(path: PathLike) -> list:
    """Every frame of a LAMMPS text dump (e.g. a run's trajectory.dump), oldest first."""
    return [Frame._from_native(d) for d in _packsim.read_dump_frames(os.fspath(path))]


def write_dump(path: PathLike, packing: Union[Frame, "Run", None] = None, *, positions=None, radii=None,
               half_extents=None, quaternions=None, types=None, ids=None, step: int = 0,
               box_lo=None, box_hi=None, columns: Optional[Mapping[str, Any]] = None, force: bool = False) -> None:
    """Writes one frame as a LAMMPS text dump that OVITO opens (and ``packsim analyze`` reads).

    Give a Frame or Run, or the arrays. Missing arrays default to ids 1..N, type 1, identity
    quaternions, radius 0, half extents 0, and the box to the particles' bounds. ``columns``
    adds per-particle columns (one-word names). The file is written atomically; an existing
    file is kept unless ``force`` (InputError, as the CLI's ``-o``).
    """
    if packing is not None:
        f = _frame_of(packing, positions=positions, radii=radii, half_extents=half_extents, quaternions=quaternions,
                      types=types, ids=ids, box_lo=box_lo, box_hi=box_hi)
        positions, radii, half_extents, quaternions = f.positions, f.radii, f.half_extents, f.quaternions
        types, ids, step, box_lo, box_hi = f.types, f.ids, f.step, f.box_lo, f.box_hi
        columns = {**f.columns, **dict(columns or {})}
    if positions is None:
        raise ValueError("write_dump needs a Frame or Run, or positions=")
    _packsim.write_dump(os.fspath(path), positions, radii, half_extents, quaternions, types, ids, int(step), box_lo,
                        box_hi, dict(columns or {}), bool(force))


@dataclass
class Analysis:
    """The structure analysis of one packing: ``measures`` is the ``analysis`` object of
    summary.json (what ``packsim analyze`` prints); ``labels`` holds one array per label, with
    one value per particle, None where a label does not apply (docs/analysis.md)."""
    measures: Dict[str, Any]
    labels: Dict[str, Optional[np.ndarray]]
    vacancies: list = field(default_factory=list)  # vacancies.csv: node, layer, position, covering_ids, ...

    def __getitem__(self, key: str) -> Any:
        return self.measures[key]

    @property
    def structure(self) -> Optional[np.ndarray]:
        """(N,) int8 a-CNA class: 0 other, 1 FCC, 2 HCP, 3 BCC, 4 ICO (spheres)."""
        return self.labels["structure"]

    @property
    def interior(self) -> np.ndarray:
        return self.labels["interior"]

    @property
    def node_distance_d(self) -> Optional[np.ndarray]:
        """(N,) distance to the nearest node of the container's ideal lattice, in particle sizes."""
        return self.labels["node_distance_d"]

    @property
    def misorientation_deg(self) -> Optional[np.ndarray]:
        return self.labels["misorientation_deg"]


def analyze(positions: Union[np.ndarray, Frame, "Run"], *, scenario: Union[Scenario, PathLike, None] = None,
            radii=None, quaternions=None, half_extents=None, types=None, ids=None) -> Analysis:
    """Every structure measure of a packing in the scenario's container, as ``packsim analyze``.

    ``positions`` is an (N, 3) array in metres, or a Frame or Run (a Run brings its own
    scenario). Without ``radii`` and ``half_extents`` the particles are the scenario's: spheres
    of half particles.diameter, or dice of half particles.edge (which need ``quaternions``).
    """
    if isinstance(positions, (Frame, Run)):
        if scenario is None and isinstance(positions, Run):
            scenario = positions.scenario
        f = _frame_of(positions, radii=radii, quaternions=quaternions, half_extents=half_extents, types=types, ids=ids)
        positions, radii, half_extents, quaternions, types, ids = (
            f.positions, f.radii, f.half_extents, f.quaternions, f.types, f.ids)
    if scenario is None:
        raise ValueError("analyze needs scenario= (the container and particles), unless given a Run")
    native = _packsim.analyze(_scenario(scenario)._native, positions, radii, half_extents, quaternions, types, ids)
    return Analysis(json.loads(native["analysis_json"]), native["labels"], list(native["vacancies"]))


# --- runs ------------------------------------------------------------------------------------

@dataclass
class Run:
    """A finished (or interrupted) run: its directory's summary and final packing."""
    dir: Optional[str]          # the run directory; None when run(out=None) removed it
    status: str                 # "settled", "time reached", ... as summary.json
    exit_status: int            # the CLI's: 0, or 130 when interrupted
    summary: Dict[str, Any]     # summary.json
    frame: Frame                # the final packing (packing.dump, with its analysis labels)
    scenario: Scenario          # the resolved scenario it ran (scenario.resolved.toml)

    @property
    def analysis(self) -> Dict[str, Any]:
        """summary.json's ``analysis`` object."""
        return self.summary["analysis"]

    positions = property(lambda self: self.frame.positions, doc="(N, 3) float64, m")
    quaternions = property(lambda self: self.frame.quaternions, doc="(N, 4) float64, (w, x, y, z)")
    radii = property(lambda self: self.frame.radii, doc="(N,) float64, m")
    half_extents = property(lambda self: self.frame.half_extents, doc="(N, 3) float64, m")
    types = property(lambda self: self.frame.types, doc="(N,) int32")
    ids = property(lambda self: self.frame.ids, doc="(N,) int64")
    labels = property(lambda self: self.frame.columns,
                      doc="packing.dump's analysis columns (float64, the dump's names: structure, interior, wall, ...)")


def run(scenario: Union[Scenario, PathLike], out: Optional[PathLike] = None, progress: Optional[Progress] = None,
        force: bool = False) -> Run:
    """Runs a scenario exactly as ``packsim run SCENARIO --out OUT`` does (the same files, byte
    for byte) and returns its results.

    ``out=None`` runs into a temporary directory that is removed once the results are loaded
    (``Run.dir`` is then None). ``progress(particles_placed, simulated_s)`` is called on this
    thread a few times a second and once at the end. Ctrl-C stops the run at its next step; its
    directory is left consistent, as the CLI leaves it, and KeyboardInterrupt is raised.
    The GIL is released while the simulation runs.
    """
    s = _scenario(scenario)
    if s.precision != _packsim.bullet_precision:
        return _run_in_sibling(s, out, progress, force)
    if out is None:
        with tempfile.TemporaryDirectory(prefix="packsim-run-") as tmp:
            result = _run_native(s, os.path.join(tmp, "run"), progress, force=False)
            result.dir = None
            return result
    return _run_native(s, os.fspath(out), progress, force)


def _run_native(s: Scenario, out: str, progress: Optional[Progress], force: bool) -> Run:
    native = _packsim.run(s._native, out, force, progress)
    return _run_result(native)


def _read_summary(run_dir: str) -> Dict[str, Any]:
    with open(os.path.join(run_dir, "summary.json"), encoding="utf-8") as f:
        return json.load(f)


def _run_result(native: Dict[str, Any]) -> Run:
    # The scenario keeps its source's name, so relative paths in it resolve as they did.
    scenario = Scenario.from_toml(native["resolved_toml"], name=native["source_file"])
    return Run(native["dir"], native["status"], native["exit_status"], _read_summary(native["dir"]),
               Frame._from_native(native["frame"]), scenario)


def resume(run_dir: PathLike, progress: Optional[Progress] = None) -> Run:
    """Continues a stopped run from its checkpoint, as ``packsim run --resume RUN_DIR``."""
    run_dir = os.fspath(run_dir)
    resolved = Scenario.load(os.path.join(run_dir, "scenario.resolved.toml"))
    if resolved.precision != _packsim.bullet_precision:
        _call_program([program(), "run", "--resume", run_dir], what="run --resume")
        return load_run(run_dir)
    return _run_result(_packsim.resume(run_dir, progress))


def load_run(run_dir: PathLike) -> Run:
    """The results of a run directory written earlier (by packsim run, sweep or Python)."""
    run_dir = os.fspath(run_dir)
    summary = _read_summary(run_dir)
    resolved = Path(run_dir, "scenario.resolved.toml").read_text(encoding="utf-8")
    scenario = Scenario.from_toml(resolved, name=summary.get("scenario") or os.path.join(run_dir, "scenario.resolved.toml"))
    return Run(run_dir, summary["status"], summary["exit_status"], summary,
               read_dump(os.path.join(run_dir, "packing.dump")), scenario)


def _run_in_sibling(s: Scenario, out: Optional[PathLike], progress: Optional[Progress], force: bool) -> Run:
    """solver.precision = "double": float and double Bullet cannot share a process, so the run is
    handed to the packsim program (which starts packsim-double), as the CLI does."""
    with tempfile.TemporaryDirectory(prefix="packsim-run-") as tmp:
        run_dir = os.fspath(out) if out is not None else os.path.join(tmp, "run")
        args = [program(), "run", *_scenario_arguments(s, tmp), "--out", run_dir] + (["--force"] if force else [])
        _call_program(args, what="run")
        result = load_run(run_dir)
        if progress is not None:
            progress(len(result.frame), float(result.summary.get("simulated_seconds", 0.0)))
        if out is None:
            result.dir = None
        return result


def _scenario_arguments(s: Scenario, tmp: str) -> list:
    kind, source = s._source
    if kind == "text":
        path = os.path.join(tmp, os.path.basename(s.name) or "scenario.toml")
        Path(path).write_text(source, encoding="utf-8")
        source = path
    args = [source]
    for k, v in s._overrides.items():
        args += ["--set", f"{k}={toml_value(v)}"]
    return args


# --- pictures --------------------------------------------------------------------------------

def render(packing: Union[Frame, Run, np.ndarray], *, scenario: Union[Scenario, PathLike, None] = None,
           radii=None, half_extents=None, quaternions=None, types=None, columns: Optional[Mapping[str, Any]] = None,
           size: Tuple[int, int] = (1600, 1200), view: str = "iso", color_by: str = "auto",
           clip: Optional[str] = None, fit: str = "all", supersample: int = 2, shadows: bool = True,
           ambient_occlusion: bool = True, png: Optional[PathLike] = None, force: bool = False) -> np.ndarray:
    """An image of a packing, as ``packsim render`` draws it: an (H, W, 3) uint8 array.

    ``packing`` is a Frame, a Run (drawn in its own scenario's container), or an (N, 3) array of
    positions with ``radii`` / ``half_extents``. With a scenario the container is drawn and ``color_by="structure"``
    works on packings without labels (they are computed). ``view``: "top", "side", "iso" or
    "az=..,el=..[,fov=..][,zoom=..]"; ``color_by``: "auto", "structure", "type", "height",
    "none" or a column name; ``clip``: "x<V" and the like (docs/rendering.md). ``png`` also
    writes the image (an existing file is kept unless ``force``).
    """
    ids = None
    if isinstance(packing, (Frame, Run)):
        if scenario is None and isinstance(packing, Run):
            scenario = packing.scenario
        f = _frame_of(packing, radii=radii, half_extents=half_extents, quaternions=quaternions, types=types)
        positions, radii, half_extents, quaternions, types, ids = (
            f.positions, f.radii, f.half_extents, f.quaternions, f.types, f.ids)
        columns = {**f.columns, **dict(columns or {})}
    else:
        positions = packing
    native_scenario = _scenario(scenario)._native if scenario is not None else None
    width, height = size
    return _packsim.render(positions, radii, half_extents, quaternions, types, ids, dict(columns or {}),
                           native_scenario, (int(width), int(height)), view, color_by, clip, fit, int(supersample),
                           bool(shadows), bool(ambient_occlusion), os.fspath(png) if png is not None else None,
                           bool(force))


# --- campaigns -------------------------------------------------------------------------------

@dataclass
class Sweep:
    """A campaign's folder and its table.csv, one numpy array per column (numbers as float64,
    empty cells NaN; text columns as str arrays)."""
    out: str
    table: Dict[str, np.ndarray]
    exit_status: int

    def runs(self) -> list:
        """Every finished point's Run, in table order."""
        return [load_run(d) for d, status in zip(self.table["dir"], self.table["status"]) if status != "not finished"]


def sweep(campaign: Optional[PathLike] = None, *, scenario: Optional[PathLike] = None,
          vary: Optional[Mapping[str, Sequence[Any]]] = None, seeds: int = 0,
          set: Optional[Mapping[str, Any]] = None, out: Optional[PathLike] = None, jobs: Optional[int] = None) -> Sweep:
    """Runs a campaign with ``packsim sweep`` (one process per point, ``jobs`` at a time) and
    returns its table. Give a campaign file, or a scenario file with ``vary`` (key -> values)
    and/or ``seeds`` (1..K). Finished points are never run again. Ctrl-C stops every run
    resumably (call sweep again to continue) and raises KeyboardInterrupt. Points that failed
    are in the table (status, exit_status) and a warning names them.
    """
    if (campaign is None) == (scenario is None):
        raise ValueError("sweep needs a campaign file or scenario= (not both)")
    if campaign is not None and (vary or seeds):
        raise ValueError("vary and seeds belong in the campaign file")
    if scenario is not None and not vary and not seeds:
        raise ValueError("a sweep of a scenario needs vary= or seeds= (else run it with packsim.run)")
    args = [program(), "sweep", os.fspath(campaign if campaign is not None else scenario)]
    for key, values in (vary or {}).items():
        texts = [toml_value(v) for v in values]
        if any("," in t for t in texts):
            raise ValueError(f"vary[{key!r}]: a value holding a comma needs a campaign file")
        args += ["--vary", f"{key}={','.join(texts)}"]
    if seeds:
        args += ["--seeds", str(operator.index(seeds))]
    for key, value in (set or {}).items():
        args += ["--set", f"{key}={toml_value(value)}"]
    if out is not None:
        args += ["--out", os.fspath(out)]
    if jobs is not None:
        args += ["--jobs", str(operator.index(jobs))]
    code, stdout = _call_program(args, what="sweep", allow=(0, 1))
    # The program's last line names the table: "table: PATH (N points)".
    table_line = [line for line in stdout.splitlines() if line.startswith("table: ")]
    if not table_line:
        raise RuntimeError("packsim sweep wrote no table:\n" + stdout)
    table_path = os.path.abspath(table_line[-1][len("table: "):].rsplit(" (", 1)[0])
    table = _read_table(table_path)
    table["dir"] = np.array([os.path.abspath(d) for d in table["dir"]]) if "dir" in table else np.array([])
    failed = [int(p) for p, c in zip(table.get("point", []), table.get("exit_status", []))
              if not np.isnan(c) and c not in (0, 130)]
    if code != 0 or failed:
        warnings.warn(f"packsim sweep: points {failed} failed (their logs are in {os.path.dirname(table_path)}/logs/)")
    return Sweep(os.path.dirname(table_path), table, code)


def _read_table(path: str) -> Dict[str, np.ndarray]:
    """table.csv as columns: integers as int64, other numbers float64 (NaN for empty cells),
    text as str with TOML quoting removed ("box" -> box)."""
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    table = {}
    for name in (rows[0].keys() if rows else []):
        cells = [r[name] for r in rows]
        table[name] = _column(cells)
    return table


def _column(cells: list) -> np.ndarray:
    try:
        return np.array([int(c) for c in cells], dtype=np.int64)
    except ValueError:
        pass
    try:
        return np.array([float(c) if c != "" else np.nan for c in cells])
    except ValueError:
        return np.array([json.loads(c) if len(c) >= 2 and c[0] == c[-1] == '"' else c for c in cells])


# --- the programs ----------------------------------------------------------------------------

def program() -> str:
    """The packsim program beside this module: build/packsim in a build tree, PREFIX/bin/packsim
    where installed, else packsim on PATH; $PACKSIM_PROGRAM overrides."""
    here = Path(__file__).resolve().parent
    candidates = [os.environ.get("PACKSIM_PROGRAM"), here.parents[1] / "packsim", here.parents[3] / "bin" / "packsim"]
    for c in candidates:
        if c and os.access(c, os.X_OK) and not os.path.isdir(c):
            return os.fspath(c)
    import shutil
    found = shutil.which("packsim")
    if found:
        return found
    raise FileNotFoundError("the packsim program was not found beside the module nor on PATH; set PACKSIM_PROGRAM")


def _call_program(args: list, what: str, allow: Tuple[int, ...] = (0,)) -> Tuple[int, str]:
    """Runs a packsim command; bad input (exit 2) raises InputError with its message, Ctrl-C
    stops it as on a terminal (SIGINT, then it is waited for) and raises KeyboardInterrupt."""
    proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        stdout, stderr = proc.communicate()
    except KeyboardInterrupt:
        proc.send_signal(signal.SIGINT)
        proc.wait()
        raise
    if proc.returncode == 2:
        error = InputError(stderr.rstrip("\n"))
        error.problems = []  # the program's message only; in-process calls list each problem
        raise error
    if proc.returncode == 130:
        raise KeyboardInterrupt
    if proc.returncode not in allow:
        raise RuntimeError(f"packsim {what} failed (exit {proc.returncode}):\n{stderr}")
    return proc.returncode, stdout
