// gluErrorString, gluGetString, gluCheckExtension, and the quadric object's
// errors through the public entry points of libGLU.so.1.
#include <cstring>
#include <string>

#include "gl_context.hpp"

namespace softgl::glu::test {
namespace {

std::string text(const GLubyte* s) {
  return s ? reinterpret_cast<const char*>(s) : "(null)";
}

TEST(GluStrings, ErrorStringsForGlAndGluErrors) {
  EXPECT_EQ(text(gluErrorString(GL_NO_ERROR)), "no error");
  EXPECT_EQ(text(gluErrorString(GL_INVALID_ENUM)), "invalid enumerant");
  EXPECT_EQ(text(gluErrorString(GL_INVALID_VALUE)), "invalid value");
  EXPECT_EQ(text(gluErrorString(GL_INVALID_OPERATION)), "invalid operation");
  EXPECT_EQ(text(gluErrorString(GL_STACK_OVERFLOW)), "stack overflow");
  EXPECT_EQ(text(gluErrorString(GL_STACK_UNDERFLOW)), "stack underflow");
  EXPECT_EQ(text(gluErrorString(GL_OUT_OF_MEMORY)), "out of memory");
  EXPECT_EQ(text(gluErrorString(GLU_INVALID_ENUM)), "invalid enumerant");
  EXPECT_EQ(text(gluErrorString(GLU_INVALID_VALUE)), "invalid value");
  EXPECT_EQ(text(gluErrorString(GLU_OUT_OF_MEMORY)), "out of memory");
  EXPECT_EQ(text(gluErrorString(GLU_INVALID_OPERATION)), "invalid operation");
  EXPECT_EQ(gluErrorString(0x1234), nullptr);
}

TEST(GluStrings, VersionAndExtensions) {
  EXPECT_EQ(text(gluGetString(GLU_VERSION)).substr(0, 3), "1.3");
  EXPECT_NE(gluGetString(GLU_EXTENSIONS), nullptr);
  EXPECT_EQ(gluGetString(GL_VENDOR), nullptr);  // a GL name is not a GLU one
}

TEST(GluStrings, CheckExtensionMatchesWholeNames) {
  const auto* list = reinterpret_cast<const GLubyte*>("GL_EXT_foo GL_ARB_bar_baz GL_EXT_q");
  auto has = [&](const char* name) {
    return gluCheckExtension(reinterpret_cast<const GLubyte*>(name), list) == GL_TRUE;
  };
  EXPECT_TRUE(has("GL_EXT_foo"));
  EXPECT_TRUE(has("GL_ARB_bar_baz"));
  EXPECT_TRUE(has("GL_EXT_q"));
  EXPECT_FALSE(has("GL_ARB_bar"));
  EXPECT_FALSE(has("GL_EXT_fo"));
  EXPECT_FALSE(has("foo"));
  EXPECT_FALSE(has(""));
}

std::vector<GLenum> g_errors;
void GLAPIENTRY recordError(GLenum error) {
  g_errors.push_back(error);
}

class GluQuadric : public GluWithContext {
 protected:
  void SetUp() override {
    GluWithContext::SetUp();
    g_errors.clear();
    quad_ = gluNewQuadric();
    ASSERT_NE(quad_, nullptr);
    gluQuadricCallback(quad_, GLU_ERROR, reinterpret_cast<_GLUfuncptr>(recordError));
    glViewport(0, 0, kSize, kSize);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(-1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glColor3f(1.0f, 1.0f, 1.0f);
  }
  void TearDown() override {
    gluDeleteQuadric(quad_);
    GluWithContext::TearDown();
  }
  int drawnDiskPixels() {
    glClear(GL_COLOR_BUFFER_BIT);
    gluDisk(quad_, 0.0, 0.9, 12, 1);
    return litPixels();
  }
  GLUquadric* quad_ = nullptr;
};

TEST_F(GluQuadric, BadEnumsReportInvalidEnumAndKeepTheStyle) {
  gluQuadricDrawStyle(quad_, GLU_LINE);
  gluQuadricDrawStyle(quad_, GLU_SMOOTH);  // a quadric token, but not a draw style
  gluQuadricNormals(quad_, GLU_FILL);
  gluQuadricOrientation(quad_, GLU_NONE);
  gluQuadricCallback(quad_, GLU_TESS_BEGIN, nullptr);
  EXPECT_EQ(g_errors, (std::vector<GLenum>(4, GLU_INVALID_ENUM)));
  // Still LINE: an outline covers far fewer pixels than the filled disk
  // (a 12-gon of radius 14.4 pixels, about 620).
  const int outline = drawnDiskPixels();
  EXPECT_GT(outline, 0);
  EXPECT_LT(outline, 400);
  gluQuadricDrawStyle(quad_, GLU_FILL);
  EXPECT_GT(drawnDiskPixels(), 550);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(GluQuadric, BadValuesReportInvalidValueAndDrawNothing) {
  glClear(GL_COLOR_BUFFER_BIT);
  gluSphere(quad_, -1.0, 8, 8);
  gluCylinder(quad_, 1.0, 1.0, 1.0, 1, 1);
  gluDisk(quad_, 0.5, 0.25, 8, 1);
  gluPartialDisk(quad_, 0.0, 1.0, 8, 0, 0.0, 90.0);
  EXPECT_EQ(g_errors, (std::vector<GLenum>(4, GLU_INVALID_VALUE)));
  EXPECT_EQ(litPixels(), 0);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(GluQuadric, NoCallbackMeansSilentErrors) {
  gluQuadricCallback(quad_, GLU_ERROR, nullptr);
  gluSphere(quad_, -1.0, 8, 8);
  gluQuadricDrawStyle(quad_, 0);
  EXPECT_TRUE(g_errors.empty());
}

TEST_F(GluQuadric, SphereCoversItsProjectedDisk) {
  glClear(GL_COLOR_BUFFER_BIT);
  gluSphere(quad_, 0.9, 32, 16);  // unlit: a white disk of radius 0.9
  EXPECT_GT(litPixels(), 600);
  EXPECT_LT(litPixels(), 700);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

}  // namespace
}  // namespace softgl::glu::test
