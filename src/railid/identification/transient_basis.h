// SPDX-License-Identifier: MIT
// The start-up transient of a record whose profile starts late
// (docs/identification.md, "Lead-in"). Before the profile's first point the
// model's wheel inputs are held; from the record's first sample on, the
// measured and the modelled records obey the same equations with the same
// inputs, so they differ by a free response of the coupled system: a sum of
// its modes e^{w_k t} (the certified spectrum, spectrum/spectrum.h) plus the
// track's continuous part, which decays faster than the rightmost pinch
// point sigma_p and is left out by skipping the first samples. The modal
// amplitudes enter linearly; they are estimated with the fit by variable
// projection (Golub & Pereyra 1973; with the modes at the initial
// parameters, Kaufman's fixed basis): the residual and its Jacobian are
// projected onto the orthogonal complement of the transient basis, per
// wheel (each wheel has its own amplitudes).
//
// Band components of one wheel's basis functions, as the record residual's
// (sqrt(2/N) times the real and imaginary parts of the DFT at the band
// bins): for phi(t) = e^{w t}, t_n = n / f_s,
//   E_w[k] = sum_{n<N} z^n = (1 - e^{w N / f_s}) / (1 - z),
//   z = e^{w / f_s - i 2 pi k / N}   (geometric series, exact),
// and Re e^{wt} -> (E_w + E_{w*}) / 2, Im e^{wt} -> (E_w - E_{w*}) / 2i.
#ifndef RAILID_IDENTIFICATION_TRANSIENT_BASIS_H_
#define RAILID_IDENTIFICATION_TRANSIENT_BASIS_H_

#include <Eigen/Core>
#include <complex>
#include <cstddef>
#include <vector>

namespace railid {

class TransientBasis {
 public:
  TransientBasis() = default;
  /// The basis of the modes `w` (Im w >= 0; a real w gives one function)
  /// for a record of `samples` at `sample_rate` [Hz] and the residual's
  /// record-DFT bins `band_bins`.
  TransientBasis(const std::vector<std::complex<double>>& w,
                 const std::vector<int>& band_bins,
                 std::size_t samples,
                 double sample_rate);

  bool empty() const { return functions_ == 0; }
  int functions() const { return functions_; }  ///< per wheel
  /// Removes the basis from one wheel's block of 2 bins components
  /// (x <- x - Q Q^T x), in place.
  void Project(double* block) const;
  /// The transient fitted to one wheel's residual block (before Project), in
  /// the time domain at the record's samples [N].
  std::vector<double> Fitted(const double* block) const;

 private:
  std::vector<std::complex<double>> w_;
  std::vector<bool> imaginary_;  // per function: Im or Re of e^{w t}
  std::vector<int> mode_;        // per function: index into w_
  int functions_ = 0;
  std::size_t samples_ = 0;
  double sample_rate_ = 0.0;
  Eigen::MatrixXd q_;  // 2 bins x functions, orthonormal columns
  Eigen::MatrixXd r_;  // functions x functions, basis = q_ r_
};

}  // namespace railid

#endif  // RAILID_IDENTIFICATION_TRANSIENT_BASIS_H_
