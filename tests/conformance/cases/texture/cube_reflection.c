/* A cube map with GL_LINEAR and CLAMP_TO_EDGE on a sphere through GL_REFLECTION_MAP texgen
 * (GL 1.3): every face is reached, faces meet along the sphere's silhouette curves, and the
 * filter never crosses a face edge (GL 1.5 3.8.6). */
#include "tex_util.h"

static const GLenum kFaces[6] = {GL_TEXTURE_CUBE_MAP_POSITIVE_X, GL_TEXTURE_CUBE_MAP_NEGATIVE_X,
                                 GL_TEXTURE_CUBE_MAP_POSITIVE_Y, GL_TEXTURE_CUBE_MAP_NEGATIVE_Y,
                                 GL_TEXTURE_CUBE_MAP_POSITIVE_Z, GL_TEXTURE_CUBE_MAP_NEGATIVE_Z};

int main(int argc, char** argv) {
  case_init(argc, argv, 96, 96);
  glClearColor(0.1f, 0.1f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  static const GLubyte col[6][4] = {{255, 0, 0, 255},   {0, 255, 255, 255}, {0, 255, 0, 255},
                                    {255, 0, 255, 255}, {0, 0, 255, 255},   {255, 255, 0, 255}};
  for (int f = 0; f < 6; ++f) {
    GLubyte img[8 * 8 * 4];
    const GLubyte dark[4] = {30, 30, 30, 255};
    tex_checker(img, 8, 4, col[f], dark);
    glTexImage2D(kFaces[f], 0, GL_RGB, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  }
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  for (GLenum c = GL_S; c <= GL_R; ++c) glTexGeni(c, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_GEN_T);
  glEnable(GL_TEXTURE_GEN_R);
  glEnable(GL_TEXTURE_CUBE_MAP);
  glEnable(GL_DEPTH_TEST);
  case_unit_projection();
  glColor4f(1, 1, 1, 1);
  case_sphere(24, 16);
  log_error("after drawing");
  return case_finish();
}
