#!/usr/bin/env python3
"""Regenerates the seed corpus fuzz/corpus/{scenario,model}/ from the repository:
the shipped scenarios and model, every scenario-error case of the test suite (the
from/to replacements of tests/scenario/*_test.cc applied to their scenario), and the
hostile inputs of the strict-YAML and command-line tests. Files under fuzz/corpus/*/crash-*
(inputs that crashed the fuzzer once, kept after the fix) are left as they are.
Run from the repository root: python3 fuzz/make_seed_corpus.py"""
import glob
import hashlib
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


def save(kind, name, text):
    d = os.path.join(ROOT, "fuzz", "corpus", kind)
    os.makedirs(d, exist_ok=True)
    digest = hashlib.sha1(text.encode()).hexdigest()[:10]
    with open(os.path.join(d, f"{name}-{digest}.yaml"), "w", encoding="utf-8") as f:
        f.write(text)


def variant(base, frm, to):
    text = read(f"scenarios/{base}")
    return text.replace(frm, to, 1) if frm in text else None


def main():
    for kind in ("scenario", "model"):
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


if __name__ == "__main__":
    main()
