// glLight, glLightModel, glMaterial, glColorMaterial: values, conversions,
// errors and the state errors leave.
#include <gtest/gtest.h>

#include "state/transform/lighting.hpp"
#include "state/transform/matrices.hpp"
#include "state/vertex/immediate_input.hpp"

namespace softgl::state {
namespace {

TEST(StateLighting, PositionAndSpotDirectionUseTheModelviewAtCallTime) {
  Context ctx({});
  translate(ctx, 1, 2, 3);
  rotate(ctx, 90, 0, 0, 1);  // x -> y
  lightfv(ctx, GL_LIGHT1, GL_POSITION, {1, 0, 0, 1});
  lightfv(ctx, GL_LIGHT1, GL_SPOT_DIRECTION, {1, 0, 0, 0});
  lightfv(ctx, GL_LIGHT2, GL_POSITION, {1, 0, 0, 0});  // directional: no translation
  loadIdentity(ctx);                                   // later changes do not move them
  const Light& l = ctx.lighting.lights[1];
  EXPECT_NEAR(l.positionEye.x, 1.0f, 1e-6f);
  EXPECT_NEAR(l.positionEye.y, 3.0f, 1e-6f);
  EXPECT_NEAR(l.positionEye.z, 3.0f, 1e-6f);
  EXPECT_EQ(l.positionEye.w, 1.0f);
  EXPECT_NEAR(l.spotDirectionEye.x, 0.0f, 1e-6f);  // direction: no translation
  EXPECT_NEAR(l.spotDirectionEye.y, 1.0f, 1e-6f);
  const Light& d = ctx.lighting.lights[2];
  EXPECT_NEAR(d.positionEye.x, 0.0f, 1e-6f);
  EXPECT_NEAR(d.positionEye.y, 1.0f, 1e-6f);
  EXPECT_EQ(d.positionEye.w, 0.0f);
  EXPECT_EQ(ctx.error, GL_NO_ERROR);
}

TEST(StateLighting, InitialValuesFollowTheSpec) {
  Context ctx({});
  EXPECT_EQ(ctx.lighting.lights[0].diffuse, glm::vec4(1, 1, 1, 1));
  EXPECT_EQ(ctx.lighting.lights[1].diffuse, glm::vec4(0, 0, 0, 1));
  EXPECT_EQ(ctx.lighting.lights[0].positionEye, glm::vec4(0, 0, 1, 0));
  EXPECT_EQ(ctx.lighting.modelAmbient, glm::vec4(0.2f, 0.2f, 0.2f, 1));
}

TEST(StateLighting, RangeErrorsLeaveTheLightUnchanged) {
  struct Bad {
    GLenum pname;
    float value;
    GLenum error;
  };
  const Bad bad[] = {{GL_SPOT_CUTOFF, 91, GL_INVALID_VALUE},
                     {GL_SPOT_CUTOFF, -1, GL_INVALID_VALUE},
                     {GL_SPOT_CUTOFF, 179.9f, GL_INVALID_VALUE},
                     {GL_SPOT_EXPONENT, 128.5f, GL_INVALID_VALUE},
                     {GL_SPOT_EXPONENT, -0.5f, GL_INVALID_VALUE},
                     {GL_CONSTANT_ATTENUATION, -1, GL_INVALID_VALUE},
                     {GL_LINEAR_ATTENUATION, -1, GL_INVALID_VALUE},
                     {GL_QUADRATIC_ATTENUATION, -1, GL_INVALID_VALUE},
                     {GL_AMBIENT, 1, GL_INVALID_ENUM},  // vector pname in a scalar form
                     {GL_SHININESS, 1, GL_INVALID_ENUM}};
  for (const Bad& b : bad) {
    Context ctx({});
    const Light before = ctx.lighting.lights[0];
    lightf(ctx, GL_LIGHT0, b.pname, b.value);
    EXPECT_EQ(ctx.error, b.error) << std::hex << b.pname << " " << b.value;
    const Light& after = ctx.lighting.lights[0];
    EXPECT_EQ(after.spotCutoff, before.spotCutoff);
    EXPECT_EQ(after.spotExponent, before.spotExponent);
    EXPECT_EQ(after.constantAttenuation, before.constantAttenuation);
    EXPECT_EQ(after.linearAttenuation, before.linearAttenuation);
    EXPECT_EQ(after.ambient, before.ambient);
  }
  Context ctx({});
  lightf(ctx, GL_LIGHT0, GL_SPOT_CUTOFF, 180);
  lightf(ctx, GL_LIGHT0, GL_SPOT_CUTOFF, 90);
  lightf(ctx, GL_LIGHT0, GL_SPOT_EXPONENT, 128);
  EXPECT_EQ(ctx.error, GL_NO_ERROR);
  lightfv(ctx, GL_LIGHT0 + kMaxLights, GL_DIFFUSE, {0, 0, 0, 0});
  EXPECT_EQ(ctx.error, GL_INVALID_ENUM);
}

TEST(StateLighting, IntegerColoursMapLinearlyPositionsDoNot) {
  Context ctx({});
  const GLint max = 2147483647;
  lightiv(ctx, GL_LIGHT0, GL_AMBIENT, {max, 0, -max - 1, max});
  const glm::vec4 a = ctx.lighting.lights[0].ambient;
  EXPECT_FLOAT_EQ(a.r, 1.0f);
  EXPECT_NEAR(a.g, 0.0f, 1e-9f);
  EXPECT_FLOAT_EQ(a.b, -1.0f);
  lightiv(ctx, GL_LIGHT0, GL_POSITION, {3, 4, 5, 1});
  EXPECT_EQ(ctx.lighting.lights[0].positionEye, glm::vec4(3, 4, 5, 1));
  lighti(ctx, GL_LIGHT0, GL_SPOT_CUTOFF, 45);
  EXPECT_EQ(ctx.lighting.lights[0].spotCutoff, 45.0f);
  EXPECT_EQ(ctx.error, GL_NO_ERROR);
}

TEST(StateLighting, LightModel) {
  Context ctx({});
  lightModelfv(ctx, GL_LIGHT_MODEL_AMBIENT, {0.1f, 0.2f, 0.3f, 0.4f});
  lightModeli(ctx, GL_LIGHT_MODEL_TWO_SIDE, 7);
  lightModelf(ctx, GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
  lightModeli(ctx, GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  EXPECT_EQ(ctx.error, GL_NO_ERROR);
  EXPECT_EQ(ctx.lighting.modelAmbient, glm::vec4(0.1f, 0.2f, 0.3f, 0.4f));
  EXPECT_TRUE(ctx.lighting.twoSide);
  EXPECT_TRUE(ctx.lighting.localViewer);
  EXPECT_EQ(ctx.lighting.colorControl, static_cast<GLenum>(GL_SEPARATE_SPECULAR_COLOR));
  lightModeli(ctx, GL_LIGHT_MODEL_COLOR_CONTROL, GL_FLAT);
  EXPECT_EQ(ctx.error, GL_INVALID_ENUM);
  EXPECT_EQ(ctx.lighting.colorControl, static_cast<GLenum>(GL_SEPARATE_SPECULAR_COLOR));
  ctx.error = GL_NO_ERROR;
  lightModelf(ctx, GL_LIGHT_MODEL_AMBIENT, 1);
  EXPECT_EQ(ctx.error, GL_INVALID_ENUM);
  ctx.error = GL_NO_ERROR;
  lightModelf(ctx, GL_POSITION, 1);
  EXPECT_EQ(ctx.error, GL_INVALID_ENUM);
}

TEST(StateLighting, MaterialFacesAndErrors) {
  Context ctx({});
  materialfv(ctx, GL_BACK, GL_AMBIENT_AND_DIFFUSE, {0.5f, 0.25f, 0.125f, 1});
  EXPECT_EQ(ctx.lighting.material[1].ambient, glm::vec4(0.5f, 0.25f, 0.125f, 1));
  EXPECT_EQ(ctx.lighting.material[1].diffuse, glm::vec4(0.5f, 0.25f, 0.125f, 1));
  EXPECT_EQ(ctx.lighting.material[0].diffuse, glm::vec4(0.8f, 0.8f, 0.8f, 1));
  materialf(ctx, GL_FRONT_AND_BACK, GL_SHININESS, 64);
  EXPECT_EQ(ctx.lighting.material[0].shininess, 64.0f);
  EXPECT_EQ(ctx.lighting.material[1].shininess, 64.0f);
  materiali(ctx, GL_FRONT, GL_SHININESS, 129);
  EXPECT_EQ(ctx.error, GL_INVALID_VALUE);
  EXPECT_EQ(ctx.lighting.material[0].shininess, 64.0f);
  ctx.error = GL_NO_ERROR;
  materialfv(ctx, GL_LEFT, GL_EMISSION, {1, 1, 1, 1});
  EXPECT_EQ(ctx.error, GL_INVALID_ENUM);
  ctx.error = GL_NO_ERROR;
  materialf(ctx, GL_FRONT, GL_EMISSION, 1);  // scalar form takes only GL_SHININESS
  EXPECT_EQ(ctx.error, GL_INVALID_ENUM);
  EXPECT_EQ(ctx.lighting.material[0].emission, glm::vec4(0, 0, 0, 1));
  ctx.error = GL_NO_ERROR;
  materialiv(ctx, GL_FRONT, GL_SPECULAR, {2147483647, 0, 0, 2147483647});
  EXPECT_FLOAT_EQ(ctx.lighting.material[0].specular.r, 1.0f);
  materialfv(ctx, GL_FRONT, GL_COLOR_INDEXES, {1, 2, 3, 0});  // accepted, stored only
  EXPECT_EQ(ctx.error, GL_NO_ERROR);
  EXPECT_EQ(ctx.lighting.colorIndexes[0][2], 3.0f);
}

TEST(StateLighting, ColorMaterialTracksTheCurrentColour) {
  Context ctx({});
  colorMaterial(ctx, GL_BACK, GL_EMISSION);
  EXPECT_EQ(ctx.error, GL_NO_ERROR);
  ctx.lighting.colorMaterialEnabled = true;
  color(ctx, 0.1f, 0.2f, 0.3f, 0.4f);
  EXPECT_EQ(ctx.lighting.material[1].emission, glm::vec4(0.1f, 0.2f, 0.3f, 0.4f));
  EXPECT_EQ(ctx.lighting.material[0].emission, glm::vec4(0, 0, 0, 1));
  colorMaterial(ctx, GL_FRONT, GL_SHININESS);
  EXPECT_EQ(ctx.error, GL_INVALID_ENUM);
  EXPECT_EQ(ctx.lighting.colorMaterialMode, static_cast<GLenum>(GL_EMISSION));
  ctx.error = GL_NO_ERROR;
  begin(ctx, GL_POINTS);
  colorMaterial(ctx, GL_FRONT, GL_DIFFUSE);
  EXPECT_EQ(ctx.error, GL_INVALID_OPERATION);
  end(ctx);
}

TEST(StateLighting, ShadeModel) {
  Context ctx({});
  shadeModel(ctx, GL_FLAT);
  EXPECT_EQ(ctx.lighting.shadeModel, static_cast<GLenum>(GL_FLAT));
  shadeModel(ctx, GL_LINE);
  EXPECT_EQ(ctx.error, GL_INVALID_ENUM);
  EXPECT_EQ(ctx.lighting.shadeModel, static_cast<GLenum>(GL_FLAT));
}

}  // namespace
}  // namespace softgl::state
