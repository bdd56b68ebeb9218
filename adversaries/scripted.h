// The oblivious strategies: a script of positions, a constant (also the
// malicious agents of the necessity construction, which hold their initial
// positions) and bounded seeded random values. They read nothing of the
// state but the time.
#ifndef DPMSR_ADVERSARIES_SCRIPTED_H_
#define DPMSR_ADVERSARIES_SCRIPTED_H_

#include <vector>

#include "adversaries/adversary.h"
#include "model/random.h"
#include "model/scenario.h"

namespace dpmsr {

// "positions": x_m[k+1] = positions[k mod size].
class ScriptedAdversary : public Adversary {
 public:
  ScriptedAdversary(int index, std::vector<Rational> positions)
      : index_(index), positions_(std::move(positions)) {}
  void Choose(const ExactEngine& engine, std::vector<Rational>& next) override;

 private:
  int index_;
  std::vector<Rational> positions_;
};

// "constant" and "necessity": x_m[k+1] = value for every k.
class ConstantAdversary : public Adversary {
 public:
  ConstantAdversary(int index, Rational value) : index_(index), value_(std::move(value)) {}
  void Choose(const ExactEngine& engine, std::vector<Rational>& next) override;

 private:
  int index_;
  Rational value_;
};

// "random": x_m[k+1] = lo + (hi - lo) u / 2^20, u uniform in 0..2^20 drawn
// from Random(seed), one draw per step: dyadic when lo and hi are.
class RandomAdversary : public Adversary {
 public:
  RandomAdversary(int index, const Rational& lo, const Rational& hi, uint64_t seed);
  void Choose(const ExactEngine& engine, std::vector<Rational>& next) override;

 private:
  int index_;
  DyadicUniform uniform_;
  Random random_;
};

}  // namespace dpmsr

#endif  // DPMSR_ADVERSARIES_SCRIPTED_H_
