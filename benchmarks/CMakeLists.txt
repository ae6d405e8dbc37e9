# Kernel benchmarks (Google Benchmark); built with the project, never run by the tests.
# Run: mpirun -n 2 build/benchmarks/bench_engine   (ghost exchange and migration need 2+ ranks)
add_executable(bench_engine bench_engine.cpp)
target_link_libraries(bench_engine PRIVATE tfsph_engine benchmark::benchmark)
# Film pass kernels, one rank: build/benchmarks/bench_film
add_executable(bench_film bench_film.cpp)
target_link_libraries(bench_film PRIVATE tfsph_film tfsph_neighbors benchmark::benchmark)
target_include_directories(bench_film PRIVATE ${PROJECT_SOURCE_DIR}/tests/film)  # film_pass_arrays.hpp
