// SPDX-License-Identifier: MIT
// Runs MpiMap under mpirun for tests/distributed/mpi_map_mpi_test.cc (MPI
// build only). Usage: mpi_map_probe MODE; rank 0 prints one line per result
// (or the exception it rethrew) on stdout:
//   squares  task k -> "k*k" after (20 - k) ms; prints the results
//   ranks    task k -> the rank that ran it; prints the results
//   input | internal | other   tasks on rank 1 throw an InputError, a failed
//            RAILID_CHECK or std::out_of_range; prints "KIND|what()"
#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <thread>

#include "railid/core/check.h"
#include "railid/core/error.h"
#include "railid/distributed/task_map.h"

namespace {

constexpr int kTasks = 20;

std::string Task(const std::string& mode, int k) {
  std::this_thread::sleep_for(std::chrono::milliseconds(kTasks - k));
  if (mode == "ranks") return std::to_string(railid::MpiRank());
  if (railid::MpiRank() == 1) {
    if (mode == "input")
      throw railid::InputError(
          "d" + std::to_string(k) + ".json", "/record", "bad on rank 1");
    if (mode == "internal") RAILID_CHECK(k < 0, "k = " << k);
    if (mode == "other") throw std::out_of_range("out of range on rank 1");
  }
  return std::to_string(k * k);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "squares";
  railid::MpiSession session;
  try {
    const std::vector<std::string> results =
        railid::MpiMap(kTasks, [&](int k) { return Task(mode, k); });
    if (!railid::IsRootRank()) return results.empty() ? 0 : 1;
    for (const std::string& r : results) std::printf("%s\n", r.c_str());
  } catch (const railid::InputError& e) {
    std::printf("InputError|%s\n", e.what());
    return 2;
  } catch (const railid::InternalError& e) {
    std::printf("InternalError|%s\n", e.what());
    return 3;
  } catch (const std::runtime_error& e) {
    std::printf("runtime_error|%s\n", e.what());
    return 4;
  }
  return 0;
}
