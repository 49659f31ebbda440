#!/usr/bin/env python3
"""Speed of the Python bindings (docs/benchmarks.md, "Python"): one Python step() against the same step in a
C++ loop, the vector env against a Python loop over single envs, predict() latency, and training on a Python
env object against the registered task.

    PYTHONPATH=build/python python3 python/bench/bench_python.py [--quick]
"""
import argparse
import time

import numpy as np

import finerl


def per_step_python(name, d, steps, seed=0):
    env = finerl.make_env(name, time_divisor=d, max_episode_steps=0)
    actions = np.random.default_rng(seed).uniform(-1, 1, (steps, env.action_space.shape[0])).astype(np.float32)
    env.reset(seed=seed)
    t0 = time.perf_counter()
    for a in actions:
        env.step(a)
    return (time.perf_counter() - t0) / steps


def per_step_cpp(name, d, steps, seed=0):
    env = finerl.make_env(name, time_divisor=d)
    actions = np.random.default_rng(seed).uniform(-1, 1, (steps, env.action_space.shape[0])).astype(np.float32)
    r = finerl.rollout(name, actions, seed=seed, time_divisor=d, max_episode_steps=0)
    return r["seconds"] / len(r["rewards"])


def vec_steps_per_s(name, n, steps, threads=1):
    vec = finerl.make_vec_env(name, n, threads=threads)
    vec.reset(seed=0)
    actions = np.zeros(vec.action_space.shape, np.float32)
    t0 = time.perf_counter()
    for _ in range(steps):
        vec.step(actions)
    return n * steps / (time.perf_counter() - t0)


def loop_steps_per_s(name, n, steps):
    envs = [finerl.make_env(name) for _ in range(n)]
    for i, e in enumerate(envs):
        e.reset(seed=i)
    a = np.zeros(envs[0].action_space.shape, np.float32)
    t0 = time.perf_counter()
    for _ in range(steps):
        for e in envs:
            _, _, term, trunc, _ = e.step(a)
            if term or trunc:
                e.reset()
    return n * steps / (time.perf_counter() - t0)


def predict_latency(algo, env, calls, config=None):
    agent = finerl.Agent(algo, env, config or {})
    obs = np.zeros(agent.observation_dim, np.float32)
    agent.predict(obs)
    t0 = time.perf_counter()
    for _ in range(calls):
        agent.predict(obs)
    return (time.perf_counter() - t0) / calls


def best_of(f, repeats=3):
    return min(f() for _ in range(repeats))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="fewer steps (a smoke run)")
    args = ap.parse_args()
    k = 10 if args.quick else 1
    print("| what | value |\n|---|---|")
    for name, d in (("HalfCheetah", 1), ("HalfCheetah", 10), ("Pendulum", 1)):
        steps = 20000 // k
        py = best_of(lambda: per_step_python(name, d, steps))
        cpp = best_of(lambda: per_step_cpp(name, d, steps))
        print(f"| {name} d={d}: Python step() | {py * 1e6:.2f} µs |")
        print(f"| {name} d={d}: C++ step (rollout loop) | {cpp * 1e6:.2f} µs |")
        print(f"| {name} d={d}: Python / (2 x C++ + 5 µs) | {py / (2 * cpp + 5e-6):.2f} (goal <= 1) |")
    for n in (1, 8, 64):
        steps = max(20, 16000 // n // k)
        v = best_of(lambda: vec_steps_per_s("HalfCheetah", n, steps))
        v2 = best_of(lambda: vec_steps_per_s("HalfCheetah", n, steps, threads=2)) if n > 1 else v
        loop = best_of(lambda: loop_steps_per_s("HalfCheetah", n, steps))
        print(f"| HalfCheetah VecEnv n={n}: 1 thread / 2 threads / Python loop over {n} Env | "
              f"{v:,.0f} / {v2:,.0f} / {loop:,.0f} steps/s |")
    for algo, env, cfg in (("sac", "Pendulum", {}), ("sac", "HalfCheetah", {"sac.hidden": [256, 256]}),
                           ("acerac", "HalfCheetah", {})):
        lat = best_of(lambda: predict_latency(algo, env, 2000 // k, cfg))
        print(f"| predict() {algo} on {env} | {lat * 1e6:.1f} µs |")
    for label, env in (("registered Pendulum", "Pendulum"),
                       ("Python env object", lambda: PyPendulum())):
        agent = finerl.Agent("sac", env, {"train.eval_every": 0, "sac.learning_starts": 100000})
        steps = 20000 // k
        t0 = time.perf_counter()
        agent.learn(steps)
        print(f"| trainer + SAC warm-up steps (random actions, no updates) on the {label} | "
              f"{steps / (time.perf_counter() - t0):,.0f} steps/s |")


class PyPendulum:
    """finerl's Pendulum behind a pure-Python object: what any Gymnasium env costs the C++ trainer."""

    def __init__(self):
        self.inner = finerl.make_env("Pendulum")
        self.observation_space, self.action_space = self.inner.observation_space, self.inner.action_space
        self.spec, self.dt = self.inner.spec, self.inner.dt

    def reset(self, seed=None, options=None):
        return self.inner.reset(seed=seed)

    def step(self, action):
        return self.inner.step(action)


if __name__ == "__main__":
    main()
