# softgl-sphere: gluSphere, two spot lights, two-sided lighting, a clip plane.
include(${CMAKE_CURRENT_LIST_DIR}/demo_support.cmake.inc)
softgl_demo(softgl-sphere ${CMAKE_CURRENT_LIST_DIR}/sphere_spot.cpp GLU)
