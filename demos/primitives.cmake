# softgl-primitives: every primitive type, flat shaded, in a grid.
include(${CMAKE_CURRENT_LIST_DIR}/demo_support.cmake.inc)
softgl_demo(softgl-primitives ${CMAKE_CURRENT_LIST_DIR}/primitives.cpp GLU)
