"""Bad input raises InputError (a ValueError naming file, key, line and what was expected),
a solver without a result raises SolverError, and nothing crashes the interpreter."""
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import smc_depth as smc

STERN = 1


def raises_input(key, fn, *args, **kwargs):
    with pytest.raises(smc.InputError) as info:
        fn(*args, **kwargs)
    e = info.value
    assert isinstance(e, ValueError)
    assert e.key == key, (e.key, key, str(e))
    assert e.expected and e.expected in str(e)
    return e


def test_array_arguments_are_checked(model, printed_law):
    A, B = model.A, model.B[:, [STERN]]
    e = raises_input("A", smc.design_utkin, np.zeros((4, 3)), B, [1, 1, 1, 1])
    assert "square" in e.expected and e.file is None and e.line is None
    raises_input("B", smc.design_utkin, A, np.zeros((3, 1)), [1, 1, 1, 1])
    raises_input("B", smc.design_utkin, A, np.zeros((4, 4)), [1, 1, 1, 1])
    raises_input("Q", smc.design_utkin, A, B, np.eye(3))
    raises_input("Q", smc.design_utkin, A, B, np.diag([1.0, -1, 1, 1]))
    raises_input("Q", smc.design_utkin, A, B, [[1, 2, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    raises_input("Q", smc.design_utkin, A, B)
    raises_input("poles", smc.design_utkin, A, B, poles=[-1, -2])
    bad = A.copy()
    bad[1, 1] = np.nan
    assert "finite" in raises_input("A", smc.design_utkin, bad, B, [1, 1, 1, 1]).expected
    raises_input("A", smc.design_utkin, "A", B, [1, 1, 1, 1])
    raises_input("A", smc.design_utkin, None, B, [1, 1, 1, 1])
    raises_input("A", smc.design_utkin, [[1j, 0], [0, 1]], [[1], [0]], [1, 1])
    raises_input("R", smc.lqr, A, B, [1, 1, 1, 1], [[1, 0], [0, 1]])
    raises_input("S", smc.gains_from_surface, A, B, np.ones((4, 2)))


def test_law_and_run_arguments_are_checked(model, printed_law):
    raises_input("planes", smc.build_law, model, ["rudder"], Q=[1, 1, 1, 1])
    raises_input("planes", smc.build_law, model, "stern", Q=[1, 1, 1, 1])
    raises_input("Q", smc.build_law, model, ["stern"], Q=[1, 1, 1])
    raises_input("source", smc.build_law, model, ["stern"], source="magic", Q=[1, 1, 1, 1])
    raises_input("eta", smc.build_law, model, ["stern"], Q=[1, 1, 1, 1], eta=[1, 2])
    raises_input("S", smc.Law, np.ones((1, 4)), S=np.ones((4, 2)), Ks=[[1.0]])
    raises_input("law", smc.Law, np.ones((1, 4)), S=np.ones((4, 1)), Ks=[[1.0]], phi=[0.0])
    raises_input("eta", printed_law.with_eta, [1.0, 2.0])
    raises_input("mode", smc.steady_state, model, printed_law, 0.0, 0.001, 0.1, "exact")
    raises_input("eta", smc.steady_state, model, printed_law, 0.0, 0.001, -0.1)
    raises_input("F_d", smc.eta_crit, model, printed_law, float("nan"), 0.001)
    two = smc.build_law(model, ["bow", "stern"], Q=[100, 100, 100, 1], eta=[0.05, 0.05], phi=[1, 1])
    raises_input("law", smc.eta_crit, model, two, 0.0, 0.001)
    raises_input("t_end", smc.simulate, model, printed_law, (0, 0.001), -1.0)
    raises_input("rtol", smc.simulate, model, printed_law, (0, 0.001), 10.0, rtol=2.0)
    raises_input("disturbance", smc.simulate, model, printed_law, (0, 0.001, 3), 10.0)
    raises_input("initial_state", smc.simulate, model, printed_law, (0, 0.001), 10.0, initial_state=[0, 0])
    raises_input("depth_commands", smc.simulate, model, printed_law, (0, 0), 10.0, depth_commands=[[0, 1, 2]])
    raises_input("law", smc.simulate, model, printed_law, (0, 0), 10.0, depth_commands=[[5, 0], [1, 2]])
    raises_input("A", model.replace, A=np.eye(3))


def test_model_files_are_read_strictly(tmp_path, root):
    with pytest.raises(smc.InputError) as info:
        smc.load_model(tmp_path / "missing.yaml")
    assert info.value.file.endswith("missing.yaml")
    text = (root / "models" / "suboff_6kt.yaml").read_text()
    bad = tmp_path / "bad.yaml"
    bad.write_text(text.replace("delta_max_rad: 0.4", "delta_max_rad: 0.4\nrudder: 1"))
    e = raises_input("rudder", smc.load_model, bad)
    assert e.file == str(bad) and e.line == text[:text.index("delta_max_rad")].count("\n") + 2


def test_a_solver_failure_raises_solver_error(model):
    """An unstabilisable pair: the Riccati equation has no stabilising solution."""
    A = np.diag([1.0, 2.0])
    B = np.array([[0.0], [0.0]])
    with pytest.raises(smc.SolverError):
        smc.lqr(A, B, [1.0, 1.0], [1.0])


FUZZ = textwrap.dedent("""
    import itertools, random
    import numpy as np
    import smc_depth as smc
    model = smc.load_model()
    law = smc.build_law(model, ["stern"], Q=[100, 100, 100, 1], eta=[0.1], phi=[1.0])
    rng = random.Random(23)
    values = [None, "x", 1, -1.0, 0.0, float("nan"), float("inf"), 1e308, [], [1.0], [[1.0]], (0.0, 0.001),
              np.zeros((4, 4)), np.eye(4), np.ones((4, 1)), np.ones((4, 2)), np.ones((5, 5)), np.ones((2, 3)),
              np.array([1, 2], dtype=np.int8), np.array(["a"]), {"a": 1}, object(), model, law, 1j,
              [[0.0, 1.0], [-1.0, 2.0]], np.full((4, 4), np.nan), [100, 100, 100, 1], ["stern"], ["bow", "stern"]]
    calls = [(smc.design_utkin, 3), (smc.lqr, 4), (smc.gains_from_surface, 3), (smc.build_law, 2),
             (smc.steady_state, 6), (smc.eta_crit, 5), (smc.simulate, 4), (smc.Law, 1), (smc.load_model, 1)]
    outcomes = {}
    for fn, arity in calls:
        for _ in range(400):
            args = [rng.choice(values) for _ in range(arity)]
            if fn in (smc.steady_state, smc.eta_crit, smc.simulate, smc.build_law):
                args[0] = model
                if fn is not smc.build_law:
                    args[1] = rng.choice([law, law, values[rng.randrange(len(values))]])
            if fn is smc.simulate:
                args[3] = rng.choice([1.0, 5.0, -1.0, float("nan"), None])
            try:
                fn(*args)
                kind = "ok"
            except (smc.InputError, smc.SolverError, TypeError) as e:
                kind = type(e).__name__
            outcomes[kind] = outcomes.get(kind, 0) + 1
    print(sorted(outcomes.items()))
""")


def test_random_bad_arguments_never_crash():
    """3600 calls with arguments drawn from a list of wrong types, shapes and values: each
    returns or raises InputError, SolverError or TypeError (pybind11's for a wrong type);
    the process never aborts."""
    out = subprocess.run([sys.executable, "-c", FUZZ], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, (out.returncode, out.stderr[-2000:])
    assert "InputError" in out.stdout
