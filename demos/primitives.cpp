// softgl-primitives: one cell per GL primitive type (all ten), each vertex
// with its own colour under flat shading, so every cell also shows which
// vertex provokes the colour of each point, line and polygon.
#include <GL/gl.h>
#include <GL/glu.h>

#include "demo_harness.hpp"

struct CellVertex {
  GLfloat x, y;  // in the cell, [0, 1]^2
};

static const GLfloat kPalette[][3] = {
    {1.0f, 0.2f, 0.2f}, {0.2f, 1.0f, 0.2f}, {0.3f, 0.4f, 1.0f}, {1.0f, 1.0f, 0.2f},
    {1.0f, 0.3f, 1.0f}, {0.2f, 1.0f, 1.0f}, {1.0f, 0.6f, 0.1f}, {0.9f, 0.9f, 0.9f},
};

// Draws `count` vertices as `mode` in grid cell (column, row).
static void drawCell(GLenum mode, int column, int row, const CellVertex* vertices, int count) {
  glPushMatrix();
  glTranslatef(static_cast<GLfloat>(column), static_cast<GLfloat>(row), 0.0f);
  glBegin(mode);
  for (int i = 0; i < count; i++) {
    glColor3fv(kPalette[i % 8]);
    glVertex2f(0.1f + 0.8f * vertices[i].x, 0.1f + 0.8f * vertices[i].y);
  }
  glEnd();
  glPopMatrix();
}

int main(int argc, char** argv) {
  DemoOptions options;
  OffscreenTarget target;
  if (!startDemo(argc, argv, "primitives.png", &options, &target)) return 1;

  // Five columns and two rows of unit cells.
  glViewport(0, 0, options.width, options.height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0.0, 5.0, 0.0, 2.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glShadeModel(GL_FLAT);
  glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glPointSize(4.0f);

  static const CellVertex scatter[] = {{0.05f, 0.1f},  {0.3f, 0.8f},  {0.55f, 0.2f}, {0.8f, 0.9f},
                                       {0.95f, 0.45f}, {0.15f, 0.5f}, {0.5f, 0.55f}, {0.7f, 0.05f}};
  static const CellVertex zigzag[] = {{0.0f, 0.0f}, {0.1f, 1.0f}, {0.35f, 0.05f}, {0.45f, 0.9f},
                                      {0.7f, 0.1f}, {0.8f, 1.0f}, {1.0f, 0.2f}};
  static const CellVertex triangles[] = {{0.0f, 0.0f},   {0.45f, 0.1f}, {0.1f, 0.6f},
                                         {0.55f, 0.45f}, {1.0f, 0.3f},  {0.8f, 1.0f}};
  static const CellVertex fan[] = {{0.5f, 0.5f}, {1.0f, 0.4f},  {0.85f, 0.95f}, {0.3f, 1.0f},
                                   {0.0f, 0.6f}, {0.1f, 0.05f}, {0.6f, 0.0f}};
  static const CellVertex quads[] = {{0.0f, 0.0f},  {0.45f, 0.05f}, {0.4f, 0.45f}, {0.05f, 0.4f},
                                     {0.55f, 0.5f}, {1.0f, 0.6f},   {0.9f, 1.0f},  {0.5f, 0.95f}};
  static const CellVertex quadStrip[] = {{0.0f, 0.1f},  {0.05f, 0.9f},  {0.3f, 0.0f},
                                         {0.35f, 1.0f}, {0.65f, 0.15f}, {0.7f, 0.85f},
                                         {1.0f, 0.05f}, {0.95f, 1.0f}};
  static const CellVertex pentagon[] = {
      {0.5f, 0.0f}, {1.0f, 0.35f}, {0.8f, 1.0f}, {0.2f, 1.0f}, {0.0f, 0.35f}};

  drawCell(GL_POINTS, 0, 1, scatter, 8);
  drawCell(GL_LINES, 1, 1, scatter, 8);
  drawCell(GL_LINE_STRIP, 2, 1, zigzag, 7);
  drawCell(GL_LINE_LOOP, 3, 1, pentagon, 5);
  drawCell(GL_TRIANGLES, 4, 1, triangles, 6);
  drawCell(GL_TRIANGLE_STRIP, 0, 0, zigzag, 7);
  drawCell(GL_TRIANGLE_FAN, 1, 0, fan, 7);
  drawCell(GL_QUADS, 2, 0, quads, 8);
  drawCell(GL_QUAD_STRIP, 3, 0, quadStrip, 8);
  drawCell(GL_POLYGON, 4, 0, pentagon, 5);

  return finishDemo("softgl-primitives", options, &target);
}
