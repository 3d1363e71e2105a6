#pragma once
// What the GLFW demos share: a window with a compatibility context (GLFW's
// own GLX path, which finds softgl's libGL.so.1), the frame loop with the
// frame time in the title, the quality keys, and the scripted mode
//   --frames N --screenshot out.png [--offscreen ref.png] [--size WxH]
// which draws N frames at a fixed 1/60 s step, captures the window as the X
// server shows it, and (softgl builds) draws the same N frames off screen
// through the OSMesa API into ref.png, so the two can be compared.
#include <GL/gl.h>

#include <string>

class Scene {
 public:
  virtual ~Scene() = default;
  virtual const char* name() const = 0;
  // Called with the context current, before the first frame.
  virtual void init() = 0;
  // Draws frame `frame` at animation time t seconds into a w x h viewport.
  virtual void draw(int frame, double t, int w, int h) = 0;
  // A GLFW key was pressed; the common keys are handled before this.
  virtual void key(int /*glfwKey*/) {}
  // The pointer moved by (dx, dy) pixels with the left button held; the wheel turned.
  virtual void drag(double /*dx*/, double /*dy*/) {}
  virtual void scroll(double /*dy*/) {}
  // The quality settings, for the title ("smooth, linear mipmap ...").
  virtual std::string settings() const { return ""; }
};

// The quality knobs every demo has: H toggles GL_NICEST/GL_FASTEST for the
// perspective, fog and smoothing hints, S the shade model.
struct CommonKnobs {
  bool nicest = true;
  bool smooth = true;
  void apply() const;
  std::string describe() const;
};

// Runs the demo; returns the process exit code.
int runDemo(Scene& scene, int argc, char** argv);
