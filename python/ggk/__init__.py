"""ggk: geodesic Gaussian kernels for value-function approximation on graphs (Sugiyama et al. 2008).

The C++ library of the `ggk` command line, one import away:

    import ggk
    maze = ggk.load_maze("data/mazes/sutton.txt")
    exact = ggk.solve(maze, gamma=0.9)
    samples = ggk.sample(maze, walks=20, length=300, seed=1)
    result = ggk.lspi(maze, samples, basis="ggk", kernels=20, sigma=5.0, seed=1)
    print(result.fraction_optimal, result.mse)

Arrays cross as numpy arrays; C++ errors become ValueError (bad arguments, bad file contents;
ggk.ParseError for the latter), OSError (files that cannot be read or written) or
ArithmeticError (ggk.NumericalError). Long calls release the GIL. docs/python.md has the tour.
"""

from . import _ggk
from ._ggk import (  # noqa: F401
    ContinuousBasis,
    ContinuousKernels,
    ContinuousModel,
    ContinuousResult,
    ContinuousSampleSet,
    Discretization,
    Domain,
    Graph,
    LspiResult,
    NumericalError,
    ParseError,
    SampleSet,
    Solution,
    StateBasis,
    discretize,
    load_domain,
    run_experiment,
    sample,
    shortest_paths,
    solve,
)
from ._bases import FourierBasis, PolynomialBasis, RbfGrid, TileCoding, _as_basis  # noqa: F401
from ._environments import Box, Discrete, Env, Policy, collect, make  # noqa: F401
from ._graphs import _from_scipy, _to_scipy

__all__ = [
    "Box", "ContinuousBasis", "ContinuousKernels", "ContinuousModel", "ContinuousResult", "ContinuousSampleSet",
    "DiffusionWavelets", "Discrete", "Discretization", "Domain", "Env", "FourierBasis",
    "GeodesicGaussian", "Graph", "LaplacianEigen", "LspiResult", "NumericalError",
    "OrdinaryGaussian", "ParseError", "Policy", "PolynomialBasis", "RbfGrid", "SampleSet", "Solution", "StateBasis", "TileCoding", "collect", "discretize", "load_domain",
    "load_maze", "lspi", "lspi_continuous", "make", "run_experiment", "sample", "shortest_paths",
    "run_basis", "solve", "tune",
]

Graph.from_scipy = staticmethod(_from_scipy)
Graph.to_scipy = _to_scipy


def load_maze(path, goal="absorbing"):
    """The maze in the text file `path` ('.' free, '#' wall, 'G' goal; docs/notation.md) as a
    Domain, under the goal convention 'absorbing' (the paper's, default) or 'continuing'."""
    return load_domain("maze:" + str(path), goal)


def _basis(family, domain, graph, count, sigma, centers, seed, center_states, threads):
    states = [] if center_states is None else [int(s) for s in center_states]
    if center_states is not None:
        centers = "explicit"
    return _ggk._make_basis(family, domain, graph, int(count), float(sigma), centers, int(seed),
                            states, int(threads))


def GeodesicGaussian(domain, graph, kernels=10, sigma=5.0, centers="goals-uniform", seed=1,
                     center_states=None, threads=1):
    """Geodesic Gaussian kernels (Eq. 16): exp(-SP(s, c)^2 / (2 sigma^2)) with SP the shortest
    path on `graph` (one node per state of `domain`, for example Graph.from_samples).

    centers: 'goals-uniform' (the paper's GGK), 'uniform', 'evenly-spaced', or explicit
    center_states. Random centers draw from the stream `ggk basis --seed` uses. Returns a
    StateBasis: .values (n x p), .features(states), .centers."""
    return _basis("ggk", domain, graph, kernels, sigma, centers, seed, center_states, threads)


def OrdinaryGaussian(domain, graph, kernels=10, sigma=5.0, centers="goals-uniform", seed=1,
                     center_states=None):
    """Ordinary Gaussian kernels (Eq. 12): exp(-||x(s) - x(c)||^2 / (2 sigma^2)) on the states'
    coordinates. `graph` is used only by centers='evenly-spaced'. Returns a StateBasis."""
    return _basis("ogk", domain, graph, kernels, sigma, centers, seed, center_states, 1)


def LaplacianEigen(domain, graph, count=10):
    """The `count` smoothest eigenvectors of the graph Laplacian (Mahadevan's proto-value
    functions). Returns a StateBasis."""
    return _basis("gle", domain, graph, count, 5.0, "goals-uniform", 1, None, 1)


def DiffusionWavelets(domain, graph, count=10, construction="qr-tree"):
    """`count` diffusion wavelets of Coifman and Maggioni, the most global first (10 levels,
    precision 1e-10). construction: 'qr-tree' (the authors' multiscale QR tree, dense) or
    'spectral' (ggk's sparse construction of the same spaces from eigenvectors of I - T^2, coarse
    levels only; not the paper's algorithm). Returns a StateBasis."""
    return _ggk._make_basis("dw", domain, graph, int(count), 5.0, "goals-uniform", 1, [], 1,
                            construction)


def lspi(domain, samples, basis="ggk", kernels=20, sigma=5.0, seed=1, *, centers="",
         extension="", gamma=0.9, max_iterations=20, solver="auto", ridge=0.0,
         form="fixed-point", rank_tolerance=1e-10, history=False, support=None):
    """Least-squares policy iteration on `samples` of `domain`, scored against the exact
    solution: the run of `ggk lspi --samples FILE --basis B --kernels P --sigma S --seed SEED`
    with the same defaults, so the numbers are equal.

    basis: 'ggk', 'ggk-copy' (GGK': uniform centers, copy), 'ogk', 'gle', 'dw', 'tabular'.
    centers / extension: '' takes the family's default ('goals-uniform'; shift for GGK, copy for
    the others). history=True adds per-iteration records with each iteration's MSE and fraction
    of optimal states. support=C (ogk, ggk) cuts the kernels beyond C sigma, so the features are
    sparse (`ggk lspi --support C`); solver='auto' then picks a sparse back-end, named in
    .solver with .nnz. Returns an LspiResult (weights, q, policy, iterations, termination, mse,
    fraction_optimal, condition_estimate, solver, nnz, flags, warnings, times)."""
    if support is not None and not (isinstance(support, (int, float)) and support > 0):
        raise ValueError(f"support = {support!r} must be a number > 0 (None: full kernels)")
    return _ggk._lspi(domain, samples, basis, int(kernels), float(sigma), int(seed), centers,
                      extension, float(gamma), int(max_iterations), solver, float(ridge), form,
                      float(rank_tolerance), bool(history), 0.0 if support is None else float(support))


def tune(domain, samples, basis="ggk", kernels=20, sigma=5.0, seed=1, *, objective="policy-value",
         rounds=3, per_kernel=False, shrinkage=0.0, folds=5, starts=(1.0, 4.0, 12.0),
         all_starts=False, min_sigma=0.25, max_sigma=30.0, gamma=0.9, refine_objective="cv-td",
         support=None):
    """Width selection (`ggk tune`). The default objective, 'policy-value', searches log sigma
    over [min_sigma, max_sigma], running LSPI at each width tried and scoring its greedy policy by
    its value on the model the samples estimate (docs/tuning.md); .evaluations counts the LSPI
    runs. 'cv-td' (cross-validated TD error), 'mspbe' and 'oracle-mse' (needs V*, for comparison)
    are the Ceres tuner: LSPI at the starting width `sigma`, then up to `rounds` of (tune sigma
    for the current policy by Levenberg-Marquardt, LSPI again). 'policy-value' with per_kernel
    refines the searched width per kernel by Ceres on `refine_objective` and keeps the refinement
    when its greedy policy scores at least as well (.refined, .refined_score, .refined_sigmas).
    `starts` and `all_starts` belong to the Ceres objectives; policy-value has no starts.
    support=C tunes kernels cut beyond C sigma (as in lspi(support=C)); only policy-value with
    one width takes it, since the Ceres objectives differentiate full kernels.
    Returns an LspiResult whose .sigmas holds the tuned widths, with the final run's metrics,
    .evaluations and .tune_ms."""
    if support is not None and not (isinstance(support, (int, float)) and support > 0):
        raise ValueError(f"support = {support!r} must be a number > 0 (None: full kernels)")
    return _ggk._tune(domain, samples, basis, int(kernels), float(sigma), int(seed), objective,
                      int(rounds), bool(per_kernel), float(shrinkage), int(folds),
                      [float(s) for s in starts], bool(all_starts), float(min_sigma),
                      float(max_sigma), float(gamma), str(refine_objective),
                      0.0 if support is None else float(support))


def lspi_continuous(samples, basis="ggk", kernels=100, sigma=1000.0, seed=1, *,
                    discretize="som", gamma=0.9, max_iterations=20, solver="auto", ridge=0.0,
                    form="fixed-point", rank_tolerance=1e-10, threads=1, action_names=None,
                    state_names=None, state_scale=None, graph_method="naive"):
    """The continuous pipeline of paper section 6.2 on a ContinuousSampleSet: discretise the
    states ('som', 'som:RxC' or 'kmeans:K'), build the unit graph from the transitions, put
    `kernels` kernels on random units, and run LSPI with the continuous GGK (Eq. 21) or the OGK.
    The same run as `ggk lspi --continuous-samples FILE` with these settings.

    `state_scale` (one positive number per component, or None) divides every state before the
    pipeline, so that units, kernels and sigma work in scaled coordinates; the model keeps it and
    takes states in the environment's units. For a ggk.make environment the command line's choice
    is env.observation_space.high - env.observation_space.low (sigma is then a fraction of the
    box).

    `graph_method` "split" splits the units that straddle a thin obstacle before the unit graph is
    built (docs/robust-graphs.md); "naive" is the paper's unit graph.

    `basis` is "ggk" or "ogk" (kernels on units), a peer spec string ("fourier:order=5",
    "tiles:tilings=8,tiles=10": the family on the samples' range), a basis object
    (ggk.FourierBasis, ggk.TileCoding, ggk.PolynomialBasis, ggk.RbfGrid on its own [low, high]), or
    a callable features(X) returning a t x p array or scipy.sparse matrix: a user's own basis.
    Basis objects and callables see the states as they are (state_scale does not apply), and
    kernels, sigma, discretize and graph_method apply to ggk and ogk only.

    Returns a ContinuousResult: .model (q(states), act(states), save(path)), the number of
    iterations, flags and warnings (for example samples that never see a reward)."""
    if not isinstance(basis, str):
        if state_scale is not None:
            raise ValueError("state_scale applies to 'ggk', 'ogk' and spec strings; a basis object "
                             "or callable scales states itself")
        return _ggk._lspi_with_basis(samples, _as_basis(basis, samples), float(gamma),
                                     int(max_iterations), solver, float(ridge), form,
                                     float(rank_tolerance), int(threads),
                                     list(action_names or []), list(state_names or []))
    return _ggk._lspi_continuous(samples, basis, int(kernels), float(sigma), discretize, int(seed),
                                 float(gamma), int(max_iterations), solver, float(ridge), form,
                                 float(rank_tolerance), int(threads), list(action_names or []),
                                 list(state_names or []),
                                 [float(x) for x in (state_scale if state_scale is not None else [])],
                                 str(graph_method))


def run_basis(config, name, basis, quick=False, out=None, ridge=None, max_iterations=20):
    """A basis of your own through a continuous experiment config's protocol, so that it joins
    that config's tables (docs/bases-comparison.md): every trial's samples, test and reference MSE
    are the runner's. `basis` is a peer basis object, a ggk.ContinuousBasis or a callable
    features(X) (states in the domain's own units). `ridge` defaults to the config's first
    method's. Returns the rows as CSV text with trials.csv's columns; with `out`, also writes them
    there (atomically). scripts/bases-table merges a task's extra-*.csv files into its table."""
    import json
    import os

    if ridge is None:
        with open(config) as f:
            ridge = float(json.load(f)["methods"][0].get("ridge", 0.0))

    def factory(samples):
        return _as_basis(basis, samples)

    csv = _ggk._run_basis_trials(str(config), str(name), factory, bool(quick), float(ridge),
                                 int(max_iterations))
    if out is not None:
        temporary = str(out) + ".tmp"
        with open(temporary, "w") as f:
            f.write(csv)
            f.flush()
            os.fsync(f.fileno())
        os.replace(temporary, str(out))
    return csv
