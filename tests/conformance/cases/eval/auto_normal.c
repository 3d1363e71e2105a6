/* GL_AUTO_NORMAL: a lit bicubic patch whose normals are the normalized cross product of the
 * partial derivatives (GL_MAP2_VERTEX_3, left; GL_MAP2_VERTEX_4 with varying w, right), and
 * the evaluated normals read back through lit feedback colours. */
#include "case.h"

static const GLfloat kPatch[4][4][3] = {
    {{-1, -1, 0}, {-0.33f, -1, 0.6f}, {0.33f, -1, 0.6f}, {1, -1, 0}},
    {{-1, -0.33f, 0.6f}, {-0.33f, -0.33f, 1.2f}, {0.33f, -0.33f, 1.2f}, {1, -0.33f, 0.6f}},
    {{-1, 0.33f, 0.6f}, {-0.33f, 0.33f, 1.2f}, {0.33f, 0.33f, 1.2f}, {1, 0.33f, 0.6f}},
    {{-1, 1, 0}, {-0.33f, 1, 0.6f}, {0.33f, 1, 0.6f}, {1, 1, 0}}};

int main(int argc, char** argv) {
  case_init(argc, argv, 96, 48);
  glClearColor(0, 0, 0.2f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glOrtho(-1.2, 1.2, -1.2, 1.2, -2, 2);
  glMatrixMode(GL_MODELVIEW);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const GLfloat pos[4] = {0.5f, 0.5f, 1, 0};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glEnable(GL_AUTO_NORMAL);
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 4, &kPatch[0][0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  glMapGrid2f(12, 0, 1, 12, 0, 1);
  glViewport(0, 0, 48, 48);
  glEvalMesh2(GL_FILL, 0, 12, 0, 12);

  GLfloat p4[4][4][4];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const float w = 1.0f + 0.5f * (float)((i + j) % 2);
      for (int k = 0; k < 3; ++k) p4[i][j][k] = kPatch[i][j][k] * w;
      p4[i][j][3] = w;
    }
  glMap2f(GL_MAP2_VERTEX_4, 0, 1, 4, 4, 0, 1, 16, 4, &p4[0][0][0]);
  glEnable(GL_MAP2_VERTEX_4);
  glViewport(48, 0, 48, 48);
  glEvalMesh2(GL_FILL, 0, 12, 0, 12);

  /* The lit colour depends only on the normal: read it back at a few (u, v). */
  GLfloat buf[256];
  glFeedbackBuffer(256, GL_3D_COLOR, buf);
  glRenderMode(GL_FEEDBACK);
  glBegin(GL_POINTS);
  glEvalCoord2f(0.25f, 0.5f);
  glEvalCoord2f(0.8f, 0.1f);
  glEnd();
  glDisable(GL_MAP2_VERTEX_4);
  glBegin(GL_POINTS);
  glEvalCoord2f(0.25f, 0.5f);
  glEvalCoord2f(0.8f, 0.1f);
  glEnd();
  /* A normal map is ignored while AUTO_NORMAL is on, used when it is off. */
  const GLfloat nrm[1][3] = {{0, 0, 1}};
  glMap2f(GL_MAP2_NORMAL, 0, 1, 3, 1, 0, 1, 3, 1, &nrm[0][0]);
  glEnable(GL_MAP2_NORMAL);
  glBegin(GL_POINTS);
  glEvalCoord2f(0.8f, 0.1f);
  glEnd();
  glDisable(GL_AUTO_NORMAL);
  glBegin(GL_POINTS);
  glEvalCoord2f(0.8f, 0.1f);
  glEnd();
  GLint n = glRenderMode(GL_RENDER);
  log_int("glRenderMode(GL_RENDER)", n);
  for (int i = 0; i + 8 <= n; i += 8) log_floats("GL_POINT_TOKEN", 8, buf + i);
  GLboolean b;
  glGetBooleanv(GL_AUTO_NORMAL, &b);
  log_int("GL_AUTO_NORMAL", b);
  log_error("after evaluation");
  return case_finish();
}
