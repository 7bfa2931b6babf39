"""make bench (issue 23): a 1000-s simulation from Python, smc_depth.simulate, against the same
run with SciPy's solve_ivp in the same process. Target: smc_depth at least 50 x faster.

The run: the printed stern-plane law of Eq. 186-188 at eta = 2 eta_crit (consistent) under the
pure moment disturbance of Table 13 (M_d = 0.001 rad/s^2), from rest, 1000 s, rtol 1e-6,
atol 1e-8, sampled every 0.5 s. The baseline is a plain-Python right-hand side of the same
dynamics (Eq. 169-173, written out below, independent of the C++ code) and the same law,
integrated by solve_ivp's RK45 (Dormand-Prince 4(5), as the stage) at the same tolerances on
the same output grid. It is checked against the C++ result before it is timed: the two
trajectories must agree to the integrators' tolerance, and both must end on the steady state
that smc_depth.steady_state solves. Judged on process time (time.process_time), like
smc_bench, so that the machine's load distorts it least; the median of the repetitions.
Exit status 1 when the ratio misses the target or the baseline disagrees.
"""
import math
import statistics
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp

import smc_depth as smc

TARGET_RATIO = 50.0
T_END, DT, RTOL, ATOL = 1000.0, 0.5, 1e-6, 1e-8
F_D, M_D = 0.0, 0.001


def python_closed_loop(model, law):
    """x' of Eq. 169-173 under u = K e + Ks eta satsign(sigma / phi), sigma = S^T e (Eq. 129,
    147-149), clipped to +-delta_max (Eq. 188); x = [w, q, theta, z, x_e], z_cmd = 0. The
    second-order terms of the model are 0 (models/suboff_6kt.yaml) and are kept for fidelity."""
    A, B, u = model.A, model.B, model.u
    a11, a12, a13 = A[0, 0], A[0, 1], A[0, 2]
    a21, a22, a23 = A[1, 0], A[1, 1], A[1, 2]
    b1, b2 = B[0, 1], B[1, 1]  # stern column
    so = model.second_order
    g1, c1, g2, c2 = so["g1_ft_per_rad2"], so["c1_per_rad"], so["g2_per_rad"], so["c2_per_ft"]
    S, K = law.S[:, 0], law.K[0]
    ks_eta, phi, dmax = law.Ks[0, 0] * law.eta[0], law.phi[0], law.delta_max

    def stern(w, q, theta, z):
        sigma = S[0] * w + S[1] * q + S[2] * theta + S[3] * z
        s = sigma / phi
        sat = 1.0 if s > 1.0 else (-1.0 if s < -1.0 else s)
        d = K[0] * w + K[1] * q + K[2] * theta + K[3] * z + ks_eta * sat
        return dmax if d > dmax else (-dmax if d < -dmax else d)

    def rhs(t, x):
        w, q, theta, z = x[0], x[1], x[2], x[3]
        d = stern(w, q, theta, z)
        s, c = math.sin(theta), math.cos(theta)
        qq = q * abs(q)
        return [a11 * w + a12 * q + a13 * s + b1 * d + F_D * c + g1 * qq + c1 * q * w,
                a21 * w + a22 * q + a23 * s + b2 * d + M_D * c + g2 * qq + c2 * q * w,
                q,
                w * c - u * s,
                w * s + u * c]

    return rhs, stern


def timed(fn, repetitions):
    times, result = [], None
    for _ in range(repetitions):
        t0 = time.process_time()
        result = fn()
        times.append(time.process_time() - t0)
    return statistics.median(times), result


def main():
    model = smc.load_model()
    printed = smc.build_law(model, ["stern"], source="printed", S_T=[[1.0, -67.5592, -15.4082, 0.0830]],
                            K=[[-0.2803, 84.8578, 7.06, 0.0]], phi=[1.0], eta=[0.0])
    eta = 2.0 * smc.eta_crit(model, printed, F_D, M_D, "consistent")
    law = printed.with_eta([eta])
    steady = smc.steady_state(model, law, F_D, M_D, eta, "consistent")
    grid = np.arange(0.0, T_END + 0.5 * DT, DT)
    rhs, stern = python_closed_loop(model, law)

    def cpp():
        return smc.simulate(model, law, (F_D, M_D), T_END, sample_dt=DT, rtol=RTOL, atol=ATOL)

    def scipy():
        return solve_ivp(rhs, (0.0, T_END), [0.0] * 5, method="RK45", t_eval=grid, rtol=RTOL, atol=ATOL,
                         first_step=1e-2)

    t_cpp, run = timed(cpp, 200)
    t_py, ref = timed(scipy, 5)
    assert run.ok and ref.success, (run.message, ref.message)
    assert np.array_equal(run.t, ref.t)

    # Agreement: trajectories and the steady state both reach.
    z_gap = float(np.max(np.abs(run.z - ref.y[3])))
    theta_gap = float(np.max(np.abs(run.theta - ref.y[2])))
    py_delta_end = stern(*ref.y[:4, -1])
    end_gap = max(abs(run.z[-1] - steady.z) / abs(steady.z), abs(ref.y[3, -1] - steady.z) / abs(steady.z),
                  abs(run.theta[-1] - steady.theta) / abs(steady.theta),
                  abs(ref.y[2, -1] - steady.theta) / abs(steady.theta),
                  abs(py_delta_end - steady.delta) / abs(steady.delta))
    agree = z_gap < 5e-3 and theta_gap < 1e-5 and end_gap < 1e-3
    ratio = t_py / t_cpp
    ok = agree and ratio >= TARGET_RATIO
    print(f"{'1000-s simulation, smc_depth.simulate':44s} {1e3 * t_cpp:12.3f} ms cpu (median of 200): "
          f"{run.steps} steps, {run.rhs_evaluations} rhs calls")
    print(f"{'1000-s simulation, scipy solve_ivp RK45':44s} {1e3 * t_py:12.3f} ms cpu (median of 5): "
          f"{ref.nfev} rhs calls")
    print(f"{'smc_depth vs solve_ivp':44s} {ratio:12.1f} x    (target >= {TARGET_RATIO:.0f} x) "
          f"{'ok' if ratio >= TARGET_RATIO else 'SLOW'}")
    print(f"{'agreement':44s} max |z_cpp - z_scipy| = {z_gap:.2e} ft, max |theta gap| = {theta_gap:.2e} rad; "
          f"both end on the steady state z = {steady.z:.6g} ft within {end_gap:.1e} (relative) "
          f"{'ok' if agree else 'DISAGREE'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
