// glTexEnv, glTexGen and their queries through the entry points: values,
// conversions, errors, the active unit, glPushAttrib and display lists.
#include <cmath>

#include "state/vertex/immediate_input.hpp"
#include "state_queries_support.hpp"

namespace softgl::state {
namespace {

using apitest::error;
using apitest::getInt;
using apitest::TestContext;

GLint envInt(GLenum pname) {
  GLint v[4] = {};
  glGetTexEnviv(GL_TEXTURE_ENV, pname, v);
  return v[0];
}

TEST(StateTexEnv, InitialValues) {
  TestContext t;
  EXPECT_EQ(envInt(GL_TEXTURE_ENV_MODE), GL_MODULATE);
  EXPECT_EQ(envInt(GL_COMBINE_RGB), GL_MODULATE);
  EXPECT_EQ(envInt(GL_SOURCE2_RGB), GL_CONSTANT);
  EXPECT_EQ(envInt(GL_OPERAND2_RGB), GL_SRC_ALPHA);
  EXPECT_EQ(envInt(GL_OPERAND0_ALPHA), GL_SRC_ALPHA);
  EXPECT_EQ(envInt(GL_RGB_SCALE), 1);
  GLint q[4] = {};
  glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, q);
  EXPECT_EQ(q[0], GL_EYE_LINEAR);
  GLdouble p[4] = {};
  glGetTexGendv(GL_T, GL_OBJECT_PLANE, p);
  EXPECT_EQ(p[1], 1.0);
  glGetTexGendv(GL_R, GL_EYE_PLANE, p);
  EXPECT_EQ(p[0] + p[1] + p[2] + p[3], 0.0);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

TEST(StateTexEnv, ValuesFollowTheActiveUnit) {
  TestContext t;
  glActiveTexture(GL_TEXTURE2);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
  glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 4.0f);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_ALPHA, GL_TEXTURE3);
  const GLfloat color[4] = {0.25f, 2.0f, -1.0f, 0.5f};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, color);
  EXPECT_EQ(envInt(GL_TEXTURE_ENV_MODE), GL_COMBINE);
  EXPECT_EQ(envInt(GL_SOURCE1_ALPHA), GL_TEXTURE3);
  GLfloat c[4] = {};
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, c);
  EXPECT_EQ(c[0], 0.25f);
  EXPECT_EQ(c[1], 1.0f);  // clamped when set
  EXPECT_EQ(c[2], 0.0f);
  GLfloat scale = 0;
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_RGB_SCALE, &scale);
  EXPECT_EQ(scale, 4.0f);
  glActiveTexture(GL_TEXTURE0);
  EXPECT_EQ(envInt(GL_TEXTURE_ENV_MODE), GL_MODULATE);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

TEST(StateTexEnv, IntegerColourMapsOntoTheUnitRange) {
  TestContext t;
  const GLint color[4] = {0x7fffffff, 0, 0x3fffffff, -5};
  glTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, color);
  GLfloat c[4] = {};
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, c);
  EXPECT_EQ(c[0], 1.0f);
  EXPECT_NEAR(c[2], 0.5f, 1e-6f);
  EXPECT_EQ(c[3], 0.0f);
  GLint ci[4] = {};
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, ci);
  EXPECT_EQ(ci[0], 0x7fffffff);
}

TEST(StateTexEnv, Errors) {
  TestContext t;
  glTexEnvi(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ONE);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_DOT3_RGB);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, GL_SRC_COLOR);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE4);  // beyond GL_MAX_TEXTURE_UNITS
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 3.0f);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, std::nanf(""));
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, float(GL_REPLACE) + 0.5f);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, 1.0f);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  GLint v = 0;
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_GEN_MODE, &v);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(envInt(GL_TEXTURE_ENV_MODE), GL_MODULATE);  // nothing changed
  EXPECT_EQ(envInt(GL_RGB_SCALE), 1);
  glBegin(GL_POINTS);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnd();
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  EXPECT_EQ(envInt(GL_TEXTURE_ENV_MODE), GL_MODULATE);
}

TEST(StateTexEnv, LodBiasOfTheFilterControl) {
  TestContext t;
  glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, -1.5f);
  GLfloat b = 0;
  glGetTexEnvfv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, &b);
  EXPECT_EQ(b, -1.5f);
  glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
}

TEST(StateTexGen, EyePlaneUsesTheModelviewAtCallTime) {
  TestContext t;
  glTranslatef(0, 0, -2);  // inverse: z + 2
  const GLfloat plane[4] = {0, 0, 1, 0};
  glTexGenfv(GL_R, GL_EYE_PLANE, plane);
  glLoadIdentity();
  GLdouble p[4] = {};
  glGetTexGendv(GL_R, GL_EYE_PLANE, p);
  EXPECT_EQ(p[2], 1.0);
  EXPECT_EQ(p[3], 2.0);
  glGetTexGendv(GL_R, GL_OBJECT_PLANE, p);
  EXPECT_EQ(p[2], 0.0);
  const GLint obj[4] = {1, 2, 3, 4};
  glTexGeniv(GL_Q, GL_OBJECT_PLANE, obj);
  GLfloat f[4] = {};
  glGetTexGenfv(GL_Q, GL_OBJECT_PLANE, f);
  EXPECT_EQ(f[3], 4.0f);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

TEST(StateTexGen, ModesPerCoordinateAndErrors) {
  TestContext t;
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
  glTexGend(GL_Q, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);  // S and T only
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);  // S, T, R only
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glTexGeni(GL_TEXTURE_2D, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glTexGenf(GL_S, GL_EYE_PLANE, 1.0f);  // a plane is a vector
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_LINEAR);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  GLint m[4] = {};
  glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, m);
  EXPECT_EQ(m[0], GL_SPHERE_MAP);
  glGetTexGeniv(GL_R, GL_TEXTURE_GEN_MODE, m);
  EXPECT_EQ(m[0], GL_NORMAL_MAP);
  glGetTexGeniv(GL_Q, GL_TEXTURE_GEN_MODE, m);
  EXPECT_EQ(m[0], GL_OBJECT_LINEAR);
}

TEST(StateTexGen, EnablesPerUnitAndAttribStack) {
  TestContext t;
  glActiveTexture(GL_TEXTURE1);
  glEnable(GL_TEXTURE_GEN_T);
  EXPECT_TRUE(glIsEnabled(GL_TEXTURE_GEN_T));
  glActiveTexture(GL_TEXTURE0);
  EXPECT_FALSE(glIsEnabled(GL_TEXTURE_GEN_T));
  glPushAttrib(GL_ENABLE_BIT);
  glActiveTexture(GL_TEXTURE1);
  glDisable(GL_TEXTURE_GEN_T);
  glEnable(GL_TEXTURE_GEN_Q);
  glActiveTexture(GL_TEXTURE0);
  glPopAttrib();
  glActiveTexture(GL_TEXTURE1);
  EXPECT_TRUE(glIsEnabled(GL_TEXTURE_GEN_T));  // every unit's, not only the active one
  EXPECT_FALSE(glIsEnabled(GL_TEXTURE_GEN_Q));
  GLboolean b = GL_FALSE;
  glGetBooleanv(GL_TEXTURE_GEN_T, &b);
  EXPECT_EQ(b, GL_TRUE);

  glPushAttrib(GL_TEXTURE_BIT);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glActiveTexture(GL_TEXTURE3);
  glPopAttrib();
  EXPECT_EQ(getInt(GL_ACTIVE_TEXTURE), GL_TEXTURE1);
  EXPECT_EQ(envInt(GL_TEXTURE_ENV_MODE), GL_MODULATE);
  GLint m = 0;
  glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, &m);
  EXPECT_EQ(m, GL_EYE_LINEAR);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

TEST(StateTexEnv, CompiledIntoDisplayLists) {
  TestContext t;
  glNewList(1, GL_COMPILE);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
  const GLfloat plane[4] = {0, 0, 0, 3};
  glTexGenfv(GL_S, GL_OBJECT_PLANE, plane);
  glEndList();
  EXPECT_EQ(envInt(GL_TEXTURE_ENV_MODE), GL_MODULATE);  // compiled, not executed
  glActiveTexture(GL_TEXTURE1);
  glCallList(1);  // acts on the unit active at execution
  EXPECT_EQ(envInt(GL_TEXTURE_ENV_MODE), GL_ADD);
  GLfloat p[4] = {};
  glGetTexGenfv(GL_S, GL_OBJECT_PLANE, p);
  EXPECT_EQ(p[3], 3.0f);
  glActiveTexture(GL_TEXTURE0);
  EXPECT_EQ(envInt(GL_TEXTURE_ENV_MODE), GL_MODULATE);
}

TEST(StateTexCoordRecording, OnlyTheUnitsChosenAtBeginAreRecorded) {
  Context ctx({});
  begin(ctx, GL_TRIANGLES);
  EXPECT_EQ(ctx.batch.texcoordUnits, 0);  // nothing live
  // As validate() would choose for live units 1 and 3 that read coordinates.
  ctx.batch.texcoordUnits = 0b1010;
  multiTexCoord(ctx, GL_TEXTURE1, 1, 2, 3, 4);
  multiTexCoord(ctx, GL_TEXTURE3, 5, 6, 7, 8);
  vertex(ctx, 0, 0, 0, 1);
  multiTexCoord(ctx, GL_TEXTURE1, 9, 9, 9, 9);  // after the vertex: the next one's
  vertex(ctx, 1, 0, 0, 1);
  EXPECT_TRUE(ctx.batch.texcoord[0].empty());
  EXPECT_TRUE(ctx.batch.texcoord[2].empty());
  ASSERT_EQ(ctx.batch.texcoord[1].size(), 2u);
  EXPECT_EQ(ctx.batch.texcoord[1][0], glm::vec4(1, 2, 3, 4));
  EXPECT_EQ(ctx.batch.texcoord[1][1], glm::vec4(9, 9, 9, 9));
  EXPECT_EQ(ctx.batch.texcoord[3][1], glm::vec4(5, 6, 7, 8));
  end(ctx);
}

}  // namespace
}  // namespace softgl::state
