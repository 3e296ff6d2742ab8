// SPDX-License-Identifier: MIT
#include "version.h"

#include <ceres/version.h>

#include <CLI/Version.hpp>
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>

// Set by identify/CMakeLists.txt at configure time.
#ifndef RAILID_VERSION
#define RAILID_VERSION "unknown"
#endif
#ifndef RAILID_GIT_COMMIT
#define RAILID_GIT_COMMIT "unknown"
#endif
#ifndef RAILID_NLOPT_VERSION
#define RAILID_NLOPT_VERSION "unknown"
#endif

namespace railid::cli {
namespace {

std::string Dotted(int major, int minor, int patch) {
  return std::to_string(major) + "." + std::to_string(minor) + "." +
         std::to_string(patch);
}

std::string Compiler() {
#if defined(__clang__)
  return std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
  return "GCC " + Dotted(__GNUC__, __GNUC_MINOR__, __GNUC_PATCHLEVEL__);
#else
  return "unknown";
#endif
}

}  // namespace

std::string VersionText() {
  std::string text = std::string("identify (railid) ") + RAILID_VERSION + "\n";
  text += std::string("commit    ") + RAILID_GIT_COMMIT +
          " (when the build was configured)\n";
  text += "compiler  " + Compiler() + ", C++" +
          std::to_string(__cplusplus / 100 % 100) + "\n";
  text +=
      "Eigen     " +
      Dotted(EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION) +
      "\n";
  text += std::string("Ceres     ") + CERES_VERSION_STRING + "\n";
  text += std::string("NLopt     ") + RAILID_NLOPT_VERSION + "\n";
  text += "nlohmann-json " +
          Dotted(NLOHMANN_JSON_VERSION_MAJOR,
                 NLOHMANN_JSON_VERSION_MINOR,
                 NLOHMANN_JSON_VERSION_PATCH) +
          "\n";
  text += std::string("CLI11     ") + CLI11_VERSION;  // CLI11 adds the newline
  return text;
}

}  // namespace railid::cli
