ggk_add_module(bases DEPENDS ggk::graph)
