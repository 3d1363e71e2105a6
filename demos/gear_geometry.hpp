#pragma once
// The classic gear: shared by the OSMesa gears demo and the GLFW one.
#include <GL/gl.h>

// One gear around the z axis, centred on z = 0: a ring from innerRadius to
// the tooth roots, `teeth` teeth of depth toothDepth around outerRadius, and
// `width` thick. Faces are flat shaded; the inner bore gets boreShadeModel.
void drawGear(GLfloat innerRadius, GLfloat outerRadius, GLfloat width, GLint teeth,
              GLfloat toothDepth, GLenum boreShadeModel = GL_SMOOTH);

// The classic gears' state: one directional light at (5, 5, 10), lighting, back faces culled,
// depth test, normals renormalized.
void enableGearLighting();

// The classic gears' view: a frustum 2 wide at the near plane (5; far 60), as tall as the
// window's aspect, and the modelview 40 units back (both matrices loaded, modelview current).
void loadGearView(int width, int height);

// A display list with the gear in an ambient-and-diffuse colour.
GLuint makeGearList(const GLfloat color[4], GLfloat inner, GLfloat outer, GLfloat width,
                    GLint teeth, GLfloat toothDepth, GLenum boreShadeModel = GL_SMOOTH);

// Calls a gear's list at (x, y), turned `turn` degrees about z.
void placeGear(GLuint list, GLfloat x, GLfloat y, GLfloat turn);
