"""The results store: one SQLite file, embedded, nothing to install.

Schema (``PRAGMA user_version = 1``)::

    experiments                       one row per `mapless bench` invocation (or resumed one)
      id            INTEGER PRIMARY KEY
      name          TEXT              the spec's name
      spec          TEXT              the spec's full TOML text
      spec_hash     TEXT              sha256 of the text, 16 hex digits (--resume looks it up)
      host          TEXT              where the parent process ran
      executor      TEXT              "local:N" or "dask:ADDRESS"
      started       TEXT              ISO 8601 UTC
      ended         TEXT              ISO 8601 UTC, NULL while running or if killed
      version       TEXT              mapless version of the parent
      git_commit    TEXT              "abcdef012345", "+dirty" if the work tree had changes, "" if none
      planned       INTEGER           number of runs the spec expands to

    runs                              one row per finished run, written once
      id            INTEGER PRIMARY KEY
      experiment_id INTEGER           -> experiments.id (the experiment that ran it)
      key           TEXT UNIQUE       hash of (strategy, params, sensor, family, family_params,
                                      scene content, n, seed, budget): the run's identity
      strategy      TEXT, params TEXT (JSON object), sensor TEXT
      family        TEXT              the scene family, NULL for a scene file
      family_params TEXT              JSON object, NULL for a scene file
      scene         TEXT              the scene file (relative to the spec) or the generated name
      scene_hash    TEXT              -> scenes.hash
      n             REAL              the paper's n, the distance from start to target: the family's n;
                                      for a scene file, measured on it (Scene.distance)
      obstacles     INTEGER           how many obstacles the scene has (was n_obstacles; a store
                                      written before is renamed when opened for writing, and read
                                      as it is)
      seed          INTEGER           seeds the generator and the strategy's rng
      budget        TEXT              JSON {max_distance, max_motions} or NULL (the core's default)
      walked        REAL              distance walked (NULL if the run errored)
      optimum       REAL              d(S) (NULL if unreachable)
      optimum_kind  TEXT              exact | bounds | unreachable
      ratio         REAL              walked / d(S), only for a reached target with d(S) > 0 (for a
                                      bracket, walked / optimum_upper: the ratio's lower end)
      optimum_lower REAL              the bracket lower <= d(S) <= optimum_upper (equal to optimum
      optimum_upper REAL              when exact; 3-D runs carry a bracket, optimum_kind "bounds")
      ratio_upper   REAL              walked / optimum_lower: the ratio's upper end (= ratio when
                                      exact). These three columns were added in session 5: a store
                                      written before gets them (NULL) when opened for writing, and
                                      reads them as NULL as it is
      spl           REAL              success weighted by path length: d / max(d, walked), 0 if not reached
      reached       INTEGER           0 or 1
      reason        TEXT              "" when reached; the core's reason, or "error: CLASS: message"
      contacts      INTEGER, motions INTEGER
      cpu_seconds   REAL              CPU time of the strategy's run (not the optimum)
      optimum_seconds REAL            CPU time of d(S) (0-ish when the worker had it cached)
      wall_seconds  REAL              wall time of the whole task in the worker
      version       TEXT, git_commit TEXT   of the worker that ran it
      worker        TEXT              "host:pid" of the worker
      finished      TEXT              ISO 8601 UTC, when the parent stored it
      run           BLOB              zlib(JSON mapless/run@1 with trace, optimum and ratio)

    scenes                            every scene a run was made on, stored once
      hash          TEXT PRIMARY KEY  sha256 of the normalised scene JSON, 24 hex digits
      scene         BLOB              zlib(JSON mapless/scene@1)

    worst_searches                    one row per `mapless worst` search (mapless/worst.py)
      id            INTEGER PRIMARY KEY
      experiment_id INTEGER           -> experiments.id (its candidates' runs are that experiment's)
      search_hash   TEXT UNIQUE       sha256 of the search's identity, 16 hex digits (--resume)
      config        TEXT              JSON: strategy, params, sensor, family, family_params, n,
                                      evals, seed, objective, budget and the search's own settings
      started       TEXT, ended TEXT  ISO 8601 UTC (ended NULL while running or if killed)
      stopped       TEXT              why it stopped ("done: ...", "stopped: ..."), NULL if killed

    worst_evals                       the search's trajectory: one row per candidate, written once
      search_id     INTEGER           -> worst_searches.id
      idx           INTEGER           the candidate's place in the search (0, 1, ...);
                                      PRIMARY KEY (search_id, idx)
      generation    INTEGER           the generation it was proposed in
      phase         TEXT              family | cma | local
      move          TEXT              what made it: "seed=3", "cma p=0.4 seed=0", "move 4 by [1,0]; add 7 ..."
      parent        INTEGER           the idx it was made from (local moves), else NULL
      x             TEXT              JSON list: the CMA-ES point in [0, 1]^d, else NULL
      valid         INTEGER           0: invalid (why says why) or unreachable target; not run, or
                                      run and not counted
      why           TEXT              "" or the validator's reason, "unreachable target", "error: ..."
      scene_hash    TEXT              -> scenes.hash (NULL when invalid before running)
      run_key       TEXT              -> runs.key (NULL when invalid before running)
      reached       INTEGER           0 or 1 (NULL when not counted)
      ratio         REAL              walked / d(S) of a reached run
      value         REAL              the objective: ratio, or ratio / the theorem's bound at n
      finished      TEXT              ISO 8601 UTC

Durability: WAL journal, ``synchronous = NORMAL``, and one transaction per finished run,
written by the parent process only. A process killed at any moment (SIGKILL included) loses at
most the runs that were in flight; the file is never left corrupt (SQLite's journal), and
``--resume`` skips every key already stored. The run key leaves out the mapless version: a
resumed experiment after an upgrade does not run the finished runs again (each row records the
version and commit that made it).
"""

from __future__ import annotations

import contextlib
import datetime as _dt
import json
import os
import socket
import sqlite3
import zlib
from typing import Any, Dict, Iterable, Iterator, List, Optional, Set, Tuple

__all__ = ["Store", "SCHEMA_VERSION", "RUN_COLUMNS", "EXPORT_COLUMNS", "now"]

SCHEMA_VERSION = 1

SCHEMA = """
CREATE TABLE IF NOT EXISTS experiments (
    id INTEGER PRIMARY KEY,
    name TEXT NOT NULL,
    spec TEXT NOT NULL,
    spec_hash TEXT NOT NULL,
    host TEXT NOT NULL,
    executor TEXT,
    started TEXT NOT NULL,
    ended TEXT,
    version TEXT NOT NULL,
    git_commit TEXT NOT NULL,
    planned INTEGER
);
CREATE INDEX IF NOT EXISTS experiments_spec_hash ON experiments(spec_hash);
CREATE TABLE IF NOT EXISTS scenes (
    hash TEXT PRIMARY KEY,
    scene BLOB NOT NULL
);
CREATE TABLE IF NOT EXISTS runs (
    id INTEGER PRIMARY KEY,
    experiment_id INTEGER NOT NULL REFERENCES experiments(id),
    key TEXT NOT NULL UNIQUE,
    strategy TEXT NOT NULL,
    params TEXT NOT NULL,
    sensor TEXT NOT NULL,
    family TEXT,
    family_params TEXT,
    scene TEXT,
    scene_hash TEXT REFERENCES scenes(hash),
    n REAL NOT NULL,
    obstacles INTEGER,
    seed INTEGER NOT NULL,
    budget TEXT,
    walked REAL,
    optimum REAL,
    optimum_kind TEXT,
    ratio REAL,
    optimum_lower REAL,
    optimum_upper REAL,
    ratio_upper REAL,
    spl REAL,
    reached INTEGER NOT NULL,
    reason TEXT NOT NULL,
    contacts INTEGER,
    motions INTEGER,
    cpu_seconds REAL,
    optimum_seconds REAL,
    wall_seconds REAL,
    version TEXT,
    git_commit TEXT,
    worker TEXT,
    finished TEXT NOT NULL,
    run BLOB
);
CREATE INDEX IF NOT EXISTS runs_cell ON runs(family, strategy, sensor, n);
CREATE TABLE IF NOT EXISTS claims (
    key TEXT PRIMARY KEY,
    owner TEXT NOT NULL,
    claimed TEXT NOT NULL
);
CREATE INDEX IF NOT EXISTS runs_experiment ON runs(experiment_id);
CREATE TABLE IF NOT EXISTS worst_searches (
    id INTEGER PRIMARY KEY,
    experiment_id INTEGER NOT NULL REFERENCES experiments(id),
    search_hash TEXT NOT NULL UNIQUE,
    config TEXT NOT NULL,
    started TEXT NOT NULL,
    ended TEXT,
    stopped TEXT
);
CREATE TABLE IF NOT EXISTS worst_evals (
    search_id INTEGER NOT NULL REFERENCES worst_searches(id),
    idx INTEGER NOT NULL,
    generation INTEGER NOT NULL,
    phase TEXT NOT NULL,
    move TEXT NOT NULL,
    parent INTEGER,
    x TEXT,
    valid INTEGER NOT NULL,
    why TEXT NOT NULL,
    scene_hash TEXT,
    run_key TEXT,
    reached INTEGER,
    ratio REAL,
    value REAL,
    finished TEXT NOT NULL,
    PRIMARY KEY (search_id, idx)
);
"""

#: Columns of ``runs`` filled from a worker's row (besides experiment_id, finished, run).
RUN_COLUMNS = ["key", "strategy", "params", "sensor", "family", "family_params", "scene", "scene_hash", "n",
               "obstacles", "seed", "budget", "walked", "optimum", "optimum_kind", "ratio", "optimum_lower",
               "optimum_upper", "ratio_upper", "spl", "reached",
               "reason", "contacts", "motions", "cpu_seconds", "optimum_seconds", "wall_seconds", "version",
               "git_commit", "worker"]

#: Columns added to ``runs`` after stores were written (REAL, NULL in older rows).
ADDED_COLUMNS = ["optimum_lower", "optimum_upper", "ratio_upper"]

#: What `mapless export` writes: every column of ``runs`` but the blob, plus the experiment's name.
EXPORT_COLUMNS = ["id", "experiment_id", "experiment"] + RUN_COLUMNS + ["finished"]


def now() -> str:
    return _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")


class StoreError(Exception):
    pass


class Store:
    """A results database. ``Store(path)`` creates the file and the schema if needed."""

    def __init__(self, path: str, readonly: bool = False) -> None:
        self.path = path
        if os.path.isdir(path):
            raise StoreError("is a directory, not a results database")
        if os.path.exists(path) and not os.path.isfile(path):
            raise StoreError("is not a regular file")
        if readonly and not os.path.exists(path):
            raise FileNotFoundError(2, "No such file or directory", path)
        self.conn: Optional[sqlite3.Connection] = None
        try:
            if readonly:
                self.conn = sqlite3.connect(f"file:{path}?mode=ro", uri=True, timeout=30)
            else:
                d = os.path.dirname(os.path.abspath(path))
                os.makedirs(d, exist_ok=True)
                self.conn = sqlite3.connect(path, timeout=30, isolation_level=None)  # explicit transactions
            self.conn.row_factory = sqlite3.Row
            uv = self.conn.execute("PRAGMA user_version").fetchone()[0]
            have = {r[0] for r in self.conn.execute("SELECT name FROM sqlite_master WHERE type='table'")}
            mine = {"experiments", "runs", "scenes", "claims", "worst_searches", "worst_evals"}
            if uv not in (0, SCHEMA_VERSION):
                raise StoreError(f"schema version {uv}, this mapless reads {SCHEMA_VERSION}")
            if have and not {"runs", "experiments"} <= have:
                # A foreign SQLite file: refuse rather than add mapless tables to it.
                foreign = ", ".join(sorted(have - mine)[:5])
                raise StoreError(f"not a mapless results database (an SQLite file with other tables: {foreign})")
            if readonly:
                if "runs" not in have or "experiments" not in have:
                    raise StoreError("not a mapless results database (no runs/experiments tables)")
            else:
                self.conn.execute("PRAGMA journal_mode=WAL")
                self.conn.execute("PRAGMA synchronous=NORMAL")
                self.conn.execute("PRAGMA foreign_keys=ON")
                if "runs" in have and "n_obstacles" in self._run_columns():  # written before the rename
                    self.conn.execute("ALTER TABLE runs RENAME COLUMN n_obstacles TO obstacles")
                if "runs" in have:  # the bracket's columns, added in session 5
                    cols = self._run_columns()
                    for c in ADDED_COLUMNS:
                        if c not in cols:
                            self.conn.execute(f"ALTER TABLE runs ADD COLUMN {c} REAL")
                self.conn.executescript(SCHEMA)
                self.conn.execute(f"PRAGMA user_version={SCHEMA_VERSION}")
        except BaseException as e:
            if self.conn is not None:
                self.conn.close()
            if isinstance(e, sqlite3.DatabaseError):
                msg = str(e)
                if "unable to open" in msg or "readonly" in msg or "read-only" in msg:
                    raise StoreError(f"cannot open or write the database ({msg}; is the folder writable?)") from None
                raise StoreError(f"not a mapless results database ({msg})") from None
            if isinstance(e, OSError) and not isinstance(e, FileNotFoundError):
                raise StoreError(f"cannot create the database ({e.strerror or e})") from None
            raise

    def _run_columns(self) -> Set[str]:
        return {r[1] for r in self.conn.execute("PRAGMA table_info(runs)")}

    def close(self) -> None:
        self.conn.close()

    def __enter__(self) -> "Store":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    # -- experiments ----------------------------------------------------------------------------
    def begin_experiment(self, name: str, spec_text: str, spec_hash: str, executor: str, version: str,
                         git_commit: str, planned: int) -> int:
        cur = self.conn.execute("BEGIN IMMEDIATE")
        try:
            cur = self.conn.execute(
                "INSERT INTO experiments (name, spec, spec_hash, host, executor, started, version, git_commit, planned)"
                " VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)",
                (name, spec_text, spec_hash, socket.gethostname(), executor, now(), version, git_commit, planned))
            self.conn.execute("COMMIT")
        except BaseException:
            self.conn.execute("ROLLBACK")
            raise
        return int(cur.lastrowid)

    def latest_experiment(self, spec_hash: str) -> Optional[int]:
        r = self.conn.execute("SELECT id FROM experiments WHERE spec_hash = ? ORDER BY id DESC LIMIT 1",
                              (spec_hash,)).fetchone()
        return None if r is None else int(r[0])

    def reopen_experiment(self, exp_id: int, executor: str) -> None:
        self.conn.execute("UPDATE experiments SET ended = NULL, executor = ? WHERE id = ?", (executor, exp_id))

    def end_experiment(self, exp_id: int) -> None:
        self.conn.execute("UPDATE experiments SET ended = ? WHERE id = ?", (now(), exp_id))

    def experiments(self) -> List[Dict[str, Any]]:
        """The experiments, each row checked against the schema's columns and types (StoreError
        naming the column and the experiment, never a KeyError or TypeError in a reader later)."""
        rows = [dict(r) for r in self.conn.execute("SELECT * FROM experiments ORDER BY id")]
        for d in rows:
            for c in EXPERIMENT_COLUMNS:
                if c not in d:
                    raise StoreError(f"experiments: no column {c} (not the mapless results schema)")
            _check_row(d, EXPERIMENT_COLUMNS, table="experiments")
        return rows

    # -- runs -------------------------------------------------------------------------------------
    def keys(self, keys: Optional[Iterable[str]] = None) -> Set[str]:
        """The run keys already stored (all of them, or those among ``keys``)."""
        if keys is None:
            return {r[0] for r in self.conn.execute("SELECT key FROM runs")}
        want = list(keys)
        have: Set[str] = set()
        for i in range(0, len(want), 500):
            chunk = want[i:i + 500]
            q = f"SELECT key FROM runs WHERE key IN ({','.join('?' * len(chunk))})"
            have.update(r[0] for r in self.conn.execute(q, chunk))
        return have

    def add_run(self, exp_id: int, row: Dict[str, Any]) -> bool:
        """Store one finished run (and its scene) in one transaction. False if its key was
        already stored (nothing written)."""
        cols = RUN_COLUMNS + ["experiment_id", "finished", "run"]
        vals = [row.get(c) for c in RUN_COLUMNS] + [exp_id, now(), row.get("run_blob")]
        self.conn.execute("BEGIN IMMEDIATE")
        try:
            if row.get("scene_hash") and row.get("scene_blob") is not None:
                self.conn.execute("INSERT OR IGNORE INTO scenes (hash, scene) VALUES (?, ?)",
                                  (row["scene_hash"], row["scene_blob"]))
            cur = self.conn.execute(
                f"INSERT OR IGNORE INTO runs ({', '.join(cols)}) VALUES ({', '.join('?' * len(cols))})", vals)
            self.conn.execute("COMMIT")
        except BaseException:
            self.conn.execute("ROLLBACK")
            raise
        return cur.rowcount == 1

    # -- worst-case searches (mapless worst) -----------------------------------------------------
    def _tx(self, sql: str, args: Iterable[Any]) -> Any:
        self.conn.execute("BEGIN IMMEDIATE")
        try:
            cur = self.conn.execute(sql, tuple(args))
            self.conn.execute("COMMIT")
        except BaseException:
            self.conn.execute("ROLLBACK")
            raise
        return cur

    def begin_worst(self, exp_id: int, search_hash: str, config: Dict[str, Any]) -> int:
        cur = self._tx("INSERT INTO worst_searches (experiment_id, search_hash, config, started) VALUES (?, ?, ?, ?)",
                       (exp_id, search_hash, json.dumps(config, sort_keys=True), now()))
        return int(cur.lastrowid)

    def worst_search(self, search_hash: str) -> Optional[Dict[str, Any]]:
        r = self.conn.execute("SELECT * FROM worst_searches WHERE search_hash = ?", (search_hash,)).fetchone()
        return None if r is None else dict(r)

    def worst_searches(self) -> List[Dict[str, Any]]:
        return [dict(r) for r in self.conn.execute("SELECT * FROM worst_searches ORDER BY id")]

    def reopen_worst(self, search_id: int) -> None:
        self._tx("UPDATE worst_searches SET ended = NULL, stopped = NULL WHERE id = ?", (search_id,))

    def end_worst(self, search_id: int, stopped: str) -> None:
        self._tx("UPDATE worst_searches SET ended = ?, stopped = ? WHERE id = ?", (now(), stopped, search_id))

    def add_worst_eval(self, search_id: int, e: Any, x: Optional[List[float]]) -> None:
        """One candidate of the trajectory (``e``: a :class:`mapless.worst.Eval`), in one transaction."""
        self._tx("INSERT OR IGNORE INTO worst_evals (search_id, idx, generation, phase, move, parent, x, valid, why,"
                 " scene_hash, run_key, reached, ratio, value, finished) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                 (search_id, e.idx, e.generation, e.phase, e.move, e.parent, None if x is None else json.dumps(x),
                  int(e.valid), e.why, e.scene_hash, e.run_key, None if e.reached is None else int(e.reached),
                  e.ratio, e.value, now()))

    def worst_evals(self, search_id: int) -> List[Dict[str, Any]]:
        return [dict(r) for r in self.conn.execute("SELECT * FROM worst_evals WHERE search_id = ? ORDER BY idx",
                                                   (search_id,))]

    # -- claims: concurrent benches on one store split the work ---------------------------------
    def claim(self, key: str, owner: str) -> bool:
        """Claim run ``key`` for ``owner`` (``host:pid:nonce``) in one transaction: True if this
        caller may run it (not stored, and unclaimed or claimed by a process of this host that
        is gone, e.g. a bench killed by kill -9); False if it is stored or a live bench has it."""
        self.conn.execute("BEGIN IMMEDIATE")
        try:
            if self.conn.execute("SELECT 1 FROM runs WHERE key = ?", (key,)).fetchone():
                ok = False
            else:
                r = self.conn.execute("SELECT owner FROM claims WHERE key = ?", (key,)).fetchone()
                ok = r is None or r[0] == owner or not _owner_alive(r[0])
                if ok:
                    self.conn.execute("INSERT OR REPLACE INTO claims (key, owner, claimed) VALUES (?, ?, ?)",
                                      (key, owner, now()))
            self.conn.execute("COMMIT")
        except BaseException:
            self.conn.execute("ROLLBACK")
            raise
        return ok

    def release_claims(self, owner: str) -> None:
        """Drop ``owner``'s claims (at the end of a bench; stored runs need none)."""
        self.conn.execute("DELETE FROM claims WHERE owner = ?", (owner,))

    def count(self, exp_id: Optional[int] = None) -> int:
        if exp_id is None:
            return int(self.conn.execute("SELECT COUNT(*) FROM runs").fetchone()[0])
        return int(self.conn.execute("SELECT COUNT(*) FROM runs WHERE experiment_id = ?", (exp_id,)).fetchone()[0])

    def rows(self, columns: Optional[List[str]] = None, where: str = "", args: Iterable[Any] = ()) -> Iterator[Dict[str, Any]]:
        """Rows of ``runs`` (no blob unless asked), joined with the experiment's name."""
        columns = columns or [c for c in EXPORT_COLUMNS]
        have = self._run_columns()
        old = "obstacles" in columns and "n_obstacles" in have  # a store read as it was written

        def col(c: str) -> str:
            if c == "experiment":
                return "e.name AS experiment"
            if c in ADDED_COLUMNS and c not in have:  # an older store, read as it is
                return f"NULL AS {c}"
            return "r.n_obstacles AS obstacles" if (c == "obstacles" and old) else f"r.{c}"

        sel = ", ".join(col(c) for c in columns)
        q = f"SELECT {sel} FROM runs r JOIN experiments e ON e.id = r.experiment_id {where} ORDER BY r.id"
        with _db_errors():
            declared = {row[1]: (str(row[2]).upper(), bool(row[3])) for row in self.conn.execute("PRAGMA table_info(runs)")}
            for r in self.conn.execute(q, tuple(args)):
                d = dict(r)
                _check_row(d, declared)
                yield d

    def run_result(self, run_id: int) -> Optional[Dict[str, Any]]:
        r = self.conn.execute("SELECT run FROM runs WHERE id = ?", (run_id,)).fetchone()
        return None if r is None or r[0] is None else _blob(r[0], f"runs.run of id {run_id}")

    def scene(self, scene_hash: str) -> Optional[Dict[str, Any]]:
        r = self.conn.execute("SELECT scene FROM scenes WHERE hash = ?", (scene_hash,)).fetchone()
        return None if r is None else _blob(r[0], f"scenes.scene of hash {scene_hash}")

    def integrity(self) -> str:
        return str(self.conn.execute("PRAGMA integrity_check").fetchone()[0])

    # -- export -----------------------------------------------------------------------------------
    def export_csv(self, out: str) -> int:
        import csv

        from ..atomic import atomic_write

        n = 0
        with _db_errors(), atomic_write(out, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=EXPORT_COLUMNS)
            w.writeheader()
            for row in self.rows():
                w.writerow(row)
                n += 1
        return n

    def export_parquet(self, out: str) -> int:
        try:
            import pyarrow as pa
            import pyarrow.parquet as pq
        except ImportError:
            raise StoreError("--parquet needs pyarrow: pip install 'mapless[parquet]' (or pip install pyarrow)") from None
        with _db_errors():
            rows = list(self.rows())
        types = {"id": pa.int64(), "experiment_id": pa.int64(), "n": pa.float64(), "obstacles": pa.int64(),
                 "seed": pa.uint64(), "reached": pa.bool_(), "contacts": pa.int64(), "motions": pa.int64()}
        for c in ("walked", "optimum", "ratio", "optimum_lower", "optimum_upper", "ratio_upper", "spl", "cpu_seconds",
                  "optimum_seconds", "wall_seconds"):
            types[c] = pa.float64()
        arrays = []
        for c in EXPORT_COLUMNS:
            vals = [r[c] for r in rows]
            t = types.get(c, pa.string())
            if c == "reached":
                vals = [None if v is None else bool(v) for v in vals]
            try:
                arrays.append(pa.array(vals, type=t))
            except (pa.ArrowInvalid, pa.ArrowTypeError, OverflowError) as e:
                raise StoreError(f"column {c} holds a value of the wrong type ({' '.join(str(e).split())[:120]})") from None
        table = pa.Table.from_arrays(arrays, names=EXPORT_COLUMNS)
        from ..atomic import atomic_path

        with atomic_path(out) as tmp:
            pq.write_table(table, tmp)
        return len(rows)


def claim_owner() -> str:
    """This process's claim owner: ``host:pid:nonce`` (the nonce tells a reused pid apart)."""
    return f"{socket.gethostname()}:{os.getpid()}:{os.urandom(4).hex()}"


def _owner_alive(owner: str) -> bool:
    """Is the bench that made this claim still running? Another host's claims count as alive."""
    host, _, rest = owner.partition(":")
    if host != socket.gethostname():
        return True
    try:
        pid = int(rest.split(":")[0])
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except (ValueError, PermissionError):
        return True
    return True


@contextlib.contextmanager
def _db_errors() -> Iterator[None]:
    """sqlite3 errors met while reading a store (corrupt pages, another schema) as StoreError."""
    try:
        yield
    except sqlite3.DatabaseError as e:
        raise StoreError(f"cannot read the database ({e})") from None


#: Columns of ``runs`` holding a JSON object as text.
JSON_COLUMNS = ("params", "family_params", "budget")


#: The ``experiments`` table's columns: (declared type, NOT NULL), as in SCHEMA.
EXPERIMENT_COLUMNS: Dict[str, Tuple[str, bool]] = {
    "id": ("INTEGER", True), "name": ("TEXT", True), "spec": ("TEXT", True), "spec_hash": ("TEXT", True),
    "host": ("TEXT", True), "executor": ("TEXT", False), "started": ("TEXT", True), "ended": ("TEXT", False),
    "version": ("TEXT", True), "git_commit": ("TEXT", True), "planned": ("INTEGER", False),
}


def _check_row(d: Dict[str, Any], declared: Dict[str, Tuple[str, bool]], table: str = "runs") -> None:
    """A row read back holds what its declared column types say (SQLite would store anything a
    foreign writer put there): StoreError naming the column and the run, never a TypeError in a
    reader later."""
    for c, v in d.items():
        if c == "experiment":
            continue
        kind, not_null = declared.get(c, ("", False))
        where = f"{table}.{c} of {'run' if table == 'runs' else 'experiment'} {d.get('id', '?')}"
        if v is None:
            if not_null:
                raise StoreError(f"{where}: null in a NOT NULL column")
            continue
        if kind == "TEXT" and not isinstance(v, str):
            raise StoreError(f"{where}: expected text, got {type(v).__name__}")
        if kind == "INTEGER" and not isinstance(v, int):
            raise StoreError(f"{where}: expected an integer, got {type(v).__name__}")
        if kind == "REAL" and not isinstance(v, (int, float)):
            raise StoreError(f"{where}: expected a number, got {type(v).__name__}")
        if c in JSON_COLUMNS:
            try:
                ok = isinstance(json.loads(v), dict)
            except (ValueError, RecursionError):
                ok = False
            if not ok:
                raise StoreError(f"{where}: expected a JSON object")


def _blob(raw: Any, where: str) -> Dict[str, Any]:
    """A zlib-compressed JSON blob, or StoreError naming where it is."""
    try:
        return json.loads(zlib.decompress(raw))
    except (zlib.error, TypeError, ValueError, RecursionError) as e:
        raise StoreError(f"{where}: not a compressed JSON blob ({e})") from None
