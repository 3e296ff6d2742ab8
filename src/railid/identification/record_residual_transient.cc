// SPDX-License-Identifier: MIT
// RecordResidual's start-up transient for a profile that starts late
// (record_residual.h, transient_basis.h): the samples left out and the
// projection of the modal amplitudes.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "railid/identification/record_residual.h"
#include "railid/spectrum/spectrum.h"

namespace railid {

void RecordResidual::ProjectTransient(double* residuals,
                                      std::vector<double>* lanes) const {
  const std::size_t block = 2 * band_bins_.size();
  for (int i = 0; i < 4; ++i) transient_basis_->Project(residuals + i * block);
  const std::size_t columns = lanes->size() / num_residuals_;
  for (std::size_t m = 0; m < columns; ++m)
    for (int i = 0; i < 4; ++i)
      transient_basis_->Project(lanes->data() + m * num_residuals_ + i * block);
}

void RecordResidual::PrepareTransient(const LeadIn& required,
                                      const ResidualOptions& options) {
  const Parameters<double>& p = dataset_.params;
  ForceRecord& record = dataset_.record;
  const double fs = record.sample_rate;
  SpectrumOptions spectrum_options;
  const Spectrum spectrum = ComputeSpectrum(p, spectrum_options);
  // The track's continuous part (and the track-dominated modes above the
  // spectrum's band) decay at least like min(-sigma_p, k / 2 rhoA)
  // (record.h, RequiredLeadIn): skip the samples until it is below the
  // tolerance.
  const double rho_a = p.track.rho * p.track.A;
  track_decay_ = std::min(-spectrum.pinch_abscissa, p.track.k / (2.0 * rho_a));
  const double available =
      (record.x0 + reference_->L[3] - dataset_.irregularity->x_start) / p.v;
  const double skip_s = std::max(
      0.0,
      std::log(1.0 / options.lead_in_tolerance) / track_decay_ - available);
  const std::size_t skip = static_cast<std::size_t>(std::ceil(skip_s * fs));
  if (!(track_decay_ > 0.0) || !spectrum.certified ||
      4 * skip > record.size()) {
    std::ostringstream note;
    note << "the start-up transient is not projected out: "
         << (!spectrum.certified
                 ? "the spectrum is not certified"
                 : "the track's part decays too slowly (" +
                       std::to_string(skip) + " samples would be left out)");
    notes_.push_back(note.str());
    track_decay_ = 0.0;
    return;
  }
  for (auto& channel : record.contact_force)
    channel.erase(channel.begin(), channel.begin() + skip);
  record.x0 += p.v * static_cast<double>(skip) / fs;
  skipped_samples_ = static_cast<int>(skip);
  for (const CoupledMode& mode : spectrum.modes) {
    if (mode.w.imag() >= 0.0) transient_modes_.push_back(mode.w);
  }
  std::ostringstream note;
  note.precision(3);
  note << "the irregularity allows a lead-in of " << available << " s ("
       << required.seconds << " s needed): the first " << skip << " samples ("
       << static_cast<double>(skip) / fs
       << " s) are left out until the track's part of the start-up transient "
          "has decayed below "
       << options.lead_in_tolerance << ", and the amplitudes of the "
       << transient_modes_.size()
       << " vehicle-track modes of the certified spectrum are estimated "
          "with the fit (variable projection)";
  notes_.push_back(note.str());
}

}  // namespace railid
