// Time series of a run (one row per control step), written as log.csv.
#pragma once

#include <stdexcept>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace robosim::sim {

// A column name the log does not have: a programming error of whoever asked (a misspelt name in a
// scenario, its pictures or a controller's signal list), never a failure of the simulation or of
// the outputs. The message names the column and lists those that exist. Scenario binaries exit 2.
class UnknownColumnError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

class Recorder {
 public:
  explicit Recorder(std::vector<std::string> columns);

  void reserve(size_t rows) { data_.reserve(rows * width_); }
  // values: one per column, in column order.
  void addRow(const std::vector<double>& values);
  // Adds a column after the fact (e.g. a closed form evaluated at every logged time);
  // values: one per row.
  void appendColumn(const std::string& name, const std::vector<double>& values);

  size_t rows() const { return width_ == 0 ? 0 : data_.size() / width_; }
  const std::vector<std::string>& columns() const { return columns_; }
  // Index of a column (a hash lookup); throws UnknownColumnError naming it and listing the columns.
  size_t column(const std::string& name) const;
  // Throws UnknownColumnError for the first of `names` the log lacks; `who` says who reads it.
  void requireColumns(const std::vector<std::string>& names, const std::string& who) const;
  bool hasColumn(const std::string& name) const;
  // While `names` is set (not null), every name column() is asked for is added to it: how the test
  // of declared reads (tests/scenarios/declared_reads_test.cc) learns what a scenario reads.
  void traceLookups(std::unordered_set<std::string>* names) const { traced_ = names; }
  double at(size_t row, size_t col) const { return col < width_ ? data_[row * width_ + col] : appended_[col - width_][row]; }
  std::vector<double> series(const std::string& name) const;
  // Column `col` in place: its first value and the distance from one row's value to the next, in
  // doubles (views that copy nothing: the Python module's log). Valid while the recorder lives.
  std::pair<const double*, size_t> columnData(size_t col) const {
    if (col < width_) return {data_.data() + col, width_};
    return {appended_[col - width_].data(), 1};
  }

  // CSV with a header row; full double round-trip precision. `keep` (one per row, empty: all)
  // selects the rows written. Throws std::runtime_error naming the file and the system's reason.
  void writeCsv(const std::string& path, const std::vector<bool>& keep = {}) const;

 private:
  std::vector<std::string> columns_;
  std::unordered_map<std::string, size_t> index_;  // column name -> position
  // The columns of addRow(), row-major (rows x width_), and those appended after, one vector each:
  // appending a column allocates that column only (rebuilding the rows for each one fragmented the
  // heap of a long sweep by megabytes a run).
  size_t width_ = 0;
  std::vector<double> data_;
  std::vector<std::vector<double>> appended_;
  mutable std::unordered_set<std::string>* traced_ = nullptr;
};

}  // namespace robosim::sim
