// sweep.csv: one row per run, in the order of the runs' indices whatever order they finished in:
//   index, the swept values, every value of the run's summary (vectors by component, "p_half[0]"),
//   passed, failed, skipped, failed_checks (names joined by ';'), status, error, wall_s.
// The value columns are those of every row, in the order they first appear (by index); a row
// without a value leaves its cell empty. The file is rewritten whole (atomically) as rows come in,
// so that at any time it holds whole rows only; --resume reads it back.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "sweep/sweep_run.h"

namespace robosim::sweep {

class SweepTable {
 public:
  explicit SweepTable(std::vector<std::string> swept_columns) : swept_(std::move(swept_columns)) {}

  void add(const RunRow& row);
  bool has(long index) const { return rows_.count(index) > 0; }
  size_t size() const { return rows_.size(); }
  // Rows of status ok, and the count of each status.
  std::map<std::string, long> statusCounts() const;

  // The rows of an earlier sweep.csv (--resume), none if there is no such file. Throws
  // scenarios::ParamError, naming the line, unless every row is provably this sweep's: the same swept
  // columns, whole rows, each index in 0..runs-1 once, and each row's swept cells equal to
  // swept_of(index), the cells this sweep writes for that run.
  void load(const std::string& path, long runs, const std::function<std::vector<std::string>(long)>& swept_of);
  // A column over the rows in index order, as numbers (NaN where a cell is empty or not a number),
  // and the rows' indices.
  std::vector<double> numbers(const std::string& column) const;
  std::vector<std::string> cells(const std::string& column) const;  // "" where a row has none
  std::vector<long> indices() const;
  // Every column of the table, in the order of sweep.csv's header.
  std::vector<std::string> columns() const;

  // The whole table as CSV text; wall_s left out with timing = false (the determinism tests compare).
  std::string csv(bool timing = true) const;
  // Writes csv() into `path` atomically. Throws std::runtime_error naming the file.
  void write(const std::string& path) const;

 private:
  std::vector<std::string> swept_;
  // Per row: column -> cell, for every column of the row.
  std::map<long, std::map<std::string, std::string>> rows_;
  std::map<long, std::vector<std::string>> value_order_;  // each row's value columns in its own order
};

// One CSV line's cells (RFC 4180 quoting), and a cell quoted where it must be.
std::vector<std::string> parseCsvLine(const std::string& line);
std::string csvCell(const std::string& text);

}  // namespace robosim::sweep
