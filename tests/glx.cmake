# GLX tests (included from tests/CMakeLists.txt), each run under its own
# Xvfb (tests/glx/with_xvfb.sh; CI has no display):
#   glx.api          softgl_glx_tests: configs, contexts, drawables, resize,
#                    several windows, shared lists, bad input -> X errors;
#   glx.demo.<name>  a GLFW demo's window equals the same frames drawn off
#                    screen through the OSMesa API, pixel for pixel;
#   glx.glxgears     the unmodified glxgears on LD_LIBRARY_PATH;
#   glx.glut.<name>  a freeglut sample on softgl equals it on Mesa (the
#                    conformance image rule).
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

# glx.demo.<name>: the window equals the same frames through OSMesa;
# glx.demo.<name>.mesa: the window agrees with the Mesa-built twin's window on
# Mesa (the conformance image rule).
foreach(demo gears lights terrain reflection objviewer)
  if(TARGET softgl-glfw-${demo})
    add_test(NAME glx.demo.${demo}
             COMMAND ${SOFTGL_GLX_TESTS}/with_xvfb.sh ${SOFTGL_GLX_TESTS}/demo_matches_offscreen.sh
                     $<TARGET_FILE:softgl-glfw-${demo}> 30 320x240 ${SOFTGL_GLX_OUT})
    if(TARGET softgl-glfw-${demo}-mesa)
      add_test(NAME glx.demo.${demo}.mesa
               COMMAND ${SOFTGL_GLX_TESTS}/with_xvfb.sh ${SOFTGL_GLX_TESTS}/demo_matches_mesa.sh
                       $<TARGET_FILE:softgl-glfw-${demo}> $<TARGET_FILE:softgl-glfw-${demo}-mesa>
                       30 320x240 ${SOFTGL_GLX_OUT})
    endif()
  endif()
endforeach()

find_program(SOFTGL_GLXGEARS glxgears)
if(SOFTGL_GLXGEARS)
  add_test(NAME glx.glxgears
           COMMAND ${SOFTGL_GLX_TESTS}/with_xvfb.sh ${SOFTGL_GLX_TESTS}/legacy_program_runs.sh
                   ${CMAKE_BINARY_DIR}/lib glxgears ${SOFTGL_GLX_OUT}/glxgears.png 50
                   ${SOFTGL_GLXGEARS})
endif()
# A freeglut sample's window on softgl against the same window on Mesa:
# glx.glut.<name> runs the unmodified Mesa-built binary on both,
# glx.glut.<name>.source the twin built against softgl's headers on softgl.
foreach(sample teapots planet)
  if(TARGET softgl-glut-${sample}-mesa)
    add_test(NAME glx.glut.${sample}
             COMMAND ${SOFTGL_GLX_TESTS}/with_xvfb.sh ${SOFTGL_GLX_TESTS}/program_matches_mesa.sh
                     ${CMAKE_BINARY_DIR}/lib ${sample} ${SOFTGL_GLX_OUT} 50
                     $<TARGET_FILE:softgl-glut-${sample}-mesa>
                     $<TARGET_FILE:softgl-glut-${sample}-mesa> -frames 20)
    if(TARGET softgl-glut-${sample})
      add_test(NAME glx.glut.${sample}.source
               COMMAND ${SOFTGL_GLX_TESTS}/with_xvfb.sh ${SOFTGL_GLX_TESTS}/program_matches_mesa.sh
                       ${CMAKE_BINARY_DIR}/lib ${sample} ${SOFTGL_GLX_OUT} 50
                       $<TARGET_FILE:softgl-glut-${sample}>
                       $<TARGET_FILE:softgl-glut-${sample}-mesa> -frames 20)
    endif()
  endif()
endforeach()
# glXUseXFont: text drawn from the server's font through display lists
# equals the X server's own drawing of it (xfont_string.c says why not Mesa's).
find_library(SOFTGL_SYSTEM_LIBGL_FOR_GLX NAMES libGL.so.1 PATHS /usr/lib/x86_64-linux-gnu
             NO_DEFAULT_PATH)
if(SOFTGL_SYSTEM_LIBGL_FOR_GLX AND EXISTS /usr/include/GL/glx.h)
  add_executable(softgl_glx_xfont-mesa ${SOFTGL_GLX_TESTS}/xfont_string.c)
  target_compile_options(softgl_glx_xfont-mesa PRIVATE -Wall -Wextra $<$<BOOL:${SOFTGL_WERROR}>:-Werror>)
  target_link_libraries(softgl_glx_xfont-mesa PRIVATE ${SOFTGL_SYSTEM_LIBGL_FOR_GLX} X11::X11)
  add_test(NAME glx.xfont
           COMMAND ${SOFTGL_GLX_TESTS}/with_xvfb.sh ${SOFTGL_GLX_TESTS}/xfont_matches_x.sh
                   ${CMAKE_BINARY_DIR}/lib ${SOFTGL_GLX_OUT} $<TARGET_FILE:softgl_glx_xfont-mesa>)
endif()
get_property(SOFTGL_GLX_TEST_NAMES DIRECTORY PROPERTY TESTS)
list(FILTER SOFTGL_GLX_TEST_NAMES INCLUDE REGEX "^glx\\.")
set_property(TEST ${SOFTGL_GLX_TEST_NAMES} PROPERTY LABELS glx)
