// The benchmark scenes (scenes.hpp), as an ordinary OSMesa program built against Mesa's headers and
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
#include <memory>
#include <string>
#include <vector>

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#define SOFTGL_BENCH_HAVE_CALLGRIND 1
#endif

#include "scenes.hpp"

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
  bench::SceneOptions scene;
  int frames = 3;
  double minTime = 1.0;
  int maxFrames = 1000;
  int warmup = 1;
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

uint64_t checksum(const std::vector<unsigned char>& bytes) {
  uint64_t h = 14695981039346656037ull;
  for (unsigned char b : bytes) {
    h ^= b;
    h *= 1099511628211ull;
  }
  return h;
}

bool runScene(const char* name, const Options& options) {
  const int width = options.scene.width, height = options.scene.height;
  std::vector<unsigned char> buffer(static_cast<size_t>(width) * static_cast<size_t>(height) * 4);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!ctx || !OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
    std::fprintf(stderr, "%s: no OSMesa context\n", name);
    return false;
  }
  glViewport(0, 0, width, height);
  const std::unique_ptr<bench::Scene> scene = bench::makeScene(name);
  scene->setup(options.scene);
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
              name, width, height, scene->count(), wall.size(), median(wall) * 1e3,
              median(cpu) * 1e3, static_cast<unsigned long long>(checksum(buffer)), covered,
              renderer ? renderer : "?", error != GL_NO_ERROR ? " gl_error=1" : "");
  std::fflush(stdout);
  scene->teardown();
  OSMesaDestroyContext(ctx);
  return error == GL_NO_ERROR;
}

int usage() {
  std::fprintf(stderr,
               "usage: softgl-bench-scenes [--size WxH] [--count N] [--frames N] [--min-time S]\n"
               "       [--max-frames N] [--warmup N] [--cull] SCENE... (or all)\nscenes:");
  for (const char* name : bench::sceneNames()) std::fprintf(stderr, " %s", name);
  std::fprintf(stderr, "\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  std::vector<const char*> chosen;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool hasValue = i + 1 < argc;
    if (arg == "--size" && hasValue) {
      if (std::sscanf(argv[++i], "%dx%d", &options.scene.width, &options.scene.height) != 2)
        return usage();
    } else if (arg == "--count" && hasValue) {
      options.scene.count = std::atoi(argv[++i]);
    } else if (arg == "--frames" && hasValue) {
      options.frames = std::max(1, std::atoi(argv[++i]));
    } else if (arg == "--min-time" && hasValue) {
      options.minTime = std::atof(argv[++i]);
    } else if (arg == "--max-frames" && hasValue) {
      options.maxFrames = std::max(1, std::atoi(argv[++i]));
    } else if (arg == "--warmup" && hasValue) {
      options.warmup = std::max(0, std::atoi(argv[++i]));
    } else if (arg == "--cull") {
      options.scene.cull = true;
    } else if (arg == "all") {
      for (const char* name : bench::sceneNames()) chosen.push_back(name);
    } else {
      const char* found = nullptr;
      for (const char* name : bench::sceneNames())
        if (arg == name) found = name;
      if (!found) return usage();
      chosen.push_back(found);
    }
  }
  if (chosen.empty() || options.scene.width <= 0 || options.scene.height <= 0) return usage();
  options.maxFrames = std::max(options.maxFrames, options.frames);
  bool ok = true;
  for (const char* name : chosen) ok = runScene(name, options) && ok;
  return ok ? 0 : 1;
}
