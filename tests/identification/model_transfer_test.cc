// SPDX-License-Identifier: MIT
// The two Jet formulations of the contact-force matrix: the 14 x 14 block
// system (ContactForceMatrixT) and its Schur complement on the contact
// forces with the vehicle's wheelset dynamic stiffness
// (ContactForceMatrixFixedVehicleT) give the same values and the same
// derivative lanes, and both agree with the double-precision 14 x 14
// solve of response/frf.h.
#include "railid/identification/model_transfer.h"

#include <gtest/gtest.h>

#include "railid/identification/free_parameters.h"
#include "railid/io/params_json.h"
#include "railid/response/fast_frf.h"
#include "railid/response/frf.h"

namespace railid {
namespace model_transfer_test {

// Relative max-norm agreement of two formulations in double precision; the
// block system is equilibrated, the 4 x 4 one is not, so a few digits of
// the ~1e16 condition of the contact spring against the track are lost.
constexpr double kFormulationTolerance = 1e-9;

TEST(ContactForceMatrixFixedVehicle, EqualsTheBlockSystemWithItsDerivatives) {
  Parameters<double> p = LoadParametersFile(
      RAILID_SOURCE_DIR "/datasets/params/manchester_ballasted.json");
  p.contact.kH = 5e4;
  const std::vector<FreeParameter> free =
      MakeFreeParameters({"s", "k", "sH", "kH"}, {}, p, "", "");
  using Jet = ceres::Jet<double, 4>;
  std::array<Jet, 4> u;
  for (int m = 0; m < 4; ++m)
    u[m] = Jet(free[m].Normalised(ParameterByIndex(p, free[m].index)), m);
  const Parameters<Jet> pj = ApplyFree<Jet>(p, free, u.data());
  const CoupledModel model = BuildCoupledModel(p);
  const DirectVehicle<Jet> vehicle = AssembleDirectVehicle(pj);
  const ContactForceEvaluator evaluator(model);
  for (double f : {0.05, 0.7, 3.0, 11.5, 45.0, 120.0, 700.0, 1000.0}) {
    SCOPED_TRACE(f);
    Transfer4<Jet> block, schur;
    ASSERT_TRUE(ContactForceMatrixT(pj, vehicle, model, f, &block));
    const Eigen::Matrix4cd S = evaluator.WheelsetDynamicStiffness(
        std::complex<double>(0.0, 2.0 * M_PI * f));
    ASSERT_TRUE(ContactForceMatrixFixedVehicleT(pj, S, model, f, &schur));
    const Eigen::Matrix4cd reference = ContactForceMatrix(model, f);
    double scale = 0.0;
    std::array<double, 4> lane_scale{};
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) {
        scale = std::max(scale, std::abs(reference(i, j)));
        for (int m = 0; m < 4; ++m) {
          lane_scale[m] =
              std::max(lane_scale[m],
                       std::hypot(block[i][j].re.v[m], block[i][j].im.v[m]));
        }
      }
    }
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) {
        const std::complex<double> b(block[i][j].re.a, block[i][j].im.a);
        const std::complex<double> s(schur[i][j].re.a, schur[i][j].im.a);
        EXPECT_LE(std::abs(b - reference(i, j)), kFormulationTolerance * scale);
        EXPECT_LE(std::abs(s - reference(i, j)), kFormulationTolerance * scale);
        for (int m = 0; m < 4; ++m) {
          const double d =
              std::hypot(block[i][j].re.v[m] - schur[i][j].re.v[m],
                         block[i][j].im.v[m] - schur[i][j].im.v[m]);
          EXPECT_LE(d, kFormulationTolerance * lane_scale[m])
              << free[m].name << " H" << i + 1 << j + 1;
        }
      }
    }
  }
}

}  // namespace model_transfer_test
}  // namespace railid
