ggk_add_module(graph DEPENDS ggk::core)
