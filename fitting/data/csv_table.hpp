#pragma once
// A numeric CSV table with a header row naming the columns. A column name may
// carry its unit in brackets ("N1 [kPa]"); the unit is kept apart from the name.
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace vesph::fitting {

// Bad input data: the message names the file, and the row and column where there is one.
class DataError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CsvColumn {
  std::string name;
  std::string unit;  // empty when the header gives none
  std::vector<double> values;
};

class CsvTable {
 public:
  static CsvTable read(const std::string& path);
  static CsvTable parse(const std::string& text, const std::string& source);

  [[nodiscard]] bool has(const std::string& name) const;
  [[nodiscard]] const CsvColumn& column(const std::string& name) const;  // DataError if absent
  [[nodiscard]] std::size_t rows() const { return rows_; }
  [[nodiscard]] const std::string& source() const { return source_; }
  [[nodiscard]] std::vector<std::string> names() const;
  // A column not in `known` is an error naming it (a misspelt N1_sterr must not be ignored).
  void require_known_columns(const std::vector<std::string>& known) const;
  // Every value of an error column, where present, must be positive: the row is named.
  void require_positive(const std::string& name) const;

 private:
  std::vector<CsvColumn> columns_;
  std::size_t rows_ = 0;
  std::string source_;
};

}  // namespace vesph::fitting
