"""The teaching notebooks run top to bottom twice in a row (nbclient, as in a classroom) and the
bring-your-own-learner example learns to crawl: they cannot rot."""
import os
import re
import subprocess
import sys
import time

import pytest

from conftest import BUILD, ROOT

NOTEBOOKS = os.path.join(ROOT, "examples", "notebooks")


def _outputs(nb):
    """Every output of the executed notebook: its cells' and those an Output widget captured
    (nbclient keeps those in the widget state, where a front end would show them)."""
    outs = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])]
    state = nb.metadata.get("widgets", {}).get("application/vnd.jupyter.widget-state+json", {}).get("state", {})
    for w in state.values():
        outs += w.get("state", {}).get("outputs", [])
    return outs


def _execute(path, folder):
    """Runs the notebook at `path` top to bottom in `folder` as a headless kernel does; returns it."""
    import nbformat
    import nbclient
    nb = nbformat.read(path, as_version=4)
    client = nbclient.NotebookClient(nb, timeout=300, kernel_name="python3", resources={"metadata": {"path": str(folder)}})
    # Debian 12's nbclient reads only the widget messages of ipywidgets >= 7; its ipywidgets 6
    # opens widgets in the older form, which nbclient would fail on: those it lets pass, and
    # their outputs stay in the cell, as without a front end.
    standard = client.on_comm_open_jupyter_widget
    client.comm_open_handlers["jupyter.widget"] = lambda msg: standard(msg) if "state" in msg["content"]["data"] else None
    client.execute()
    return nb


@pytest.mark.parametrize("name", sorted(n for n in os.listdir(NOTEBOOKS) if n.endswith(".ipynb")))
def test_notebook_runs_twice_and_writes_only_to_a_temporary_folder(name, tmp_path, monkeypatch):
    for module in ("nbformat", "nbclient", "matplotlib", "ipywidgets") + (("torch",) if "neural" in name else ()):
        pytest.importorskip(module)
    # The kernel inherits this environment: the build's package first, and a TMPDIR of this
    # test's own, where the notebook's temporary folders can be found and are cleaned up.
    monkeypatch.setenv("PYTHONPATH", os.path.join(BUILD, "python") + os.pathsep + os.environ.get("PYTHONPATH", ""))
    tmp = tmp_path / "tmp"
    tmp.mkdir()
    monkeypatch.setenv("TMPDIR", str(tmp))
    work = tmp_path / "work"
    work.mkdir()
    # Twice in the same folder, as a class reruns it: the second run must not meet the first's files.
    for run in (1, 2):
        started = time.monotonic()
        nb = _execute(os.path.join(NOTEBOOKS, name), work)
        seconds = time.monotonic() - started
        outputs = _outputs(nb)
        errors = [o for o in outputs if o.get("output_type") == "error"]
        assert not errors, f"run {run}: " + "; ".join(f"{o['ename']}: {o['evalue']}" for o in errors)
        printed = "".join(o.get("text", "") for o in outputs if o.get("output_type") == "stream")
        assert printed.strip(), f"run {run}: the notebook printed nothing"
        print(f"{name} run {run}: {seconds:.1f} s")
    # Nothing into the folder it ran in: each run writes into a temporary folder of its own,
    # which the second run's outputs name and hold.
    assert list(work.iterdir()) == []
    m = re.search(r"outputs in (\S+)", printed)
    if m:
        made = m.group(1)
        assert os.path.dirname(made) == str(tmp) and os.listdir(made), printed
        assert len(os.listdir(tmp)) == 2, "the two runs shared a folder"
        if "hive" in name:
            assert os.path.exists(os.path.join(made, "hive-run", "summary.json"))
    if "interactive" in name:
        assert "vbar = " in printed, printed
        assert any("image/png" in o.get("data", {}) for o in outputs), "the first draw made no plot"


@pytest.mark.parametrize("example", ["own_learner.py", "vector_learner.py"])
def test_own_learner_reaches_a_positive_speed(example):
    env = dict(os.environ, PYTHONPATH=os.path.join(BUILD, "python"))
    r = subprocess.run([sys.executable, os.path.join(ROOT, "examples", example)], capture_output=True, text=True,
                       env=env, timeout=600)
    assert r.returncode == 0, r.stderr
    m = re.search(r"learned speed (-?[0-9.]+)", r.stdout)
    assert m and float(m.group(1)) > 0, r.stdout
