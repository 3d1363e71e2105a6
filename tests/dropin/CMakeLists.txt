# Drop-in tests: unmodified programs compiled against Mesa's headers and
# linked against Mesa's libraries, run with LD_LIBRARY_PATH=build/lib so that
# the dynamic linker loads softgl under Mesa's names. And the ABI check of
# the libraries themselves.
add_test(NAME check_exports
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/check_exports.py
          ${CMAKE_BINARY_DIR}/lib ${CMAKE_SOURCE_DIR}/include/GL/osmesa.h)
set_tests_properties(check_exports PROPERTIES LABELS "dropin;exports")

# Every GL 1.0-1.5 command (from gl.xml) exported by libOSMesa.so.8 and
# libGL.so.1 and reachable through the GetProcAddress functions; the known
# gaps are listed, with their owners, in gl15_missing.txt.
add_test(NAME check_gl15_commands
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/check_gl15_commands.py
          ${CMAKE_BINARY_DIR}/lib ${CMAKE_SOURCE_DIR}/src/api/gl15_commands.txt
          ${CMAKE_CURRENT_SOURCE_DIR}/gl15_missing.txt)
set_tests_properties(check_gl15_commands PROPERTIES LABELS "dropin;exports")

# Every extension in GL_EXTENSIONS has its commands exported and reachable.
add_test(NAME check_extensions
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/check_extensions.py
          ${CMAKE_BINARY_DIR}/lib ${SOFTGL_GL_XML})
set_tests_properties(check_extensions PROPERTIES LABELS "dropin;exports")

# Install into a scratch prefix and build a consumer with find_package and pkg-config.
add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer
          -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install_check.cmake)
set_tests_properties(install_consumer PROPERTIES LABELS "dropin;install")

# Mesa's files only: NO_CMAKE_PATH keeps our own build/lib out of the search.
find_path(SOFTGL_MESA_INCLUDE_DIR GL/osmesa.h NO_CMAKE_PATH NO_CMAKE_ENVIRONMENT_PATH)
find_library(SOFTGL_MESA_OSMESA NAMES libOSMesa.so.8 NO_CMAKE_PATH NO_CMAKE_ENVIRONMENT_PATH)
find_library(SOFTGL_MESA_GL NAMES libGL.so.1 NO_CMAKE_PATH NO_CMAKE_ENVIRONMENT_PATH)
find_library(SOFTGL_MESA_GLU NAMES libGLU.so.1 NO_CMAKE_PATH NO_CMAKE_ENVIRONMENT_PATH)
if(NOT SOFTGL_MESA_INCLUDE_DIR OR NOT SOFTGL_MESA_OSMESA OR NOT SOFTGL_MESA_GLU
   OR NOT SOFTGL_MESA_GL)
  message(STATUS "Mesa's OSMesa, GL or GLU not found: no drop-in tests")
  return()
endif()

# The project's warnings that C has (SOFTGL_WARNINGS is for C++).
set(SOFTGL_C_WARNINGS ${SOFTGL_WARNINGS})
list(REMOVE_ITEM SOFTGL_C_WARNINGS -Wnon-virtual-dtor)

# The drop-in names without GLU, so that the system's libGLU.so.1 is loaded.
set(SOFTGL_DROPIN_NO_GLU ${CMAKE_CURRENT_BINARY_DIR}/lib-without-glu)
file(MAKE_DIRECTORY ${SOFTGL_DROPIN_NO_GLU})
foreach(lib libsoftgl.so.0 libOSMesa.so.8 libGL.so.1)
  file(CREATE_LINK ${CMAKE_BINARY_DIR}/lib/${lib} ${SOFTGL_DROPIN_NO_GLU}/${lib} SYMBOLIC)
endforeach()

# name: the test; libdir: its LD_LIBRARY_PATH; links_libgl: whether
# libGL.so.1 is linked; then the libraries in link order.
function(softgl_dropin name source libdir links_libgl)
  add_executable(${name} ${source})
  target_compile_options(${name} PRIVATE ${SOFTGL_C_WARNINGS})
  target_compile_definitions(${name} PRIVATE DROPIN_LINKS_LIBGL=${links_libgl})
  target_include_directories(${name} SYSTEM PRIVATE ${SOFTGL_MESA_INCLUDE_DIR})
  target_link_libraries(${name} PRIVATE ${ARGN} ${CMAKE_DL_LIBS})
  add_dependencies(${name} OSMesa GL)  # run on what this build made
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS dropin ENVIRONMENT "LD_LIBRARY_PATH=${libdir}")
endfunction()

set(lib ${CMAKE_BINARY_DIR}/lib)
softgl_dropin(dropin_osmesa_only osmesa_only.c ${lib} 0 ${SOFTGL_MESA_OSMESA})
# The system GLU, whose GL calls must reach softgl through libOSMesa.so.8.
softgl_dropin(dropin_osmesa_glu osmesa_glu_gl.c ${SOFTGL_DROPIN_NO_GLU} 0
  ${SOFTGL_MESA_OSMESA} ${SOFTGL_MESA_GLU})
# libGL.so.1 first, as where the system GLU itself pulls it in: GL calls
# bind to libGL.so.1, OSMesa calls to libOSMesa.so.8, both loaded.
softgl_dropin(dropin_osmesa_glu_gl osmesa_glu_gl.c ${SOFTGL_DROPIN_NO_GLU} 1
  ${SOFTGL_MESA_GL} ${SOFTGL_MESA_OSMESA} ${SOFTGL_MESA_GLU})

# <GL/osmesa.h>: the same macros and prototypes as Mesa's.
add_executable(osmesa_header_mesa osmesa_header_compat.c)
target_compile_options(osmesa_header_mesa PRIVATE ${SOFTGL_C_WARNINGS})
target_include_directories(osmesa_header_mesa SYSTEM PRIVATE ${SOFTGL_MESA_INCLUDE_DIR})
target_link_libraries(osmesa_header_mesa PRIVATE ${SOFTGL_MESA_OSMESA})
add_executable(osmesa_header_softgl osmesa_header_compat.c)
target_compile_options(osmesa_header_softgl PRIVATE ${SOFTGL_C_WARNINGS})
target_include_directories(osmesa_header_softgl PRIVATE ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(osmesa_header_softgl PRIVATE OSMesa)
add_test(NAME osmesa_header_compat
  COMMAND ${CMAKE_COMMAND} -DFIRST=$<TARGET_FILE:osmesa_header_mesa>
          -DSECOND=$<TARGET_FILE:osmesa_header_softgl> -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_outputs.cmake)
set_tests_properties(osmesa_header_compat PROPERTIES LABELS dropin)
