// SPDX-License-Identifier: MIT
// Support files of the finite-element engine, format "railid-fe-support/1"
// (docs/fe-engine.md), validated strictly like parameter files.
#ifndef RAILID_IO_FE_SUPPORT_JSON_H_
#define RAILID_IO_FE_SUPPORT_JSON_H_

#include <nlohmann/json.hpp>
#include <string>

#include "railid/fe/fe_support.h"
#include "railid/params/parameters.h"

namespace railid {

/// Reads and validates a support file. Continuous defaults come from `p`.
FeSupport LoadFeSupportFile(const std::string& path,
                            const Parameters<double>& p);

/// Parses and validates the text of a support file (LoadFeSupportFile is
/// this on the file's bytes); `file` labels errors.
FeSupport FeSupportFromText(const std::string& text,
                            const std::string& file,
                            const Parameters<double>& p);

/// Validates a parsed document; `file` labels errors.
FeSupport FeSupportFromJson(const nlohmann::json& j,
                            const std::string& file,
                            const Parameters<double>& p);

}  // namespace railid

#endif  // RAILID_IO_FE_SUPPORT_JSON_H_
