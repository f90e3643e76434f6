#include "analysis/hsp_formulas.h"

#include <cmath>

namespace packsim {

namespace {
constexpr double kPi = 3.14159265358979323846;
const double kS2 = std::sqrt(2.0), kS3 = std::sqrt(3.0);
}  // namespace

int hsp_layer_count(int n) { return n * (n + 1) / 2; }  // Eq. 1

long long hsp_total_count(int n) {  // Eq. 2
  const long long m = n;
  return m * (m + 1) * (m + 2) / 6;
}

double hsp_rho_ideal(int n) {  // Eq. 4
  const double h = (2 + kS3) / 2 + (n - 1) * kS2 / 2;  // H(n) / d
  return kPi * n * (n + 1.0) * (n + 2.0) / (12 * h * h * h);
}

double hsp_surface_height_d(int n) {  // H(n) = Hc(n) + d/2, Hc from Eq. 3
  return (1 + kS3) / 2 + (n - 1) * kS2 / 2 + 0.5;
}

double sphere_volume_below_m3(double centre_z_m, double radius_m, double h_m) {
  const double r = radius_m, t = h_m - centre_z_m;  // plane height above the centre
  if (t >= r) return 4.0 / 3.0 * kPi * r * r * r;
  if (t <= -r) return 0.0;
  // Cap of height c = r + t below the plane: pi c^2 (3r - c) / 3.
  const double c = r + t;
  return kPi * c * c * (3 * r - c) / 3;
}

double hsp_solid_fraction_below(const std::vector<Eigen::Vector3d>& centres_m, double d_m, double h_m) {
  if (!(h_m > 0)) return 0.0;
  double solid_m3 = 0;
  for (const Eigen::Vector3d& c : centres_m) solid_m3 += sphere_volume_below_m3(c.z(), d_m / 2, h_m);
  // The HSP's section at height z is a right isosceles triangle of area z^2: V(h) = h^3/3.
  return solid_m3 / (h_m * h_m * h_m / 3);
}

std::vector<double> hsp_packing_efficiency(const std::vector<Eigen::Vector3d>& centres_m, double d_m,
                                           int n_max) {
  std::vector<double> e;
  for (int n = 1; n <= n_max; ++n)
    e.push_back(hsp_solid_fraction_below(centres_m, d_m, hsp_surface_height_d(n) * d_m) / hsp_rho_ideal(n));
  return e;
}

double eg_upper(long long n_particles) {  // Eq. 7: one sphere per layer along an edge
  const double n = static_cast<double>(n_particles);
  return kS2 / 4 * n * n + (2 + 2 * kS3 - kS2) / 4 * n;
}

double eg_lower(long long n_particles) {
  if (n_particles <= 0) return 0.0;
  // The complete layers: the largest n with N(n) <= N. The cube root is a first guess;
  // step to the exact n since round-off can put it one off.
  int n = static_cast<int>(std::cbrt(6.0 * static_cast<double>(n_particles)));
  while (n > 0 && hsp_total_count(n) > n_particles) --n;
  while (hsp_total_count(n + 1) <= n_particles) ++n;
  const double m = n;
  // Eq. 8, the n complete layers.
  const double complete = m * (m + 1) * ((1 + kS3) / 12 * (m + 2) + kS2 / 16 * (m * m + m - 2));
  // Eq. 9, the rest at the centre height of layer n + 1, Hc(n + 1) / d.
  const double rest = static_cast<double>(n_particles - hsp_total_count(n));
  return complete + rest * ((1 + kS3) / 2 + kS2 / 2 * m);
}

}  // namespace packsim
