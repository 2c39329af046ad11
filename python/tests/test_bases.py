"""Bases against their formulas computed here with numpy and scipy."""
import gc

import numpy as np
import pytest
from scipy.sparse.csgraph import dijkstra, laplacian

import ggk


@pytest.fixture
def problem(maze_path):
    maze = ggk.load_maze(maze_path)
    samples = ggk.sample(maze, walks=20, length=300, seed=1)
    return maze, ggk.Graph.from_samples(samples, maze.num_states)


@pytest.mark.parametrize("sigma", [1.0, 5.0])
def test_geodesic_gaussian_is_exp_of_squared_shortest_paths(problem, sigma):
    maze, graph = problem
    basis = ggk.GeodesicGaussian(maze, graph, kernels=8, sigma=sigma, seed=4)
    centers = basis.centers
    assert len(set(centers)) == 8 and set(maze.goals) <= set(centers)  # goals + uniform
    d = dijkstra(graph.to_scipy(), directed=True, indices=centers)
    np.testing.assert_allclose(basis.values, np.exp(-d.T ** 2 / (2 * sigma ** 2)), rtol=1e-14,
                               atol=0)
    states = np.array([3, 0, 46, 3])
    np.testing.assert_array_equal(basis.features(states), basis.values[states])


def test_ordinary_gaussian_uses_coordinates_and_explicit_centers(problem):
    maze, graph = problem
    basis = ggk.OrdinaryGaussian(maze, graph, kernels=3, sigma=2.0, center_states=[5, 17, 30])
    np.testing.assert_array_equal(basis.centers, [5, 17, 30])
    xy = maze.coordinates()
    squared = ((xy[:, None, :] - xy[None, [5, 17, 30], :]) ** 2).sum(axis=2)
    np.testing.assert_allclose(basis.values, np.exp(-squared / 8.0), rtol=1e-14, atol=0)


def test_laplacian_eigenvectors_against_a_dense_eigensolver(problem):
    maze, graph = problem
    basis = ggk.LaplacianEigen(maze, graph, count=6)
    lap = laplacian(graph.to_scipy().toarray())
    expected = np.linalg.eigvalsh(lap)[:6]
    f = basis.values
    # Each column is an eigenvector of L = D - W, with the 6 smallest eigenvalues.
    rayleigh = np.array([f[:, j] @ lap @ f[:, j] / (f[:, j] @ f[:, j]) for j in range(6)])
    np.testing.assert_allclose(np.sort(rayleigh), expected, atol=1e-8)
    for j in range(6):
        np.testing.assert_allclose(lap @ f[:, j], rayleigh[j] * f[:, j], atol=1e-8)


def test_diffusion_wavelets_and_views(problem):
    maze, graph = problem
    basis = ggk.DiffusionWavelets(maze, graph, count=5)
    assert basis.values.shape == (maze.num_states, 5) and basis.type == "dw"
    values = basis.values
    expected = values.copy()
    del basis
    gc.collect()
    np.testing.assert_array_equal(values, expected)  # the view kept the basis alive


def test_spectral_diffusion_wavelets_span_the_eigenspaces_of_t(problem):
    maze, graph = problem
    w = graph.to_scipy().toarray()
    w = np.maximum(w != 0, (w != 0).T).astype(float)  # the symmetrised 0/1 adjacency
    d = w.sum(axis=1)
    t = w / np.sqrt(np.outer(d, d))
    lam, vectors = np.linalg.eigh(t)
    # V_10: the eigenvectors with |lambda|^512 >= 1e-10, the coarsest scaling functions.
    top = vectors[:, np.abs(lam) ** 512 >= 1e-10]
    count = top.shape[1]
    basis = ggk.DiffusionWavelets(maze, graph, count=count, construction="spectral")
    f = basis.values
    np.testing.assert_allclose(f.T @ f, np.eye(count), atol=1e-10)
    # The same space: each basis lies in the other's span.
    np.testing.assert_allclose(top @ (top.T @ f), f, atol=1e-9)
    np.testing.assert_allclose(f @ (f.T @ top), top, atol=1e-9)
    with pytest.raises(ValueError, match="diffusion wavelet construction"):
        ggk.DiffusionWavelets(maze, graph, count=3, construction="wavelet")


def test_basis_errors(problem):
    maze, graph = problem
    with pytest.raises(ValueError, match="sigma"):
        ggk.GeodesicGaussian(maze, graph, sigma=0.0)
    with pytest.raises(ValueError, match="48"):
        ggk.GeodesicGaussian(maze, graph, kernels=48)
    basis = ggk.GeodesicGaussian(maze, graph, kernels=4)
    with pytest.raises(ValueError, match="state 47 is outside"):
        basis.features([47])
