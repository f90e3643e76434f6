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

// Solid volume fraction of spheres (diameter d) below height h in the HSP: each sphere's
// volume below the plane z = h exactly (spherical caps), over V(h) = h^3 / 3.
double hsp_solid_fraction_below(const std::vector<Eigen::Vector3d>& centres_m, double d_m, double h_m);

// e(n) for n = 1..n_max (index 0 is n = 1).
std::vector<double> hsp_packing_efficiency(const std::vector<Eigen::Vector3d>& centres_m, double d_m, int n_max);

double eg_upper(long long n_particles);  // Eq. 7
double eg_lower(long long n_particles);  // Eqs. 8 and 9

}  // namespace packsim
