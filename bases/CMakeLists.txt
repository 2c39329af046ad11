ggk_add_module(bases
  SOURCES
    src/center_selection.cc
    src/continuous_basis.cc
    src/continuous_kernel_basis.cc
    src/coordinate_basis.cc
    src/fourier_basis.cc
    src/peer_basis_spec.cc
    src/polynomial_basis.cc
    src/rbf_grid.cc
    src/state_box.cc
    src/tile_coding.cc
    src/diffusion_wavelet_basis.cc
    src/gaussian_kernel_basis.cc
    src/geodesic_gaussian_basis.cc
    src/graph_operators.cc
    src/kernel_distances.cc
    src/laplacian_eigen_basis.cc
    src/ordinary_gaussian_basis.cc
    src/spectra_eigensolver.cc
    src/thick_restart_lanczos.cc
    src/state_action_basis.cc
    src/state_basis.cc
    src/state_basis_factory.cc
    src/tabular_basis.cc
  DEPENDS ggk::graph
  PRIVATE_DEPENDS Spectra::Spectra)
