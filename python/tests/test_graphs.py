"""Graphs and shortest paths against scipy.sparse.csgraph."""
import gc

import numpy as np
import pytest
import scipy.sparse as sp
from scipy.sparse.csgraph import dijkstra

import ggk

ENGINES = ["naive", "binary", "binary-lazy", "fibonacci", "alt"]


def random_graph(n, density, seed, integer=False):
    rng = np.random.default_rng(seed)
    m = sp.random(n, n, density=density, format="csr", random_state=rng,
                  data_rvs=lambda k: rng.integers(1, 20, k).astype(float) if integer
                  else rng.uniform(0.1, 10.0, k))
    m = sp.csr_matrix(m - sp.diags(m.diagonal()))  # no self-loops
    m.eliminate_zeros()
    return m


@pytest.mark.parametrize("seed", [1, 2, 3])
@pytest.mark.parametrize("engine", ENGINES)
def test_distances_equal_scipy_dijkstra(seed, engine):
    matrix = random_graph(300, 0.01, seed)
    graph = ggk.Graph.from_scipy(matrix)
    sources = np.array([0, 7, 150, 299])
    mine = ggk.shortest_paths(graph, sources, engine=engine)
    theirs = dijkstra(matrix, directed=True, indices=sources)
    assert mine.shape == (4, 300) and mine.dtype == np.float64
    np.testing.assert_array_equal(np.isinf(mine), np.isinf(theirs))
    finite = np.isfinite(theirs)
    assert finite.sum() > 4  # the graphs have reachable nodes besides the sources
    np.testing.assert_allclose(mine[finite], theirs[finite], rtol=1e-12, atol=0)


def test_bfs_on_unit_weights_and_threads_do_not_change_results():
    matrix = random_graph(400, 0.008, 7)
    matrix.data[:] = 1.0
    graph = ggk.Graph.from_scipy(matrix)
    assert graph.has_unit_weights
    sources = np.arange(0, 400, 37)
    bfs = ggk.shortest_paths(graph, sources, engine="bfs", threads=1)
    np.testing.assert_array_equal(bfs, dijkstra(matrix, directed=True, indices=sources))
    np.testing.assert_array_equal(bfs, ggk.shortest_paths(graph, sources, engine="bfs", threads=2))


def test_scipy_round_trip_dense_input_and_explicit_zeros():
    matrix = random_graph(50, 0.1, 4)
    graph = ggk.Graph.from_scipy(matrix)
    back = graph.to_scipy()
    assert (back != matrix).nnz == 0
    assert ggk.Graph.from_scipy(back) == graph
    assert ggk.Graph.from_scipy(matrix.toarray()) == graph
    # A stored 0 in a sparse matrix is an arc of weight 0, as csgraph reads it.
    zero = sp.csr_matrix((np.array([0.0, 2.0]), np.array([1, 2]), np.array([0, 2, 2, 2])),
                         shape=(3, 3))
    np.testing.assert_array_equal(ggk.shortest_paths(ggk.Graph.from_scipy(zero), [0]),
                                  dijkstra(zero, directed=True, indices=[0]))


def test_graph_from_samples_and_files(maze_path, tmp_path):
    maze = ggk.load_maze(maze_path)
    samples = ggk.sample(maze, walks=10, length=100, seed=2)
    graph = ggk.Graph.from_samples(samples, maze.num_states)
    edges = {(int(u), int(v)) for u, v in zip(samples.s, samples.s_next) if u != v}
    edges |= {(v, u) for u, v in edges}
    csr = graph.to_scipy()
    assert {(int(u), int(v)) for u, v in zip(*csr.nonzero())} == edges
    assert np.all(csr.data == 1.0)
    directed = ggk.Graph.from_samples(samples, maze.num_states, directed=True)
    assert directed.num_arcs < graph.num_arcs
    for name in ("g.mtx", "g.gr"):
        graph.write(str(tmp_path / name))
        assert ggk.Graph.read(str(tmp_path / name)) == graph


def test_views_keep_the_graph_alive():
    graph = ggk.Graph.from_scipy(random_graph(100, 0.05, 5))
    offsets, heads, weights = graph.offsets, graph.heads, graph.weights
    expected = (offsets.copy(), heads.copy(), weights.copy())
    assert not weights.flags.writeable
    del graph
    gc.collect()
    for view, copy in zip((offsets, heads, weights), expected):
        np.testing.assert_array_equal(view, copy)
    distances = ggk.shortest_paths(ggk.Graph.from_scipy(random_graph(30, 0.2, 6)), [0])
    gc.collect()
    assert distances.shape == (1, 30) and distances[0, 0] == 0.0


def test_bad_graphs_and_queries_raise_value_errors():
    with pytest.raises(ValueError, match="not square"):
        ggk.Graph.from_scipy(sp.csr_matrix(np.ones((2, 3))))
    negative = sp.csr_matrix(np.array([[0.0, -1.0], [0.0, 0.0]]))
    with pytest.raises(ValueError, match="-1"):
        ggk.Graph.from_scipy(negative)
    graph = ggk.Graph.from_scipy(random_graph(10, 0.3, 1))
    with pytest.raises(ValueError, match="source 10 is outside"):
        ggk.shortest_paths(graph, [10])
    with pytest.raises(ValueError, match="engine"):
        ggk.shortest_paths(graph, [0], engine="magic")
    with pytest.raises(ValueError, match="states 0 -> 9"):
        ggk.Graph.from_samples(ggk.SampleSet(s=[0], a=[0], r=[0.0], s_next=[9], absorbing=[False]),
                               5)
