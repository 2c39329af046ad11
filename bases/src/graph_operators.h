#pragma once
// Private: the symmetrised adjacency of a graph and the operators built on it.

#include <Eigen/SparseCore>
#include <string>

#include "ggk/graph/graph.h"

namespace ggk::internal {

/// W: the 0/1 adjacency of the symmetrised graph (an arc in either direction links both nodes).
Eigen::SparseMatrix<double> SymmetrizedAdjacency(const Graph& graph);

/// D - W, or with `normalized` I - D^-1/2 W D^-1/2 (L_ii = 0 for isolated nodes).
Eigen::SparseMatrix<double> Laplacian(const Graph& graph, bool normalized);

/// T = D^-1/2 W D^-1/2 (rows and columns of isolated nodes are zero).
Eigen::SparseMatrix<double> NormalizedAdjacency(const Graph& graph);

/// Sylvester's law of inertia: the number of eigenvalues of the symmetric `matrix` below x, the
/// number of negative pivots of a sparse LDL^T factorisation of matrix - x I. -1 when the
/// factorisation (without pivoting, so possibly unstable on an indefinite matrix) fails or meets
/// a pivot too small to trust.
int EigenvaluesBelow(const Eigen::SparseMatrix<double>& matrix, double x);

/// The smallest eigenpairs of a sparse symmetric positive semi-definite L by shift-invert
/// Lanczos around `shift` (< 0), with deflation passes until no eigenvalue below the count-th is
/// missing. Returns false with a message when a pass fails. Bit for bit the same for any
/// `num_threads` (0: all). `spectra_first_pass`: the first pass by Spectra's SymEigsShiftSolver
/// instead, for comparisons. Kept in its own translation unit: one Spectra instantiation costs
/// about 11 s of compile time.
bool SmallestEigenpairs(const Eigen::SparseMatrix<double>& laplacian, int count, double shift,
                        double tolerance, int max_iterations, int num_threads,
                        bool spectra_first_pass, Eigen::VectorXd* values, Eigen::MatrixXd* vectors,
                        std::string* message);

}  // namespace ggk::internal
