"""run_scenario and ensemble against `smc_repro run` and `smc_repro ensemble`: the same
result.json numbers, the same report files, the same members.jsonl; scenarios as dicts
validated by the rules of a file."""
import copy
import json
import subprocess

import numpy as np
import pytest

import smc_depth as smc
from conftest import ROOT

STERN = ROOT / "scenarios" / "robustness_stern.yaml"


def without_provenance(result):
    """result.json without how it ran: the provenance (revision, times, speed) and an
    ensemble's `execution` (members computed here, worker threads)."""
    r = copy.deepcopy(result)
    r.pop("provenance", None)
    r.pop("execution", None)
    return r


def test_run_scenario_gives_the_cli_result(cli_report):
    """Table 13 and Figure 28: result.json of run_scenario equals the command line's (every
    number at full precision; only the provenance differs, its timings and times)."""
    for name in ("table13", "figure28"):
        got = smc.run_scenario(ROOT / "scenarios" / f"{name}.yaml")
        assert without_provenance(got) == without_provenance(cli_report(name))


def test_run_scenario_writes_the_cli_report(smc_repro, tmp_path):
    out, cli = tmp_path / "py", tmp_path / "cli"
    scenario = ROOT / "scenarios" / "table14.yaml"
    smc.run_scenario(scenario, out)
    subprocess.run([str(smc_repro), "run", "--scenario", str(scenario), "--out", str(cli), "--no-store"],
                   check=True, cwd=ROOT, capture_output=True)
    assert sorted(p.name for p in out.iterdir()) == sorted(p.name for p in cli.iterdir())
    assert (out / "table.csv").read_text() == (cli / "table.csv").read_text()
    assert without_provenance(json.loads((out / "result.json").read_text())) == \
        without_provenance(json.loads((cli / "result.json").read_text()))
    # A folder the tool does not own is refused, and nothing is written into it.
    foreign = tmp_path / "foreign"
    foreign.mkdir()
    (foreign / "notes.md").write_text("mine")
    with pytest.raises(smc.InputError) as e:
        smc.run_scenario(scenario, foreign)
    assert e.value.key == "out"
    assert [p.name for p in foreign.iterdir()] == ["notes.md"]


def test_a_scenario_as_a_dict_is_the_file(cli_report):
    """The resolved scenario of a report, given back as a dict, runs to the same numbers:
    Figure 28's runs, and Table 13's critical gains and steady states. (Table 13's rounding
    intervals rest on the digits printed in the scenario, here those of Python's shortest
    repr: 0.083 for the file's 0.0830, so they are not compared.)"""
    for name in ("figure28", "table13"):
        cli = cli_report(name)
        got = smc.run_scenario(copy.deepcopy(cli["scenario"]), base_dir=ROOT)
        if name == "figure28":
            assert got["simulations"] == cli["simulations"]
        else:
            for key in ("eta_crit", "rows", "law", "disturbance"):
                assert got["steady_state"][key] == cli["steady_state"][key], key


@pytest.mark.parametrize("edit, key", [
    (lambda s: s.update(unknown_key=1), "unknown_key"),
    (lambda s: s.pop("name"), "name"),
    (lambda s: s.update(kind="no_such_kind"), "kind"),
    (lambda s: s["steady_state"].update(eta_over_eta_crit="many"), "eta_over_eta_crit"),
])
def test_a_bad_dict_raises_naming_the_key(cli_report, edit, key):
    scenario = copy.deepcopy(cli_report("table13")["scenario"])
    assert "steady_state" in scenario
    edit(scenario)
    with pytest.raises(smc.InputError) as e:
        smc.run_scenario(scenario, base_dir=ROOT)
    assert key in e.value.key or key in str(e.value), (e.value.key, str(e.value))
    assert e.value.line is None  # a dict has no lines
    assert isinstance(e.value, ValueError)


def test_a_bad_file_raises_with_its_line(tmp_path):
    (tmp_path / "scenarios").mkdir()
    bad = tmp_path / "scenarios" / "bad.yaml"  # its ../models and ../reference: links to the repository's
    text = (ROOT / "scenarios" / "table13.yaml").read_text()
    bad.write_text(text.replace("kind: steady_state", "kind: steady_state\nnot_a_key: 3", 1))
    (tmp_path / "models").symlink_to(ROOT / "models")
    (tmp_path / "reference").symlink_to(ROOT / "reference")
    with pytest.raises(smc.InputError) as e:
        smc.run_scenario(bad)
    assert e.value.key == "not_a_key" and e.value.line is not None and e.value.file == str(bad)
    with pytest.raises(smc.InputError):
        smc.run_scenario(tmp_path / "missing.yaml")
    with pytest.raises(smc.InputError):
        smc.run_scenario({"name": "x", "kind": "steady_state", "value": float("nan")})


@pytest.fixture(scope="module")
def cli_members(smc_repro, tmp_path_factory):
    """`smc_repro ensemble --members 6 --threads 1` of robustness_stern: members.jsonl and
    result.json."""
    out = tmp_path_factory.mktemp("ensemble") / "robustness_stern"
    subprocess.run([str(smc_repro), "ensemble", "--scenario", str(STERN), "--members", "6", "--threads", "1",
                    "--out", str(out), "--quiet"], check=True, cwd=ROOT, capture_output=True)
    lines = [line for line in (out / "members.jsonl").read_text().split("\n") if line]
    return lines, json.loads((out / "result.json").read_text())


def test_ensemble_members_equal_the_cli_members_jsonl(cli_members):
    """Two threads here, one there: the same members, byte for byte, and the same aggregates."""
    lines, result = cli_members
    e = smc.ensemble(STERN, members=6, threads=2)
    assert e.members_jsonl == lines
    assert without_provenance(e.result) == without_provenance(result)
    assert e.aggregates == result["ensemble"]
    # The arrays are those lines: one row per (member, case, design).
    m = e.members
    cases, designs = e.cases, e.designs
    assert len(cases) == 4 and designs == ["basic", "feedforward", "integral", "LQR"]
    assert len(m["member"]) == 6 * len(cases) * len(designs)
    for i, line in enumerate(lines):
        member = json.loads(line)
        for c, case in enumerate(member["cases"]):
            for d, rec in enumerate(case["designs"]):
                row = (i * len(cases) + c) * len(designs) + d
                assert m["member"][row] == i and m["case"][row] == cases[c] and m["design"][row] == designs[d]
                for k in ("rms_about_command_ft", "rhs_evaluations", "settled", "status"):
                    assert m[k][row] == rec[k]
                eta = rec["eta_crit"]
                assert (np.isnan(m["eta_crit"][row]) if eta is None else m["eta_crit"][row] == eta)
                assert m["factor_trim"][row] == case["factors"]["trim"]
                assert m["factor_A_0_0"][row] == case["factors"]["A"][0][0]


def test_ensemble_members_as_arrays_and_aggregates(cli_members):
    e = smc.ensemble(STERN, members=6, threads=1, as_frame=False)
    assert isinstance(e.members, dict)
    assert e.members["rms_about_command_ft"].dtype == np.float64
    assert e.members["settled"].dtype == bool and e.members["member"].dtype == np.int64
    basic = e.members["design"] == "basic"
    moment10 = e.members["case"] == "moment, 10 %"
    values = e.members["rms_about_command_ft"][basic & moment10]
    stats = e.statistics("rms_about_command_ft", "moment, 10 %", "basic")
    assert stats["n"] == 6 and abs(stats["mean"] - values.mean()) <= 1e-12 * abs(values.mean())
    assert stats["min"] == values.min() and stats["max"] == values.max()
    assert "6 members x 4 cases x 4 designs" in repr(e)
    pd = pytest.importorskip("pandas")
    frame = smc.ensemble(STERN, members=6).members
    assert isinstance(frame, pd.DataFrame) and len(frame) == 96
    assert np.array_equal(frame["rms_about_command_ft"].to_numpy(), e.members["rms_about_command_ft"])


def test_an_ensemble_as_a_dict(cli_members):
    """The resolved scenario as a dict, one case and one design: the members of that case and
    design are those of the full scenario's (a member's plant depends on (seed, member) and
    its case only)."""
    lines, result = cli_members
    scenario = copy.deepcopy(result["scenario"])
    scenario["ensemble"]["cases"] = scenario["ensemble"]["cases"][:1]
    scenario["ensemble"]["designs"] = scenario["ensemble"]["designs"][:1]
    scenario["ensemble"]["claims"] = []
    del scenario["reference"]  # the resolved "" says there is none; a scenario omits the key
    for key in ("seed", "members", "full_size_members"):  # resolved numbers are doubles
        scenario["ensemble"][key] = int(scenario["ensemble"][key])
    e = smc.ensemble(scenario, members=6, base_dir=ROOT)
    assert e.cases == ["moment, 10 %"] and e.designs == ["basic"]
    for i, line in enumerate(lines):
        want = json.loads(line)["cases"][0]["designs"][0]
        assert e.members["rms_about_command_ft"][i] == want["rms_about_command_ft"]


@pytest.mark.parametrize("kwargs, key", [
    ({"members": 0}, "members"), ({"members": -3}, "members"), ({"members": 2.5}, "members"),
    ({"members": True}, "members"), ({"threads": 0}, "threads"), ({"threads": 1000}, "threads"),
])
def test_bad_ensemble_arguments_raise(kwargs, key):
    with pytest.raises(smc.InputError) as e:
        smc.ensemble(STERN, **kwargs)
    assert e.value.key == key


def test_ensemble_of_another_kind_raises():
    with pytest.raises(smc.InputError) as e:
        smc.ensemble(ROOT / "scenarios" / "table13.yaml", members=2)
    assert e.value.key == "kind"


def test_random_bad_dicts_raise_and_never_crash(cli_report):
    """200 random edits of Table 13's scenario (a value replaced by another type, a key
    dropped or added, at any depth): each runs or raises InputError, nothing else."""
    import random
    base = cli_report("table13")["scenario"]
    rng = random.Random(23)
    junk = [None, -1, 0, 1e308, "x", [], {}, [1, "a"], {"k": 1}, True, 2.5, [[1.0, 2.0]]]

    def paths(node, prefix=()):
        yield prefix
        if isinstance(node, dict):
            for k, v in node.items():
                yield from paths(v, prefix + (k,))
        elif isinstance(node, list):
            for i, v in enumerate(node):
                yield from paths(v, prefix + (i,))

    all_paths = [p for p in paths(base) if p and p[0] not in ("model", "reference")]
    raised = 0
    for _ in range(200):
        s = copy.deepcopy(base)
        path = rng.choice(all_paths)
        parent = s
        for k in path[:-1]:
            parent = parent[k]
        action = rng.random()
        if action < 0.6:
            parent[path[-1]] = rng.choice(junk)
        elif action < 0.8 and isinstance(parent, dict):
            del parent[path[-1]]
        elif isinstance(parent, dict):
            parent["extra_" + str(rng.randrange(100))] = rng.choice(junk)
        try:
            smc.run_scenario(s, base_dir=ROOT)
        except smc.InputError as e:
            assert e.key is not None and str(e)
            raised += 1
    assert raised >= 100  # most edits are caught; the rest are valid scenarios
