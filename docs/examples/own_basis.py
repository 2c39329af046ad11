"""Peer bases and a basis of your own under ggk's LSPI (docs/bases-comparison.md; run by the test
suite).

  PYTHONPATH=build/python /usr/bin/python3 docs/examples/own_basis.py

On mountain car's random walks: ggk's Fourier basis, the same functions written here in numpy as a
callable, tile coding (scipy.sparse features) and GGK, each followed for one episode from a seeded
start.
"""
import itertools

import numpy as np

import ggk

env = ggk.make("mountain-car:" + __file__.rsplit("/docs/", 1)[0]
               + "/data/classic/mountain-car-anywhere.json", seed=1)
samples = ggk.collect(env, episodes=200, steps=50, seed=1)
low, high = env.observation_space.low, env.observation_space.high
C = np.array(list(itertools.product(range(6), repeat=2)))


def my_fourier(X):
    """Fourier order 5 by hand: cos(pi c . x~) over every c in {0..5}^2."""
    return np.cos(np.pi * ((X - low) / (high - low)) @ C.T)


bases = {
    "fourier (ggk)": ggk.FourierBasis(5, low, high),
    "fourier (mine)": my_fourier,
    "tiles": ggk.TileCoding(8, 8, low, high),
    "ggk": "ggk",
}
for name, basis in bases.items():
    options = dict(kernels=30, sigma=0.1, discretize="kmeans:300",
                   state_scale=high - low) if basis == "ggk" else {}
    run = ggk.lspi_continuous(samples, basis=basis, gamma=0.99, ridge=1e-3, **options)
    policy = ggk.Policy(run.model)
    obs, _ = env.reset(seed=7)
    steps = 0
    for steps in range(1, 1001):
        obs, reward, terminated, truncated, _ = env.step(policy(obs))
        if terminated or truncated:
            break
    print(f"{name:15s} {run.model.spec:40s} iterations {run.iterations:2d} "
          f"steps to the goal {steps if terminated else 'not reached'}")
q_ours = ggk.lspi_continuous(samples, basis=bases["fourier (ggk)"], gamma=0.99,
                             ridge=1e-3).model.q(samples.s)
q_mine = ggk.lspi_continuous(samples, basis=my_fourier, gamma=0.99, ridge=1e-3).model.q(samples.s)
print(f"largest Q-hat difference, ggk's Fourier against mine: {np.abs(q_ours - q_mine).max():.3g}")
