#include "raster/polygon_coverage.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace softgl::raster {

bool TriangleSquareCoverage::setup(const std::array<double, 3>& x, const std::array<double, 3>& y) {
  const double area2 = (x[1] - x[0]) * (y[2] - y[0]) - (y[1] - y[0]) * (x[2] - x[0]);
  if (!(std::fabs(area2) > 0) || !std::isfinite(area2)) return false;
  x_ = x;
  y_ = y;
  const double sign = area2 > 0 ? 1.0 : -1.0;  // inside is to the left of counter-clockwise edges
  for (int i = 0; i < 3; ++i) {
    const auto u = static_cast<std::size_t>(i), v = static_cast<std::size_t>((i + 1) % 3);
    const double dx = x[v] - x[u], dy = y[v] - y[u];
    const double len = std::sqrt(dx * dx + dy * dy);
    Edge& e = e_[u];
    e.a = -dy * sign / len;
    e.b = dx * sign / len;
    e.c = -(e.a * x[u] + e.b * y[u]);
    e.reach = 0.5 * (std::fabs(e.a) + std::fabs(e.b));
  }
  yMin = static_cast<int>(std::floor(std::min({y[0], y[1], y[2]})));
  yMax = static_cast<int>(std::ceil(std::max({y[0], y[1], y[2]}))) - 1;
  return yMin <= yMax;
}

bool TriangleSquareCoverage::rowRange(int y, int& x0, int& x1) const {
  // The x extent of the triangle inside the band y <= Y <= y + 1: its
  // vertices in the band and its edges' crossings of the band's borders.
  const double lo = y, hi = y + 1.0;
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin;
  for (std::size_t i = 0; i < 3; ++i) {
    const std::size_t j = (i + 1) % 3;
    double ya = y_[i], yb = y_[j], xa = x_[i], xb = x_[j];
    if (ya > yb) {
      std::swap(ya, yb);
      std::swap(xa, xb);
    }
    if (yb < lo || ya > hi) continue;
    const double t0 = ya < lo ? (lo - ya) / (yb - ya) : 0.0;
    const double t1 = yb > hi ? (hi - ya) / (yb - ya) : 1.0;
    const double p = xa + (xb - xa) * t0, q = xa + (xb - xa) * t1;
    xmin = std::min({xmin, p, q});
    xmax = std::max({xmax, p, q});
  }
  if (!(xmin <= xmax)) return false;
  x0 = static_cast<int>(std::floor(xmin));
  x1 = std::max(x0, static_cast<int>(std::ceil(xmax)) - 1);
  return true;
}

double TriangleSquareCoverage::exact(int px, int py) const {
  // In the square's own coordinates [0,1]^2, so that far from the origin the
  // clipped corners keep their precision.
  const double ox = px, oy = py;
  std::array<std::array<double, 3>, 3> cut{};  // a, b, c of the edges that cross the square
  int n = 0;
  for (const Edge& e : e_) {
    const double c = e.a * ox + e.b * oy + e.c;
    const double d = c + 0.5 * (e.a + e.b);  // at the centre
    if (d <= -e.reach) return 0.0;           // wholly outside this edge
    if (d < e.reach) cut[static_cast<std::size_t>(n++)] = {e.a, e.b, c};
  }
  if (n == 0) return 1.0;
  // Sutherland-Hodgman: a square clipped by 3 lines keeps at most 7 corners.
  using Poly = std::array<double, 16>;
  Poly bx = {0, 1, 1, 0}, by = {0, 0, 1, 1}, ox2{}, oy2{};
  int m = 4;
  for (int k = 0; k < n && m > 0; ++k) {
    const auto& [ea, eb, ec] = cut[static_cast<std::size_t>(k)];
    int o = 0;
    const auto put = [&](double px2, double py2) {
      ox2[static_cast<std::size_t>(o)] = px2;
      oy2[static_cast<std::size_t>(o++)] = py2;
    };
    for (int i = 0; i < m; ++i) {
      const auto u = static_cast<std::size_t>(i), v = static_cast<std::size_t>((i + 1) % m);
      const double du = ea * bx[u] + eb * by[u] + ec, dv = ea * bx[v] + eb * by[v] + ec;
      if (du >= 0) put(bx[u], by[u]);
      if ((du >= 0) != (dv >= 0)) {
        const double t = du / (du - dv);
        put(bx[u] + (bx[v] - bx[u]) * t, by[u] + (by[v] - by[u]) * t);
      }
    }
    m = o;
    bx = ox2;
    by = oy2;
  }
  double area2 = 0;
  for (int i = 0; i < m; ++i) {
    const auto u = static_cast<std::size_t>(i), v = static_cast<std::size_t>((i + 1) % m);
    area2 += bx[u] * by[v] - bx[v] * by[u];
  }
  return std::clamp(0.5 * area2, 0.0, 1.0);
}

double TriangleSquareCoverage::separable(int px, int py) const {
  const double cx = px + 0.5, cy = py + 0.5;
  double c = 1.0;
  for (const Edge& e : e_) c *= std::clamp(e.a * cx + e.b * cy + e.c + 0.5, 0.0, 1.0);
  return c;
}

}  // namespace softgl::raster
