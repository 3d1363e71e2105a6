// The framebuffer configurations: what each screen's TrueColor visuals can
// show, crossed with the buffer combinations the library draws into.
#include <algorithm>
#include <array>
#include <optional>

#include "platform/glx_objects.hpp"

namespace softgl::platform::glx {
namespace {

struct Combination {
  bool doubleBuffer;
  int depth, stencil, accum;
};

// The most requested combination first: on a screen with one suitable visual
// the visual's glXGetConfig answers are those of its first configuration.
constexpr std::array<Combination, 24> kCombinations = {{
    {true, 24, 8, 0}, {true, 24, 8, 16}, {false, 24, 8, 0}, {false, 24, 8, 16},
    {true, 24, 0, 0}, {true, 24, 0, 16}, {false, 24, 0, 0}, {false, 24, 0, 16},
    {true, 16, 0, 0}, {true, 16, 0, 16}, {false, 16, 0, 0}, {false, 16, 0, 16},
    {true, 16, 8, 0}, {true, 16, 8, 16}, {false, 16, 8, 0}, {false, 16, 8, 16},
    {true, 0, 0, 0},  {true, 0, 0, 16},  {false, 0, 0, 0},  {false, 0, 0, 16},
    {true, 0, 8, 0},  {true, 0, 8, 16},  {false, 0, 8, 0},  {false, 0, 8, 16},
}};

// The colour format whose memory layout is the visual's 32-bit pixel in the
// image byte order the server asks for; nullopt if we have none.
std::optional<raster::ColorFormat> formatFor(Display* dpy, const XVisualInfo& v) {
  if (v.c_class != TrueColor || (v.depth != 24 && v.depth != 32)) return std::nullopt;
  int count = 0;
  XPixmapFormatValues* formats = XListPixmapFormats(dpy, &count);
  int bpp = 0;
  for (int i = 0; i < count; ++i)
    if (formats[i].depth == v.depth) bpp = formats[i].bits_per_pixel;
  if (formats) XFree(formats);
  if (bpp != 32) return std::nullopt;
  const bool lsb = ImageByteOrder(dpy) == LSBFirst;
  if (v.red_mask == 0xff0000 && v.green_mask == 0xff00 && v.blue_mask == 0xff)
    return lsb ? raster::ColorFormat::BGRA8 : raster::ColorFormat::ARGB8;
  if (v.red_mask == 0xff && v.green_mask == 0xff00 && v.blue_mask == 0xff0000 && lsb)
    return raster::ColorFormat::RGBA8;
  return std::nullopt;
}

}  // namespace

void buildConfigs(DisplayInfo& info) {
  Display* dpy = info.dpy;
  for (int screen = 0; screen < ScreenCount(dpy); ++screen) {
    XVisualInfo templ{};
    templ.screen = screen;
    int n = 0;
    XVisualInfo* visuals = XGetVisualInfo(dpy, VisualScreenMask, &templ, &n);
    // Usable visuals per depth, the screen's default visual first.
    const VisualID defaultId = XVisualIDFromVisual(DefaultVisual(dpy, screen));
    std::vector<std::pair<const XVisualInfo*, raster::ColorFormat>> usable;
    for (int i = 0; i < n; ++i)
      if (auto f = formatFor(dpy, visuals[i])) usable.emplace_back(&visuals[i], *f);
    std::stable_sort(usable.begin(), usable.end(), [&](const auto& a, const auto& b) {
      if (a.first->depth != b.first->depth) return a.first->depth < b.first->depth;
      return (a.first->visualid == defaultId) > (b.first->visualid == defaultId);
    });
    for (int depth : {24, 32}) {
      std::vector<std::pair<const XVisualInfo*, raster::ColorFormat>> ofDepth;
      for (const auto& u : usable)
        if (u.first->depth == depth) ofDepth.push_back(u);
      if (ofDepth.empty()) continue;
      // One visual per combination while there are enough of them (a server
      // with GLX has many identical ones), so glXGetConfig is unambiguous.
      for (size_t k = 0; k < kCombinations.size(); ++k) {
        const auto& [vis, format] = ofDepth[k < ofDepth.size() ? k : 0];
        auto c = std::make_unique<__GLXFBConfigRec>();
        c->id = static_cast<int>(info.configs.size()) + 1;
        c->screen = screen;
        c->visualId = vis->visualid;
        c->visual = vis->visual;
        c->visualDepth = vis->depth;
        c->format = format;
        c->doubleBuffer = kCombinations[k].doubleBuffer;
        c->depthBits = kCombinations[k].depth;
        c->stencilBits = kCombinations[k].stencil;
        c->accumBits = kCombinations[k].accum;
        info.configs.push_back(std::move(c));
      }
    }
    if (visuals) XFree(visuals);
  }
}

const __GLXFBConfigRec* findConfig(const DisplayInfo& info, GLXFBConfig config) {
  for (const auto& c : info.configs)
    if (c.get() == config) return c.get();
  return nullptr;
}

const __GLXFBConfigRec* configForVisual(const DisplayInfo& info, VisualID id) {
  auto chosen = info.chosenForVisual.find(id);
  if (chosen != info.chosenForVisual.end()) return chosen->second;
  for (const auto& c : info.configs)
    if (c->visualId == id) return c.get();
  return nullptr;
}

bool configAttrib(const __GLXFBConfigRec& c, int attribute, int* value) {
  switch (attribute) {
    case GLX_USE_GL:
    case GLX_RGBA:
    case GLX_X_RENDERABLE:
      *value = True;
      return true;
    case GLX_BUFFER_SIZE:
      *value = 32;  // RGBA 8888: the back buffer stores alpha on every visual
      return true;
    case GLX_LEVEL:
    case GLX_STEREO:
    case GLX_AUX_BUFFERS:
    case GLX_SAMPLE_BUFFERS:
    case GLX_SAMPLES:
    case GLX_TRANSPARENT_INDEX_VALUE:
    case GLX_TRANSPARENT_RED_VALUE:
    case GLX_TRANSPARENT_GREEN_VALUE:
    case GLX_TRANSPARENT_BLUE_VALUE:
    case GLX_TRANSPARENT_ALPHA_VALUE:
      *value = 0;
      return true;
    case GLX_DOUBLEBUFFER:
      *value = c.doubleBuffer ? True : False;
      return true;
    case GLX_RED_SIZE:
    case GLX_GREEN_SIZE:
    case GLX_BLUE_SIZE:
    case GLX_ALPHA_SIZE:
      *value = 8;
      return true;
    case GLX_DEPTH_SIZE:
      *value = c.depthBits;
      return true;
    case GLX_STENCIL_SIZE:
      *value = c.stencilBits;
      return true;
    case GLX_ACCUM_RED_SIZE:
    case GLX_ACCUM_GREEN_SIZE:
    case GLX_ACCUM_BLUE_SIZE:
    case GLX_ACCUM_ALPHA_SIZE:
      *value = c.accumBits;
      return true;
    case GLX_CONFIG_CAVEAT:
    case GLX_TRANSPARENT_TYPE:
      *value = GLX_NONE;
      return true;
    case GLX_X_VISUAL_TYPE:
      *value = GLX_TRUE_COLOR;
      return true;
    case GLX_VISUAL_ID:
      *value = static_cast<int>(c.visualId);
      return true;
    case GLX_SCREEN:
      *value = c.screen;
      return true;
    case GLX_DRAWABLE_TYPE:
      *value = GLX_WINDOW_BIT | GLX_PIXMAP_BIT | GLX_PBUFFER_BIT;
      return true;
    case GLX_RENDER_TYPE:
      *value = GLX_RGBA_BIT;
      return true;
    case GLX_FBCONFIG_ID:
      *value = c.id;
      return true;
    case GLX_MAX_PBUFFER_WIDTH:
    case GLX_MAX_PBUFFER_HEIGHT:
      *value = 16384;
      return true;
    case GLX_MAX_PBUFFER_PIXELS:
      *value = 16384 * 16384;
      return true;
    default:
      return false;
  }
}

XVisualInfo* visualInfoFor(Display* dpy, const __GLXFBConfigRec& c) {
  XVisualInfo templ{};
  templ.visualid = c.visualId;
  templ.screen = c.screen;
  int n = 0;
  return XGetVisualInfo(dpy, VisualIDMask | VisualScreenMask, &templ, &n);
}

}  // namespace softgl::platform::glx
