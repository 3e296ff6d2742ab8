// SPDX-License-Identifier: MIT
#include "railid/design/algorithms.h"

#include "railid/design/nlopt_algorithm.h"

namespace railid {
namespace {

const TuneAlgorithm kAlgorithms[] = {
    {"GN_ISRES", nlopt::GN_ISRES, true},
    {"GN_DIRECT_L", nlopt::GN_DIRECT_L, false},
    {"GN_CRS2_LM", nlopt::GN_CRS2_LM, false},
    {"LN_COBYLA", nlopt::LN_COBYLA, true},
    {"LN_BOBYQA", nlopt::LN_BOBYQA, false},
};

}  // namespace

const TuneAlgorithm* FindTuneAlgorithm(const std::string& name) {
  for (const TuneAlgorithm& a : kAlgorithms) {
    if (name == a.name) return &a;
  }
  return nullptr;
}

bool KnownAlgorithm(const std::string& name, bool* handles_constraints) {
  const TuneAlgorithm* a = FindTuneAlgorithm(name);
  if (a == nullptr) return false;
  *handles_constraints = a->constraints;
  return true;
}

}  // namespace railid
