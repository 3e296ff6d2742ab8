// SPDX-License-Identifier: MIT
// The paper's closed-form free response (sec. 3): the static solution
// (w_0 = 0) plus the modal terms c_k phi_k e^{w_k t} over the eigenfrequencies
// and their conjugates, with the constants c_k fixed by the initial
// displacements and velocities of the vehicle coordinates (eqs. 10, 17).
//
// As in the paper, the beam's own initial field is taken to be the modal one
// (the track deflection is sum_k c_k A_k(x - vt) e^{w_k t}); the contribution
// of the continuous spectrum (branch cuts) is not part of this solution.
#ifndef RAILID_SPECTRUM_FREE_RESPONSE_H_
#define RAILID_SPECTRUM_FREE_RESPONSE_H_

#include <array>
#include <complex>
#include <vector>

#include "railid/coupled/static_solution.h"
#include "railid/data/initial_conditions.h"
#include "railid/params/parameters.h"
#include "railid/spectrum/spectrum.h"

namespace railid {

/// One modal term (a conjugate pair gives two).
struct ModalTerm {
  std::complex<double> w;                                ///< [1/s]
  std::complex<double> amplitude;                        ///< c_k
  std::array<std::complex<double>, kVehicleDofs> shape;  ///< phi_k in q
  std::array<std::complex<double>, 4> contact_force;     ///< [N per unit]
  std::array<std::complex<double>, 4> rail_deflection;   ///< [m per unit]
};

struct FreeResponse {
  std::vector<double> time;                            ///< [s]
  std::vector<VehicleVector<double>> coordinates;      ///< q(t) [m, rad]
  std::vector<std::array<double, 4>> contact_force;    ///< F_i(t) [N]
  std::vector<std::array<double, 4>> rail_deflection;  ///< z(vt + L_i, t) [m]
  std::vector<ModalTerm> terms;
  /// |[phi; w phi] c - [q0; v0]| / |[q0; v0]| (0 for an exact fit; larger
  /// when the region did not hold all 20 modes).
  double initial_condition_residual = 0.0;
  int modal_terms = 0;  ///< columns of the modal matrix (20 in the paper)
};

/// Evaluates the free response on t = 0, 1/rate, ..., duration [s], rate [Hz].
FreeResponse ComputeFreeResponse(const Parameters<double>& p,
                                 const Spectrum& spectrum,
                                 const InitialConditions& initial,
                                 double duration,
                                 double rate);

/// q(t), q'(t), q''(t), F(t) and z_rail(t) of the modal terms at one time
/// (static part included in q and F and z_rail): for residual checks.
struct FreeState {
  VehicleVector<double> q, dq, ddq;
  std::array<double, 4> contact_force;
  std::array<double, 4> rail_deflection;
};
FreeState EvaluateFreeState(const StaticSolution<double>& statics,
                            const std::vector<ModalTerm>& terms,
                            double t);

}  // namespace railid

#endif  // RAILID_SPECTRUM_FREE_RESPONSE_H_
