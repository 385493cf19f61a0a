#pragma once
// The standing-wave pattern of a shaken layer from its column mass (BD11 §III A, §IV D), host
// code: the C++ twin of tools/pattern.py's column mass, dominant mode, lambda* and subharmonic
// correlations, for `granhydro sweep`'s table (docs/analysis.md defines each measure).
#include <complex>
#include <vector>

namespace granhydro {

// m(x) = (1/ny) sum_j sum_k n dz with n = 6 nu/(pi sigma^3): particles per unit area averaged
// over y (BD11's stripes lie along y). nu has nz*ny*nx values, index (k ny + j) nx + i.
std::vector<double> column_mass_profile(const std::vector<double>& nu, int nx, int ny, int nz, double dz,
                                        double sigma = 1.0);

// c_k, k = 0 .. nx/2, with m(x) = sum_k |c_k| cos(2 pi k x/Lx + arg c_k): c_0 the mean, |c_k|
// the cosine's amplitude for 0 < k < nx/2 (the Nyquist coefficient not doubled).
std::vector<std::complex<double>> mode_coefficients(const std::vector<double>& m);

// The k >= 1 of the largest |c_k| (0 for nx < 2): the stripes in the box.
int stripe_count(const std::vector<double>& m);

// lambda* = Lx/(count H); infinity for count 0.
double lambda_star(double Lx, double H, int count);

// Pearson correlation of two profiles of one length; NaN if either is constant.
double pearson(const std::vector<double>& a, const std::vector<double>& b);

// The correlation of mode k between two profiles: cos of its phase shift (-1 when the mode's
// peaks became valleys); NaN if the mode is absent from either.
double mode_correlation(const std::vector<double>& a, const std::vector<double>& b, int k);

}  // namespace granhydro
