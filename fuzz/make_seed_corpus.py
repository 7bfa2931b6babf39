#!/usr/bin/env python3
"""Regenerates the seed corpus fuzz/corpus/{scenario,model,shard,checkpoint,result_json}/ from
the repository:
the shipped scenarios and model, every scenario-error case of the test suite (the
from/to replacements of tests/scenario/*_test.cc applied to their scenario), and the
hostile inputs of the strict-YAML and command-line tests; members files (shards and
checkpoints) of the harnesses' 2-case, 2-design, 4-member run (fuzz_targets.cc CorpusHeader),
valid ones and every hostile case (README.md, exit status); result.json files of the shipped reports,
alone and paired (split by a 0xff byte) with an edited copy, and hostile ones. Files under
fuzz/corpus/*/crash-*
(inputs that crashed the fuzzer once, kept after the fix) are left as they are.
Run from the repository root: python3 fuzz/make_seed_corpus.py"""
import glob
import hashlib
import json
import os
import re

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LIT = re.compile(r'"((?:[^"\\]|\\.)*)"')


def read(path):
    with open(os.path.join(ROOT, path), encoding="utf-8") as f:
        return f.read()


def cxx(s):  # a C++ string literal body -> text
    return s.encode().decode("unicode_escape")


def literals(text):
    return [cxx(m) for m in LIT.findall(text)]


def save(kind, name, text, ext=".yaml"):
    d = os.path.join(ROOT, "fuzz", "corpus", kind)
    os.makedirs(d, exist_ok=True)
    data = text if isinstance(text, bytes) else text.encode("utf-8", "surrogateescape")
    digest = hashlib.sha1(data).hexdigest()[:10]
    with open(os.path.join(d, f"{name}-{digest}{ext}"), "wb") as f:
        f.write(data)


# ---- members files (pipeline/ensemble/shards.h, version 2) ----------------------------
MASK = (1 << 64) - 1


def splitmix64(x):
    x = (x + 0x9E3779B97F4A7C15) & MASK
    x = ((x ^ (x >> 30)) * 0xBF58476D1CE4E5B9) & MASK
    x = ((x ^ (x >> 27)) * 0x94D049BB133111EB) & MASK
    return x ^ (x >> 31)


def fingerprint(text):  # ensemble::Fingerprint
    h = 0
    for c in text.encode():
        h = splitmix64(h ^ c)
    return "%016x" % h


def dump(obj):  # nlohmann's dump: sorted keys, no spaces
    return json.dumps(obj, sort_keys=True, separators=(",", ":"), ensure_ascii=False)


def header(members=4, shard=0, shards=1, cases=2, designs=2, fp=None, seed=1):
    return {"cases": cases, "designs": designs, "ensemble_members_file": 2,
            "fingerprint": fp or fingerprint("fuzz"), "members": members, "scenario": "fuzz",
            "seed": seed, "shard": shard, "shards": shards}


def record(i, status="ok"):
    r = {"status": status, "diverged": False, "broached": False, "settled": True,
         "eta_crit": 0.0625, "rhs_evaluations": 100 + i}
    for k, v in [("rms_about_command_ft", 0.5 + i), ("rms_about_mean_ft", 0.25), ("mean_error_ft", -0.125),
                 ("max_abs_error_ft", 1.5), ("within_fraction", 0.75), ("saturation_fraction", 0.0),
                 ("rms_plane_rate_rad_s", 0.015625), ("max_abs_pitch_rad", 0.03125), ("time_to_reach_s", "inf"),
                 ("overshoot_ft", None), ("steady_error_ft", 0.0), ("min_depth_ft", "-inf")]:
        r[k] = v
    return r


def member(i, cases=2, designs=2, status="ok"):
    factors = {"A": [[1.0, 1.0, 1.0, 1.0], [1.0, 1.0, 1.0, 1.0]], "B": [[1.0, 1.0], [1.0, 1.0]], "trim": 0.0}
    return {"member": i, "cases": [{"factors": factors, "designs": [record(i, status) for _ in range(designs)]}
                                   for _ in range(cases)]}


def member_line(m, fp=None):
    text = dump(m)
    m = dict(m)
    m["check"] = fingerprint((fp or fingerprint("fuzz")) + "\n" + text)
    return dump(m)


def members_file(lines, hdr=None):
    return dump(hdr or header()) + "\n" + "".join(l + "\n" for l in lines)


def members_corpus():
    good = [member_line(member(i)) for i in range(4)]
    other_fp = fingerprint("fuzz, seed 2")
    cases = {
        "valid": members_file(good),
        "valid_unordered": members_file([good[2], good[0], good[3], good[1]]),
        "valid_failed": members_file(good[:2] + [member_line(member(2, status="max steps exceeded"))]),
        "torn": members_file(good[:3])[:-1] + good[3][:40],
        "header_only": members_file([]),
        "members_zero": members_file([], header(members=0)),
        "shard_past_end": members_file([], header(shard=2, shards=2)),
        "version_1": members_file(good).replace('"ensemble_members_file":2', '"ensemble_members_file":1', 1),
        "empty_cases": members_file([member_line(member(0, cases=0))]),
        "empty_designs": members_file([member_line(member(0, designs=0))]),
        "more_cases": members_file([member_line(member(0, cases=3))]),
        "other_run_line": members_file([good[0], member_line(member(1), other_fp)]),
        "no_check": members_file([dump(member(0))]),
        "outside_range": members_file([member_line(member(7))]),
        "duplicate": members_file([good[0], good[0]]),
        "deep": members_file([]) + "[" * 50000 + "\n",
        "huge_number": members_file([member_line(member(0)).replace("0.5", "1e999999", 1)]),
        "empty": "",
        "binary": "\x00\x01\x02\n\xff\xfe",
    }
    for kind in ("shard", "checkpoint"):
        for name, text in cases.items():
            save(kind, name, text, ".jsonl")


def result_json_corpus():
    for path in sorted(glob.glob(os.path.join(ROOT, "reports", "*", "result.json"))):
        text = read(os.path.relpath(path, ROOT))
        if len(text) > 12000:
            continue
        name = os.path.basename(os.path.dirname(path))
        save("result_json", "shipped_" + name, text, ".json")
        edited = re.sub(r"(\d\.\d{3})\d", r"\g<1>9", text, count=3)
        save("result_json", "pair_" + name, text.encode() + b"\xff" + edited.encode(), ".json")
    for name, text in {
        "deep": "[" * 50000 + "]" * 50000,
        "deep_object": '{"a":' * 20000 + "1" + "}" * 20000,
        "huge_number": '{"scenario": {"kind": "simulation"}, "x": 1e999999}',
        "nul": '{"a": "x\u0000y", "b": 1}\x00',
        "not_json": "\x00" * 64,
        "execution": '{"execution": {"workers": 1, "members_computed_here": 3}, "x": 1}\xff'
                     '{"execution": {"workers": 5, "members_computed_here": 0}, "x": 1}',
    }.items():
        save("result_json", "hostile_" + name, text.encode("latin-1") if isinstance(text, str) else text, ".json")


def variant(base, frm, to):
    text = read(f"scenarios/{base}")
    return text.replace(frm, to, 1) if frm in text else None


def main():
    for kind in ("scenario", "model", "shard", "checkpoint", "result_json"):
        for f in glob.glob(os.path.join(ROOT, "fuzz", "corpus", kind, "*")):
            if not os.path.basename(f).startswith("crash-"):
                os.remove(f)
    for path in sorted(glob.glob(os.path.join(ROOT, "scenarios", "*.yaml"))):
        save("scenario", "shipped_" + os.path.basename(path)[:-5], read(path))
    model = read("models/suboff_6kt.yaml")
    save("model", "shipped", model)
    # tests/scenario/scenario_errors_test.cc: Case{name, from, to, key, expected, line} on table13.
    for m in re.finditer(r"Case\{(.*?)\}\s*[,)]", read("tests/scenario/scenario_errors_test.cc"), re.S):
        lit = literals(m.group(1))
        if len(lit) >= 3:
            v = variant("table13.yaml", lit[1], lit[2])
            if v: save("scenario", "errors_" + lit[0], v)
    # tests/scenario/simulation_spec_test.cc: Case{name, file, from, to, key, expected}.
    for m in re.finditer(r"Case\{(.*?)\}\s*[,)]", read("tests/scenario/simulation_spec_test.cc"), re.S):
        lit = literals(m.group(1))
        if len(lit) >= 4 and lit[1].endswith(".yaml"):
            v = variant(lit[1], lit[2], lit[3])
            if v: save("scenario", "simulation_" + lit[0], v)
    # tests/scenario/periscope_scenario_errors_test.cc: Variant(base, name, from, to).
    for m in re.finditer(r"Variant\((\"[^;]*?)\);", read("tests/scenario/periscope_scenario_errors_test.cc"), re.S):
        lit = literals(m.group(1))
        if len(lit) >= 4:
            v = variant(lit[0] + ".yaml", lit[2], lit[3])
            if v: save("scenario", "periscope_" + lit[1], v)
    # tests/cli/*_test.cc: Variant(dir, file, base, from, to) (literal arguments only).
    for path in sorted(glob.glob(os.path.join(ROOT, "tests", "cli", "*_test.cc"))):
        for m in re.finditer(r'Variant\(\s*\w+((?:\s*,\s*"(?:[^"\\]|\\.)*")+)\s*\)', read(path)):
            lit = literals(m.group(1))
            if len(lit) == 4:
                v = variant(lit[1] + ".yaml", lit[2], lit[3])
                if v: save("scenario", "cli_" + lit[0], v)
    # The strict-YAML and command-line cases (tests/common, tests/cli).
    t13 = read("scenarios/table13.yaml")
    hostile = {
        "dup_top": t13 + "name: again\n",
        "dup_nested": t13.replace("  delta_max_rad: 0.4", "  delta_max_rad: 0.4\n  delta_max_rad: 0.5"),
        "quoted_number": t13.replace("M_d: 0.001}", "M_d: \"0.001\"}"),
        "hex_float": t13.replace("M_d: 0.001}", "M_d: 0x1p-10}"),
        "out_of_range": t13.replace("M_d: 0.001}", "M_d: 1e309}"),
        "deep": t13 + "extra: " + "[" * 40 + "]" * 40 + "\n",
        "very_deep": "x: " + "[" * 5000 + "\n",
        "alias_bomb": "a: &a [x, x, x, x, x, x, x, x]\nb: &b [*a, *a, *a, *a, *a, *a, *a, *a]\n"
                      "c: &c [*b, *b, *b, *b, *b, *b, *b, *b]\nd: &d [*c, *c, *c, *c, *c, *c, *c, *c]\n"
                      "e: [*d, *d, *d, *d, *d, *d, *d, *d]\n",
        "name_dotdot": t13.replace("name: table13", "name: \"..\""),
        "name_parent": t13.replace("name: table13", "name: ../x"),
        "name_absolute": t13.replace("name: table13", "name: /tmp/x"),
        "model_folder": t13.replace("models/suboff_6kt.yaml", "models"),
        "model_missing": t13.replace("models/suboff_6kt.yaml", "models/absent.yaml"),
        "empty": "",
        "scalar_root": "42\n",
        "list_root": "- 1\n- 2\n",
        "binary": "\x00\x01\x02name: x\n",
    }
    # Hostile inputs (README.md, exit status): references that come back (cycles), a second document, misspelt or unknown keys.
    t16 = read("scenarios/table16.yaml")
    hostile["cycle_sea_from"] = t16.replace("sea_from: table15.yaml", "sea_from: fuzz_input.yaml", 1)
    hostile["cycle_diagram_of"] = read("scenarios/figure27.yaml").replace("of: figure28.yaml", "of: fuzz_input.yaml", 1)
    hostile["cycle_sources"] = read("scenarios/figure37.yaml").replace("sources: [table15.yaml]",
                                                                        "sources: [fuzz_input.yaml]", 1)
    hostile["cycle_summary_from"] = read("scenarios/robustness_periscope.yaml").replace(
        "summary_from: table18.yaml", "summary_from: fuzz_input.yaml", 1)
    hostile["second_document"] = t13 + "---\nname: second\n"
    hostile["misspelt_tolerance"] = t13.replace("w_ss: 3,", "wss: 0.0001,", 1)
    hostile["seed_past_2_53"] = read("scenarios/robustness_stern.yaml").replace(
        "seed: 20261214", "seed: 18446744073709551615", 1)
    hostile["seed_past_2_64"] = read("scenarios/robustness_stern.yaml").replace(
        "seed: 20261214", "seed: 18446744073709551616", 1)
    hostile["name_index_md"] = t13.replace("name: table13", "name: index.md", 1)
    hostile["escape_sequence"] = t13.replace("name: table13", "name: \"\x1b[31mred\x1b[0m\"", 1)
    f28 = read("scenarios/figure28.yaml")
    hostile["tiny_sample_step"] = re.sub(r"sample_dt_s: .*", "sample_dt_s: 1e-9", f28, count=1)
    hostile["huge_duration"] = re.sub(r"duration_s: .*", "duration_s: 1e7", f28, count=1)
    rs = read("scenarios/robustness_stern.yaml")
    hostile["ensemble_members"] = rs.replace("full_size_members: 10000", "full_size_members: 10000000").replace(
        "  members: 200 ", "  members: 10000000 ")
    for name, text in hostile.items():
        save("scenario", "hostile_" + name, text)
    for name, (frm, to) in {
        "quoted": ("speed_ft_s: ", "speed_ft_s: \"1\" #"),
        "dup": ("speed_ft_s: ", "speed_ft_s: 1\nspeed_ft_s: "),
    }.items():
        if frm in model:
            save("model", "hostile_" + name, model.replace(frm, to, 1))
    for name, text in {"empty": "", "deep": "A: " + "[" * 64 + "]" * 64 + "\n",
                       "scalar_root": "x\n"}.items():
        save("model", "hostile_" + name, text)


    members_corpus()
    result_json_corpus()


if __name__ == "__main__":
    main()
