"""scripts/check_readme_examples.py fails what should fail: a C example that does not compile, a
Python one whose output does not match its expect comment, one that exits non-zero; it skips a
no-run block and passes good ones."""
import subprocess
import sys
from pathlib import Path

from react_c import _native as N

from conftest import REPO

GOOD_C = '#include <stdio.h>\n#include "react_c.h"\nint main(void) { printf("%s\\n", rc_phase_name(RC_PHASE_FALLEN)); return 0; }\n'


def run_checker(md: Path):
    build = Path(N.library_path).resolve().parent
    return subprocess.run([sys.executable, str(REPO / "scripts" / "check_readme_examples.py"), "--build", str(build), str(md)],
                          capture_output=True, text=True)


def test_good_examples_pass_and_no_run_is_skipped(tmp_path):
    md = tmp_path / "good.md"
    md.write_text("```c\n" + GOOD_C + "```\n<!-- expect: ^FALLEN$ -->\n\n"
                  "```python\nimport react_c as rc\nprint(rc.Phase(1))\n```\n<!-- expect: REACTING -->\n\n"
                  "<!-- no-run: a fragment -->\n```python\nthis is not python\n```\n\n```sh\nexit 1\n```\n")
    out = run_checker(md)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "readme examples: 2 passed, 0 failed" in out.stdout
    assert "skipped: " in out.stdout


def test_bad_examples_fail(tmp_path):
    md = tmp_path / "bad.md"
    md.write_text("```c\nint main(void) { return undefined_thing; }\n```\n\n"
                  "```python\nprint('KINEMATIC after 0 step(s)')\n```\n<!-- expect: after [1-9] step -->\n\n"
                  "```python\nraise SystemExit(3)\n```\n\n"
                  "```c\n" + GOOD_C + "```\n")
    out = run_checker(md)
    assert out.returncode == 1
    assert "readme examples: 1 passed, 3 failed" in out.stdout, out.stdout
    assert "does not compile" in out.stdout and "does not match" in out.stdout and "exits 3" in out.stdout
