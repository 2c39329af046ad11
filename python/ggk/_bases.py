"""Continuous-state bases researchers compare geodesic kernels with (docs/bases-comparison.md):
the Fourier basis, tile coding, polynomials and an RBF grid, each on states scaled into a box
[low, high], and a user's own basis as a callable. Each has features(X) and goes to
ggk.lspi_continuous(samples, basis=...)."""

import numpy as np

from . import _ggk


def _box(low, high):
    low = [float(x) for x in np.atleast_1d(np.asarray(low, dtype=float))]
    high = [float(x) for x in np.atleast_1d(np.asarray(high, dtype=float))]
    if len(low) != len(high):
        raise ValueError(f"low has {len(low)} components and high {len(high)}: one each per state "
                         "component")
    return low, high


def _counts(value):
    counts = [int(x) for x in np.atleast_1d(value)]
    return "x".join(str(c) for c in counts)


class _PeerBasis:
    """A peer family on [low, high]: its C++ basis, features(X) and the spec string."""

    def __init__(self, spec, low, high):
        self.low, self.high = _box(low, high)
        self._basis = _ggk._peer_basis(spec, self.low, self.high)

    @property
    def spec(self):
        """The family with every parameter, as `ggk lspi --basis` and configs take it."""
        return self._basis.spec

    @property
    def num_features(self):
        return self._basis.num_features

    @property
    def dimension(self):
        return self._basis.dimension

    def features(self, X, threads=1):
        """The t x p features of the rows of X (a t x d array, or one state of d numbers)."""
        return self._basis._dense(np.asarray(X, dtype=float), int(threads))

    def __repr__(self):
        return f"<ggk basis {self.spec} on {self.dimension}-d states, {self.num_features} features>"


class FourierBasis(_PeerBasis):
    """cos(pi c . x~) over every integer vector c in {0..order}^d (coupling "full", in the order of
    itertools.product) or over c = 0 and j e_k, j = 1..order (coupling "independent"), with
    x~ = (x - low) / (high - low). Konidaris, Osentoski and Thomas (2011)."""

    def __init__(self, order, low, high, coupling="full"):
        super().__init__(f"fourier:order={int(order)},coupling={coupling}", low, high)


class PolynomialBasis(_PeerBasis):
    """prod_k x~_k^alpha_k over exponent vectors of total degree at most `degree` (itertools.product
    order over {0..degree}^d, filtered), x~ = (x - low) / (high - low)."""

    def __init__(self, degree, low, high):
        super().__init__(f"poly:degree={int(degree)}", low, high)


class RbfGrid(_PeerBasis):
    """Gaussians exp(-||x~ - c||^2 / (2 sigma^2)) on a grid of `centers` per component (an int or
    one per component; linspace(0, 1, g)), sigma in the unit cube, a constant first unless
    constant=False."""

    def __init__(self, centers, sigma, low, high, constant=True):
        super().__init__(
            f"rbf-grid:grid={_counts(centers)},sigma={float(sigma)!r},"
            f"constant={'true' if constant else 'false'}", low, high)


class TileCoding(_PeerBasis):
    """`tilings` offset tilings of `tiles` tiles per component (an int or one per component) over
    [low, high], tiles3's offsets ("asymmetric": displacement 1, 3, 5, ...; or "uniform"), an
    optional hash into `hash_size` features (a multiple of tilings). features(X) is a
    scipy.sparse CSR matrix with exactly `tilings` entries of 1 per row."""

    def __init__(self, tilings, tiles, low, high, offsets="asymmetric", hash_size=None):
        super().__init__(
            f"tiles:tilings={int(tilings)},tiles={_counts(tiles)},offsets={offsets},"
            f"hash_size={0 if hash_size is None else int(hash_size)}", low, high)

    def features(self, X, threads=1):
        """The t x p features of the rows of X as a scipy.sparse CSR matrix (tilings ones a row)."""
        import scipy.sparse
        data, indices, indptr, shape = self._basis._csr(np.asarray(X, dtype=float), int(threads))
        return scipy.sparse.csr_matrix((data, indices, indptr), shape=shape)


def _as_basis(basis, samples):
    """The C++ basis behind `basis`: a peer basis object, a ggk.ContinuousBasis, or a callable
    features(X) -> t x p array or scipy.sparse matrix (its p is read from one call on the
    samples' first state)."""
    if isinstance(basis, _PeerBasis):
        return basis._basis
    if isinstance(basis, _ggk.ContinuousBasis):
        return basis
    if callable(basis):
        probe = basis(np.asarray(samples.s[:1], dtype=float))
        sparse = hasattr(probe, "tocsr")
        shape = probe.shape
        if len(shape) != 2 or shape[0] != 1:
            raise ValueError(f"basis(X) returned shape {shape} for one state; it must return a "
                             "t x p matrix")
        name = getattr(basis, "__name__", type(basis).__name__)
        return _ggk._callable_basis(basis, samples.dimension, int(shape[1]), sparse, str(name))
    raise ValueError(f"basis {basis!r} is not 'ggk', 'ogk', a peer spec, a basis object or a "
                     "callable")
