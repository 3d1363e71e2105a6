// glXChooseVisual, glXChooseFBConfig and the config queries (GLX 1.4 §3.3.3,
// §3.3.10): matching by each attribute's criterion, then the sort order of
// the specification's table 3.4.
#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <optional>

#include "platform/glx_objects.hpp"

namespace softgl::platform::glx {
namespace {

constexpr int kDontCare = static_cast<int>(GLX_DONT_CARE);

enum class Criterion { Minimum, Exact, Mask };

struct Requested {
  int attribute;
  int value;
  Criterion criterion;
};

// The criterion of a glXChooseFBConfig attribute; nullopt if unknown.
std::optional<Criterion> criterionOf(int attribute) {
  switch (attribute) {
    case GLX_BUFFER_SIZE:
    case GLX_AUX_BUFFERS:
    case GLX_RED_SIZE:
    case GLX_GREEN_SIZE:
    case GLX_BLUE_SIZE:
    case GLX_ALPHA_SIZE:
    case GLX_DEPTH_SIZE:
    case GLX_STENCIL_SIZE:
    case GLX_ACCUM_RED_SIZE:
    case GLX_ACCUM_GREEN_SIZE:
    case GLX_ACCUM_BLUE_SIZE:
    case GLX_ACCUM_ALPHA_SIZE:
    case GLX_SAMPLE_BUFFERS:
    case GLX_SAMPLES:
      return Criterion::Minimum;
    case GLX_LEVEL:
    case GLX_DOUBLEBUFFER:
    case GLX_STEREO:
    case GLX_X_RENDERABLE:
    case GLX_X_VISUAL_TYPE:
    case GLX_CONFIG_CAVEAT:
    case GLX_TRANSPARENT_TYPE:
    case GLX_TRANSPARENT_INDEX_VALUE:
    case GLX_TRANSPARENT_RED_VALUE:
    case GLX_TRANSPARENT_GREEN_VALUE:
    case GLX_TRANSPARENT_BLUE_VALUE:
    case GLX_TRANSPARENT_ALPHA_VALUE:
    case GLX_FBCONFIG_ID:
    case GLX_VISUAL_ID:
      return Criterion::Exact;
    case GLX_DRAWABLE_TYPE:
    case GLX_RENDER_TYPE:
      return Criterion::Mask;
    default:
      return std::nullopt;
  }
}

bool matches(const __GLXFBConfigRec& c, const std::vector<Requested>& request) {
  for (const Requested& r : request) {
    if (r.value == kDontCare) continue;
    int have = 0;
    configAttrib(c, r.attribute, &have);
    switch (r.criterion) {
      case Criterion::Minimum:
        if (have < r.value) return false;
        break;
      case Criterion::Exact:
        if (have != r.value) return false;
        break;
      case Criterion::Mask:
        if ((have & r.value) != r.value) return false;
        break;
    }
  }
  return true;
}

int requestedValue(const std::vector<Requested>& request, int attribute) {
  for (const Requested& r : request)
    if (r.attribute == attribute) return r.value;
  return 0;
}

// Table 3.4's order for what our configs can differ in: double buffering
// (smaller first), depth (larger first), stencil (smaller first), the
// accumulation bits of requested components (larger first), then the id.
// preferNone: glXChooseVisual's rule that a zero request prefers no buffer.
std::vector<const __GLXFBConfigRec*> sorted(std::vector<const __GLXFBConfigRec*> list,
                                            const std::vector<Requested>& request,
                                            bool preferNone) {
  const int wantDepth = requestedValue(request, GLX_DEPTH_SIZE);
  const int wantAccum =
      requestedValue(request, GLX_ACCUM_RED_SIZE) | requestedValue(request, GLX_ACCUM_GREEN_SIZE) |
      requestedValue(request, GLX_ACCUM_BLUE_SIZE) | requestedValue(request, GLX_ACCUM_ALPHA_SIZE);
  std::stable_sort(list.begin(), list.end(), [&](const auto* a, const auto* b) {
    if (a->doubleBuffer != b->doubleBuffer) return !a->doubleBuffer;
    if (a->depthBits != b->depthBits) {
      if (preferNone && wantDepth == 0) return a->depthBits < b->depthBits;
      return a->depthBits > b->depthBits;
    }
    if (a->stencilBits != b->stencilBits) return a->stencilBits < b->stencilBits;
    if (a->accumBits != b->accumBits) {
      if (wantAccum > 0 && wantAccum != kDontCare) return a->accumBits > b->accumBits;
      return a->accumBits < b->accumBits;
    }
    return a->id < b->id;
  });
  return list;
}

std::vector<const __GLXFBConfigRec*> onScreen(const DisplayInfo& info, int screen) {
  std::vector<const __GLXFBConfigRec*> list;
  for (const auto& c : info.configs)
    if (c->screen == screen) list.push_back(c.get());
  return list;
}

GLXFBConfig* toArray(const std::vector<const __GLXFBConfigRec*>& list, int* nelements) {
  *nelements = 0;
  if (list.empty()) return nullptr;
  // The program frees the array with XFree, which is free().
  auto* out = static_cast<GLXFBConfig*>(std::malloc(list.size() * sizeof(GLXFBConfig)));
  if (!out) return nullptr;
  for (size_t i = 0; i < list.size(); ++i) out[i] = const_cast<__GLXFBConfigRec*>(list[i]);
  *nelements = static_cast<int>(list.size());
  return out;
}

bool validScreen(Display* dpy, int screen) {
  return screen >= 0 && screen < ScreenCount(dpy);
}

}  // namespace
}  // namespace softgl::platform::glx

using namespace softgl::platform::glx;

extern "C" {

GLAPI XVisualInfo* GLAPIENTRY glXChooseVisual(Display* dpy, int screen, int* attribList) {
  std::lock_guard lock(glxMutex());
  DisplayInfo* info = displayInfo(dpy);
  if (!info || !validScreen(dpy, screen)) return nullptr;
  // GLX 1.2 list: booleans stand alone, the others take a value.
  std::vector<Requested> request;
  bool rgba = false, doubleBuffer = false, stereo = false;
  for (const int* a = attribList; a && *a != None; ++a) {
    switch (*a) {
      case GLX_USE_GL:
        break;
      case GLX_RGBA:
        rgba = true;
        break;
      case GLX_DOUBLEBUFFER:
        doubleBuffer = true;
        break;
      case GLX_STEREO:
        stereo = true;
        break;
      default: {
        const auto criterion = criterionOf(*a);
        if (!criterion || *a == GLX_DOUBLEBUFFER || a[1] == None) return nullptr;
        request.push_back({a[0], a[1], *criterion});
        ++a;
      }
    }
  }
  if (!rgba) return nullptr;  // colour index visuals: softgl has none
  request.push_back({GLX_DOUBLEBUFFER, doubleBuffer ? True : False, Criterion::Exact});
  request.push_back({GLX_STEREO, stereo ? True : False, Criterion::Exact});
  if (requestedValue(request, GLX_LEVEL) == 0) request.push_back({GLX_LEVEL, 0, Criterion::Exact});
  std::vector<const __GLXFBConfigRec*> candidates;
  for (const auto* c : onScreen(*info, screen))
    if (matches(*c, request)) candidates.push_back(c);
  if (candidates.empty()) return nullptr;
  const __GLXFBConfigRec* best = sorted(candidates, request, true).front();
  // Remembered so that glXGetConfig and glXCreateContext on this visual use
  // the configuration chosen here, when a visual carries several.
  info->chosenForVisual[best->visualId] = best;
  return visualInfoFor(dpy, *best);
}

GLAPI int GLAPIENTRY glXGetConfig(Display* dpy, XVisualInfo* visual, int attrib, int* value) {
  std::lock_guard lock(glxMutex());
  DisplayInfo* info = displayInfo(dpy);
  if (!info) return GLX_NO_EXTENSION;
  if (!visual || !value) return GLX_BAD_VISUAL;
  if (!validScreen(dpy, visual->screen)) return GLX_BAD_SCREEN;
  const __GLXFBConfigRec* c = configForVisual(*info, visual->visualid);
  if (!c) {
    if (attrib == GLX_USE_GL) {
      *value = False;  // a visual without GL support says so
      return Success;
    }
    return GLX_BAD_VISUAL;
  }
  return configAttrib(*c, attrib, value) ? Success : GLX_BAD_ATTRIBUTE;
}

GLAPI GLXFBConfig* GLAPIENTRY glXGetFBConfigs(Display* dpy, int screen, int* nelements) {
  std::lock_guard lock(glxMutex());
  int ignored = 0;
  if (!nelements) nelements = &ignored;
  *nelements = 0;
  DisplayInfo* info = displayInfo(dpy);
  if (!info || !validScreen(dpy, screen)) return nullptr;
  return toArray(onScreen(*info, screen), nelements);
}

GLAPI GLXFBConfig* GLAPIENTRY glXChooseFBConfig(Display* dpy, int screen, const int* attribList,
                                                int* nelements) {
  std::lock_guard lock(glxMutex());
  int ignored = 0;
  if (!nelements) nelements = &ignored;
  *nelements = 0;
  DisplayInfo* info = displayInfo(dpy);
  if (!info || !validScreen(dpy, screen)) return nullptr;
  // The defaults of table 3.4 that are not "don't care" or 0.
  std::vector<Requested> request = {{GLX_LEVEL, 0, Criterion::Exact},
                                    {GLX_STEREO, False, Criterion::Exact},
                                    {GLX_RENDER_TYPE, GLX_RGBA_BIT, Criterion::Mask},
                                    {GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT, Criterion::Mask},
                                    {GLX_TRANSPARENT_TYPE, GLX_NONE, Criterion::Exact}};
  for (const int* a = attribList; a && a[0] != None; a += 2) {
    const auto criterion = criterionOf(a[0]);
    if (!criterion) return nullptr;  // an attribute we do not know matches nothing
    if (a[0] == GLX_FBCONFIG_ID && a[1] != kDontCare) {
      // "All other attributes are ignored" when a config id is given.
      for (const auto* c : onScreen(*info, screen))
        if (c->id == a[1]) return toArray({c}, nelements);
      return nullptr;
    }
    auto same = std::find_if(request.begin(), request.end(),
                             [&](const Requested& r) { return r.attribute == a[0]; });
    if (same != request.end())
      same->value = a[1];
    else
      request.push_back({a[0], a[1], *criterion});
  }
  std::vector<const __GLXFBConfigRec*> candidates;
  for (const auto* c : onScreen(*info, screen))
    if (matches(*c, request)) candidates.push_back(c);
  return toArray(sorted(candidates, request, false), nelements);
}

GLAPI int GLAPIENTRY glXGetFBConfigAttrib(Display* dpy, GLXFBConfig config, int attribute,
                                          int* value) {
  std::lock_guard lock(glxMutex());
  DisplayInfo* info = displayInfo(dpy);
  if (!info) return GLX_NO_EXTENSION;
  const __GLXFBConfigRec* c = findConfig(*info, config);
  if (!c) return GLXBadFBConfig;  // as Mesa returns it
  if (!value) return GLX_BAD_VALUE;
  return configAttrib(*c, attribute, value) ? Success : GLX_BAD_ATTRIBUTE;
}

GLAPI XVisualInfo* GLAPIENTRY glXGetVisualFromFBConfig(Display* dpy, GLXFBConfig config) {
  std::lock_guard lock(glxMutex());
  DisplayInfo* info = displayInfo(dpy);
  if (!info) return nullptr;
  const __GLXFBConfigRec* c = findConfig(*info, config);
  return c ? visualInfoFor(dpy, *c) : nullptr;
}

}  // extern "C"
