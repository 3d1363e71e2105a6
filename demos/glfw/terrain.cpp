// softgl-glfw-terrain: a fly-through over a lit, textured heightfield with
// mipmaps and fog. Keys: F texture filter (nearest, linear, the mipmap
// filters), G fog (off, linear, exp, exp2), H hints, S shade model,
// W wireframe.
#include <GLFW/glfw3.h>

#include <cmath>
#include <vector>

#include "glfw_demo.hpp"

namespace {

constexpr int kGrid = 96;      // cells per side
constexpr float kCell = 0.5f;  // world units per cell
constexpr int kTextureSize = 128;

// A smooth, deterministic landscape: a few octaves of sines.
float heightAt(float x, float z) {
  return 1.6f * std::sin(0.11f * x) * std::cos(0.13f * z) +
         0.7f * std::sin(0.31f * x + 1.3f) * std::sin(0.27f * z + 0.4f) +
         0.25f * std::sin(0.9f * x + 0.5f * z);
}

// One texel of the ground texture: grass with darker patches and streaks.
void groundTexel(int s, int t, unsigned char* rgb) {
  const unsigned hash =
      (static_cast<unsigned>(s) * 73856093u) ^ (static_cast<unsigned>(t) * 19349663u);
  const float noise = static_cast<float>((hash >> 8) & 0xff) / 255.0f;
  const float stripe = 0.5f + 0.5f * std::sin(0.2f * static_cast<float>(s + 2 * t));
  const float g = 0.45f + 0.25f * noise * stripe;
  rgb[0] = static_cast<unsigned char>(255.0f * (0.25f + 0.2f * noise));
  rgb[1] = static_cast<unsigned char>(255.0f * g);
  rgb[2] = static_cast<unsigned char>(255.0f * (0.15f + 0.1f * stripe));
}

const GLenum kFilters[] = {GL_NEAREST,
                           GL_LINEAR,
                           GL_NEAREST_MIPMAP_NEAREST,
                           GL_LINEAR_MIPMAP_NEAREST,
                           GL_NEAREST_MIPMAP_LINEAR,
                           GL_LINEAR_MIPMAP_LINEAR};
const char* const kFilterNames[] = {
    "nearest",  "linear", "nearest-mip-nearest", "linear-mip-nearest", "nearest-mip-linear",
    "trilinear"};
const GLenum kFogModes[] = {0, GL_LINEAR, GL_EXP, GL_EXP2};
const char* const kFogNames[] = {"no fog", "linear fog", "exp fog", "exp2 fog"};

class Terrain : public Scene {
 public:
  const char* name() const override { return "softgl-glfw-terrain"; }

  void init() override {
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    const GLfloat sun[4] = {0.4f, 1.0f, 0.3f, 0.0f};
    const GLfloat white[4] = {1.0f, 1.0f, 0.95f, 1.0f}, ambient[4] = {0.3f, 0.3f, 0.35f, 1.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, sun);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    const GLfloat ground[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, ground);

    glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    uploadMipmaps();
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glEnable(GL_TEXTURE_2D);

    const GLfloat sky[4] = {0.62f, 0.72f, 0.85f, 1.0f};
    glFogfv(GL_FOG_COLOR, sky);
    glFogf(GL_FOG_START, 6.0f);
    glFogf(GL_FOG_END, 30.0f);
    glFogf(GL_FOG_DENSITY, 0.06f);
    glClearColor(sky[0], sky[1], sky[2], sky[3]);

    // The landscape is fixed: one display list.
    list_ = glGenLists(1);
    glNewList(list_, GL_COMPILE);
    buildGround();
    glEndList();
  }

  void draw(int, double t, int w, int h) override {
    knobs_.apply();
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER,
                    filter_ == 0 || filter_ == 2 || filter_ == 4 ? GL_NEAREST : GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(kFilters[filter_]));
    if (kFogModes[fog_]) {
      glEnable(GL_FOG);
      glFogi(GL_FOG_MODE, static_cast<GLint>(kFogModes[fog_]));
    } else {
      glDisable(GL_FOG);
    }
    glPolygonMode(GL_FRONT_AND_BACK, wireframe_ ? GL_LINE : GL_FILL);

    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    const double aspect = static_cast<double>(w) / h;
    glFrustum(-0.1 * aspect, 0.1 * aspect, -0.1, 0.1, 0.2, 40.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    // Fly along a gentle curve, above the ground, looking ahead and down.
    const float x = static_cast<float>(4.0 * t) - 20.0f;
    const float z = 6.0f * std::sin(static_cast<float>(0.2 * t));
    const float y = heightAt(x, z) + 2.2f;
    glRotatef(12.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(90.0f + static_cast<float>(10.0 * std::cos(0.2 * t)), 0.0f, 1.0f, 0.0f);
    glTranslatef(-x, -y, -z);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glCallList(list_);
  }

  void key(int k) override {
    if (k == GLFW_KEY_F) filter_ = (filter_ + 1) % 6;
    if (k == GLFW_KEY_G) fog_ = (fog_ + 1) % 4;
    if (k == GLFW_KEY_H) knobs_.nicest = !knobs_.nicest;
    if (k == GLFW_KEY_S) knobs_.smooth = !knobs_.smooth;
    if (k == GLFW_KEY_W) wireframe_ = !wireframe_;
  }

  std::string settings() const override {
    return knobs_.describe() + ", " + kFilterNames[filter_] + ", " + kFogNames[fog_];
  }

 private:
  // Level 0 and its box-filtered reductions down to 1x1.
  static void uploadMipmaps() {
    // Rows of RGB bytes are tightly packed: the 2x2 level's 6-byte rows are not
    // 4-aligned (the default alignment would read past the level).
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    int size = kTextureSize;
    std::vector<unsigned char> level(static_cast<size_t>(size) * size * 3);
    for (int t = 0; t < size; ++t)
      for (int s = 0; s < size; ++s)
        groundTexel(s, t, &level[(static_cast<size_t>(t) * size + s) * 3]);
    for (int l = 0;; ++l) {
      glTexImage2D(GL_TEXTURE_2D, l, GL_RGB, size, size, 0, GL_RGB, GL_UNSIGNED_BYTE, level.data());
      if (size == 1) break;
      const int half = size / 2;
      std::vector<unsigned char> next(static_cast<size_t>(half) * half * 3);
      for (int t = 0; t < half; ++t)
        for (int s = 0; s < half; ++s)
          for (int c = 0; c < 3; ++c) {
            auto at = [&](int ss, int tt) {
              return level[(static_cast<size_t>(tt) * size + ss) * 3 + c];
            };
            const int sum = at(2 * s, 2 * t) + at(2 * s + 1, 2 * t) + at(2 * s, 2 * t + 1) +
                            at(2 * s + 1, 2 * t + 1);
            next[(static_cast<size_t>(t) * half + s) * 3 + c] =
                static_cast<unsigned char>((sum + 2) / 4);
          }
      level.swap(next);
      size = half;
    }
  }

  static void vertex(int i, int j) {
    const float x = (i - kGrid / 2) * kCell, z = (j - kGrid / 2) * kCell;
    const float e = 0.05f;
    const float dx = (heightAt(x + e, z) - heightAt(x - e, z)) / (2 * e);
    const float dz = (heightAt(x, z + e) - heightAt(x, z - e)) / (2 * e);
    const float len = std::sqrt(dx * dx + 1.0f + dz * dz);
    glNormal3f(-dx / len, 1.0f / len, -dz / len);
    glTexCoord2f(0.25f * static_cast<float>(i), 0.25f * static_cast<float>(j));
    glVertex3f(x, heightAt(x, z), z);
  }

  static void buildGround() {
    for (int j = 0; j < kGrid; ++j) {
      glBegin(GL_TRIANGLE_STRIP);
      for (int i = 0; i <= kGrid; ++i) {
        vertex(i, j);
        vertex(i, j + 1);
      }
      glEnd();
    }
  }

  GLuint texture_ = 0, list_ = 0;
  int filter_ = 5, fog_ = 3;
  bool wireframe_ = false;
  CommonKnobs knobs_;
};

}  // namespace

int main(int argc, char** argv) {
  Terrain scene;
  return runDemo(scene, argc, argv);
}
