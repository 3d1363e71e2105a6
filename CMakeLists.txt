cmake_minimum_required(VERSION 3.20)
project(softgl VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_C_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(SOFTGL_WERROR "Treat warnings as errors" ON)
set(SOFTGL_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")
option(SOFTGL_BUILD_TESTS "Build the unit and conformance tests" ON)
option(SOFTGL_BUILD_DEMOS "Build the demos" ON)

set(SOFTGL_WARNINGS -Wall -Wextra -Wshadow -Wnon-virtual-dtor -Wcast-align -Wunused
    -Wpedantic -Wnull-dereference -Wdouble-promotion -Wformat=2)
if(SOFTGL_WERROR)
  list(APPEND SOFTGL_WARNINGS -Werror)
endif()
if(SOFTGL_SANITIZE)
  add_compile_options(-fsanitize=${SOFTGL_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${SOFTGL_SANITIZE})
endif()

find_package(glm CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(PNG REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# --- the implementation, as a static archive (unit tests link it whole) -----
file(GLOB_RECURSE SOFTGL_IMPL_SOURCES CONFIGURE_DEPENDS
     src/api/*.cpp src/state/*.cpp src/pipeline/*.cpp src/raster/*.cpp src/platform/*.cpp)
add_library(softgl_impl STATIC ${SOFTGL_IMPL_SOURCES})
target_include_directories(softgl_impl PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/include)
target_compile_options(softgl_impl PRIVATE ${SOFTGL_WARNINGS})
target_link_libraries(softgl_impl PUBLIC glm::glm Threads::Threads ${CMAKE_DL_LIBS})
# GLX draws through Xlib (XPutImage, MIT-SHM from libXext). Both load without
# an X server, so OSMesa programs keep working where there is no display.
find_package(X11 REQUIRED)
if(NOT TARGET X11::Xext)
  message(FATAL_ERROR "libXext (libxext-dev) is needed for MIT-SHM")
endif()
target_link_libraries(softgl_impl PUBLIC X11::X11 X11::Xext)

# --- libsoftgl.so.0: the one implementation ----------------------------------
file(WRITE ${CMAKE_BINARY_DIR}/softgl_empty.c "/* libsoftgl.so.0 is made of softgl_impl */\n")
add_library(softgl SHARED ${CMAKE_BINARY_DIR}/softgl_empty.c)
set_target_properties(softgl PROPERTIES VERSION 0.1.0 SOVERSION 0)
target_link_libraries(softgl PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,softgl_impl>")
# Extension names of core commands (glActiveTextureARB, ...) at the core
# addresses, from gl.xml's aliases: a linker script of symbol assignments.
set(SOFTGL_GL_XML /usr/share/khronos-api/gl.xml CACHE FILEPATH "The Khronos registry's gl.xml")
set(SOFTGL_ALIASES ${CMAKE_BINARY_DIR}/gl_aliases.ld)
add_custom_command(OUTPUT ${SOFTGL_ALIASES}
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/gen_gl_aliases.py
          $<TARGET_FILE:softgl_impl> ${SOFTGL_GL_XML} ${SOFTGL_ALIASES}
  DEPENDS softgl_impl ${CMAKE_SOURCE_DIR}/tools/gen_gl_aliases.py
  COMMENT "Extension aliases of the GL commands")
add_custom_target(softgl_aliases DEPENDS ${SOFTGL_ALIASES})
add_dependencies(softgl softgl_aliases)
target_link_options(softgl PRIVATE
  -Wl,--version-script=${CMAKE_SOURCE_DIR}/cmake/softgl_exports.map -Wl,--no-undefined
  ${SOFTGL_ALIASES})
set_target_properties(softgl PROPERTIES
  LINK_DEPENDS "${CMAKE_SOURCE_DIR}/cmake/softgl_exports.map;${SOFTGL_ALIASES}")

# --- drop-in names: ELF filters on libsoftgl.so.0 ------------------------------
function(softgl_filter target soversion)
  set(stub ${CMAKE_BINARY_DIR}/filter_${target}.c)
  add_custom_command(OUTPUT ${stub}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/gen_filter_stubs.py
            $<TARGET_FILE:softgl> ${stub} ${ARGN}
    DEPENDS softgl ${CMAKE_SOURCE_DIR}/tools/gen_filter_stubs.py
    COMMENT "Symbol table of filter ${target}")
  add_library(${target} SHARED ${stub})
  set_target_properties(${target} PROPERTIES SOVERSION ${soversion}
    C_VISIBILITY_PRESET default BUILD_RPATH "$ORIGIN" INSTALL_RPATH "$ORIGIN")
  target_link_options(${target} PRIVATE -Wl,-F,libsoftgl.so.0)
  add_dependencies(${target} softgl)
endfunction()
softgl_filter(OSMesa 8 gl OSMesa)
softgl_filter(GL 1 gl)
# glvnd's name for the GL API without GLX: Debian's libGLU.so.1 links it.
softgl_filter(OpenGL 0 gl)
# glvnd's name for GLX alone: GLFW 3.3 dlopens libGLX.so.0 before libGL.so.1.
softgl_filter(GLX 0 glX)

# --- libGLU.so.1: GLU on top of the public GL API ------------------------------
file(GLOB SOFTGL_GLU_SOURCES CONFIGURE_DEPENDS src/glu/*.cpp)
if(SOFTGL_GLU_SOURCES)
  add_library(GLU SHARED ${SOFTGL_GLU_SOURCES})
  set_target_properties(GLU PROPERTIES SOVERSION 1 BUILD_RPATH "$ORIGIN" INSTALL_RPATH "$ORIGIN")
  target_include_directories(GLU PRIVATE ${CMAKE_SOURCE_DIR}/include ${CMAKE_SOURCE_DIR}/src)
  target_compile_options(GLU PRIVATE ${SOFTGL_WARNINGS})
  target_link_libraries(GLU PRIVATE GL glm::glm)
  target_link_options(GLU PRIVATE
    -Wl,--version-script=${CMAKE_SOURCE_DIR}/cmake/softgl_exports.map -Wl,--no-undefined)
endif()

if(SOFTGL_BUILD_DEMOS)
  add_subdirectory(demos)
endif()
option(SOFTGL_BUILD_BENCH "Build the benchmarks (not tests)" ON)
if(SOFTGL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(SOFTGL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(EXISTS ${CMAKE_SOURCE_DIR}/cmake/install.cmake)
  include(cmake/install.cmake)
endif()
