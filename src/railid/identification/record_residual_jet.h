// SPDX-License-Identifier: MIT
// RecordResidual::ModelComponents<N>, the Jet kernel of the record residual,
// for the files that instantiate it: record_residual_jet_narrow.cc and
// record_residual_jet_wide.cc (record_residual.cc declares the
// instantiations). Private to identification/.
#ifndef RAILID_IDENTIFICATION_RECORD_RESIDUAL_JET_H_
#define RAILID_IDENTIFICATION_RECORD_RESIDUAL_JET_H_

#include <array>
#include <memory>
#include <vector>

#include "railid/identification/model_transfer.h"
#include "railid/identification/record_residual.h"

namespace railid {

template <int N>
bool RecordResidual::ModelComponents(
    const double* u,
    std::vector<double>* value_components,
    std::vector<double>* lane_components) const {
  const std::size_t nodes = nodes_.size();
  std::vector<Eigen::Matrix4cd> value(nodes);
  std::array<std::vector<Eigen::Matrix4cd>, (N > 0 ? N : 1)> lanes;
  if constexpr (N == 0) {
    if (!NodeValues(ParametersAt(u), &value)) return false;
  } else {
    using Jet = ceres::Jet<double, N>;
    std::array<Jet, N> uj;
    for (int m = 0; m < N; ++m) uj[m] = Jet(u[m], m);
    const Parameters<Jet> p = ApplyFree<Jet>(dataset_.params, free_, uj.data());
    const DirectVehicle<Jet> vehicle = AssembleDirectVehicle(p);
    for (auto& lane : lanes) lane.resize(nodes);
    Transfer4<Jet> H;
    for (std::size_t q = 0; q < nodes; ++q) {
      const bool ok =
          node_S_.empty()
              ? ContactForceMatrixT(p, vehicle, *reference_, nodes_[q], &H)
              : ContactForceMatrixFixedVehicleT(
                    p, node_S_[q], *reference_, nodes_[q], &H);
      if (!ok) return false;
      for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 4; ++j) {
          value[q](i, j) = {H[i][j].re.a, H[i][j].im.a};
          for (int m = 0; m < N; ++m)
            lanes[m][q](i, j) = {H[i][j].re.v[m], H[i][j].im.v[m]};
        }
      }
    }
  }
  std::unique_ptr<SynthesisWorkspace> workspace = Acquire();
  WheelSpectra moved, d_speed, d_offset;
  const WheelSpectra& inputs =
      InputsAt(u, &moved, N > 0 ? &d_speed : nullptr,
               N > 0 ? &d_offset : nullptr, workspace.get());
  std::array<std::vector<double>, 4> dynamic;
  Synthesize({{&value, &inputs}}, workspace.get(), &dynamic);
  value_components->resize(num_residuals_);
  BandComponents(dynamic, workspace.get(), value_components->data());
  lane_components->resize(static_cast<std::size_t>(N) * num_residuals_);
  for (int m = 0; m < N; ++m) {
    // d(H R) = dH R + H dR: the speed moves both, the offset only R.
    if (m == speed_) {
      Synthesize({{&lanes[m], &inputs}, {&value, &d_speed}},
                 workspace.get(), &dynamic);
    } else if (m == offset_) {
      Synthesize({{&value, &d_offset}}, workspace.get(), &dynamic);
    } else {
      Synthesize({{&lanes[m], &inputs}}, workspace.get(), &dynamic);
    }
    BandComponents(
        dynamic, workspace.get(), lane_components->data() + m * num_residuals_);
  }
  Release(std::move(workspace));
  return true;
}

}  // namespace railid

#endif  // RAILID_IDENTIFICATION_RECORD_RESIDUAL_JET_H_
