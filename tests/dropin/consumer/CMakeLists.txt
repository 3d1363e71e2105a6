# A consumer of an installed softgl through find_package(softgl).
cmake_minimum_required(VERSION 3.20)
project(softgl_consumer C)
find_package(softgl REQUIRED CONFIG)

add_executable(consumer consumer.c)
target_link_libraries(consumer PRIVATE softgl::OSMesa)
if(TARGET softgl::GLU)
  target_link_libraries(consumer PRIVATE softgl::GLU)
  target_compile_definitions(consumer PRIVATE CONSUMER_USES_GLU=1)
endif()

# The headers must be the installed ones, not the system's (Mesa's).
get_target_property(includes softgl::OSMesa INTERFACE_INCLUDE_DIRECTORIES)
if(NOT EXISTS "${includes}/GL/osmesa.h" OR NOT EXISTS "${includes}/GL/gl.h")
  message(FATAL_ERROR "softgl::OSMesa does not carry the installed headers (${includes})")
endif()
