"""Graph <-> scipy.sparse, with scipy.sparse.csgraph's conventions (numpy and scipy are imported
when used, so that `import ggk` needs neither)."""


def _from_scipy(matrix):
    """A Graph from a square matrix: entry (i, j) is an arc i -> j with that weight, as in
    scipy.sparse.csgraph with directed=True.

    A sparse matrix's every stored entry is an arc (an explicitly stored 0 is an arc of weight 0,
    as csgraph reads sparse input); a dense array's zeros are missing arcs (as csgraph reads dense
    input). Diagonal entries are dropped; weights must be finite and >= 0 (ValueError otherwise).
    Entries that repeat a (row, column) pair within a CSR row keep the smallest weight, where
    csgraph would add them."""
    import numpy as np
    import scipy.sparse as sp

    if sp.issparse(matrix):
        csr = sp.csr_matrix(matrix)
    else:
        dense = np.asarray(matrix, dtype=np.float64)
        if dense.ndim != 2:
            raise ValueError(f"Graph.from_scipy: a {dense.ndim}-d array is not an adjacency matrix")
        csr = sp.csr_matrix(dense)
    rows, columns = csr.shape
    if rows != columns:
        raise ValueError(f"Graph.from_scipy: the matrix is {rows} x {columns}, not square")
    from ._ggk import Graph

    return Graph._from_csr(rows, np.asarray(csr.indptr, dtype=np.int64),
                           np.asarray(csr.indices, dtype=np.int64),
                           np.asarray(csr.data, dtype=np.float64))


def _to_scipy(self):
    """The graph as a scipy.sparse.csr_matrix (num_nodes x num_nodes, entry (u, v) the weight of
    the arc u -> v): csgraph's dijkstra on it gives ggk's distances."""
    import numpy as np
    import scipy.sparse as sp

    n = self.num_nodes
    return sp.csr_matrix((np.array(self.weights), np.array(self.heads, dtype=np.int64),
                          np.array(self.offsets, dtype=np.int64)), shape=(n, n))
