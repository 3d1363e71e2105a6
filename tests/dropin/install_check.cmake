# ctest install_consumer: installs the build into a fresh prefix and builds
# and runs a consumer against it twice, through find_package(softgl) and
# through pkg-config (softgl.pc). Run as
#   cmake -DBUILD_DIR=... -DWORK_DIR=... -DCONSUMER_DIR=... -P install_check.cmake
set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " cmd "${ARGN}")
    message(FATAL_ERROR "failed (${rc}): ${cmd}")
  endif()
endfunction()

run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(f lib/libsoftgl.so.0 lib/libOSMesa.so.8 lib/libOSMesa.so lib/libGL.so.1 lib/libGL.so
          include/GL/gl.h include/GL/glext.h include/GL/osmesa.h lib/pkgconfig/softgl.pc
          lib/cmake/softgl/softglConfig.cmake)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()

# find_package: the imported targets carry the include path and the rpath.
run(${CMAKE_COMMAND} -S ${CONSUMER_DIR} -B ${WORK_DIR}/cmake-build
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/cmake-build)
run(${WORK_DIR}/cmake-build/consumer)

# pkg-config, as a Makefile would use it.
find_program(PKG_CONFIG pkg-config REQUIRED)
find_program(CC NAMES cc gcc REQUIRED)
set(ENV{PKG_CONFIG_PATH} ${prefix}/lib/pkgconfig)
execute_process(COMMAND ${PKG_CONFIG} --cflags --libs softgl OUTPUT_VARIABLE flags
                RESULT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "pkg-config softgl failed")
endif()
separate_arguments(flags UNIX_COMMAND "${flags}")
set(glu_flag)
if(EXISTS ${prefix}/lib/libGLU.so.1)
  set(glu_flag -DCONSUMER_USES_GLU=1)
endif()
run(${CC} ${glu_flag} ${CONSUMER_DIR}/consumer.c -o ${WORK_DIR}/pc-consumer ${flags}
    -Wl,-rpath,${prefix}/lib)
run(${WORK_DIR}/pc-consumer)
