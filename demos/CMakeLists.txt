# Demos are added by the GLU/demo work; see README.
file(GLOB SOFTGL_DEMO_CMAKE CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(f ${SOFTGL_DEMO_CMAKE})
  include(${f})
endforeach()
