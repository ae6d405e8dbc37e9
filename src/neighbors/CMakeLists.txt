tfsph_library(neighbors SOURCES active_prefix.cpp neighbor_list.cpp cell_grid.cpp cell_list.cpp cross_neighbors.cpp DEPENDS tfsph_core)
