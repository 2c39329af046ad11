"""Domains, exact solutions and samples against numpy value iteration and the command line."""
import gc

import numpy as np
import pytest

import ggk
from conftest import run_ggk


def numpy_value_iteration(domain, gamma, sweeps=5000):
    transitions, rewards, allowed = domain.true_model()
    v = np.zeros(domain.num_states)
    for _ in range(sweeps):
        q = np.stack([rewards[:, a] + gamma * (transitions[a] @ v) for a in range(domain.num_actions)],
                     axis=1)
        q[~allowed] = -np.inf
        new = np.where(allowed.any(axis=1), q.max(axis=1), 0.0)
        if np.max(np.abs(new - v)) < 1e-14:
            return new, q
        v = new
    return v, q


@pytest.mark.parametrize("goal", ["absorbing", "continuing"])
def test_solve_matches_value_iteration_written_in_numpy(maze_path, goal):
    maze = ggk.load_maze(maze_path, goal=goal)
    exact = ggk.solve(maze, gamma=0.9)
    v, q = numpy_value_iteration(maze, 0.9)
    np.testing.assert_allclose(exact.v, v, rtol=0, atol=1e-10)
    assert exact.q.shape == (maze.num_states, maze.num_actions)
    finite = np.isfinite(q)
    np.testing.assert_array_equal(np.isfinite(exact.q), finite)
    np.testing.assert_allclose(exact.q[finite], q[finite], rtol=0, atol=1e-10)
    # The policy takes an optimal action everywhere but in terminal states.
    for s, a in enumerate(exact.policy):
        if a < 0:
            assert not maze.allowed_actions(s)
        else:
            assert q[s, a] >= v[s] - 1e-9


def test_domain_properties(maze_path):
    maze = ggk.load_maze(maze_path)
    assert maze.num_states == 47 and maze.num_actions == 4
    assert maze.action_names == ["up", "down", "left", "right"]
    xy = maze.coordinates()
    assert xy.shape == (47, 2)
    assert list(maze.goals) == [s for s in range(47) if maze.is_goal(s)]
    distance = maze.distance_to_goal()
    assert distance[maze.goals[0]] == 0 and distance.max() > 10


def test_samples_are_the_command_lines_and_round_trip(maze_path, tmp_path):
    maze = ggk.load_maze(maze_path)
    samples = ggk.sample(maze, walks=5, length=100, seed=3)
    assert len(samples) == 500
    cli = tmp_path / "cli.csv"
    run_ggk("sample", "--domain", "maze:" + maze_path, "--walks", 5, "--length", 100, "--seed", 3,
            "--out", cli)
    assert ggk.SampleSet.read_csv(str(cli), maze) == samples
    again = ggk.SampleSet(s=samples.s, a=samples.a, r=samples.r, s_next=samples.s_next,
                          absorbing=samples.absorbing)
    assert again == samples
    path = tmp_path / "mine.csv"
    samples.write_csv(str(path))
    assert path.read_text() == cli.read_text()
    np.testing.assert_array_equal(ggk.SampleSet.read_csv(str(path)).r, samples.r)


def test_arrays_outlive_their_owners(maze_path):
    maze = ggk.load_maze(maze_path)
    exact = ggk.solve(maze)
    v, policy, goals = exact.v, exact.policy, maze.goals
    expected = v.copy()
    del exact, maze
    gc.collect()
    np.testing.assert_array_equal(v, expected)
    assert policy.shape == (47,) and goals.shape == (1,)


def test_errors_raise_with_ggks_message(tmp_path, maze_path):
    with pytest.raises(FileNotFoundError, match="does-not-exist.txt"):
        ggk.load_maze(str(tmp_path / "does-not-exist.txt"))
    bad = tmp_path / "bad.txt"
    bad.write_text("..G\n.x.\n")
    with pytest.raises(ggk.ParseError, match=r"bad.txt:2:2"):
        ggk.load_maze(str(bad))
    assert issubclass(ggk.ParseError, ValueError)
    with pytest.raises(ValueError, match="goal convention"):
        ggk.load_maze(maze_path, goal="sometimes")
    with pytest.raises(ValueError, match="a must be a 1-d array of 2"):
        ggk.SampleSet(s=[0, 1], a=[0], r=[0.0, 0.0], s_next=[1, 2], absorbing=[False, False])
    with pytest.raises(ValueError, match="not finite"):
        ggk.SampleSet(s=[0], a=[0], r=[np.nan], s_next=[1], absorbing=[False])
    maze = ggk.load_maze(maze_path)
    with pytest.raises(ValueError, match="walks"):
        ggk.sample(maze, walks=0, length=10, seed=1)
    with pytest.raises(ValueError, match="gamma"):
        ggk.solve(maze, gamma=1.0)
    unwritable = tmp_path / "missing-folder" / "x.csv"
    with pytest.raises(OSError):
        ggk.sample(maze, 1, 5, 1).write_csv(str(unwritable))


def test_every_public_name_and_attribute_has_a_docstring():
    import inspect

    missing = []
    for name in ggk.__all__:
        obj = getattr(ggk, name)
        if not (obj.__doc__ or "").strip():
            missing.append(name)
        if inspect.isclass(obj):
            for attr, value in vars(obj).items():
                if attr.startswith("_"):
                    continue
                doc = (getattr(value, "__doc__", None) or "").strip()
                # pybind11 gives undocumented methods only their signature.
                if not doc or doc.startswith("(self") or doc == f"{attr}(self)":
                    missing.append(f"{name}.{attr}")
    assert not missing, f"no docstring: {missing}"
    assert "Least-squares policy iteration" in ggk.lspi.__doc__


def test_a_request_over_the_memory_budget_is_a_memory_error(maze_path, monkeypatch):
    # 10^4 x 10^4 samples of 24 bytes (2.2 GiB) against a 1 MiB budget: refused before sampling.
    maze = ggk.load_maze(maze_path)
    monkeypatch.setenv("GGK_MEMORY_LIMIT", "1M")
    with pytest.raises(MemoryError, match="more than the 1048576 bytes ggk may use"):
        ggk.sample(maze, walks=10000, length=10000, seed=1)
    assert len(ggk.sample(maze, walks=2, length=10, seed=1)) == 20
