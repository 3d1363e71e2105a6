#include "demo_harness.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "png_writer.hpp"

bool parseDemoOptions(int argc, char** argv, const char* defaultOut, DemoOptions* options) {
  options->out = defaultOut;
  for (int i = 1; i < argc; ++i) {
    const bool hasValue = i + 1 < argc;
    if (std::strcmp(argv[i], "--out") == 0 && hasValue) {
      options->out = argv[++i];
    } else if (std::strcmp(argv[i], "--size") == 0 && hasValue) {
      if (std::sscanf(argv[++i], "%dx%d", &options->width, &options->height) != 2 ||
          options->width <= 0 || options->height <= 0 || options->width > 16384 ||
          options->height > 16384) {
        std::fprintf(stderr, "%s: bad --size '%s' (want WxH)\n", argv[0], argv[i]);
        return false;
      }
    } else if (std::strcmp(argv[i], "--angle") == 0 && hasValue) {
      char* end = nullptr;
      options->angle = std::strtod(argv[++i], &end);
      if (end == argv[i] || *end != '\0') {
        std::fprintf(stderr, "%s: bad --angle '%s'\n", argv[0], argv[i]);
        return false;
      }
    } else {
      std::fprintf(stderr, "usage: %s [--out FILE.png] [--size WxH] [--angle DEGREES]\n", argv[0]);
      return false;
    }
  }
  return true;
}

bool openOffscreen(int width, int height, OffscreenTarget* target) {
  target->context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!target->context) {
    std::fprintf(stderr, "OSMesaCreateContextExt failed\n");
    return false;
  }
  target->width = width;
  target->height = height;
  target->pixels.assign(static_cast<size_t>(width) * static_cast<size_t>(height) * 4, 0);
  if (!OSMesaMakeCurrent(target->context, target->pixels.data(), GL_UNSIGNED_BYTE, width, height)) {
    std::fprintf(stderr, "OSMesaMakeCurrent failed\n");
    OSMesaDestroyContext(target->context);
    target->context = nullptr;
    return false;
  }
  return true;
}

static double demoSeconds() {
  using Clock = std::chrono::steady_clock;
  return std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
}

bool startDemo(int argc, char** argv, const char* defaultOut, DemoOptions* options,
               OffscreenTarget* target) {
  if (!parseDemoOptions(argc, argv, defaultOut, options)) return false;
  if (!openOffscreen(options->width, options->height, target)) return false;
  target->startSeconds = demoSeconds();
  return true;
}

int finishDemo(const char* name, const DemoOptions& options, OffscreenTarget* target) {
  glFinish();
  const double ms = (demoSeconds() - target->startSeconds) * 1000.0;
  const GLenum error = glGetError();
  const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  std::string rendererName = renderer ? renderer : "?";
  const bool written =
      writePngRgba(options.out.c_str(), target->width, target->height, target->pixels.data());
  OSMesaDestroyContext(target->context);
  target->context = nullptr;
  std::printf("%s: %dx%d, angle %g, %.1f ms on %s, %s%s\n", name, target->width, target->height,
              options.angle, ms, rendererName.c_str(), options.out.c_str(),
              error == GL_NO_ERROR ? "" : " (GL error raised)");
  if (error != GL_NO_ERROR) std::fprintf(stderr, "%s: glGetError() = 0x%04x\n", name, error);
  return written && error == GL_NO_ERROR ? 0 : 1;
}
