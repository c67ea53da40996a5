// Test oracle: composite Gauss–Legendre quadrature (20 nodes per panel), written independently of
// the library's Fresnel / Taylor evaluation. For an integrand whose phase changes by at most
// 0.25 rad per panel the rule is exact to rounding.
#pragma once

#include <cmath>
#include <complex>
#include <functional>
#include <numbers>
#include <vector>

namespace offtrack::test {

struct GaussLegendre {
  std::vector<double> x, w;  // nodes and weights on [-1, 1]
  explicit GaussLegendre(int n) : x(n), w(n) {
    for (int i = 0; i < n; ++i) {
      double z = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
      for (int it = 0; it < 100; ++it) {  // Newton on P_n
        double p0 = 1, p1 = z;
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        const double dp = n * (z * p1 - p0) / (z * z - 1);
        const double dz = p1 / dp;
        z -= dz;
        if (std::abs(dz) < 1e-17) {
          w[i] = 2 / ((1 - z * z) * dp * dp);
          break;
        }
        w[i] = 2 / ((1 - z * z) * dp * dp);
      }
      x[i] = z;
    }
  }
};

/// integral_a^b f(t) dt over `panels` equal panels.
inline std::complex<double> integrate(const std::function<std::complex<double>(double)>& f,
                                      double a, double b, int panels) {
  static const GaussLegendre gl(20);
  std::complex<double> sum = 0;
  const double h = (b - a) / panels;
  for (int p = 0; p < panels; ++p) {
    const double m = a + (p + 0.5) * h;
    for (std::size_t i = 0; i < gl.x.size(); ++i) sum += gl.w[i] * f(m + 0.5 * h * gl.x[i]);
  }
  return 0.5 * h * sum;
}

}  // namespace offtrack::test
