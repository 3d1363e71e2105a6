/* glMap2 with glMapGrid2 and glEvalMesh2 in GL_FILL, GL_LINE and GL_POINT: a bicubic patch with
 * a bilinear colour map, one mode per third of the image; a partial mesh (i1 > 0). */
#include "case.h"

static const GLfloat kPatch[4][4][3] = {
    {{-1, -1, 0}, {-0.33f, -1, 0.5f}, {0.33f, -1, -0.5f}, {1, -1, 0}},
    {{-1, -0.33f, 0.5f}, {-0.33f, -0.33f, 1}, {0.33f, -0.33f, 0}, {1, -0.33f, -0.5f}},
    {{-1, 0.33f, -0.5f}, {-0.33f, 0.33f, 0}, {0.33f, 0.33f, 1}, {1, 0.33f, 0.5f}},
    {{-1, 1, 0}, {-0.33f, 1, -0.5f}, {0.33f, 1, 0.5f}, {1, 1, 0}}};
static const GLfloat kColors[2][2][4] = {{{1, 0, 0, 1}, {0, 1, 0, 1}},
                                         {{0, 0, 1, 1}, {1, 1, 0, 1}}};

static void viewport(int k) {
  glViewport(2 + 42 * k, 2, 40, 40);
}

int main(int argc, char** argv) {
  case_init(argc, argv, 128, 44);
  glClearColor(0.1f, 0.1f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glOrtho(-1.1, 1.1, -1.1, 1.1, -2, 2);
  glMatrixMode(GL_MODELVIEW);
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 4, &kPatch[0][0][0]);
  glMap2f(GL_MAP2_COLOR_4, 0, 1, 4, 2, 0, 1, 8, 2, &kColors[0][0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  glEnable(GL_MAP2_COLOR_4);
  glMapGrid2f(8, 0, 1, 8, 0, 1);
  viewport(0);
  glEvalMesh2(GL_FILL, 0, 8, 0, 8);
  viewport(1);
  glEvalMesh2(GL_LINE, 0, 8, 0, 8);
  viewport(2);
  glPointSize(2);
  glEvalMesh2(GL_POINT, 2, 8, 0, 6);
  log_error("after glEvalMesh2");
  glEvalMesh2(GL_POLYGON, 0, 1, 0, 1);
  log_error("glEvalMesh2(GL_POLYGON)");
  glBegin(GL_POINTS);
  glEvalMesh2(GL_FILL, 0, 1, 0, 1);
  glEnd();
  log_error("glEvalMesh2 inside glBegin/glEnd");
  return case_finish();
}
