"""Fixtures of the smc_depth tests (ctest python_pytest runs them with build/python on the
path). The C++ counterpart of every function is the command line itself: `smc_repro run`
writes the report of a scenario once per session into a temporary folder, and the tests
compare the module's numbers with that report's result.json (every double at full
precision)."""
import json
import os
import subprocess
from pathlib import Path

import pytest

import smc_depth

ROOT = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("SMC_BUILD_DIR", ROOT / "build"))


def close(a, b, rel=1e-12):
    """|a - b| <= rel * max(1, |a|, |b|), elementwise, for numbers or nested lists."""
    import numpy as np
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    assert a.shape == b.shape, (a.shape, b.shape)
    scale = np.maximum(1.0, np.maximum(np.abs(a), np.abs(b)))
    same_inf = np.isinf(a) & (a == b)
    with np.errstate(invalid="ignore"):  # inf - inf
        ok = same_inf | (np.abs(a - b) <= rel * scale)
    return bool(ok.all())


@pytest.fixture(scope="session")
def root():
    return ROOT


@pytest.fixture(scope="session")
def smc_repro():
    exe = Path(os.environ.get("SMC_REPRO", BUILD / "pipeline" / "smc_repro"))
    assert exe.is_file(), f"smc_repro not built at {exe}"
    return exe


@pytest.fixture(scope="session")
def model():
    return smc_depth.load_model(ROOT / "models" / "suboff_6kt.yaml")


@pytest.fixture(scope="session")
def cli_report(smc_repro, tmp_path_factory):
    """cli_report('table13') -> result.json of `smc_repro run --scenario scenarios/table13.yaml`."""
    out = tmp_path_factory.mktemp("cli")
    cache = {}

    def run(name):
        if name not in cache:
            folder = out / name
            subprocess.run([str(smc_repro), "run", "--scenario", str(ROOT / "scenarios" / f"{name}.yaml"),
                            "--out", str(folder)], check=True, cwd=ROOT, capture_output=True)
            cache[name] = json.loads((folder / "result.json").read_text())
        return cache[name]

    return run


@pytest.fixture(scope="session")
def printed_law(model):
    """The printed stern-plane law of Eq. 186-187 (the law of Tables 13-14, Figures 28-31)."""
    return smc_depth.build_law(model, ["stern"], source="printed",
                               S_T=[[1.0, -67.5592, -15.4082, 0.0830]],
                               K=[[-0.2803, 84.8578, 7.06, 0.0]], phi=[1.0], eta=[0.0])
