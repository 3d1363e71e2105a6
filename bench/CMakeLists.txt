# Benchmarks (Google Benchmark); not tests. Include from the root with
# add_subdirectory(bench) when benchmark is available.
find_package(benchmark CONFIG QUIET)
if(benchmark_FOUND)
  add_executable(raster_bench raster_bench.cpp)
  target_compile_options(raster_bench PRIVATE ${SOFTGL_WARNINGS})
  target_link_libraries(raster_bench PRIVATE softgl_impl benchmark::benchmark)
endif()
