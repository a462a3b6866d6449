"""Bring your own learner, vectorised: independent tabular Q-learning agents, one per sucker,
on crawlerlab.envs.CrawlerVectorEnv's "suckers" view, in numpy alone. Every step of the 64
environments gives each sucker 64 transitions, averaged into its table. Prints the speed of the
greedy policy it learned next to pi_H's, and the environment steps per second of the loop.
Run: PYTHONPATH=build/python python3 examples/vector_learner.py"""
import time

import numpy as np

import crawlerlab
from crawlerlab.envs import CrawlerVectorEnv

SUCKERS, ENVS, EPISODES, STEPS = 8, 64, 12, 2000
rng = np.random.default_rng(1)
env = CrawlerVectorEnv(ENVS, suckers=SUCKERS, view="suckers", max_steps=STEPS)
sucker = np.arange(SUCKERS)
# One table per sucker, of its local states (0..3; the tail and head use 0..1) x {idle, adhere}.
q = rng.uniform(0, 1, size=(SUCKERS, 4, 2))
gamma = 0.999


def act(obs, epsilon):
    """Epsilon-greedy adhesions (ENVS, SUCKERS) from each sucker's table."""
    greedy = q[sucker, obs].argmax(-1)
    explore = rng.random(greedy.shape) < epsilon
    return np.where(explore, rng.integers(0, 2, greedy.shape), greedy)


start, steps = time.perf_counter(), 0
obs, _ = env.reset(seed=0)
for episode in range(EPISODES):
    epsilon = max(0.9 * (1 - episode / (0.8 * EPISODES)), 0.0)
    alpha = 0.1 * (1 - episode / EPISODES) + 0.001
    for _ in range(STEPS):
        actions = act(obs, epsilon)
        nxt, reward, _, truncated, _ = env.step(actions)
        # Each sucker's update is the mean over the environments of its Q-learning targets.
        target = reward[:, None] + gamma * q[sucker, nxt].max(-1)
        error = np.zeros_like(q)
        count = np.zeros_like(q)
        idx = (np.broadcast_to(sucker, obs.shape), obs, actions)
        np.add.at(error, idx, target - q[idx])
        np.add.at(count, idx, 1)
        q += alpha * error / np.maximum(count, 1)
        obs = nxt
        steps += ENVS
    obs, *_ = env.step(actions)  # the next-step autoreset: a new episode
rate = steps / (time.perf_counter() - start)

# The greedy policy, measured as every evaluation is: equilibration, then STEPS steps.
obs, _ = env.reset()
for _ in range(STEPS):
    obs, _, _, truncated, info = env.step(act(obs, 0.0))
pi_h = crawlerlab.simulate("reference-hive", SUCKERS, steps=STEPS)["velocity"]
print(f"learned speed {info['speed'][0]:.5f} (pi_H {pi_h:.5f}, Ns = {SUCKERS}); {rate / 1e3:.0f} k env-steps/s")
