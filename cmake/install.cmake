# Installation: the libraries, the <GL/...> headers, softgl.pc and the CMake
# package (find_package(softgl) -> softgl::OSMesa, softgl::GL, softgl::GLU).
# Included from the root CMakeLists.txt after the targets are defined.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(SOFTGL_INSTALL_TARGETS softgl OSMesa GL OpenGL)
if(TARGET GLU)
  list(APPEND SOFTGL_INSTALL_TARGETS GLU)
endif()
install(TARGETS ${SOFTGL_INSTALL_TARGETS} EXPORT softglTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# Every public header: gl.h, glext.h, glu.h, osmesa.h (and later glx.h).
file(GLOB SOFTGL_PUBLIC_HEADERS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/include/GL/*.h)
install(FILES ${SOFTGL_PUBLIC_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/GL)

# The CMake package, relocatable: paths are relative to the installed files.
set(SOFTGL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/softgl)
install(EXPORT softglTargets NAMESPACE softgl:: DESTINATION ${SOFTGL_CMAKE_DIR})
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/softglConfig.cmake.in
  ${CMAKE_BINARY_DIR}/softglConfig.cmake INSTALL_DESTINATION ${SOFTGL_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/softglConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/softglConfig.cmake ${CMAKE_BINARY_DIR}/softglConfigVersion.cmake
  DESTINATION ${SOFTGL_CMAKE_DIR})

# pkg-config: the prefix is found from the .pc file's own place, so
# `cmake --install --prefix P` needs no reconfigure.
set(SOFTGL_PKGCONFIG_DIR ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
file(RELATIVE_PATH SOFTGL_PC_TO_PREFIX /prefix/${SOFTGL_PKGCONFIG_DIR} /prefix)
string(REGEX REPLACE "/$" "" SOFTGL_PC_TO_PREFIX "${SOFTGL_PC_TO_PREFIX}")
set(SOFTGL_PC_LIBS "-lOSMesa")
if(TARGET GLU)
  set(SOFTGL_PC_LIBS "-lGLU ${SOFTGL_PC_LIBS}")
endif()
configure_file(${CMAKE_SOURCE_DIR}/cmake/softgl.pc.in ${CMAKE_BINARY_DIR}/softgl.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/softgl.pc DESTINATION ${SOFTGL_PKGCONFIG_DIR})
