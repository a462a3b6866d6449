"""`pip install .` into a fresh virtual environment: the package builds with CMake, imports from
anywhere with the project's version, gives the build's numbers, and uninstalls cleanly.

No package index is reachable here, so the environment sees the system's packages (numpy,
setuptools, wheel, pybind11) and pip builds without isolation, as the README says."""
import json
import os
import re
import shutil
import subprocess
import sys

import pytest

import crawlerlab


def tracked_copy(root, dest):
    """The checkout's tracked files as they are in the working tree, so that the build writes
    nothing into the checkout."""
    r = subprocess.run(["git", "-C", root, "ls-files", "-z"], capture_output=True, text=True)
    if r.returncode != 0:
        pytest.skip("pip install test: needs a git checkout to copy")
    for name in filter(None, r.stdout.split("\0")):
        src = os.path.join(root, name)
        if not os.path.isfile(src):
            continue  # a tracked path deleted in the working tree
        os.makedirs(os.path.dirname(os.path.join(dest, name)), exist_ok=True)
        shutil.copy2(src, os.path.join(dest, name))


def test_pip_install_into_a_fresh_venv_then_uninstall(root, tmp_path):
    if shutil.which("cmake") is None:
        pytest.skip("pip install test: needs cmake")
    src, env_dir, elsewhere = tmp_path / "src", tmp_path / "venv", tmp_path / "elsewhere"
    elsewhere.mkdir()
    tracked_copy(root, src)
    r = subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(env_dir)], capture_output=True, text=True)
    if r.returncode != 0:
        pytest.skip("pip install test: python3 -m venv failed (Debian: python3-venv): " + r.stderr[-500:])
    py = str(env_dir / "bin" / "python")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env.update(PIP_NO_INDEX="1", PIP_DISABLE_PIP_VERSION_CHECK="1", CMAKE_BUILD_PARALLEL_LEVEL=str(os.cpu_count() or 2))
    r = subprocess.run([py, "-m", "pip", "install", "--no-build-isolation", str(src)], capture_output=True, text=True,
                       env=env, cwd=elsewhere)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]

    probe = ("import json, crawlerlab; print(json.dumps({'file': crawlerlab.__file__, 'version': crawlerlab.__version__, "
             "'velocity': crawlerlab.simulate('reference-hive', 12)['velocity']}))")
    r = subprocess.run([py, "-c", probe], capture_output=True, text=True, env=env, cwd=elsewhere)
    assert r.returncode == 0, r.stderr
    got = json.loads(r.stdout)
    assert got["file"].startswith(str(env_dir)), got["file"]
    version = re.search(r"project\(\s*CrawlerLab\s+VERSION\s+([0-9.]+)", open(os.path.join(root, "CMakeLists.txt")).read())
    assert got["version"] == version.group(1) == crawlerlab.__version__
    assert got["velocity"] == crawlerlab.simulate("reference-hive", 12)["velocity"]

    r = subprocess.run([py, "-m", "pip", "uninstall", "-y", "crawlerlab"], capture_output=True, text=True, env=env, cwd=elsewhere)
    assert r.returncode == 0, r.stderr
    # Gone from the environment (a crawlerlab of the system's, `cmake --install`, may remain).
    r = subprocess.run([py, "-c", "import crawlerlab; print(crawlerlab.__file__)"], capture_output=True, text=True,
                       env=env, cwd=elsewhere)
    assert r.returncode != 0 or not r.stdout.strip().startswith(str(env_dir)), r.stdout
    assert not list(env_dir.glob("lib/python3*/site-packages/crawlerlab*")), "pip uninstall left files"
