// Closed forms of the paper for the HSP (Table 1 No. 1), sphere diameter d:
// packing fraction of the ideal n-layer packing (Eq. 4), packing efficiency e(n) = rho(n) /
// rho_ideal(n) (Eq. 5) with spheres cut exactly at the plane H(n), and the bounds of the
// dimensionless gravitational energy E_g = sum z_i / d (Eqs. 6-9).
#pragma once

#include <vector>

#include <Eigen/Core>

namespace packsim {

int hsp_layer_count(int n);           // k_n = n(n+1)/2 (Eq. 1)
long long hsp_total_count(int n);     // N(n) = n(n+1)(n+2)/6 (Eq. 2)
double hsp_rho_ideal(int n);          // Eq. 4
double hsp_surface_height_d(int n);   // H(n) / d = H_c(n)/d + 1/2

// Volume of a sphere (centre height centre_z_m, radius radius_m) below the plane z = h_m:
// the whole sphere when it lies below, 0 above, else the spherical cap pi c^2 (3r - c) / 3 of
// height c = r + (h - z).
double sphere_volume_below_m3(double centre_z_m, double radius_m, double h_m);

// Solid volume fraction of spheres (diameter d) below height h in the HSP: each sphere's
// volume below the plane z = h exactly (spherical caps), over V(h) = h^3 / 3. Assumes the
// spheres are inside the container (a sphere poking through a wall is counted whole).
// 0 for h <= 0.
double hsp_solid_fraction_below(const std::vector<Eigen::Vector3d>& centres_m, double d_m, double h_m);

// e(n) for n = 1..n_max (index 0 is n = 1). Exactly 1 for the ideal packing of n layers. A
// sphere of layer n + 1 reaches (1 - 1/sqrt 2) d below H(n) and adds (sqrt 2 - 1)/2 of its
// volume, so the ideal packing with layer n + 1 (complete) on top has
// e(n) = 1 + 3 (sqrt 2 - 1) / (2 n): 1.062 at n = 10, 1.031 at n = 20. Layer n + 2 does not
// reach below H(n).
std::vector<double> hsp_packing_efficiency(const std::vector<Eigen::Vector3d>& centres_m, double d_m, int n_max);

// Dimensionless gravitational energy E_g = sum z_i / d (Eq. 6) bounds for N particles, with
// z measured from the apex.
double eg_upper(long long n_particles);  // Eq. 7: a single row along an edge, sum of Hc(i)/d
double eg_lower(long long n_particles);  // Eqs. 8 and 9: N(n) <= N < N(n+1); 0 for N <= 0

}  // namespace packsim
