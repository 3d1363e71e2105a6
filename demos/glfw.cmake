# GLFW demos (demos/glfw/): windowed programs on GLFW's GLX path.
#   <name>       linked against softgl's libGL.so.1 (and libOSMesa.so.8 for
#                --offscreen, the reference frame through the OSMesa API);
#   <name>-mesa  the same source against Mesa's headers and libGL, to check
#                the demo is correct GL.
find_package(glfw3 CONFIG QUIET)
find_package(X11)
if(NOT glfw3_FOUND OR NOT X11_FOUND)
  message(STATUS "GLFW (libglfw3-dev) or X11 not found: the GLFW demos are not built")
  return()
endif()

set(SOFTGL_GLFW_HARNESS ${CMAKE_CURRENT_LIST_DIR}/glfw/glfw_demo.cpp
    ${CMAKE_CURRENT_LIST_DIR}/png_writer.cpp ${CMAKE_CURRENT_LIST_DIR}/gear_geometry.cpp)
add_library(softgl_glfw_harness STATIC ${SOFTGL_GLFW_HARNESS})
target_include_directories(softgl_glfw_harness PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_compile_definitions(softgl_glfw_harness PRIVATE SOFTGL_DEMO_OFFSCREEN)
target_compile_options(softgl_glfw_harness PRIVATE ${SOFTGL_WARNINGS})
# libGLX.so.0 is linked (kept even though nothing here calls it) so that
# GLFW's dlopen("libGLX.so.0") finds softgl's, loaded by soname, not glvnd's.
target_link_libraries(softgl_glfw_harness PUBLIC glfw "-Wl,--no-as-needed" GLX GL OSMesa
                      "-Wl,--as-needed" X11::X11 PNG::PNG)

find_library(SOFTGL_MESA_LIBGL NAMES libGL.so.1 PATHS /usr/lib/x86_64-linux-gnu NO_DEFAULT_PATH)
if(SOFTGL_MESA_LIBGL AND EXISTS /usr/include/GL/gl.h)
  add_library(softgl_glfw_harness_mesa STATIC ${SOFTGL_GLFW_HARNESS})
  target_compile_options(softgl_glfw_harness_mesa PRIVATE ${SOFTGL_WARNINGS})
  target_link_libraries(softgl_glfw_harness_mesa PUBLIC glfw ${SOFTGL_MESA_LIBGL} X11::X11
                        PNG::PNG)
endif()

# The terrain (texturing, fog) and the reflection (blending, stencil) waited
# for texturing on screen (issues 4 and 5); they render as their Mesa twins do
# now (glx.demo.terrain.mesa, glx.demo.reflection.mesa). OFF builds only the twins.
option(SOFTGL_GLFW_PENDING_DEMOS "Build the GLFW demos that need texturing/fog/blending" ON)

# softgl_glfw_demo(<name> <source>... [PENDING] [LIBS lib...])
function(softgl_glfw_demo name)
  cmake_parse_arguments(DEMO "PENDING" "" "LIBS" ${ARGN})
  if(NOT DEMO_PENDING OR SOFTGL_GLFW_PENDING_DEMOS)
    add_executable(${name} ${DEMO_UNPARSED_ARGUMENTS})
    target_compile_options(${name} PRIVATE ${SOFTGL_WARNINGS})
    target_link_libraries(${name} PRIVATE softgl_glfw_harness ${DEMO_LIBS})
    set_target_properties(${name} PROPERTIES BUILD_RPATH ${CMAKE_BINARY_DIR}/lib)
  endif()
  if(TARGET softgl_glfw_harness_mesa)
    add_executable(${name}-mesa ${DEMO_UNPARSED_ARGUMENTS})
    target_compile_options(${name}-mesa PRIVATE ${SOFTGL_WARNINGS})
    target_link_libraries(${name}-mesa PRIVATE softgl_glfw_harness_mesa ${DEMO_LIBS})
  endif()
endfunction()

softgl_glfw_demo(softgl-glfw-gears ${CMAKE_CURRENT_LIST_DIR}/glfw/gears_glfw.cpp)
softgl_glfw_demo(softgl-glfw-lights ${CMAKE_CURRENT_LIST_DIR}/glfw/lit_scene.cpp)
softgl_glfw_demo(softgl-glfw-terrain ${CMAKE_CURRENT_LIST_DIR}/glfw/terrain.cpp PENDING)
softgl_glfw_demo(softgl-glfw-reflection ${CMAKE_CURRENT_LIST_DIR}/glfw/reflection.cpp PENDING)
find_package(tinyobjloader CONFIG QUIET)
if(tinyobjloader_FOUND)
  softgl_glfw_demo(softgl-glfw-objviewer ${CMAKE_CURRENT_LIST_DIR}/glfw/obj_viewer.cpp
                   LIBS tinyobjloader::tinyobjloader)
  foreach(t softgl-glfw-objviewer softgl-glfw-objviewer-mesa)
    if(TARGET ${t})
      target_compile_definitions(${t} PRIVATE
        SOFTGL_DEFAULT_MODEL="${CMAKE_CURRENT_LIST_DIR}/glfw/models/pawn.obj")
    endif()
  endforeach()
else()
  message(STATUS "tinyobjloader (libtinyobjloader-dev) not found: no OBJ viewer")
endif()
