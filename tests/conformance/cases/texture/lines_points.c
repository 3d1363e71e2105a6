/* Textured lines and points (GL 1.5 3.4-3.5): a 1-pixel and a 3-pixel line and 4-pixel points
 * over an 8x8 gradient with GL_NEAREST; lines carry their texture coordinates along the
 * segment, a point has one coordinate for all its fragments. */
#include "tex_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  tex_stage();
  GLubyte img[8 * 8 * 4];
  tex_gradient(img, 8);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  tex_params(GL_NEAREST, GL_NEAREST, GL_REPEAT);
  glEnable(GL_TEXTURE_2D);
  glColor4f(1, 1, 1, 1);
  glBegin(GL_LINES);
  glTexCoord2f(0.05f, 0.1f);
  glVertex2f(4.5f, 10.5f);
  glTexCoord2f(0.95f, 0.9f);
  glVertex2f(59.5f, 20.5f);
  glEnd();
  glLineWidth(3);
  glBegin(GL_LINES);
  glTexCoord2f(0.95f, 0.1f);
  glVertex2f(4.5f, 30.5f);
  glTexCoord2f(0.05f, 0.9f);
  glVertex2f(59.5f, 34.5f);
  glEnd();
  glPointSize(4);
  glBegin(GL_POINTS);
  for (int k = 0; k < 8; ++k) {
    glTexCoord2f(((float)k + 0.5f) / 8.0f, 0.7f);
    glVertex2f(6.0f + 7.0f * (float)k, 50.0f);
  }
  glEnd();
  log_error("after drawing");
  return case_finish();
}
