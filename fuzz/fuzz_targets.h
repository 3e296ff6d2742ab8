// SPDX-License-Identifier: MIT
// The fuzz targets' entry functions (docs/hardening.md). Each feeds the bytes
// to one loader's text entry point and catches railid::InputError only: any
// other exception (an nlohmann::json exception, std::out_of_range, a failed
// RAILID_CHECK, a broken round trip) escapes and is a finding. The libFuzzer
// programs (fuzzer_main.cc) and the corpus regression test
// (tests/fuzz/fuzz_corpus_test.cc) call the same functions.
#ifndef RAILID_FUZZ_FUZZ_TARGETS_H_
#define RAILID_FUZZ_FUZZ_TARGETS_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace railid {
namespace fuzz {

/// One target: its name (the folder under fuzz/corpus/) and entry function.
struct FuzzTarget {
  const char* name;
  /// True when the input loaded (for the csv target: when one of its
  /// readers accepted it), false when it was rejected with an InputError;
  /// anything else escaping is a finding.
  bool (*run)(const std::uint8_t* data, std::size_t size);
};

/// Every target, in a fixed order.
const std::vector<FuzzTarget>& FuzzTargets();

/// The target called `name`, or nullptr.
const FuzzTarget* FindFuzzTarget(const std::string& name);

}  // namespace fuzz
}  // namespace railid

#endif  // RAILID_FUZZ_FUZZ_TARGETS_H_
