// SPDX-License-Identifier: MIT
#include "railid/identification/record_residual.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "railid/core/check.h"
#include "railid/core/constants.h"
#include "railid/core/error.h"
#include "railid/coupled/static_solution.h"
#include "railid/identification/model_transfer.h"
#include "railid/response/fast_frf.h"

namespace railid {
namespace {

constexpr int kStencil = 6;  // Lagrange points per interpolation

// Parameters that leave the vehicle's matrices unchanged (v is in no group:
// it also sets the air drag).
bool IsTrackOrContactParameter(const FreeParameter& f) {
  if (f.index == kProfileOffsetIndex) return true;  // moves only the inputs
  const std::string group = ParameterTable()[f.index].group;
  return group == "track" || group == "contact";
}

std::string Hz(double f) {
  std::ostringstream s;
  s << f << " Hz";
  return s.str();
}

// Graded node grid on [0, f_max].
std::vector<double> NodeGrid(const ResidualOptions& o, double f_max) {
  std::vector<double> f;
  for (double x = 0.0; x < std::min(o.node_low_band_hz, f_max);
       x += o.node_low_step_hz)
    f.push_back(x);
  for (double x = std::max(o.node_low_band_hz, f.back() + o.node_low_step_hz);
       x < f_max;
       x *= o.node_ratio)
    f.push_back(x);
  f.push_back(f_max);
  return f;
}

}  // namespace

RecordResidual::~RecordResidual() = default;

RecordResidual::RecordResidual(const Dataset& dataset,
                               const std::vector<FreeParameter>& free,
                               const ResidualOptions& options)
    : dataset_(dataset), free_(free), options_(options) {
  RAILID_CHECK(
      !free_.empty() && static_cast<int>(free_.size()) <= kMaxFreeParameters,
      "free parameters: " << free_.size());
  speed_ = FindFree(free_, "v");
  offset_ = FindFree(free_, kProfileOffsetName);
  const Parameters<double>& p = dataset_.params;
  if (!(p.v > 0.0)) {
    throw InputError(dataset_.file,
                     "/params/v",
                     "0 m/s: fitting a force record needs the vehicle to "
                     "move; expected v > 0 m/s");
  }
  const ForceRecord& record = dataset_.record;
  const double fs = record.sample_rate;
  const LeadIn required = RequiredLeadIn(p, options.lead_in_tolerance);
  if (!required.stable) {
    throw InputError(dataset_.file,
                     "/params/v",
                     "the vehicle-track system of the dataset's parameters is "
                     "unstable at v (" +
                         required.limited_by +
                         " grows), so the record has no steady state to fit");
  }
  // The record itself must be covered, up to the leading wheel at the last
  // sample (the forces are causal; past the profile's end the window holds
  // the input, which only the taper's kernel sees on the last samples). The
  // lead-in is whatever the irregularity allows, up to twice the one the
  // initial parameters need (a shorter one is reported, not refused: the
  // start of the record then carries a transient of relative size
  // exp(-decay_rate lead_in)).
  RequireIrregularityCoverage(dataset_, 0.0, "the fit");
  reference_ = std::make_unique<CoupledModel>(BuildCoupledModel(p));
  const SampledProfile& profile = *dataset_.irregularity;
  const auto available = [&] {
    return (record.x0 + reference_->L[3] - profile.x_start) / p.v;
  };
  if (available() < required.seconds && options.transient_projection)
    PrepareTransient(required, options);
  lead_in_ = std::min(available() * (1.0 - 1e-12), 2.0 * required.seconds);
  lead_in_ = std::max(lead_in_, 0.0);
  transient_ = std::exp(-required.decay_rate * lead_in_);
  if (!transient_modes_.empty()) {
    // What the projection leaves: the track's part after the skip.
    transient_ = std::exp(-track_decay_ * lead_in_);
  } else if (lead_in_ < required.seconds) {
    std::ostringstream note;
    note.precision(3);
    note << "the irregularity allows a lead-in of " << lead_in_
         << " s; at the initial parameters " << required.seconds
         << " s are needed for a start-up transient below "
         << options.lead_in_tolerance << " (" << required.limited_by
         << "): the first samples carry a transient of about "
         << std::exp(-required.decay_rate * lead_in_) << " of the response";
    notes_.push_back(note.str());
  }
  // Say so when the profile ends inside the window's lead-out: the last
  // samples then see the held extension, not rail (nothing is dropped).
  const double past_lead =
      profile.x_end() -
      (record.x0 + p.v * record.duration() + reference_->L[0]);
  const double lead_out_m = p.v * SynthesisLeadOut(fs, options.oversampling);
  if (past_lead < lead_out_m) {
    std::ostringstream note;
    note.precision(3);
    note << "the irregularity ends " << std::max(past_lead, 0.0)
         << " m past the leading wheel's last position, inside the "
         << lead_out_m
         << " m the anti-aliasing taper reaches: past its end the model "
            "holds r, which changes the last samples of the leading wheels "
            "(a few per cent of the dynamic force at the last one; "
            "docs/forced-response.md, \"The end of the record\")";
    notes_.push_back(note.str());
  }
  SynthesisOptions synthesis;
  synthesis.sample_rate = fs;
  synthesis.samples = record.size();
  synthesis.lead_in = lead_in_;
  synthesis.oversampling = options.oversampling;
  synthesis.coverage_end = profile.x_end();
  window_ = std::make_unique<RecordWindow>(
      *reference_, profile, record.x0, synthesis);
  if (profile.interpolation == ProfileInterpolation::kBandLimited)
    band_limited_ = std::make_unique<BandLimitedProfile>(profile);

  // Band: inside (0, exact band of the record].
  const double n = static_cast<double>(record.size());
  const double f_exact = kRecordExactFraction * fs / 2.0;
  band_ = {std::max(options.band_hz[0], fs / n),
           std::min(options.band_hz[1], f_exact)};
  for (int k = static_cast<int>(std::ceil(band_[0] * n / fs));
       k <= static_cast<int>(std::floor(band_[1] * n / fs));
       ++k) {
    if (k > 0) band_bins_.push_back(k);
  }
  if (band_bins_.empty()) {
    throw InputError(dataset_.file,
                     "/fit/band_hz",
                     "the band " + Hz(options.band_hz[0]) + " - " +
                         Hz(options.band_hz[1]) +
                         " holds no frequency of the record's spectrum "
                         "(resolution " +
                         Hz(fs / n) + ", exact up to " + Hz(f_exact) + ")");
  }
  num_residuals_ = 2 * 4 * static_cast<int>(band_bins_.size());
  if (!transient_modes_.empty()) {
    transient_basis_ = std::make_unique<TransientBasis>(
        transient_modes_, band_bins_, record.size(), fs);
  }
  measured_components_.resize(num_residuals_);
  {
    SynthesisWorkspace workspace;
    BandComponents(
        record.contact_force, &workspace, measured_components_.data());
  }
  for (std::size_t b = 0; b < band_bins_.size();) {
    std::size_t e = b + 1;
    while (e < band_bins_.size() &&
           (static_cast<int>(e - b) < options.power_band_bins ||
            band_bins_[e] < options.power_band_ratio * band_bins_[b]))
      ++e;
    if (static_cast<int>(e - b) < options.power_band_bins &&
        !power_bands_.empty()) {
      power_bands_.back()[1] = static_cast<int>(e);  // short tail: merge
    } else {
      power_bands_.push_back({static_cast<int>(b), static_cast<int>(e)});
    }
    b = e;
  }
  const std::size_t bins = band_bins_.size();
  for (int i = 0; i < 4; ++i) {
    for (const auto& band : power_bands_) {
      double power = 0.0;
      for (int q = band[0]; q < band[1]; ++q) {
        const double* c = &measured_components_[2 * (i * bins + q)];
        power += c[0] * c[0] + c[1] * c[1];
      }
      if (!(power > 0.0)) {
        throw InputError(dataset_.file,
                         "/record/contact_force/" + std::to_string(i),
                         "wheel " + std::to_string(i + 1) +
                             " has no force at all in a band of the fit; "
                             "expected a record that responds to the "
                             "irregularity");
      }
      measured_log_power_.push_back(std::log(power));
    }
  }

  nodes_ = NodeGrid(options, fs / 2.0);
  if (std::all_of(free_.begin(), free_.end(), IsTrackOrContactParameter)) {
    const ContactForceEvaluator evaluator(*reference_);
    for (double f : nodes_) {
      node_S_.push_back(evaluator.WheelsetDynamicStiffness(
          std::complex<double>(0.0, 2.0 * kPi * f)));
    }
  }
  const int last = static_cast<int>(nodes_.size()) - kStencil;
  RAILID_CHECK(last >= 0, "too few nodes");
  for (std::size_t k = 0; k < window_->active_bins(); ++k) {
    const double f = window_->frequency(k);
    const int j =
        static_cast<int>(std::upper_bound(nodes_.begin(), nodes_.end(), f) -
                         nodes_.begin()) -
        1;
    const int s = std::clamp(j - kStencil / 2 + 1, 0, last);
    std::array<double, kStencil> w;
    for (int a = 0; a < kStencil; ++a) {
      double l = 1.0;
      for (int b = 0; b < kStencil; ++b) {
        if (b != a) l *= (f - nodes_[s + b]) / (nodes_[s + a] - nodes_[s + b]);
      }
      w[a] = l;
    }
    stencil_.push_back(s);
    weights_.push_back(w);
  }
}

Parameters<double> RecordResidual::ParametersAt(const double* u) const {
  return ApplyFree<double>(dataset_.params, free_, u);
}

std::unique_ptr<SynthesisWorkspace> RecordResidual::Acquire() const {
  std::lock_guard<std::mutex> lock(pool_mutex_);
  if (pool_.empty()) return std::make_unique<SynthesisWorkspace>();
  std::unique_ptr<SynthesisWorkspace> workspace = std::move(pool_.back());
  pool_.pop_back();
  return workspace;
}

void RecordResidual::Release(
    std::unique_ptr<SynthesisWorkspace> workspace) const {
  std::lock_guard<std::mutex> lock(pool_mutex_);
  pool_.push_back(std::move(workspace));
}

bool RecordResidual::NodeValues(const Parameters<double>& p,
                                std::vector<Eigen::Matrix4cd>* node_H) const {
  const ContactForceEvaluator evaluator(BuildCoupledModel(p));
  return evaluator.EvaluateSweep(nodes_, node_H);
}

void RecordResidual::Synthesize(
    std::initializer_list<Term> terms,
    SynthesisWorkspace* workspace,
    std::array<std::vector<double>, 4>* dynamic) const {
  Eigen::Matrix4cd H;
  window_->ApplySpectrum(
      [&](std::size_t k, Eigen::Vector4cd* F) {
        const int s = stencil_[k];
        const std::array<double, kStencil>& w = weights_[k];
        F->setZero();
        for (const Term& term : terms) {
          const std::vector<Eigen::Matrix4cd>& node_H = *term.node_H;
          H = w[0] * node_H[s];
          for (int a = 1; a < kStencil; ++a) H += w[a] * node_H[s + a];
          for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j)
              (*F)(i) += H(i, j) * (*term.inputs)[j][k];
        }
      },
      dynamic,
      workspace);
}

const WheelSpectra& RecordResidual::InputsAt(
    const double* u,
    WheelSpectra* inputs,
    WheelSpectra* d_speed,
    WheelSpectra* d_offset,
    SynthesisWorkspace* workspace) const {
  if (speed_ < 0 && offset_ < 0) return window_->inputs();
  const double v =
      speed_ < 0 ? dataset_.params.v : free_[speed_].Value(u[speed_]);
  // The derivatives times dp/du of the normalised unknown.
  const bool sv = d_speed != nullptr && speed_ >= 0;
  const bool so = d_offset != nullptr && offset_ >= 0;
  InputsFor(v,
            ProfileOffsetAt(free_, u),
            {sv ? free_[speed_].Slope(u[speed_]) : 0.0,
             so ? free_[offset_].Slope(u[offset_]) : 0.0},
            inputs,
            sv ? d_speed : nullptr,
            so ? d_offset : nullptr,
            workspace);
  return *inputs;
}

void RecordResidual::InputsFor(double v,
                               double dx,
                               std::array<double, 2> scale,
                               WheelSpectra* inputs,
                               WheelSpectra* d_speed,
                               WheelSpectra* d_offset,
                               SynthesisWorkspace* workspace) const {
  const SampledProfile& profile = *dataset_.irregularity;
  const double x0 = dataset_.record.x0;
  const std::array<double, 4>& L = reference_->L;
  if (band_limited_ != nullptr) {
    TransformBandLimitedInputs(*window_,
                               *band_limited_,
                               x0,
                               v,
                               dx,
                               L,
                               scale[0],
                               scale[1],
                               inputs,
                               d_speed,
                               d_offset,
                               workspace);
    return;
  }
  // r_j(t) = r(x0 + v t + L_j - dx), held at the profile's ends (the
  // coverage check keeps the record itself inside it at the initial values).
  const auto position = [&](int j, double t) {
    return std::clamp(x0 + v * t + L[j] - dx, profile.x_start, profile.x_end());
  };
  window_->TransformInputs(
      [&](int j, double t) { return EvaluateProfile(profile, position(j, t)); },
      inputs,
      workspace);
  // d r_j / d v = t r'(x), d r_j / d dx = -r'(x) (ProfileSlope is 0 where
  // the position is held).
  if (d_speed != nullptr) {
    window_->TransformInputs(
        [&](int j, double t) {
          return scale[0] * t * ProfileSlope(profile, position(j, t));
        },
        d_speed,
        workspace);
  }
  if (d_offset != nullptr) {
    window_->TransformInputs(
        [&](int j, double t) {
          return -scale[1] * ProfileSlope(profile, position(j, t));
        },
        d_offset,
        workspace);
  }
}

bool RecordResidual::ModelComponentsFor(const Parameters<double>& p,
                                        double input_speed,
                                        double offset,
                                        std::vector<double>* components) const {
  std::vector<Eigen::Matrix4cd> node_H;
  if (!NodeValues(p, &node_H)) return false;
  std::unique_ptr<SynthesisWorkspace> workspace = Acquire();
  WheelSpectra inputs;
  InputsFor(
      input_speed, offset, {}, &inputs, nullptr, nullptr, workspace.get());
  std::array<std::vector<double>, 4> dynamic;
  Synthesize({{&node_H, &inputs}}, workspace.get(), &dynamic);
  components->resize(num_residuals_);
  BandComponents(dynamic, workspace.get(), components->data());
  Release(std::move(workspace));
  return true;
}

void RecordResidual::BandComponents(
    const std::array<std::vector<double>, 4>& dynamic,
    SynthesisWorkspace* workspace,
    double* out) const {
  const double scale =
      std::sqrt(2.0 / static_cast<double>(dataset_.record.size()));
  const std::size_t bins = band_bins_.size();
  // Wheels in pairs: a Bluestein length (a record of any length n) then
  // costs one complex transform per two wheels.
  std::array<std::vector<std::complex<double>>, 4>& spectrum =
      workspace->spectrum;
  workspace->fft.Forward(dynamic[0], dynamic[1], &spectrum[0], &spectrum[1]);
  workspace->fft.Forward(dynamic[2], dynamic[3], &spectrum[2], &spectrum[3]);
  for (int i = 0; i < 4; ++i) {
    for (std::size_t b = 0; b < bins; ++b) {
      out[2 * (i * bins + b)] = scale * spectrum[i][band_bins_[b]].real();
      out[2 * (i * bins + b) + 1] = scale * spectrum[i][band_bins_[b]].imag();
    }
  }
}

// Instantiated in two translation units (record_residual_jet_narrow.cc: N
// = 0..4, record_residual_jet_wide.cc: 5..8, from record_residual_jet.h):
// each is a large instantiation of the model transfer, and apart they
// compile in parallel and in less memory. One unit per width would cost
// twice the CPU time (measured, docs/performance.md "Build time").
#define RAILID_RECORD_RESIDUAL_WIDTH(N)                    \
  extern template bool RecordResidual::ModelComponents<N>( \
      const double*, std::vector<double>*, std::vector<double>*) const;
RAILID_RECORD_RESIDUAL_WIDTH(0)
RAILID_RECORD_RESIDUAL_WIDTH(1)
RAILID_RECORD_RESIDUAL_WIDTH(2)
RAILID_RECORD_RESIDUAL_WIDTH(3)
RAILID_RECORD_RESIDUAL_WIDTH(4)
RAILID_RECORD_RESIDUAL_WIDTH(5)
RAILID_RECORD_RESIDUAL_WIDTH(6)
RAILID_RECORD_RESIDUAL_WIDTH(7)
RAILID_RECORD_RESIDUAL_WIDTH(8)
#undef RAILID_RECORD_RESIDUAL_WIDTH

bool RecordResidual::ModelComponentsAnyN(const double* u,
                                         std::vector<double>* value,
                                         std::vector<double>* lanes) const {
  switch (lanes == nullptr ? 0 : free_.size()) {
    case 0: {
      std::vector<double> none;
      return ModelComponents<0>(u, value, &none);
    }
    case 1:
      return ModelComponents<1>(u, value, lanes);
    case 2:
      return ModelComponents<2>(u, value, lanes);
    case 3:
      return ModelComponents<3>(u, value, lanes);
    case 4:
      return ModelComponents<4>(u, value, lanes);
    case 5:
      return ModelComponents<5>(u, value, lanes);
    case 6:
      return ModelComponents<6>(u, value, lanes);
    case 7:
      return ModelComponents<7>(u, value, lanes);
    case 8:
      return ModelComponents<8>(u, value, lanes);
    default:
      RAILID_CHECK(false, "free parameters: " << free_.size());
  }
  return false;
}

bool RecordResidual::Evaluate(const double* u,
                              double* residuals,
                              double* jacobian,
                              ResidualKind kind) const {
  std::vector<double> model, lanes;
  if (!ModelComponentsAnyN(u, &model, jacobian ? &lanes : nullptr))
    return false;
  const int n = num_parameters();
  for (double x : model)
    if (!std::isfinite(x)) return false;
  for (double x : lanes)
    if (!std::isfinite(x)) return false;
  if (kind == ResidualKind::kRecord) {
    for (int r = 0; r < num_residuals_; ++r)
      residuals[r] = measured_components_[r] - model[r];
    if (transient_basis_) ProjectTransient(residuals, &lanes);
    if (jacobian != nullptr) {
      for (int r = 0; r < num_residuals_; ++r)
        for (int m = 0; m < n; ++m)
          jacobian[r * n + m] = -lanes[m * num_residuals_ + r];
    }
    return true;
  }
  // kBandPower: e = log P_meas - log P_model, de = -dP_model / P_model.
  const std::size_t bins = band_bins_.size();
  const std::size_t bands = power_bands_.size();
  for (int i = 0; i < 4; ++i) {
    for (std::size_t b = 0; b < bands; ++b) {
      double power = 0.0;
      std::array<double, kMaxFreeParameters> d{};
      for (int q = power_bands_[b][0]; q < power_bands_[b][1]; ++q) {
        const std::size_t r = 2 * (i * bins + q);
        power += model[r] * model[r] + model[r + 1] * model[r + 1];
        if (jacobian != nullptr) {
          for (int m = 0; m < n; ++m) {
            d[m] += 2.0 * (model[r] * lanes[m * num_residuals_ + r] +
                           model[r + 1] * lanes[m * num_residuals_ + r + 1]);
          }
        }
      }
      if (!(power > 0.0)) return false;
      const std::size_t row = i * bands + b;
      residuals[row] = measured_log_power_[row] - std::log(power);
      if (jacobian != nullptr)
        for (int m = 0; m < n; ++m) jacobian[row * n + m] = -d[m] / power;
    }
  }
  return true;
}

std::array<std::vector<double>, 4> RecordResidual::ModelRecord(
    const double* u) const {
  const Parameters<double> p = ParametersAt(u);
  std::vector<Eigen::Matrix4cd> value;
  RAILID_CHECK(NodeValues(p, &value), "track roots not valid on the nodes");
  std::array<std::vector<double>, 4> forces;
  SynthesisWorkspace workspace;
  WheelSpectra moved;
  const WheelSpectra& inputs =
      InputsAt(u, &moved, nullptr, nullptr, &workspace);
  Synthesize({{&value, &inputs}}, &workspace, &forces);
  const StaticSolution<double> statics = SolveStaticDirect(p);
  for (int i = 0; i < 4; ++i)
    for (double& x : forces[i]) x += statics.contact_force[i];
  if (transient_basis_) {
    // The start-up transient the fit estimated (its modal amplitudes).
    std::vector<double> model_components;
    RAILID_CHECK(ModelComponentsAnyN(u, &model_components, nullptr),
                 "model not defined at the estimate");
    const std::size_t block = 2 * band_bins_.size();
    for (int i = 0; i < 4; ++i) {
      std::vector<double> r(block);
      for (std::size_t c = 0; c < block; ++c)
        r[c] = measured_components_[i * block + c] -
               model_components[i * block + c];
      const std::vector<double> t = transient_basis_->Fitted(r.data());
      for (std::size_t k = 0; k < forces[i].size(); ++k) forces[i][k] += t[k];
    }
  }
  return forces;
}

}  // namespace railid
