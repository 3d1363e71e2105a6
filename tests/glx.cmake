# GLX tests (included from tests/CMakeLists.txt), each run under its own
# Xvfb (tests/glx/with_xvfb.sh; CI has no display):
#   glx.api          softgl_glx_tests: configs, contexts, drawables, resize,
#                    several windows, shared lists, bad input -> X errors;
#   glx.demo.<name>  a GLFW demo's window equals the same frames drawn off
#                    screen through the OSMesa API, pixel for pixel;
#   glx.glxgears, glx.glut.<name>  unmodified programs on LD_LIBRARY_PATH.
find_program(SOFTGL_XVFB Xvfb)
if(NOT SOFTGL_XVFB)
  message(STATUS "Xvfb not found: the GLX tests are not registered")
  return()
endif()
set(SOFTGL_GLX_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/glx)
set(SOFTGL_GLX_OUT ${CMAKE_CURRENT_BINARY_DIR}/glx)

add_executable(softgl_glx_tests ${SOFTGL_GLX_TESTS}/glx_api_tests.cpp)
target_compile_options(softgl_glx_tests PRIVATE ${SOFTGL_WARNINGS})
target_include_directories(softgl_glx_tests BEFORE PRIVATE ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(softgl_glx_tests PRIVATE GL X11::X11 GTest::gtest GTest::gtest_main)
set_target_properties(softgl_glx_tests PROPERTIES BUILD_RPATH ${CMAKE_BINARY_DIR}/lib)
add_test(NAME glx.api COMMAND ${SOFTGL_GLX_TESTS}/with_xvfb.sh $<TARGET_FILE:softgl_glx_tests>)

foreach(demo gears lights terrain reflection objviewer)
  if(TARGET softgl-glfw-${demo})
    add_test(NAME glx.demo.${demo}
             COMMAND ${SOFTGL_GLX_TESTS}/with_xvfb.sh ${SOFTGL_GLX_TESTS}/demo_matches_offscreen.sh
                     $<TARGET_FILE:softgl-glfw-${demo}> 30 320x240 ${SOFTGL_GLX_OUT})
  endif()
endforeach()
# glx.demo.terrain and glx.demo.reflection exist once their softgl builds do
# (SOFTGL_GLFW_PENDING_DEMOS, demos/glfw.cmake).

find_program(SOFTGL_GLXGEARS glxgears)
if(SOFTGL_GLXGEARS)
  add_test(NAME glx.glxgears
           COMMAND ${SOFTGL_GLX_TESTS}/with_xvfb.sh ${SOFTGL_GLX_TESTS}/legacy_program_runs.sh
                   ${CMAKE_BINARY_DIR}/lib glxgears ${SOFTGL_GLX_OUT}/glxgears.png 50
                   ${SOFTGL_GLXGEARS})
endif()
foreach(sample teapots planet)
  # Registered with the softgl build of the samples (see demos/glut.cmake):
  # freeglut needs glPushClientAttrib first.
  if(TARGET softgl-glut-${sample} AND TARGET softgl-glut-${sample}-mesa)
    add_test(NAME glx.glut.${sample}
             COMMAND ${SOFTGL_GLX_TESTS}/with_xvfb.sh ${SOFTGL_GLX_TESTS}/legacy_program_runs.sh
                     ${CMAKE_BINARY_DIR}/lib ${sample} ${SOFTGL_GLX_OUT}/glut-${sample}.png 50
                     $<TARGET_FILE:softgl-glut-${sample}-mesa> -frames 20)
  endif()
endforeach()
get_property(SOFTGL_GLX_TEST_NAMES DIRECTORY PROPERTY TESTS)
list(FILTER SOFTGL_GLX_TEST_NAMES INCLUDE REGEX "^glx\\.")
set_property(TEST ${SOFTGL_GLX_TEST_NAMES} PROPERTY LABELS glx)
