#include "adversaries/scripted.h"

#include <utility>

namespace dpmsr {
namespace {

constexpr int kRandomBits = 20;

}  // namespace

void ScriptedAdversary::Choose(const ExactEngine& engine, std::vector<Rational>& next) {
  next[index_] = positions_[static_cast<size_t>(engine.k()) % positions_.size()];
}

void ConstantAdversary::Choose(const ExactEngine&, std::vector<Rational>& next) {
  next[index_] = value_;
}

RandomAdversary::RandomAdversary(int index, const Rational& lo, const Rational& hi, uint64_t seed)
    : index_(index),
      lo_(lo),
      step_((hi - lo) / Rational(BigInt(1) << kRandomBits)),
      random_(seed) {}

void RandomAdversary::Choose(const ExactEngine&, std::vector<Rational>& next) {
  next[index_] = lo_ + step_ * Rational(random_.Below((uint64_t{1} << kRandomBits) + 1));
}

}  // namespace dpmsr
