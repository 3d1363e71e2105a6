#include "glfw_demo.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <X11/Xutil.h>

// GLFW's X11 native access (glfw3native.h would also want the XRandR headers).
extern "C" Display* glfwGetX11Display(void);
extern "C" Window glfwGetX11Window(GLFWwindow* window);

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "../png_writer.hpp"
#ifdef SOFTGL_DEMO_OFFSCREEN
#include <GL/osmesa.h>
#endif

namespace {

struct Options {
  int frames = 0;  // 0: run until the window closes
  int width = 640, height = 480;
  std::string screenshot, offscreen;
};

bool parse(int argc, char** argv, Options* o) {
  for (int i = 1; i < argc; ++i) {
    const bool hasValue = i + 1 < argc;
    if (!std::strcmp(argv[i], "--frames") && hasValue) {
      o->frames = std::atoi(argv[++i]);
      if (o->frames < 1) return false;
    } else if (!std::strcmp(argv[i], "--screenshot") && hasValue) {
      o->screenshot = argv[++i];
    } else if (!std::strcmp(argv[i], "--offscreen") && hasValue) {
      o->offscreen = argv[++i];
    } else if (!std::strcmp(argv[i], "--size") && hasValue) {
      if (std::sscanf(argv[++i], "%dx%d", &o->width, &o->height) != 2 || o->width < 1 ||
          o->height < 1 || o->width > 4096 || o->height > 4096)
        return false;
    } else {
      return false;
    }
  }
  return true;
}

// The window's pixels as the X server has them, as RGBA rows bottom first.
bool captureWindow(GLFWwindow* window, std::vector<unsigned char>* rgba, int* w, int* h) {
  Display* dpy = glfwGetX11Display();
  const Window win = glfwGetX11Window(window);
  XWindowAttributes attrs{};
  XSync(dpy, False);
  if (!XGetWindowAttributes(dpy, win, &attrs)) return false;
  XImage* img = XGetImage(dpy, win, 0, 0, static_cast<unsigned>(attrs.width),
                          static_cast<unsigned>(attrs.height), AllPlanes, ZPixmap);
  if (!img) return false;
  *w = attrs.width;
  *h = attrs.height;
  rgba->assign(static_cast<size_t>(*w) * static_cast<size_t>(*h) * 4, 255);
  auto channel = [](unsigned long pixel, unsigned long mask) {
    int shift = 0;
    while (mask && !(mask & 1)) {
      mask >>= 1;
      ++shift;
    }
    return static_cast<unsigned char>(((pixel >> shift) & mask) * 255 / (mask ? mask : 1));
  };
  for (int y = 0; y < *h; ++y) {
    for (int x = 0; x < *w; ++x) {
      const unsigned long p = XGetPixel(img, x, y);
      unsigned char* out = &(*rgba)[(static_cast<size_t>(*h - 1 - y) * *w + x) * 4];
      out[0] = channel(p, img->red_mask);
      out[1] = channel(p, img->green_mask);
      out[2] = channel(p, img->blue_mask);
    }
  }
  XDestroyImage(img);
  return true;
}

#ifdef SOFTGL_DEMO_OFFSCREEN
// The same frames through OSMesa with the buffers GLFW's default window has
// (RGBA8, depth 24, stencil 8); alpha is set to 255 as the window shows none.
bool renderOffscreen(Scene& scene, const Options& o) {
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!ctx) return false;
  std::vector<unsigned char> pixels(static_cast<size_t>(o.width) * o.height * 4, 0);
  if (!OSMesaMakeCurrent(ctx, pixels.data(), GL_UNSIGNED_BYTE, o.width, o.height)) return false;
  scene.init();
  for (int frame = 0; frame < o.frames; ++frame) scene.draw(frame, frame / 60.0, o.width, o.height);
  glFinish();
  for (size_t i = 3; i < pixels.size(); i += 4) pixels[i] = 255;
  const bool ok = writePngRgba(o.offscreen.c_str(), o.width, o.height, pixels.data());
  OSMesaDestroyContext(ctx);
  return ok;
}
#endif

double now() {
  return glfwGetTime();
}

struct Loop {
  Scene* scene;
  bool vsync;
  double lastX = 0, lastY = 0;
};

}  // namespace

void CommonKnobs::apply() const {
  const GLenum mode = nicest ? GL_NICEST : GL_FASTEST;
  glHint(GL_PERSPECTIVE_CORRECTION_HINT, mode);
  glHint(GL_FOG_HINT, mode);
  glHint(GL_LINE_SMOOTH_HINT, mode);
  glHint(GL_POINT_SMOOTH_HINT, mode);
  glShadeModel(smooth ? GL_SMOOTH : GL_FLAT);
}

std::string CommonKnobs::describe() const {
  return std::string(nicest ? "nicest" : "fastest") + ", " + (smooth ? "smooth" : "flat");
}

int runDemo(Scene& scene, int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, &o)) {
    std::fprintf(stderr,
                 "usage: %s [--frames N --screenshot out.png [--offscreen ref.png]] [--size WxH]\n"
                 "keys: H hints, S shade model, V vsync, Esc quit (and the demo's own)\n",
                 argv[0]);
    return 2;
  }
  const bool scripted = o.frames > 0;
  if (!glfwInit()) {
    std::fprintf(stderr, "%s: glfwInit failed (no display?)\n", argv[0]);
    return 1;
  }
  // A compatibility context of any version: GL 1.x calls only.
  glfwWindowHint(GLFW_RESIZABLE, scripted ? GLFW_FALSE : GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(o.width, o.height, scene.name(), nullptr, nullptr);
  if (!window) {
    std::fprintf(stderr, "%s: glfwCreateWindow failed\n", argv[0]);
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(window);
  // Scripted runs measure drawing, interactive ones follow the display.
  Loop loop{&scene, !scripted};
  glfwSwapInterval(loop.vsync ? 1 : 0);
  glfwSetWindowUserPointer(window, &loop);
  glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int) {
    if (action != GLFW_PRESS) return;
    auto* l = static_cast<Loop*>(glfwGetWindowUserPointer(w));
    if (key == GLFW_KEY_ESCAPE) glfwSetWindowShouldClose(w, GLFW_TRUE);
    if (key == GLFW_KEY_V) {
      l->vsync = !l->vsync;
      glfwSwapInterval(l->vsync ? 1 : 0);
    }
    l->scene->key(key);
  });
  glfwSetCursorPosCallback(window, [](GLFWwindow* w, double x, double y) {
    auto* l = static_cast<Loop*>(glfwGetWindowUserPointer(w));
    if (glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS)
      l->scene->drag(x - l->lastX, y - l->lastY);
    l->lastX = x;
    l->lastY = y;
  });
  glfwSetScrollCallback(window, [](GLFWwindow* w, double, double dy) {
    static_cast<Loop*>(glfwGetWindowUserPointer(w))->scene->scroll(dy);
  });
  std::printf("%s: GL_RENDERER %s, GL_VERSION %s\n", scene.name(),
              reinterpret_cast<const char*>(glGetString(GL_RENDERER)),
              reinterpret_cast<const char*>(glGetString(GL_VERSION)));
  scene.init();
  std::vector<double> frameMs;
  double lastTitle = now();
  const double start = now();
  for (int frame = 0; !glfwWindowShouldClose(window) && (!scripted || frame < o.frames); ++frame) {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window, &w, &h);
    const double t0 = now();
    scene.draw(frame, scripted ? frame / 60.0 : t0 - start, w, h);
    glFinish();  // the frame time is drawing time, not the swap interval's wait
    frameMs.push_back((now() - t0) * 1000.0);
    if (now() - lastTitle > 0.5 || scripted) {
      char title[256];
      std::snprintf(title, sizeof title, "%s - %.2f ms/frame - %s", scene.name(), frameMs.back(),
                    scene.settings().c_str());
      glfwSetWindowTitle(window, title);
      lastTitle = now();
    }
    glfwSwapBuffers(window);
    glfwPollEvents();
  }
  int code = glGetError() == GL_NO_ERROR ? 0 : 1;
  if (code) std::fprintf(stderr, "%s: GL error raised\n", scene.name());
  if (!frameMs.empty()) {
    std::vector<double> sorted = frameMs;
    std::sort(sorted.begin(), sorted.end());
    double sum = 0;
    for (double ms : frameMs) sum += ms;
    std::printf("%s: %zu frames, %.2f ms/frame mean, %.2f median, %.2f max\n", scene.name(),
                frameMs.size(), sum / frameMs.size(), sorted[sorted.size() / 2], sorted.back());
  }
  if (!o.screenshot.empty()) {
    std::vector<unsigned char> rgba;
    int w = 0, h = 0;
    if (!captureWindow(window, &rgba, &w, &h) ||
        !writePngRgba(o.screenshot.c_str(), w, h, rgba.data())) {
      std::fprintf(stderr, "%s: screenshot failed\n", scene.name());
      code = 1;
    }
  }
  glfwDestroyWindow(window);
  glfwTerminate();
  if (!o.offscreen.empty()) {
#ifdef SOFTGL_DEMO_OFFSCREEN
    if (!renderOffscreen(scene, o)) {
      std::fprintf(stderr, "%s: offscreen rendering failed\n", scene.name());
      code = 1;
    }
#else
    std::fprintf(stderr, "%s: --offscreen needs the softgl build (OSMesa API)\n", scene.name());
    code = 1;
#endif
  }
  return code;
}
