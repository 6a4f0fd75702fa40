#include "scenarios/column.h"

#include <stdexcept>

namespace robosim::scenarios {

const std::string& Column::name() const {
  if (!state_) throw std::logic_error("programming error: a log column handle that no plan declared (Plan::read)");
  return state_->name;
}

size_t Column::index() const {
  if (!state_) throw std::logic_error("programming error: a log column handle that no plan declared (Plan::read)");
  if (state_->index < 0) {
    throw std::logic_error("programming error: the log column '" + state_->name +
                           "' is read before the runner resolved the plan's reads");
  }
  return static_cast<size_t>(state_->index);
}

}  // namespace robosim::scenarios
