#pragma once
// The benchmark scenes (see bench/bench_scenes.cpp): plain OpenGL 1.x, as a user program
// would draw them, so that they run on Mesa and on softgl alike, and in softgl's unit tests
// (tests/unit/alloc_steady_frames.cpp checks that a steady frame allocates nothing).
#include <memory>
#include <span>
#include <string_view>

namespace bench {

struct SceneOptions {
  int width = 640;
  int height = 480;
  int count = 0;      // layers, quads or triangles; 0: the scene's default
  bool cull = false;  // triangles: cull all of them (what the vertices cost without raster)
};

// A scene: set up once (state, lists, textures, data) on the current context, whose
// viewport covers width x height; then frames that each draw the same image from scratch
// (clear included).
class Scene {
 public:
  virtual ~Scene() = default;
  virtual void setup(const SceneOptions& options) = 0;
  virtual void frame() = 0;
  virtual void teardown() {}
  virtual int count() const { return 0; }  // layers, quads or triangles drawn a frame
};

// The scenes' names, in the order "all" runs them.
std::span<const char* const> sceneNames();
// A new scene by name, or null.
std::unique_ptr<Scene> makeScene(std::string_view name);

}  // namespace bench
