// softgl-glfw-objviewer: a Wavefront OBJ model (read with tinyobjloader),
// lit, turning slowly, with orbit controls. Usage: softgl-glfw-objviewer
// [--model file.obj] [harness options]; the default is the pawn shipped in
// demos/glfw/models. Drag: orbit, wheel / +-: zoom, arrows: orbit,
// H hints, S shade model (flat uses face normals), W wireframe, C cull.
#include <GLFW/glfw3.h>
#include <tiny_obj_loader.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "glfw_demo.hpp"

namespace {

struct Vertex {
  float position[3], normal[3], faceNormal[3];
};

class ObjViewer : public Scene {
 public:
  explicit ObjViewer(std::string path) : path_(std::move(path)) {}
  const char* name() const override { return "softgl-glfw-objviewer"; }

  bool load() {
    tinyobj::ObjReader reader;
    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    if (!reader.ParseFromFile(path_, config)) {
      std::fprintf(stderr, "%s: %s\n", path_.c_str(), reader.Error().c_str());
      return false;
    }
    const tinyobj::attrib_t& a = reader.GetAttrib();
    float lo[3] = {1e30f, 1e30f, 1e30f}, hi[3] = {-1e30f, -1e30f, -1e30f};
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
      const auto& idx = shape.mesh.indices;
      for (size_t f = 0; f + 2 < idx.size(); f += 3) {
        Vertex tri[3];
        for (int k = 0; k < 3; ++k) {
          const tinyobj::index_t& i = idx[f + static_cast<size_t>(k)];
          for (int c = 0; c < 3; ++c) {
            const float p = a.vertices[3 * static_cast<size_t>(i.vertex_index) + c];
            tri[k].position[c] = p;
            lo[c] = std::min(lo[c], p);
            hi[c] = std::max(hi[c], p);
          }
        }
        float n[3];
        faceNormal(tri, n);
        for (int k = 0; k < 3; ++k) {
          const tinyobj::index_t& i = idx[f + static_cast<size_t>(k)];
          for (int c = 0; c < 3; ++c) {
            tri[k].faceNormal[c] = n[c];
            tri[k].normal[c] =
                i.normal_index >= 0 ? a.normals[3 * static_cast<size_t>(i.normal_index) + c] : n[c];
          }
          vertices_.push_back(tri[k]);
        }
      }
    }
    if (vertices_.empty()) {
      std::fprintf(stderr, "%s: no triangles\n", path_.c_str());
      return false;
    }
    float extent = 0.0f;
    for (int c = 0; c < 3; ++c) {
      centre_[c] = 0.5f * (lo[c] + hi[c]);
      extent = std::max(extent, hi[c] - lo[c]);
    }
    scale_ = 2.0f / extent;
    return true;
  }

  void init() override {
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_NORMALIZE);
    const GLfloat key[4] = {0.9f, 0.85f, 0.8f, 1.0f}, fill[4] = {0.25f, 0.3f, 0.45f, 1.0f};
    glLightfv(GL_LIGHT0, GL_DIFFUSE, key);
    glLightfv(GL_LIGHT0, GL_SPECULAR, key);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, fill);
    const GLfloat ivory[4] = {0.9f, 0.86f, 0.75f, 1.0f}, spec[4] = {0.6f, 0.6f, 0.6f, 1.0f};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, ivory);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 50.0f);
    glClearColor(0.18f, 0.2f, 0.24f, 1.0f);
  }

  void draw(int, double t, int w, int h) override {
    knobs_.apply();
    if (cull_)
      glEnable(GL_CULL_FACE);
    else
      glDisable(GL_CULL_FACE);
    glPolygonMode(GL_FRONT_AND_BACK, wireframe_ ? GL_LINE : GL_FILL);
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    const double aspect = static_cast<double>(w) / h;
    glFrustum(-0.3 * aspect, 0.3 * aspect, -0.3, 0.3, 1.0, 50.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    // Lights fixed to the viewer.
    const GLfloat keyPos[4] = {3.0f, 4.0f, 5.0f, 0.0f}, fillPos[4] = {-4.0f, -1.0f, 2.0f, 0.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, keyPos);
    glLightfv(GL_LIGHT1, GL_POSITION, fillPos);
    glTranslatef(0.0f, 0.0f, -distance_);
    glRotatef(pitch_, 1.0f, 0.0f, 0.0f);
    glRotatef(yaw_ + static_cast<float>(20.0 * t), 0.0f, 1.0f, 0.0f);
    glScalef(scale_, scale_, scale_);
    glTranslatef(-centre_[0], -centre_[1], -centre_[2]);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    const bool flat = !knobs_.smooth;
    glBegin(GL_TRIANGLES);
    for (const Vertex& v : vertices_) {
      glNormal3fv(flat ? v.faceNormal : v.normal);
      glVertex3fv(v.position);
    }
    glEnd();
  }

  void key(int k) override {
    if (k == GLFW_KEY_H) knobs_.nicest = !knobs_.nicest;
    if (k == GLFW_KEY_S) knobs_.smooth = !knobs_.smooth;
    if (k == GLFW_KEY_W) wireframe_ = !wireframe_;
    if (k == GLFW_KEY_C) cull_ = !cull_;
    if (k == GLFW_KEY_LEFT) yaw_ -= 10.0f;
    if (k == GLFW_KEY_RIGHT) yaw_ += 10.0f;
    if (k == GLFW_KEY_UP) pitch_ -= 10.0f;
    if (k == GLFW_KEY_DOWN) pitch_ += 10.0f;
    if (k == GLFW_KEY_EQUAL || k == GLFW_KEY_KP_ADD) scroll(1.0);
    if (k == GLFW_KEY_MINUS || k == GLFW_KEY_KP_SUBTRACT) scroll(-1.0);
  }
  void drag(double dx, double dy) override {
    yaw_ += static_cast<float>(0.4 * dx);
    pitch_ = std::clamp(pitch_ + static_cast<float>(0.4 * dy), -89.0f, 89.0f);
  }
  void scroll(double dy) override {
    distance_ = std::clamp(distance_ * (dy > 0 ? 0.9f : 1.1f), 2.0f, 30.0f);
  }

  std::string settings() const override {
    return knobs_.describe() + ", " + std::to_string(vertices_.size() / 3) + " triangles" +
           (wireframe_ ? ", wireframe" : "") + (cull_ ? ", culled" : "");
  }

 private:
  static void faceNormal(const Vertex* t, float* n) {
    float u[3], v[3];
    for (int c = 0; c < 3; ++c) {
      u[c] = t[1].position[c] - t[0].position[c];
      v[c] = t[2].position[c] - t[0].position[c];
    }
    n[0] = u[1] * v[2] - u[2] * v[1];
    n[1] = u[2] * v[0] - u[0] * v[2];
    n[2] = u[0] * v[1] - u[1] * v[0];
  }

  std::string path_;
  std::vector<Vertex> vertices_;
  float centre_[3] = {}, scale_ = 1.0f;
  float yaw_ = 30.0f, pitch_ = 20.0f, distance_ = 8.0f;
  bool wireframe_ = false, cull_ = true;
  CommonKnobs knobs_;
};

}  // namespace

int main(int argc, char** argv) {
  // --model is ours; the rest goes to the harness.
  std::string model = SOFTGL_DEFAULT_MODEL;
  std::vector<char*> rest = {argv[0]};
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--model") && i + 1 < argc)
      model = argv[++i];
    else
      rest.push_back(argv[i]);
  }
  ObjViewer viewer(model);
  if (!viewer.load()) return 1;
  return runDemo(viewer, static_cast<int>(rest.size()), rest.data());
}
