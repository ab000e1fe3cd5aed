#include "common/math/raster.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>

namespace lab::raster {

int roundHalfUp(double v) { return int(std::floor(v + 0.5)); }

const char* algorithmName(Algorithm a) {
  switch (a) {
    case Algorithm::Direct: return "direct";
    case Algorithm::DDA: return "dda";
    case Algorithm::Bresenham: return "bresenham";
  }
  return "?";
}

std::vector<Pixel> line(Algorithm a, int x0, int y0, int x1, int y1, std::vector<Step>* steps, Ops* ops) {
  switch (a) {
    case Algorithm::Direct: return lineDirect(x0, y0, x1, y1, steps, ops);
    case Algorithm::DDA: return lineDDA(x0, y0, x1, y1, steps, ops);
    case Algorithm::Bresenham: return lineBresenham(x0, y0, x1, y1, steps, ops);
  }
  return {};
}

std::vector<Pixel> lineDirect(int x0, int y0, int x1, int y1, std::vector<Step>* steps, Ops* ops) {
  Ops none;
  Ops& op = ops ? *ops : none;
  std::vector<Pixel> out;
  const int dx = x1 - x0, dy = y1 - y0;
  const int n = std::max(std::abs(dx), std::abs(dy));
  if (n == 0) {
    out.push_back({x0, y0});
    if (steps) steps->push_back({0, double(y0), 0, {x0, y0}});
    return out;
  }
  if (std::abs(dx) >= std::abs(dy)) {
    // x-major: y = m x + n at each integer x between the endpoints.
    const double m = double(dy) / dx, c = y0 - m * x0;
    const int sx = dx > 0 ? 1 : -1;
    for (int k = 0; k <= n; ++k) {
      int x = x0 + k * sx;
      double y = m * x + c;
      out.push_back({x, roundHalfUp(y)});
      op.intAdd += 1;  // x0 + k sx (the step k sx, an addition per pixel)
      op.floatMul += 1;
      op.floatAdd += 1;
      op.rounds += 1;
      if (steps) steps->push_back({k, y, 0, out.back()});
    }
  } else {
    // y-major: x = (y - n) / m, i.e. x = x0 + (y - y0) dx / dy.
    const double mi = double(dx) / dy;
    const int sy = dy > 0 ? 1 : -1;
    for (int k = 0; k <= n; ++k) {
      int y = y0 + k * sy;
      double x = x0 + (y - y0) * mi;
      out.push_back({roundHalfUp(x), y});
      op.intAdd += 2;  // y0 + k sy, y - y0
      op.floatMul += 1;
      op.floatAdd += 1;
      op.rounds += 1;
      if (steps) steps->push_back({k, x, 0, out.back()});
    }
  }
  return out;
}

std::vector<Pixel> lineDDA(int x0, int y0, int x1, int y1, std::vector<Step>* steps, Ops* ops) {
  Ops none;
  Ops& op = ops ? *ops : none;
  std::vector<Pixel> out;
  const int dx = x1 - x0, dy = y1 - y0;
  const int n = std::max(std::abs(dx), std::abs(dy));
  // One step per pixel along the major axis; the increments are (+-1, m) or (1/m, +-1).
  const double incX = n ? double(dx) / n : 0, incY = n ? double(dy) / n : 0;
  double x = x0, y = y0;
  const bool xMajor = std::abs(dx) >= std::abs(dy);
  for (int k = 0; k <= n; ++k) {
    out.push_back({roundHalfUp(x), roundHalfUp(y)});
    if (steps) steps->push_back({k, xMajor ? y : x, 0, out.back()});
    x += incX;
    y += incY;
    op.rounds += 2;
    op.floatAdd += 2;
  }
  return out;
}

std::vector<Pixel> lineBresenham(int x0, int y0, int x1, int y1, std::vector<Step>* steps, Ops* ops) {
  Ops none;
  Ops& op = ops ? *ops : none;
  std::vector<Pixel> out;
  const int dx = std::abs(x1 - x0), dy = std::abs(y1 - y0);
  const int sx = x1 >= x0 ? 1 : -1, sy = y1 >= y0 ? 1 : -1;
  const bool xMajor = dx >= dy;
  const int major = xMajor ? dx : dy, minor = xMajor ? dy : dx;
  // The course's case 0 < dy < dx, with the axes renamed for the other octants.
  long p = 2L * minor - major;
  int x = x0, y = y0;
  out.push_back({x, y});
  for (int k = 0; k < major; ++k) {
    const long pk = p;
    if (xMajor) x += sx; else y += sy;
    op.intAdd += 1;
    op.tests += 1;  // the sign of p
    if (p < 0) {
      p += 2L * minor;  // 2 dy: a constant of the line
      op.intAdd += 1;
    } else {
      if (xMajor) y += sy; else x += sx;
      p += 2L * minor - 2L * major;  // 2 dy - 2 dx: a constant too
      op.intAdd += 2;
    }
    if (steps) steps->push_back({k, 0.0, pk, out.back()});
    out.push_back({x, y});
  }
  if (steps) steps->push_back({major, 0.0, p, out.back()});
  return out;
}

std::vector<Pixel> circleMidpoint(int cx, int cy, int r, std::vector<Step>* octant) {
  std::vector<Pixel> out;
  if (r <= 0) {
    out.push_back({cx, cy});
    return out;
  }
  // Second octant (from (0, r) while x <= y): midpoint decision p_0 = 1 - r (integer form of 5/4 - r).
  int x = 0, y = r;
  long p = 1 - r;
  std::set<std::pair<int, int>> seen;
  auto plot = [&](int px, int py) {
    if (seen.insert({px, py}).second) out.push_back({px, py});
  };
  int k = 0;
  while (x <= y) {
    if (octant) octant->push_back({k++, 0.0, p, {x, y}});
    plot(cx + x, cy + y); plot(cx - x, cy + y); plot(cx + x, cy - y); plot(cx - x, cy - y);
    plot(cx + y, cy + x); plot(cx - y, cy + x); plot(cx + y, cy - x); plot(cx - y, cy - x);
    ++x;
    if (p < 0) {
      p += 2L * x + 1;
    } else {
      --y;
      p += 2L * x + 1 - 2L * y;
    }
  }
  return out;
}

}  // namespace lab::raster
