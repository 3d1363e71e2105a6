/* Cube map faces (GL 1.3, GL 1.5 3.8.6 table 3.19): six 4x4 faces, each its own colour with
 * a gradient, sampled NEAREST with explicit (s, t, r) directions: one quad per face whose
 * directions sweep the face, so the orientation of sc/tc on each face is visible. */
#include "tex_util.h"

static const GLenum kFaces[6] = {GL_TEXTURE_CUBE_MAP_POSITIVE_X, GL_TEXTURE_CUBE_MAP_NEGATIVE_X,
                                 GL_TEXTURE_CUBE_MAP_POSITIVE_Y, GL_TEXTURE_CUBE_MAP_NEGATIVE_Y,
                                 GL_TEXTURE_CUBE_MAP_POSITIVE_Z, GL_TEXTURE_CUBE_MAP_NEGATIVE_Z};

/* Direction of face f at face coordinates (a, b) in [-1, 1]: the table inverted. */
static void dir(int f, float a, float b, float* d) {
  switch (f) {
    case 0:
      d[0] = 1, d[1] = -b, d[2] = -a;
      break;
    case 1:
      d[0] = -1, d[1] = -b, d[2] = a;
      break;
    case 2:
      d[0] = a, d[1] = 1, d[2] = b;
      break;
    case 3:
      d[0] = a, d[1] = -1, d[2] = -b;
      break;
    case 4:
      d[0] = a, d[1] = -b, d[2] = 1;
      break;
    default:
      d[0] = -a, d[1] = -b, d[2] = -1;
      break;
  }
}

int main(int argc, char** argv) {
  case_init(argc, argv, 96, 64);
  tex_stage();
  static const GLubyte col[6][3] = {{255, 0, 0},   {0, 255, 255}, {0, 255, 0},
                                    {255, 0, 255}, {0, 0, 255},   {255, 255, 0}};
  for (int f = 0; f < 6; ++f) {
    GLubyte img[4 * 4 * 4];
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) {
        GLubyte* t = img + 4 * (j * 4 + i);
        for (int c = 0; c < 3; ++c) t[c] = (GLubyte)(col[f][c] * (4 + i) / 8 + j * 20);
        t[3] = 255;
      }
    glTexImage2D(kFaces[f], 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  }
  log_error("faces");
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_CUBE_MAP);
  for (int f = 0; f < 6; ++f) {
    const float x = 32.0f * (float)(f % 3), y = 32.0f * (float)(f / 3);
    /* a 4x4 grid of quads keeps the directions close to the linear sweep of the face */
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) {
        const float a0 = -0.9f + 0.45f * (float)i, b0 = -0.9f + 0.45f * (float)j;
        float d[3];
        glBegin(GL_QUADS);
        dir(f, a0, b0, d);
        glTexCoord3fv(d);
        glVertex2f(x + 8.0f * (float)i, y + 8.0f * (float)j);
        dir(f, a0 + 0.45f, b0, d);
        glTexCoord3fv(d);
        glVertex2f(x + 8.0f * (float)(i + 1), y + 8.0f * (float)j);
        dir(f, a0 + 0.45f, b0 + 0.45f, d);
        glTexCoord3fv(d);
        glVertex2f(x + 8.0f * (float)(i + 1), y + 8.0f * (float)(j + 1));
        dir(f, a0, b0 + 0.45f, d);
        glTexCoord3fv(d);
        glVertex2f(x + 8.0f * (float)i, y + 8.0f * (float)(j + 1));
        glEnd();
      }
  }
  GLint v[2];
  glGetIntegerv(GL_TEXTURE_BINDING_CUBE_MAP, &v[0]);
  glGetIntegerv(GL_MAX_CUBE_MAP_TEXTURE_SIZE, &v[1]);
  log_int("binding", v[0]);
  log_int("max cube size at least 16", v[1] >= 16);
  glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA, 8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE,
               NULL);
  log_error("non-square face");
  return case_finish();
}
