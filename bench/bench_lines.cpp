// Exercise 2.4.14: the efficiency of the three line algorithms of section 2.2 on many random
// segments (all octants, lengths 1..500). Run: build/bin/bench_lines (see README for results).
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "common/math/raster.hpp"

using namespace lab::raster;

namespace {
struct Segment { int x0, y0, x1, y1; };
const std::vector<Segment>& segments() {
  static const std::vector<Segment> s = [] {
    std::mt19937 rng(2024);
    std::uniform_int_distribution<int> c(0, 500);
    std::vector<Segment> v(10000);
    for (auto& g : v) g = {c(rng), c(rng), c(rng), c(rng)};
    return v;
  }();
  return s;
}

void run(benchmark::State& state, Algorithm a) {
  long pixels = 0;
  for (auto _ : state) {
    for (const auto& g : segments()) {
      auto px = line(a, g.x0, g.y0, g.x1, g.y1);
      pixels += long(px.size());
      benchmark::DoNotOptimize(px.data());
    }
  }
  state.counters["pixels/s"] = benchmark::Counter(double(pixels), benchmark::Counter::kIsRate);
  state.counters["segments/s"] = benchmark::Counter(double(state.iterations()) * double(segments().size()), benchmark::Counter::kIsRate);
}
}  // namespace

BENCHMARK_CAPTURE(run, direct, Algorithm::Direct)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(run, dda, Algorithm::DDA)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(run, bresenham, Algorithm::Bresenham)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
