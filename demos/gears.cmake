# softgl-gears: the main job (classic gears through OSMesa to a PNG).
include(${CMAKE_CURRENT_LIST_DIR}/demo_support.cmake.inc)
softgl_demo(softgl-gears ${CMAKE_CURRENT_LIST_DIR}/gears.cpp)
