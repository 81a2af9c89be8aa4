#pragma once
// The D2Q9 lattice (paper fig. 4a, eq. 16), defined once. Velocities in lattice units;
// directions: 0 rest, 1-4 axes (E, N, W, S), 5-8 diagonals (NE, NW, SW, SE).
#include <array>

namespace hydrofrac::fluid::d2q9 {

inline constexpr int Q = 9;
inline constexpr std::array<int, Q> cx = {0, 1, 0, -1, 0, 1, -1, -1, 1};
inline constexpr std::array<int, Q> cy = {0, 0, 1, 0, -1, 1, 1, -1, -1};
inline constexpr std::array<double, Q> w = {4.0 / 9,  1.0 / 9,  1.0 / 9,  1.0 / 9, 1.0 / 9,
                                            1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36};
inline constexpr std::array<int, Q> opposite = {0, 3, 4, 1, 2, 7, 8, 5, 6};
inline constexpr double cs2 = 1.0 / 3.0;  // lattice speed of sound squared

// He-Luo incompressible model (eqs. 19-22): p0 = rho0 cs^2 with rho0 = 1 in lattice units.
inline constexpr double p0 = cs2;

namespace detail {
constexpr double sum_w() {
  double s = 0;
  for (double x : w) s += x;
  return s;
}
constexpr double moment(int a, int b) {  // sum w c_x^a c_y^b
  double s = 0;
  for (int q = 0; q < Q; ++q) {
    double t = w[q];
    for (int i = 0; i < a; ++i) t *= cx[q];
    for (int i = 0; i < b; ++i) t *= cy[q];
    s += t;
  }
  return s;
}
constexpr bool opposites_ok() {
  for (int q = 0; q < Q; ++q)
    if (cx[opposite[q]] != -cx[q] || cy[opposite[q]] != -cy[q] || opposite[opposite[q]] != q) return false;
  return true;
}
constexpr bool near(double a, double b) { return a - b < 1e-15 && b - a < 1e-15; }
}  // namespace detail

// The lattice's isotropy, checked at compile time.
static_assert(detail::near(detail::sum_w(), 1.0), "weights sum to one");
static_assert(detail::near(detail::moment(1, 0), 0.0) && detail::near(detail::moment(0, 1), 0.0), "first moments vanish");
static_assert(detail::near(detail::moment(2, 0), cs2) && detail::near(detail::moment(0, 2), cs2), "second moments are cs^2");
static_assert(detail::near(detail::moment(1, 1), 0.0), "no shear in the second moment");
static_assert(detail::near(detail::moment(4, 0), 3 * cs2 * cs2) && detail::near(detail::moment(2, 2), cs2 * cs2),
              "fourth moments are isotropic");
static_assert(detail::opposites_ok(), "opposite directions");

// He-Luo pressure equilibrium (eq. 19) in lattice units:
// p_a^eq = w_a (p + p0 (3 e.u + 4.5 (e.u)^2 - 1.5 u.u)).
inline double equilibrium(int q, double p, double ux, double uy) {
  const double eu = cx[q] * ux + cy[q] * uy;
  return w[q] * (p + p0 * (3.0 * eu + 4.5 * eu * eu - 1.5 * (ux * ux + uy * uy)));
}

}  // namespace hydrofrac::fluid::d2q9
