# Benchmarks; not tests. raster_bench needs Google Benchmark (built when it is found).
find_package(benchmark CONFIG QUIET)
if(benchmark_FOUND)
  add_executable(raster_bench raster_bench.cpp)
  target_compile_options(raster_bench PRIVATE ${SOFTGL_WARNINGS})
  target_link_libraries(raster_bench PRIVATE softgl_impl benchmark::benchmark)
endif()

# The scenes of the performance comparison (bench/run_scenes.py, bench/callgrind_costs.sh):
# built against Mesa's headers and libOSMesa.so.8 only, so that the same binary runs on Mesa
# and, with LD_LIBRARY_PATH=<build>/lib, on softgl. Built, never timed by ctest.
find_library(SOFTGL_MESA_OSMESA NAMES libOSMesa.so.8 OSMesa
             PATHS /usr/lib/x86_64-linux-gnu NO_DEFAULT_PATH)
if(SOFTGL_MESA_OSMESA AND EXISTS /usr/include/GL/osmesa.h)
  add_executable(softgl-bench-scenes bench_scenes.cpp scenes.cpp
                                     ${CMAKE_SOURCE_DIR}/demos/gear_geometry.cpp)
  target_compile_options(softgl-bench-scenes PRIVATE ${SOFTGL_WARNINGS})
  target_link_libraries(softgl-bench-scenes PRIVATE ${SOFTGL_MESA_OSMESA})
else()
  message(STATUS "Mesa's OSMesa not found: softgl-bench-scenes is not built")
endif()
