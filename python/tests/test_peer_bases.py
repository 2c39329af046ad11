"""The peer bases (Fourier, tile coding, polynomial, RBF grid) against numpy formulas and tiles3's
coordinate rule, and LSPI with them and with a user's own callable basis."""
import itertools
import math

import numpy as np
import pytest
import scipy.sparse

import ggk

LOW = np.array([-1.2, -0.07])
HIGH = np.array([0.5, 0.07])


def states(n, seed, margin=0.0):
    rng = np.random.default_rng(seed)
    width = HIGH - LOW
    return LOW - margin * width + (1 + 2 * margin) * width * rng.random((n, 2))


@pytest.mark.parametrize("order", [0, 1, 3])
def test_fourier_full_is_cos_pi_c_dot_x_over_itertools_product(order):
    basis = ggk.FourierBasis(order, LOW, HIGH)
    X = states(64, 1)
    x = (X - LOW) / (HIGH - LOW)
    C = np.array(list(itertools.product(range(order + 1), repeat=2)))
    np.testing.assert_allclose(basis.features(X), np.cos(np.pi * x @ C.T), rtol=0, atol=1e-12)
    assert basis.num_features == (order + 1) ** 2


def test_fourier_independent_has_one_frequency_per_component():
    basis = ggk.FourierBasis(4, [0, 0, 0], [1, 2, 3], coupling="independent")
    X = np.random.default_rng(2).random((10, 3)) * [1, 2, 3]
    x = X / [1, 2, 3]
    C = [np.zeros(3)] + [j * np.eye(3)[k] for k in range(3) for j in range(1, 5)]
    np.testing.assert_allclose(basis.features(X), np.cos(np.pi * x @ np.array(C).T), atol=1e-12)


def test_polynomial_is_every_monomial_of_total_degree_at_most_n():
    basis = ggk.PolynomialBasis(3, LOW, HIGH)
    X = states(30, 3, margin=0.2)
    x = (X - LOW) / (HIGH - LOW)
    alphas = [a for a in itertools.product(range(4), repeat=2) if sum(a) <= 3]
    expected = np.column_stack([x[:, 0] ** a * x[:, 1] ** b for a, b in alphas])
    np.testing.assert_allclose(basis.features(X), expected, rtol=1e-13, atol=1e-14)


def test_rbf_grid_is_a_constant_and_gaussians_on_linspace_centers():
    basis = ggk.RbfGrid([4, 3], 0.2, LOW, HIGH)
    X = states(25, 4)
    x = (X - LOW) / (HIGH - LOW)
    centers = np.array(list(itertools.product(np.linspace(0, 1, 4), np.linspace(0, 1, 3))))
    d2 = ((x[:, None, :] - centers[None, :, :]) ** 2).sum(axis=2)
    expected = np.column_stack([np.ones(len(X)), np.exp(-d2 / (2 * 0.2 ** 2))])
    np.testing.assert_allclose(basis.features(X), expected, atol=1e-13)
    assert ggk.RbfGrid(3, 0.5, LOW, HIGH, constant=False).num_features == 9


def tiles3_coordinates(floats, numtilings):
    """Sutton's tiles3.py, its coordinate tuples (the IHT maps them to indices in order of first
    use): floats are already scaled so that one unit is one tile."""
    qfloats = [math.floor(f * numtilings) for f in floats]
    out = []
    for tiling in range(numtilings):
        coords = [tiling]
        b = tiling
        for q in qfloats:
            coords.append((q + b) // numtilings)
            b += tiling * 2
        out.append(tuple(coords))
    return out


def test_tile_coding_partitions_are_tiles3s():
    tilings, tiles = 8, [10, 6]
    coding = ggk.TileCoding(tilings, tiles, LOW, HIGH)
    X = states(400, 5)
    F = coding.features(X)
    assert scipy.sparse.issparse(F) and F.shape == (400, tilings * 11 * 7)
    counts = np.diff(F.indptr)
    assert (counts == tilings).all() and (F.data == 1.0).all()
    # Two states share a feature in tiling t exactly when tiles3 gives them the same tuple there.
    coords = [tiles3_coordinates((x - LOW) / (HIGH - LOW) * tiles, tilings) for x in X]
    rows = [F.indices[F.indptr[i]:F.indptr[i + 1]] for i in range(len(X))]
    for i in range(0, 400, 7):
        for j in range(1, 400, 11):
            for t in range(tilings):
                assert (rows[i][t] == rows[j][t]) == (coords[i][t] == coords[j][t]), (i, j, t)


def test_tile_coding_hashed_keeps_t_distinct_entries_per_row():
    coding = ggk.TileCoding(4, 20, LOW, HIGH, hash_size=4 * 64)
    F = coding.features(states(300, 6, margin=0.1))
    assert F.shape[1] == 256
    for i in range(300):
        row = F.indices[F.indptr[i]:F.indptr[i + 1]]
        assert len(set(row)) == 4 and sorted(row // 64) == [0, 1, 2, 3]
    with pytest.raises(ValueError, match="multiple"):
        ggk.TileCoding(4, 20, LOW, HIGH, hash_size=250)


def test_bad_parameters_name_the_rule():
    with pytest.raises(ValueError, match="order"):
        ggk.FourierBasis(-1, LOW, HIGH)
    with pytest.raises(ValueError, match="low < high"):
        ggk.PolynomialBasis(2, [0, 1], [1, 1])
    with pytest.raises(ValueError, match="components"):
        ggk.PolynomialBasis(2, [0, 1], [1])
    with pytest.raises(ValueError, match="coupling"):
        ggk.FourierBasis(2, LOW, HIGH, coupling="some")


def mountain_car_samples(seed=1):
    env = ggk.make("mountain-car", seed=seed)
    return ggk.collect(env, episodes=40, steps=200, seed=seed), env


def test_lspi_takes_every_peer_basis_and_a_users_callable():
    samples, env = mountain_car_samples()
    low, high = env.observation_space.low, env.observation_space.high
    fourier = ggk.FourierBasis(3, low, high)
    runs = {
        "fourier": ggk.lspi_continuous(samples, basis=fourier),
        "tiles": ggk.lspi_continuous(samples, basis=ggk.TileCoding(4, 6, low, high)),
        "spec": ggk.lspi_continuous(samples, basis="poly:degree=2"),
        # The same Fourier functions written by a user in numpy: the same weights.
        "callable": ggk.lspi_continuous(
            samples, basis=lambda X: np.cos(np.pi * ((X - low) / (high - low)) @ np.array(
                list(itertools.product(range(4), repeat=2))).T)),
        "sparse callable": ggk.lspi_continuous(
            samples, basis=lambda X: scipy.sparse.csr_matrix(
                ggk.TileCoding(4, 6, low, high).features(X))),
    }
    for name, run in runs.items():
        assert run.iterations >= 1, name
        q = run.model.q(samples.s[:5])
        assert q.shape == (5, 3) and np.isfinite(q).all(), name
    # Same functions up to rounding; LSTD-Q is ill-conditioned on random-walk samples (the weights
    # move with the last bits), so Q-hat at the samples is what must agree.
    q_user = runs["callable"].model.q(samples.s)
    q_ours = runs["fourier"].model.q(samples.s)
    assert np.abs(q_user - q_ours).max() <= 1e-6 * np.abs(q_ours).max()
    np.testing.assert_allclose(runs["sparse callable"].model.weights,
                               runs["tiles"].model.weights, rtol=1e-9, atol=1e-9)
    assert runs["spec"].model.spec == "poly:degree=2"
    assert runs["fourier"].model.basis == "fourier" and runs["fourier"].model.sigma is None
    with pytest.raises(ValueError, match="state_scale"):
        ggk.lspi_continuous(samples, basis=fourier, state_scale=[1, 1])


def test_peer_models_round_trip(tmp_path):
    samples, env = mountain_car_samples(2)
    run = ggk.lspi_continuous(samples, basis=ggk.TileCoding(8, 8, env.observation_space.low,
                                                            env.observation_space.high))
    run.model.save(str(tmp_path / "tiles.json"))
    back = ggk.ContinuousModel.load(str(tmp_path / "tiles.json"))
    X = states(200, 7, margin=0.1)
    np.testing.assert_array_equal(back.q(X), run.model.q(X))
    assert back.spec == run.model.spec


def test_the_own_basis_example_runs(source):
    import re
    import subprocess
    import sys

    done = subprocess.run([sys.executable, str(source / "docs" / "examples" / "own_basis.py")],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    for name in ("fourier (ggk)", "fourier (mine)", "tiles", "ggk"):
        assert name in done.stdout
    difference = float(re.search(r"against mine: (\S+)", done.stdout).group(1))
    assert difference < 1e-6, done.stdout


def test_run_basis_rows_join_the_configs_table(source, tmp_path):
    """A user's callable through a config's protocol: the same rows as the runner's own peer
    basis of the same functions (samples, test and MSE are the runner's)."""
    import csv
    import io
    import json

    config = json.load(open(source / "data" / "experiments" / "bases" / "mountain-car.json"))
    config["domain"] = "mountain-car:" + str(source / "data" / "classic" / "mountain-car-anywhere.json")
    config["methods"] = [{"name": "Fourier", "basis": "fourier:order=2", "ridge": 0.001}]
    config["walks"], config["trials"], config["quick_trials"] = 40, 2, 2
    config["reference_resolution"] = [41, 41]
    path = tmp_path / "c.json"
    path.write_text(json.dumps(config))
    ggk.run_experiment(str(path), out=str(tmp_path / "out"), quick=True)
    theirs = list(csv.DictReader(open(tmp_path / "out" / "trials.csv")))
    env = ggk.make("mountain-car", seed=0)
    low, high = env.observation_space.low, env.observation_space.high
    C = np.array(list(itertools.product(range(3), repeat=2)))
    text = ggk.run_basis(path, "Mine", lambda X: np.cos(np.pi * ((X - low) / (high - low)) @ C.T),
                         quick=True, out=tmp_path / "extra-Mine.csv")
    ours = list(csv.DictReader(io.StringIO(text)))
    assert (tmp_path / "extra-Mine.csv").read_text() == text
    assert len(ours) == len(theirs) == 2
    for a, b in zip(ours, theirs):
        assert a["method"] == "Mine" and a["kernels"] == b["kernels"] == "9"
        assert a["trial"] == b["trial"] and a["walks"] == b["walks"]
        assert abs(float(a["test_score"]) - float(b["test_score"])) <= 1e-9 * abs(float(b["test_score"])) + 1e-9
        assert abs(float(a["mse"]) - float(b["mse"])) <= 1e-6 * float(b["mse"])
