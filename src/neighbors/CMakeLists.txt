tfsph_library(neighbors SOURCES cell_list.cpp DEPENDS tfsph_core)
