// The benchmark scenes, as an ordinary OSMesa program built against Mesa's headers and
// libOSMesa.so.8, so that one binary runs on Mesa (GALLIUM_DRIVER=llvmpipe, LP_NUM_THREADS)
// and on softgl (LD_LIBRARY_PATH=<build>/lib). Not a test: bench/run_scenes.py compares the
// renderers, bench/callgrind_costs.sh counts instructions.
//
//   softgl-bench-scenes [options] SCENE...      (SCENE: a name below, or "all")
//     --size WxH        framebuffer size (640x480)
//     --count N         layers, quads or triangles (the scene's default when 0)
//     --frames N        at least N timed frames (3)
//     --min-time S      and go on until S seconds of wall time have passed (1)
//     --max-frames N    but never more than N frames (1000)
//     --warmup N        untimed frames first (1)
//     --cull            triangle scenes: cull every triangle (glCullFace(GL_FRONT_AND_BACK))
//
// Every scene is static: each frame draws the same image, so the checksum (FNV-1a over the
// RGBA bytes after the last frame) does not depend on the number of frames. Per scene one line:
//   scene=NAME size=WxH count=N frames=F wall_ms=MEDIAN cpu_ms=MEDIAN checksum=HEX covered=P
//   renderer="..."
// covered counts the pixels that differ from the clear colour.
// wall_ms and cpu_ms are medians per frame (glFinish included) of wall-clock time and of the
// process's CPU time (all threads, so a renderer's workers count).
//
// Under callgrind with --instr-atstart=no only the timed frames are counted (the warm-up
// frames and the set-up, such as generating the triangles, are not).
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#define SOFTGL_BENCH_HAVE_CALLGRIND 1
#endif

#include "../demos/gear_geometry.hpp"

namespace {

// Callgrind's client requests; no-ops when not running under callgrind.
void startCounting() {
#ifdef SOFTGL_BENCH_HAVE_CALLGRIND
  CALLGRIND_START_INSTRUMENTATION;
#endif
}
void stopCounting() {
#ifdef SOFTGL_BENCH_HAVE_CALLGRIND
  CALLGRIND_STOP_INSTRUMENTATION;
#endif
}

struct Options {
  int width = 640;
  int height = 480;
  int count = 0;
  int frames = 3;
  double minTime = 1.0;
  int maxFrames = 1000;
  int warmup = 1;
  bool cull = false;  // triangles: cull all of them (what the vertices cost without raster)
};

// A scene: set-up once (state, lists, textures, data), then frames that each draw the same
// image from scratch (clear included).
struct Scene {
  virtual ~Scene() = default;
  virtual void setup(const Options& options) = 0;
  virtual void frame() = 0;
  virtual void teardown() {}
  virtual int count() const { return 0; }  // layers, quads or triangles drawn a frame
};

double seconds(clockid_t clock) {
  timespec ts;
  clock_gettime(clock, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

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
  void setup(const Options& options) override {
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
  void setup(const Options& options) override {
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
  void setup(const Options& options) override {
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
  void setup(const Options& options) override {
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

struct SceneEntry {
  const char* name;
  Scene* (*make)();
};

const SceneEntry kScenes[] = {
    {"gears_lists", [] { return static_cast<Scene*>(new Gears(true)); }},
    {"gears_immediate", [] { return static_cast<Scene*>(new Gears(false)); }},
    // About 9 pixels a triangle at 640x480 (3 screens of fill).
    {"tris100k", [] { return static_cast<Scene*>(new Triangles(100000, 0.02f)); }},
    // Ten times as many, each a tenth of the area (the same fill).
    {"tris1m", [] { return static_cast<Scene*>(new Triangles(1000000, 0.0063246f)); }},
    {"fill100", [] { return static_cast<Scene*>(new Fill); }},
    {"trilinear", [] { return static_cast<Scene*>(new Trilinear); }},
};

uint64_t checksum(const std::vector<unsigned char>& bytes) {
  uint64_t h = 14695981039346656037ull;
  for (unsigned char b : bytes) {
    h ^= b;
    h *= 1099511628211ull;
  }
  return h;
}

bool runScene(const SceneEntry& entry, const Options& options) {
  std::vector<unsigned char> buffer(static_cast<size_t>(options.width) * options.height * 4);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!ctx || !OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, options.width,
                                 options.height)) {
    std::fprintf(stderr, "%s: no OSMesa context\n", entry.name);
    return false;
  }
  glViewport(0, 0, options.width, options.height);
  Scene* scene = entry.make();
  scene->setup(options);
  for (int f = 0; f < options.warmup; ++f) scene->frame();
  glFinish();

  std::vector<double> wall, cpu;
  const double start = seconds(CLOCK_MONOTONIC);
  startCounting();
  while (static_cast<int>(wall.size()) < options.maxFrames &&
         (static_cast<int>(wall.size()) < options.frames ||
          seconds(CLOCK_MONOTONIC) - start < options.minTime)) {
    const double w0 = seconds(CLOCK_MONOTONIC);
    const double c0 = seconds(CLOCK_PROCESS_CPUTIME_ID);
    scene->frame();
    glFinish();
    cpu.push_back(seconds(CLOCK_PROCESS_CPUTIME_ID) - c0);
    wall.push_back(seconds(CLOCK_MONOTONIC) - w0);
  }
  stopCounting();

  const GLenum error = glGetError();
  GLfloat clear[4];
  glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
  unsigned char background[4];
  for (int c = 0; c < 4; ++c)
    background[c] = static_cast<unsigned char>(std::lround(clear[c] * 255.0f));
  size_t covered = 0;
  for (size_t p = 0; p < buffer.size(); p += 4)
    covered += std::memcmp(&buffer[p], background, 4) != 0;
  const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  std::printf("scene=%s size=%dx%d count=%d frames=%zu wall_ms=%.4f cpu_ms=%.4f "
              "checksum=%016llx covered=%zu renderer=\"%s\"%s\n",
              entry.name, options.width, options.height, scene->count(), wall.size(),
              median(wall) * 1e3, median(cpu) * 1e3,
              static_cast<unsigned long long>(checksum(buffer)), covered, renderer ? renderer : "?",
              error != GL_NO_ERROR ? " gl_error=1" : "");
  std::fflush(stdout);
  scene->teardown();
  delete scene;
  OSMesaDestroyContext(ctx);
  return error == GL_NO_ERROR;
}

int usage() {
  std::fprintf(stderr,
               "usage: softgl-bench-scenes [--size WxH] [--count N] [--frames N] [--min-time S]\n"
               "       [--max-frames N] [--warmup N] SCENE... (or all)\nscenes:");
  for (const SceneEntry& e : kScenes) std::fprintf(stderr, " %s", e.name);
  std::fprintf(stderr, "\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  std::vector<const SceneEntry*> chosen;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool hasValue = i + 1 < argc;
    if (arg == "--size" && hasValue) {
      if (std::sscanf(argv[++i], "%dx%d", &options.width, &options.height) != 2) return usage();
    } else if (arg == "--count" && hasValue) {
      options.count = std::atoi(argv[++i]);
    } else if (arg == "--frames" && hasValue) {
      options.frames = std::max(1, std::atoi(argv[++i]));
    } else if (arg == "--min-time" && hasValue) {
      options.minTime = std::atof(argv[++i]);
    } else if (arg == "--max-frames" && hasValue) {
      options.maxFrames = std::max(1, std::atoi(argv[++i]));
    } else if (arg == "--warmup" && hasValue) {
      options.warmup = std::max(0, std::atoi(argv[++i]));
    } else if (arg == "--cull") {
      options.cull = true;
    } else if (arg == "all") {
      for (const SceneEntry& e : kScenes) chosen.push_back(&e);
    } else {
      const SceneEntry* found = nullptr;
      for (const SceneEntry& e : kScenes)
        if (arg == e.name) found = &e;
      if (!found) return usage();
      chosen.push_back(found);
    }
  }
  if (chosen.empty() || options.width <= 0 || options.height <= 0) return usage();
  options.maxFrames = std::max(options.maxFrames, options.frames);
  bool ok = true;
  for (const SceneEntry* e : chosen) ok = runScene(*e, options) && ok;
  return ok ? 0 : 1;
}
