#!/usr/bin/python3
"""ggk.shortest_paths against scipy.sparse.csgraph.dijkstra, side by side in one process
(issue 14's target: at least 3x faster for one source on a 1e6-node grid).

  PYTHONPATH=build/python /usr/bin/python3 benchmarks/python/shortest_paths_vs_scipy.py [--side 1000]

The graph: a side x side 4-neighbour grid with integer weights 1..100 drawn with numpy (seed 7),
built here with scipy, independently of ggk's own generators. Each repetition takes a fresh
random source and times both, alternating; both get the same CSR matrix and the results are
checked equal. ggk runs one thread (threads=1), as scipy does.
"""
import argparse
import statistics
import time

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import dijkstra

import ggk


def grid(side, seed):
    rng = np.random.default_rng(seed)
    n = side * side
    ids = np.arange(n).reshape(side, side)
    tails = np.concatenate([ids[:, :-1].ravel(), ids[:-1, :].ravel()])
    heads = np.concatenate([ids[:, 1:].ravel(), ids[1:, :].ravel()])
    weights = rng.integers(1, 101, tails.size).astype(np.float64)
    rows = np.concatenate([tails, heads])
    columns = np.concatenate([heads, tails])
    return sp.csr_matrix((np.concatenate([weights, weights]), (rows, columns)), shape=(n, n))


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--side", type=int, default=1000)
    parser.add_argument("--repetitions", type=int, default=5)
    parser.add_argument("--engines", default="binary,binary-lazy,fibonacci")
    args = parser.parse_args()
    matrix = grid(args.side, 7)
    start = time.perf_counter()
    graph = ggk.Graph.from_scipy(matrix)
    print(f"{graph.num_nodes} nodes, {graph.num_arcs} arcs; Graph.from_scipy "
          f"{1e3 * (time.perf_counter() - start):.0f} ms")
    rng = np.random.default_rng(11)
    engines = args.engines.split(",")
    times = {name: [] for name in ["scipy"] + engines}
    for _ in range(args.repetitions):
        source = int(rng.integers(graph.num_nodes))
        start = time.perf_counter()
        theirs = dijkstra(matrix, directed=True, indices=source)
        times["scipy"].append(time.perf_counter() - start)
        for engine in engines:
            start = time.perf_counter()
            mine = ggk.shortest_paths(graph, [source], engine=engine, threads=1)[0]
            times[engine].append(time.perf_counter() - start)
            if not np.array_equal(mine, theirs):
                raise SystemExit(f"{engine}: distances differ from scipy's")
    scipy_ms = 1e3 * statistics.median(times["scipy"])
    print(f"scipy dijkstra: median {scipy_ms:.1f} ms per source")
    for engine in engines:
        ms = 1e3 * statistics.median(times[engine])
        print(f"ggk {engine}: median {ms:.1f} ms, {scipy_ms / ms:.2f}x faster than scipy")


if __name__ == "__main__":
    main()
