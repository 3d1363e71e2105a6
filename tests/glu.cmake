# GLU tests (included from tests/CMakeLists.txt).
#
# softgl_glu_tests: the public GLU entry points through libGLU.so.1 on softgl's
# libOSMesa.so.8, plus the internal geometry and matrices (the *_api.cpp files
# are the exported entry points; everything else is linked in as a seam).
# softgl_glu_tests_mesa: the same tests with the same GLU code on Mesa's
# libOSMesa.so.8, showing that the tests hold on the reference GL.
file(GLOB SOFTGL_GLU_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/glu/*.cpp)
file(GLOB SOFTGL_GLU_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/glu/*.cpp)
list(FILTER SOFTGL_GLU_CORE_SOURCES EXCLUDE REGEX "_api\\.cpp$")

add_library(softgl_glu_core STATIC ${SOFTGL_GLU_CORE_SOURCES})
target_include_directories(softgl_glu_core PUBLIC ${CMAKE_SOURCE_DIR}/include ${SOFTGL_LAYER_ROOTS}/glu)
target_compile_options(softgl_glu_core PRIVATE ${SOFTGL_WARNINGS})
target_link_libraries(softgl_glu_core PUBLIC glm::glm)

function(softgl_glu_test_binary name)
  add_executable(${name} ${SOFTGL_GLU_TEST_SOURCES})
  target_compile_options(${name} PRIVATE ${SOFTGL_WARNINGS})
  target_link_libraries(${name} PRIVATE softgl_glu_core ${ARGN} GTest::gtest GTest::gtest_main)
endfunction()

if(TARGET GLU)
  softgl_glu_test_binary(softgl_glu_tests GLU OSMesa)
  gtest_discover_tests(softgl_glu_tests PROPERTIES LABELS glu DISCOVERY_TIMEOUT 60)
endif()

# The header must stay source compatible with the system's <GL/glu.h>, and
# libGLU.so.1 must export only GLU 1.3 functions.
if(EXISTS /usr/include/GL/glu.h AND TARGET GLU)
  add_test(NAME glu_header_compat
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/glu/header_compat.py
                   ${CMAKE_SOURCE_DIR}/include /usr/include/GL/glu.h ${CMAKE_C_COMPILER}
                   ${CMAKE_CXX_COMPILER} $<TARGET_FILE:GLU>)
  set_tests_properties(glu_header_compat PROPERTIES LABELS glu)
endif()

find_library(SOFTGL_MESA_OSMESA_FOR_TESTS NAMES libOSMesa.so.8 OSMesa
             PATHS /usr/lib/x86_64-linux-gnu NO_DEFAULT_PATH)
if(SOFTGL_MESA_OSMESA_FOR_TESTS)
  # Our GLU code, drawing on Mesa's GL, in its own directory so that it never
  # shadows build/lib/libGLU.so.1.
  file(GLOB SOFTGL_GLU_ALL_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/glu/*.cpp)
  add_library(softgl_glu_on_mesa SHARED ${SOFTGL_GLU_ALL_SOURCES})
  set_target_properties(softgl_glu_on_mesa PROPERTIES OUTPUT_NAME GLU SOVERSION 1
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/glu-on-mesa)
  target_include_directories(softgl_glu_on_mesa PRIVATE ${CMAKE_SOURCE_DIR}/include ${SOFTGL_LAYER_ROOTS}/glu)
  target_compile_options(softgl_glu_on_mesa PRIVATE ${SOFTGL_WARNINGS})
  target_link_libraries(softgl_glu_on_mesa PRIVATE ${SOFTGL_MESA_OSMESA_FOR_TESTS} glm::glm)
  target_link_options(softgl_glu_on_mesa PRIVATE
    -Wl,--version-script=${CMAKE_SOURCE_DIR}/cmake/softgl_exports.map -Wl,--no-undefined)
  softgl_glu_test_binary(softgl_glu_tests_mesa softgl_glu_on_mesa ${SOFTGL_MESA_OSMESA_FOR_TESTS})
  gtest_discover_tests(softgl_glu_tests_mesa TEST_PREFIX mesa. PROPERTIES LABELS glu-mesa
    DISCOVERY_TIMEOUT 60)
endif()

# Our libGLU.so.1 against the system's libGLU, both dlopened over one
# recording GL that the test executable exports (tests/glu_match).
find_library(SOFTGL_SYSTEM_GLU NAMES libGLU.so.1 PATHS /usr/lib/x86_64-linux-gnu NO_DEFAULT_PATH)
if(SOFTGL_SYSTEM_GLU AND TARGET GLU)
  add_executable(softgl_glu_match_tests ${CMAKE_CURRENT_SOURCE_DIR}/glu_match/fake_gl.cpp
                                        ${CMAKE_CURRENT_SOURCE_DIR}/glu_match/libglu_match_test.cpp
                                        ${CMAKE_SOURCE_DIR}/src/glu/image_store.cpp)
  target_include_directories(softgl_glu_match_tests PRIVATE ${CMAKE_SOURCE_DIR}/include ${SOFTGL_LAYER_ROOTS}/glu)
  target_compile_options(softgl_glu_match_tests PRIVATE ${SOFTGL_WARNINGS})
  target_compile_definitions(softgl_glu_match_tests PRIVATE
    SOFTGL_OUR_GLU="$<TARGET_FILE:GLU>" SOFTGL_SYSTEM_GLU="${SOFTGL_SYSTEM_GLU}")
  target_link_libraries(softgl_glu_match_tests PRIVATE GTest::gtest GTest::gtest_main ${CMAKE_DL_LIBS})
  set_target_properties(softgl_glu_match_tests PROPERTIES ENABLE_EXPORTS ON)
  add_dependencies(softgl_glu_match_tests GLU)
  gtest_discover_tests(softgl_glu_match_tests PROPERTIES LABELS glu DISCOVERY_TIMEOUT 60)
endif()
