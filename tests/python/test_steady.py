"""steady_state and eta_crit against the command line's Tables 13-14 (every mode, every row)."""
import math

import pytest

import smc_depth as smc
from conftest import close

TABLES = {"table13": (0.0, 0.001), "table14": (0.05, 0.0)}  # (F_d, M_d) of each scenario


def number(v):
    return float(v) if isinstance(v, str) else (math.nan if v is None else v)


@pytest.mark.parametrize("table", sorted(TABLES))
def test_eta_crit_equals_the_cli_to_1e12(model, printed_law, cli_report, table):
    F_d, M_d = TABLES[table]
    cli = cli_report(table)["steady_state"]
    assert cli["disturbance"] == {"F_d": F_d, "M_d": M_d}
    for mode in ("as_printed", "consistent", "linear"):
        value = smc.eta_crit(model, printed_law, F_d, M_d, mode)
        assert close(value, cli["eta_crit"][mode]), (mode, value, cli["eta_crit"][mode])


@pytest.mark.parametrize("table", sorted(TABLES))
def test_steady_states_equal_the_cli(model, printed_law, cli_report, table):
    F_d, M_d = TABLES[table]
    rows = cli_report(table)["steady_state"]["rows"]
    assert len(rows) == 15  # five ratios, three modes
    for row in rows:
        s = smc.steady_state(model, printed_law, F_d, M_d, row["eta"], row["mode"], sign_sigma=-1)
        assert s.ok == row["ok"] and s.mode == row["mode"]
        got = [s.w, s.q, math.degrees(s.theta), s.z, s.delta, s.zdot]
        want = [number(row[k]) for k in ("w_ss", "q_ss", "theta_ss_deg", "z_ss", "delta_ss", "zdot_ss")]
        assert close(got, want), (row["mode"], row["eta_over_eta_crit"], got, want)
        assert s.drifting == math.isinf(number(row["z_ss"]))
        if row["sigma"] is not None:
            assert close(s.sigma, number(row["sigma"]))


def test_table14_critical_gain_near_the_printed_value(model, printed_law):
    """Table 14 prints eta_crit = 0.0466; the as-printed mode gives 0.0478 (README: the
    rounding of the printed coefficients)."""
    value = smc.eta_crit(model, printed_law, 0.05, 0.0, "as_printed")
    assert abs(value / 0.0466 - 1) < 0.03


def test_steady_state_prints_readably(model, printed_law):
    s = smc.steady_state(model, printed_law, 0.0, 0.001, 0.134, "consistent")
    assert repr(s).startswith("SteadyState(mode='consistent', eta=0.134, settled, w=")
