"""smc_depth: the stages of the sliding mode depth-control pipeline, from Python.

The SUBOFF model, Utkin's design, the steady states and critical gain, the nonlinear
simulation, whole scenarios and ensembles, with NumPy float64 arrays in and out. The
functions are thin over the C++ stages that `smc_repro` runs, so they give its numbers.

    import smc_depth as smc
    model = smc.load_model()                              # models/suboff_6kt.yaml
    law = smc.build_law(model, ["stern"], Q=[100, 100, 100, 1])   # Eq. 186-187
    crit = smc.eta_crit(model, law, F_d=0.0, M_d=0.001)          # Table 13
    run = smc.simulate(model, law.with_eta(2 * crit), (0.0, 0.001), 600.0)
    table13 = smc.run_scenario("scenarios/table13.yaml")          # result.json, as a dict
    ens = smc.ensemble("scenarios/robustness_stern.yaml", members=100)   # members and aggregates

Bad input raises InputError (a ValueError with file, key, line, expected); a solver that
finds nothing raises SolverError; a simulation's numerical failure is its status. Long
calls release the GIL and stop on Ctrl-C (KeyboardInterrupt).
"""
import json as _json
import os as _os
from pathlib import Path as _Path

from ._core import (  # noqa: F401  (the compiled stages)
    Design,
    InputError,
    Law,
    Model,
    Simulation,
    SolverError,
    SteadyState,
    build_law,
    design_utkin,
    eta_crit,
    gains_from_surface,
    lqr,
    simulate,
    steady_state,
)
from . import _core

__all__ = [
    "Design", "InputError", "Law", "Model", "Simulation", "SolverError", "SteadyState",
    "build_law", "default_model_path", "design_utkin", "eta_crit", "gains_from_surface",
    "load_model", "lqr", "simulate", "steady_state", "run_scenario", "ensemble", "EnsembleResult",
]


def default_model_path() -> str:
    """The model file shipped with the pipeline: the installed copy
    (<prefix>/share/smc_depth_control/models/suboff_6kt.yaml) or the source tree's."""
    here = _Path(__file__).resolve().parent
    candidates = [p / "share" / "smc_depth_control" / "models" / "suboff_6kt.yaml"
                  for p in here.parents]
    candidates.append(_Path(_core.SOURCE_ROOT) / "models" / "suboff_6kt.yaml")
    for c in candidates:
        if c.is_file():
            return str(c)
    raise FileNotFoundError("no suboff_6kt.yaml next to the package or in " + _core.SOURCE_ROOT)


def load_model(path: "str | None" = None) -> Model:
    """Loads a model file (models/*.yaml) with the rules of the command line: an unknown,
    duplicate or missing key, a wrong size or a non-finite number raises InputError naming
    the file, the key and the line. Without a path, the shipped suboff_6kt.yaml."""
    return _core.load_model(str(path) if path is not None else default_model_path())



# --- whole scenarios (pipeline/runner/job.h) and ensembles (pipeline/ensemble/) -------------

def _scenario_source(scenario, base_dir):
    """(text or None, path): a scenario file, or a dict dumped as JSON (a YAML document) under
    a name in `base_dir` (default: the current folder), against which its relative paths
    (model, reference, sources) are resolved, as they are against a file's folder."""
    if isinstance(scenario, dict):
        def plain(x):  # NumPy scalars and arrays as JSON numbers and lists
            if hasattr(x, "tolist"):
                return x.tolist()
            raise InputError(f"a scenario value of type {type(x).__name__} is not a YAML value")
        try:
            text = _json.dumps(scenario, indent=1, default=plain, allow_nan=False)
        except ValueError as e:  # NaN or infinity
            err = InputError(f"scenario dict: {e}")
            err.file, err.key, err.line, err.expected = None, "", None, "finite numbers"
            raise err from None
        base = _Path(base_dir) if base_dir is not None else _Path.cwd()
        return text, str(base / "<scenario dict>")
    if base_dir is not None:
        raise InputError("base_dir is for a scenario given as a dict (a file's paths are relative to its folder)")
    return None, _os.fspath(scenario)


def _call(fn, scenario, base_dir, *args):
    text, path = _scenario_source(scenario, base_dir)
    try:
        return fn(text, path, *args)
    except InputError as e:
        if text is not None:  # a dict has no lines: the line would be the dump's
            e.line = None
        raise


def _out(out):
    return None if out is None else _os.fspath(out)


def run_scenario(scenario, out=None, *, base_dir=None) -> dict:
    """Runs a scenario (a scenarios/*.yaml file, or the same content as a dict) as `smc_repro
    run --scenario FILE [--out OUT]` does (pipeline/runner/job.h RunJob): the same stages, the
    same numbers. With `out`, the report (table.md, table.csv, result.json, figures) is
    committed into that folder by the command line's rules (a folder the tool does not own is
    refused, InputError at key "out"); without, nothing is written. Returns result.json as a
    dict: the kind's numbers, the resolved scenario and the provenance.

    A dict is validated by the rules of a file: an unknown, missing or mistyped key raises
    InputError naming the key (line None: a dict has no lines). Its relative paths are
    relative to `base_dir` (default: the current folder). Runs with the GIL released; Ctrl-C
    stops an ensemble or a simulation (KeyboardInterrupt)."""
    r = _call(_core._run_scenario, scenario, base_dir, _out(out))
    return _json.loads(r["result_json"])


class EnsembleResult:
    """An ensemble's members and aggregates (smc_depth.ensemble).

    members     one row per (member, case, design): `member`, `case`, `design`, the member's
                numbers (member_metrics.h: rms_about_command_ft, settled, eta_crit, ...; a
                number the member does not have is NaN), its `status`, `sea_seed` (periscope
                ensembles), and the case's drawn factors (`factor_A_0_1`, `factor_trim`, ...);
                a pandas DataFrame when pandas is installed (`as_frame=False`: a dict of arrays)
    aggregates  result.json's `ensemble` section: per case and design the statistics
                (mean, sd, quantiles with their exact intervals, bootstrap), the pairs, the
                claims and their verdicts (pipeline/ensemble/aggregate.h)
    result      the whole result.json as a dict (scenario resolved, provenance)
    members_jsonl  the lines of members.jsonl, as `smc_repro ensemble` writes them
    """

    def __init__(self, result, members_jsonl, summary, as_frame):
        self.result = result
        self.aggregates = result.get("ensemble", {})
        self.summary = summary
        self.members_jsonl = [line for line in members_jsonl.decode().split("\n") if line]
        self.members = _members_table(self.members_jsonl, self.aggregates, as_frame)

    @property
    def cases(self):
        return [c["label"] for c in self.aggregates.get("cases", [])]

    @property
    def designs(self):
        cases = self.aggregates.get("cases", [])
        return [d["label"] for d in cases[0]["designs"]] if cases else []

    def statistics(self, metric, case=None, design=None):
        """The aggregate of `metric` (e.g. "rms_about_command_ft") for one case and design
        (default: the first): a dict with n, mean, sd, min, max, mean95, quantiles, bootstrap95."""
        cases = self.aggregates["cases"]
        c = next((c for c in cases if case is None or c["label"] == case), None)
        if c is None:
            raise KeyError(f"no case {case!r}; cases: {self.cases}")
        d = next((d for d in c["designs"] if design is None or d["label"] == design), None)
        if d is None:
            raise KeyError(f"no design {design!r}; designs: {self.designs}")
        if metric not in d["metrics"]:
            raise KeyError(f"no metric {metric!r}; metrics: {sorted(d['metrics'])}")
        return d["metrics"][metric]

    def __len__(self):
        return len(self.members_jsonl)

    def __repr__(self):
        return (f"<smc_depth.EnsembleResult {self.result.get('scenario', {}).get('name', '?')}: "
                f"{len(self)} members x {len(self.cases)} cases x {len(self.designs)} designs; "
                f"{self.summary}>")


def _flatten(prefix, value, row):
    if isinstance(value, list):
        for i, v in enumerate(value):
            _flatten(f"{prefix}_{i}", v, row)
    elif isinstance(value, dict):
        for k, v in value.items():
            _flatten(f"{prefix}_{k}", v, row)
    else:
        row[prefix] = value


def _members_table(lines, aggregates, as_frame):
    import numpy as np
    case_labels = [c["label"] for c in aggregates.get("cases", [])]
    design_labels = [[d["label"] for d in c["designs"]] for c in aggregates.get("cases", [])]
    columns = {}
    rows = 0

    def put(name, value):
        columns.setdefault(name, [None] * rows).append(value)

    for line in lines:
        m = _json.loads(line)
        for ci, case in enumerate(m["cases"]):
            factors = {}
            _flatten("factor", case.get("factors", {}), factors)
            for di, rec in enumerate(case["designs"]):
                put("member", m["member"])
                if "sea_seed" in m:
                    put("sea_seed", m["sea_seed"])
                put("case", case_labels[ci] if ci < len(case_labels) else ci)
                put("design", design_labels[ci][di] if ci < len(design_labels) else di)
                for k, v in rec.items():
                    put(k, v)
                for k, v in factors.items():
                    put(k, v)
                rows += 1
                for col in columns.values():  # a key this row lacked
                    if len(col) < rows:
                        col.append(None)
    arrays = {}
    for name, col in columns.items():
        present = [v for v in col if v is not None]
        if present and all(isinstance(v, bool) for v in present) and len(present) == len(col):
            arrays[name] = np.array(col, dtype=bool)
        elif present and all(isinstance(v, int) and not isinstance(v, bool) for v in present) \
                and len(present) == len(col):
            arrays[name] = np.array(col, dtype=np.int64 if name != "sea_seed" else np.uint64)
        elif all(v is None or (isinstance(v, (int, float)) and not isinstance(v, bool)) for v in col):
            arrays[name] = np.array([np.nan if v is None else float(v) for v in col], dtype=np.float64)
        else:
            arrays[name] = np.array(col, dtype=object)
    if as_frame:
        try:
            import pandas as pd
        except ImportError:
            return arrays
        return pd.DataFrame(arrays)
    return arrays


def ensemble(scenario, members=None, threads=None, *, out=None, base_dir=None,
             as_frame=True) -> EnsembleResult:
    """Runs an ensemble scenario (kind ensemble: a file or a dict) as `smc_repro ensemble
    --scenario FILE [--members N] [--threads T] [--out OUT]` does (pipeline/ensemble/): every
    design designed once on the nominal model, each member's plant drawn from (seed, member)
    only, the members on `threads` local threads (default 2) in member order, the aggregates
    from all of them. The numbers are those of the command line, on any thread count.
    `members` replaces the scenario's count (>= 1, within its size limits). With `out` the
    report is committed there too. Returns an EnsembleResult (members as a DataFrame when
    pandas is installed, else a dict of arrays; aggregates; result.json). Runs with the GIL
    released; Ctrl-C stops it between integrator steps (KeyboardInterrupt)."""
    def count(value, key):
        if value is None:
            return -1 if key == "members" else 0
        if isinstance(value, bool) or not isinstance(value, int) and not hasattr(value, "__index__"):
            err = InputError(f"{key}: an integer, got {value!r}")
            err.file, err.key, err.line, err.expected = None, key, None, "an integer >= 1"
            raise err
        value = int(value.__index__())
        if value < 1:
            err = InputError(f"{key}: an integer >= 1, got {value}")
            err.file, err.key, err.line, err.expected = None, key, None, "an integer >= 1"
            raise err
        return value
    r = _call(_core._ensemble, scenario, base_dir, count(members, "members"), count(threads, "threads"),
              _out(out))
    return EnsembleResult(_json.loads(r["result_json"]), r["members_jsonl"], r["summary"], as_frame)
