# Classic freeglut sample programs (demos/glut/*.c), C as the old GL books
# wrote them:
#   <name>       built against softgl's headers, libGL.so.1 and libGLU.so.1;
#   <name>-mesa  the same source against the system headers and Mesa's libGL,
#                the "unmodified binary" the GLX tests run with
#                LD_LIBRARY_PATH=build/lib.
find_library(SOFTGL_GLUT NAMES glut PATHS /usr/lib/x86_64-linux-gnu NO_DEFAULT_PATH)
if(NOT SOFTGL_GLUT OR NOT EXISTS /usr/include/GL/glut.h)
  message(STATUS "freeglut (freeglut3-dev) not found: the GLUT samples are not built")
  return()
endif()
find_library(SOFTGL_SYSTEM_LIBGL NAMES libGL.so.1 PATHS /usr/lib/x86_64-linux-gnu NO_DEFAULT_PATH)
set(SOFTGL_GLUT_WARNINGS -Wall -Wextra -Wpedantic -Wshadow)
if(SOFTGL_WERROR)
  list(APPEND SOFTGL_GLUT_WARNINGS -Werror)
endif()

file(GLOB SOFTGL_GLUT_SAMPLES CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/glut/*.c)
foreach(src ${SOFTGL_GLUT_SAMPLES})
  get_filename_component(sample ${src} NAME_WE)
  set(name softgl-glut-${sample})
  add_executable(${name} ${src})
  # Our <GL/gl.h> first; <GL/glut.h> itself comes from the system.
  target_include_directories(${name} BEFORE PRIVATE ${CMAKE_SOURCE_DIR}/include)
  target_compile_options(${name} PRIVATE ${SOFTGL_GLUT_WARNINGS})
  target_link_libraries(${name} PRIVATE ${SOFTGL_GLUT} GL GLU m)
  set_target_properties(${name} PROPERTIES BUILD_RPATH ${CMAKE_BINARY_DIR}/lib)
  if(SOFTGL_SYSTEM_LIBGL)
    add_executable(${name}-mesa ${src})
    target_compile_options(${name}-mesa PRIVATE ${SOFTGL_GLUT_WARNINGS})
    target_link_libraries(${name}-mesa PRIVATE ${SOFTGL_GLUT} ${SOFTGL_SYSTEM_LIBGL} m)
  endif()
endforeach()
