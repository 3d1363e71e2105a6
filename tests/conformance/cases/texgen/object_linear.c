/* GL_OBJECT_LINEAR (GL 1.5 2.11.4): coordinates from object-space planes, unaffected by the
 * modelview; S, T, R and Q generated, R and Q reaching the texture through the texture matrix
 * (Q also divides: a projective texture). */

#include "gen_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 96, 96);
  gen_stage();
  gen_texture();
  const GLfloat ps[4] = {0.513f, 0.2437f, 0.0113f, 0.4871f},
                pt[4] = {-0.0917f, 0.6123f, 0.2951f, 0.5133f};
  const GLfloat pr[4] = {0.3071f, 0.2933f, 1.0129f, 0.1037f},
                pq[4] = {0.2113f, 0.0971f, 0.0123f, 1.0137f};
  gen_coord(GL_S, GL_OBJECT_LINEAR, ps);
  gen_coord(GL_T, GL_OBJECT_LINEAR, pt);
  log_error("after S, T planes");
  gen_grids(); /* top right rotated: the planes follow the object, so the pattern turns */
  gen_coord(GL_R, GL_OBJECT_LINEAR, pr);
  gen_select_coords(2, 1);
  gen_sphere_at(-0.6f, -0.6f);
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  gen_coord(GL_Q, GL_OBJECT_LINEAR, pq);
  glPushMatrix();
  glTranslatef(0.6f, -0.6f, 0);
  glScalef(0.5f, 0.5f, 0.5f);
  case_grid(6);
  glPopMatrix();
  log_error("after drawing");
  GLfloat got[4];
  glGetTexGenfv(GL_Q, GL_OBJECT_PLANE, got);
  log_floats("Q object plane", 4, got);
  glGetTexGenfv(GL_T, GL_EYE_PLANE, got);
  log_floats("T eye plane (default)", 4, got);
  GLint m;
  glGetTexGeniv(GL_R, GL_TEXTURE_GEN_MODE, &m);
  log_int("R mode", m);
  return case_finish();
}
