// Line rasterization of course section 2.2 — the direct equation y = m x + n, DDA and
// Bresenham — for every octant and both directions, and the midpoint circle (exercise 2.4.13).
// Each algorithm can record its steps (the worked tables of exercises 2.4.10 and 2.4.11).
#pragma once
#include <string>
#include <vector>

namespace lab::raster {

struct Pixel {
  int x, y;
  bool operator==(const Pixel& o) const { return x == o.x && y == o.y; }
};

struct Step {
  int k;            // step number, 0 at M0
  double exact;     // the minor coordinate before rounding (direct, DDA)
  long decision;    // Bresenham / midpoint decision parameter p_k used to choose pixel k+1
  Pixel pixel;
};

// What an algorithm did per line, counted beside each operation in its loop (exercise 2.4.14:
// the cost that does not move with the machine): floating-point multiplications and additions,
// roundings to the nearest integer, integer additions, sign tests.
struct Ops {
  long floatMul = 0, floatAdd = 0, rounds = 0, intAdd = 0, tests = 0;
};

// round-half-up, as the course's round(): floor(v + 0.5)
int roundHalfUp(double v);

// Variant 1: evaluate y = m x + n (or x = y / m ... for steep lines) at every major-axis step.
std::vector<Pixel> lineDirect(int x0, int y0, int x1, int y1, std::vector<Step>* steps = nullptr, Ops* ops = nullptr);
// Variant 2: DDA — add m (or 1/m) to the minor coordinate at each step, then round.
std::vector<Pixel> lineDDA(int x0, int y0, int x1, int y1, std::vector<Step>* steps = nullptr, Ops* ops = nullptr);
// Variant 3: Bresenham — integers only: p_0 = 2 dy - dx; p < 0 keeps the row (p += 2 dy),
// else the row moves (p += 2 dy - 2 dx); generalised to all octants by swapping axes/signs.
std::vector<Pixel> lineBresenham(int x0, int y0, int x1, int y1, std::vector<Step>* steps = nullptr, Ops* ops = nullptr);

// The midpoint circle: one octant by the decision parameter p_0 = 1 - r, mirrored eight ways.
std::vector<Pixel> circleMidpoint(int cx, int cy, int r, std::vector<Step>* octant = nullptr);

enum class Algorithm { Direct, DDA, Bresenham };
std::vector<Pixel> line(Algorithm a, int x0, int y0, int x1, int y1, std::vector<Step>* steps = nullptr,
                        Ops* ops = nullptr);
const char* algorithmName(Algorithm a);

}  // namespace lab::raster
