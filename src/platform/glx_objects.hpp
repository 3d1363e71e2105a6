#pragma once
// The objects behind GLX handles: framebuffer configurations, contexts and
// drawables, and the per-Display record that owns configs and drawables.
// softgl renders on the client: the X server only receives finished images
// (XPutImage, or XShmPutImage when the server has MIT-SHM), so no GLX
// protocol is sent and the server's own GLX extension is used only for its
// error and event numbers.
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <vector>

// softgl's headers before Xlib's: X.h defines macros (Always, None, Bool ...)
// that would rename identifiers in them.
#include "platform/osmesa_context.hpp"
#include "raster/framebuffer.hpp"
#include "state/attrib/server_stack.hpp"
#include "state/core/context.hpp"
// clang-format off
#include <GL/glx.h>
#include <X11/Xproto.h>
#include <GL/glxproto.h>  // GLX error codes and request numbers
#include <X11/extensions/XShm.h>
// clang-format on

// An FBConfig: the buffers a drawable of this configuration has, and the X
// visual it is shown through. The struct names are the ones the public header
// declares (GLXFBConfig, GLXContext are pointers to them).
struct __GLXFBConfigRec {
  int id = 0;  // GLX_FBCONFIG_ID, unique on the display
  int screen = 0;
  VisualID visualId = 0;
  Visual* visual = nullptr;  // owned by Xlib's Display
  int visualDepth = 0;       // the X visual's depth (24 or 32)
  softgl::raster::ColorFormat format = softgl::raster::ColorFormat::BGRA8;
  bool doubleBuffer = false;
  int depthBits = 0, stencilBits = 0, accumBits = 0;
};

namespace softgl::platform::glx {

struct DisplayInfo;

// The swap interval of a new window (1, or 0 with vblank_mode=0) and the
// largest one (GLX_MAX_SWAP_INTERVAL_EXT); see glx_swap.cpp.
int defaultSwapInterval();
int maxSwapInterval();

// A GLX drawable: an X window (a GLXWindow or a window passed directly),
// an X pixmap (GLXPixmap) or a pbuffer. softgl owns its colour buffer (the
// image it presents), depth, stencil and accumulation buffers.
struct GlxDrawable {
  enum class Kind { Window, GlxWindow, Pixmap, Pbuffer };
  Kind kind = Kind::Window;
  XID id = 0;      // the GLX drawable's XID (for a plain window: the window)
  XID target = 0;  // the X window or pixmap images are put to (0 for a pbuffer)
  const __GLXFBConfigRec* config = nullptr;
  DisplayInfo* display = nullptr;
  raster::Framebuffer framebuffer;
  XImage* image = nullptr;       // the colour buffer's memory (windows and pixmaps)
  std::vector<uint32_t> memory;  // ... or a pbuffer's
  XShmSegmentInfo shm{};         // shm.shmid >= 0 while the image is shared memory
  bool usingShm = false;
  GC gc = nullptr;
  unsigned long eventMask = 0;  // glXSelectEvent
  bool preservedContents = false, largestPbuffer = false;
  int swapInterval = defaultSwapInterval();  // GLX_EXT_swap_control
  std::chrono::steady_clock::time_point lastSwap{};
  int currentCount = 0;  // contexts bound to it; destroyed when 0 and doomed
  bool destroyRequested = false;

  ~GlxDrawable();
  int width() const { return framebuffer.width(); }
  int height() const { return framebuffer.height(); }
};

// Per-display state; created on first use, freed by XCloseDisplay.
struct DisplayInfo {
  Display* dpy = nullptr;
  bool hasShm = false;
  int errorBase = 0, eventBase = 0, majorOpcode = 0;       // the server's GLX numbers
  std::vector<std::unique_ptr<__GLXFBConfigRec>> configs;  // all screens, id order
  std::unordered_map<VisualID, const __GLXFBConfigRec*> chosenForVisual;  // glXChooseVisual
  std::unordered_map<XID, std::unique_ptr<GlxDrawable>> drawables;
  XExtCodes* codes = nullptr;
};

// The process-wide lock of the GLX objects (displays, drawables, contexts).
std::recursive_mutex& glxMutex();

// The record of dpy (null dpy: null). Call with glxMutex held.
DisplayInfo* displayInfo(Display* dpy);

// Builds the configurations offered on each screen from its TrueColor visuals.
void buildConfigs(DisplayInfo& info);
// A config of this display, or null if `config` is not one.
const __GLXFBConfigRec* findConfig(const DisplayInfo& info, GLXFBConfig config);
// The config glXGetConfig / glXCreateContext use for a visual (null: none).
const __GLXFBConfigRec* configForVisual(const DisplayInfo& info, VisualID id);
// GLX_* attribute of a config; false if the attribute is not one.
bool configAttrib(const __GLXFBConfigRec& c, int attribute, int* value);
// An XVisualInfo (free with XFree) for the config's visual, or null.
XVisualInfo* visualInfoFor(Display* dpy, const __GLXFBConfigRec& c);

// Sends an X error to the program's error handler as if the server had
// reported it: a GLX error (code relative to the GLX error base) or a core
// error (BadValue, BadMatch, BadAlloc ...).
void glxError(DisplayInfo& info, int glxCode, int minorOpcode, XID resource);
void coreError(DisplayInfo& info, int code, int minorOpcode, XID resource);

// Contexts: every live GLXContext, so that a stale or foreign handle is an
// error rather than a dereference.
bool isLiveContext(GLXContext ctx);
void registerContext(GLXContext ctx);
void unregisterContext(GLXContext ctx);
// Unregisters and frees ctx (not current anywhere).
void deleteContext(GLXContext ctx);

// The calling thread's current context (null: none).
GLXContext currentContext();

// Drawables.
GlxDrawable* findDrawable(DisplayInfo& info, XID id);
// (Re)sizes the drawable's buffers to width x height; false on failure.
bool resizeDrawable(GlxDrawable& d, int width, int height);
// Follows the size of the X window (no-op for pixmaps and pbuffers).
void followWindowSize(GlxDrawable& d);
// Puts the front colour buffer (the image) to the X window or pixmap.
void present(GlxDrawable& d);
// A swap's copy: the back buffer into the front one. The back buffer keeps
// its contents (GLX 1.4 §3.3.10 leaves them undefined; this is what Mesa's
// software drivers do too, and what programs drawing incrementally expect).
void copyBackToFront(GlxDrawable& d);
// Forgets the drawable now, or when the last context bound to it lets go.
void destroyDrawable(GlxDrawable& d);
// Marks every context bound to d for a new framebuffer (after a resize).
void framebufferChanged(GlxDrawable& d);
// Runs fn with X errors caught instead of reported (the requests are synced):
// fn's result, or false if the server answered with an error.
bool withErrorsTrapped(Display* dpy, const std::function<bool()>& fn);

}  // namespace softgl::platform::glx

struct __GLXcontextRec {
  explicit __GLXcontextRec(const softgl::state::ContextConfig& cfg) : gl(cfg) {}
  softgl::state::Context gl;
  Display* dpy = nullptr;
  __GLXFBConfigRec config;  // a copy: the context outlives XCloseDisplay
  int renderType = GLX_RGBA_TYPE;
  int screen = 0;
  bool current = false;  // on some thread (GLX: one thread at a time)
  bool destroyRequested = false;
  softgl::platform::glx::GlxDrawable* draw = nullptr;
  softgl::platform::glx::GlxDrawable* read = nullptr;
};
