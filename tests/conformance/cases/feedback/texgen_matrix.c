/* Feedback reports unit 0's texture coordinates after texgen and the texture matrix (GL 1.5
 * 5.3, 2.11.4): unit 0 textured, then unit 1 textured as well. */
#include <GL/gl.h>
#include <GL/glext.h>

#include "feedback_log.h"

static void triangle(void) {
  glBegin(GL_TRIANGLES);
  glTexCoord4f(0.5f, 0.25f, 0.75f, 1.0f);
  glVertex3f(-0.5f, -0.5f, 0.0f);
  glTexCoord4f(1.0f, 0.0f, 0.5f, 2.0f);
  glVertex3f(0.5f, -0.25f, 0.25f);
  glVertex3f(0.0f, 0.5f, -0.5f);
  glEnd();
}

int main(int argc, char** argv) {
  case_init(argc, argv, 32, 32);
  GLfloat buf[128];
  glTranslatef(0.1f, 0.2f, -0.3f);
  const GLfloat ps[4] = {1, 2, 3, 0.5f}, pt[4] = {0.5f, 0, -1, 0};
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glTexGenfv(GL_S, GL_OBJECT_PLANE, ps);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
  glTexGenfv(GL_T, GL_EYE_PLANE, pt);
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_GEN_T);
  glMatrixMode(GL_TEXTURE);
  glRotatef(90, 0, 0, 1);
  glScalef(1, 2, 3);
  glMatrixMode(GL_MODELVIEW);
  const GLubyte texel[4] = {255, 255, 255, 255};
#ifndef UNIT0_UNTEXTURED
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
#endif
  for (int pass = 0; pass < 2; ++pass) {
    glFeedbackBuffer(128, GL_4D_COLOR_TEXTURE, buf);
    glRenderMode(GL_FEEDBACK);
    triangle();
    const GLint n = glRenderMode(GL_RENDER);
    log_int(pass ? "values with unit 1 textured" : "values", n);
    log_feedback(n, buf, 12);
    glActiveTexture(GL_TEXTURE1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
  }
  log_error("after feedback");
  return case_finish();
}
