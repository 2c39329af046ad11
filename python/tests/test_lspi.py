"""LSPI, tuning and experiments: the same numbers as the command line for the same settings."""
import csv
import json

import numpy as np
import pytest

import ggk
from conftest import SOURCE, run_ggk


@pytest.fixture
def setup(maze_path, tmp_path):
    maze = ggk.load_maze(maze_path)
    samples = ggk.sample(maze, walks=20, length=300, seed=1)
    path = tmp_path / "samples.csv"
    samples.write_csv(str(path))
    return maze, samples, str(path)


@pytest.mark.parametrize("basis,kernels,sigma", [("ggk", 20, 5.0), ("ggk-copy", 10, 9.0),
                                                 ("ogk", 15, 5.0), ("gle", 10, 5.0),
                                                 ("dw", 10, 5.0), ("tabular", 1, 5.0)])
def test_lspi_equals_the_command_line(setup, maze_path, tmp_path, basis, kernels, sigma):
    maze, samples, path = setup
    mine = ggk.lspi(maze, samples, basis=basis, kernels=kernels, sigma=sigma, seed=2)
    weights = tmp_path / "w.csv"
    width = ("--sigma", sigma) if basis in ("ggk", "ggk-copy", "ogk") else ()
    cli = json.loads(run_ggk("lspi", "--domain", "maze:" + maze_path, "--samples", path,
                             "--basis", basis, "--kernels", kernels, *width, "--seed", 2,
                             "--json", "--weights-out", weights))
    for key in ("mse", "fraction_optimal", "fraction_locally_optimal", "iterations",
                "termination", "rank", "fallback_used", "max_abs_weight", "flags", "warnings",
                "fraction_optimal_ceiling", "solver", "nnz", "unsampled_features",
                "basis_nonzeros"):
        assert getattr(mine, key) == cli[key], key
    # JSON writes a non-finite condition estimate (not computed, or a singular A) as null.
    if cli["condition_estimate"] is None:
        assert not np.isfinite(mine.condition_estimate)
    else:
        assert mine.condition_estimate == cli["condition_estimate"]
    with open(weights) as f:
        cli_weights = [float(row["weight"]) for row in csv.DictReader(f)]
    np.testing.assert_array_equal(mine.weights, cli_weights)
    # The policy is greedy in Q-hat: the lowest allowed action within 1e-9 of the best.
    assert mine.q.shape == (maze.num_states, maze.num_actions)
    for s in range(maze.num_states):
        allowed = maze.allowed_actions(s)
        if allowed:
            best = max(mine.q[s, a] for a in allowed)
            assert mine.policy[s] == min(a for a in allowed if mine.q[s, a] >= best - 1e-9)


def test_history_scores_every_iteration(setup):
    maze, samples, _ = setup
    result = ggk.lspi(maze, samples, kernels=10, sigma=5.0, history=True)
    assert len(result.history) == result.iterations
    assert result.history[-1]["fraction_optimal"] == result.fraction_optimal
    assert all(h["weight_change"] >= 0 for h in result.history)


def test_tune_equals_ggk_tune(setup, maze_path):
    maze, samples, path = setup
    mine = ggk.tune(maze, samples, kernels=10, sigma=5.0, seed=1, rounds=2)
    cli = json.loads(run_ggk("tune", "--domain", "maze:" + maze_path, "--samples", path,
                             "--kernels", 10, "--sigma", 5.0, "--seed", 1, "--rounds", 2, "--json"))
    assert mine.sigmas[0] == cli["sigma"]
    assert 0.25 <= mine.sigmas[0] <= 30.0
    assert mine.fraction_optimal == cli["fraction_optimal"]
    assert mine.evaluations == cli["evaluations"]


def test_tune_with_compact_support_equals_ggk_tune(setup, maze_path):
    maze, samples, path = setup
    mine = ggk.tune(maze, samples, kernels=10, seed=1, support=2)
    cli = json.loads(run_ggk("tune", "--domain", "maze:" + maze_path, "--samples", path,
                             "--kernels", 10, "--seed", 1, "--support", 2, "--json"))
    assert cli["support"] == 2
    assert mine.sigmas[0] == cli["sigma"]
    assert mine.fraction_optimal == cli["fraction_optimal"]
    # The kept run is lspi(support=2) at the tuned width.
    at = ggk.lspi(maze, samples, kernels=10, sigma=mine.sigmas[0], seed=1, support=2)
    np.testing.assert_array_equal(at.weights, mine.weights)
    with pytest.raises(ValueError, match="policy-value with one width only"):
        ggk.tune(maze, samples, kernels=10, support=2, objective="cv-td")
    with pytest.raises(ValueError, match="must be a number > 0"):
        ggk.tune(maze, samples, kernels=10, support=-1)


def test_per_kernel_refinement_equals_ggk_tune(setup, maze_path):
    maze, samples, path = setup
    mine = ggk.tune(maze, samples, kernels=10, seed=1, per_kernel=True, refine_objective="mspbe")
    cli = json.loads(run_ggk("tune", "--domain", "maze:" + maze_path, "--samples", path,
                             "--kernels", 10, "--seed", 1, "--per-kernel",
                             "--refine-objective", "mspbe", "--json"))
    assert len(mine.refined_sigmas) == 10
    assert mine.refined == cli["refined"]
    assert mine.refined_score == cli["refined_score"]
    assert mine.fraction_optimal == cli["fraction_optimal"]
    if mine.refined:
        assert list(mine.sigmas) == cli["sigmas"] == list(mine.refined_sigmas)
    with pytest.raises(ValueError, match="policy-value"):
        ggk.tune(maze, samples, kernels=10, per_kernel=True, refine_objective="policy-value")


def test_run_experiment_writes_the_command_lines_tables(tmp_path):
    config = tmp_path / "tiny.json"
    config.write_text(json.dumps({
        "name": "tiny", "domain": "maze:" + str(SOURCE / "data" / "mazes" / "sutton.txt"),
        "walks": 4, "length": 100, "trials": 3, "seed": 2,
        "methods": [{"name": "GGK", "basis": "ggk", "sigma": [2, 5], "kernels": [4, 8]}]}))
    rows = ggk.run_experiment(str(config), jobs=2, out=str(tmp_path / "py"))
    assert len(rows) == 4 and rows[0]["trials"] == 3
    run_ggk("experiment", config, "--jobs", 1, "--out", tmp_path / "cli")

    def table(folder):
        with open(folder / "summary.csv") as f:
            return [{k: v for k, v in row.items() if not k.endswith("ms_mean")}
                    for row in csv.DictReader(f)]

    assert table(tmp_path / "py") == table(tmp_path / "cli")
    first = table(tmp_path / "py")[0]
    assert float(first["fraction_optimal_mean"]) == rows[0]["fraction_optimal_mean"]


def test_errors_carry_the_command_lines_message(setup):
    maze, samples, _ = setup
    with pytest.raises(ValueError, match="basis"):
        ggk.lspi(maze, samples, basis="wavelets")
    with pytest.raises(ValueError, match="gamma"):
        ggk.lspi(maze, samples, gamma=1.5)
    outside = ggk.SampleSet(s=[0], a=[0], r=[0.0], s_next=[99], absorbing=[False])
    with pytest.raises(ValueError, match="99"):
        ggk.lspi(maze, outside)
    with pytest.raises(ValueError, match="objective"):
        ggk.tune(maze, samples, objective="luck")
    with pytest.raises(FileNotFoundError):
        ggk.run_experiment("/nonexistent/config.json")


def test_the_arm_loads_and_learns_as_on_the_command_line(source):
    arm_path = str(source / "data" / "arm" / "paper.json")
    arm = ggk.load_domain("arm:" + arm_path)
    assert arm.coordinate_names == ["theta1", "theta2"]
    samples = ggk.sample(arm, walks=5, length=200, seed=2)
    mine = ggk.lspi(arm, samples, kernels=10, sigma=10.0, seed=2)
    cli = json.loads(run_ggk("lspi", "--domain", "arm:" + arm_path, "--walks", 5, "--length", 200,
                             "--seed", 2, "--kernels", 10, "--sigma", 10, "--json"))
    assert mine.success_rate == cli["success_rate"]
    assert mine.fraction_optimal == cli["fraction_optimal"]
    assert 0.0 <= mine.success_rate <= 1.0 and mine.test_starts > 0
    maze = ggk.load_maze(str(source / "data" / "mazes" / "sutton.txt"))
    assert np.isnan(ggk.lspi(maze, ggk.sample(maze, 2, 50, 1), kernels=4).success_rate)


def test_compact_support_equals_the_command_line(setup, maze_path, tmp_path):
    maze, samples, path = setup
    mine = ggk.lspi(maze, samples, basis="ggk", kernels=20, sigma=3.0, seed=2, support=2.0)
    weights = tmp_path / "w.csv"
    cli = json.loads(run_ggk("lspi", "--domain", "maze:" + maze_path, "--samples", path,
                             "--basis", "ggk", "--kernels", 20, "--sigma", 3.0, "--seed", 2,
                             "--support", 2.0, "--json", "--quiet", "--weights-out", weights))
    assert cli["support"] == 2.0
    assert mine.solver == cli["solver"] and mine.solver.startswith("sparse-")
    assert mine.basis_nonzeros == cli["basis_nonzeros"] < maze.num_states * 20
    with open(weights) as f:
        cli_weights = [float(row["weight"]) for row in csv.DictReader(f)]
    np.testing.assert_array_equal(mine.weights, cli_weights)
    with pytest.raises(ValueError, match="support"):
        ggk.lspi(maze, samples, basis="ggk", support=0)
    with pytest.raises(ValueError, match="compact support"):
        ggk.lspi(maze, samples, basis="gle", kernels=5, support=2.0)
