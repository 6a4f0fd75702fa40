// A typed handle to a log column an exercise reads: declared in its plan (Plan::read), resolved by the
// runner to the column's position in the log's schema before the first step (a misspelt name is
// refused then, exit 2, at every door), and read through by position (Row::operator[], Run::series),
// with one comparison of the name found there instead of a lookup by name.
#pragma once

#include <cstddef>
#include <memory>
#include <string>

namespace robosim::scenarios {

class Column {
 public:
  Column() = default;  // unset: reading through it is a programming error
  const std::string& name() const;
  // The column's position in the logs of the runs of the plan that declared it (the reruns at dt/2,
  // dt/4 have the same schema). std::logic_error before the runner has resolved it.
  size_t index() const;

 private:
  friend struct Plan;
  friend class Runner;
  struct State {
    std::string name;
    long index = -1;  // -1: not resolved yet
  };
  explicit Column(std::shared_ptr<State> state) : state_(std::move(state)) {}
  std::shared_ptr<State> state_;
};

}  // namespace robosim::scenarios
