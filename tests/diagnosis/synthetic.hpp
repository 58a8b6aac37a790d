// Synthetic camera recordings for the diagnosis tests: a GOA beat with AR(1) noise, quantised, rows dropped.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace valsalva::diagnosis::test {

/// A smooth beat (cm², s): closed at 0.25 until 0.05 s, smoothstep rise to 2.5 by 0.09 s, a plateau
/// that sags to 2.3, smoothstep fall from 0.28 s to 0.25 at 0.34 s, closed to 0.8 s.
inline double beat(double t) {
  auto smooth = [](double x) {
    x = std::fmin(1.0, std::fmax(0.0, x));
    return x * x * (3 - 2 * x);
  };
  const double closed = 0.25, open = 2.5;
  if (t < 0.05) return closed;
  if (t < 0.09) return closed + (open - closed) * smooth((t - 0.05) / 0.04);
  if (t < 0.28) return open - 0.2 * (t - 0.09) / 0.19;
  return closed + (open - 0.2 - closed) * (1 - smooth((t - 0.28) / 0.06));
}

/// A concealed bump: sin² on [a, b], height h (zero outside).
inline double bump(double t, double a, double b, double h) {
  if (t <= a || t >= b) return 0;
  const double s = std::sin(M_PI * (t - a) / (b - a));
  return h * s * s;
}

/// Unit normals by Box-Muller from mt19937_64's bits (std::normal_distribution differs between
/// standard libraries; these do not).
struct Normal {
  std::mt19937_64 rng;
  explicit Normal(std::uint64_t seed) : rng(seed) {}
  double uniform() { return (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53; }
  double operator()() { return std::sqrt(-2 * std::log(uniform())) * std::cos(2 * M_PI * uniform()); }
};

struct Recording {
  std::vector<double> t, goa;
};

/// The camera: frames at `rate` Hz over [0, t_end], value curve(t) + AR(1) noise (stationary from the
/// first frame), rounded to `quantum`, clipped at 0 (an area), each row dropped with probability `drop`.
template <class Curve>
Recording camera(Curve curve, std::uint64_t seed, double sigma, double rho, double rate = 1000, double t_end = 0.8,
                 double quantum = 0.005, double drop = 0.03) {
  Normal normal(seed);
  Recording r;
  const auto frames = static_cast<int>(std::lround(t_end * rate));
  double e = sigma * normal();
  for (int i = 0; i <= frames; ++i) {
    if (i > 0) e = rho * e + std::sqrt(1 - rho * rho) * sigma * normal();
    const double u = normal.uniform();
    if (u < drop) continue;
    const double t = i / rate;
    r.t.push_back(t);
    r.goa.push_back(std::fmax(0.0, std::round((curve(t) + e) / quantum) * quantum));
  }
  return r;
}

/// The model curve a valve run would write (goa.csv), here sampled every 0.5 ms.
inline Recording model_curve(double (*curve)(double) = beat, double t_end = 0.8) {
  Recording m;
  for (int i = 0; i <= static_cast<int>(std::lround(t_end / 5e-4)); ++i) {
    m.t.push_back(i * 5e-4);
    m.goa.push_back(curve(i * 5e-4));
  }
  return m;
}

}  // namespace valsalva::diagnosis::test
