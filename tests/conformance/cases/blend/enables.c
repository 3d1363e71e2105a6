/* glEnable/glIsEnabled of the fragment operation capabilities, their initial values and
 * GL_ENABLE_BIT push/pop. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

#include <GL/glext.h>

static const GLenum kCaps[] = {GL_ALPHA_TEST,     GL_BLEND,          GL_FOG,
                               GL_COLOR_LOGIC_OP, GL_INDEX_LOGIC_OP, GL_COLOR_SUM,
                               GL_DITHER,         GL_STENCIL_TEST,   GL_POINT_SMOOTH,
                               GL_LINE_SMOOTH,    GL_POLYGON_SMOOTH};
enum { kCount = sizeof kCaps / sizeof kCaps[0] };

static void logCaps(const char* what) {
  GLint v[kCount];
  for (int i = 0; i < kCount; ++i) v[i] = glIsEnabled(kCaps[i]);
  log_ints(what, kCount, v);
}

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  glEnable(GL_DITHER); /* case_init disables it; GL's default is on */
  logCaps("initial");
  log_error("after glIsEnabled");
  glPushAttrib(GL_ENABLE_BIT);
  for (int i = 0; i < kCount; ++i) {
    if (glIsEnabled(kCaps[i]))
      glDisable(kCaps[i]);
    else
      glEnable(kCaps[i]);
  }
  log_error("after toggling");
  logCaps("toggled");
  glPopAttrib();
  logCaps("popped");
  return case_finish();
}
