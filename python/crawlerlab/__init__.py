"""CrawlerLab from Python: the C++ engine, learners and renderer of the crawler of
"Learning to crawl: benefits and limits of centralized vs distributed control".

    >>> import crawlerlab
    >>> crawlerlab.simulate("reference-hive", 12)["velocity"]   # the CLI's number
    0.0157906744...

Crawler and CrawlerBatch step the engine; Policy plays a built-in policy, a policy file or a
train run folder; simulate() and train() are `crawlerlab simulate` and `crawlerlab train`;
render_frame(), kymograph(), strip() and write_video() draw through OSMesa as the CLI does.
crawlerlab.envs has the environments: CrawlerEnv (a gymnasium.Env), CrawlerVectorEnv (a
gymnasium.vector.VectorEnv stepped in C++) and CrawlerParallelEnv (a pettingzoo.ParallelEnv),
with stand-ins of those types where the packages are not installed; with gymnasium,
gymnasium.make("crawlerlab/Crawler-v0") and gymnasium.make_vec(..., vectorization_mode=
"vector_entry_point") make them.
"""
import json
import os
import shutil
import tempfile

from ._crawlerlab import (  # noqa: F401  (the public names)
    Crawler,
    CrawlerBatch,
    NumericalInstability,
    Policy,
    fixed_policies,
    has_render,
    simulate,
)
from . import _api, _crawlerlab

__version__ = _crawlerlab.__version__

# gymnasium.make("crawlerlab/Crawler-v0") and make_vec work once crawlerlab is imported (where
# gymnasium is installed; nothing happens without it).
_api.register_envs()

if has_render:
    from ._crawlerlab import kymograph, png_bytes, render_frame, strip, write_video  # noqa: F401

__all__ = ["__version__", "Crawler", "CrawlerBatch", "NumericalInstability", "Policy", "fixed_policies", "simulate", "train",
           "read_run", "render_frame", "kymograph", "strip", "write_video", "png_bytes", "has_render"]


def read_run(path):
    """A finished `train` run folder: {"summary": summary.json as a dict, "policies": [{velocity,
    multiplicity, first_episode}, ...] in the order of policies.csv, "path": path}."""
    with open(os.path.join(path, "summary.json")) as f:
        summary = json.load(f)
    return {"summary": summary, "policies": _crawlerlab._policies_of(str(path)), "path": str(path)}


def train(arch="hive", suckers=12, seed=1, out=None, progress=None, resume=False, **params):
    """Trains `arch` on `suckers` suckers with the paper's protocol (the C++ Trainer, as
    `crawlerlab train`), any [crawler] or [training] field of config.toml as a keyword
    (centers=2, max_episodes=300, ...). out: the run folder to write (None: a temporary one,
    removed after reading it); a folder that already holds a run is refused. resume=True
    continues the checkpointed run in `out` instead, as `crawlerlab train --resume` does: give
    the arguments of the call that started it (a run of another configuration is refused).
    progress(dict) is called after every episode (phase, attempt, episode, steps, epsilon, alpha,
    g, frozen_tables, steps_per_second). Ctrl-C, or an exception raised by progress, stops with a
    checkpoint (train(..., out=out, resume=True) continues) and is raised. Returns read_run(out)."""
    if progress is not None and not callable(progress):
        raise TypeError("progress: must be callable or None")
    if not isinstance(resume, bool):
        raise TypeError("resume: must be True or False")
    if resume and out is None:
        raise ValueError("resume: needs out, the folder of the run to continue")
    # Every parameter is checked before a folder is made.
    _crawlerlab._check_train_params(arch, suckers, seed, **params)
    temporary = out is None
    folder = tempfile.mkdtemp(prefix="crawlerlab-train-") if temporary else os.fspath(out)
    run_dir = os.path.join(folder, "run") if temporary else folder
    try:
        _crawlerlab._train_into(arch, suckers, seed, run_dir, progress, resume, **params)
        result = read_run(run_dir)
    finally:
        if temporary:
            shutil.rmtree(folder, ignore_errors=True)
    if temporary:
        result["path"] = None
    return result
