#include "proofs/matrix_proofs.h"

#include <chrono>

#include <fmt/format.h>
#include <z3++.h>

#include "model/scenario.h"
#include "reference/matrix_entries.h"
#include "reference/matrix_forms.h"

namespace dpmsr {
namespace {

using z3::expr;

// One Z3 context and solver; every query starts from a fresh solver state.
class Prover {
 public:
  Prover() : solver_(context_) {
    z3::params p(context_);
    p.set("timeout", 120000u);
    solver_.set(p);
  }
  z3::context& c() { return context_; }
  expr Real(const std::string& name) { return context_.real_const(name.c_str()); }
  expr Number(int p, int q = 1) { return context_.real_val(p, q); }
  expr True() { return context_.bool_val(true); }

  // The satisfiability of `formula`, expected `expected`.
  ProofResult Check(const std::string& name, const expr& formula, const std::string& expected) {
    solver_.reset();
    solver_.add(formula);
    const auto start = std::chrono::steady_clock::now();
    const z3::check_result r = solver_.check();
    ProofResult result;
    result.name = name;
    result.expected = expected;
    result.milliseconds =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (r == z3::unsat) {
      result.answer = "unsat";
    } else if (r == z3::sat) {
      result.answer = "sat";
      result.model = solver_.get_model().to_string();
    } else {
      result.answer = "unknown (" + solver_.reason_unknown() + ")";
    }
    return result;
  }
  // "hypotheses imply claim" for all values: the negation must be unsat.
  ProofResult Prove(const std::string& name, const expr& hypotheses, const expr& claim) {
    return Check(name, hypotheses && !claim, "unsat");
  }
  z3::model Model() { return solver_.get_model(); }

 private:
  z3::context context_;
  z3::solver solver_;
};

// eqn:alpha_T with T > 0.
expr AlphaT(const expr& T, const expr& alpha) {
  return T > 0 && 1 + T * T / 2 <= alpha * T && alpha * T <= 2 - T * T / 2;
}

Rational ValueOf(const z3::model& m, const expr& e) {
  const expr v = m.eval(e, true);
  return ParseRational(Z3_get_numeral_string(v.ctx(), v));
}

}  // namespace

std::vector<ProofResult> PositionUpdatesProofs() {
  Prover z;
  const expr T = z.Real("T"), alpha = z.Real("alpha"), d = z.Real("d"), dp = z.Real("dp"),
             a = z.Real("a"), ap = z.Real("ap"), x = z.Real("x"), y = z.Real("y");
  std::vector<ProofResult> out;
  out.push_back(
      z.Prove("lemmapositionupdates: nonnegative normal rows",
              AlphaT(T, alpha) && 0 <= d && d <= 1 && 0 <= dp && dp <= 1 && a >= 0 && ap >= 0,
              PhiOwnNow(T, alpha, d) >= 0 && PhiOwnPrevious(T, alpha, dp) >= 0 &&
                  PhiNeighbour(T, a) >= 0 && PhiNeighbour(T, ap) >= 0));
  out.push_back(z.Prove("lemmapositionupdates: neighbour entries linear in the weight", z.True(),
                        PhiNeighbour(T, x + y) == PhiNeighbour(T, x) + PhiNeighbour(T, y)));
  out.push_back(z.Prove("lemmapositionupdates: unit row sums for every weight sum", z.True(),
                        PhiOwnNow(T, alpha, d) + PhiNeighbour(T, d) + PhiOwnPrevious(T, alpha, dp) +
                                PhiNeighbour(T, dp) ==
                            1));
  for (int m = 0; m <= 4; ++m) {
    expr now_sum = z.Number(0), previous_sum = z.Number(0), row = z.Number(0);
    for (int j = 0; j < 4; ++j) {
      const expr w = z.Real(fmt::format("w{}", j));
      if (j < m) {
        now_sum = now_sum + w;
      } else {
        previous_sum = previous_sum + w;
      }
      row = row + PhiNeighbour(T, w);
    }
    row = row + PhiOwnNow(T, alpha, now_sum) + PhiOwnPrevious(T, alpha, previous_sum);
    out.push_back(
        z.Prove(fmt::format("lemmapositionupdates: unit row sum, {} + {} neighbours", m, 4 - m),
                z.True(), row == 1));
  }
  return out;
}

std::vector<ProofResult> DelayFinalEquProofs() {
  Prover z;
  const expr T = z.Real("T"), alpha = z.Real("alpha"), dp = z.Real("dp"), ap = z.Real("ap");
  return {z.Prove("Lemma DelayFinalEqu: own entry of Lambda_2k", z.True(),
                  LambdaTwoOwn(T, alpha, dp) == PhiOwnPrevious(T, alpha, dp)),
          z.Prove("Lemma DelayFinalEqu: neighbour entry of Lambda_2k", z.True(),
                  LambdaTwoNeighbour(T, alpha, ap) == PhiNeighbour(T, ap))};
}

std::vector<ProofResult> PrintedIndexProofs() {
  Prover z;
  const expr T = z.Real("T"), alpha = z.Real("alpha"), d = z.Real("d"), dp = z.Real("dp"),
             a = z.Real("a"), ap = z.Real("ap");
  const expr weights = 0 <= d && d <= 1 && 0 <= dp && dp <= 1 && a >= 0 && ap >= 0;
  return {
      z.Check("Lemma DelayFinalEqu as printed: differs from the derived entries",
              AlphaT(T, alpha) && weights &&
                  PrintedLambdaTwoOwn(T, alpha, d, dp) != LambdaTwoOwn(T, alpha, dp),
              "sat"),
      z.Check("Lemma DelayFinalEqu as printed: a negative normal entry",
              AlphaT(T, alpha) && weights &&
                  (PrintedLambdaTwoOwn(T, alpha, d, dp) < 0 ||
                   PrintedLambdaTwoNeighbour(T, alpha, a, ap) < 0),
              "unsat"),
      // The second term's rows of L_tau[k] sum to zero whatever its index.
      z.Prove("Lemma DelayFinalEqu as printed: unit row sums", weights,
              PhiOwnNow(T, alpha, d) + PhiNeighbour(T, d) + PrintedLambdaTwoOwn(T, alpha, d, dp) +
                      PrintedLambdaTwoNeighbour(T, alpha, d, dp) ==
                  1)};
}

NecessityWitness AlphaTNecessity(bool below) {
  Prover z;
  const expr T = z.Number(1, 2), alpha = z.Real("alpha"), a = z.Real("a");
  const expr outside = below ? alpha * T < 1 + T * T / 2 : alpha * T > 2 - T * T / 2;
  const expr entry = below ? PhiOwnPrevious(T, alpha, a) : PhiOwnNow(T, alpha, a);
  NecessityWitness w;
  w.proof = z.Check(fmt::format("eqn:alpha_T necessary: alpha T {}",
                                below ? "below 1 + T^2/2" : "above 2 - T^2/2"),
                    alpha > 0 && 0 < a && a < 1 && outside && entry < 0, "sat");
  if (w.proof.answer != "sat") return w;
  const z3::model model = z.Model();
  w.T = Rational(1, 2);
  w.alpha = ValueOf(model, alpha);
  w.weight = ValueOf(model, a);
  w.entry = below ? PhiOwnPrevious(w.T, w.alpha, w.weight) : PhiOwnNow(w.T, w.alpha, w.weight);
  return w;
}

EngineEntry BuildOnEngine(const NecessityWitness& w, bool below) {
  Scenario s;
  s.graph = Digraph(2, {{1, 0}, {0, 1}});
  s.T = w.T;
  s.alpha = w.alpha;
  s.f = 0;
  s.weights = WeightPolicy::kExplicit;
  s.edge_weights = {w.weight, w.weight};
  s.x0 = {Rational(0), Rational(1)};
  s.v0 = {Rational(0), Rational(0)};
  s.delta = {Rational(0), Rational(0)};
  s.updates.assign(2, UpdateSchedule{});
  s.steps = 2;
  s.allow_alpha_T_violation = true;
  const MatrixFormRun run = VerifyMatrixForms(s);
  EngineEntry out;
  out.failures = run.failures;
  out.entry = run.last_phi(0, below ? 2 : 0);
  return out;
}

std::vector<ProofResult> SafetyStepProofs(int max_neighbours) {
  Prover z;
  const expr T = z.Real("T"), alpha = z.Real("alpha");
  const expr c = T - alpha * T * T / 2;
  std::vector<ProofResult> out = {
      z.Prove("safety: T - alpha T^2/2 > 0 under eqn:alpha_T", AlphaT(T, alpha), c > 0)};
  for (int m = 1; m <= max_neighbours; ++m) {
    const expr lo = z.Real("lo"), hi = z.Real("hi"), vlo = z.Real("vlo"), vhi = z.Real("vhi"),
               x = z.Real("x"), v = z.Real("v");
    expr hypotheses = AlphaT(T, alpha) && c >= 0 && lo <= x && x <= hi && vlo <= v && v <= vhi;
    expr sum = z.Number(0), pull = z.Number(0);
    for (int j = 0; j < m; ++j) {
      const expr a = z.Real(fmt::format("a{}", j)), y = z.Real(fmt::format("y{}", j));
      hypotheses = hypotheses && a >= 0 && lo <= y && y <= hi;
      sum = sum + a;
      pull = pull + a * (y - x);
    }
    hypotheses = hypotheses && sum <= 1;
    const expr next = x + c * v + T * T / 2 * pull;
    const expr low_end = lo + z3::ite(c * vlo < 0, c * vlo, z.Number(0));
    const expr high_end = hi + z3::ite(c * vhi > 0, c * vhi, z.Number(0));
    out.push_back(z.Prove(fmt::format("safety: the first step stays in S, {} neighbour(s)", m),
                          hypotheses, low_end <= next && next <= high_end));
  }
  return out;
}

}  // namespace dpmsr
