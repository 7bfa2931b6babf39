"""design_utkin, lqr, gains_from_surface and build_law against the command line's numbers
(reports of control_laws and figure28) and the eigenvalues printed in the chapter."""
import numpy as np
import pytest

import smc_depth as smc
from conftest import close

STERN = 1


def augmented(model):
    """[w, q, theta, z, zI] with zI' = z (Eq. 194, 200)."""
    A = np.zeros((5, 5))
    A[:4, :4] = model.A
    A[4, 3] = 1.0
    B = np.zeros((5, 2))
    B[:4] = model.B
    return A, B


def cli_design(cli_report, name):
    return next(d for d in cli_report("control_laws")["designs"] if d["name"] == name)


def assert_same_design(design, cli):
    assert close(design.S.T, cli["S"]), (design.S.T, cli["S"])
    assert close(design.K, cli["K"])
    assert close(design.Ks, cli["Ks"])
    ev = np.array([[e.real, e.imag] for e in design.eigenvalues])
    assert close(ev, cli["eigenvalues"])


def test_utkin_stern_planes_equal_the_cli_to_1e12(model, cli_report):
    """Eq. 186-187: stern planes alone, Q = diag(100, 100, 100, 1), through the QR transform."""
    d = smc.design_utkin(model.A, model.B[:, [STERN]], np.diag([100.0, 100, 100, 1]))
    assert d.used_qr_transform and d.method == "utkin_lqr"
    assert_same_design(d, cli_design(cli_report, "simo_basic"))
    # The weights as a vector are the same design.
    d2 = smc.design_utkin(model.A, model.B[:, [STERN]], [100, 100, 100, 1])
    assert np.array_equal(d.S, d2.S) and np.array_equal(d.K, d2.K)


def test_utkin_integral_and_two_plane_designs_equal_the_cli(model, cli_report):
    A5, B5 = augmented(model)
    assert_same_design(smc.design_utkin(A5, B5[:, [STERN]], np.diag([100.0, 100, 100, 1, 0.01])),
                       cli_design(cli_report, "simo_integral"))
    assert_same_design(smc.design_utkin(model.A, model.B, np.diag([100.0, 100, 100, 1])),
                       cli_design(cli_report, "mimo_basic"))
    assert_same_design(smc.design_utkin(A5, B5, np.diag([100.0, 100, 100, 1, 0.001])),
                       cli_design(cli_report, "mimo_integral_initial"))
    # build_law, the scenarios' law builder, designs the same on the model.
    law = smc.build_law(model, ["bow", "stern"], Q=[100, 100, 100, 1, 0.001], integral=True,
                        eta=[0.05, 0.05], phi=[1, 1])
    assert_same_design(law.design, cli_design(cli_report, "mimo_integral_initial"))
    assert law.states == 5 and law.controls == 2 and law.planes == ("bow", "stern")


def test_design_eigenvalues_are_those_printed_in_the_chapter(model):
    """Table 15's initial design (ss3_head, from Eq. 215-217's Q) prints its sliding-surface
    eigenvalues -0.8725 +- 0.5063i; Table 17's initial integral design -0.8722 +- 0.5063i and
    -0.0316 (reference/thesis_tables.yaml). The design reproduces them to the printed digits."""
    d = smc.design_utkin(model.A, model.B, [100, 100, 100, 1])
    assert np.allclose(np.round(d.eigenvalues, 4), [-0.8725 + 0.5063j, -0.8725 - 0.5063j], atol=0)
    A5, B5 = augmented(model)
    d5 = smc.design_utkin(A5, B5, [100, 100, 100, 1, 0.001])
    assert np.allclose(np.round(d5.eigenvalues, 4), [-0.8722 + 0.5063j, -0.8722 - 0.5063j, -0.0316], atol=0)


def test_placement_puts_the_eigenvalues_where_asked(model):
    poles = [-0.2, -0.1 + 0.05j, -0.1 - 0.05j]
    d = smc.design_utkin(model.A, model.B[:, [STERN]], poles=poles)
    assert d.method == "utkin_placement"
    assert np.allclose(sorted(d.eigenvalues, key=lambda e: (e.real, -e.imag)),
                       sorted(poles, key=lambda e: (e.real, -e.imag)), atol=1e-9)


def test_printed_surface_gains_equal_the_cli(model, cli_report, printed_law):
    """Eq. 186-187 as printed: Ks = -(S^T B)^-1 from the printed S (figure28's law)."""
    law = cli_report("figure28")["simulation_setup"]["law"]
    assert close(printed_law.Ks[0, 0], law["Ks"])
    assert close(printed_law.K[0], law["K"]) and close(printed_law.S[:, 0], law["S"])
    g = smc.gains_from_surface(model.A, model.B[:, [STERN]], np.array([law["S"]]).T)
    assert close(g.Ks[0, 0], law["Ks"])
    assert g.invariance_residual < 1e-12


def test_lqr_solves_the_riccati_equation(model):
    """The LQR baseline (SLICOT SB02MD) against the algebraic Riccati equation itself: the
    residual of A^T X + X A - X B R^-1 B^T X + Q with X recovered from K = -R^-1 B^T X, and
    SciPy's solver."""
    scipy_linalg = pytest.importorskip("scipy.linalg")
    A, B = model.A, model.B[:, [STERN]]
    Q, R = np.diag([100.0, 100, 100, 1]), np.array([[10.0]])
    d = smc.lqr(A, B, Q, R)
    X = scipy_linalg.solve_continuous_are(A, B, Q, R)
    K_scipy = -np.linalg.solve(R, B.T @ X)
    assert np.allclose(d.K, K_scipy, rtol=1e-8, atol=0)
    assert np.all(d.eigenvalues.real < 0)
    assert np.allclose(np.sort_complex(d.eigenvalues), np.sort_complex(np.linalg.eigvals(A + B @ d.K)), rtol=1e-9)
    assert d.S.size == 0 and d.Ks.size == 0
    law = d.law(planes=["stern"])
    assert law.family == "state_feedback"
    # The law builder's LQR (the ensembles' state-feedback designs) is the same computation.
    built = smc.build_law(model, ["stern"], source="lqr", Q=[100, 100, 100, 1], R=[10.0])
    assert np.array_equal(built.K, d.K)


def test_designs_print_readably(model):
    d = smc.design_utkin(model.A, model.B[:, [STERN]], [100, 100, 100, 1])
    text = repr(d)
    assert text.startswith("Design(method='utkin_lqr'") and "eigenvalues=[-0.1313" in text
    law = d.law(eta=0.1, phi=1.0)
    assert "Law(sliding_mode, planes=[stern]" in repr(law) and "eta=[0.1]" in repr(law)
    assert "Model('suboff_6kt', u=10.1269 ft/s" in repr(model)


def test_model_arrays_are_the_files(model):
    assert model.A.dtype == np.float64 and model.A.shape == (4, 4) and model.B.shape == (4, 2)
    assert model.u == -model.A[3, 2] == 10.1269           # Eq. 185: A[3][2] = -u
    assert model.delta_max == 0.4                         # Eq. 188
    F_d, M_d = model.disturbance_from_loads(43e3, 220.4e3)  # Table 14's caption: F_d = 0.05
    assert abs(F_d - 0.05) < 2e-3 and abs(M_d) < 1e-4
    other = model.replace(A=model.A * 1.1)
    assert np.allclose(other.A, model.A * 1.1) and np.array_equal(other.B, model.B)
