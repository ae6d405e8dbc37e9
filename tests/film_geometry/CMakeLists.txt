# Film geometry tests (normals, height, curvature) and the full-size curvature validation driver
# (tools/validate_curvature.py runs it). The film geometry sources are part of tfsph_film.
add_library(curvature_pipeline STATIC curvature_pipeline.cpp)
target_link_libraries(curvature_pipeline PUBLIC tfsph_film tfsph_geometry tfsph_neighbors)

add_executable(curvature_validation curvature_validation.cpp)
target_link_libraries(curvature_validation PRIVATE curvature_pipeline)

tfsph_unit_test(test_film_geometry
  SOURCES test_film_normals.cpp test_film_height.cpp test_film_curvature.cpp test_film_rank_independence.cpp
  DEPENDS curvature_pipeline tfsph_film tfsph_geometry tfsph_neighbors)
