// SPDX-License-Identifier: MIT
// Study files (railid-study/1, docs/study-format.md). The loader is strict like
// the parameter-file loader: unknown keys ("did you mean"), missing keys, wrong
// types, units and ranges are InputErrors naming the file and the JSON pointer.
#ifndef RAILID_IO_STUDY_JSON_H_
#define RAILID_IO_STUDY_JSON_H_

#include <nlohmann/json.hpp>
#include <string>

#include "railid/design/study.h"

namespace railid {

inline constexpr const char* kStudyFormat = "railid-study/1";

/// Reads and validates a study. A "params" string is a parameter-set file
/// relative to the study's folder.
Study LoadStudyFile(const std::string& path);

/// Parses and validates the text of a study file (LoadStudyFile is this on
/// the file's bytes); `file` labels errors and anchors a relative "params"
/// path.
Study StudyFromText(const std::string& text, const std::string& file);

/// Validates a parsed study; `file` labels errors and anchors a relative
/// "params" path.
Study StudyFromJson(const nlohmann::json& j, const std::string& file);

}  // namespace railid

#endif  // RAILID_IO_STUDY_JSON_H_
