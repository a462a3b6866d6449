"""Bring your own learner: independent tabular Q-learning agents, one per sucker, on
crawlerlab.envs.CrawlerParallelEnv, in numpy alone. Prints the speed of the greedy policy it
learned, next to pi_H's. Run: PYTHONPATH=build/python python3 examples/own_learner.py"""
import numpy as np

import crawlerlab
from crawlerlab.envs import CrawlerParallelEnv

SUCKERS, EPISODES, STEPS = 8, 60, 2000
rng = np.random.default_rng(1)
env = CrawlerParallelEnv(suckers=SUCKERS, max_steps=STEPS)
agents = env.possible_agents
# One table per agent, of its states x {idle, adhere}; the rewards are the crawler's velocity.
q = {a: rng.uniform(0, 1, size=(env.observation_space(a).n, 2)) for a in agents}
gamma = 0.999


def act(obs, epsilon):
    return {a: int(rng.integers(2)) if rng.random() < epsilon else int(np.argmax(q[a][obs[a]])) for a in obs}


for episode in range(EPISODES):
    epsilon = max(0.9 * (1 - episode / (0.8 * EPISODES)), 0.0)
    alpha = 0.1 * (1 - episode / EPISODES) + 0.001
    obs, _ = env.reset(seed=episode)
    while env.agents:
        actions = act(obs, epsilon)
        nxt, rewards, _, _, _ = env.step(actions)
        for a in actions:
            s, u, s2 = obs[a], actions[a], nxt[a]
            q[a][s, u] += alpha * (rewards[a] + gamma * q[a][s2].max() - q[a][s, u])
        obs = nxt

# The greedy policy, measured as every evaluation is: equilibration, then STEPS steps.
obs, info = env.reset(seed=0)
while env.agents:
    obs, _, _, _, infos = env.step(act(obs, 0.0))
    info = infos[agents[0]]
pi_h = crawlerlab.simulate("reference-hive", SUCKERS, steps=STEPS)["velocity"]
print(f"learned speed {info['speed']:.5f} (pi_H {pi_h:.5f}, Ns = {SUCKERS})")
