// GLX 1.3 drawables: glXCreate/DestroyWindow, glXCreate/DestroyPixmap,
// glXCreate/DestroyGLXPixmap (GLX 1.0), glXCreate/DestroyPbuffer,
// glXQueryDrawable and glXSelectEvent/glXGetSelectedEvent.
#include "platform/glx_objects.hpp"

namespace softgl::platform::glx {
namespace {

constexpr int kMaxPbufferSide = 16384;

struct Geometry {
  unsigned width = 0, height = 0, depth = 0;
  Window root = None;
};

// The size of an X window or pixmap; false (no error reported) if id is neither.
bool geometryOf(Display* dpy, XID id, Geometry* g) {
  return withErrorsTrapped(dpy, [&] {
    int x, y;
    unsigned border;
    return XGetGeometry(dpy, id, &g->root, &x, &y, &g->width, &g->height, &border, &g->depth) != 0;
  });
}

GlxDrawable* add(DisplayInfo& info, GlxDrawable::Kind kind, XID target,
                 const __GLXFBConfigRec& config) {
  auto d = std::make_unique<GlxDrawable>();
  d->kind = kind;
  d->id = kind == GlxDrawable::Kind::Window ? target : XAllocID(info.dpy);
  d->target = target;
  d->config = &config;
  d->display = &info;
  GlxDrawable* raw = d.get();
  info.drawables.emplace(raw->id, std::move(d));
  return raw;
}

// A GLXWindow or GLXPixmap already made for this X drawable.
bool targetInUse(const DisplayInfo& info, XID target) {
  for (const auto& [id, d] : info.drawables)
    if (d->target == target && d->kind != GlxDrawable::Kind::Window && !d->destroyRequested)
      return true;
  return false;
}

GLXPixmap createPixmap(Display* dpy, const __GLXFBConfigRec* config, Pixmap pixmap, int op,
                       int badConfigCode) {
  DisplayInfo* info = displayInfo(dpy);
  if (!info) return None;
  if (!config) {
    if (badConfigCode == BadValue)
      coreError(*info, BadValue, op, 0);
    else
      glxError(*info, badConfigCode, op, 0);
    return None;
  }
  Geometry g;
  if (!geometryOf(dpy, pixmap, &g)) {
    coreError(*info, BadPixmap, op, pixmap);
    return None;
  }
  if (static_cast<int>(g.depth) != config->visualDepth ||
      g.root != RootWindow(dpy, config->screen)) {
    coreError(*info, BadMatch, op, pixmap);
    return None;
  }
  if (targetInUse(*info, pixmap)) {
    coreError(*info, BadAlloc, op, pixmap);
    return None;
  }
  GlxDrawable* d = add(*info, GlxDrawable::Kind::Pixmap, pixmap, *config);
  if (!resizeDrawable(*d, static_cast<int>(g.width), static_cast<int>(g.height))) {
    info->drawables.erase(d->id);
    coreError(*info, BadAlloc, op, pixmap);
    return None;
  }
  return d->id;
}

void destroyOfKind(Display* dpy, XID id, GlxDrawable::Kind kind, int op, int glxCode) {
  std::lock_guard lock(glxMutex());
  DisplayInfo* info = displayInfo(dpy);
  if (!info) return;
  GlxDrawable* d = findDrawable(*info, id);
  if (!d || d->kind != kind || d->destroyRequested) {
    glxError(*info, glxCode, op, id);
    return;
  }
  destroyDrawable(*d);
}

}  // namespace
}  // namespace softgl::platform::glx

using namespace softgl::platform::glx;

extern "C" {

GLAPI GLXWindow GLAPIENTRY glXCreateWindow(Display* dpy, GLXFBConfig config, Window win,
                                           const int*) {
  // GLX 1.4 defines no attributes for windows: the list is ignored.
  std::lock_guard lock(glxMutex());
  DisplayInfo* info = displayInfo(dpy);
  if (!info) return None;
  const __GLXFBConfigRec* c = findConfig(*info, config);
  if (!c) {
    glxError(*info, GLXBadFBConfig, X_GLXCreateWindow, 0);
    return None;
  }
  XWindowAttributes attrs{};
  if (!withErrorsTrapped(dpy, [&] { return XGetWindowAttributes(dpy, win, &attrs) != 0; })) {
    coreError(*info, BadWindow, X_GLXCreateWindow, win);
    return None;
  }
  if (XVisualIDFromVisual(attrs.visual) != c->visualId) {
    coreError(*info, BadMatch, X_GLXCreateWindow, win);
    return None;
  }
  if (targetInUse(*info, win)) {
    coreError(*info, BadAlloc, X_GLXCreateWindow, win);
    return None;
  }
  GlxDrawable* d = add(*info, GlxDrawable::Kind::GlxWindow, win, *c);
  if (!resizeDrawable(*d, attrs.width, attrs.height)) {
    info->drawables.erase(d->id);
    coreError(*info, BadAlloc, X_GLXCreateWindow, win);
    return None;
  }
  return d->id;
}

GLAPI void GLAPIENTRY glXDestroyWindow(Display* dpy, GLXWindow win) {
  destroyOfKind(dpy, win, GlxDrawable::Kind::GlxWindow, X_GLXDestroyWindow, GLXBadWindow);
}

GLAPI GLXPixmap GLAPIENTRY glXCreatePixmap(Display* dpy, GLXFBConfig config, Pixmap pixmap,
                                           const int*) {
  std::lock_guard lock(glxMutex());
  DisplayInfo* info = displayInfo(dpy);
  if (!info) return None;
  return createPixmap(dpy, findConfig(*info, config), pixmap, X_GLXCreatePixmap, GLXBadFBConfig);
}

GLAPI void GLAPIENTRY glXDestroyPixmap(Display* dpy, GLXPixmap pixmap) {
  destroyOfKind(dpy, pixmap, GlxDrawable::Kind::Pixmap, X_GLXDestroyPixmap, GLXBadPixmap);
}

GLAPI GLXPixmap GLAPIENTRY glXCreateGLXPixmap(Display* dpy, XVisualInfo* visual, Pixmap pixmap) {
  std::lock_guard lock(glxMutex());
  DisplayInfo* info = displayInfo(dpy);
  if (!info) return None;
  const __GLXFBConfigRec* c = visual ? configForVisual(*info, visual->visualid) : nullptr;
  return createPixmap(dpy, c, pixmap, X_GLXCreateGLXPixmap, BadValue);
}

GLAPI void GLAPIENTRY glXDestroyGLXPixmap(Display* dpy, GLXPixmap pixmap) {
  destroyOfKind(dpy, pixmap, GlxDrawable::Kind::Pixmap, X_GLXDestroyGLXPixmap, GLXBadPixmap);
}

GLAPI GLXPbuffer GLAPIENTRY glXCreatePbuffer(Display* dpy, GLXFBConfig config, const int* attribs) {
  std::lock_guard lock(glxMutex());
  DisplayInfo* info = displayInfo(dpy);
  if (!info) return None;
  const int op = X_GLXCreatePbuffer;
  const __GLXFBConfigRec* c = findConfig(*info, config);
  if (!c) {
    glxError(*info, GLXBadFBConfig, op, 0);
    return None;
  }
  int width = 0, height = 0;
  bool largest = false, preserved = false;
  for (const int* a = attribs; a && a[0] != None; a += 2) {
    switch (a[0]) {
      case GLX_PBUFFER_WIDTH:
        width = a[1];
        break;
      case GLX_PBUFFER_HEIGHT:
        height = a[1];
        break;
      case GLX_LARGEST_PBUFFER:
        largest = a[1] != False;
        break;
      case GLX_PRESERVED_CONTENTS:
        preserved = a[1] != False;
        break;
      default:
        coreError(*info, BadValue, op, static_cast<XID>(a[0]));
        return None;
    }
  }
  if (width < 0 || height < 0) {
    coreError(*info, BadValue, op, 0);
    return None;
  }
  if (width > kMaxPbufferSide || height > kMaxPbufferSide) {
    if (!largest) {
      coreError(*info, BadAlloc, op, 0);
      return None;
    }
    width = width > kMaxPbufferSide ? kMaxPbufferSide : width;
    height = height > kMaxPbufferSide ? kMaxPbufferSide : height;
  }
  GlxDrawable* d = add(*info, GlxDrawable::Kind::Pbuffer, None, *c);
  d->largestPbuffer = largest;
  d->preservedContents = preserved;
  bool sized = false;
  try {
    sized = resizeDrawable(*d, width, height);
  } catch (const std::bad_alloc&) {
    sized = false;
  }
  if (!sized) {
    info->drawables.erase(d->id);
    coreError(*info, BadAlloc, op, 0);
    return None;
  }
  return d->id;
}

GLAPI void GLAPIENTRY glXDestroyPbuffer(Display* dpy, GLXPbuffer pbuf) {
  destroyOfKind(dpy, pbuf, GlxDrawable::Kind::Pbuffer, X_GLXDestroyPbuffer, GLXBadPbuffer);
}

GLAPI void GLAPIENTRY glXQueryDrawable(Display* dpy, GLXDrawable draw, int attribute,
                                       unsigned int* value) {
  std::lock_guard lock(glxMutex());
  DisplayInfo* info = displayInfo(dpy);
  if (!info) return;
  GlxDrawable* d = findDrawable(*info, draw);
  if (!d) {
    glxError(*info, GLXBadDrawable, X_GLXGetDrawableAttributes, draw);
    return;
  }
  if (!value) return;
  switch (attribute) {
    case GLX_WIDTH:
      *value = static_cast<unsigned>(d->width());
      return;
    case GLX_HEIGHT:
      *value = static_cast<unsigned>(d->height());
      return;
    case GLX_PRESERVED_CONTENTS:
      *value = d->preservedContents ? True : False;
      return;
    case GLX_LARGEST_PBUFFER:
      *value = d->largestPbuffer ? True : False;
      return;
    case GLX_FBCONFIG_ID:
      *value = static_cast<unsigned>(d->config->id);
      return;
    case GLX_SWAP_INTERVAL_EXT:
      *value = static_cast<unsigned>(d->swapInterval);
      return;
    case GLX_MAX_SWAP_INTERVAL_EXT:
      *value = static_cast<unsigned>(maxSwapInterval());
      return;
    default:
      coreError(*info, BadValue, X_GLXGetDrawableAttributes, static_cast<XID>(attribute));
  }
}

GLAPI void GLAPIENTRY glXSelectEvent(Display* dpy, GLXDrawable draw, unsigned long eventMask) {
  // The only GLX event is pbuffer clobbering, which cannot happen here: the
  // buffers are softgl's memory, never taken back. The mask is kept.
  std::lock_guard lock(glxMutex());
  DisplayInfo* info = displayInfo(dpy);
  if (!info) return;
  GlxDrawable* d = findDrawable(*info, draw);
  if (!d) {
    glxError(*info, GLXBadDrawable, X_GLXChangeDrawableAttributes, draw);
    return;
  }
  if (eventMask & ~static_cast<unsigned long>(GLX_PBUFFER_CLOBBER_MASK)) {
    coreError(*info, BadValue, X_GLXChangeDrawableAttributes, static_cast<XID>(eventMask));
    return;
  }
  d->eventMask = eventMask;
}

GLAPI void GLAPIENTRY glXGetSelectedEvent(Display* dpy, GLXDrawable draw,
                                          unsigned long* eventMask) {
  std::lock_guard lock(glxMutex());
  DisplayInfo* info = displayInfo(dpy);
  if (!info) return;
  GlxDrawable* d = findDrawable(*info, draw);
  if (!d) {
    glxError(*info, GLXBadDrawable, X_GLXGetDrawableAttributes, draw);
    return;
  }
  if (eventMask) *eventMask = d->eventMask;
}

}  // extern "C"
