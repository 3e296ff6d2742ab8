// SPDX-License-Identifier: MIT
// The registration stages of Fit (fit_stages.h; registration.h).
#include <cstdio>

#include "railid/identification/fit_stages.h"

namespace railid::fit_internal {

void RunRegistrationSearch(const RecordResidual& residual,
                           const FitOptions& options,
                           std::vector<double>* u,
                           RegistrationStage* stage) {
  const int speed = residual.speed_index();
  const int offset = residual.offset_index();
  if (speed < 0 && offset < 0) return;
  const std::vector<FreeParameter>& free = residual.free();
  const Parameters<double> p = residual.ParametersAt(u->data());
  RegistrationOptions search;
  search.speed = speed < 0 ? std::array<double, 2>{p.v, p.v}
                           : std::array<double, 2>{free[speed].lower,
                                                   free[speed].upper};
  search.base_offset_m = 0.0;
  search.offset_m = offset < 0 ? std::array<double, 2>{0.0, 0.0}
                               : std::array<double, 2>{free[offset].lower,
                                                       free[offset].upper};
  stage->search = SearchRegistration(residual, p, 0.0, search);
  stage->ran = true;
  if (speed >= 0) (*u)[speed] = free[speed].Normalised(stage->search.speed);
  if (offset >= 0)
    (*u)[offset] = free[offset].Normalised(stage->search.offset_m);
  if (options.progress) {
    char line[200];
    std::snprintf(line,
                  sizeof line,
                  "registration: %d speeds x %d lags, best v = %.6g m/s, "
                  "dx_irregularity = %+.4f m (correlation %.3f; %.3f at the "
                  "dataset's v and offset 0)",
                  stage->search.speeds,
                  stage->search.lags,
                  stage->search.speed,
                  stage->search.offset_m,
                  stage->search.correlation,
                  stage->search.correlation_zero);
    options.progress(line);
  }
}

RegistrationSearch CheckRegistration(const RecordResidual& residual,
                                     const std::vector<double>& u,
                                     double sigma) {
  const Parameters<double> p = residual.ParametersAt(u.data());
  RegistrationOptions search;
  search.speed = {p.v * (1.0 - kSpeedRange), p.v * (1.0 + kSpeedRange)};
  search.base_offset_m = ProfileOffsetAt(residual.free(), u.data());
  search.offset_m = {-kProfileOffsetRange, kProfileOffsetRange};
  return SearchRegistration(residual, p, sigma, search);
}

}  // namespace railid::fit_internal
