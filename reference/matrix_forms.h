// The matrix forms of the lemmas, built exactly for the trimmed graphs the
// engine actually used, and checked against the direct step.
//
// Agents are reordered as in Section "Matrix Representation": normal agents
// take indices 1..n_N (ascending), malicious agents n_N+1..n, so "the first
// n_N rows" means the normal agents' rows, literally.
//
//   L[k], L_tau[k]     Laplacians of the trimmed graph; L_tau[k] splits the
//                      neighbours by the delay ell = k - (sampling time)
//   Q, R               eqn: MatrixNotation
//   Gamma[k]           eqn: DelayPosVel
//   Phi_1k, Phi_2k     Lemma `lemmapositionupdates` (synchronous steps)
//   Lambda_1k, _2k     Lemma `Lemma: DelayFinalEqu`
//
// docs/matrix-forms.md records, for each, whether the formula as printed
// reproduces the direct step; Lambda_2k does not as printed (it must use
// L_tau[k-1], not L_tau[k]) and the verifier uses the derived form, counting
// how often the printed one differs.
#ifndef DPMSR_REFERENCE_MATRIX_FORMS_H_
#define DPMSR_REFERENCE_MATRIX_FORMS_H_

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>
#include <boost/multiprecision/eigen.hpp>

#include "model/rational.h"
#include "model/scenario.h"
#include "reference/exact_engine.h"

namespace dpmsr {

using RationalMatrix = Eigen::Matrix<Rational, Eigen::Dynamic, Eigen::Dynamic>;
using RationalVector = Eigen::Matrix<Rational, Eigen::Dynamic, 1>;

// The exact matrices of one step k (from k to k+1), in paper order.
struct StepMatrices {
  int64_t k = 0;
  RationalMatrix L_tau;      // n x (tau+1)n: [L_tau^N[k]; 0]
  RationalMatrix Gamma;      // n x (tau+1)n
  bool synchronous = false;  // every sample used at k was taken at k
  // Normal row p: d_p = sum of the weights a_ij[k] kept at k, and each kept
  // sample's column in the L_tau layout (ell n + neighbour) with its weight,
  // from the engine's record of what it used.
  std::vector<Rational> d;
  std::vector<std::vector<std::pair<Eigen::Index, Rational>>> weights;
};

class MatrixFormVerifier {
 public:
  explicit MatrixFormVerifier(const Scenario& scenario);

  // Call once before the first step (k = 0) and after every Step().
  void Observe(const ExactEngine& engine);

  const std::vector<std::string>& failures() const { return failures_; }
  int64_t steps_checked() const { return steps_checked_; }  // eqn: DelayPosVel
  int64_t lemma_checks() const { return lemma_checks_; }    // Lemma DelayFinalEqu, k >= 1
  int64_t phi_checks() const { return phi_checks_; }        // Lemma lemmapositionupdates
  int64_t printed_lambda2_mismatches() const { return printed_lambda2_mismatches_; }
  int64_t negative_malicious_rows() const { return negative_malicious_rows_; }
  // Normal rows with a negative entry where `eqn:alpha_T` is waived
  // (Scenario::allow_alpha_T_violation); a failure otherwise.
  int64_t negative_normal_rows() const { return negative_normal_rows_; }
  std::string Summary() const;

  // The matrices Q and R of eqn: MatrixNotation and the paper order.
  const RationalMatrix& Q() const { return Q_; }
  const RationalMatrix& R() const { return R_; }
  const std::vector<int>& paper_order() const { return order_; }  // paper index -> agent
  // The last [Phi_1k Phi_2k] (n x 2n, after a synchronous step k >= 1) and
  // [Lambda_1k Lambda_2k] (n x 2(tau+1)n, after any step k >= 1), paper
  // order; empty before.
  const RationalMatrix& last_phi() const { return last_phi_; }
  const RationalMatrix& last_lambda() const { return last_lambda_; }

 private:
  StepMatrices BuildStep(const ExactEngine& engine) const;
  RationalVector Z(int64_t time) const;            // z[time] = [x[time]; ...; x[time - tau]]
  RationalVector MaliciousInput(int64_t k) const;  // u^M[k], exact
  void Fail(const std::string& what);
  // Nonnegativity of the first n_N rows and their unit row sums.
  void CheckStochasticRows(const RationalMatrix& m, const std::string& name, int64_t k);
  // The normal rows of [first second] against the closed forms of
  // reference/matrix_entries.h for the weights of `now` (first) and
  // `previous` (second), each `width` columns.
  void CheckClosedForms(const RationalMatrix& m, Eigen::Index width, const StepMatrices& now,
                        const StepMatrices& previous, const std::string& name, int64_t k);

  const Scenario& scenario_;
  int n_, n_normal_, tau_;
  std::vector<int> order_;     // paper index -> agent
  std::vector<int> position_;  // agent -> paper index
  RationalMatrix Q_, R_, B_;   // B = [0; I_{n_M}]
  Rational half_t2_;
  std::vector<RationalVector> x_hat_;  // x-hat[t] for t = -tau .. current, paper order
  std::vector<RationalVector> v_;      // v[t] for t = 0 .. current
  std::vector<StepMatrices> steps_;    // matrices of steps 0 .. current-1
  RationalMatrix last_phi_, last_lambda_;
  std::vector<std::string> failures_;
  int64_t steps_checked_ = 0, lemma_checks_ = 0, phi_checks_ = 0;
  int64_t printed_lambda2_mismatches_ = 0, negative_malicious_rows_ = 0, negative_normal_rows_ = 0;
};

// What a verifier found over a whole run.
struct MatrixFormRun {
  std::vector<std::string> failures;
  int64_t steps_checked = 0, lemma_checks = 0, phi_checks = 0;
  int64_t printed_lambda2_mismatches = 0, negative_malicious_rows = 0, negative_normal_rows = 0;
  RationalMatrix last_phi, last_lambda;
};

// Runs `scenario` (scripted malicious agents, validated by the engine:
// InputError otherwise) on the exact engine from k = 0 to its last step,
// observed by a MatrixFormVerifier at every step.
MatrixFormRun VerifyMatrixForms(const Scenario& scenario);

}  // namespace dpmsr

#endif  // DPMSR_REFERENCE_MATRIX_FORMS_H_
