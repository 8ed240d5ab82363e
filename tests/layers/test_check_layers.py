#!/usr/bin/env python3
"""The layer check can fail: on scratch trees with the project's own module graph, a reversed include
(physics -> config), an include that skips a layer (exec -> a physics module), file I/O in physics and
an unlisted module directory are each reported with exit 1; a tree that obeys the graph passes."""
import pathlib
import shutil
import subprocess
import sys
import tempfile

root = pathlib.Path(__file__).resolve().parents[2]
script = root / "tools" / "check_layers.py"


def run(files):
    with tempfile.TemporaryDirectory() as d:
        t = pathlib.Path(d)
        (t / "cmake").mkdir()
        shutil.copy(root / "cmake" / "module_graph.txt", t / "cmake")
        for rel, text in files.items():
            p = t / rel
            p.parent.mkdir(parents=True, exist_ok=True)
            p.write_text(text)
        r = subprocess.run([sys.executable, str(script), "--root", str(t)], capture_output=True, text=True)
        return r.returncode, r.stdout


ok_tree = {
    "src/aero/a.cpp": '#include "rotorsim/aero/a.hpp"\n#include "rotorsim/math/units.hpp"\n#include "rotorsim/core/errors.hpp"\n',
    "src/config/c.cpp": '#include "rotorsim/aero/a.hpp"\n#include <yaml-cpp/yaml.h>\n#include <fstream>\n',
    "src/exec/e.cpp": '#include "rotorsim/config/c.hpp"\n#include <chrono>\n',
}
cases = {
    "obeys the graph": ({}, 0, None),
    "reversed include aero -> config": ({"src/aero/b.cpp": '#include "rotorsim/config/config_node.hpp"\n'}, 1,
                                        "module 'aero' includes 'rotorsim/config/config_node.hpp'"),
    "reversed include in a header": ({"include/rotorsim/panel/p.hpp": '#include "rotorsim/exec/frame_model.hpp"\n'}, 1,
                                     "module 'panel' includes 'rotorsim/exec/frame_model.hpp'"),
    "exec skips config into physics": ({"src/exec/f.cpp": '#include "rotorsim/aero/lb_batch.hpp"\n'}, 1,
                                       "module 'exec' includes 'rotorsim/aero/lb_batch.hpp'"),
    "blade -> aero (siblings)": ({"src/blade/b.cpp": '#include "rotorsim/aero/lb_batch.hpp"\n'}, 1,
                                 "module 'blade' includes"),
    "file I/O in physics": ({"src/inflow/i.cpp": '#include <fstream>\n'}, 1, "physics module 'inflow' includes <fstream>"),
    "relative path around the layers": ({"src/panel/q.cpp": '#include "../config/x.hpp"\n'}, 1, "relative path"),
    "module not in the graph": ({"src/gui/g.cpp": "\n"}, 1, "module 'gui' is not in the module graph"),
}
failures = 0
for name, (extra, want_rc, want_text) in cases.items():
    rc, out = run({**ok_tree, **extra})
    good = rc == want_rc and (want_text is None or want_text in out)
    print(f"{'ok  ' if good else 'FAIL'} {name}: exit {rc} (expected {want_rc})"
          + (f", message {'found' if want_text in out else 'missing'}: {want_text!r}" if want_text else ""))
    if not good:
        print(out)
        failures += 1
print(f"{len(cases) - failures} passed, {failures} failed")
sys.exit(1 if failures else 0)
