// SPDX-License-Identifier: MIT
// libFuzzer entry point of one target, chosen at compile time by
// RAILID_FUZZ_TARGET (fuzz/CMakeLists.txt builds one program per target).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data,
                                      std::size_t size) {
  static const railid::fuzz::FuzzTarget* const target =
      railid::fuzz::FindFuzzTarget(RAILID_FUZZ_TARGET);
  if (target == nullptr) {
    std::fprintf(stderr, "no fuzz target \"%s\"\n", RAILID_FUZZ_TARGET);
    std::abort();
  }
  target->run(data, size);
  return 0;  // libFuzzer's convention: the input may enter the corpus
}
