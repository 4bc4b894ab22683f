#pragma once
// Bad input is reported, never asserted (STYLE.md, practice 9). A Diagnostic names the
// file, the JSON path (or CSV row/column) of the offending item, what was expected and
// what was found. Loaders collect every diagnostic of a file before throwing, so that
// `freerun check` can report all errors at once.
#include <stdexcept>
#include <string>
#include <vector>

namespace freerun {

struct Diagnostic {
  std::string file;      ///< file the item came from ("" if not from a file)
  std::string path;      ///< JSON path such as /mass_kg or "row 12, column X_N"
  std::string expected;  ///< what the loader expected
  std::string found;     ///< what it found
  std::string message() const;
};

/// Thrown for bad input; exit status 2 at the command line.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Diagnostic> diagnostics);
  InputError(std::string file, std::string path, std::string expected, std::string found);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

/// Collects diagnostics while a file is read; `throw_if_any()` at the end.
class Diagnostics {
 public:
  void add(Diagnostic d) { items_.push_back(std::move(d)); }
  void add(const std::string& file, const std::string& path, const std::string& expected,
           const std::string& found) {
    items_.push_back({file, path, expected, found});
  }
  bool empty() const { return items_.empty(); }
  std::size_t size() const { return items_.size(); }
  const std::vector<Diagnostic>& items() const { return items_; }
  void append(const Diagnostics& other) {
    items_.insert(items_.end(), other.items_.begin(), other.items_.end());
  }
  void throw_if_any() const {
    if (!items_.empty()) throw InputError(items_);
  }

 private:
  std::vector<Diagnostic> items_;
};

}  // namespace freerun
