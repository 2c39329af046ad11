"""ggk from Python, end to end (docs/python.md; run by the test suite).

  PYTHONPATH=build/python /usr/bin/python3 docs/examples/quickstart.py [OUT_FOLDER]

1. A maze: exact solution, samples, the sample graph, geodesic Gaussian kernels, LSPI, and a
   figure of V* beside V-hat with the learned policy.
2. An environment written in Python (Gymnasium's reset/step convention): samples through
   ggk.collect, the continuous pipeline (SOM, Eq. 21 kernels, LSPI), and the learned policy acting
   in the same environment.
"""
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import ggk  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]
out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "results/quickstart")
out.mkdir(parents=True, exist_ok=True)

# --- 1. A maze ---------------------------------------------------------------------------------
maze = ggk.load_maze(ROOT / "data" / "mazes" / "sutton.txt")
exact = ggk.solve(maze, gamma=0.9)
samples = ggk.sample(maze, walks=20, length=300, seed=1)
graph = ggk.Graph.from_samples(samples, maze.num_states)
basis = ggk.GeodesicGaussian(maze, graph, kernels=20, sigma=5.0, seed=1)
result = ggk.lspi(maze, samples, basis="ggk", kernels=20, sigma=5.0, seed=1)
print(f"{maze.num_states} states, {len(samples)} samples, graph of {graph.num_arcs} arcs, "
      f"{basis.num_features} kernels")
print(f"LSPI: {result.iterations} iterations ({result.termination}), MSE {result.mse:.3g}, "
      f"fraction of optimal states {result.fraction_optimal:.3f}, flags {result.flags or 'none'}")

# Distances from the goal, as scipy would compute them on the same graph.
from_goal = ggk.shortest_paths(graph, maze.goals, engine="bfs")[0]
print(f"farthest state from the goal on the sample graph: {from_goal[np.isfinite(from_goal)].max():.0f} moves")

xy = maze.coordinates().astype(int)
width, height = xy[:, 0].max(), xy[:, 1].max()
v_hat = np.max(np.where(np.isfinite(result.q), result.q, -np.inf), axis=1)
fig, axes = plt.subplots(1, 2, figsize=(10, 4))
for ax, values, title in ((axes[0], exact.v, "V*"), (axes[1], v_hat, "V-hat (GGK, 20 kernels)")):
    grid = np.full((height, width), np.nan)
    grid[xy[:, 1] - 1, xy[:, 0] - 1] = values
    image = ax.imshow(grid, origin="lower", extent=(0.5, width + 0.5, 0.5, height + 0.5))
    ax.set_title(title)
    fig.colorbar(image, ax=ax, fraction=0.04)
arrows = {"up": (0, 1), "down": (0, -1), "left": (-1, 0), "right": (1, 0)}
for s, a in enumerate(result.policy):
    if a >= 0:
        dx, dy = arrows[maze.action_names[a]]
        axes[1].arrow(xy[s, 0] - 0.25 * dx, xy[s, 1] - 0.25 * dy, 0.4 * dx, 0.4 * dy,
                      head_width=0.2, color="white", length_includes_head=True)
fig.tight_layout()
fig.savefig(out / "quickstart_maze.png", dpi=80)
print(f"wrote {out / 'quickstart_maze.png'}")


# --- 2. An environment written in Python ---------------------------------------------------------
class Corridor:
    """x in [0, 10], y in [0, 1]; action 0 moves right by about 1, action 1 left (a little noise
    on both coordinates); x >= 9 ends the episode with reward 1."""

    class Space:
        n = 2

    action_space = Space()

    def reset(self, seed=None):
        self.rng = np.random.default_rng(seed)
        self.state = np.array([self.rng.uniform(0, 8), self.rng.uniform(0, 1)])
        return self.state.copy(), {}

    def step(self, action):
        x = np.clip(self.state[0] + (1.0 if action == 0 else -1.0) + self.rng.normal(0, 0.05), 0, 10)
        y = np.clip(self.state[1] + self.rng.normal(0, 0.05), 0, 1)
        self.state = np.array([x, y])
        return self.state.copy(), float(x >= 9), bool(x >= 9), False, {}


env = Corridor()
training = ggk.collect(env, episodes=60, steps=20, seed=5)
learned = ggk.lspi_continuous(training, kernels=20, sigma=2.0, seed=1)
policy = ggk.Policy(learned)
test = ggk.collect(env, episodes=20, steps=15, seed=100, policy=policy)
print(f"corridor: {len(training)} samples, LSPI {learned.iterations} iterations, flags "
      f"{learned.flags or 'none'}; the greedy policy reaches the end in "
      f"{int(test.terminal.sum())} of 20 test episodes")
learned.model.save(str(out / "corridor_model.json"))
assert np.array_equal(ggk.ContinuousModel.load(str(out / "corridor_model.json")).act([[3.0, 0.5]]),
                      learned.model.act([[3.0, 0.5]]))
