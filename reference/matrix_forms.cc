#include "reference/matrix_forms.h"

#include <fmt/format.h>

#include "reference/matrix_entries.h"

namespace dpmsr {
namespace {

RationalMatrix Zeros(Eigen::Index rows, Eigen::Index cols) {
  return RationalMatrix::Constant(rows, cols, Rational(0));
}

RationalMatrix Identity(Eigen::Index n) {
  RationalMatrix m = Zeros(n, n);
  for (Eigen::Index i = 0; i < n; ++i) m(i, i) = 1;
  return m;
}

// [M 0]: M padded with zero columns to `cols`.
RationalMatrix PadRight(const RationalMatrix& m, Eigen::Index cols) {
  RationalMatrix out = Zeros(m.rows(), cols);
  out.leftCols(m.cols()) = m;
  return out;
}

}  // namespace

MatrixFormVerifier::MatrixFormVerifier(const Scenario& scenario)
    : scenario_(scenario), n_(scenario.num_agents()), tau_(static_cast<int>(scenario.tau)) {
  for (int i = 0; i < n_; ++i) {
    if (!scenario.IsMalicious(i)) order_.push_back(i);
  }
  n_normal_ = static_cast<int>(order_.size());
  for (const MaliciousAgent& m : scenario.malicious) order_.push_back(m.agent);
  position_.resize(n_);
  for (int p = 0; p < n_; ++p) position_[order_[p]] = p;
  const Rational& T = scenario.T;
  const Rational& alpha = scenario.alpha;
  half_t2_ = T * T / 2;
  // eqn: MatrixNotation: Q = T I - alpha T^2/2 diag(I_{n_N}, 0),
  //                      R = I - alpha T diag(I_{n_N}, 0).
  Q_ = T * Identity(n_);
  R_ = Identity(n_);
  for (int p = 0; p < n_normal_; ++p) {
    Q_(p, p) -= alpha * half_t2_;
    R_(p, p) -= alpha * T;
  }
  B_ = Zeros(n_, n_ - n_normal_);
  for (int p = n_normal_; p < n_; ++p) B_(p, p - n_normal_) = 1;
}

RationalVector MatrixFormVerifier::Z(int64_t time) const {
  RationalVector z(static_cast<Eigen::Index>(tau_ + 1) * n_);
  for (int l = 0; l <= tau_; ++l) z.segment(l * n_, n_) = x_hat_[time - l + tau_];
  return z;
}

RationalVector MatrixFormVerifier::MaliciousInput(int64_t k) const {
  // From eqn: SecondOrderDynamicsDicrete: u = (x[k+1] - x[k] - T v[k]) / (T^2/2).
  RationalVector u(n_ - n_normal_);
  for (int p = n_normal_; p < n_; ++p) {
    u(p - n_normal_) =
        (x_hat_[k + 1 + tau_](p) - x_hat_[k + tau_](p) - scenario_.T * v_[k](p)) / half_t2_;
  }
  return u;
}

StepMatrices MatrixFormVerifier::BuildStep(const ExactEngine& engine) const {
  // The step just taken went from k to k+1 = engine.k().
  StepMatrices m;
  m.k = engine.k() - 1;
  m.synchronous = true;
  const Eigen::Index cols = static_cast<Eigen::Index>(tau_ + 1) * n_;
  m.L_tau = Zeros(n_, cols);
  m.d.assign(n_normal_, Rational(0));
  m.weights.resize(n_normal_);
  for (int p = 0; p < n_normal_; ++p) {
    const int i = order_[p];
    Rational& d = m.d[p];  // d_i[k] = sum_j a_ij[k], the entry of D[k]
    for (const HeldSample& h : engine.used(i)) {
      const int64_t ell = m.k - h.time;  // (A_ell[k])_ij = a_ij[k] when tau_ij[k] = ell
      if (ell != 0) m.synchronous = false;
      const Eigen::Index column = ell * n_ + position_[h.neighbour];
      m.L_tau(p, column) -= h.weight;
      m.weights[p].push_back({column, h.weight});
      d += h.weight;
    }
    m.L_tau(p, p) += d;
  }
  // Gamma[k] = [I_n 0] - T^2/2 [L_tau^N[k]; 0]  (eqn: DelayPosVel).
  m.Gamma = PadRight(Identity(n_), cols) - half_t2_ * m.L_tau;
  return m;
}

void MatrixFormVerifier::Fail(const std::string& what) {
  if (failures_.size() < 20) failures_.push_back(what);
}

void MatrixFormVerifier::CheckStochasticRows(const RationalMatrix& m, const std::string& name,
                                             int64_t k) {
  for (Eigen::Index p = 0; p < m.rows(); ++p) {
    bool negative = false;
    Rational sum = 0;
    for (Eigen::Index c = 0; c < m.cols(); ++c) {
      if (m(p, c) < 0) negative = true;
      sum += m(p, c);
    }
    if (p < n_normal_) {
      if (negative && !scenario_.allow_alpha_T_violation) {
        Fail(fmt::format("k = {}: {} has a negative entry in the row of normal agent {}", k, name,
                         order_[p] + 1));
      } else if (negative) {
        ++negative_normal_rows_;
      }
      if (sum != 1) {
        Fail(fmt::format("k = {}: the row of normal agent {} of {} sums to {}, not 1", k,
                         order_[p] + 1, name, FormatExact(sum)));
      }
    } else if (negative) {
      ++negative_malicious_rows_;
    }
  }
}

void MatrixFormVerifier::CheckClosedForms(const RationalMatrix& m, Eigen::Index width,
                                          const StepMatrices& now, const StepMatrices& previous,
                                          const std::string& name, int64_t k) {
  const Rational& T = scenario_.T;
  const Rational& alpha = scenario_.alpha;
  for (int p = 0; p < n_normal_; ++p) {
    RationalVector expected = RationalVector::Constant(2 * width, Rational(0));
    expected(p) = PhiOwnNow(T, alpha, now.d[p]);
    expected(width + p) = PhiOwnPrevious(T, alpha, previous.d[p]);
    for (const auto& [column, weight] : now.weights[p]) expected(column) += PhiNeighbour(T, weight);
    for (const auto& [column, weight] : previous.weights[p])
      expected(width + column) += PhiNeighbour(T, weight);
    if (m.row(p).transpose() != expected) {
      Fail(
          fmt::format("k = {}: the row of normal agent {} of {} differs from the closed forms "
                      "(reference/matrix_entries.h)",
                      k, order_[p] + 1, name));
    }
  }
}

void MatrixFormVerifier::Observe(const ExactEngine& engine) {
  const int64_t now = engine.k();
  auto snapshot = [&](int64_t time) {
    RationalVector x(n_);
    for (int p = 0; p < n_; ++p) x(p) = engine.position_hat(order_[p], time);
    return x;
  };
  if (x_hat_.empty()) {  // k = 0: record z[0] and v[0].
    for (int64_t t = -tau_; t <= 0; ++t) x_hat_.push_back(snapshot(t));
  } else {
    x_hat_.push_back(snapshot(now));
  }
  RationalVector v(n_);
  for (int p = 0; p < n_; ++p) v(p) = engine.velocity(order_[p]);
  v_.push_back(v);
  if (now == 0) return;

  const int64_t k = now - 1;  // check the step from k to k+1
  steps_.push_back(BuildStep(engine));
  const StepMatrices& cur = steps_.back();
  const RationalVector z = Z(k);
  const RationalVector uM = MaliciousInput(k);
  const RationalVector& x_next = x_hat_[now + tau_];
  // eqn: DelayPosVel (eqn: PosVel when every delay is zero).
  const RationalVector x_direct = cur.Gamma * z + Q_ * v_[k] + half_t2_ * (B_ * uM);
  const RationalVector v_direct =
      Rational(-scenario_.T) * (cur.L_tau * z) + R_ * v_[k] + scenario_.T * (B_ * uM);
  ++steps_checked_;
  if (x_direct != x_next)
    Fail(fmt::format("k = {}: eqn: DelayPosVel (positions) differs from the direct step", k));
  if (v_direct != v_[now])
    Fail(fmt::format("k = {}: eqn: DelayPosVel (velocities) differs from the direct step", k));
  if (k < 1) return;

  // Lemma `Lemma: DelayFinalEqu`, k >= 1.
  const StepMatrices& prev = steps_[steps_.size() - 2];
  const Eigen::Index cols = static_cast<Eigen::Index>(tau_ + 1) * n_;
  const RationalMatrix lambda1 = PadRight(R_, cols) + cur.Gamma;
  const RationalMatrix lambda2_derived = -R_ * prev.Gamma - scenario_.T * (Q_ * prev.L_tau);
  const RationalMatrix lambda2_printed = -R_ * prev.Gamma - scenario_.T * (Q_ * cur.L_tau);
  const RationalVector z_prev = Z(k - 1);
  const RationalVector u_sum = half_t2_ * (B_ * (uM + MaliciousInput(k - 1)));
  RationalMatrix lambda(n_, 2 * cols);
  lambda << lambda1, lambda2_derived;
  CheckClosedForms(lambda, cols, cur, prev, "[Lambda_1k Lambda_2k]", k);
  last_lambda_ = lambda;
  ++lemma_checks_;
  if (lambda1 * z + lambda2_derived * z_prev + u_sum != x_next) {
    Fail(fmt::format(
        "k = {}: Lemma DelayFinalEqu (with L_tau[k-1] in Lambda_2k) differs from the direct step",
        k));
  }
  if (lambda1 * z + lambda2_printed * z_prev + u_sum != x_next) ++printed_lambda2_mismatches_;
  CheckStochasticRows(lambda, "[Lambda_1k Lambda_2k]", k);

  // Lemma `lemmapositionupdates` for synchronous steps (tau = 0 blocks).
  if (cur.synchronous && prev.synchronous) {
    const RationalMatrix phi1 = R_ + Identity(n_) - half_t2_ * cur.L_tau.leftCols(n_);
    const RationalMatrix phi2 = -R_ - half_t2_ * prev.L_tau.leftCols(n_);
    ++phi_checks_;
    if (phi1 * x_hat_[k + tau_] + phi2 * x_hat_[k - 1 + tau_] + u_sum != x_next) {
      Fail(fmt::format("k = {}: Lemma lemmapositionupdates differs from the direct step", k));
    }
    RationalMatrix phi(n_, 2 * n_);
    phi << phi1, phi2;
    CheckClosedForms(phi, n_, cur, prev, "[Phi_1k Phi_2k]", k);
    CheckStochasticRows(phi, "[Phi_1k Phi_2k]", k);
    last_phi_ = phi;
  }
}

std::string MatrixFormVerifier::Summary() const {
  return fmt::format(
      "matrix forms: eqn DelayPosVel checked at {} steps, Lemma DelayFinalEqu at {}, Lemma "
      "lemmapositionupdates at {}; failures: {}; printed Lambda_2k (with L_tau[k]) differed from "
      "the direct step at {} steps; malicious rows with negative entries: {}\n",
      steps_checked_, lemma_checks_, phi_checks_, failures_.size(), printed_lambda2_mismatches_,
      negative_malicious_rows_);
}

MatrixFormRun VerifyMatrixForms(const Scenario& scenario) {
  ExactEngine engine(scenario);
  MatrixFormVerifier verifier(engine.scenario());
  verifier.Observe(engine);
  while (engine.k() < engine.scenario().steps) {
    engine.Step();
    verifier.Observe(engine);
  }
  MatrixFormRun run;
  run.failures = verifier.failures();
  run.steps_checked = verifier.steps_checked();
  run.lemma_checks = verifier.lemma_checks();
  run.phi_checks = verifier.phi_checks();
  run.printed_lambda2_mismatches = verifier.printed_lambda2_mismatches();
  run.negative_malicious_rows = verifier.negative_malicious_rows();
  run.negative_normal_rows = verifier.negative_normal_rows();
  run.last_phi = verifier.last_phi();
  run.last_lambda = verifier.last_lambda();
  return run;
}

}  // namespace dpmsr
