"""The README's Python example runs as written (its shell line sets PYTHONPATH=build/python; here
the package under test is already on the path)."""

import os
import re
import subprocess
import sys

from conftest import ROOT


def readme_example():
    text = open(os.path.join(ROOT, "README.md")).read()
    section = text.split("\n## Python\n", 1)[1].split("\n## ", 1)[0]
    match = re.search(r"```sh\nPYTHONPATH=build/python /usr/bin/python3 - <<'EOF'\n(.*?)\nEOF\n```", section, re.S)
    assert match, "README: no Python example in the Python section"
    return match.group(1)


def test_the_readme_python_example_runs():
    import recoverdyn
    env = dict(os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(os.path.abspath(recoverdyn.__file__))))
    done = subprocess.run([sys.executable, "-c", readme_example()], cwd=ROOT, env=env, stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert lines[0].split()[0].isdigit() and lines[1].startswith("recoverable")
    assert lines[-1].startswith("completed ")
