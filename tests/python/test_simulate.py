"""simulate against the command line's Figure 28 runs, the steady state it must end on, the
arrays it returns, the GIL and Ctrl-C."""
import math
import subprocess
import sys
import textwrap
import threading
import time

import numpy as np
import pytest

import smc_depth as smc
from conftest import close

MOMENT = (0.0, 0.001)  # Table 13, Figure 28


def figure28_run(model, law, eta, t_end=600.0):
    return smc.simulate(model, law.with_eta([eta]), MOMENT, t_end, sample_dt=0.5, rtol=1e-6, atol=1e-8)


def test_figure28_runs_equal_the_cli(model, printed_law, cli_report):
    """Every run of Figure 28: the same steps, right-hand-side calls and final state as
    `smc_repro run --scenario scenarios/figure28.yaml` (result.json, full precision)."""
    runs = cli_report("figure28")["simulations"]
    assert len(runs) == 6
    for r in runs:
        run = figure28_run(model, printed_law, r["eta"])
        assert run.status == r["status"] and run.message == r["message"]
        assert run.steps == r["steps"] and run.rhs_evaluations == r["rhs_evaluations"]
        f = r["final"]
        got = [run.t[-1], run.w[-1], run.q[-1], math.degrees(run.theta[-1]), run.z[-1], run.x_e[-1],
               run.delta_stern[-1]]
        want = [f["t"], f["w"], f["q"], f["theta_deg"], f["z"], f["x_e"], f["delta"]]
        assert close(got, want), (r["label"], got, want)


def test_a_run_ends_on_the_steady_state(model, printed_law):
    """eta = 2 eta_crit: the run settles where steady_state (consistent) says, to the 1e-3 of
    the command line's cross-check; below eta_crit it drifts at the steady z'."""
    crit = smc.eta_crit(model, printed_law, *MOMENT, "consistent")
    eta = 2 * crit
    s = smc.steady_state(model, printed_law, *MOMENT, eta, "consistent")
    assert s.ok and not s.drifting
    run = figure28_run(model, printed_law, eta, 1500.0)
    assert run.ok
    for got, want in [(run.z[-1], s.z), (run.theta[-1], s.theta), (run.delta_stern[-1], s.delta), (run.w[-1], s.w)]:
        assert abs(got - want) <= 1e-3 * abs(want), (got, want)
    drift = smc.steady_state(model, printed_law, *MOMENT, 0.5 * crit, "consistent")
    assert drift.drifting and math.isinf(drift.z)
    run = figure28_run(model, printed_law, 0.5 * crit)
    rate = (run.z[-1] - run.z[-241]) / (run.t[-1] - run.t[-241])
    assert abs(rate - drift.zdot) <= 1e-3 * abs(drift.zdot), (rate, drift.zdot)


def test_result_arrays(model, printed_law):
    run = figure28_run(model, printed_law, 0.134)
    n = 1201  # 600 s every 0.5 s
    for name in ("t", "w", "q", "theta", "z", "x_e", "z_cmd", "delta_bow", "delta_stern", "F_d", "M_d"):
        a = getattr(run, name)
        assert a.dtype == np.float64 and a.shape == (n,), name
        assert not a.flags.owndata  # moved out of the stage's vector, not copied
    assert run.states.shape == (n, 5) and run.planes.shape == (n, 2) and run.sigma.shape == (n, 1)
    assert np.all(run.delta_bow == 0.0) and np.all(np.abs(run.delta_stern) <= 0.4)
    assert run.zI is None and run.F_d_filtered is None
    assert np.allclose(run.M_d, 0.001) and len(run) == n
    # sigma = S^T x on the samples (Eq. 129)
    assert np.allclose(run.sigma[:, 0], run.states[:, :4] @ printed_law.S[:, 0], rtol=0, atol=1e-12)
    assert repr(run).startswith("Simulation(ok: reached t = 600 s. 1201 samples to t = 600 s")


def test_integral_law_and_a_depth_command(model):
    """The integral law (Eq. 194-203) from Q (Eq. 201-202) driven to a new depth: zI is kept,
    and the run ends at the commanded depth."""
    # eta = 0.1, about twice the integral law's printed critical gain under the moment (0.0484,
    # Figures 32-33 text; at 4 times it chatters at the plane limits, README).
    law = smc.build_law(model, ["stern"], Q=[100, 100, 100, 1, 0.01], integral=True, eta=[0.1], phi=[1.0])
    run = smc.simulate(model, law, MOMENT, 1500.0, depth_commands=[[0.0, 0.0], [100.0, 20.0]])
    assert run.ok and run.zI is not None and run.zI.shape == run.t.shape
    assert run.z_cmd[0] == 0.0 and run.z_cmd[-1] == 20.0
    assert abs(run.z[-1] - 20.0) < 1e-4  # no steady error under the constant moment (Eq. 194-199)


def test_a_failure_is_a_status(model, printed_law):
    run = smc.simulate(model, printed_law.with_eta([0.0]), (0.0, 0.05), 600.0)
    assert not run.ok and "90" in run.status and "90 deg" in run.message
    assert run.t[-1] <= run.t_stopped < 600.0


def long_run_args(model, law):
    return dict(model=model, law=law, disturbance=MOMENT, t_end=2000.0, sample_dt=50.0, max_step=0.005,
                max_steps=10**9)


def test_simulate_releases_the_gil(model, printed_law):
    """While a simulation runs on another thread, this one keeps running Python."""
    law = printed_law.with_eta([0.134])
    done = []
    worker = threading.Thread(target=lambda: done.append(smc.simulate(**long_run_args(model, law))))
    t0 = time.perf_counter()
    worker.start()
    ticks = 0
    while worker.is_alive():
        ticks += 1
        time.sleep(0.001)
    elapsed = time.perf_counter() - t0
    assert done and done[0].ok and done[0].steps >= 4 * 10**5
    assert elapsed > 0.05 and ticks >= 0.3 * elapsed / 0.001, (ticks, elapsed)


INTERRUPT_SCRIPT = textwrap.dedent("""
    import os, signal, threading, time
    import smc_depth as smc
    model = smc.load_model()
    law = smc.build_law(model, ["stern"], Q=[100, 100, 100, 1], eta=[0.2], phi=[1.0])
    threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
    t0 = time.perf_counter()
    try:
        run = smc.simulate(model, law, (0.0, 0.001), 1e5, sample_dt=1000.0, max_step=0.01, max_steps=10**12)
        print("finished", run.message)
    except KeyboardInterrupt:
        print("interrupted after %.2f s" % (time.perf_counter() - t0))
    run = smc.simulate(model, law, (0.0, 0.001), 100.0)
    print("alive", run.ok)
""")


def test_ctrl_c_interrupts_a_simulation():
    """SIGINT during a run that would take hours raises KeyboardInterrupt within a moment and
    leaves the interpreter working."""
    out = subprocess.run([sys.executable, "-c", INTERRUPT_SCRIPT], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    lines = out.stdout.split("\n")
    assert lines[0].startswith("interrupted after "), out.stdout
    assert float(lines[0].split()[2]) < 5.0
    assert lines[1] == "alive True"
