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

# --- the implementation: one static library per layer --------------------------
# api -> state -> pipeline -> raster; platform -> state (and raster). Each layer
# compiles against an include root of its own (build/layer_roots/<layer>) that
# holds symbolic links to src/<layer> and to the layers below it, and nothing
# else: an include that runs up the layers finds no file. Each layer links only
# the layers it may call. tests/layers checks that a wrong include fails.
set(SOFTGL_LAYER_ROOTS ${CMAKE_BINARY_DIR}/layer_roots)
function(softgl_layer_root layer)
  set(root ${SOFTGL_LAYER_ROOTS}/${layer})
  file(MAKE_DIRECTORY ${root})
  # Drop links left from an earlier configuration (file(REMOVE) on a link
  # removes the link, never what it points to).
  file(GLOB stale LIST_DIRECTORIES true ${root}/*)
  if(stale)
    file(REMOVE ${stale})
  endif()
  foreach(visible ${layer} ${ARGN})
    file(CREATE_LINK ${CMAKE_SOURCE_DIR}/src/${visible} ${root}/${visible} SYMBOLIC)
  endforeach()
endfunction()

# softgl_layer(NAME [SEES lower layers...] [LINKS libraries...]): the static
# library softgl_NAME of src/NAME/**.cpp. Its include root is PRIVATE, so it
# does not leak into the layers that link it.
function(softgl_layer layer)
  cmake_parse_arguments(PARSE_ARGV 1 L "" "" "SEES;LINKS")
  softgl_layer_root(${layer} ${L_SEES})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${layer}/*.cpp)
  add_library(softgl_${layer} STATIC ${sources})
  target_include_directories(softgl_${layer} PRIVATE ${SOFTGL_LAYER_ROOTS}/${layer}
                                                   ${CMAKE_SOURCE_DIR}/include)
  target_compile_options(softgl_${layer} PRIVATE ${SOFTGL_WARNINGS})
  target_link_libraries(softgl_${layer} PUBLIC ${L_LINKS})
endfunction()

# GLX draws through Xlib (XPutImage, MIT-SHM from libXext). Both load without
# an X server, so OSMesa programs keep working where there is no display.
find_package(X11 REQUIRED)
if(NOT TARGET X11::Xext)
  message(FATAL_ERROR "libXext (libxext-dev) is needed for MIT-SHM")
endif()
softgl_layer(raster LINKS glm::glm Threads::Threads)
softgl_layer(pipeline SEES raster LINKS softgl_raster glm::glm)
softgl_layer(state SEES pipeline raster LINKS softgl_pipeline softgl_raster glm::glm)
softgl_layer(api SEES state pipeline raster LINKS softgl_state glm::glm)
softgl_layer(platform SEES state pipeline raster
             LINKS softgl_state softgl_raster glm::glm X11::X11 X11::Xext ${CMAKE_DL_LIBS})
set(SOFTGL_IMPL_LAYERS softgl_api softgl_platform softgl_state softgl_pipeline softgl_raster)

# The whole implementation, for the unit tests and the benchmarks, which may
# look into every layer: include root src/.
add_library(softgl_impl INTERFACE)
target_include_directories(softgl_impl INTERFACE ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(softgl_impl INTERFACE ${SOFTGL_IMPL_LAYERS})

# --- libsoftgl.so.0: the one implementation ----------------------------------
# Every object of every layer (a whole-archive link of each layer would name
# the lower layers twice: once whole, once as a dependency of the one above).
set(SOFTGL_IMPL_OBJECTS)
foreach(layer ${SOFTGL_IMPL_LAYERS})
  list(APPEND SOFTGL_IMPL_OBJECTS $<TARGET_OBJECTS:${layer}>)
endforeach()
add_library(softgl SHARED ${SOFTGL_IMPL_OBJECTS})
set_target_properties(softgl PROPERTIES VERSION 0.1.0 SOVERSION 0 LINKER_LANGUAGE CXX)
target_link_libraries(softgl PRIVATE glm::glm Threads::Threads X11::X11 X11::Xext ${CMAKE_DL_LIBS})
# Extension names of core commands (glActiveTextureARB, ...) at the core
# addresses, from gl.xml's aliases: a linker script of symbol assignments.
set(SOFTGL_GL_XML /usr/share/khronos-api/gl.xml CACHE FILEPATH "The Khronos registry's gl.xml")
set(SOFTGL_ALIASES ${CMAKE_BINARY_DIR}/gl_aliases.ld)
set(SOFTGL_IMPL_ARCHIVES)
foreach(layer ${SOFTGL_IMPL_LAYERS})
  list(APPEND SOFTGL_IMPL_ARCHIVES $<TARGET_FILE:${layer}>)
endforeach()
add_custom_command(OUTPUT ${SOFTGL_ALIASES}
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/gen_gl_aliases.py
          ${SOFTGL_GL_XML} ${SOFTGL_ALIASES} ${SOFTGL_IMPL_ARCHIVES}
  DEPENDS ${SOFTGL_IMPL_LAYERS} ${CMAKE_SOURCE_DIR}/tools/gen_gl_aliases.py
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
# softgl_glu sees src/glu and the public headers only: none of the layers above.
softgl_layer(glu LINKS glm::glm)
add_library(GLU SHARED $<TARGET_OBJECTS:softgl_glu>)
set_target_properties(GLU PROPERTIES SOVERSION 1 BUILD_RPATH "$ORIGIN" INSTALL_RPATH "$ORIGIN"
  LINKER_LANGUAGE CXX)
target_link_libraries(GLU PRIVATE GL)
target_link_options(GLU PRIVATE
  -Wl,--version-script=${CMAKE_SOURCE_DIR}/cmake/softgl_exports.map -Wl,--no-undefined)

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
