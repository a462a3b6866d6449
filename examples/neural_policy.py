"""Beyond the paper: a neural policy for the central architecture, trained by PPO.

One small network sees every spring bit (the central view) and outputs one adhesion logit per
sucker (a factorised Bernoulli head: Ns outputs, not the tabular central's 2^Ns actions), with a
separate value network; PPO (clipped surrogate, GAE) is written out below in torch, with no RL
library, on crawlerlab.envs.CrawlerVectorEnv and the learners' reward (the centre of mass's
velocity, or -1 when it does not advance).

Its greedy policy (adhere where the logit is positive) depends on the spring bits alone, so it
is a table of 2^(Ns-1) rows: the script writes it as a central policy file and measures it with
crawlerlab.simulate, the engine's protocol (1000 idle steps, then 20000 steps; vbar). As the
paper scores a tabular run by the 501 greedy policies it stores while exploring, a run here is
scored by the greedy policies after each of its last 500 updates and the one before them: the
multiplicity-weighted mean of the best 250 ("best-250 mean") and the best of them.

    PYTHONPATH=build/python python3 examples/neural_policy.py --suckers 8 12 --seeds 1 2 3 \
        --steps 60000000 --out out/neural-policy

Progress goes to stderr, the table to stdout, results.csv / results.json / curves.csv and each
run's best policy file (best_policy_ns<Ns>_seed<s>.json, playable by `crawlerlab simulate
--policy FILE`) to --out.
"""
import argparse
import csv
import json
import math
import os
import sys
import tempfile
import time
from dataclasses import asdict, dataclass

import numpy as np
import torch
import torch.nn.functional as F

import crawlerlab
from crawlerlab.envs import CrawlerVectorEnv

STORED_POLICIES = 501  # the paper's: the policy at the start of exploration and after each of 500 episodes
BEST_COUNT = 250       # the best-250 mean's 250
NEAR_BEST = 0.99       # "reached": the greedy policy within 1% of the run's best stored one


@dataclass
class PPOConfig:
    """PPO's hyperparameters (the defaults are the ones docs/neural-policy.md reports)."""
    hidden: int = 64           # units in each of the two hidden layers of both networks
    num_envs: int = 16         # crawlers stepped together (in lockstep: they share the CPG's phase)
    rollout: int = 640         # steps of every crawler per update: a CPG period (2 pi / omega / dt = 628) and a bit
    episode_rollouts: int = 80  # rollouts per episode: the env truncates every rollout * this steps
    epochs: int = 4            # passes over each rollout
    minibatches: int = 4       # minibatches per pass
    lr: float = 1e-3           # Adam's step size at the start, annealed linearly to 0
    gamma: float = 0.99        # discount
    lam: float = 0.95          # GAE lambda
    clip: float = 0.2          # PPO ratio clip
    entropy: float = 0.003     # entropy bonus (per sucker, summed)
    value_coef: float = 0.5    # weight of the value loss
    max_grad_norm: float = 0.5  # gradient clipping


class ActorCritic(torch.nn.Module):
    """Two tanh MLPs on the spring bits (as +-1): Ns adhesion logits, and a state value."""

    def __init__(self, springs, suckers, hidden):
        """Networks for Ns-1 spring bits in and Ns suckers out, `hidden` units per hidden layer."""
        super().__init__()
        self.actor = torch.nn.Sequential(torch.nn.Linear(springs, hidden), torch.nn.Tanh(), torch.nn.Linear(hidden, hidden),
                                         torch.nn.Tanh(), torch.nn.Linear(hidden, suckers))
        self.critic = torch.nn.Sequential(torch.nn.Linear(springs, hidden), torch.nn.Tanh(), torch.nn.Linear(hidden, hidden),
                                          torch.nn.Tanh(), torch.nn.Linear(hidden, 1))
        # PPO's usual initialisation: orthogonal layers, and a near-zero last actor layer so the
        # first policy adheres with probability about 1/2 everywhere (uniform exploration).
        for net, last_gain in ((self.actor, 0.01), (self.critic, 1.0)):
            layers = [m for m in net if isinstance(m, torch.nn.Linear)]
            for m in layers:
                torch.nn.init.orthogonal_(m.weight, gain=last_gain if m is layers[-1] else math.sqrt(2))
                torch.nn.init.zeros_(m.bias)

    def forward(self, x):
        """(logits (B, Ns), values (B,)) for observations x (B, Ns-1) of +-1."""
        return self.actor(x), self.critic(x).squeeze(-1)


def all_observations(springs):
    """Every spring word as rows of bits, row r's spring 0 the most significant bit of r (a policy file's order)."""
    rows = np.arange(2 ** springs, dtype=np.int64)[:, None]
    return ((rows >> (springs - 1 - np.arange(springs))) & 1).astype(np.int8)


def policy_file(words, suckers, velocity=None):
    """A central policy file (store/policy_file.cpp's format) for the action word of every state."""
    springs = suckers - 1
    table = {format(s, f"0{springs}b"): format(int(w), f"0{suckers}b") for s, w in enumerate(words)}
    j = {"format": "crawlerlab-policy", "version": 1, "arch": "central", "suckers": suckers, "centers": 1, "tables": [table]}
    if velocity is not None:
        j["velocity"] = float(velocity)
    return j


class Evaluator:
    """vbar of greedy tables with crawlerlab.simulate (the engine's protocol), each distinct table once."""

    def __init__(self, suckers, folder):
        """Evaluates policies of `suckers` suckers, writing their files into `folder`."""
        self.suckers = suckers
        self.folder = folder
        self.cache = {}
        self.seconds = 0.0

    def velocity(self, words):
        """vbar of the central policy whose action words (one per state) are `words`."""
        key = words.tobytes()
        if key not in self.cache:
            t = time.perf_counter()
            path = os.path.join(self.folder, f"eval_ns{self.suckers}.json")
            with open(path, "w") as f:
                json.dump(policy_file(words, self.suckers), f)
            self.cache[key] = crawlerlab.simulate(path, self.suckers)["velocity"]
            self.seconds += time.perf_counter() - t
        return self.cache[key]


def best_stats(velocities, multiplicities, count):
    """Mean of the best `count` stored policies, weighted by multiplicity (learning/policy_set.cpp's best_stats)."""
    order = sorted(range(len(velocities)), key=lambda i: -velocities[i])  # stable: ties keep first appearance
    taken, total = 0, 0.0
    for i in order:
        if taken >= count:
            break
        w = min(multiplicities[i], count - taken)
        taken += w
        total += w * velocities[i]
    return total / taken


def train(suckers, seed, steps, cfg, folder, log=None):
    """One PPO run of `steps` env steps; returns its stored greedy policies scored, and its learning curve."""
    torch.manual_seed(seed)
    rng = np.random.default_rng(seed)
    springs = suckers - 1
    env = CrawlerVectorEnv(cfg.num_envs, suckers=suckers, view="central", max_steps=cfg.rollout * cfg.episode_rollouts)
    net = ActorCritic(springs, suckers, cfg.hidden)
    opt = torch.optim.Adam(net.parameters(), lr=cfg.lr, eps=1e-5)
    # The observation space is finite: the network's input for state index s is row s here.
    x_all = torch.from_numpy(all_observations(springs).astype(np.float32) * 2 - 1)
    index_weights = (1 << np.arange(springs - 1, -1, -1)).astype(np.int64)
    word_weights = (1 << np.arange(suckers - 1, -1, -1)).astype(np.int64)
    evaluator = Evaluator(suckers, folder)

    batch = cfg.num_envs * cfg.rollout
    updates = max(1, steps // batch)
    stored = min(STORED_POLICIES, updates + 1)
    curve_every = max(1, updates // 100)
    obs, _ = env.reset(seed=seed)
    state = np.asarray(obs, dtype=np.int64) @ index_weights
    idx_buf = np.empty((cfg.rollout, cfg.num_envs), np.int64)
    act_buf = np.empty((cfg.rollout, cfg.num_envs, suckers), bool)
    logp_buf = np.empty((cfg.rollout, cfg.num_envs), np.float32)
    val_buf = np.empty((cfg.rollout, cfg.num_envs), np.float32)
    rew_buf = np.empty((cfg.rollout, cfg.num_envs), np.float64)
    idle = np.zeros((cfg.num_envs, suckers), np.int8)
    checkpoints, curve = [], []
    env_steps, learn_seconds, truncated = 0, 0.0, False
    started = time.perf_counter()

    def greedy_words():
        """The greedy policy now: adhere where the logit is positive, as one action word per state."""
        with torch.no_grad():
            logits, _ = net(x_all)
        return ((logits > 0).numpy().astype(np.int64) @ word_weights).astype(np.uint32)

    def checkpoint(update):
        """Stores the greedy policy with the env steps and learning seconds that produced it."""
        checkpoints.append({"update": update, "env_steps": env_steps, "learn_seconds": learn_seconds, "words": greedy_words()})

    first_stored = updates + 1 - stored  # the update after which the first stored policy is taken
    if first_stored == 0:
        checkpoint(0)
    for update in range(1, updates + 1):
        t0 = time.perf_counter()
        for g in opt.param_groups:
            g["lr"] = cfg.lr * (1 - (update - 1) / updates)
        if truncated:
            # Next-step autoreset: this step resets every crawler, ignores its actions, and is no transition.
            obs, _, _, _, _ = env.step(idle)
            state = np.asarray(obs, dtype=np.int64) @ index_weights
        # The weights are fixed during a rollout, so one pass over the 2^(Ns-1) observations gives
        # exactly what a pass per step would, without netlib BLAS's cost per call.
        with torch.no_grad():
            logits, values = net(x_all)
            p_all = torch.sigmoid(logits).numpy()
            lp1_all, lp0_all = F.logsigmoid(logits).numpy(), F.logsigmoid(-logits).numpy()
            v_all = values.numpy()
        for t in range(cfg.rollout):
            a = rng.random((cfg.num_envs, suckers)) < p_all[state]
            idx_buf[t], act_buf[t] = state, a
            logp_buf[t] = np.where(a, lp1_all[state], lp0_all[state]).sum(1)
            val_buf[t] = v_all[state]
            obs, rew, _, trunc, _ = env.step(a.view(np.int8))
            rew_buf[t] = rew
            state = np.asarray(obs, dtype=np.int64) @ index_weights
        # rollout * episode_rollouts = max_steps: truncation falls on a rollout's last step, whose
        # observation is the episode's true last one, so bootstrapping from it is right.
        truncated = bool(trunc.all())
        env_steps += batch
        # GAE over the rollout; the crawler has no terminal state, so every step bootstraps.
        adv = np.zeros_like(val_buf)
        next_val, gae = v_all[state], 0.0
        for t in range(cfg.rollout - 1, -1, -1):
            delta = rew_buf[t] + cfg.gamma * next_val - val_buf[t]
            gae = delta + cfg.gamma * cfg.lam * gae
            adv[t], next_val = gae, val_buf[t]
        ret = adv + val_buf
        b_idx, b_act = idx_buf.reshape(-1), torch.from_numpy(act_buf.reshape(-1, suckers).astype(np.float32))
        b_logp, b_adv, b_ret = (torch.from_numpy(np.ascontiguousarray(z).reshape(-1)) for z in (logp_buf, adv, ret))
        mb_size = batch // cfg.minibatches
        for _ in range(cfg.epochs):
            perm = rng.permutation(batch)
            for k in range(cfg.minibatches):
                mb = perm[k * mb_size:(k + 1) * mb_size]
                # The same loss as one forward pass per sample: the network runs once per distinct
                # observation of the minibatch and its outputs are gathered per sample.
                uniq, inv = np.unique(b_idx[mb], return_inverse=True)
                logits_u, values_u = net(x_all[uniq])
                inv = torch.from_numpy(inv)
                logits, values = logits_u[inv], values_u[inv]
                a = b_act[mb]
                logp = (a * F.logsigmoid(logits) + (1 - a) * F.logsigmoid(-logits)).sum(1)
                ratio = torch.exp(logp - b_logp[mb])
                mb_adv = b_adv[mb]
                mb_adv = (mb_adv - mb_adv.mean()) / (mb_adv.std() + 1e-8)
                pg_loss = -torch.min(ratio * mb_adv, ratio.clamp(1 - cfg.clip, 1 + cfg.clip) * mb_adv).mean()
                v_loss = 0.5 * ((values - b_ret[mb]) ** 2).mean()
                p_u = torch.sigmoid(logits_u)
                ent_u = -(p_u * F.logsigmoid(logits_u) + (1 - p_u) * F.logsigmoid(-logits_u)).sum(1)
                entropy = ent_u[inv].mean()
                loss = pg_loss + cfg.value_coef * v_loss - cfg.entropy * entropy
                opt.zero_grad()
                loss.backward()
                torch.nn.utils.clip_grad_norm_(net.parameters(), cfg.max_grad_norm)
                opt.step()
        learn_seconds += time.perf_counter() - t0
        if update >= first_stored:
            checkpoint(update)
        if update % curve_every == 0 or update == updates:
            point = {"update": update, "env_steps": env_steps, "learn_seconds": learn_seconds,
                     "mean_reward": float(rew_buf.mean()), "backward_fraction": float((rew_buf == -1).mean()),
                     "entropy_per_sucker": float(entropy.item()) / suckers,
                     "greedy_velocity": evaluator.velocity(greedy_words())}
            curve.append(point)
            if log:
                log(f"Ns={suckers} seed={seed} update {update}/{updates} steps {env_steps:.3g} reward {point['mean_reward']:+.4f} "
                    f"backward {point['backward_fraction']:.3f} entropy/sucker {point['entropy_per_sucker']:.3f} "
                    f"greedy vbar {point['greedy_velocity']:.5f} ({env_steps / learn_seconds:.3g} steps/s)")
    env.close()
    # Score the stored policies as the paper scores its 501: distinct ones with their multiplicity.
    t_eval = time.perf_counter()
    groups = {}
    for c in checkpoints:
        g = groups.setdefault(c["words"].tobytes(), {"first": c, "multiplicity": 0})
        g["multiplicity"] += 1
    distinct = list(groups.values())
    velocities = [evaluator.velocity(g["first"]["words"]) for g in distinct]
    multiplicities = [g["multiplicity"] for g in distinct]
    count = max(1, round(BEST_COUNT * len(checkpoints) / STORED_POLICIES))
    best = max(range(len(distinct)), key=lambda i: velocities[i])  # the first stored of the fastest
    final_velocity = evaluator.velocity(checkpoints[-1]["words"])
    best_policy = policy_file(distinct[best]["first"]["words"], suckers, velocities[best])
    with open(os.path.join(folder, f"best_policy_ns{suckers}_seed{seed}.json"), "w") as f:
        json.dump(best_policy, f)
    # The stored policies come from the end of the run by construction; how soon the run got there
    # is read off the learning curve: its first point within 1% of the best stored policy.
    near = next((p for p in curve if p["greedy_velocity"] >= NEAR_BEST * velocities[best]), curve[-1])
    return {
        "suckers": suckers, "seed": seed, "best_count": count, "stored": len(checkpoints),
        "best_mean": best_stats(velocities, multiplicities, count), "best_velocity": velocities[best],
        "final_velocity": final_velocity, "distinct_policies": len(distinct),
        "best_multiplicity": multiplicities[best],
        "best_first_env_steps": distinct[best]["first"]["env_steps"],
        "best_first_learn_seconds": distinct[best]["first"]["learn_seconds"],
        "near_best_env_steps": near["env_steps"], "near_best_learn_seconds": near["learn_seconds"],
        "env_steps": env_steps, "learn_seconds": learn_seconds, "updates": updates,
        "eval_seconds": evaluator.seconds, "score_seconds": time.perf_counter() - t_eval,
        "wall_seconds": time.perf_counter() - started, "curve": curve,
    }


def parse_args(argv=None):
    """The command line (see --help)."""
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    p.add_argument("--suckers", type=int, nargs="+", default=[8, 12], help="Ns values (central view: Ns-1 spring bits in, Ns logits out)")
    p.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3], help="seeds (torch, sampling; the crawler is deterministic)")
    p.add_argument("--steps", type=int, default=60_000_000, help="env-step budget of each run (crawler steps, all envs together)")
    p.add_argument("--num-envs", type=int, default=PPOConfig.num_envs, help="crawlers stepped together")
    p.add_argument("--out", default=None, help="folder for results.csv, results.json, curves.csv and best policies (default: a new temporary one)")
    p.add_argument("--smoke", action="store_true", help="a few thousand steps on small batches, Ns = 8, one seed unless given (for CI)")
    p.add_argument("--hidden", type=int, default=PPOConfig.hidden, help="hidden units per layer")
    p.add_argument("--lr", type=float, default=PPOConfig.lr, help="Adam step size at the start (annealed to 0)")
    p.add_argument("--gamma", type=float, default=PPOConfig.gamma, help="discount")
    p.add_argument("--entropy", type=float, default=PPOConfig.entropy, help="entropy bonus")
    p.add_argument("--rollout", type=int, default=PPOConfig.rollout, help="steps per crawler per update")
    args = p.parse_args(argv)
    if args.smoke:
        given = set(a.split("=")[0] for a in (argv if argv is not None else sys.argv[1:]))
        args.steps = 6144
        args.num_envs, args.rollout = 16, 64
        if "--suckers" not in given:
            args.suckers = [8]
        if "--seeds" not in given:
            args.seeds = [1]
    if min(args.suckers) < 3 or max(args.suckers) > 16:
        p.error("--suckers: 3..16 (the central table's limit)")
    if args.steps < args.num_envs * args.rollout:
        p.error("--steps: at least one rollout, num_envs * rollout")
    return args


def main(argv=None):
    """Trains every (Ns, seed), writes the results, prints the table."""
    args = parse_args(argv)
    torch.set_num_threads(1)  # small networks; the machine's other cores are for others
    cfg = PPOConfig(hidden=args.hidden, num_envs=args.num_envs, rollout=args.rollout, lr=args.lr, gamma=args.gamma,
                    entropy=args.entropy)
    out = args.out or tempfile.mkdtemp(prefix="crawlerlab-neural-")
    os.makedirs(out, exist_ok=True)

    def log(msg):
        """One progress line on stderr."""
        print(msg, file=sys.stderr, flush=True)

    log(f"neural policy (PPO): {asdict(cfg)}; {args.steps} env steps per run; results in {out}")
    results = []
    for ns in args.suckers:
        for seed in args.seeds:
            r = train(ns, seed, args.steps, cfg, out, log)
            log(f"Ns={ns} seed={seed}: best-{r['best_count']} mean {r['best_mean']:.5f}, best {r['best_velocity']:.5f}, "
                f"{r['learn_seconds']:.0f} s learning, {r['wall_seconds']:.0f} s in all")
            results.append(r)
    reference = {ns: crawlerlab.simulate("reference-hive", ns)["velocity"] for ns in args.suckers}
    columns = ["suckers", "seed", "best_mean", "best_velocity", "final_velocity", "distinct_policies", "best_multiplicity",
               "best_first_env_steps", "best_first_learn_seconds", "near_best_env_steps", "near_best_learn_seconds", "env_steps", "learn_seconds", "eval_seconds",
               "wall_seconds", "stored", "best_count"]
    with open(os.path.join(out, "results.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(columns + ["reference_hive"])
        for r in results:
            w.writerow([r[c] for c in columns] + [reference[r["suckers"]]])
    with open(os.path.join(out, "curves.csv"), "w", newline="") as f:
        keys = list(results[0]["curve"][0])
        w = csv.writer(f)
        w.writerow(["suckers", "seed"] + keys)
        for r in results:
            for point in r["curve"]:
                w.writerow([r["suckers"], r["seed"]] + [point[k] for k in keys])
    with open(os.path.join(out, "results.json"), "w") as f:
        json.dump({"config": asdict(cfg), "steps": args.steps, "reference_hive": reference, "runs": results}, f, indent=1)

    count = results[0]["best_count"]
    print(f"| Ns | seed | best-{count} mean | best policy | final policy | distinct of {results[0]['stored']} "
          "| within 1% of best at env steps | at learning s | env steps | learning s | wall s |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for r in results:
        print(f"| {r['suckers']} | {r['seed']} | {r['best_mean']:.5f} | {r['best_velocity']:.5f} | {r['final_velocity']:.5f} "
              f"| {r['distinct_policies']} | {r['near_best_env_steps']:.3g} | {r['near_best_learn_seconds']:.1f} "
              f"| {r['env_steps']:.3g} | {r['learn_seconds']:.0f} | {r['wall_seconds']:.0f} |")
    for ns in args.suckers:
        print(f"reference-hive (pi_H) at Ns = {ns}: {reference[ns]:.5f}")
    print(f"results in {out}")
    return results


if __name__ == "__main__":
    main()
