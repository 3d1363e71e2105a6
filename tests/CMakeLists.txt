find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB SOFTGL_UNIT_SOURCES CONFIGURE_DEPENDS unit/*.cpp)
add_executable(softgl_unit_tests ${SOFTGL_UNIT_SOURCES})
target_compile_options(softgl_unit_tests PRIVATE ${SOFTGL_WARNINGS})
target_link_libraries(softgl_unit_tests PRIVATE
  softgl_impl GTest::gtest GTest::gtest_main)
# OSMesaGetProcAddress looks names up in the dynamic symbol table of the
# object that holds it; statically linked here, that is the executable's.
set_target_properties(softgl_unit_tests PROPERTIES ENABLE_EXPORTS ON)
gtest_discover_tests(softgl_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

add_subdirectory(layers)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/conformance/CMakeLists.txt)
  add_subdirectory(conformance)
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/glu.cmake OPTIONAL)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/dropin/CMakeLists.txt)
  add_subdirectory(dropin)
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/glx.cmake OPTIONAL)

# A steady frame of each benchmark scene allocates nothing (its own executable: it interposes
# the allocator).
add_executable(softgl_alloc_tests alloc/steady_frames.cpp ${CMAKE_SOURCE_DIR}/bench/scenes.cpp
                                  ${CMAKE_SOURCE_DIR}/demos/gear_geometry.cpp)
target_compile_options(softgl_alloc_tests PRIVATE ${SOFTGL_WARNINGS})
target_link_libraries(softgl_alloc_tests PRIVATE softgl_impl GTest::gtest GTest::gtest_main)
set_target_properties(softgl_alloc_tests PROPERTIES ENABLE_EXPORTS ON)
gtest_discover_tests(softgl_alloc_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
