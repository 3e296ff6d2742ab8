// SPDX-License-Identifier: MIT
// Time stepping of the finite-element engine (docs/fe-engine.md): the 10-DOF
// Newton-Euler vehicle (vehicle/direct_vehicle.h) moving at v over the
// finite-element track window (fe_track.h), coupled at the four moving
// contact points x_i = x_c + L_i through the element shape functions, with
// contact compression delta_i = Z_i - z(x_i) - r(x_i) and force
//
//   linear: F_i = sH delta_i + kH delta_i',
//   Hertz:  F_i = C_H,i delta_i^{3/2} + kH delta_i' for delta_i > 0 (and
//           the sum > 0), else 0 (loss of contact; Johnson, Contact
//           Mechanics, 1985, eq. 4.23: F ~ delta^{3/2}),
//
// compression positive, pushing the rail down and the wheelset up.
//
// Newmark average acceleration (beta = 1/4, gamma = 1/2; Newmark, J. Eng.
// Mech. Div. ASCE 85, 1959) on track and
// vehicle, with delta' by the same trapezoidal rule. The track's effective
// matrix K + (2/dt) C + (4/dt^2) M is factorised once (band Cholesky,
// fe_band.h; the static and mass matrices once per start by
// Eigen::SimplicialLDLT) and only again when the window moves onto
// different support values. Each
// step solves for the track without contact forces (one back-substitution),
// then the 4 x 4 Schur complement on the contact forces: the track
// receptance N_i^T K_eff^-1 N_j from cached columns of K_eff^-1 (computed
// once per DOF that a wheel visits; the window moves in whole cells, so a
// wheel only ever visits the DOFs of two cells), the vehicle receptance
// E K_v,eff^-1 E^T, and the contact law (a 4 x 4 solve, or Newton's method
// for Hertz). No dense matrix of track size, no refactorisation per step.
#ifndef RAILID_FE_FE_ENGINE_H_
#define RAILID_FE_FE_ENGINE_H_

#include <array>
#include <functional>
#include <memory>

#include "railid/fe/fe_options.h"
#include "railid/fe/fe_support.h"
#include "railid/params/parameters.h"
#include "railid/vehicle/direct_vehicle.h"

namespace railid {

/// r(x): rail-top irregularity at global position x [m], positive downward.
using FeIrregularity = std::function<double(double)>;

/// The irregularity under the four wheels [m] and its time derivative
/// d r(x_i(t)) / dt [m/s] (only used at a start, with kH > 0).
struct FeWheelInput {
  std::array<double, 4> r{};
  std::array<double, 4> rate{};
};

/// r(x_c + L_i) and its forward-difference rate at speed v.
FeWheelInput WheelInput(const Parameters<double>& p,
                        double x,
                        const FeIrregularity& r);

/// The rail's state at global x: {u, du/dx, du/dt, d2u/dx dt} [m, -, m/s,
/// 1/s] (FeEngine::Start).
using FeRailField = std::function<std::array<double, 4>(double x)>;

/// C_H of F = C_H delta^{3/2} whose tangent at the static load F0 [N] is
/// sH [N/m]: sH = 3/2 C_H^{2/3} F0^{1/3}, C_H = (2 sH / 3)^{3/2} / F0^{1/2}
/// [N/m^{3/2}].
double HertzConstant(double sH, double static_load);

/// Static equilibrium of the FE model (no inertia, no damping).
struct FeStaticState {
  std::array<double, 4> contact_force;    ///< F_i [N]
  std::array<double, 4> rail_deflection;  ///< z(x_i) [m]
  VehicleVector<double> coordinates;      ///< q [m, rad]
};

class FeEngine {
 public:
  /// `plan` from PlanFeDiscretisation (or edited: convergence studies).
  /// C_H of the Hertz law comes from the vehicle's static wheel loads.
  FeEngine(const Parameters<double>& p,
           const FeSupport& support,
           const FeDiscretisation& plan);
  ~FeEngine();
  FeEngine(const FeEngine&) = delete;
  FeEngine& operator=(const FeEngine&) = delete;

  /// Static equilibrium with the carbody centre at x [m] on the rail r
  /// (contact springs included, Newton's method for Hertz).
  FeStaticState SolveStatic(double x, const FeWheelInput& r);
  FeStaticState SolveStatic(double x, const FeIrregularity& r);

  /// Starts at rest in the static equilibrium at x (time 0).
  void StartStatic(double x, const FeWheelInput& r);
  void StartStatic(double x, const FeIrregularity& r);

  /// Starts from a given state: vehicle q, q' and the rail field (support
  /// DOFs of discrete seats at rest); accelerations from the equations of
  /// motion.
  void Start(double x,
             const VehicleVector<double>& q,
             const VehicleVector<double>& dq,
             const FeRailField& field,
             const FeWheelInput& r);
  void Start(double x,
             const VehicleVector<double>& q,
             const VehicleVector<double>& dq,
             const FeRailField& field,
             const FeIrregularity& r);

  /// Advances by one time step (carbody to x + v dt); r under the wheels
  /// at the new time [m].
  void Step(const std::array<double, 4>& r);
  void Step(const FeIrregularity& r);

  double time() const;       ///< since the start [s]
  double carbody_x() const;  ///< carbody-centre position [m]
  long steps() const;        ///< steps since the start
  /// Contact forces of the last step (or the start) [N].
  const std::array<double, 4>& contact_force() const;
  /// Rail deflection at the contact points [m].
  std::array<double, 4> rail_deflection() const;
  /// Rail deflection at global x (inside the window) [m].
  double RailDeflectionAt(double x) const;
  const VehicleVector<double>& coordinates() const;     ///< q [m, rad]
  const VehicleVector<double>& velocities() const;      ///< q' [m/s, rad/s]
  const std::array<double, 4>& hertz_constant() const;  ///< C_H,i
  const FeDiscretisation& plan() const;
  int dofs() const;              ///< track DOFs of the window
  double window_length() const;  ///< [m]
  int factorisations() const;    ///< of K_eff so far
  int newton_failures() const;   ///< Hertz steps that did not converge

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace railid

#endif  // RAILID_FE_FE_ENGINE_H_
