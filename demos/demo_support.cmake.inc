# Shared by the demos' *.cmake files: softgl_demo(<name> <source> [GLU]) builds
#   <name>       against softgl's headers, libOSMesa.so.8 and libGLU.so.1, and
#   <name>-mesa  from the same source against Mesa's headers and libraries,
# so that one program can be compared on both (and the -mesa binary run on
# softgl with LD_LIBRARY_PATH=build/lib).
include_guard(GLOBAL)

set(SOFTGL_DEMO_HARNESS ${CMAKE_CURRENT_LIST_DIR}/demo_harness.cpp
    ${CMAKE_CURRENT_LIST_DIR}/png_writer.cpp ${CMAKE_CURRENT_LIST_DIR}/gear_geometry.cpp)

add_library(softgl_demo_harness STATIC ${SOFTGL_DEMO_HARNESS})
target_include_directories(softgl_demo_harness PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_compile_options(softgl_demo_harness PRIVATE ${SOFTGL_WARNINGS})
target_link_libraries(softgl_demo_harness PUBLIC OSMesa PNG::PNG)

find_library(SOFTGL_MESA_OSMESA NAMES libOSMesa.so.8 OSMesa
             PATHS /usr/lib/x86_64-linux-gnu NO_DEFAULT_PATH)
find_library(SOFTGL_MESA_GLU NAMES libGLU.so.1 GLU PATHS /usr/lib/x86_64-linux-gnu NO_DEFAULT_PATH)
if(SOFTGL_MESA_OSMESA AND EXISTS /usr/include/GL/osmesa.h)
  # System headers only: the source must compile unchanged against Mesa's.
  add_library(softgl_demo_harness_mesa STATIC ${SOFTGL_DEMO_HARNESS})
  target_compile_options(softgl_demo_harness_mesa PRIVATE ${SOFTGL_WARNINGS})
  target_link_libraries(softgl_demo_harness_mesa PUBLIC ${SOFTGL_MESA_OSMESA} PNG::PNG)
else()
  message(STATUS "Mesa's OSMesa not found: the *-mesa demos are not built")
endif()

function(softgl_demo name source)
  cmake_parse_arguments(DEMO "GLU" "" "" ${ARGN})
  add_executable(${name} ${source})
  target_compile_options(${name} PRIVATE ${SOFTGL_WARNINGS})
  target_link_libraries(${name} PRIVATE softgl_demo_harness)
  if(DEMO_GLU)
    target_link_libraries(${name} PRIVATE GLU)
  endif()
  if(TARGET softgl_demo_harness_mesa AND (SOFTGL_MESA_GLU OR NOT DEMO_GLU))
    add_executable(${name}-mesa ${source})
    target_compile_options(${name}-mesa PRIVATE ${SOFTGL_WARNINGS})
    target_link_libraries(${name}-mesa PRIVATE softgl_demo_harness_mesa)
    if(DEMO_GLU)
      target_link_libraries(${name}-mesa PRIVATE ${SOFTGL_MESA_GLU})
    endif()
  endif()
endfunction()
