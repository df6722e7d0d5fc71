#!/usr/bin/env python3
"""Writes tests/fuzz/scenario.dict: every key and choice the scenario loader reads, plus YAML
syntax, as a libFuzzer dictionary. Run it from the repository root when the schema grows."""
import glob
import re

keys = {"include", "T", "F", "M", "R"}
for f in glob.glob("core/scenario/*.cc"):
    s = open(f).read()
    for m in re.finditer(r'\.(?:Double|RequiredDouble|Int|Bool|String|RequiredString|Choice|'
                         r'Vector3|Doubles|Strings|JointMap|Map|MapOr|MapList|Has|FailAt)\("([a-z_]+)"', s):
        keys.add(m.group(1))
    for m in re.finditer(r'\{("[a-z_]+"(?:, "[a-z_]+")+)\}', s):
        keys.update(re.findall(r'"([a-z_]+)"', m.group(1)))
syntax = [": ", "- ", "---", "...", "#", "&a ", "*a", "!!str ", "? ", "{", "}", "[", "]", ", ",
          '"', "'", "|", ">", "\n  ", "null", "true", "1e308", "-1", "0.001", "nan", ".inf"]
out = ["# libFuzzer dictionary for scenario files (tests/fuzz/make_dict.py writes it)"]
out += ['"%s"' % k for k in sorted(keys)]
for t in syntax:
    out.append('"' + t.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\x0a") + '"')
open("tests/fuzz/scenario.dict", "w").write("\n".join(out) + "\n")
