// glXUseXFont: one display list per glyph, each a glBitmap of the glyph as
// the X server draws it (into a 1-bit pixmap, read back with XGetImage).
#include <vector>

#include "platform/glx_objects.hpp"

namespace softgl::platform::glx {
namespace {

// The metrics of glyph c, or null if the font has none for it.
const XCharStruct* glyphOf(const XFontStruct& fs, unsigned c) {
  const unsigned byte1 = c >> 8, byte2 = c & 0xffu;
  if (byte1 < fs.min_byte1 || byte1 > fs.max_byte1) return nullptr;
  if (byte2 < fs.min_char_or_byte2 || byte2 > fs.max_char_or_byte2) return nullptr;
  if (!fs.per_char) return &fs.max_bounds;  // every glyph has the same metrics
  const unsigned row = fs.max_char_or_byte2 - fs.min_char_or_byte2 + 1;
  const XCharStruct* ch =
      &fs.per_char[(byte1 - fs.min_byte1) * row + (byte2 - fs.min_char_or_byte2)];
  // All-zero metrics mark a glyph the font does not have.
  if (ch->width == 0 && ch->lbearing == 0 && ch->rbearing == 0 && ch->ascent == 0 &&
      ch->descent == 0)
    return nullptr;
  return ch;
}

// Glyph c rendered as a GL bitmap (rows bottom first, MSB first, byte rows).
std::vector<GLubyte> rasterize(Display* dpy, Pixmap pixmap, GC gc, const XCharStruct& ch,
                               unsigned c, int w, int h) {
  XSetForeground(dpy, gc, 0);
  XFillRectangle(dpy, pixmap, gc, 0, 0, static_cast<unsigned>(w), static_cast<unsigned>(h));
  XSetForeground(dpy, gc, 1);
  XChar2b glyph{static_cast<unsigned char>(c >> 8), static_cast<unsigned char>(c & 0xffu)};
  XDrawString16(dpy, pixmap, gc, -ch.lbearing, ch.ascent, &glyph, 1);
  XImage* img =
      XGetImage(dpy, pixmap, 0, 0, static_cast<unsigned>(w), static_cast<unsigned>(h), 1, XYPixmap);
  const int rowBytes = (w + 7) / 8;
  std::vector<GLubyte> bits(static_cast<size_t>(rowBytes) * static_cast<size_t>(h), 0);
  if (!img) return bits;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (XGetPixel(img, x, h - 1 - y))
        bits[static_cast<size_t>(y * rowBytes + x / 8)] |= static_cast<GLubyte>(0x80u >> (x % 8));
  XDestroyImage(img);
  return bits;
}

}  // namespace
}  // namespace softgl::platform::glx

using namespace softgl::platform::glx;

extern "C" GLAPI void GLAPIENTRY glXUseXFont(Font font, int first, int count, int listBase) {
  std::lock_guard lock(glxMutex());
  GLXContext ctx = currentContext();
  if (!ctx) return;  // ignored without a current context (GLX 1.4 §3.3.8)
  Display* dpy = ctx->dpy;
  DisplayInfo* info = displayInfo(dpy);
  if (!info) return;
  if (ctx->gl.lists.compiling) {
    glxError(*info, GLXBadContextState, X_GLXUseXFont, 0);
    return;
  }
  if (count <= 0 || first < 0) return;
  XFontStruct* fs = XQueryFont(dpy, font);  // a bad font is reported by Xlib (BadFont)
  if (!fs) return;
  const int maxW = fs->max_bounds.rbearing - fs->min_bounds.lbearing;
  const int maxH = fs->max_bounds.ascent + fs->max_bounds.descent;
  Pixmap pixmap = XCreatePixmap(dpy, RootWindow(dpy, ctx->config.screen),
                                static_cast<unsigned>(maxW > 0 ? maxW : 1),
                                static_cast<unsigned>(maxH > 0 ? maxH : 1), 1);
  GC gc = XCreateGC(dpy, pixmap, 0, nullptr);
  XSetFont(dpy, gc, font);
  // The bitmaps are given in GL's default unpack layout, whatever the
  // program's pixel store state is.
  auto& unpack = ctx->gl.pixelStore.unpack;
  const auto savedUnpack = unpack;
  unpack = {};
  unpack.alignment = 1;
  for (int i = 0; i < count; ++i) {
    const unsigned c = static_cast<unsigned>(first + i);
    const XCharStruct* ch = glyphOf(*fs, c);
    glNewList(static_cast<GLuint>(listBase + i), GL_COMPILE);
    if (ch) {
      const int w = ch->rbearing - ch->lbearing, h = ch->ascent + ch->descent;
      if (w > 0 && h > 0 && w <= maxW && h <= maxH) {
        const auto bits = rasterize(dpy, pixmap, gc, *ch, c, w, h);
        glBitmap(w, h, static_cast<GLfloat>(-ch->lbearing), static_cast<GLfloat>(ch->descent),
                 static_cast<GLfloat>(ch->width), 0.0f, bits.data());
      } else {
        glBitmap(0, 0, 0.0f, 0.0f, static_cast<GLfloat>(ch->width), 0.0f, nullptr);
      }
    }
    glEndList();
  }
  unpack = savedUnpack;
  XFreeGC(dpy, gc);
  XFreePixmap(dpy, pixmap);
  // One structure: its per-character metrics and properties go with it (a
  // count of 0 frees the structure alone and leaks them). XFreeFont would
  // also close the program's font.
  XFreeFontInfo(nullptr, fs, 1);
}
