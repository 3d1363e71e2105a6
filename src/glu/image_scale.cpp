// gluScaleImage's filter: each output pixel averages the input area under
// it, weighted by coverage (a box filter), in float as libGLU computes it;
// an exact halving averages 2x2 blocks with rounding.
#include <cmath>

#include "glu/image_store.hpp"

namespace softgl::glu {

namespace {

void halve(int comps, GLint w, GLint h, const uint16_t* in, uint16_t* out) {
  const GLint nw = w / 2, nh = h / 2;
  const std::size_t row = static_cast<std::size_t>(w) * static_cast<std::size_t>(comps);
  for (GLint y = 0; y < nh; ++y) {
    const uint16_t* t = in + static_cast<std::size_t>(2 * y) * row;
    for (GLint x = 0; x < nw; ++x, t += comps) {
      for (int k = 0; k < comps; ++k, ++t)
        *out++ = static_cast<uint16_t>(
            (uint32_t{t[0]} + t[comps] + t[row] + t[row + std::size_t(comps)] + 2) / 4);
    }
  }
}

// The input interval [low, high) of one output pixel along one axis.
void coverage(float center, float half, bool shrinking, float& low, float& high) {
  if (shrinking) {
    low = center - half;
    high = center + half;
  } else {
    low = static_cast<float>(double{center} - 0.5);
    high = static_cast<float>(double{center} + 0.5);
  }
}

}  // namespace

void scaleImage3D(int comps, GLint win, GLint hin, GLint din, const uint16_t* in, GLint wout,
                  GLint hout, GLint dout, uint16_t* out) {
  const float convz = static_cast<float>(din) / static_cast<float>(dout);
  const float convy = static_cast<float>(hin) / static_cast<float>(hout);
  const float convx = static_cast<float>(win) / static_cast<float>(wout);
  const float halfx = convx / 2, halfy = convy / 2, halfz = convz / 2;
  const auto at = [](GLint x, GLint y, GLint z, GLint w, GLint h) {
    return (static_cast<std::size_t>(z) * static_cast<std::size_t>(h) +
            static_cast<std::size_t>(y)) *
               static_cast<std::size_t>(w) +
           static_cast<std::size_t>(x);
  };
  for (GLint d = 0; d < dout; ++d) {
    float lowz, highz;
    coverage(static_cast<float>(double{convz} * (d + 0.5)), halfz, din > dout, lowz, highz);
    for (GLint i = 0; i < hout; ++i) {
      float lowy, highy;
      coverage(static_cast<float>(double{convy} * (i + 0.5)), halfy, hin > hout, lowy, highy);
      for (GLint j = 0; j < wout; ++j) {
        float lowx, highx;
        coverage(static_cast<float>(double{convx} * (j + 0.5)), halfx, win > wout, lowx, highx);
        float totals[4] = {0, 0, 0, 0};
        float volume = 0;
        // Walk the cells the box overlaps; coordinates outside the image wrap.
        float z = lowz;
        auto zint = static_cast<GLint>(std::floor(z));
        while (z < highz) {
          const GLint zi = ((zint % din) + din) % din;
          const float zpct = highz < float(zint + 1) ? highz - z : float(zint + 1) - z;
          float y = lowy;
          auto yint = static_cast<GLint>(std::floor(y));
          while (y < highy) {
            const GLint yi = ((yint % hin) + hin) % hin;
            const float ypct = highy < float(yint + 1) ? highy - y : float(yint + 1) - y;
            float x = lowx;
            auto xint = static_cast<GLint>(std::floor(x));
            while (x < highx) {
              const GLint xi = ((xint % win) + win) % win;
              const float xpct = highx < float(xint + 1) ? highx - x : float(xint + 1) - x;
              const float pct = xpct * ypct * zpct;
              volume += pct;
              const uint16_t* p = in + at(xi, yi, zi, win, hin) * static_cast<std::size_t>(comps);
              for (int k = 0; k < comps; ++k) totals[k] += static_cast<float>(p[k]) * pct;
              x = static_cast<float>(++xint);
            }
            y = static_cast<float>(++yint);
          }
          z = static_cast<float>(++zint);
        }
        uint16_t* o = out + at(j, i, d, wout, hout) * static_cast<std::size_t>(comps);
        for (int k = 0; k < comps; ++k)
          o[k] = static_cast<uint16_t>((double(totals[k]) + 0.5) / double(volume));
      }
    }
  }
}

void scaleImage(int comps, GLint win, GLint hin, const uint16_t* in, GLint wout, GLint hout,
                uint16_t* out) {
  if (win == wout * 2 && hin == hout * 2) return halve(comps, win, hin, in, out);
  scaleImage3D(comps, win, hin, 1, in, wout, hout, 1, out);
}

}  // namespace softgl::glu
