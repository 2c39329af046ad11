ggk_add_module(graph
  SOURCES
    src/bounded_search.cc
    src/components.cc
    src/dimacs.cc
    src/discretization.cc
    src/edge_support.cc
    src/fibonacci_heap.cc
    src/graph.cc
    src/graph_file.cc
    src/graph_method.cc
    src/knn_graph.cc
    src/landmark_index.cc
    src/matrix_market.cc
    src/node_pairs.cc
    src/point_index.cc
    src/sample_graph.cc
    src/shortest_path_engine.cc
    src/shortest_path_tree.cc
    src/unit_split.cc
  DEPENDS ggk::core Threads::Threads
  PRIVATE_DEPENDS nanoflann::nanoflann)
# The graph file readers the fuzz harnesses reach (tests/fuzz), not the engines.
ggk_fuzz_coverage(ggk_graph SOURCES src/dimacs.cc src/matrix_market.cc src/node_pairs.cc
  src/graph_file.cc)
