// The checked state access of FrameModel (frame_model.hpp): sizes and finiteness at the boundary, so each
// model's do_restore_state sees only a value it can take.
#include "rotorsim/exec/frame_model.hpp"

#include "rotorsim/core/errors.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace rotorsim::exec {

void FrameModel::save_state(std::span<double> x) const {
  if (x.size() != state_size())
    throw std::invalid_argument(fmt::format("{}: save_state needs room for {} state values, got {}", name(),
                                            state_size(), x.size()));
  do_save_state(x);
}

void FrameModel::restore_state(std::span<const double> x) {
  if (x.size() != state_size())
    throw InputError(fmt::format("{} state: expected {} values, got {}", name(), state_size(), x.size()));
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i])) {
      const std::string label = state_label(i);
      throw InputError(fmt::format("{} state: expected finite values, got {} at index {}{}", name(), x[i], i,
                                   label.empty() ? "" : " (" + label + ")"));
    }
  do_restore_state(x);
}

std::string FrameModel::state_label(std::size_t) const { return {}; }

std::vector<double> FrameModel::state_snapshot() const {
  std::vector<double> x(state_size());
  do_save_state(x);
  return x;
}

}  // namespace rotorsim::exec
