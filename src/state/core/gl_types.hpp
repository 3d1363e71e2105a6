#pragma once
// The state layer speaks GL enums; pull in the public header's types once.
#include <GL/gl.h>
