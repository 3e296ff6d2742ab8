// SPDX-License-Identifier: MIT
// Bad-input errors. Every rejection of user input (files, JSON, CSV, options)
// is a railid::InputError that names where the problem is (file and JSON
// pointer, or CSV line/column) and what was expected, with units. The CLI maps
// it to exit code 2.
#ifndef RAILID_CORE_ERROR_H_
#define RAILID_CORE_ERROR_H_

#include <cstddef>
#include <stdexcept>
#include <string>

namespace railid {

class InputError : public std::runtime_error {
 public:
  /// \param file   the input file ("" when not from a file, e.g. an option).
  /// \param where  JSON pointer ("/vehicle/m2"), "line 3, column 2" or an
  ///               option name ("--free").
  /// \param what   what is wrong and what was expected, with units.
  InputError(std::string file, std::string where, std::string what);

  const std::string& file() const { return file_; }
  const std::string& where() const { return where_; }
  const std::string& detail() const { return detail_; }

 private:
  std::string file_;
  std::string where_;
  std::string detail_;
};

/// Where a JSON value sits: the file it came from and its JSON pointer.
struct JsonPath {
  std::string file;     ///< as the user gave it ("" when not from a file)
  std::string pointer;  ///< RFC 6901 pointer, "" for the document root

  /// The member `key` of this object (escapes '~' and '/').
  JsonPath Child(const std::string& key) const;
  /// The element `index` of this array.
  JsonPath Child(std::size_t index) const;
  /// Throws InputError(file, pointer, what).
  [[noreturn]] void Fail(const std::string& what) const;
};

/// The pointer `parent` + "/" + `key`, with '~' -> "~0" and '/' -> "~1".
std::string AppendPointer(const std::string& parent, const std::string& key);

}  // namespace railid

#endif  // RAILID_CORE_ERROR_H_
