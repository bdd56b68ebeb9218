// The entries of the normal rows of the lemmas' matrices in closed form, as
// functions of T, alpha and the weights, templated over the scalar: the
// MatrixFormVerifier (matrix_forms.h) instantiates them with exact
// rationals and checks, at every step it verifies, that the matrices it
// built have exactly these entries; the symbolic proofs (tests/proofs)
// instantiate them with Z3 terms and prove the lemmas' claims about them
// for all parameters (docs/proofs.md).
//
// Normal row i, d = sum_j a_ij[k] over the values kept at k, d' the same at
// k - 1, h = T^2/2 (eqn: MatrixNotation: R = I - alpha T diag(I_{n_N}, 0),
// Q = T I - alpha T^2/2 diag(I_{n_N}, 0)):
//   Lemma `lemmapositionupdates`, Phi_1k = R + I - h L[k], Phi_2k = -R - h L[k-1]:
//     Phi_1k(i,i) = 2 - alpha T - h d         PhiOwnNow
//     Phi_2k(i,i) = alpha T - 1 - h d'        PhiOwnPrevious
//     Phi_1k(i,j) = h a_ij[k], Phi_2k(i,j) = h a_ij[k-1]   PhiNeighbour
//   Lemma `Lemma: DelayFinalEqu`, Lambda_1k = [R 0] + Gamma[k] and
//   Lambda_2k = -R Gamma[k-1] - T Q L_tau[k-1] (the index the direct step
//   needs), Gamma = [I 0] - h L_tau: the same entries, each weight in the
//   block of its delay. Expanded from the products (LambdaTwoOwn,
//   LambdaTwoNeighbour), which the proofs show equal to the closed forms.
//   As printed, Lambda_2k = -R Gamma[k-1] - T Q L_tau[k] (PrintedLambdaTwo...).
#ifndef DPMSR_REFERENCE_MATRIX_ENTRIES_H_
#define DPMSR_REFERENCE_MATRIX_ENTRIES_H_

namespace dpmsr {

template <typename S>
S PhiOwnNow(const S& T, const S& alpha, const S& d_now) {
  return 2 - alpha * T - T * T / 2 * d_now;
}

template <typename S>
S PhiOwnPrevious(const S& T, const S& alpha, const S& d_previous) {
  return alpha * T - 1 - T * T / 2 * d_previous;
}

template <typename S>
S PhiNeighbour(const S& T, const S& weight) {
  return T * T / 2 * weight;
}

// Lambda_2k(i,i) from the product -R Gamma[k-1] - T Q L_tau[k-1]:
// -(1 - alpha T)(1 - h d') - T (T - alpha T^2/2) d'.
template <typename S>
S LambdaTwoOwn(const S& T, const S& alpha, const S& d_previous) {
  return -(1 - alpha * T) * (1 - T * T / 2 * d_previous) - T * (T - alpha * T * T / 2) * d_previous;
}

// Lambda_2k(i,j) from the same product, a = a_ij[k-1]:
// -(1 - alpha T) h a + T (T - alpha T^2/2) a.
template <typename S>
S LambdaTwoNeighbour(const S& T, const S& alpha, const S& weight_previous) {
  return -(1 - alpha * T) * (T * T / 2 * weight_previous) +
         T * (T - alpha * T * T / 2) * weight_previous;
}

// As printed, with L_tau[k] in place of L_tau[k-1] in the second term:
// diagonal -(1 - alpha T)(1 - h d') - T (T - alpha T^2/2) d, and
// off-diagonal -(1 - alpha T) h a' + T (T - alpha T^2/2) a.
template <typename S>
S PrintedLambdaTwoOwn(const S& T, const S& alpha, const S& d_now, const S& d_previous) {
  return -(1 - alpha * T) * (1 - T * T / 2 * d_previous) - T * (T - alpha * T * T / 2) * d_now;
}

template <typename S>
S PrintedLambdaTwoNeighbour(const S& T, const S& alpha, const S& weight_now,
                            const S& weight_previous) {
  return -(1 - alpha * T) * (T * T / 2 * weight_previous) +
         T * (T - alpha * T * T / 2) * weight_now;
}

}  // namespace dpmsr

#endif  // DPMSR_REFERENCE_MATRIX_ENTRIES_H_
