#pragma once
#include <stdexcept>
#include <string>
#include <vector>

namespace vesph {

// Named columns of equal length, one row per sample.
class TimeSeries {
 public:
  TimeSeries() = default;
  explicit TimeSeries(std::vector<std::string> names) : names_(std::move(names)), columns_(names_.size()) {}

  void append(const std::vector<double>& row) {
    if (row.size() != names_.size()) throw std::logic_error("time series row has the wrong length");
    for (std::size_t k = 0; k < row.size(); ++k) columns_[k].push_back(row[k]);
  }
  [[nodiscard]] const std::vector<std::string>& names() const { return names_; }
  [[nodiscard]] bool has(const std::string& name) const {
    for (const auto& n : names_) if (n == name) return true;
    return false;
  }
  [[nodiscard]] const std::vector<double>& column(const std::string& name) const {
    for (std::size_t k = 0; k < names_.size(); ++k)
      if (names_[k] == name) return columns_[k];
    throw std::out_of_range("no time series column '" + name + "'");
  }
  [[nodiscard]] const std::vector<double>& column(std::size_t k) const { return columns_[k]; }
  [[nodiscard]] std::size_t rows() const { return columns_.empty() ? 0 : columns_[0].size(); }
  // The rows so far, for a checkpoint (the names come from the scene).
  [[nodiscard]] const std::vector<std::vector<double>>& columns() const { return columns_; }
  void restore_columns(std::vector<std::vector<double>> columns) {
    if (columns.size() != names_.size()) throw std::runtime_error("checkpoint does not match the time-series columns");
    columns_ = std::move(columns);
  }

 private:
  std::vector<std::string> names_;
  std::vector<std::vector<double>> columns_;
};

}  // namespace vesph
