// Compiled display lists (state/lists/compiled_run.hpp): a glBegin/glEnd recorded in a list
// and replayed from its vertex arrays gives the same image, feedback buffer, selection hits,
// errors and current state afterwards as the same list run closure by closure, for every
// primitive type, batches drawn whole or in pieces, attributes the list sets from some
// vertex on (the ones before take the caller's), colour material, texture coordinates on
// units enabled only when the list runs; and the lists the compiled form cannot stand for
// (glMaterial or a nested glCallList inside Begin/End, a Begin/End split across lists, the
// list called inside Begin/End) are left to the closures.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "draw_outputs_support.hpp"
#include "state_queries_support.hpp"

namespace softgl {
namespace {

using drawtest::kModes;
using drawtest::kUnsplit;
using state::apitest::error;
using state::apitest::TestContext;

constexpr int kSize = 48;

enum class Setup { LitFlatNormalized, ColorMaterialStippled, TexturedTwoUnitsFog };

void applySetup(Setup s) {
  drawtest::clearWithDepthTest();
  switch (s) {
    case Setup::LitFlatNormalized: {
      glEnable(GL_LIGHTING);
      glEnable(GL_LIGHT0);
      glEnable(GL_NORMALIZE);
      glShadeModel(GL_FLAT);
      glEnable(GL_CULL_FACE);
      const GLfloat red[] = {0.8f, 0.1f, 0.0f, 1.0f};
      glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
      glPolygonMode(GL_BACK, GL_LINE);
      break;
    }
    case Setup::ColorMaterialStippled:
      glEnable(GL_LIGHTING);
      glEnable(GL_LIGHT0);
      glEnable(GL_COLOR_MATERIAL);
      glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
      glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
      glEnable(GL_LINE_STIPPLE);
      glLineStipple(2, 0x39C7);
      glPolygonMode(GL_FRONT, GL_LINE);
      glPointSize(3.0f);
      break;
    case Setup::TexturedTwoUnitsFog: {
      static const GLubyte texels[2 * 2 * 4] = {255, 0,   0, 255, 0,   255, 0,   255,
                                               0,   0, 255, 255, 255, 255, 255, 128};
      for (GLenum unit : {GL_TEXTURE0, GL_TEXTURE1}) {
        glActiveTexture(unit);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, unit == GL_TEXTURE0 ? GL_MODULATE : GL_ADD);
      }
      glActiveTexture(GL_TEXTURE0);
      glEnable(GL_FOG);
      glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
      glFogi(GL_FOG_MODE, GL_LINEAR);
      glEnable(GL_COLOR_SUM);
      glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);  // edge flags show
      break;
    }
  }
}

// Once the list is compiled, what changes when it runs: texturing in GL_TEXTURE_2D on both
// units (after the list recorded their coordinates), the caller's current attributes.
void beforeCall(Setup s) {
  glColor4f(0.3f, 0.9f, 0.6f, 1.0f);
  glNormal3f(0.0f, 0.6f, 0.8f);
  glSecondaryColor3f(0.2f, 0.1f, 0.4f);
  glMultiTexCoord4f(GL_TEXTURE1, 0.25f, 0.75f, 0.0f, 1.0f);
  glFogCoordf(0.5f);
  glEdgeFlag(GL_FALSE);
  if (s == Setup::TexturedTwoUnitsFog) {
    glActiveTexture(GL_TEXTURE1);
    glEnable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
    glEnable(GL_TEXTURE_2D);
  }
}

// What the list holds: `count` vertices of pseudo-random positions; colours, normals and
// edge flags from vertex 1 on, texture coordinates on both units and the secondary colour
// from the middle on, glMaterial inside the batch every 5th vertex if `material`, and a
// normal, fog coordinate and index after the last vertex.
void recordBatch(GLenum mode, int count, uint32_t seed, bool material) {
  uint32_t r = seed;
  const auto next = [&r] {
    r = r * 1664525u + 1013904223u;
    return static_cast<float>(r >> 8) / static_cast<float>(1u << 24);  // [0, 1)
  };
  glBegin(mode);
  for (int i = 0; i < count; ++i) {
    if (i >= 1) {
      glColor4f(next(), next(), next(), 0.5f + 0.5f * next());
      glNormal3f(next() - 0.5f, next() - 0.5f, 1.0f);
      glEdgeFlag(next() < 0.6f ? GL_TRUE : GL_FALSE);
    }
    if (i >= count / 2) {
      glTexCoord2f(2.0f * next(), 2.0f * next());
      glMultiTexCoord3f(GL_TEXTURE1, next(), next(), 0.0f);
      glSecondaryColor3f(next(), next(), next());
    }
    if (material && i % 5 == 3) {
      const GLfloat diffuse[] = {next(), next(), next(), 1.0f};
      glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    }
    glVertex3f(1.8f * next() - 0.9f, 1.8f * next() - 0.9f, next() - 0.5f);
  }
  glNormal3f(0.1f, 0.2f, 0.9f);
  glFogCoordf(next());
  glIndexf(3.0f);
  glEnd();
}

struct Output : drawtest::DrawOutputs {
  std::vector<GLfloat> current;  // every current attribute, the material, after each call
  GLenum error = GL_NO_ERROR;
  std::size_t runs = 0;  // compiled runs in list 1
};

void appendState(std::vector<GLfloat>& out) {
  const auto get = [&out](GLenum pname, int n) {
    GLfloat v[4] = {};
    glGetFloatv(pname, v);
    out.insert(out.end(), v, v + n);
  };
  get(GL_CURRENT_COLOR, 4);
  get(GL_CURRENT_NORMAL, 3);
  get(GL_CURRENT_SECONDARY_COLOR, 4);
  get(GL_CURRENT_FOG_COORDINATE, 1);
  get(GL_CURRENT_INDEX, 1);
  get(GL_EDGE_FLAG, 1);
  for (GLenum unit : {GL_TEXTURE0, GL_TEXTURE1}) {
    glActiveTexture(unit);
    get(GL_CURRENT_TEXTURE_COORDS, 4);
  }
  glActiveTexture(GL_TEXTURE0);
  for (GLenum face : {GL_FRONT, GL_BACK})
    for (GLenum pname : {GL_AMBIENT, GL_DIFFUSE}) {
      GLfloat v[4] = {};
      glGetMaterialfv(face, pname, v);
      out.insert(out.end(), v, v + 4);
    }
}

// Records list 1 with `record`, then calls it three times (render, feedback, select) with
// `call`, replaying its compiled runs or not.
using Commands = std::function<void()>;
Output run(Setup setup, const Commands& record, const Commands& call, bool compiled,
           uint32_t flushVertices = kUnsplit, GLenum listMode = GL_COMPILE) {
  TestContext t(kSize, kSize);
  t.ctx.batch.flushVertices = flushVertices;
  t.ctx.lists.replayRuns = compiled;
  Output out;
  applySetup(setup);
  glNewList(1, listMode);
  record();
  glEndList();
  appendState(out.current);
  beforeCall(setup);
  call();
  out.image = t.pixels;
  appendState(out.current);

  drawtest::captureFeedback(out, [&] {
    beforeCall(setup);
    call();
  });
  drawtest::captureSelect(out, [&] {
    glPushName(1);
    beforeCall(setup);
    call();
  });
  appendState(out.current);
  out.error = error();
  const auto it = t.ctx.lists.table->lists.find(1);
  if (it != t.ctx.lists.table->lists.end() && it->second) out.runs = it->second->runs.size();
  return out;
}

void expectSame(const Output& compiled, const Output& closures) {
  drawtest::expectSameOutputs(compiled, closures);
  EXPECT_EQ(compiled.current, closures.current);
  EXPECT_EQ(compiled.error, closures.error);
}

using ListCase = drawtest::ModeCase<Setup>;

class StateListsCompiled : public ::testing::TestWithParam<ListCase> {};

TEST_P(StateListsCompiled, ReplayEqualsClosures) {
  const ListCase c = GetParam();
  for (int count : {0, 1, 2, 3, 4, 5, 23, 24, 25}) {
    const Commands record = [&] {
      recordBatch(c.mode, count, 999u + c.mode, false);
      glTranslatef(0.1f, 0.0f, 0.0f);  // a command between two runs
      recordBatch(c.mode, count / 2 + 1, 31u + c.mode, false);
    };
    // Twice, the second time moved: each call replays the same arrays.
    const Commands call = [] {
      glCallList(1);
      glPushMatrix();
      glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
      glCallList(1);
      glPopMatrix();
    };
    for (uint32_t flush : {kUnsplit, 4u, 5u, 7u}) {
      SCOPED_TRACE(testing::Message() << count << " vertices, flushed every " << flush);
      const Output compiled = run(c.setup, record, call, true, flush);
      const Output closures = run(c.setup, record, call, false, flush);
      EXPECT_EQ(compiled.runs, 2u);
      expectSame(compiled, closures);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllModes, StateListsCompiled,
                         ::testing::ValuesIn(drawtest::everyModeUnder(
                             {Setup::LitFlatNormalized, Setup::ColorMaterialStippled,
                              Setup::TexturedTwoUnitsFog})));

// Lists the compiled form cannot stand for: run closure by closure, with the same results.
TEST(StateListsCompiledFallback, MaterialInsideBeginEndIsNotCompiled) {
  const Commands record = [] { recordBatch(GL_TRIANGLES, 30, 5u, true); };
  const Commands call = [] { glCallList(1); };
  const Output compiled = run(Setup::LitFlatNormalized, record, call, true);
  EXPECT_EQ(compiled.runs, 0u);
  expectSame(compiled, run(Setup::LitFlatNormalized, record, call, false));
}

TEST(StateListsCompiledFallback, NestedCallListInsideBeginEndIsNotCompiled) {
  const Commands record = [] {
    glBegin(GL_LINE_STRIP);
    glVertex2f(-0.5f, -0.5f);
    glCallList(3);
    glVertex2f(0.5f, 0.5f);
    glEnd();
  };
  const Commands call = [] {
    glNewList(3, GL_COMPILE);
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex2f(0.5f, -0.5f);
    glEndList();
    glCallList(1);
  };
  const Output compiled = run(Setup::ColorMaterialStippled, record, call, true);
  EXPECT_EQ(compiled.runs, 0u);
  expectSame(compiled, run(Setup::ColorMaterialStippled, record, call, false));
}

TEST(StateListsCompiledFallback, BeginAndEndInDifferentListsAreNotCompiled) {
  const Commands record = [] {
    glBegin(GL_TRIANGLES);
    glColor3f(0.0f, 1.0f, 0.0f);
    glVertex2f(-0.5f, -0.5f);
    glVertex2f(0.5f, -0.5f);
  };
  const Commands call = [] {
    glNewList(2, GL_COMPILE);
    glVertex2f(0.0f, 0.5f);
    glEnd();
    glEndList();
    glCallList(1);
    glCallList(2);
  };
  const Output compiled = run(Setup::LitFlatNormalized, record, call, true);
  EXPECT_EQ(compiled.runs, 0u);
  expectSame(compiled, run(Setup::LitFlatNormalized, record, call, false));
}

TEST(StateListsCompiledFallback, ListCalledInsideBeginEnd) {
  const Commands record = [] { recordBatch(GL_POINTS, 6, 77u, false); };
  const Commands call = [] {
    glBegin(GL_POINTS);  // the list's glBegin is an error here, its vertices join this batch
    glVertex2f(0.0f, 0.0f);
    glCallList(1);
    glEnd();
  };
  const Output compiled = run(Setup::ColorMaterialStippled, record, call, true);
  EXPECT_EQ(compiled.runs, 1u);
  EXPECT_EQ(compiled.error, GLenum(GL_INVALID_OPERATION));
  expectSame(compiled, run(Setup::ColorMaterialStippled, record, call, false));
}

TEST(StateListsCompiledFallback, BadEnumsInsideBeginEndAreRaisedWhenTheListRuns) {
  const Commands record = [] {
    glBegin(GL_LINES);
    glVertex2f(-0.5f, -0.5f);
    glMultiTexCoord2f(GL_TEXTURE0 + 7, 0.0f, 1.0f);
    glVertex2f(0.5f, 0.5f);
    glEnd();
    glBegin(GL_POLYGON + 1);
    glVertex2f(0.5f, 0.5f);
    glEnd();
  };
  const Commands call = [] { glCallList(1); };
  const Output compiled = run(Setup::ColorMaterialStippled, record, call, true);
  EXPECT_EQ(compiled.runs, 0u);
  EXPECT_NE(compiled.error, GLenum(GL_NO_ERROR));
  expectSame(compiled, run(Setup::ColorMaterialStippled, record, call, false));
}

TEST(StateListsCompiledFallback, EvalCoordInsideBeginEndIsNotCompiled) {
  const Commands record = [] {
    static const GLfloat points[] = {-0.8f, -0.8f, 0.0f, 0.0f, 0.8f, 0.0f, 0.8f, -0.8f, 0.0f};
    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 3, points);
    glEnable(GL_MAP1_VERTEX_3);
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i <= 8; ++i) glEvalCoord1f(static_cast<float>(i) / 8.0f);
    glVertex2f(0.9f, 0.9f);
    glEnd();
  };
  const Commands call = [] { glCallList(1); };
  const Output compiled = run(Setup::ColorMaterialStippled, record, call, true);
  EXPECT_EQ(compiled.runs, 0u);
  expectSame(compiled, run(Setup::ColorMaterialStippled, record, call, false));
}

TEST(StateListsCompiled, CompileAndExecuteDrawsOnceWhileRecordingAndReplaysLater) {
  const Commands record = [] { recordBatch(GL_TRIANGLE_STRIP, 20, 4u, false); };
  const Commands call = [] {
    glCallList(1);
    glNewList(2, GL_COMPILE);  // a list calling it, nested
    glScalef(0.5f, 0.5f, 1.0f);
    glCallList(1);
    glEndList();
    glCallList(2);
  };
  const Output compiled =
      run(Setup::TexturedTwoUnitsFog, record, call, true, kUnsplit, GL_COMPILE_AND_EXECUTE);
  EXPECT_EQ(compiled.runs, 1u);
  expectSame(compiled, run(Setup::TexturedTwoUnitsFog, record, call, false, kUnsplit,
                           GL_COMPILE_AND_EXECUTE));
}

// The replay appends in pieces no larger than glVertex's: memory stays bounded.
TEST(StateListsCompiled, ReplayedBatchesStayBounded) {
  TestContext t(kSize, kSize);
  t.ctx.batch.flushVertices = 8;
  glNewList(1, GL_COMPILE);
  glBegin(GL_TRIANGLE_STRIP);
  for (int i = 0; i < 20000; ++i)
    glVertex2f(static_cast<float>(i % 13) * 0.1f - 0.6f, static_cast<float>(i % 2) * 0.1f);
  glEnd();
  glEndList();
  const std::size_t before = t.ctx.batch.position.capacity();
  glCallList(1);
  EXPECT_LE(t.ctx.batch.position.capacity(), std::max<std::size_t>(before, 16));
  EXPECT_EQ(t.ctx.lists.table->lists[1]->runs.size(), 1u);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

}  // namespace
}  // namespace softgl
