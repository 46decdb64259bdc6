#include "algorithms/recognition/grammar.hpp"

#include <algorithm>

namespace handgrid::recognition {

namespace {

// The chain holding action and its position there, or nullptr.
const std::vector<Action>* chain_of(const HandGrammar& g, Action action, std::size_t& position) {
  for (const auto& chain : g.ordered_chains) {
    const auto it = std::find(chain.begin(), chain.end(), action);
    if (it != chain.end()) {
      position = static_cast<std::size_t>(it - chain.begin());
      return &chain;
    }
  }
  return nullptr;
}

}  // namespace

bool HandGrammar::knows(Action action) const { return index_of(action) >= 0; }

int HandGrammar::index_of(Action action) const {
  const auto it = std::find(actions.begin(), actions.end(), action);
  return it == actions.end() ? -1 : static_cast<int>(it - actions.begin());
}

bool HandGrammar::allows(Action from, Action to) const {
  if (from == to || !knows(from) || !knows(to)) return false;
  std::size_t from_pos = 0, to_pos = 0;
  const auto* from_chain = chain_of(*this, from, from_pos);
  if (from_chain && from_pos + 1 < from_chain->size()) return (*from_chain)[from_pos + 1] == to;
  const auto* to_chain = chain_of(*this, to, to_pos);
  return !to_chain || to_pos == 0;
}

}  // namespace handgrid::recognition
