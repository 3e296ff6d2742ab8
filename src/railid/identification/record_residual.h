// SPDX-License-Identifier: MIT
// The fit's residual (docs/identification.md): the difference between the
// measured and the modelled force records, both transformed over the record
// window (rectangular DFT, Parseval-equivalent to the time-domain residual
// band-limited to [f_lo, f_hi]),
//   e_i[k] = sqrt(2 / n) (D_meas,i[k] - D_model,i[k](theta)),  f_k in band,
// real and imaginary parts. White measurement noise of deviation sigma gives
// components with deviation sigma, so the least-squares estimate is the
// maximum-likelihood one and sigma^2 = 2 cost / (m - p). The model record is
// the exact engine's synthesis (response/record.h, RecordWindow) with the
// dataset's own irregularity and lead-in: noise-free synthetic data are
// reproduced to the engine's accuracy, so a fit recovers the truth.
// H_ij(f; theta) is evaluated at nodes (graded grid) and interpolated to the
// FFT bins by 6-point Lagrange weights, the same for values and derivative
// lanes, so the Jacobian is the exact derivative of the residual.
#ifndef RAILID_IDENTIFICATION_RECORD_RESIDUAL_H_
#define RAILID_IDENTIFICATION_RECORD_RESIDUAL_H_

#include <Eigen/Core>
#include <array>
#include <complex>
#include <initializer_list>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "railid/coupled/characteristic.h"
#include "railid/data/dataset.h"
#include "railid/identification/free_parameters.h"
#include "railid/identification/transient_basis.h"
#include "railid/response/record.h"

namespace railid {

/// kRecord: the record residual above (maximum likelihood; the default and
/// what the covariance uses). kBandPower: log(P_meas,b / P_model,b) of the
/// power of the same record spectra in bands b of ~5 % width, per wheel:
/// free of the phases that make the record residual oscillate when a
/// resonance is far off, so its basin is wide (the first stage of a fit).
enum class ResidualKind { kRecord, kBandPower };

struct ResidualOptions {
  /// Frequency band of the residual [Hz]; clipped to the record's exact band
  /// (kRecordExactFraction of its Nyquist frequency).
  std::array<double, 2> band_hz{2.0, 800.0};
  int oversampling = 2;  ///< as SynthesisOptions (the datasets' default)
  /// Node grid of H: uniform steps below `node_low_band_hz`, then geometric.
  double node_low_step_hz = 0.02;
  double node_low_band_hz = 4.0;  ///< [Hz]
  double node_ratio = 1.004;      ///< [-]
  /// RequiredLeadIn tolerance for the coverage check.
  double lead_in_tolerance = 1e-8;
  /// When the irregularity allows less lead-in than needed: leave out the
  /// first samples until the track's part of the start-up transient has
  /// decayed and estimate the modal amplitudes (transient_basis.h).
  bool transient_projection = true;
  /// kBandPower bands: upper / lower edge at least this ratio ...
  double power_band_ratio = 1.05;
  /// ... and at least this many record bins.
  int power_band_bins = 3;
};

/// Immutable after construction; Evaluate is thread-safe.
class RecordResidual {
 public:
  /// Throws InputError (naming the dataset) when the dataset has no
  /// irregularity, it does not cover record + lead-in, v = 0 or the band is
  /// empty.
  RecordResidual(const Dataset& dataset,
                 const std::vector<FreeParameter>& free,
                 const ResidualOptions& options);
  ~RecordResidual();

  int num_residuals(ResidualKind kind = ResidualKind::kRecord) const {
    return kind == ResidualKind::kRecord
               ? num_residuals_
               : 4 * static_cast<int>(power_bands_.size());
  }
  int num_parameters() const { return static_cast<int>(free_.size()); }
  const std::vector<FreeParameter>& free() const { return free_; }
  /// Band actually used [Hz] and the number of record bins in it.
  std::array<double, 2> band_hz() const { return band_; }
  double lead_in() const { return lead_in_; }  ///< [s]
  /// Relative size of the start-up transient the lead-in leaves at the
  /// initial parameters, exp(-decay_rate lead_in) [-] (with the transient
  /// projected out: what the track's part leaves, exp(-decay lead_in)).
  double transient() const { return transient_; }
  /// Samples left out at the start (the transient's track part) [-];
  /// dataset() is the record without them.
  int skipped_samples() const { return skipped_samples_; }
  /// Linear nuisance parameters of the transient (all wheels) [-].
  int transient_parameters() const {
    return transient_basis_ ? 4 * transient_basis_->functions() : 0;
  }
  int nodes() const { return static_cast<int>(nodes_.size()); }

  /// Residuals at u (size num_residuals()) and, if `jacobian` is not null,
  /// the row-major num_residuals() x num_parameters() Jacobian d e / d u.
  /// Returns false where the model is not defined (track roots invalid).
  bool Evaluate(const double* u,
                double* residuals,
                double* jacobian,
                ResidualKind kind = ResidualKind::kRecord) const;

  /// The modelled total forces (static + dynamic, full band) at u [N].
  std::array<std::vector<double>, 4> ModelRecord(const double* u) const;
  /// The parameters at u.
  Parameters<double> ParametersAt(const double* u) const;
  const Dataset& dataset() const { return dataset_; }
  /// Remarks for the user (a lead-in shorter than needed).
  const std::vector<std::string>& notes() const { return notes_; }
  /// Positions of free v and dx_irregularity in free(), -1 if not free:
  /// they move the wheel inputs, which are then resampled per evaluation.
  int speed_index() const { return speed_; }
  int offset_index() const { return offset_; }
  /// The measured record's band components (as the residual's) [N].
  const std::vector<double>& measured_components() const {
    return measured_components_;
  }
  /// Record-DFT bins of the band, in component order.
  const std::vector<int>& band_bins() const { return band_bins_; }
  /// The model's band components for the parameters p with the wheel inputs
  /// sampled at speed `input_speed` and offset `offset` (the registration
  /// search: any speed and offset, whether free or not); false where the
  /// model is not defined.
  bool ModelComponentsFor(const Parameters<double>& p,
                          double input_speed,
                          double offset,
                          std::vector<double>* components) const;

 private:
  // Model record components (as residual components, see BandComponents)
  // at u and, for N > 0, their derivative lanes (lane-major).
  template <int N>
  bool ModelComponents(const double* u,
                       std::vector<double>* value,
                       std::vector<double>* lanes) const;
  bool ModelComponentsAnyN(const double* u,
                           std::vector<double>* value,
                           std::vector<double>* lanes) const;
  // Band bins of the record DFT of a dynamic record, as residual components.
  void BandComponents(const std::array<std::vector<double>, 4>& dynamic,
                      SynthesisWorkspace* workspace,
                      double* out) const;
  // One term of a synthesis: H interpolated from `node_H` times `inputs`.
  struct Term {
    const std::vector<Eigen::Matrix4cd>* node_H;
    const WheelSpectra* inputs;
  };
  // The dynamic record sum over the terms of H_t R_t.
  void Synthesize(std::initializer_list<Term> terms,
                  SynthesisWorkspace* workspace,
                  std::array<std::vector<double>, 4>* dynamic) const;
  // The wheel inputs at the speed and offset of u and, if `d_speed` /
  // `d_offset` are not null, their derivatives with respect to u of the
  // speed / offset (only when those are free). The window's own inputs when
  // neither is free.
  const WheelSpectra& InputsAt(const double* u,
                               WheelSpectra* inputs,
                               WheelSpectra* d_speed,
                               WheelSpectra* d_offset,
                               SynthesisWorkspace* workspace) const;
  // The inputs r_j(t) = r(x0 + v t + L_j - dx), held at the profile's ends
  // and read as it declares, and (where not null) their derivatives with
  // respect to v and dx times scale[0] and scale[1].
  void InputsFor(double v,
                 double dx,
                 std::array<double, 2> scale,
                 WheelSpectra* inputs,
                 WheelSpectra* d_speed,
                 WheelSpectra* d_offset,
                 SynthesisWorkspace* workspace) const;
  // H at the nodes by the fast evaluator (values only).
  bool NodeValues(const Parameters<double>& p,
                  std::vector<Eigen::Matrix4cd>* node_H) const;
  // Trims the record and collects the modes for a short lead-in.
  void PrepareTransient(const LeadIn& required, const ResidualOptions& options);
  // Projects the transient basis out of the residuals and the lanes.
  void ProjectTransient(double* residuals, std::vector<double>* lanes) const;
  // A workspace from the pool (or a new one); give it back with Release.
  std::unique_ptr<SynthesisWorkspace> Acquire() const;
  void Release(std::unique_ptr<SynthesisWorkspace> workspace) const;

  Dataset dataset_;
  std::vector<std::string> notes_;
  std::vector<FreeParameter> free_;
  ResidualOptions options_;
  std::unique_ptr<CoupledModel> reference_;
  std::unique_ptr<RecordWindow> window_;
  // The profile's band-limited reading (null when it declares linear).
  std::unique_ptr<BandLimitedProfile> band_limited_;
  int speed_ = -1;   // free index of v, -1: not free
  int offset_ = -1;  // free index of dx_irregularity, -1: not free
  double lead_in_ = 0.0;
  double transient_ = 0.0;
  double track_decay_ = 0.0;  // [1/s], with the transient projected out
  int skipped_samples_ = 0;
  std::vector<std::complex<double>> transient_modes_;
  std::unique_ptr<TransientBasis> transient_basis_;
  std::array<double, 2> band_;
  std::vector<double> nodes_;  // [Hz]
  // When no free parameter acts on the vehicle: its wheelset dynamic
  // stiffness S(i 2 pi f) at the nodes (the 4 x 4 Jet path); else empty.
  std::vector<Eigen::Matrix4cd> node_S_;
  // Per active window bin: first node of its 6-point stencil and weights.
  std::vector<int> stencil_;
  std::vector<std::array<double, 6>> weights_;
  std::vector<int> band_bins_;               // record-DFT bins in the band
  std::vector<double> measured_components_;  // scaled, as BandComponents
  // kBandPower: [first, last) index ranges into band_bins_, and the
  // measured log band powers per wheel (wheel-major).
  std::vector<std::array<int, 2>> power_bands_;
  std::vector<double> measured_log_power_;
  int num_residuals_ = 0;
  // FFT plans survive between evaluations (their twiddles cost as much as a
  // transform); a pool rather than one object keeps Evaluate thread-safe.
  mutable std::mutex pool_mutex_;
  mutable std::vector<std::unique_ptr<SynthesisWorkspace>> pool_;
};

}  // namespace railid

#endif  // RAILID_IDENTIFICATION_RECORD_RESIDUAL_H_
