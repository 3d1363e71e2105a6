// GLX through softgl's libGL.so.1 on an X server (run under with_xvfb.sh):
// configs, contexts, drawables, presentation, resize, several windows,
// shared display lists, proc addresses, and the X errors bad input gets.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

// After gtest: X.h defines None and Bool, which gtest uses as names.
// clang-format off
#include <GL/gl.h>
#define GLX_GLXEXT_PROTOTYPES
#include <GL/glx.h>
#include <X11/Xproto.h>
#include <GL/glxproto.h>
// clang-format on

namespace {

// The X errors the calls under test raise, recorded instead of exiting.
struct XErrorLog {
  std::vector<XErrorEvent> events;
};
XErrorLog gErrors;
int recordError(Display*, XErrorEvent* e) {
  gErrors.events.push_back(*e);
  return 0;
}

class Glx : public ::testing::Test {
 protected:
  void SetUp() override {
    dpy = XOpenDisplay(nullptr);
    ASSERT_NE(dpy, nullptr) << "no X display (run under tests/glx/with_xvfb.sh)";
    XSetErrorHandler(recordError);
    gErrors.events.clear();
    ASSERT_TRUE(glXQueryExtension(dpy, &errorBase, &eventBase));
  }
  void TearDown() override {
    glXMakeCurrent(dpy, None, nullptr);
    for (Window w : windows) XDestroyWindow(dpy, w);
    XCloseDisplay(dpy);
  }

  // The last X error's code (0: none), clearing the log.
  int lastError() {
    XSync(dpy, False);
    const int code = gErrors.events.empty() ? 0 : gErrors.events.back().error_code;
    gErrors.events.clear();
    return code;
  }

  XVisualInfo* chooseDoubleBuffered() {
    int attribs[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 1, GLX_DEPTH_SIZE, 1, None};
    return glXChooseVisual(dpy, DefaultScreen(dpy), attribs);
  }

  Window makeWindow(XVisualInfo* vi, int w, int h) {
    XSetWindowAttributes a{};
    a.colormap = XCreateColormap(dpy, RootWindow(dpy, vi->screen), vi->visual, AllocNone);
    a.background_pixel = 0;
    a.border_pixel = 0;
    // Side by side: an obscured window's pixels are not kept by the server.
    const int x = 150 * static_cast<int>(windows.size());
    Window win = XCreateWindow(dpy, RootWindow(dpy, vi->screen), x, 0, static_cast<unsigned>(w),
                               static_cast<unsigned>(h), 0, vi->depth, InputOutput, vi->visual,
                               CWColormap | CWBackPixel | CWBorderPixel, &a);
    XMapWindow(dpy, win);
    XSync(dpy, False);
    windows.push_back(win);
    return win;
  }

  // The first config glXChooseFBConfig gives for `want` (null: none).
  GLXFBConfig firstConfig(const int* want) {
    int n = 0;
    GLXFBConfig* configs = glXChooseFBConfig(dpy, DefaultScreen(dpy), want, &n);
    GLXFBConfig config = configs && n > 0 ? configs[0] : nullptr;
    if (configs) XFree(configs);
    return config;
  }

  // A mapped double-buffered window with a new context current on it, swap
  // interval 0; endWindow() releases and destroys the context.
  struct WindowContext {
    XVisualInfo* vi = nullptr;
    Window win = 0;
    GLXContext ctx = nullptr;
  };
  WindowContext startWindow(int w, int h) {
    WindowContext c;
    c.vi = chooseDoubleBuffered();
    if (!c.vi) return c;
    c.win = makeWindow(c.vi, w, h);
    c.ctx = glXCreateContext(dpy, c.vi, nullptr, True);
    if (c.ctx && glXMakeCurrent(dpy, c.win, c.ctx)) glXSwapIntervalEXT(dpy, c.win, 0);
    return c;
  }
  void endWindow(const WindowContext& c) {
    glXMakeCurrent(dpy, None, nullptr);
    if (c.ctx) glXDestroyContext(dpy, c.ctx);
    if (c.vi) XFree(c.vi);
  }

  // The pixel the X server has at (x, y) from the top of the window, as 0xRRGGBB.
  unsigned long windowPixel(Window win, int x, int y) {
    XSync(dpy, False);
    XImage* img = XGetImage(dpy, win, x, y, 1, 1, AllPlanes, ZPixmap);
    if (!img) return 0xdeadbeef;
    const unsigned long p = XGetPixel(img, 0, 0) & 0xffffff;
    XDestroyImage(img);
    return p;
  }

  // The colour glReadPixels gives at (x, y) of `buffer` (GL_FRONT, GL_BACK), as 0xRRGGBB.
  static unsigned long readPixel(GLenum buffer, int x, int y) {
    glReadBuffer(buffer);
    GLubyte px[4] = {};
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    return (static_cast<unsigned long>(px[0]) << 16) | (static_cast<unsigned long>(px[1]) << 8) |
           px[2];
  }

  Display* dpy = nullptr;
  int errorBase = 0, eventBase = 0;
  std::vector<Window> windows;
};

TEST_F(Glx, VersionStringsAndExtensions) {
  int major = 0, minor = 0;
  ASSERT_TRUE(glXQueryVersion(dpy, &major, &minor));
  EXPECT_EQ(major, 1);
  EXPECT_EQ(minor, 4);
  const std::string ext = glXQueryExtensionsString(dpy, DefaultScreen(dpy));
  for (const char* e : {"GLX_ARB_create_context", "GLX_ARB_get_proc_address",
                        "GLX_EXT_swap_control", "GLX_MESA_swap_control"})
    EXPECT_NE(ext.find(e), std::string::npos) << e;
  EXPECT_STREQ(glXGetClientString(dpy, GLX_VENDOR), "softgl");
  EXPECT_STREQ(glXQueryServerString(dpy, DefaultScreen(dpy), GLX_VERSION), "1.4");
  EXPECT_EQ(glXGetClientString(dpy, 0x7777), nullptr);
  EXPECT_EQ(glXQueryExtensionsString(dpy, 99), nullptr);
  // A null display is refused, not dereferenced.
  EXPECT_FALSE(glXQueryExtension(nullptr, nullptr, nullptr));
  EXPECT_FALSE(glXQueryVersion(nullptr, &major, &minor));
  EXPECT_EQ(glXChooseVisual(nullptr, 0, nullptr), nullptr);
  EXPECT_FALSE(glXMakeCurrent(nullptr, None, nullptr));
}

TEST_F(Glx, ProcAddressesAreTheExportedFunctions) {
  EXPECT_EQ(reinterpret_cast<void*>(glXGetProcAddress(reinterpret_cast<const GLubyte*>("glBegin"))),
            reinterpret_cast<void*>(&glBegin));
  EXPECT_EQ(reinterpret_cast<void*>(
                glXGetProcAddressARB(reinterpret_cast<const GLubyte*>("glXSwapBuffers"))),
            reinterpret_cast<void*>(&glXSwapBuffers));
  EXPECT_NE(glXGetProcAddressARB(reinterpret_cast<const GLubyte*>("glXCreateContextAttribsARB")),
            nullptr);
  EXPECT_EQ(glXGetProcAddress(reinterpret_cast<const GLubyte*>("glNoSuchFunction")), nullptr);
  EXPECT_EQ(glXGetProcAddress(reinterpret_cast<const GLubyte*>("malloc")), nullptr);
  EXPECT_EQ(glXGetProcAddress(nullptr), nullptr);
}

TEST_F(Glx, ConfigsFollowTheVisuals) {
  int n = 0;
  GLXFBConfig* configs = glXGetFBConfigs(dpy, DefaultScreen(dpy), &n);
  ASSERT_GT(n, 0);
  for (int i = 0; i < n; ++i) {
    int visualId = 0, type = 0, red = 0, render = 0;
    ASSERT_EQ(glXGetFBConfigAttrib(dpy, configs[i], GLX_VISUAL_ID, &visualId), Success);
    EXPECT_EQ(glXGetFBConfigAttrib(dpy, configs[i], GLX_X_VISUAL_TYPE, &type), Success);
    EXPECT_EQ(type, GLX_TRUE_COLOR);
    glXGetFBConfigAttrib(dpy, configs[i], GLX_RED_SIZE, &red);
    EXPECT_EQ(red, 8);
    glXGetFBConfigAttrib(dpy, configs[i], GLX_RENDER_TYPE, &render);
    EXPECT_EQ(render, GLX_RGBA_BIT);
    XVisualInfo* vi = glXGetVisualFromFBConfig(dpy, configs[i]);
    ASSERT_NE(vi, nullptr);
    EXPECT_EQ(static_cast<int>(vi->visualid), visualId);
    EXPECT_EQ(vi->c_class, TrueColor);
    XFree(vi);
  }
  int value = 0;
  EXPECT_EQ(glXGetFBConfigAttrib(dpy, configs[0], 0x7777, &value), GLX_BAD_ATTRIBUTE);
  XFree(configs);

  // Choosing: double-buffered with depth and stencil, sorted per GLX table 3.4.
  const int want[] = {GLX_DOUBLEBUFFER, True, GLX_DEPTH_SIZE, 16, GLX_STENCIL_SIZE, 8, None};
  GLXFBConfig* chosen = glXChooseFBConfig(dpy, DefaultScreen(dpy), want, &n);
  ASSERT_GT(n, 0);
  int depth = 0, stencil = 0, dbl = 0;
  glXGetFBConfigAttrib(dpy, chosen[0], GLX_DEPTH_SIZE, &depth);
  glXGetFBConfigAttrib(dpy, chosen[0], GLX_STENCIL_SIZE, &stencil);
  glXGetFBConfigAttrib(dpy, chosen[0], GLX_DOUBLEBUFFER, &dbl);
  EXPECT_EQ(depth, 24);  // larger depth sorts first
  EXPECT_EQ(stencil, 8);
  EXPECT_TRUE(dbl);
  XFree(chosen);
  const int impossible[] = {GLX_AUX_BUFFERS, 4, None};
  EXPECT_EQ(glXChooseFBConfig(dpy, DefaultScreen(dpy), impossible, &n), nullptr);
  EXPECT_EQ(n, 0);

  XVisualInfo* vi = chooseDoubleBuffered();
  ASSERT_NE(vi, nullptr);
  EXPECT_EQ(glXGetConfig(dpy, vi, GLX_DOUBLEBUFFER, &value), Success);
  EXPECT_TRUE(value);
  EXPECT_EQ(glXGetConfig(dpy, vi, GLX_DEPTH_SIZE, &value), Success);
  EXPECT_EQ(value, 24);
  EXPECT_EQ(glXGetConfig(dpy, vi, 0x7777, &value), GLX_BAD_ATTRIBUTE);
  XFree(vi);
  int colourIndex[] = {GLX_DOUBLEBUFFER, None};  // no GLX_RGBA: colour index, not offered
  EXPECT_EQ(glXChooseVisual(dpy, DefaultScreen(dpy), colourIndex), nullptr);
}

TEST_F(Glx, DrawSwapAndSee) {
  XVisualInfo* vi = chooseDoubleBuffered();
  ASSERT_NE(vi, nullptr);
  Window win = makeWindow(vi, 64, 48);
  GLXContext ctx = glXCreateContext(dpy, vi, nullptr, True);
  ASSERT_NE(ctx, nullptr);
  EXPECT_TRUE(glXIsDirect(dpy, ctx));
  ASSERT_TRUE(glXMakeCurrent(dpy, win, ctx));
  EXPECT_EQ(glXGetCurrentContext(), ctx);
  EXPECT_EQ(glXGetCurrentDrawable(), win);
  EXPECT_EQ(glXGetCurrentDisplay(), dpy);
  EXPECT_STREQ(reinterpret_cast<const char*>(glGetString(GL_VENDOR)), "softgl");
  GLint viewport[4] = {};
  glGetIntegerv(GL_VIEWPORT, viewport);
  EXPECT_EQ(viewport[2], 64);
  EXPECT_EQ(viewport[3], 48);
  GLint bits = 0;
  // The chosen visual's buffers: the largest depth, the smallest stencil (none was asked).
  glGetIntegerv(GL_DEPTH_BITS, &bits);
  EXPECT_EQ(bits, 24);
  glGetIntegerv(GL_STENCIL_BITS, &bits);
  EXPECT_EQ(bits, 0);
  glGetIntegerv(GL_DOUBLEBUFFER, &bits);
  EXPECT_EQ(bits, GL_TRUE);
  glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  // Lower half green (GL's y is up: rows 0..23 are the window's bottom).
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, 64, 24);
  glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  glXSwapIntervalEXT(dpy, win, 0);
  glXSwapBuffers(dpy, win);
  EXPECT_EQ(windowPixel(win, 10, 5), 0xff0000u);
  EXPECT_EQ(windowPixel(win, 10, 40), 0x00ff00u);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(lastError(), 0);
  unsigned interval = 7;
  glXQueryDrawable(dpy, win, GLX_SWAP_INTERVAL_EXT, &interval);
  EXPECT_EQ(interval, 0u);
  glXMakeCurrent(dpy, None, nullptr);
  EXPECT_EQ(glXGetCurrentContext(), nullptr);
  glXDestroyContext(dpy, ctx);
  XFree(vi);
}

TEST_F(Glx, ResizeIsFollowed) {
  const WindowContext c = startWindow(40, 30);
  ASSERT_EQ(glXGetCurrentContext(), c.ctx);
  const Window win = c.win;
  XResizeWindow(dpy, win, 120, 90);
  XSync(dpy, False);
  glXSwapBuffers(dpy, win);  // picks up the new size for the next frame
  unsigned w = 0, h = 0;
  glXQueryDrawable(dpy, win, GLX_WIDTH, &w);
  glXQueryDrawable(dpy, win, GLX_HEIGHT, &h);
  EXPECT_EQ(w, 120u);
  EXPECT_EQ(h, 90u);
  glViewport(0, 0, 120, 90);
  glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glXSwapBuffers(dpy, win);
  EXPECT_EQ(windowPixel(win, 119, 89), 0x0000ffu);  // the new corner is drawn
  endWindow(c);
}

TEST_F(Glx, TwoWindowsTwoContextsSharedLists) {
  XVisualInfo* vi = chooseDoubleBuffered();
  ASSERT_NE(vi, nullptr);
  Window a = makeWindow(vi, 32, 32), b = makeWindow(vi, 32, 32);
  GLXContext ca = glXCreateContext(dpy, vi, nullptr, True);
  GLXContext cb = glXCreateContext(dpy, vi, ca, True);  // shares ca's display lists
  ASSERT_NE(cb, nullptr);
  ASSERT_TRUE(glXMakeCurrent(dpy, a, ca));
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glClear(GL_COLOR_BUFFER_BIT);
  glEndList();
  glClearColor(1.0f, 1.0f, 0.0f, 1.0f);
  glCallList(list);
  glXSwapIntervalEXT(dpy, a, 0);
  glXSwapBuffers(dpy, a);
  ASSERT_TRUE(glXMakeCurrent(dpy, b, cb));
  EXPECT_TRUE(glIsList(list));
  glClearColor(0.0f, 1.0f, 1.0f, 1.0f);
  glCallList(list);
  glXSwapIntervalEXT(dpy, b, 0);
  glXSwapBuffers(dpy, b);
  EXPECT_EQ(windowPixel(a, 16, 16), 0xffff00u);
  EXPECT_EQ(windowPixel(b, 16, 16), 0x00ffffu);
  // glXCopyContext: GL_COLOR_BUFFER_BIT carries the clear colour.
  glXMakeCurrent(dpy, None, nullptr);
  glXCopyContext(dpy, ca, cb, GL_COLOR_BUFFER_BIT);
  EXPECT_EQ(lastError(), 0);
  ASSERT_TRUE(glXMakeCurrent(dpy, b, cb));
  GLfloat clear[4] = {};
  glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
  EXPECT_EQ(clear[0], 1.0f);
  EXPECT_EQ(clear[2], 0.0f);
  // Copying into a current context is BadAccess.
  glXCopyContext(dpy, ca, cb, GL_ALL_ATTRIB_BITS);
  EXPECT_EQ(lastError(), BadAccess);
  glXMakeCurrent(dpy, None, nullptr);
  glXDestroyContext(dpy, cb);
  glXDestroyContext(dpy, ca);
  XFree(vi);
}

// A double-buffered window has its own back buffer: drawing into it leaves
// the window as it is until glXSwapBuffers; GL_FRONT draws into the window's
// buffer and shows on glFlush; GL_FRONT_AND_BACK blends into each buffer
// with its own destination.
TEST_F(Glx, BackBufferShowsOnlyAtSwap) {
  const WindowContext c = startWindow(32, 32);
  ASSERT_EQ(glXGetCurrentContext(), c.ctx);
  const Window win = c.win;
  GLint drawBuffer = 0;
  glGetIntegerv(GL_DRAW_BUFFER, &drawBuffer);
  EXPECT_EQ(drawBuffer, GL_BACK);
  glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glXSwapBuffers(dpy, win);
  EXPECT_EQ(windowPixel(win, 8, 8), 0xff0000u);

  glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  EXPECT_EQ(windowPixel(win, 8, 8), 0xff0000u);  // the back buffer is not shown
  EXPECT_EQ(readPixel(GL_FRONT, 8, 8), 0xff0000u);
  EXPECT_EQ(readPixel(GL_BACK, 8, 8), 0x0000ffu);
  glXSwapBuffers(dpy, win);
  EXPECT_EQ(windowPixel(win, 8, 8), 0x0000ffu);
  EXPECT_EQ(readPixel(GL_FRONT, 8, 8), 0x0000ffu);
  EXPECT_EQ(readPixel(GL_BACK, 8, 8), 0x0000ffu);  // ours keeps the back after a swap

  glDrawBuffer(GL_FRONT);
  glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glFlush();
  EXPECT_EQ(windowPixel(win, 8, 8), 0x00ff00u);
  EXPECT_EQ(readPixel(GL_BACK, 8, 8), 0x0000ffu);

  // Front green, back blue; add red 0.5 to both (GL_ONE, GL_ONE).
  glDrawBuffer(GL_FRONT_AND_BACK);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  glColor3f(0.5f, 0.0f, 0.0f);
  glRectf(-1.0f, -1.0f, 1.0f, 1.0f);
  glDisable(GL_BLEND);
  glFlush();
  EXPECT_EQ(readPixel(GL_FRONT, 8, 8), 0x80ff00u);
  EXPECT_EQ(readPixel(GL_BACK, 8, 8), 0x8000ffu);
  EXPECT_EQ(windowPixel(win, 8, 8), 0x80ff00u);
  glXSwapBuffers(dpy, win);
  EXPECT_EQ(windowPixel(win, 8, 8), 0x8000ffu);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(lastError(), 0);
  endWindow(c);
}

// GLX 1.4 §3.3.10: a pbuffer's swap makes its back buffer the front one; a
// pixmap's swap does nothing.
TEST_F(Glx, PbufferSwapsPixmapDoesNot) {
  const int want[] = {GLX_DRAWABLE_TYPE, GLX_PBUFFER_BIT | GLX_PIXMAP_BIT, GLX_DOUBLEBUFFER, True,
                      None};
  GLXFBConfig config = firstConfig(want);
  ASSERT_NE(config, nullptr);
  GLXContext ctx = glXCreateNewContext(dpy, config, GLX_RGBA_TYPE, nullptr, True);
  ASSERT_NE(ctx, nullptr);
  const int pbAttribs[] = {GLX_PBUFFER_WIDTH, 8, GLX_PBUFFER_HEIGHT, 8, None};
  GLXPbuffer pb = glXCreatePbuffer(dpy, config, pbAttribs);
  ASSERT_TRUE(glXMakeContextCurrent(dpy, pb, pb, ctx));
  glClearColor(0.0f, 1.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  EXPECT_EQ(readPixel(GL_FRONT, 1, 1), 0x000000u);
  glXSwapBuffers(dpy, pb);
  EXPECT_EQ(readPixel(GL_FRONT, 1, 1), 0x00ffffu);

  XVisualInfo* vi = glXGetVisualFromFBConfig(dpy, config);
  ASSERT_NE(vi, nullptr);
  Pixmap pixmap =
      XCreatePixmap(dpy, RootWindow(dpy, vi->screen), 8, 8, static_cast<unsigned>(vi->depth));
  GLXPixmap gp = glXCreatePixmap(dpy, config, pixmap, nullptr);
  ASSERT_TRUE(glXMakeCurrent(dpy, gp, ctx));
  glClearColor(1.0f, 1.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glXSwapBuffers(dpy, gp);
  EXPECT_EQ(readPixel(GL_FRONT, 1, 1), 0x000000u);
  EXPECT_EQ(readPixel(GL_BACK, 1, 1), 0xffff00u);
  glXMakeCurrent(dpy, None, nullptr);
  glXDestroyPixmap(dpy, gp);
  XFreePixmap(dpy, pixmap);
  glXDestroyPbuffer(dpy, pb);
  glXDestroyContext(dpy, ctx);
  XFree(vi);
  EXPECT_EQ(lastError(), 0);
}

// glXUseXFont: one list per glyph, each a glBitmap that moves the raster
// position by the glyph's width, a blank glyph (space) too (GL 1.5 §3.7).
TEST_F(Glx, UseXFontListsAdvanceByTheGlyphWidths) {
  const WindowContext c = startWindow(64, 32);
  ASSERT_EQ(glXGetCurrentContext(), c.ctx);
  XFontStruct* font = XLoadQueryFont(dpy, "fixed");
  ASSERT_NE(font, nullptr);
  const GLuint base = glGenLists(128);
  glXUseXFont(font->fid, 0, 128, static_cast<int>(base));
  EXPECT_EQ(lastError(), 0);
  EXPECT_TRUE(glIsList(base + 'A'));
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, 64, 0, 32, -1, 1);
  glRasterPos2i(2, 10);
  const char text[] = "A A";
  glListBase(base);
  glCallLists(3, GL_UNSIGNED_BYTE, text);
  GLfloat pos[4] = {};
  glGetFloatv(GL_CURRENT_RASTER_POSITION, pos);
  int advance = 0;  // the widths of 'A', ' ', 'A'
  for (const char glyph : {'A', ' ', 'A'})
    advance += font->per_char ? font->per_char[glyph - font->min_char_or_byte2].width
                              : font->max_bounds.width;
  EXPECT_GT(advance, 0);
  EXPECT_EQ(pos[0], 2.0f + static_cast<float>(advance));
  EXPECT_EQ(pos[1], 10.0f);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  // Not while a list is being compiled (GLX 1.4 §3.3.8: GLXBadContextState).
  glNewList(base + 200, GL_COMPILE);
  glXUseXFont(font->fid, 0, 1, static_cast<int>(base));
  glEndList();
  EXPECT_EQ(lastError(), errorBase + GLXBadContextState);
  XFreeFont(dpy, font);
  endWindow(c);
}

// GLX 1.4 §3.3.7: contexts created with a share list share texture objects
// (and display lists); a context made current again sees what the other one
// did to a shared object. A context without the share list has its own names.
TEST_F(Glx, ShareListsShareTextureObjects) {
  XVisualInfo* vi = chooseDoubleBuffered();
  ASSERT_NE(vi, nullptr);
  Window a = makeWindow(vi, 16, 16), b = makeWindow(vi, 16, 16);
  GLXContext ca = glXCreateContext(dpy, vi, nullptr, True);
  GLXContext cb = glXCreateContext(dpy, vi, ca, True);
  GLXContext other = glXCreateContext(dpy, vi, nullptr, True);
  ASSERT_NE(cb, nullptr);
  auto texel = [](GLubyte red, GLubyte green, GLubyte blue) {
    const GLubyte rgba[4] = {red, green, blue, 255};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  };
  auto drawTextured = [] {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    glTexCoord2f(0.5f, 0.5f);
    glVertex2f(-1, -1);
    glVertex2f(1, -1);
    glVertex2f(1, 1);
    glVertex2f(-1, 1);
    glEnd();
  };
  ASSERT_TRUE(glXMakeCurrent(dpy, a, ca));
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  texel(255, 0, 0);
  drawTextured();
  EXPECT_EQ(readPixel(GL_BACK, 4, 4), 0xff0000u);

  ASSERT_TRUE(glXMakeCurrent(dpy, b, cb));
  EXPECT_TRUE(glIsTexture(tex));
  glBindTexture(GL_TEXTURE_2D, tex);
  drawTextured();
  EXPECT_EQ(readPixel(GL_BACK, 4, 4), 0xff0000u);
  texel(0, 255, 0);  // cb redefines the shared image

  ASSERT_TRUE(glXMakeCurrent(dpy, a, ca));
  drawTextured();  // ca still has it bound
  EXPECT_EQ(readPixel(GL_BACK, 4, 4), 0x00ff00u);
  glDeleteTextures(1, &tex);
  EXPECT_FALSE(glIsTexture(tex));

  ASSERT_TRUE(glXMakeCurrent(dpy, b, cb));
  EXPECT_FALSE(glIsTexture(tex));  // the name is gone for every sharer
  drawTextured();                  // cb's binding keeps the object until unbound
  EXPECT_EQ(readPixel(GL_BACK, 4, 4), 0x00ff00u);

  ASSERT_TRUE(glXMakeCurrent(dpy, b, other));
  GLuint mine = 0;
  glGenTextures(1, &mine);
  glBindTexture(GL_TEXTURE_2D, mine);
  ASSERT_TRUE(glXMakeCurrent(dpy, a, ca));
  EXPECT_FALSE(glIsTexture(mine));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  glXMakeCurrent(dpy, None, nullptr);
  for (GLXContext c : {ca, cb, other}) glXDestroyContext(dpy, c);
  XFree(vi);
}

// glXMakeContextCurrent with a read drawable: glReadPixels, glCopyPixels
// and glCopyTexImage read it, drawing goes to the draw drawable, and glAccum
// is not allowed while they differ (GLX 1.4 §3.3.7).
TEST_F(Glx, ReadDrawableIsWherePixelsComeFrom) {
  int attribs[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 1, GLX_ACCUM_RED_SIZE, 1, None};
  XVisualInfo* vi = glXChooseVisual(dpy, DefaultScreen(dpy), attribs);
  ASSERT_NE(vi, nullptr);
  Window draw = makeWindow(vi, 16, 16), read = makeWindow(vi, 16, 16);
  GLXContext ctx = glXCreateContext(dpy, vi, nullptr, True);
  ASSERT_TRUE(glXMakeCurrent(dpy, read, ctx));
  glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);

  ASSERT_TRUE(glXMakeContextCurrent(dpy, draw, read, ctx));
  EXPECT_EQ(lastError(), 0);
  EXPECT_EQ(glXGetCurrentDrawable(), draw);
  EXPECT_EQ(glXGetCurrentReadDrawable(), read);
  glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);                    // into draw
  EXPECT_EQ(readPixel(GL_BACK, 3, 3), 0x0000ffu);  // from read
  glRasterPos2f(-1.0f, -1.0f);
  glCopyPixels(0, 0, 8, 16, GL_COLOR);  // read's left half onto draw's
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 4, 0);
  GLubyte texels[4 * 4 * 4] = {};
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  EXPECT_EQ(texels[0], 0);
  EXPECT_EQ(texels[2], 255);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  glAccum(GL_LOAD, 1.0f);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));

  ASSERT_TRUE(glXMakeCurrent(dpy, draw, ctx));
  EXPECT_EQ(readPixel(GL_BACK, 3, 3), 0x0000ffu);   // copied
  EXPECT_EQ(readPixel(GL_BACK, 12, 3), 0xff0000u);  // cleared
  glAccum(GL_LOAD, 1.0f);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  glXMakeCurrent(dpy, None, nullptr);
  glXDestroyContext(dpy, ctx);
  XFree(vi);
}

TEST_F(Glx, SingleBufferedShowsOnFlush) {
  int attribs[] = {GLX_RGBA, GLX_RED_SIZE, 1, None};
  XVisualInfo* vi = glXChooseVisual(dpy, DefaultScreen(dpy), attribs);
  ASSERT_NE(vi, nullptr);
  int dbl = 1;
  glXGetConfig(dpy, vi, GLX_DOUBLEBUFFER, &dbl);
  EXPECT_FALSE(dbl);
  Window win = makeWindow(vi, 16, 16);
  GLXContext ctx = glXCreateContext(dpy, vi, nullptr, True);
  ASSERT_TRUE(glXMakeCurrent(dpy, win, ctx));
  glClearColor(1.0f, 0.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glFlush();
  EXPECT_EQ(windowPixel(win, 3, 3), 0xff00ffu);
  glXMakeCurrent(dpy, None, nullptr);
  glXDestroyContext(dpy, ctx);
  XFree(vi);
}

TEST_F(Glx, GlxWindowPbufferAndPixmap) {
  const int want[] = {GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT | GLX_PBUFFER_BIT | GLX_PIXMAP_BIT,
                      GLX_DOUBLEBUFFER, False, None};
  GLXFBConfig config = firstConfig(want);
  ASSERT_NE(config, nullptr);
  GLXContext ctx = glXCreateNewContext(dpy, config, GLX_RGBA_TYPE, nullptr, True);
  ASSERT_NE(ctx, nullptr);
  int value = 0;
  EXPECT_EQ(glXQueryContext(dpy, ctx, GLX_RENDER_TYPE, &value), Success);
  EXPECT_EQ(value, GLX_RGBA_TYPE);

  const int pbAttribs[] = {GLX_PBUFFER_WIDTH, 20, GLX_PBUFFER_HEIGHT, 10, None};
  GLXPbuffer pb = glXCreatePbuffer(dpy, config, pbAttribs);
  ASSERT_NE(pb, static_cast<GLXPbuffer>(None));
  ASSERT_TRUE(glXMakeContextCurrent(dpy, pb, pb, ctx));
  EXPECT_EQ(glXGetCurrentReadDrawable(), pb);
  glClearColor(0.0f, 0.5f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  GLubyte px[4] = {};
  glReadPixels(19, 9, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  EXPECT_EQ(px[0], 0);
  EXPECT_EQ(px[1], 128);
  EXPECT_EQ(px[2], 255);
  unsigned w = 0;
  glXQueryDrawable(dpy, pb, GLX_WIDTH, &w);
  EXPECT_EQ(w, 20u);
  // Destroyed while current: it stays until released.
  glXDestroyPbuffer(dpy, pb);
  EXPECT_EQ(lastError(), 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glXMakeContextCurrent(dpy, None, None, nullptr);
  glXQueryDrawable(dpy, pb, GLX_WIDTH, &w);
  EXPECT_EQ(lastError(), errorBase + GLXBadDrawable);

  XVisualInfo* vi = glXGetVisualFromFBConfig(dpy, config);
  Pixmap pixmap =
      XCreatePixmap(dpy, RootWindow(dpy, vi->screen), 8, 8, static_cast<unsigned>(vi->depth));
  GLXPixmap gp = glXCreatePixmap(dpy, config, pixmap, nullptr);
  ASSERT_NE(gp, static_cast<GLXPixmap>(None));
  ASSERT_TRUE(glXMakeCurrent(dpy, gp, ctx));
  glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();  // a pixmap is single-buffered: glFinish puts the image
  XImage* img = XGetImage(dpy, pixmap, 4, 4, 1, 1, AllPlanes, ZPixmap);
  ASSERT_NE(img, nullptr);
  EXPECT_EQ(XGetPixel(img, 0, 0) & 0xffffff, 0xffffffu);
  XDestroyImage(img);
  glXMakeCurrent(dpy, None, nullptr);
  glXDestroyPixmap(dpy, gp);
  XFreePixmap(dpy, pixmap);
  glXDestroyContext(dpy, ctx);
  XFree(vi);
  EXPECT_EQ(lastError(), 0);
}

TEST_F(Glx, CreateContextAttribs) {
  int n = 0;
  GLXFBConfig* configs = glXGetFBConfigs(dpy, DefaultScreen(dpy), &n);
  ASSERT_GT(n, 0);
  const int compat11[] = {GLX_CONTEXT_MAJOR_VERSION_ARB,
                          1,
                          GLX_CONTEXT_MINOR_VERSION_ARB,
                          1,
                          GLX_CONTEXT_PROFILE_MASK_ARB,
                          GLX_CONTEXT_COMPATIBILITY_PROFILE_BIT_ARB,
                          None};
  GLXContext ctx = glXCreateContextAttribsARB(dpy, configs[0], nullptr, True, compat11);
  EXPECT_NE(ctx, nullptr);
  EXPECT_EQ(lastError(), 0);
  if (ctx) glXDestroyContext(dpy, ctx);
  // A version we do not implement, a version that does not exist, an
  // unknown attribute, and a bad profile mask.
  const int core33[] = {GLX_CONTEXT_MAJOR_VERSION_ARB, 3, GLX_CONTEXT_MINOR_VERSION_ARB, 3, None};
  EXPECT_EQ(glXCreateContextAttribsARB(dpy, configs[0], nullptr, True, core33), nullptr);
  EXPECT_EQ(lastError(), BadMatch);
  const int gl16[] = {GLX_CONTEXT_MAJOR_VERSION_ARB, 1, GLX_CONTEXT_MINOR_VERSION_ARB, 6, None};
  EXPECT_EQ(glXCreateContextAttribsARB(dpy, configs[0], nullptr, True, gl16), nullptr);
  EXPECT_EQ(lastError(), BadMatch);
  const int unknown[] = {0x7777, 1, None};
  EXPECT_EQ(glXCreateContextAttribsARB(dpy, configs[0], nullptr, True, unknown), nullptr);
  EXPECT_EQ(lastError(), BadValue);
  const int badProfile[] = {GLX_CONTEXT_MAJOR_VERSION_ARB,
                            3,
                            GLX_CONTEXT_MINOR_VERSION_ARB,
                            2,
                            GLX_CONTEXT_PROFILE_MASK_ARB,
                            0x10,
                            None};
  EXPECT_EQ(glXCreateContextAttribsARB(dpy, configs[0], nullptr, True, badProfile), nullptr);
  EXPECT_EQ(lastError(), errorBase + GLXBadProfileARB);
  EXPECT_EQ(
      glXCreateContextAttribsARB(dpy, reinterpret_cast<GLXFBConfig>(&n), nullptr, True, compat11),
      nullptr);
  EXPECT_EQ(lastError(), errorBase + GLXBadFBConfig);
  XFree(configs);
}

TEST_F(Glx, BadHandlesGiveXErrors) {
  XVisualInfo* vi = chooseDoubleBuffered();
  ASSERT_NE(vi, nullptr);
  Window win = makeWindow(vi, 16, 16);
  GLXContext ctx = glXCreateContext(dpy, vi, nullptr, True);
  ASSERT_NE(ctx, nullptr);
  // A context pointer we never made.
  int notAContext = 0;
  auto* bogus = reinterpret_cast<GLXContext>(&notAContext);
  EXPECT_FALSE(glXMakeCurrent(dpy, win, bogus));
  EXPECT_EQ(lastError(), errorBase + GLXBadContext);
  glXDestroyContext(dpy, bogus);
  EXPECT_EQ(lastError(), errorBase + GLXBadContext);
  EXPECT_FALSE(glXIsDirect(dpy, bogus));
  EXPECT_EQ(lastError(), errorBase + GLXBadContext);
  // A drawable that does not exist.
  EXPECT_FALSE(glXMakeCurrent(dpy, 0x3fffff0, ctx));
  EXPECT_EQ(lastError(), errorBase + GLXBadDrawable);
  glXSwapBuffers(dpy, 0x3fffff0);
  EXPECT_EQ(lastError(), errorBase + GLXBadDrawable);
  // No context with a drawable, a context with None.
  EXPECT_FALSE(glXMakeCurrent(dpy, win, nullptr));
  EXPECT_EQ(lastError(), BadMatch);
  EXPECT_FALSE(glXMakeCurrent(dpy, None, ctx));
  EXPECT_EQ(lastError(), BadMatch);
  // A null visual, a null config, a negative swap interval.
  EXPECT_EQ(glXCreateContext(dpy, nullptr, nullptr, True), nullptr);
  EXPECT_EQ(lastError(), BadValue);
  EXPECT_EQ(glXCreateNewContext(dpy, nullptr, GLX_RGBA_TYPE, nullptr, True), nullptr);
  EXPECT_EQ(lastError(), errorBase + GLXBadFBConfig);
  ASSERT_TRUE(glXMakeCurrent(dpy, win, ctx));
  glXSwapIntervalEXT(dpy, win, -1);
  EXPECT_EQ(lastError(), BadValue);
  EXPECT_EQ(glXSwapIntervalMESA(2), 0);
  EXPECT_EQ(glXGetSwapIntervalMESA(), 2);
  unsigned v = 0;
  glXQueryDrawable(dpy, win, 0x7777, &v);
  EXPECT_EQ(lastError(), BadValue);
  // A pbuffer too large, an unknown pbuffer attribute.
  int n = 0;
  GLXFBConfig* configs = glXGetFBConfigs(dpy, DefaultScreen(dpy), &n);
  const int huge[] = {GLX_PBUFFER_WIDTH, 1 << 30, GLX_PBUFFER_HEIGHT, 1 << 30, None};
  EXPECT_EQ(glXCreatePbuffer(dpy, configs[0], huge), static_cast<GLXPbuffer>(None));
  EXPECT_EQ(lastError(), BadAlloc);
  const int unknown[] = {0x7777, 1, None};
  EXPECT_EQ(glXCreatePbuffer(dpy, configs[0], unknown), static_cast<GLXPbuffer>(None));
  EXPECT_EQ(lastError(), BadValue);
  XFree(configs);
  glXDestroyWindow(dpy, win);  // a plain window is not a GLXWindow
  EXPECT_EQ(lastError(), errorBase + GLXBadWindow);
  // Destroyed while current: stays usable until released.
  glXDestroyContext(dpy, ctx);
  EXPECT_EQ(lastError(), 0);
  glClear(GL_COLOR_BUFFER_BIT);
  EXPECT_EQ(glXGetCurrentContext(), ctx);
  glXMakeCurrent(dpy, None, nullptr);
  EXPECT_FALSE(glXIsDirect(dpy, ctx));  // gone now
  EXPECT_EQ(lastError(), errorBase + GLXBadContext);
  XFree(vi);
}

}  // namespace
