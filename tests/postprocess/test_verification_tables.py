"""postprocess/verification_tables.py's overview of README.md when only some studies were rerun:
the rows of the studies rerun are made from their summary.json (verdict, wall time, code, command),
the others, and the quick variants' line without a `verify` run, are kept as they were. Exit 1
naming what differs; 0 if nothing."""
import json
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "postprocess"))
import verification_tables  # noqa: E402

PREVIOUS = """
| study | quick (verify) | full run | full wall time | code | command |
| ---: | ---: | ---: | ---: | ---: | ---: |
| poiseuille-convergence | PASS (7 checks), 2 s | PASS (27 checks) | 1 min 12 s | 1111 | `rbc-study run poiseuille-convergence` |
| couette-convergence | PASS (7 checks), 2 s | FAIL (1 of 27 checks) | 1 min 42 s | 2222 | `rbc-study run couette-convergence` |

quick variants: `rbc-study run verify`, code 0000 · machine A; machine B
"""

problems = []
with tempfile.TemporaryDirectory() as results:
    os.makedirs(os.path.join(results, "poiseuille-convergence"))
    summary = {"study": "poiseuille-convergence", "checks": [{"passed": True}, {"passed": False}],
               "provenance": {"wall_time_s": 75.4, "code_version": "3333", "machine": "machine B",
                              "command": "rbc-study run poiseuille-convergence --output x"}}
    with open(os.path.join(results, "poiseuille-convergence", "summary.json"), "w") as f:
        json.dump(summary, f)
    text = verification_tables.overview(results, PREVIOUS)
lines = text.splitlines()
expected = {
    "rerun": "| poiseuille-convergence | PASS (7 checks), 2 s | FAIL (1 of 2 checks) | 1 min 15 s | 3333 | "
             "`rbc-study run poiseuille-convergence --output x` |",
    "kept": "| couette-convergence | PASS (7 checks), 2 s | FAIL (1 of 27 checks) | 1 min 42 s | 2222 | "
            "`rbc-study run couette-convergence` |",
    "quick line": "quick variants: `rbc-study run verify`, code 0000 · machine A; machine B",
}
for what, line in expected.items():
    if line not in lines:
        problems.append(f"{what}: expected\n  {line}\nin\n{text}")
if sum(line.startswith("| ") for line in lines) != 4:
    problems.append(f"expected a header, a rule and two rows:\n{text}")

for p in problems:
    print(p)
sys.exit(1 if problems else 0)
