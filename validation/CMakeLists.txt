ggk_add_module(validation DEPENDS ggk::solvers)
