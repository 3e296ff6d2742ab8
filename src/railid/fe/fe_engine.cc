// SPDX-License-Identifier: MIT
// Newmark time stepping of the vehicle on the finite-element track window
// with the Schur complement on the four contact forces (fe_engine.h).
#include "railid/fe/fe_engine.h"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <vector>

#include "railid/core/check.h"
#include "railid/fe/fe_band.h"
#include "railid/fe/fe_track.h"

namespace railid {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;
using Solver = Eigen::
    SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::NaturalOrdering<int>>;
using Matrix4d = Eigen::Matrix4d;
using Vector4d = Eigen::Vector4d;

// Newton's method for the Hertz contact: iterations and tolerance on the
// compression update relative to the static compression.
constexpr int kMaxNewtonIterations = 60;
constexpr double kNewtonTolerance = 1e-10;
// Forward difference for r'(x) at the start (kH > 0 only) [m].
constexpr double kSlopeStep = 1e-4;

// Static wheel loads of the vehicle alone (statically determinate: they do
// not depend on the track; a rigid rail under the contact springs).
std::array<double, 4> StaticWheelLoads(const Parameters<double>& p,
                                       const DirectVehicle<double>& veh) {
  const VehicleMatrix<double> K =
      veh.K + p.contact.sH * veh.E.transpose() * veh.E;
  const VehicleVector<double> q = K.partialPivLu().solve(veh.f);
  std::array<double, 4> out;
  for (int i = 0; i < 4; ++i) out[i] = p.contact.sH * (veh.E * q)(i);
  return out;
}

FeWindowLayout MakeLayout(const Parameters<double>& p,
                          const FeDiscretisation& plan,
                          double* local_ref) {
  const std::array<double, 4> L = Derive(p).L;
  const double h = plan.element_size;
  const int m = plan.elements_per_cell;
  const double cell = m * h;
  // The carbody sits at local [local_ref, local_ref + cell): the rear wheel
  // one margin past the rear absorber, the front one at least one margin
  // before the front absorber.
  *local_ref = plan.absorber_length + plan.margin - L[3];
  const double needed =
      2.0 * plan.absorber_length + 2.0 * plan.margin + (L[0] - L[3]) + cell;
  FeWindowLayout layout;
  layout.element_size = h;
  layout.nodes_per_cell = m;
  layout.cells = static_cast<int>(std::ceil((needed + h) / cell)) + 1;
  layout.absorber_length = plan.absorber_length;
  layout.absorber_damping = plan.absorber_damping;
  return layout;
}

}  // namespace

double HertzConstant(double sH, double static_load) {
  RAILID_CHECK(sH > 0.0 && static_load > 0.0,
               "sH " << sH << ", F0 " << static_load);
  return std::pow(2.0 * sH / 3.0, 1.5) / std::sqrt(static_load);
}

struct FeEngine::Impl {
  Impl(const Parameters<double>& params,
       const FeSupport& support,
       const FeDiscretisation& discretisation)
      : p(params),
        plan(discretisation),
        veh(AssembleDirectVehicle(params)),
        L(Derive(params).L),
        track(params, support, MakeLayout(params, discretisation, &local_ref)) {
    dt = plan.time_step;
    RAILID_CHECK(dt > 0.0, "time step " << dt);
    a0 = 4.0 / (dt * dt);
    a1 = 2.0 / dt;
    a2 = 4.0 / dt;
    const VehicleMatrix<double> Kv = veh.K + a1 * veh.C + a0 * veh.M;
    Kv_inv = Kv.inverse();
    Kv_inv_Et = Kv_inv * veh.E.transpose();
    Av = veh.E * Kv_inv_Et;
    const std::array<double, 4> loads = StaticWheelLoads(p, veh);
    compression_scale = 0.0;
    for (int i = 0; i < 4; ++i) {
      RAILID_CHECK(loads[i] > 0.0, "static wheel load " << loads[i]);
      hertz[i] = HertzConstant(p.contact.sH, loads[i]);
      compression_scale =
          std::max(compression_scale, 1.5 * loads[i] / p.contact.sH);
    }
    const int n = track.dofs();
    for (Eigen::VectorXd* x : {&u, &ud, &udd, &rhs, &tmp, &work}) x->setZero(n);
  }

  // Places the window for the carbody at x and factorises its matrices.
  void PlaceWindow(double x) {
    first_node = track.FirstNodeFor(x, local_ref);
    signature = track.Signature(first_node);
    Refactor();
  }

  void Refactor() {
    track.Assemble(first_node, &M, &C, &K);
    const SparseMatrix Keff = K + a1 * C + a0 * M;
    if (bandwidth < 0) bandwidth = HalfBandwidth(Keff);
    Mb = FeBandMatrix(M, bandwidth);
    Cb = FeBandMatrix(C, bandwidth);
    solver.Factorize(FeBandMatrix(Keff, bandwidth));
    columns.assign(track.dofs(), Eigen::VectorXd());
    ++factorisations;
  }

  // Moves the window in whole cells so that the carbody stays at local
  // [local_ref, local_ref + cell); refactorises only for new values.
  void FollowVehicle(double x) {
    const long n0 = track.FirstNodeFor(x, local_ref);
    if (n0 == first_node) return;
    const long cells = (n0 - first_node) / track.layout().nodes_per_cell;
    RAILID_CHECK(cells > 0 && cells < track.layout().cells,
                 "window moved by " << cells << " cells in one step");
    const int n = track.dofs();
    const int shift = static_cast<int>(cells) * track.dofs_per_cell();
    for (Eigen::VectorXd* x_ : {&u, &ud, &udd}) {
      Eigen::VectorXd& v = *x_;
      for (int k = 0; k + shift < n; ++k) v(k) = v(k + shift);
      v.tail(shift).setZero();                       // undisturbed track ahead
      for (int d : track.ClampedDofs()) v(d) = 0.0;  // the new rear end
    }
    first_node = n0;
    std::vector<int> s = track.Signature(first_node);
    if (s != signature) {
      signature = std::move(s);
      Refactor();
    }
  }

  const Eigen::VectorXd& Column(int dof) {
    Eigen::VectorXd& c = columns[dof];
    if (c.size() == 0) {
      c.setZero(track.dofs());
      c(dof) = 1.0;
      solver.SolveInPlace(&c);
    }
    return c;
  }

  void LocateWheels(double x) {
    for (int i = 0; i < 4; ++i) points[i] = track.Locate(first_node, x + L[i]);
  }

  double At(const FePoint& pt, const Eigen::VectorXd& field) const {
    double z = 0.0;
    for (int a = 0; a < 4; ++a) z += pt.shape(a) * field(pt.dofs[a]);
    return z;
  }
  // Rail deflection under wheel i: the interpolant plus the element's own
  // deflection under the wheel's force.
  double RailUnder(int i, const Eigen::VectorXd& field) const {
    return At(points[i], field) + points[i].flexibility * F[i];
  }
  double SlopeAt(const FePoint& pt, const Eigen::VectorXd& field) const {
    double z = 0.0;
    for (int a = 0; a < 4; ++a) z += pt.slope(a) * field(pt.dofs[a]);
    return z;
  }

  // Contact law at compression d and rate dd; *tangent = dF/d delta for
  // the trapezoidal rate (d dd / d delta = 2 / dt).
  double Law(int i, double d, double dd, double* tangent) const {
    const double kH = p.contact.kH;
    if (plan.contact == FeContactLaw::kLinear) {
      if (tangent) *tangent = p.contact.sH + a1 * kH;
      return p.contact.sH * d + kH * dd;
    }
    if (d > 0.0) {
      const double root = std::sqrt(d);
      const double value = hertz[i] * d * root + kH * dd;
      if (value > 0.0) {
        if (tangent) *tangent = 1.5 * hertz[i] * root + a1 * kH;
        return value;
      }
    }
    if (tangent) *tangent = 0.0;
    return 0.0;
  }

  // Static solution for the window at x; fills u with the rail field.
  FeStaticState Static(double x, const FeWheelInput& in) {
    PlaceWindow(x);
    LocateWheels(x);
    Solver statics;
    statics.compute(K);
    RAILID_CHECK(statics.info() == Eigen::Success, "K not factorised");
    std::array<Eigen::VectorXd, 4> w;
    Matrix4d G;
    for (int j = 0; j < 4; ++j) {
      work.setZero();
      for (int b = 0; b < 4; ++b) work(points[j].dofs[b]) += points[j].shape(b);
      w[j] = statics.solve(work);
    }
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) G(i, j) = At(points[i], w[j]);
      G(i, i) += points[i].flexibility;
    }
    Vector4d rr;
    for (int i = 0; i < 4; ++i) rr(i) = in.r[i];
    // [Kv, E^T; -D E, I + D G] [q; F] = [f; -D r] (linear, D = sH), then
    // Newton for Hertz from there.
    using Matrix14 = Eigen::Matrix<double, 14, 14>;
    using Vector14 = Eigen::Matrix<double, 14, 1>;
    const double sH = p.contact.sH;
    Matrix14 A = Matrix14::Zero();
    A.topLeftCorner<10, 10>() = veh.K;
    A.topRightCorner<10, 4>() = veh.E.transpose();
    A.bottomLeftCorner<4, 10>() = -sH * veh.E;
    A.bottomRightCorner<4, 4>() = Matrix4d::Identity() + sH * G;
    Vector14 b;
    b << veh.f, -sH * rr;
    Vector14 y = A.partialPivLu().solve(b);
    if (plan.contact == FeContactLaw::kHertz) {
      for (int it = 0; it < kMaxNewtonIterations; ++it) {
        const VehicleVector<double> q = y.head<10>();
        const Vector4d F = y.tail<4>();
        const Vector4d delta = veh.E * q - G * F - rr;
        Vector4d phi, dphi;
        for (int i = 0; i < 4; ++i) {
          double t = 0.0;
          phi(i) = Law(i, delta(i), 0.0, &t);
          dphi(i) = t;
        }
        Vector14 res;
        res << veh.K * q + veh.E.transpose() * F - veh.f, F - phi;
        Matrix14 J = Matrix14::Zero();
        J.topLeftCorner<10, 10>() = veh.K;
        J.topRightCorner<10, 4>() = veh.E.transpose();
        J.bottomLeftCorner<4, 10>() = -(dphi.asDiagonal() * veh.E);
        J.bottomRightCorner<4, 4>() =
            Matrix4d::Identity() + dphi.asDiagonal() * G;
        const Vector14 step = J.partialPivLu().solve(res);
        y -= step;
        if (step.tail<4>().cwiseAbs().maxCoeff() <=
            1e-12 * phi.cwiseAbs().maxCoeff())
          break;
      }
    }
    FeStaticState out;
    out.coordinates = y.head<10>();
    u.setZero();
    for (int j = 0; j < 4; ++j) {
      out.contact_force[j] = y(10 + j);
      u += y(10 + j) * w[j];
    }
    for (int i = 0; i < 4; ++i) {
      out.rail_deflection[i] =
          At(points[i], u) + points[i].flexibility * out.contact_force[i];
    }
    return out;
  }

  // Compression, its rate, the forces and consistent accelerations of the
  // state in u, ud, q, qd at time 0.
  void FinishStart(double x, const FeWheelInput& in) {
    x_start = x;
    step_count = 0;
    LocateWheels(x);
    const double v = p.v;
    const Vector4d Z = veh.E * q, dZ = veh.E * qd;
    for (int i = 0; i < 4; ++i) {
      const double ri = in.r[i];
      // delta = d - b F(delta): increasing and convex in delta, so Newton's
      // method from delta = d converges monotonically.
      const double d = Z(i) - At(points[i], u) - ri;
      const double b = points[i].flexibility;
      delta_rate(i) = dZ(i) - At(points[i], ud) - v * SlopeAt(points[i], u);
      delta_rate(i) -= in.rate[i];
      double dl = d;
      for (int it = 0; it < kMaxNewtonIterations; ++it) {
        double tangent = 0.0;
        const double f = Law(i, dl, delta_rate(i), &tangent);
        if (plan.contact == FeContactLaw::kLinear)
          tangent = p.contact.sH;  // the rate is held fixed here
        else if (tangent > 0.0)
          tangent -= a1 * p.contact.kH;
        const double step = (dl - d + b * f) / (1.0 + b * tangent);
        dl -= step;
        if (std::abs(step) <= kNewtonTolerance * compression_scale) break;
      }
      delta(i) = dl;
      F[i] = Law(i, delta(i), delta_rate(i), nullptr);
    }
    // M udd = N F - C ud - K u;  Mv qdd = f - E^T F - Cv qd - Kv q.
    rhs = -(C * ud) - K * u;
    for (int j = 0; j < 4; ++j)
      for (int b = 0; b < 4; ++b)
        rhs(points[j].dofs[b]) += F[j] * points[j].shape(b);
    Solver mass;
    mass.compute(M);
    RAILID_CHECK(mass.info() == Eigen::Success, "M not factorised");
    udd = mass.solve(rhs);
    const Vector4d f4(F[0], F[1], F[2], F[3]);
    qdd = veh.M.partialPivLu().solve(veh.f - veh.E.transpose() * f4 -
                                     veh.C * qd - veh.K * q);
  }

  void Step(const std::array<double, 4>& r) {
    ++step_count;
    const double x = x_start + p.v * (step_count * dt);
    FollowVehicle(x);
    LocateWheels(x);
    // Track without contact forces.
    tmp = a0 * u + a2 * ud + udd;
    rhs = a1 * u + ud;
    Mb.MultiplyPair(tmp, Cb, rhs, &work);
    solver.SolveInPlace(&work);  // u_free
    Matrix4d S = Av;
    Vector4d d0;
    for (int j = 0; j < 4; ++j) {
      for (int b = 0; b < 4; ++b) {
        const Eigen::VectorXd& col = Column(points[j].dofs[b]);
        const double nj = points[j].shape(b);
        for (int i = 0; i < 4; ++i) S(i, j) += nj * At(points[i], col);
      }
      S(j, j) += points[j].flexibility;
    }
    // Vehicle without contact forces.
    const VehicleVector<double> rv =
        veh.f + veh.M * (a0 * q + a2 * qd + qdd) + veh.C * (a1 * q + qd);
    const VehicleVector<double> q_free = Kv_inv * rv;
    const Vector4d Z_free = veh.E * q_free;
    for (int i = 0; i < 4; ++i) d0(i) = Z_free(i) - At(points[i], work) - r[i];
    // delta = d0 - S F, F = law(delta, (2/dt)(delta - delta_n) - rate_n).
    Vector4d Fv, d;
    if (plan.contact == FeContactLaw::kLinear) {
      const double he = p.contact.sH + a1 * p.contact.kH;
      const Vector4d c = -p.contact.kH * (a1 * delta + delta_rate);
      Fv = (Matrix4d::Identity() + he * S).partialPivLu().solve(he * d0 + c);
      d = d0 - S * Fv;
    } else {
      d = delta;
      const auto residual = [&](const Vector4d& dd, Vector4d* f, Vector4d* t) {
        for (int i = 0; i < 4; ++i) {
          double tangent = 0.0;
          (*f)(i) =
              Law(i, dd(i), a1 * (dd(i) - delta(i)) - delta_rate(i), &tangent);
          if (t) (*t)(i) = tangent;
        }
        return Vector4d(dd - d0 + S * *f);
      };
      Vector4d t;
      Vector4d R = residual(d, &Fv, &t);
      bool converged = false;
      for (int it = 0; it < kMaxNewtonIterations && !converged; ++it) {
        const Matrix4d J = Matrix4d::Identity() + S * t.asDiagonal();
        const Vector4d step = J.partialPivLu().solve(R);
        double alpha = 1.0;
        Vector4d trial_F, trial_t, trial_R;
        for (int k = 0; k < 30; ++k) {
          trial_R = residual(d - alpha * step, &trial_F, &trial_t);
          if (trial_R.norm() <= (1.0 - 1e-4 * alpha) * R.norm()) break;
          alpha *= 0.5;
        }
        d -= alpha * step;
        Fv = trial_F;
        t = trial_t;
        R = trial_R;
        converged = alpha * step.cwiseAbs().maxCoeff() <=
                    kNewtonTolerance * compression_scale;
      }
      if (!converged) ++newton_failures;
    }
    // Track and vehicle with the contact forces.
    for (int j = 0; j < 4; ++j) {
      for (int b = 0; b < 4; ++b) {
        const double c = Fv(j) * points[j].shape(b);
        if (c != 0.0) work += c * Column(points[j].dofs[b]);
      }
    }
    const VehicleVector<double> q_new = q_free - Kv_inv_Et * Fv;
    // Newmark updates (beta = 1/4, gamma = 1/2).
    tmp = work - u;
    rhs = a0 * tmp - a2 * ud - udd;  // udd_{n+1}
    ud += (0.5 * dt) * (udd + rhs);
    udd.swap(rhs);
    u.swap(work);
    const VehicleVector<double> qdd_new = a0 * (q_new - q) - a2 * qd - qdd;
    qd += (0.5 * dt) * (qdd + qdd_new);
    qdd = qdd_new;
    q = q_new;
    delta_rate = a1 * (d - delta) - delta_rate;
    delta = d;
    for (int i = 0; i < 4; ++i) F[i] = Fv(i);
  }

  Parameters<double> p;
  FeDiscretisation plan;
  DirectVehicle<double> veh;
  std::array<double, 4> L;
  double local_ref = 0.0;
  FeTrackWindow track;
  double dt = 0.0, a0 = 0.0, a1 = 0.0, a2 = 0.0;
  VehicleMatrix<double> Kv_inv;
  Eigen::Matrix<double, kVehicleDofs, 4> Kv_inv_Et;
  Matrix4d Av;
  std::array<double, 4> hertz;
  double compression_scale = 0.0;

  long first_node = 0;
  std::vector<int> signature;
  SparseMatrix M, C, K;
  FeBandMatrix Mb, Cb;
  FeBandCholesky solver;  // of K_eff = K + (2/dt) C + (4/dt^2) M
  int bandwidth = -1;
  std::vector<Eigen::VectorXd> columns;
  int factorisations = 0;
  int newton_failures = 0;

  Eigen::VectorXd u, ud, udd, rhs, tmp, work;
  VehicleVector<double> q = VehicleVector<double>::Zero();
  VehicleVector<double> qd = VehicleVector<double>::Zero();
  VehicleVector<double> qdd = VehicleVector<double>::Zero();
  Vector4d delta = Vector4d::Zero(), delta_rate = Vector4d::Zero();
  std::array<double, 4> F{};
  std::array<FePoint, 4> points;
  double x_start = 0.0;
  long step_count = 0;
};

FeEngine::FeEngine(const Parameters<double>& p,
                   const FeSupport& support,
                   const FeDiscretisation& plan)
    : impl_(std::make_unique<Impl>(p, support, plan)) {}

FeEngine::~FeEngine() = default;

FeWheelInput WheelInput(const Parameters<double>& p,
                        double x,
                        const FeIrregularity& r) {
  const std::array<double, 4> L = Derive(p).L;
  FeWheelInput in;
  for (int i = 0; i < 4; ++i) {
    in.r[i] = r(x + L[i]);
    if (p.contact.kH != 0.0 && p.v != 0.0)
      in.rate[i] = p.v * (r(x + L[i] + kSlopeStep) - in.r[i]) / kSlopeStep;
  }
  return in;
}

FeStaticState FeEngine::SolveStatic(double x, const FeWheelInput& r) {
  return impl_->Static(x, r);
}

FeStaticState FeEngine::SolveStatic(double x, const FeIrregularity& r) {
  return SolveStatic(x, WheelInput(impl_->p, x, r));
}

void FeEngine::StartStatic(double x, const FeWheelInput& r) {
  const FeStaticState s = impl_->Static(x, r);
  impl_->q = s.coordinates;
  impl_->qd.setZero();
  impl_->ud.setZero();
  impl_->FinishStart(x, r);
}

void FeEngine::StartStatic(double x, const FeIrregularity& r) {
  StartStatic(x, WheelInput(impl_->p, x, r));
}

void FeEngine::Start(double x,
                     const VehicleVector<double>& q,
                     const VehicleVector<double>& dq,
                     const FeRailField& field,
                     const FeWheelInput& r) {
  Impl& m = *impl_;
  m.PlaceWindow(x);
  m.u.setZero();
  m.ud.setZero();
  for (int j = 0; j < m.track.nodes(); ++j) {
    const std::array<double, 4> s = field(m.track.NodeX(m.first_node + j));
    const int d = m.track.RailDof(j);
    m.u(d) = s[0];
    m.u(d + 1) = s[1];
    m.ud(d) = s[2];
    m.ud(d + 1) = s[3];
  }
  for (int d : m.track.ClampedDofs()) m.u(d) = m.ud(d) = 0.0;
  m.q = q;
  m.qd = dq;
  m.FinishStart(x, r);
}

void FeEngine::Start(double x,
                     const VehicleVector<double>& q,
                     const VehicleVector<double>& dq,
                     const FeRailField& field,
                     const FeIrregularity& r) {
  Start(x, q, dq, field, WheelInput(impl_->p, x, r));
}

void FeEngine::Step(const std::array<double, 4>& r) { impl_->Step(r); }

void FeEngine::Step(const FeIrregularity& r) {
  const Impl& m = *impl_;
  const double x = m.x_start + m.p.v * ((m.step_count + 1) * m.dt);
  std::array<double, 4> in;
  for (int i = 0; i < 4; ++i) in[i] = r(x + m.L[i]);
  impl_->Step(in);
}

double FeEngine::time() const { return impl_->step_count * impl_->dt; }
double FeEngine::carbody_x() const {
  return impl_->x_start + impl_->p.v * time();
}
long FeEngine::steps() const { return impl_->step_count; }
const std::array<double, 4>& FeEngine::contact_force() const {
  return impl_->F;
}
std::array<double, 4> FeEngine::rail_deflection() const {
  std::array<double, 4> out;
  for (int i = 0; i < 4; ++i) out[i] = impl_->RailUnder(i, impl_->u);
  return out;
}
double FeEngine::RailDeflectionAt(double x) const {
  return impl_->At(impl_->track.Locate(impl_->first_node, x), impl_->u);
}
const VehicleVector<double>& FeEngine::coordinates() const { return impl_->q; }
const VehicleVector<double>& FeEngine::velocities() const { return impl_->qd; }
const std::array<double, 4>& FeEngine::hertz_constant() const {
  return impl_->hertz;
}
const FeDiscretisation& FeEngine::plan() const { return impl_->plan; }
int FeEngine::dofs() const { return impl_->track.dofs(); }
double FeEngine::window_length() const { return impl_->track.length(); }
int FeEngine::factorisations() const { return impl_->factorisations; }
int FeEngine::newton_failures() const { return impl_->newton_failures; }

}  // namespace railid
