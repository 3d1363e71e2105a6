# Conformance cases: every case is built twice, against Mesa's headers and libOSMesa.so.8 (the
# real ABI, run on Mesa and on ours) and against our headers and libraries (source
# compatibility); run.py runs and compares them. See README.md.

find_library(SOFTGL_MESA_OSMESA NAMES libOSMesa.so.8 OSMesa
             PATHS /usr/lib/x86_64-linux-gnu /usr/lib64 /usr/lib NO_DEFAULT_PATH)
find_library(SOFTGL_MESA_GLU NAMES libGLU.so.1 GLU
             PATHS /usr/lib/x86_64-linux-gnu /usr/lib64 /usr/lib NO_DEFAULT_PATH)
find_path(SOFTGL_MESA_INCLUDE GL/osmesa.h PATHS /usr/include NO_DEFAULT_PATH)
find_library(SOFTGL_LIBM m)

set(CONF_OUT ${CMAKE_BINARY_DIR}/conformance)
set(CONF_RUNNER ${CMAKE_CURRENT_SOURCE_DIR}/run.py)
set(CONF_C_WARNINGS -Wall -Wextra -Wshadow -Wpedantic -Wdouble-promotion -Wformat=2)
if(SOFTGL_WERROR)
  list(APPEND CONF_C_WARNINGS -Werror)
endif()

# Our headers must stand on their own: without GL/osmesa.h (and GL/glu.h for GLU cases) in
# include/, a build against them would silently pick Mesa's from /usr/include instead.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/include/GL)
set(OURS_HAVE_OSMESA_H OFF)
set(OURS_HAVE_GLU_H OFF)
if(EXISTS ${CMAKE_SOURCE_DIR}/include/GL/osmesa.h)
  set(OURS_HAVE_OSMESA_H ON)
endif()
if(EXISTS ${CMAKE_SOURCE_DIR}/include/GL/glu.h AND TARGET GLU)
  set(OURS_HAVE_GLU_H ON)
endif()

set(MESA_OK OFF)
if(SOFTGL_MESA_OSMESA AND SOFTGL_MESA_INCLUDE)
  set(MESA_OK ON)
else()
  message(STATUS "conformance: Mesa's libOSMesa.so.8 not found; the cases will be skipped")
endif()

file(GLOB_RECURSE CONF_CASES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/cases
     ${CMAKE_CURRENT_SOURCE_DIR}/cases/*.c)
list(FILTER CONF_CASES EXCLUDE REGEX "^common/")
list(SORT CONF_CASES)

# The shared case helper, compiled once per flavour (not once per case).
set(CONF_CASE_HELPER ${CMAKE_CURRENT_SOURCE_DIR}/cases/common/case.c)
if(MESA_OK)
  add_library(conf_case_mesa STATIC ${CONF_CASE_HELPER})
  target_include_directories(conf_case_mesa PUBLIC ${SOFTGL_MESA_INCLUDE}
                             ${CMAKE_CURRENT_SOURCE_DIR}/cases/common)
  target_compile_options(conf_case_mesa PRIVATE ${CONF_C_WARNINGS})
endif()
if(OURS_HAVE_OSMESA_H AND TARGET OSMesa)
  add_library(conf_case_ours STATIC ${CONF_CASE_HELPER})
  target_include_directories(conf_case_ours BEFORE PUBLIC ${CMAKE_SOURCE_DIR}/include
                             ${CMAKE_CURRENT_SOURCE_DIR}/cases/common)
  target_compile_options(conf_case_ours PRIVATE ${CONF_C_WARNINGS})
endif()
set(CONF_ALL_TARGETS "")
set(CONF_MESA_TARGETS "")
set(CONF_JSON_CASES "")

foreach(src ${CONF_CASES})
  string(REGEX REPLACE "\\.c$" "" id ${src})         # category/name
  string(REPLACE "/" "_" tname ${id})
  file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/cases/${src} uses_glu REGEX "#include <GL/glu.h>")
  set(mesa_bin "")
  set(ours_bin "")

  if(MESA_OK)
    add_executable(conf_mesa_${tname} cases/${src})
    target_include_directories(conf_mesa_${tname} PRIVATE ${SOFTGL_MESA_INCLUDE}
                               ${CMAKE_CURRENT_SOURCE_DIR}/cases/common)
    target_compile_options(conf_mesa_${tname} PRIVATE ${CONF_C_WARNINGS})
    if(uses_glu)
      target_link_libraries(conf_mesa_${tname} PRIVATE ${SOFTGL_MESA_GLU})
    endif()
    target_link_libraries(conf_mesa_${tname} PRIVATE conf_case_mesa ${SOFTGL_MESA_OSMESA} ${SOFTGL_LIBM})
    # No RPATH: the Mesa-built binary finds Mesa unless the runner points LD_LIBRARY_PATH at ours.
    set_target_properties(conf_mesa_${tname} PROPERTIES SKIP_BUILD_RPATH TRUE
      OUTPUT_NAME ${tname} RUNTIME_OUTPUT_DIRECTORY ${CONF_OUT}/bin/mesa)
    list(APPEND CONF_ALL_TARGETS conf_mesa_${tname})
    list(APPEND CONF_MESA_TARGETS conf_mesa_${tname})
    set(mesa_bin ${CONF_OUT}/bin/mesa/${tname})
  endif()

  if(OURS_HAVE_OSMESA_H AND TARGET OSMesa AND (NOT uses_glu OR OURS_HAVE_GLU_H))
    add_executable(conf_ours_${tname} cases/${src})
    # Ours first so that <GL/gl.h> etc. come from include/, never from /usr/include.
    target_include_directories(conf_ours_${tname} BEFORE PRIVATE ${CMAKE_SOURCE_DIR}/include
                               ${CMAKE_CURRENT_SOURCE_DIR}/cases/common)
    target_compile_options(conf_ours_${tname} PRIVATE ${CONF_C_WARNINGS})
    if(uses_glu)
      target_link_libraries(conf_ours_${tname} PRIVATE GLU)
    endif()
    target_link_libraries(conf_ours_${tname} PRIVATE conf_case_ours OSMesa ${SOFTGL_LIBM})
    set_target_properties(conf_ours_${tname} PROPERTIES
      OUTPUT_NAME ${tname} RUNTIME_OUTPUT_DIRECTORY ${CONF_OUT}/bin/ours)
    list(APPEND CONF_ALL_TARGETS conf_ours_${tname})
    set(ours_bin ${CONF_OUT}/bin/ours/${tname})
  endif()

  string(APPEND CONF_JSON_CASES
    "    {\"id\": \"${id}\", \"mesa_bin\": \"${mesa_bin}\", \"ours_bin\": \"${ours_bin}\"},\n")

  add_test(NAME conformance.${id}
           COMMAND ${Python3_EXECUTABLE} ${CONF_RUNNER} --config ${CONF_OUT}/config.json
                   --case ${id})
  set_tests_properties(conformance.${id} PROPERTIES LABELS conformance SKIP_RETURN_CODE 77
    TIMEOUT 120 FIXTURES_REQUIRED conformance_results)
endforeach()

string(REGEX REPLACE ",\n$" "\n" CONF_JSON_CASES "${CONF_JSON_CASES}")
file(GENERATE OUTPUT ${CONF_OUT}/config.json CONTENT "{
  \"source_dir\": \"${CMAKE_CURRENT_SOURCE_DIR}\",
  \"out_dir\": \"${CONF_OUT}\",
  \"ours_lib_dir\": \"${CMAKE_LIBRARY_OUTPUT_DIRECTORY}\",
  \"mesa_osmesa\": \"${SOFTGL_MESA_OSMESA}\",
  \"ours_headers_osmesa\": \"${OURS_HAVE_OSMESA_H}\",
  \"ours_headers_glu\": \"${OURS_HAVE_GLU_H}\",
  \"cases\": [
${CONF_JSON_CASES}  ]
}
")

add_custom_target(conformance_cases DEPENDS ${CONF_ALL_TARGETS})
add_custom_target(conformance_mesa_cases DEPENDS ${CONF_MESA_TARGETS})
# The whole suite, two workers, report in build/conformance/report.html.
# The Mesa-built GLU cases run on ours pick up our libGLU.so.1 and libGL.so.1 from build/lib.
set(CONF_OURS_LIBS OSMesa GL)
if(TARGET GLU)
  list(APPEND CONF_OURS_LIBS GLU)
endif()
add_custom_target(conformance_report
  COMMAND ${Python3_EXECUTABLE} ${CONF_RUNNER} --config ${CONF_OUT}/config.json --jobs 2
  DEPENDS conformance_cases ${CONF_OURS_LIBS} USES_TERMINAL
  COMMENT "Conformance suite against Mesa softpipe and llvmpipe")
# Under ctest the cases store their results; this last step only writes the report.
add_test(NAME conformance.report
         COMMAND ${Python3_EXECUTABLE} ${CONF_RUNNER} --config ${CONF_OUT}/config.json
                 --report-only)
set_tests_properties(conformance.report PROPERTIES LABELS conformance
  FIXTURES_CLEANUP conformance_results)
