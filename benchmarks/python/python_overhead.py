#!/usr/bin/python3
"""What calling ggk through Python costs (issue 14's target: at most 10% over the C++ call).

  PYTHONPATH=build/python /usr/bin/python3 benchmarks/python/python_overhead.py [--repetitions R]

One full GGK + LSPI trial on the Sutton maze (20 x 300 samples, 20 kernels, sigma 5): the same
samples, timed in one process, alternating ggk.lspi (Python: argument conversion, the call, the
result's arrays) with the same work timed inside C++ (_time_lspi_in_cpp: the exact solution and
RunTrial). Prints the medians and their ratio.
"""
import argparse
import pathlib
import statistics
import time

import ggk
from ggk import _ggk

ROOT = pathlib.Path(__file__).resolve().parents[2]


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repetitions", type=int, default=200)
    parser.add_argument("--maze", default=str(ROOT / "data" / "mazes" / "sutton.txt"))
    parser.add_argument("--kernels", type=int, default=20)
    args = parser.parse_args()
    maze = ggk.load_maze(args.maze)
    samples = ggk.sample(maze, walks=20, length=300, seed=1)
    settings = dict(basis="ggk", kernels=args.kernels, sigma=5.0, seed=1)
    for _ in range(5):  # warm-up
        ggk.lspi(maze, samples, **settings)
    python_ms, cpp_ms = [], []
    for _ in range(args.repetitions):
        start = time.perf_counter()
        ggk.lspi(maze, samples, **settings)
        python_ms.append(1e3 * (time.perf_counter() - start))
        cpp_ms += _ggk._time_lspi_in_cpp(maze, samples, settings["basis"], settings["kernels"],
                                         settings["sigma"], settings["seed"], 0.9, 1)
    p, c = statistics.median(python_ms), statistics.median(cpp_ms)
    print(f"{maze.num_states} states, {len(samples)} samples, {args.kernels} kernels, "
          f"{args.repetitions} alternating runs each")
    print(f"ggk.lspi from Python: median {p:.3f} ms (min {min(python_ms):.3f})")
    print(f"the same work in C++: median {c:.3f} ms (min {min(cpp_ms):.3f})")
    print(f"Python / C++: {p / c:.3f} (overhead {100 * (p / c - 1):+.1f}%)")


if __name__ == "__main__":
    main()
