// The benchmark scenes; see scenes.hpp.
#include "scenes.hpp"

#include <GL/gl.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "../demos/gear_geometry.hpp"

namespace bench {
namespace {

// A deterministic generator (the same triangles on every renderer and every run).
struct Lcg {
  uint32_t state;
  float next() {  // [0, 1)
    state = state * 1664525u + 1013904223u;
    return static_cast<float>(state >> 8) * (1.0f / 16777216.0f);
  }
};

// ---- classic gears (glxgears: flat shading, smooth bore, one light, depth test) ----

const GLfloat kRed[4] = {0.8f, 0.1f, 0.0f, 1.0f};
const GLfloat kGreen[4] = {0.0f, 0.8f, 0.2f, 1.0f};
const GLfloat kBlue[4] = {0.2f, 0.2f, 1.0f, 1.0f};

struct GearParams {
  const GLfloat* color;
  GLfloat inner, outer, width;
  GLint teeth;
  GLfloat x, y, turn;
};
const GearParams kGears[3] = {
    {kRed, 1.0f, 4.0f, 1.0f, 20, -3.0f, -2.0f, 0.0f},
    {kGreen, 0.5f, 2.0f, 2.0f, 10, 3.1f, -2.0f, -9.0f},
    {kBlue, 1.3f, 2.0f, 0.5f, 10, -3.1f, 4.2f, -25.0f},
};

class Gears : public Scene {
 public:
  explicit Gears(bool lists) : lists_(lists) {}
  void setup(const SceneOptions& options) override {
    enableGearLighting();
    if (lists_)
      for (int i = 0; i < 3; ++i)
        list_[i] = makeGearList(kGears[i].color, kGears[i].inner, kGears[i].outer,
                                kGears[i].width, kGears[i].teeth, 0.7f);
    loadGearView(options.width, options.height);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  }
  void frame() override {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
    for (int i = 0; i < 3; ++i) {
      const GearParams& g = kGears[i];
      if (lists_) {
        placeGear(list_[i], g.x, g.y, g.turn);
      } else {
        glPushMatrix();
        glTranslatef(g.x, g.y, 0.0f);
        glRotatef(g.turn, 0.0f, 0.0f, 1.0f);
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, g.color);
        drawGear(g.inner, g.outer, g.width, g.teeth, 0.7f);
        glPopMatrix();
      }
    }
    glPopMatrix();
  }
  void teardown() override {
    if (lists_)
      for (GLuint list : list_) glDeleteLists(list, 1);
  }

 private:
  bool lists_;
  GLuint list_[3] = {0, 0, 0};
};

// ---- small lit smooth triangles in immediate mode ----
// Random triangles, each inside a square of side 2 * halfExtent (in normalized device
// coordinates) around a random centre, at random depths, each vertex with its own normal:
// lit by one directional light, smooth shaded, depth tested (GL_LESS).

class Triangles : public Scene {
 public:
  Triangles(int defaultCount, float halfExtent) : defaultCount_(defaultCount), half_(halfExtent) {}
  void setup(const SceneOptions& options) override {
    count_ = options.count > 0 ? options.count : defaultCount_;
    Lcg rng{12345u};
    data_.resize(static_cast<size_t>(count_) * 18);
    float* d = data_.data();
    for (int t = 0; t < count_; ++t) {
      const float cx = rng.next() * 2.0f - 1.0f;
      const float cy = rng.next() * 2.0f - 1.0f;
      const float cz = rng.next() * 1.8f - 0.9f;
      for (int v = 0; v < 3; ++v) {
        const float nx = rng.next() - 0.5f;
        const float ny = rng.next() - 0.5f;
        const float inv = 1.0f / std::sqrt(nx * nx + ny * ny + 0.5f);
        *d++ = nx * inv;
        *d++ = ny * inv;
        *d++ = 0.70710678f * inv;
        *d++ = cx + (rng.next() * 2.0f - 1.0f) * half_;
        *d++ = cy + (rng.next() * 2.0f - 1.0f) * half_;
        *d++ = cz + (rng.next() - 0.5f) * 0.05f;
      }
    }
    static const GLfloat lightPosition[4] = {0.3f, 0.5f, 1.0f, 0.0f};
    static const GLfloat diffuse[4] = {0.9f, 0.6f, 0.3f, 1.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, lightPosition);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    if (options.cull) {
      glCullFace(GL_FRONT_AND_BACK);
      glEnable(GL_CULL_FACE);
    }
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
  }
  void frame() override {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    const float* d = data_.data();
    const float* end = d + data_.size();
    for (; d != end; d += 6) {
      glNormal3fv(d);
      glVertex3fv(d + 3);
    }
    glEnd();
  }
  int count() const override { return count_; }

 private:
  int defaultCount_;
  int count_ = 0;
  float half_;
  std::vector<float> data_;
};

// ---- textured layers ----

// A 256x256 RGBA8 texture with all its mipmap levels: colour ramps, a checkerboard in blue
// and in alpha (so that blending sees varying alpha); enabled, GL_MODULATE, magnified GL_LINEAR
// and minified with `minFilter`.
void loadMipmappedTexture(GLenum minFilter) {
  std::vector<unsigned char> img(256 * 256 * 4);
  for (int level = 0, n = 256; n >= 1; ++level, n /= 2) {
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        unsigned char* t = &img[static_cast<size_t>(4 * (j * n + i))];
        const bool check = (((i * 8 / n) + (j * 8 / n)) & 1) != 0;
        t[0] = static_cast<unsigned char>(i * 255 / n);
        t[1] = static_cast<unsigned char>(j * 255 / n);
        t[2] = check ? 255 : 40;
        t[3] = check ? 255 : 96;
      }
    glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA8, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(minFilter));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glEnable(GL_TEXTURE_2D);
}

// 100 full-screen layers (each exactly covers the viewport: one fragment per pixel), bilinear
// samples (GL_LINEAR for both filters: the texture's mipmaps are there but not used, so no
// level is chosen per fragment; the trilinear scene does that), GL_MODULATE with a
// translucent colour, blended SRC_ALPHA / ONE_MINUS_SRC_ALPHA.
class Fill : public Scene {
 public:
  void setup(const SceneOptions& options) override {
    layers_ = options.count > 0 ? options.count : 100;
    loadMipmappedTexture(GL_LINEAR);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_BLEND);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.2f, 0.3f, 0.4f, 1.0f);
  }
  void frame() override {
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    for (int q = 0; q < layers_; ++q) {
      const float o = static_cast<float>(q) * 0.01f;
      glColor4f(1.0f, 0.75f + 0.25f * static_cast<float>(q % 2), 0.9f, 0.5f);
      glTexCoord2f(o, o);
      glVertex2f(0.0f, 0.0f);
      glTexCoord2f(1.0f + o, o);
      glVertex2f(1.0f, 0.0f);
      glTexCoord2f(1.0f + o, 1.0f + o);
      glVertex2f(1.0f, 1.0f);
      glTexCoord2f(o, 1.0f + o);
      glVertex2f(0.0f, 1.0f);
    }
    glEnd();
  }
  int count() const override { return layers_; }

 private:
  int layers_ = 100;
};

// Trilinear: quads tilted in perspective that fill the screen, texcoords repeating 6 times
// (minified, so GL_LINEAR_MIPMAP_LINEAR blends two levels), GL_MODULATE with white, no
// blending (the scene of bench/textured_quads.c, fewer quads).
class Trilinear : public Scene {
 public:
  void setup(const SceneOptions& options) override {
    quads_ = options.count > 0 ? options.count : 10;
    loadMipmappedTexture(GL_LINEAR_MIPMAP_LINEAR);
    const GLdouble aspect = static_cast<GLdouble>(options.height) / options.width;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -aspect, aspect, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -1.5f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  }
  void frame() override {
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_QUADS);
    for (int q = 0; q < quads_; ++q) {
      const float o = static_cast<float>(q) * 0.01f;
      glTexCoord2f(o, 0.0f);
      glVertex2f(-1.6f, -1.6f);
      glTexCoord2f(6.0f + o, 0.0f);
      glVertex2f(1.6f, -1.6f);
      glTexCoord2f(6.0f + o, 6.0f);
      glVertex2f(1.6f, 1.6f);
      glTexCoord2f(o, 6.0f);
      glVertex2f(-1.6f, 1.6f);
    }
    glEnd();
  }
  int count() const override { return quads_; }

 private:
  int quads_ = 10;
};

}  // namespace

std::span<const char* const> sceneNames() {
  // About 9 pixels a tris100k triangle at 640x480 (3 screens of fill); tris1m has ten times
  // as many, each a tenth of the area (the same fill).
  static const char* const kNames[] = {"gears_lists", "gears_immediate", "tris100k",
                                       "tris1m",      "fill100",         "trilinear"};
  return kNames;
}

std::unique_ptr<Scene> makeScene(std::string_view name) {
  if (name == "gears_lists") return std::make_unique<Gears>(true);
  if (name == "gears_immediate") return std::make_unique<Gears>(false);
  if (name == "tris100k") return std::make_unique<Triangles>(100000, 0.02f);
  if (name == "tris1m") return std::make_unique<Triangles>(1000000, 0.0063246f);
  if (name == "fill100") return std::make_unique<Fill>();
  if (name == "trilinear") return std::make_unique<Trilinear>();
  return nullptr;
}

}  // namespace bench
