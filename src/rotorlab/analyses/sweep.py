"""Design sweeps on dask.distributed, with a result store that loses nothing.

- **Cases**: the grid (every combination) or a Latin hypercube (``scipy.stats.qmc``,
  seeded) of the sweep's parameters; each case is identified by a hash of its parameter
  values (``also`` and ``tied`` ones included) and of the sweep's definition hash
  (``definition_key``: everything that determines a case's result), so re-running finds
  what is already done and an edited sweep computes its cases anew.
- **Execution**: one Dask task per missing case, on the user's cluster (``scheduler``
  address) or a local cluster of one single-threaded worker process per core.  A killed
  worker's tasks are rescheduled by Dask; results are written by this (client) process
  only, as each case completes.
- **Store**: one SQLite file, one row per case (``INSERT OR IGNORE`` in its own
  transaction: a case is in the store completely or not at all, and only once), and a
  ``meta`` table with the definition the store is made for.  SQLite is in the standard
  library, its commits are atomic and durable, and a half-written sweep killed at any
  moment stays readable; a columnar store (Parquet, Zarr) would add a dependency and need
  a compaction step for one-row appends.  A case that fails (no trim, a solver error) is
  stored with its error and counts as done.  One run at a time: ``store_lock``.
"""

from __future__ import annotations

import contextlib
import hashlib
import itertools
import json
import math
import os
import sqlite3
import sys
import time
from pathlib import Path

import numpy as np

from ..definition.parameters import apply_parameters, expand_tied, parameter_specs
from ..definition.sweep import SweepDefinition

# --- cases -------------------------------------------------------------------------------


def expand_cases(sweep: SweepDefinition) -> list[dict]:
    """Return the sweep's cases: ``[{path: value}, ...]`` (grid order, or the hypercube's)."""
    params = sweep.parameters
    if sweep.design == "grid":
        axes = [p.values if p.values is not None else
                list(np.linspace(p.range[0], p.range[1], p.levels)) for p in params]  # fmt: skip
        return [
            {p.path: float(v) for p, v in zip(params, combo, strict=True)}
            for combo in itertools.product(*axes)
        ]
    from scipy.stats import qmc

    unit = qmc.LatinHypercube(d=len(params), seed=sweep.seed).random(sweep.samples)
    cases = []
    for row in unit:
        case = {}
        for p, u in zip(params, row, strict=True):
            if p.values is not None:  # discrete choices: equal bins
                case[p.path] = float(p.values[min(int(u * len(p.values)), len(p.values) - 1)])
            else:
                case[p.path] = float(p.range[0] + u * (p.range[1] - p.range[0]))
        cases.append(case)
    return cases


class SweepError(Exception):
    """A sweep cannot run: its store, its lock, its scheduler or its options (message says)."""


def case_id(params: dict, definition_hash: str = "") -> str:
    """Return a case's stable identifier: a hash of its parameter values and definition.

    ``params`` should be the expanded values (``expand_tied``); ``definition_hash`` is
    ``definition_key(...)[1]`` (empty: the parameter values alone).
    """
    text = json.dumps({k: round(v, 12) for k, v in sorted(params.items())})
    if definition_hash:
        text = f"{definition_hash}:{text}"
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def _rotor_record(name: str, base_dir: Path) -> dict:
    """Return a rotor's validated contents (``extends`` resolved, C81 tables hashed)."""
    from ..definition import C81Airfoil, load_rotor

    rotor = load_rotor(name, relative_to=Path(base_dir))
    tables = {}
    for key, foil in rotor.airfoils.items():
        if isinstance(foil, C81Airfoil):  # the table's contents, not only its path
            tables[key] = hashlib.sha256(Path(foil.path).read_bytes()).hexdigest()
    return {"definition": rotor.model_dump(mode="json"), "c81_tables": tables}


def definition_key(sweep: SweepDefinition, base_dir: Path) -> tuple[dict, str]:
    """Return the result-determining part of ``sweep`` and its hash.

    Everything a case's metrics depend on besides its parameter values: the rotor and
    reference rotor contents, flight(s), target, hover thrust, harmonics, frequency cut,
    analyses, metrics, the parameters' specifications (not their values, so that a grid
    extended by one value keeps its cases) and ``rotorlab.MODEL_VERSION``.  ``name``,
    ``description``, the design, ``samples``, ``seed`` and ``limits`` are left out: they
    choose cases or judge stored metrics, and change no case's result.
    """
    from .. import MODEL_VERSION

    d = sweep.model_dump(mode="json")
    ref = sweep.reference_rotor
    shared = ("flight", "flights", "target", "hover_thrust", "harmonics",
              "max_frequency_per_rev", "analyses", "metrics")  # fmt: skip
    specs = [{k: v for k, v in p.items() if k not in ("values", "range", "levels")}
             for p in d["parameters"]]  # fmt: skip
    record = {
        "model_version": MODEL_VERSION,
        "rotor": _rotor_record(sweep.rotor, base_dir),
        "reference_rotor": None if ref is None else _rotor_record(ref, base_dir),
        **{k: d[k] for k in shared},
        "parameters": specs,
    }
    text = json.dumps(record, sort_keys=True)
    return record, hashlib.sha256(text.encode()).hexdigest()[:16]


def _claims_cases(rotor, flights, target, harmonics, max_freq) -> list[dict]:
    """Trim ``rotor`` at each flight (linear inflow), with Floquet; the study's records."""
    from .stability import stability
    from .study import _case_record
    from .trim import TrimSettings, trim

    out = []
    for flight in flights:
        tr = trim(rotor, flight, target, settings=TrimSettings(harmonics=harmonics))
        st = {"result": stability(tr, "floquet"), "n": 3, "max_freq": max_freq}
        rec = _case_record(tr, "linear", st, {})
        rec.pop("tip_deflection")  # the summary is kept; the curves are not needed
        out.append(rec)
    return out


_REFERENCE_CACHE: dict = {}


def evaluate_case(sweep_json: str, base_dir: str, params: dict) -> dict:
    """Run one case's analyses; returns its metrics (raises on failure).

    Metrics: ``delta_theta_deg`` (morph, hover at ``hover_thrust``),
    ``hover_least_damping_per_s`` / ``hover_least_damped_mode`` (the actuated blade
    trimmed in hover, Floquet), the trim controls (deg), ``vertical_4rev_N`` /
    ``in_plane_4rev_N`` (4/rev hub forces), ``least_damping_per_s`` /
    ``least_damped_mode`` (Floquet, modes below ``max_frequency_per_rev``), and for
    ``seed_claims`` ``claims_agreeing``, ``claims_measured``, ``claims_misfit``
    (``rotorlab.analyses.claims.claims_misfit``) and ``claims`` (each claim's verdict,
    distance and values).
    """
    from ..definition import load_rotor, rotor_from_dict
    from ..definition.flight import FlightCondition
    from ..threads import limit_worker_threads
    from .morph import morph
    from .stability import stability
    from .trim import TrimSettings, trim

    limit_worker_threads(1)  # one of a cluster's single-threaded workers
    sweep = SweepDefinition.model_validate_json(sweep_json)
    base = load_rotor(sweep.rotor, relative_to=Path(base_dir))
    expanded = expand_tied(sweep, params)
    specs = parameter_specs(sweep)
    rotor_d, flight_d = apply_parameters(
        base.model_dump(mode="python", exclude_none=True),
        sweep.flight.model_dump(),
        expanded,
        specs,
    )
    rotor = rotor_from_dict(rotor_d, source=f"sweep case {params}")
    flight = FlightCondition(**flight_d)
    t0 = time.perf_counter()
    out: dict = {}
    if "morph" in sweep.analyses or "hover_stability" in sweep.analyses:
        res = morph(rotor, thrust=sweep.hover_thrust,
                    with_stability="hover_stability" in sweep.analyses)  # fmt: skip
        out["delta_theta_deg"] = res.delta_theta_deg
        if res.stability is not None:
            modes = [m for m in res.stability.modes
                     if m.frequency_per_rev < sweep.max_frequency_per_rev]  # fmt: skip
            out["hover_least_damping_per_s"] = modes[0].real_part_per_s
            out["hover_least_damped_mode"] = (
                f"{modes[0].label} {modes[0].frequency_per_rev:.2f}/rev"
            )
    if "trim" in sweep.analyses:
        tr = trim(rotor, flight, sweep.target, settings=TrimSettings(harmonics=sweep.harmonics))
        nb = tr.hub.nbrev()
        out.update({f"{k}_deg": math.degrees(v) for k, v in tr.controls.items()})
        out["vertical_4rev_N"] = nb["out_of_plane_force"]
        out["in_plane_4rev_N"] = nb["in_plane_force"]
        if "stability" in sweep.analyses:
            modes = [m for m in stability(tr, "floquet").modes
                     if m.frequency_per_rev < sweep.max_frequency_per_rev]  # fmt: skip
            out["least_damping_per_s"] = modes[0].real_part_per_s
            out["least_damped_mode"] = f"{modes[0].label} {modes[0].frequency_per_rev:.2f}/rev"
    if "seed_claims" in sweep.analyses:
        out.update(_claims_metrics(sweep, base_dir, expanded, specs, rotor))
    if sweep.metrics is not None:
        out = {k: v for k, v in out.items() if k in sweep.metrics}
    out["wall_time_s"] = time.perf_counter() - t0
    return out


def _reference_rotor(sweep, base_dir, expanded, specs):
    """Return the reference rotor as a dict, with the parameters both rotors share."""
    from ..definition import load_rotor

    ref = load_rotor(sweep.reference_rotor, relative_to=Path(base_dir))
    shared = {k: v for k, v in expanded.items()
              if getattr(specs.get(k), "applies_to", "rotor") == "both"}  # fmt: skip
    ref_d, _ = apply_parameters(ref.model_dump(mode="python", exclude_none=True), {}, shared,
                                specs)  # fmt: skip
    return ref_d, shared


def _claims_metrics(sweep, base_dir, expanded, specs, rotor) -> dict:
    """Judge the seed's claims: ``rotor`` against the (possibly changed) reference rotor."""
    from ..definition import rotor_from_dict
    from .claims import claims_misfit, seed_claims

    ref_d, shared = _reference_rotor(sweep, base_dir, expanded, specs)
    args = (sweep.flights, sweep.target, sweep.harmonics, sweep.max_frequency_per_rev)
    key = json.dumps([ref_d, [f.model_dump() for f in args[0]], args[1].model_dump(), *args[2:]],
                     sort_keys=True)  # fmt: skip
    if key not in _REFERENCE_CACHE:  # the same reference in every case without shared params
        _REFERENCE_CACHE.clear()
        _REFERENCE_CACHE[key] = _claims_cases(
            rotor_from_dict(ref_d, source=f"sweep reference {shared}"), *args
        )
    cases = [*_REFERENCE_CACHE[key], *_claims_cases(rotor, *args)]
    claims = seed_claims({"cases": cases})
    measured = [c for c in claims if c["agrees"] is not None]
    out = {
        "claims_agreeing": sum(bool(c["agrees"]) for c in measured),
        "claims_measured": len(measured),
        "claims_misfit": claims_misfit(claims),
        "claims": [{"key": c["key"], "claim": c["claim"], "agrees": c["agrees"],
                    "distance": c["distance"], "values": c["values"]} for c in claims],
    }  # fmt: skip
    out.update({f"distance_{c['key']}": c["distance"] for c in measured})
    return out


def claims_study(sweep: SweepDefinition, base_dir: Path, params: dict,
                 inflows=("linear", "free-wake"), numerics=None, workers: int = 1) -> dict:  # fmt: skip
    """Run one case of a ``seed_claims`` sweep as the seed study: both inflows, all claims.

    The sweep judges linear inflow only (a free-wake trim costs ten linear ones); this
    runs the case's two rotors at the sweep's flights with ``inflows`` (the study's
    ``Numerics`` defaults unless ``numerics`` is given), Floquet stability, and returns a
    ``results.json``-like dict: ``cases`` and ``seed_claims``.
    """
    from concurrent.futures import ProcessPoolExecutor

    from ..definition import load_rotor
    from ..definition.study import Numerics, StabilityOptions
    from .claims import seed_claims

    expanded = expand_tied(sweep, params)
    specs = parameter_specs(sweep)
    ref_d, _ = _reference_rotor(sweep, base_dir, expanded, specs)
    base = load_rotor(sweep.rotor, relative_to=Path(base_dir))
    rot_d, _ = apply_parameters(base.model_dump(mode="python", exclude_none=True), {}, expanded,
                                specs)  # fmt: skip
    num = (numerics or Numerics()).model_dump()
    st = StabilityOptions(max_frequency_per_rev=sweep.max_frequency_per_rev).model_dump()
    t0 = time.perf_counter()
    jobs = [(d, f.model_dump(), sweep.target.model_dump(), list(inflows), num, st, t0)
            for f in sweep.flights for d in (ref_d, rot_d)]  # fmt: skip
    if workers > 1:
        with ProcessPoolExecutor(workers) as pool:
            parts = list(pool.map(_claims_study_job, jobs))
    else:
        parts = [_claims_study_job(j) for j in jobs]
    cases = [c for part in parts for c in part]
    for c in cases:
        c.pop("tip_deflection", None)
    return {"cases": cases, "seed_claims": seed_claims({"cases": cases}), "params": params}


def _claims_study_job(job):
    """One rotor x flight of ``claims_study`` (a worker process)."""
    from ..definition import rotor_from_dict
    from ..definition.flight import FlightCondition, WindTunnelTrim
    from ..threads import limit_worker_threads
    from .study import forward_flight_cases

    rotor_d, flight, target, inflows, num, st, t0 = job
    limit_worker_threads(1)
    return forward_flight_cases(rotor_from_dict(rotor_d, source="claims study"),
                                FlightCondition(**flight), WindTunnelTrim(**target), inflows,
                                num, st, t0)  # fmt: skip


def _run_case(sweep_json, base_dir, params):
    """Dask task: the case's record, failures included (the error is a result)."""
    try:
        return {"status": "ok", "metrics": evaluate_case(sweep_json, base_dir, params)}
    except Exception as exc:
        return {"status": "failed", "error": f"{type(exc).__name__}: {exc}", "metrics": {}}


# --- store -------------------------------------------------------------------------------


def _store_error(path, exc: BaseException) -> SweepError:
    """Translate an SQLite or file error on the store into what to do about it."""
    msg = str(exc)
    if "full" in msg or "No space left" in msg:
        what = ("the disk is full (the cases stored so far are kept: free space and run "
                "the same command again to resume)")  # fmt: skip
    elif "readonly" in msg or "read-only" in msg or isinstance(exc, PermissionError):
        what = ("cannot be written (read-only file or folder): make it writable or give "
                "another -o")  # fmt: skip
    elif "not a database" in msg or "malformed" in msg:
        what = ("is not a sweep store (not an SQLite file, or a damaged or truncated one): "
                "give another -o, or move it away")  # fmt: skip
    elif isinstance(exc, FileNotFoundError):
        what = f"its folder {Path(path).parent} does not exist"
    elif "unable to open" in msg or isinstance(exc, IsADirectoryError):
        what = "cannot be opened (a folder, or its folder is missing or not writable)"
    elif isinstance(exc, OSError):
        what = f"cannot be used ({exc.strerror or msg})"
    else:
        what = f"SQLite error: {msg}"
    return SweepError(f"sweep store {path}: {what} ({type(exc).__name__}: {msg})")


def _differences(old: dict, new: dict) -> list[str]:
    """Name the top-level entries in which two definition records differ."""
    return sorted(k for k in set(old) | set(new) if old.get(k) != new.get(k))


class SweepStore:
    """One SQLite file of case records and the definition it is made for (module docstring).

    Parameters
    ----------
    path : str or Path
        The file (created if missing).
    definition : (dict, str), optional
        ``definition_key``'s record and hash: bind the store to it
        (a new store records it; a store made for another definition raises
        ``SweepError`` unless ``reuse``, which keeps its cases and records this one).
        Without it, the store reads (and writes) the cases of the definition it was last
        run for (every case, in a store older than the ``meta`` table).
    warn : callable, optional
        Called with a message for each damaged row skipped (default: stderr).

    Raises
    ------
    SweepError
        Not an SQLite file, damaged, read-only, disk full, another definition.
    """

    def __init__(self, path: str | Path, definition: tuple[dict, str] | None = None,
                 reuse: bool = False, warn=None):  # fmt: skip
        self.path = Path(path)
        self._warn = warn or (lambda m: print(f"warning: {m}", file=sys.stderr, flush=True))
        self.definition_hash = definition[1] if definition else None
        self._db = None
        try:
            if self.path.is_dir():
                raise sqlite3.OperationalError("unable to open database file")
            self._db = sqlite3.connect(self.path, timeout=30)
            tables = {r[0] for r in self._db.execute(
                "SELECT name FROM sqlite_master WHERE type='table'")}  # fmt: skip
            if tables and "cases" not in tables:  # someone else's database: leave it alone
                raise SweepError(f"sweep store {self.path}: an SQLite file but not a sweep store "
                                 f"(tables {sorted(tables)}, no 'cases'): give another -o")  # fmt: skip
            self._db.execute("PRAGMA journal_mode=WAL")
            self._db.execute(
                "CREATE TABLE IF NOT EXISTS cases (case_id TEXT PRIMARY KEY, sweep TEXT, "
                "params TEXT, status TEXT, metrics TEXT, error TEXT, finished_at REAL, "
                "definition_hash TEXT)"
            )
            self._db.commit()
            missing = {"case_id", "params", "status", "metrics", "error"} - self._columns()
            if missing:
                raise SweepError(f"sweep store {self.path}: its 'cases' table lacks the columns "
                                 f"{sorted(missing)}: not a sweep store, give another -o")  # fmt: skip
            if definition is not None:
                self._bind(*definition, reuse)
            elif "meta" in tables:  # unbound: the definition the store was last run for
                row = self._db.execute(
                    "SELECT value FROM meta WHERE key = 'definition_hash'").fetchone()  # fmt: skip
                self.definition_hash = row[0] if row else None
        except (sqlite3.Error, OSError) as exc:
            self.close()
            raise _store_error(self.path, exc) from None
        except SweepError:
            self.close()
            raise

    def _columns(self) -> set[str]:
        return {r[1] for r in self._db.execute("PRAGMA table_info(cases)")}

    def _bind(self, record: dict, digest: str, reuse: bool) -> None:
        """Check the store's definition against ``record`` (class docstring)."""
        db = self._db
        has_meta = db.execute("SELECT 1 FROM sqlite_master WHERE type='table' AND "
                              "name='meta'").fetchone() is not None  # fmt: skip
        meta = dict(db.execute("SELECT key, value FROM meta")) if has_meta else {}
        n_cases = db.execute("SELECT COUNT(*) FROM cases").fetchone()[0]
        if meta.get("definition_hash") == digest:
            return
        if meta or n_cases:  # made for another definition, or by a rotorlab without meta
            if not reuse:
                if "definition" in meta:
                    try:
                        diff = _differences(json.loads(meta["definition"]), record)
                        what = f"it differs in: {', '.join(diff) or 'its hash'}"
                    except (ValueError, TypeError, AttributeError):
                        what = "its recorded definition is damaged"
                else:
                    what = "the store records no definition (made by an older rotorlab)"
                raise SweepError(
                    f"sweep store {self.path} was made for another sweep definition ({what}); "
                    "its cases would not be this definition's. Give another -o, or --reuse to "
                    "keep its cases and compute this definition's beside them"
                )
        with db:
            if "definition_hash" not in self._columns():  # a store made before the column
                db.execute("ALTER TABLE cases ADD COLUMN definition_hash TEXT")
            db.execute("CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT)")
            db.executemany("INSERT OR REPLACE INTO meta VALUES (?, ?)",
                           [("definition", json.dumps(record, sort_keys=True)),
                            ("definition_hash", digest), ("store_format", "2")])  # fmt: skip

    def _rows(self, definition_hash: str | None) -> tuple[list[dict], list[str]]:
        """Return the readable records (of one definition, if given) and the damaged ids."""
        where, args = "", ()
        if definition_hash is not None:
            where, args = " WHERE definition_hash = ?", (definition_hash,)
        try:
            rows = self._db.execute("SELECT case_id, params, status, metrics, error FROM cases"
                                    f"{where} ORDER BY rowid", args).fetchall()  # fmt: skip
        except sqlite3.Error as exc:
            raise _store_error(self.path, exc) from None
        good, damaged = [], []
        for r in rows:
            try:
                rec = {"case_id": r[0], "params": json.loads(r[1]), "status": r[2],
                       "metrics": json.loads(r[3]), "error": r[4]}  # fmt: skip
                if rec["status"] not in ("ok", "failed") or not isinstance(rec["metrics"], dict):
                    raise ValueError(f"status {rec['status']!r}")
                if not isinstance(rec["params"], dict):
                    raise ValueError("params is not a table")
            except (TypeError, ValueError) as exc:
                self._warn(f"sweep store {self.path}: case {r[0]} is damaged ({exc}); "
                           "skipped, and computed again")  # fmt: skip
                damaged.append(r[0])
                continue
            good.append(rec)
        return good, damaged

    def done(self) -> set[str]:
        """Return the identifiers of the readable cases (ok or failed) of this definition."""
        return {r["case_id"] for r in self._rows(self.definition_hash)[0]}

    def put(self, sweep_name: str, params: dict, record: dict, replace: bool = False) -> bool:
        """Store one case atomically; returns False if it was already there.

        ``params`` are the case's expanded values; ``replace`` overwrites a damaged row.
        """
        verb = "INSERT OR REPLACE" if replace else "INSERT OR IGNORE"
        try:
            with self._db:
                cur = self._db.execute(
                    f"{verb} INTO cases (case_id, sweep, params, status, metrics, error, "
                    "finished_at, definition_hash) VALUES (?, ?, ?, ?, ?, ?, ?, ?)",
                    (case_id(params, self.definition_hash or ""), sweep_name,
                     json.dumps(params), record["status"],
                     json.dumps(record.get("metrics", {})), record.get("error"), time.time(),
                     self.definition_hash),
                )  # fmt: skip
        except sqlite3.Error as exc:
            raise _store_error(self.path, exc) from None
        return cur.rowcount == 1

    def records(self) -> list[dict]:
        """Return the readable cases of the store's definition (class docstring).

        Each is ``case_id, params, status, metrics, error``; a damaged row is skipped
        with a warning.
        """
        return self._rows(self.definition_hash)[0]

    def close(self):
        """Close the database."""
        if self._db is not None:
            self._db.close()
            self._db = None


@contextlib.contextmanager
def store_lock(store: str | Path, wait: bool = False):
    """Hold the store's advisory lock (``STORE.lock``) for one run.

    ``fcntl.flock`` on a sidecar file: the operating system releases it when the holder
    exits or dies, so a killed run never blocks the next one.  Another holder: wait for
    it (``wait``) or raise ``SweepError``.
    """
    import fcntl

    path = Path(f"{store}.lock")
    try:
        if Path(store).is_dir():
            raise IsADirectoryError(21, "is a folder", str(store))
        fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
    except OSError as exc:
        raise _store_error(store, exc) from None
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | (0 if wait else fcntl.LOCK_NB))
        except BlockingIOError:
            holder = os.pread(fd, 64, 0).decode(errors="replace").strip() or "unknown"
            raise SweepError(
                f"sweep store {store} is in use by another rotorlab sweep (process {holder}); "
                "run again when it has finished, or add --wait to wait for it"
            ) from None
        os.ftruncate(fd, 0)
        os.pwrite(fd, str(os.getpid()).encode(), 0)
        yield
    finally:
        os.close(fd)  # releases the lock


# --- running -----------------------------------------------------------------------------


def _say(message: str) -> None:
    print(f"  {message}", file=sys.stderr, flush=True)


#: Seconds to reach a ``--scheduler`` before giving up.
CONNECT_TIMEOUT_S = 5


def connect(scheduler: str, timeout: float = CONNECT_TIMEOUT_S):
    """Return a Dask client of the scheduler at ``scheduler``, or raise ``SweepError``."""
    from distributed import Client

    try:
        return Client(scheduler, timeout=timeout)
    except (OSError, TimeoutError, ValueError, TypeError) as exc:
        raise SweepError(f"--scheduler {scheduler}: cannot reach a Dask scheduler there within "
                         f"{timeout:g} s ({exc}); give its address as tcp://HOST:PORT") from None  # fmt: skip


def run_sweep(
    sweep: SweepDefinition,
    base_dir: Path,
    store: str | Path,
    scheduler: str | None = None,
    workers: int | None = None,
    progress=_say,
    client=None,
    reuse: bool = False,
    lock: bool = True,
    wait: bool = False,
) -> dict:
    """Compute every case of ``sweep`` missing from ``store``.

    Parameters
    ----------
    scheduler : str, optional
        Address of an existing Dask scheduler (used unchanged); default: a local cluster
        of ``workers`` single-threaded processes (default: the cores).
    client : distributed.Client, optional
        An existing client (overrides ``scheduler``).
    reuse : bool
        Run against a store made for another definition (``SweepStore``).
    lock, wait : bool
        Hold ``store_lock`` for the run (``lock=False``: the caller holds it); ``wait``
        for another run to finish instead of raising.

    Returns
    -------
    dict
        ``total``, ``computed`` (this run), ``already`` (found in the store), ``failed``
        (in the store), ``wall_time_s``.

    Raises
    ------
    SweepError
        The store cannot be used (``SweepStore``), is locked, or the scheduler is
        unreachable.
    """
    if lock:
        with store_lock(store, wait):
            return run_sweep(sweep, base_dir, store, scheduler, workers, progress, client,
                             reuse, lock=False)  # fmt: skip
    from distributed import Client, LocalCluster, as_completed

    t0 = time.perf_counter()
    cases = [expand_tied(sweep, c) for c in expand_cases(sweep)]
    definition = definition_key(sweep, base_dir)
    db = SweepStore(store, definition, reuse=reuse, warn=lambda m: progress(f"warning: {m}"))
    own = cluster = None
    try:
        good, damaged = db._rows(db.definition_hash)
        have = {r["case_id"] for r in good}
        damaged = set(damaged)
        todo = [c for c in cases if case_id(c, db.definition_hash) not in have]
        progress(f"sweep {sweep.name}: {len(cases)} cases, {len(cases) - len(todo)} already "
                 f"in {db.path}, {len(todo)} to compute")  # fmt: skip
        if todo:
            if client is None:
                if scheduler:
                    client = own = connect(scheduler)
                else:
                    n = max(1, min(workers or os.cpu_count() or 1, len(todo)))
                    cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                                           dashboard_address=None)  # fmt: skip
                    client = own = Client(cluster)
            payload = sweep.model_dump_json()
            futures = {
                client.submit(_run_case, payload, str(base_dir), c,
                              key=f"case-{case_id(c, db.definition_hash)}", pure=False): c
                for c in todo
            }  # fmt: skip
            done = 0
            for fut in as_completed(futures):
                params = futures[fut]
                try:
                    record = fut.result()
                except Exception as exc:
                    record = {"status": "failed", "error": f"{type(exc).__name__}: {exc}"}
                db.put(sweep.name, params, record,
                       replace=case_id(params, db.definition_hash) in damaged)  # fmt: skip
                done += 1
                elapsed = time.perf_counter() - t0
                eta = elapsed / done * (len(todo) - done)
                progress(f"{done}/{len(todo)} computed ({record['status']}), {elapsed:.0f} s, "
                         f"about {eta:.0f} s left")  # fmt: skip
        recs = db.records()
    finally:
        db.close()
        if own is not None:
            own.close()
        if cluster is not None:
            cluster.close()
    return {
        "total": len(cases),
        "computed": len(todo),
        "already": len(cases) - len(todo),
        "failed": sum(r["status"] == "failed" for r in recs),
        "wall_time_s": time.perf_counter() - t0,
    }


def sweep_records(sweep: SweepDefinition, base_dir: Path, store: str | Path | None = None,
                  workers: int | None = None) -> list[dict]:  # fmt: skip
    """Compute the cases missing from ``store`` (a temporary one if None); return every record."""
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        path = Path(store) if store else Path(tmp) / f"{sweep.name}.sqlite"
        run_sweep(sweep, base_dir, path, workers=workers, progress=lambda m: None)
        db = SweepStore(path)
        try:
            return db.records()
        finally:
            db.close()


# --- feasibility and optimization ----------------------------------------------------------


def feasible(sweep: SweepDefinition, metrics: dict, tol: float = 0.0) -> bool:
    """Whether a case meets every limit its metrics can be judged by.

    ``tol`` relaxes each limit by ``tol max(1, |limit|)`` (an optimizer meets an active
    constraint only to its own tolerance).
    """
    lim = sweep.limits
    pairs = [("least_damping_per_s", lim.max_least_damping_per_s),
             ("hover_least_damping_per_s", lim.max_least_damping_per_s),
             ("delta_theta_deg", lim.max_delta_theta_deg),
             ("vertical_4rev_N", lim.max_vertical_4rev_N)]  # fmt: skip
    checks = [metrics[k] <= v + tol * max(1.0, abs(v)) for k, v in pairs if k in metrics]
    return bool(checks) and all(checks)


def best_designs(sweep: SweepDefinition, records: list[dict], n: int = 5) -> list[dict]:
    """Return the feasible cases with the most morphing (most negative ``Delta theta``).

    A ``seed_claims`` sweep ranks every case instead by the claims it reproduces (most
    agreeing first), then by ``claims_misfit`` (smallest first).
    """
    if "seed_claims" in sweep.analyses:
        ok = [r for r in records if r["status"] == "ok" and "claims_misfit" in r["metrics"]]
        ok.sort(key=lambda r: (-r["metrics"]["claims_agreeing"], r["metrics"]["claims_misfit"]))
        return ok[:n]
    ok = [r for r in records if r["status"] == "ok" and feasible(sweep, r["metrics"])]
    key = "delta_theta_deg"
    ok.sort(key=lambda r: r["metrics"].get(key, 0.0))
    return ok[:n]


#: What ``optimize`` needs: the analyses, and the metrics they must keep.
OPTIMIZE_ANALYSES = ("morph", "trim", "stability")
OPTIMIZE_METRICS = ("delta_theta_deg", "least_damping_per_s", "vertical_4rev_N")


def check_optimizable(sweep: SweepDefinition, max_evaluations: int) -> None:
    """Raise ``SweepError`` unless ``optimize`` can run on ``sweep`` (before any case runs)."""
    if max_evaluations < 1:
        raise SweepError(f"--optimize: got {max_evaluations}, must be a number of "
                         "evaluations >= 1")  # fmt: skip
    if not any(p.range is not None for p in sweep.parameters):
        raise SweepError(f"--optimize: sweep {sweep.name} has no parameter with a range (all "
                         f"{[p.path for p in sweep.parameters]} give values); the optimizer "
                         "moves range parameters only")  # fmt: skip
    missing = [a for a in OPTIMIZE_ANALYSES if a not in sweep.analyses]
    if missing:
        raise SweepError(f"--optimize: sweep {sweep.name} has analyses {sweep.analyses}, needs "
                         f"{list(OPTIMIZE_ANALYSES)} (missing {missing}): the objective is "
                         "delta_theta_deg, the constraints least_damping_per_s and "
                         "vertical_4rev_N")  # fmt: skip
    dropped = [m for m in OPTIMIZE_METRICS if sweep.metrics is not None and m not in sweep.metrics]
    if dropped:
        raise SweepError(f"--optimize: sweep {sweep.name} keeps metrics {sweep.metrics}, needs "
                         f"{list(OPTIMIZE_METRICS)} (missing {dropped})")  # fmt: skip


def optimize(sweep: SweepDefinition, base_dir: Path, client, max_evaluations: int = 20,
             store: str | Path | None = None, reuse: bool = False,
             progress=lambda message: None) -> dict:  # fmt: skip
    """Maximize the morphing subject to the damping margin and the 4/rev load bound.

    ``progress(message)`` hears of every evaluation (its parameters and metrics).

    COBYLA (``scipy.optimize.minimize``) over the sweep's ``range`` parameters, scaled to
    [0, 1]; ``values`` parameters stay at their first value.  Each evaluation is one case
    submitted to ``client`` (and stored, when ``store`` is given, like a sweep's cases).
    Constraints: ``least_damping <= max_least_damping_per_s`` and
    ``vertical_4rev <= max_vertical_4rev_N``; objective: ``Delta theta`` (minimized).
    """
    from scipy.optimize import minimize

    cont = [p for p in sweep.parameters if p.range is not None]
    fixed = {p.path: float(p.values[0]) for p in sweep.parameters if p.values is not None}
    if not cont:
        raise ValueError("optimize needs at least one parameter with a range")
    payload = sweep.model_dump_json()
    db = SweepStore(store, definition_key(sweep, base_dir), reuse=reuse) if store else None
    cache: dict = {}
    history: list = []

    def params_of(u):
        u = np.clip(u, 0.0, 1.0)
        return expand_tied(sweep, {**fixed, **{p.path: float(p.range[0] + ui * (p.range[1] - p.range[0]))
                                               for p, ui in zip(cont, u, strict=True)}})  # fmt: skip

    def metrics(u):
        params = params_of(u)
        key = case_id(params)
        if key not in cache:
            record = client.submit(_run_case, payload, str(base_dir), params, pure=False).result()
            if db is not None:
                db.put(sweep.name, params, record)
            m = record["metrics"] if record["status"] == "ok" else None
            cache[key] = m
            history.append({"params": params, "metrics": m, "status": record["status"]})
            shown = ", ".join(f"{k} = {v:.4g}" for k, v in params.items())
            got = ("failed" if m is None else
                   f"Delta theta {m['delta_theta_deg']:.3f} deg, least damping "
                   f"{m['least_damping_per_s']:.3f} 1/s, 4/rev vertical {m['vertical_4rev_N']:.1f} N")  # fmt: skip
            progress(f"optimizer evaluation {len(history)}/{max_evaluations}: {shown}: {got}")
        return cache[key]

    lim = sweep.limits
    big = 1e3

    def objective(u):
        m = metrics(u)
        return big if m is None else m["delta_theta_deg"]

    cons = [
        {"type": "ineq", "fun": lambda u: -big if (m := metrics(u)) is None
         else lim.max_least_damping_per_s - m["least_damping_per_s"]},
        {"type": "ineq", "fun": lambda u: -big if (m := metrics(u)) is None
         else (lim.max_vertical_4rev_N - m["vertical_4rev_N"]) / lim.max_vertical_4rev_N},
        {"type": "ineq", "fun": lambda u: np.min(u)},
        {"type": "ineq", "fun": lambda u: np.min(1.0 - u)},
    ]  # fmt: skip
    try:
        res = minimize(objective, np.full(len(cont), 0.5), method="COBYLA", constraints=cons,
                       options={"maxiter": max_evaluations, "rhobeg": 0.25})  # fmt: skip
    finally:
        if db is not None:
            db.close()
    best = params_of(res.x)
    return {
        "params": best,
        "metrics": metrics(res.x),
        "feasible": metrics(res.x) is not None and feasible(sweep, metrics(res.x), 1e-6),
        "evaluations": len(history),
        "history": history,
        "message": str(res.message),
    }
