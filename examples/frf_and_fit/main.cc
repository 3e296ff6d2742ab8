// SPDX-License-Identifier: MIT
// railid used as a library, the way an outside project does: load a
// parameter file, compute the contact-force FRF of the four wheels at a few
// frequencies, and fit the track and contact parameters to a bundled record.
//   frf_and_fit [DATA_DIR]   DATA_DIR: railid's datasets/ folder
// Prints the |H_ii| per frequency and the fit's estimates against the
// dataset's truth; exit code 0 when the fit converged to the truth within
// 1e-4, 1 otherwise, 2 on bad input.
#include <cmath>
#include <complex>
#include <cstdio>
#include <string>

#include "railid/railid.h"

#ifndef RAILID_EXAMPLE_DATA_DIR
#define RAILID_EXAMPLE_DATA_DIR "datasets"
#endif

int main(int argc, char** argv) {
  const std::string data = argc > 1 ? argv[1] : RAILID_EXAMPLE_DATA_DIR;
  try {
    // The frequency response: contact forces per unit irregularity at
    // wheel j, column j [N/m] (response/frf.h).
    const railid::Parameters<double> params =
        railid::LoadParametersFile(data + "/params/manchester_ballasted.json");
    const railid::CoupledModel model = railid::BuildCoupledModel(params);
    std::printf("FRF, manchester_ballasted: |H_ii| [N/m]\n");
    for (double f : {5.0, 20.0, 80.0}) {
      const Eigen::Matrix4cd H = railid::ContactForceMatrix(model, f);
      std::printf("  f = %4.0f Hz:", f);
      for (int i = 0; i < 4; ++i) std::printf(" %.4e", std::abs(H(i, i)));
      std::printf("\n");
    }

    // A local fit of the dataset's free parameters (s, k, sH, kH), started
    // from twice / half the true stiffnesses and dampings.
    railid::Dataset dataset = railid::LoadDatasetFile(
        data + "/synthetic/manchester_ballasted_german_low_50ms_noise0.json");
    dataset.params.track.s *= 2.0;
    dataset.params.track.k *= 0.5;
    railid::FitOptions options;
    options.method = railid::FitMethod::kLocal;
    const railid::FitSummary fit = railid::Fit(dataset, options);
    std::printf("fit: %s, %d iterations\n",
                fit.local.termination.ToString().c_str(), fit.local.iterations);
    // The dataset is synthetic and noise-free: its "truth" block holds the
    // values the record was made with, and the fit must recover them.
    bool recovered = true;
    for (std::size_t m = 0; m < fit.free.size(); ++m) {
      double truth = std::nan("");
      for (const auto& [name, value] : dataset.truth) {
        if (name == fit.free[m].name) truth = value;
      }
      const double error = std::abs(fit.estimate[m] - truth) / std::abs(truth);
      recovered = recovered && error < 1e-4;
      std::printf("  %-3s = %.6e (start %.6e, truth %.6e, error %.1e)\n",
                  fit.free[m].name.c_str(), fit.estimate[m], fit.initial[m],
                  truth, error);
    }
    const bool converged =
        fit.local.termination.kind == railid::TerminationKind::kConverged;
    return converged && recovered ? 0 : 1;
  } catch (const railid::InputError& e) {
    std::fprintf(stderr, "frf_and_fit: %s\n", e.what());
    return 2;
  }
}
