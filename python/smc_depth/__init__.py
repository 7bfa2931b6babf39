"""smc_depth: the stages of the sliding mode depth-control pipeline, from Python.

The SUBOFF model, Utkin's design, the steady states and critical gain and the nonlinear
simulation, with NumPy float64 arrays in and out. The
functions are thin over the C++ stages that `smc_repro` runs, so they give its numbers.

    import smc_depth as smc
    model = smc.load_model()                              # models/suboff_6kt.yaml
    law = smc.build_law(model, ["stern"], Q=[100, 100, 100, 1])   # Eq. 186-187
    crit = smc.eta_crit(model, law, F_d=0.0, M_d=0.001)          # Table 13
    run = smc.simulate(model, law.with_eta(2 * crit), (0.0, 0.001), 600.0)

Bad input raises InputError (a ValueError with file, key, line, expected); a solver that
finds nothing raises SolverError; a simulation's numerical failure is its status. Long
calls release the GIL and stop on Ctrl-C (KeyboardInterrupt).
"""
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
    "load_model", "lqr", "simulate", "steady_state",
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

