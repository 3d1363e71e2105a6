/* GL_EYE_LINEAR (GL 1.5 2.11.4): the eye plane is transformed by the inverse of the modelview
 * in effect when glTexGen is called, so later modelview changes move the object through a
 * fixed pattern. The queried plane is the transformed one. */

#include "gen_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 96, 96);
  gen_stage();
  gen_texture();
  glPushMatrix();
  glTranslatef(0.3f, -0.2f, 0);
  glRotatef(20, 0, 0, 1);
  glScalef(2, 1, 1);
  const GLfloat ps[4] = {0.5113f, 0.1037f, 0.1971f, 0.4933f},
                pt[4] = {0.0131f, 0.4917f, 0.4073f, 0.2611f};
  gen_coord(GL_S, GL_EYE_LINEAR, ps);
  gen_coord(GL_T, GL_EYE_LINEAR, pt);
  glPopMatrix();
  log_error("after glTexGen");
  GLfloat got[4];
  glGetTexGenfv(GL_S, GL_EYE_PLANE, got);
  log_floats("S eye plane", 4, got);
  glGetTexGenfv(GL_T, GL_EYE_PLANE, got);
  log_floats("T eye plane", 4, got);
  gen_grids(); /* top right rotated: the eye-fixed pattern does not turn with it */
  gen_sphere_at(-0.6f, -0.6f);
  /* Q generated too, its plane specified under the translation */
  glPushMatrix();
  glTranslatef(0.6f, -0.6f, 0);
  const GLfloat pq[4] = {0.3079f, 0.0113f, 0, 1.0071f};
  gen_coord(GL_Q, GL_EYE_LINEAR, pq);
  glScalef(0.5f, 0.5f, 0.5f);
  case_grid(6);
  glPopMatrix();
  glGetTexGenfv(GL_Q, GL_EYE_PLANE, got);
  log_floats("Q eye plane", 4, got);
  log_error("after drawing");
  return case_finish();
}
