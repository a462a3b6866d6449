"""The teaching notebooks run top to bottom (nbclient, as in a classroom) and the
bring-your-own-learner example learns to crawl: they cannot rot."""
import os
import re
import subprocess
import sys

import pytest

from conftest import BUILD, ROOT

NOTEBOOKS = os.path.join(ROOT, "examples", "notebooks")


@pytest.mark.parametrize("name", sorted(n for n in os.listdir(NOTEBOOKS) if n.endswith(".ipynb")))
def test_notebook_runs(name, tmp_path, monkeypatch):
    nbformat = pytest.importorskip("nbformat")
    nbclient = pytest.importorskip("nbclient")
    # The kernel inherits this environment: the build's package first.
    monkeypatch.setenv("PYTHONPATH", os.path.join(BUILD, "python") + os.pathsep + os.environ.get("PYTHONPATH", ""))
    nb = nbformat.read(os.path.join(NOTEBOOKS, name), as_version=4)
    nbclient.NotebookClient(nb, timeout=300, kernel_name="python3", resources={"metadata": {"path": str(tmp_path)}}).execute()
    outputs = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])]
    assert not [o for o in outputs if o.output_type == "error"]
    assert any(o.output_type == "stream" for o in outputs), "the notebook printed nothing"


def test_own_learner_reaches_a_positive_speed():
    env = dict(os.environ, PYTHONPATH=os.path.join(BUILD, "python"))
    r = subprocess.run([sys.executable, os.path.join(ROOT, "examples", "own_learner.py")], capture_output=True, text=True,
                       env=env, timeout=600)
    assert r.returncode == 0, r.stderr
    m = re.search(r"learned speed (-?[0-9.]+)", r.stdout)
    assert m and float(m.group(1)) > 0, r.stdout
