#include "adversaries/scripted.h"

#include <utility>

namespace dpmsr {

void ScriptedAdversary::Choose(const ExactEngine& engine, std::vector<Rational>& next) {
  next[index_] = positions_[static_cast<size_t>(engine.k()) % positions_.size()];
}

void ConstantAdversary::Choose(const ExactEngine&, std::vector<Rational>& next) {
  next[index_] = value_;
}

RandomAdversary::RandomAdversary(int index, const Rational& lo, const Rational& hi, uint64_t seed)
    : index_(index), uniform_(lo, hi), random_(seed) {}

void RandomAdversary::Choose(const ExactEngine&, std::vector<Rational>& next) {
  next[index_] = uniform_(random_);
}

}  // namespace dpmsr
