// Drawables' buffers: the front colour buffer is an XImage (in shared memory
// when the server has MIT-SHM) that softgl draws into and puts to the window
// or pixmap. A double-buffered drawable's back buffer, depth, stencil and
// accumulation are the raster layer's (Framebuffer::ownBack); a swap copies
// the back buffer into the image and puts the image.
#include <sys/ipc.h>
#include <sys/shm.h>

#include <cstdlib>
#include <cstring>

#include "platform/glx_objects.hpp"
#include "raster/color_format.hpp"
#include "raster/framebuffer_access.hpp"

namespace softgl::platform::glx {
namespace {

constexpr int kMaxSide = 16384;  // as OSMesa's drawables

void freeImage(Display* dpy, GlxDrawable& d) {
  if (!d.image) return;
  if (d.usingShm) {
    XShmDetach(dpy, &d.shm);
    XDestroyImage(d.image);  // frees the XImage, not the segment
    shmdt(d.shm.shmaddr);
    d.usingShm = false;
  } else {
    XDestroyImage(d.image);  // frees data too (malloc'd below)
  }
  d.image = nullptr;
}

XImage* createShmImage(Display* dpy, const __GLXFBConfigRec& c, int w, int h,
                       XShmSegmentInfo* shm) {
  XImage* img = XShmCreateImage(dpy, c.visual, static_cast<unsigned>(c.visualDepth), ZPixmap,
                                nullptr, shm, static_cast<unsigned>(w), static_cast<unsigned>(h));
  if (!img) return nullptr;
  const size_t bytes = static_cast<size_t>(img->bytes_per_line) * static_cast<size_t>(h);
  shm->shmid = shmget(IPC_PRIVATE, bytes, IPC_CREAT | 0600);
  if (shm->shmid < 0) {
    XDestroyImage(img);
    return nullptr;
  }
  shm->shmaddr = img->data = static_cast<char*>(shmat(shm->shmid, nullptr, 0));
  shm->readOnly = False;
  // The server may refuse (a remote display): then plain XPutImage.
  const bool attached = shm->shmaddr != reinterpret_cast<char*>(-1) &&
                        withErrorsTrapped(dpy, [&] { return XShmAttach(dpy, shm) == True; });
  shmctl(shm->shmid, IPC_RMID, nullptr);  // freed when both sides detach
  if (!attached) {
    if (shm->shmaddr != reinterpret_cast<char*>(-1)) shmdt(shm->shmaddr);
    img->data = nullptr;
    XDestroyImage(img);
    return nullptr;
  }
  return img;
}

XImage* createImage(Display* dpy, const __GLXFBConfigRec& c, int w, int h) {
  const size_t bytes = static_cast<size_t>(w) * static_cast<size_t>(h) * 4;
  // Zeroed: GL_FRONT of a double-buffered window is read before its first swap.
  char* data = static_cast<char*>(std::calloc(bytes, 1));
  if (!data) return nullptr;
  XImage* img = XCreateImage(dpy, c.visual, static_cast<unsigned>(c.visualDepth), ZPixmap, 0, data,
                             static_cast<unsigned>(w), static_cast<unsigned>(h), 32, 0);
  if (!img) std::free(data);
  return img;
}

}  // namespace

GlxDrawable::~GlxDrawable() {
  if (display) {
    freeImage(display->dpy, *this);
    if (gc) XFreeGC(display->dpy, gc);
  }
}

bool resizeDrawable(GlxDrawable& d, int width, int height) {
  if (width < 0 || height < 0 || width > kMaxSide || height > kMaxSide) return false;
  raster::Framebuffer& fb = d.framebuffer;
  const raster::ColorBuffer old = fb.color;
  Display* dpy = d.display->dpy;
  raster::ColorBuffer& c = fb.color;
  fb.ownBack = d.config->doubleBuffer;
  if (!fb.ownBack) fb.back = raster::ColorBuffer{};
  fb.depth.bits = d.config->depthBits;
  fb.stencil.bits = d.config->stencilBits;
  fb.accum.bits = d.config->accumBits;
  c.format = d.config->format;
  c.yUp = false;  // X images are stored top row first
  c.width = width;
  c.height = height;
  if (!fb.resizeAncillary()) {
    fb.color = old;
    fb.resizeAncillary();  // back to the old size (it fit before)
    return false;
  }
  if (d.kind == GlxDrawable::Kind::Pbuffer) {
    d.memory.assign(static_cast<size_t>(width) * static_cast<size_t>(height), 0);
    c.base = d.memory.data();
    c.rowBytes = static_cast<std::ptrdiff_t>(width) * 4;
  } else {
    freeImage(dpy, d);
    const int w = width > 0 ? width : 1, h = height > 0 ? height : 1;
    if (d.display->hasShm) d.image = createShmImage(dpy, *d.config, w, h, &d.shm);
    d.usingShm = d.image != nullptr;
    if (!d.image) d.image = createImage(dpy, *d.config, w, h);
    if (!d.image) {
      c = raster::ColorBuffer{};
      fb.resizeAncillary();
      framebufferChanged(d);
      return false;
    }
    c.base = d.image->data;
    c.rowBytes = d.image->bytes_per_line;
  }
  framebufferChanged(d);
  return true;
}

void followWindowSize(GlxDrawable& d) {
  if (d.kind != GlxDrawable::Kind::Window && d.kind != GlxDrawable::Kind::GlxWindow) return;
  Window root;
  int x, y;
  unsigned w = 0, h = 0, border, depth;
  if (!XGetGeometry(d.display->dpy, d.target, &root, &x, &y, &w, &h, &border, &depth)) return;
  if (static_cast<int>(w) != d.width() || static_cast<int>(h) != d.height() || !d.image)
    resizeDrawable(d, static_cast<int>(w), static_cast<int>(h));
}

void present(GlxDrawable& d) {
  if (!d.image || d.target == 0 || d.width() == 0 || d.height() == 0) return;
  Display* dpy = d.display->dpy;
  if (!d.gc) d.gc = XCreateGC(dpy, d.target, 0, nullptr);
  const auto w = static_cast<unsigned>(d.width()), h = static_cast<unsigned>(d.height());
  if (d.usingShm) {
    XShmPutImage(dpy, d.target, d.gc, d.image, 0, 0, 0, 0, w, h, False);
    XSync(dpy, False);  // the server has read the segment before we draw into it again
  } else {
    XPutImage(dpy, d.target, d.gc, d.image, 0, 0, 0, 0, w, h);
    XFlush(dpy);
  }
}

void copyBackToFront(GlxDrawable& d) {
  const raster::Framebuffer& fb = d.framebuffer;
  if (!fb.back.base || !fb.color.base) return;
  const auto rowBytes = static_cast<std::size_t>(fb.width()) *
                        static_cast<std::size_t>(raster::bytesPerPixel(fb.color.format));
  for (int y = 0; y < fb.height(); ++y)
    std::memcpy(raster::pixelRow(fb.color, y), raster::pixelRow(fb.back, y), rowBytes);
}

GlxDrawable* findDrawable(DisplayInfo& info, XID id) {
  auto it = info.drawables.find(id);
  return it == info.drawables.end() ? nullptr : it->second.get();
}

void destroyDrawable(GlxDrawable& d) {
  if (d.currentCount > 0) {
    d.destroyRequested = true;  // GLX: freed once no context is bound to it
    return;
  }
  d.display->drawables.erase(d.id);
}

}  // namespace softgl::platform::glx
