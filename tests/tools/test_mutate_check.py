#!/usr/bin/env python3
"""tools/mutate --check fails, naming the mutation, when its old text is no longer in its file (a scratch mutation
directory through ROTORSIM_MUTATION_DIR), and passes on the same file with an old text that is there once."""
import json
import os
import subprocess
import sys
import tempfile

root = sys.argv[1]
tool = os.path.join(root, "tools", "mutate")


def check(old):
    with tempfile.TemporaryDirectory() as d:
        with open(os.path.join(d, "scratch.json"), "w", encoding="utf-8") as f:
            json.dump({"module": "scratch", "test_regex": "^none$", "exclude_regex": "", "mutations": [
                {"id": "scratch.one", "file": "src/analysis/oscillation_derivatives.cpp", "old": old, "new": old + " ",
                 "why": "a test of the check", "caught_by": "none"}]}, f)
        env = dict(os.environ, ROTORSIM_MUTATION_DIR=d)
        r = subprocess.run([sys.executable, tool, "--check"], env=env, capture_output=True, text=True)
        return r.returncode, r.stdout + r.stderr


present = "  return {c.row(1).transpose(), c.row(2).transpose(), c.row(0).transpose()};"
code, out = check(present)
print(f"a mutation that applies: exit {code}: {out.strip()}")
ok = code == 0 and "1 of 1 mutation(s) apply" in out
code, out = check(present + " // no such line")
print(f"a stale mutation: exit {code}: {out.strip()}")
ok = ok and code == 1 and "STALE" in out and "scratch.one" in out
sys.exit(0 if ok else 1)
