tfsph_library(neighbors SOURCES cell_grid.cpp cell_list.cpp cross_neighbors.cpp DEPENDS tfsph_core)
