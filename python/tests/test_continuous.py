"""The continuous pipeline from a Python environment: collect, lspi_continuous, models, policies."""
import numpy as np
import pytest

import ggk
from conftest import run_ggk


class Corridor:
    """A 2-d corridor written for the tests: x in [0, 10], y in [0, 1]; action 0 moves right by
    about 1, action 1 left; reaching x >= 9 gives reward 1 and ends the episode (Gymnasium's
    reset/step convention, no Gymnasium needed)."""

    class Space:
        n = 2

    action_space = Space()

    def reset(self, seed=None):
        self.rng = np.random.default_rng(seed)
        self.state = np.array([self.rng.uniform(0.0, 8.0), self.rng.uniform(0.0, 1.0)])
        return self.state.copy(), {}

    def step(self, action):
        dx = 1.0 if action == 0 else -1.0
        x = float(np.clip(self.state[0] + dx + self.rng.normal(0.0, 0.05), 0.0, 10.0))
        y = float(np.clip(self.state[1] + self.rng.normal(0.0, 0.05), 0.0, 1.0))
        self.state = np.array([x, y])
        done = x >= 9.0
        return self.state.copy(), 1.0 if done else 0.0, done, False, {}


def test_collect_follows_the_gymnasium_convention():
    samples = ggk.collect(Corridor(), episodes=30, steps=20, seed=4)
    again = ggk.collect(Corridor(), episodes=30, steps=20, seed=4)
    assert samples == again
    assert samples.dimension == 2 and samples.num_actions == 2
    s, s_next, r, terminal = samples.s, samples.s_next, samples.r, samples.terminal
    assert s.shape == s_next.shape == (len(samples), 2)
    np.testing.assert_array_equal(terminal, s_next[:, 0] >= 9.0)
    np.testing.assert_array_equal(r, terminal.astype(float))
    # Within an episode each step starts where the last one ended; an episode ends when
    # terminated or after 20 steps, and there are 30 of them.
    episodes, length = 1, 0
    for i in range(len(samples) - 1):
        length += 1
        if terminal[i] or length == 20:
            episodes, length = episodes + 1, 0
            continue
        np.testing.assert_array_equal(s[i + 1], s_next[i])
    assert episodes == 30


def test_lspi_continuous_equals_the_command_line(tmp_path):
    samples = ggk.collect(Corridor(), episodes=40, steps=20, seed=1)
    path = tmp_path / "samples.csv"
    samples.write_csv(str(path))
    assert ggk.ContinuousSampleSet.read_csv(str(path)) == samples
    run_ggk("lspi", "--continuous-samples", path, "--discretize", "som:4x5", "--kernels", 10,
            "--sigma", 2, "--seed", 3, "--model-out", tmp_path / "cli.json")
    result = ggk.lspi_continuous(samples, kernels=10, sigma=2.0, seed=3, discretize="som:4x5")
    result.model.save(str(tmp_path / "py.json"))
    assert (tmp_path / "py.json").read_text() == (tmp_path / "cli.json").read_text()
    assert result.rewarded_samples == int(samples.r.astype(bool).sum()) > 0
    assert result.iterations >= 1 and "no-reward" not in result.flags


def test_split_unit_graph_equals_the_command_line(tmp_path):
    # The wall room (docs/robust-graphs.md): graph_method="split" is the command line's
    # --graph-method split, model for model; other methods are refused by name.
    env = ggk.make("wall-room", seed=4)
    samples = ggk.collect(env, episodes=300, steps=20, seed=4)
    path = tmp_path / "samples.csv"
    samples.write_csv(str(path))
    run_ggk("lspi", "--continuous-samples", path, "--discretize", "som:12x12", "--kernels", 20,
            "--sigma", 2, "--seed", 3, "--graph-method", "split", "--model-out", tmp_path / "cli.json")
    result = ggk.lspi_continuous(samples, kernels=20, sigma=2.0, seed=3, discretize="som:12x12",
                                 graph_method="split")
    result.model.save(str(tmp_path / "py.json"))
    assert (tmp_path / "py.json").read_text() == (tmp_path / "cli.json").read_text()
    naive = ggk.lspi_continuous(samples, kernels=20, sigma=2.0, seed=3, discretize="som:12x12")
    naive.model.save(str(tmp_path / "naive.json"))
    assert (tmp_path / "naive.json").read_text() != (tmp_path / "py.json").read_text()
    with pytest.raises(ValueError, match="naive or split"):
        ggk.lspi_continuous(samples, kernels=20, sigma=2.0, graph_method="min-count:2")


def test_model_q_is_features_times_weights_and_round_trips(tmp_path):
    samples = ggk.collect(Corridor(), episodes=40, steps=20, seed=2)
    model = ggk.lspi_continuous(samples, kernels=12, sigma=2.0, seed=1).model
    states = np.array([[0.5, 0.5], [4.0, 0.1], [8.5, 0.9]])
    features = model.features(states)
    m = model.num_actions
    expected = np.stack([features @ model.weights[a::m] for a in range(m)], axis=1)
    q = model.q(states)
    np.testing.assert_allclose(q, expected, rtol=1e-12, atol=1e-15)
    np.testing.assert_array_equal(model.act(states), np.argmax(q, axis=1))
    model.save(str(tmp_path / "m.json"))
    np.testing.assert_array_equal(ggk.ContinuousModel.load(str(tmp_path / "m.json")).q(states), q)


def test_a_learned_policy_acts_in_its_environment():
    env = Corridor()
    result = ggk.lspi_continuous(ggk.collect(env, episodes=60, steps=20, seed=5), kernels=20,
                                 sigma=2.0, seed=1)
    policy = ggk.Policy(result)
    assert policy(np.array([3.0, 0.5])) in (0, 1)
    test = ggk.collect(env, episodes=20, steps=15, seed=100, policy=policy)
    reached = int(test.terminal.sum())
    assert reached >= 18, f"the greedy policy reached the end in {reached} of 20 episodes"


def test_discretize_is_deterministic_for_any_thread_count():
    points = np.random.default_rng(1).uniform(size=(400, 3))
    one = ggk.discretize(points, "som:5x6", seed=2, threads=1)
    two = ggk.discretize(points, "som:5x6", seed=2, threads=2)
    assert one.units.shape == (30, 3) and (one.rows, one.columns) == (5, 6)
    np.testing.assert_array_equal(one.units, two.units)
    assert ggk.discretize(points, "kmeans:7").units.shape == (7, 3)


def test_bad_environments_and_arrays_raise():
    class FourTuple(Corridor):
        def step(self, action):
            return super().step(action)[:4]

    with pytest.raises(ValueError, match="must return"):
        ggk.collect(FourTuple(), 1, 5, 1)
    with pytest.raises(ValueError, match="action 7"):
        ggk.collect(Corridor(), 1, 5, 1, policy=lambda obs: 7)
    with pytest.raises(ValueError, match="num_actions"):
        ggk.collect(object(), 1, 5, 1)
    with pytest.raises(ValueError, match="t x d"):
        ggk.ContinuousSampleSet(s=np.zeros(3), a=[0], r=[0.0], s_next=np.zeros(3), terminal=[False])
    samples = ggk.collect(Corridor(), 5, 5, 1)
    with pytest.raises(ValueError, match="basis"):
        ggk.lspi_continuous(samples, basis="gle")
    model = ggk.lspi_continuous(ggk.collect(Corridor(), 20, 10, 1), kernels=4, sigma=1.0).model
    with pytest.raises(ValueError, match="t x 2"):
        model.q(np.zeros((2, 3)))
    # Finite but huge (issue 31): refused by the coordinate bound wherever states enter.
    with pytest.raises(ValueError, match=r"\|x\| <= 1e100"):
        model.q(np.array([[0.5, 1e200]]))
    with pytest.raises(ValueError, match=r"\|x\| <= 1e100"):
        ggk.discretize(np.array([[0.0, 0.0], [1.0, 1e308], [2.0, 1.0]]), "kmeans:2")
    with pytest.raises(ValueError, match=r"\|x\| <= 1e100"):
        ggk.ContinuousSampleSet(s=np.array([[0.0, 1e101]]), a=[0], r=[0.0],
                                s_next=np.zeros((1, 2)), terminal=[False])


def test_the_quickstart_example_runs(source, tmp_path):
    import subprocess
    import sys

    done = subprocess.run([sys.executable, str(source / "docs" / "examples" / "quickstart.py"),
                           str(tmp_path)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "quickstart_maze.png").read_bytes()[1:4] == b"PNG"
    assert "fraction of optimal states" in done.stdout
    import re

    reached = int(re.search(r"reaches the end in (\d+) of 20", done.stdout).group(1))
    assert reached >= 18, done.stdout


def test_continuous_kernels_follow_eq_21():
    from scipy.sparse.csgraph import dijkstra
    import scipy.sparse as sp

    # Four units on a line, chained 0 - 1 - 2 - 3 by unit-length edges; a wall-free Eq. 21.
    units = np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [3.0, 0.0]])
    chain = sp.csr_matrix(np.array([[0, 1, 0, 0], [1, 0, 1, 0], [0, 1, 0, 1], [0, 0, 1, 0.]]))
    graph = ggk.Graph.from_scipy(chain)
    ggk_kernels = ggk.ContinuousKernels.geodesic(graph, units, [0, 3], 1.5)
    states = np.array([[0.1, 0.2], [2.9, -0.1], [1.6, 0.0]])
    nearest = np.argmin(((states[:, None, :] - units[None, :, :]) ** 2).sum(axis=2), axis=1)
    euclid = np.sqrt(((states - units[nearest]) ** 2).sum(axis=1))
    sp_distance = dijkstra(chain, indices=[0, 3]).T[nearest]
    distance = euclid[:, None] + sp_distance
    np.testing.assert_allclose(ggk_kernels.distances(states), distance, rtol=1e-12)
    np.testing.assert_allclose(ggk_kernels.features(states), np.exp(-distance ** 2 / (2 * 1.5 ** 2)),
                               rtol=1e-12)
    ogk = ggk.ContinuousKernels.ordinary(units, [0, 3], 1.5)
    direct = ((states[:, None, :] - units[None, [0, 3], :]) ** 2).sum(axis=2)
    np.testing.assert_allclose(ogk.features(states), np.exp(-direct / (2 * 1.5 ** 2)), rtol=1e-12)
