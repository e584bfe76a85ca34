#include "certify/lti_transform.h"

#include <stdexcept>

#include "exact/half_plane.h"
#include "exact/input_error.h"
#include "exact/matrix_poly.h"
#include "exact/matrix_algebra.h"

namespace pbound {

namespace {
void require_identity(bool holds, const char* what) {
  if (!holds) throw std::logic_error(std::string("lti_reduce: exact check failed: ") + what);
}

// A2 with Pi A = A2 Pi, for Pi of full row rank: A2 = Pi A Pi' (Pi Pi')^-1.
RationalMatrix induced_map(const RationalMatrix& Pi, const RationalMatrix& A) {
  RationalMatrix PiT = transpose(Pi);
  return multiply(multiply(multiply(Pi, A), PiT), inverse(multiply(Pi, PiT)));
}

// Case 1: z_1 = c'x2 with c' A2^k B2 = 0 (k < r-1), c' A2^(r-1) B2 = 1 (c' = last row of the
// inverse Kalman matrix), z_i = c' A2^(i-1) x2. Then z_i' = z_{i+1} and, since A2^r = 0,
// z_r' = c' A2^(r-1) B2 u = u.
RationalMatrix chain_coordinates(const RationalMatrix& A2, const std::vector<Rational>& B2) {
  const std::size_t r = B2.size();
  RationalMatrix Kinv = inverse(kalman_matrix(A2, B2));
  RationalMatrix T;
  std::vector<Rational> row = Kinv[r - 1];
  for (std::size_t i = 0; i < r; ++i) {
    T.push_back(row);
    row = multiply(transpose(A2), row);  // (c' A2^i)' = A2' (c' A2^(i-1))'
  }
  return T;
}

// z = M x = T Pi x, and a right inverse E of M (a state with given coordinates).
void finish_coordinates(LtiReduction& R) {
  R.M = multiply(R.T, R.Pi);
  RationalMatrix MT = transpose(R.M);
  R.E = multiply(MT, inverse(multiply(R.M, MT)));
  require_identity(multiply(R.M, R.E) == identity_matrix(R.r), "M E = I");
}

// Case 2's frame from an invariant form given in coordinates w, x2 = basis w: Qw = L D L',
// y = L' w = T x2 with T = L' basis^-1, and Q = basis^-T Qw basis^-1 the form of x2. False
// when Qw is not positive definite; every identity of the frame is checked exactly.
bool set_skew_frame(LtiReduction& R, const RationalMatrix& basis, const RationalMatrix& Qw) {
  const int r = R.r;
  LdlFactor f = ldl_factor(Qw);
  if (f.D.empty()) return false;
  RationalMatrix DLt = transpose(f.L);
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < r; ++j) DLt[i][j] *= f.D[i];
  require_identity(multiply(f.L, DLt) == Qw, "L D L' = Q");
  const RationalMatrix basis_inv = inverse(basis);
  R.Q = multiply(multiply(transpose(basis_inv), Qw), basis_inv);
  RationalMatrix lyap = multiply(transpose(R.A2), R.Q), QA = multiply(R.Q, R.A2);
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < r; ++j) require_identity(lyap[i][j] + QA[i][j] == 0, "A2'Q + Q A2 = 0");
  R.D = f.D;
  R.T = multiply(transpose(f.L), basis_inv);
  R.F = multiply(multiply(R.T, R.A2), inverse(R.T));
  R.g = multiply(R.T, R.B2);
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < r; ++j) require_identity(R.D[i] * R.F[i][j] == -R.D[j] * R.F[j][i], "F'D + D F = 0");
  finish_coordinates(R);
  return true;
}
}  // namespace

LdlFactor ldl_factor(const RationalMatrix& Q) {
  const std::size_t n = Q.size();
  LdlFactor f{identity_matrix(static_cast<int>(n)), std::vector<Rational>(n)};
  for (std::size_t j = 0; j < n; ++j) {
    Rational d = Q[j][j];
    for (std::size_t k = 0; k < j; ++k) d -= f.L[j][k] * f.L[j][k] * f.D[k];
    if (d <= 0) return {f.L, {}};
    f.D[j] = d;
    for (std::size_t i = j + 1; i < n; ++i) {
      Rational s = Q[i][j];
      for (std::size_t k = 0; k < j; ++k) s -= f.L[i][k] * f.L[j][k] * f.D[k];
      f.L[i][j] = s / d;
    }
  }
  return f;
}

RationalMatrix invariant_quadratic_form(const RationalMatrix& A) {
  const std::size_t r = A.size();
  // Symmetric matrices as coefficient vectors on S_ij (i <= j), S_ij = E_ij + E_ji (E_ii for i = j);
  // the coefficients of a symmetric X are its entries X_ij, i <= j.
  std::vector<std::pair<std::size_t, std::size_t>> idx;
  for (std::size_t i = 0; i < r; ++i)
    for (std::size_t j = i; j < r; ++j) idx.emplace_back(i, j);
  const std::size_t m = idx.size();
  RationalMatrix Lyap(m, std::vector<Rational>(m));  // column c = A'S_c + S_c A
  RationalMatrix AT = transpose(A);
  for (std::size_t c = 0; c < m; ++c) {
    RationalMatrix S(r, std::vector<Rational>(r));
    S[idx[c].first][idx[c].second] = 1;
    S[idx[c].second][idx[c].first] = 1;
    RationalMatrix X = multiply(AT, S), Y = multiply(S, A);
    for (std::size_t e = 0; e < m; ++e) Lyap[e][c] = X[idx[e].first][idx[e].second] + Y[idx[e].first][idx[e].second];
  }
  auto ker = kernel_basis(Lyap, m);
  auto piv = pivot_columns(Lyap);
  // ker + range = all symmetric matrices (the operator is diagonalizable: its eigenvalues are
  // the sums of two eigenvalues of A, which is diagonalizable); write I in that basis.
  if (ker.size() + piv.size() != m) throw std::logic_error("invariant_quadratic_form: rank defect");
  RationalMatrix basis(m, std::vector<Rational>(m));
  for (std::size_t k = 0; k < ker.size(); ++k)
    for (std::size_t e = 0; e < m; ++e) basis[e][k] = ker[k][e];
  for (std::size_t k = 0; k < piv.size(); ++k)
    for (std::size_t e = 0; e < m; ++e) basis[e][ker.size() + k] = Lyap[e][piv[k]];
  std::vector<Rational> vecI(m);
  for (std::size_t e = 0; e < m; ++e) vecI[e] = idx[e].first == idx[e].second ? 1 : 0;
  std::vector<Rational> c;
  try {
    c = solve(basis, vecI);
  } catch (const std::domain_error&) {
    throw std::logic_error("invariant_quadratic_form: kernel and range are not complementary (A not diagonalizable)");
  }
  RationalMatrix Q(r, std::vector<Rational>(r));
  for (std::size_t k = 0; k < ker.size(); ++k)
    for (std::size_t e = 0; e < m; ++e) {
      Q[idx[e].first][idx[e].second] += c[k] * ker[k][e];
      if (idx[e].first != idx[e].second) Q[idx[e].second][idx[e].first] += c[k] * ker[k][e];
    }
  return Q;
}

LtiReduction lti_reduce(const RationalMatrix& A, const std::vector<Rational>& b) {
  LtiReduction R;
  R.n = static_cast<int>(A.size());
  R.A = A;
  R.b = b;
  const int n = R.n;
  R.chi = characteristic_polynomial(A);
  ImaginaryAxisSplit split = split_imaginary_axis(R.chi);
  if (split.right_half_plane_root)
    throw InputError("system", "A has an eigenvalue with positive real part (characteristic polynomial " +
                                   R.chi.to_string("s") + "): not covered by the paper, which needs Re <= 0");
  R.critical = split.critical;
  R.stable = split.stable;
  R.r = R.critical.degree();
  const int r = R.r;
  if (r == 0)
    throw InputError("system", "A is Hurwitz (every eigenvalue has Re < 0): u = 0 already stabilizes it, there is no "
                               "critical part to certify");

  // x2 = Pi x: Pi's rows span ker critical(A'), the annihilator of the stable subspace.
  R.Pi = kernel_basis(evaluate_at(R.critical, transpose(A)), static_cast<std::size_t>(n));
  require_identity(static_cast<int>(R.Pi.size()) == r, "dim ker critical(A') = deg critical");
  R.A2 = induced_map(R.Pi, A);
  require_identity(multiply(R.A2, R.Pi) == multiply(R.Pi, A), "Pi A = A2 Pi");
  R.B2 = multiply(R.Pi, b);
  int rk = rank(kalman_matrix(R.A2, R.B2));
  if (rk < r)
    throw InputError("system", "the critical part (the eigenvalues on the imaginary axis, dimension " + std::to_string(r) +
                                   ") is not controllable (Kalman rank " + std::to_string(rk) +
                                   "): (A, b) is not stabilizable");

  // Classify the critical eigenvalues: critical = s^k h0(s), h0(0) != 0.
  int k = 0;
  while (R.critical.coefficient(k) == 0) ++k;
  std::vector<Rational> h0c(R.critical.coefficients().begin() + k, R.critical.coefficients().end());
  QPoly h0(h0c);
  if (h0.degree() > 0 && square_free_part(h0) != h0)
    throw InputError("system", "A has a repeated pair of imaginary eigenvalues (" + h0.to_string("s") +
                                   " is not square-free): not covered by the paper (Case 2 needs simple critical eigenvalues)");
  if (h0.degree() > 0 && k >= 2)
    throw InputError("system", "A has the eigenvalue 0 with multiplicity " + std::to_string(k) +
                                   " together with nonzero imaginary eigenvalues: not covered by the paper (Case 1 needs "
                                   "every critical eigenvalue zero, Case 2 every critical eigenvalue simple)");
  if (h0.degree() == 0) {
    R.kind = LtiCase::IntegratorChain;
    R.T = chain_coordinates(R.A2, R.B2);
    RationalMatrix J(static_cast<std::size_t>(r), std::vector<Rational>(static_cast<std::size_t>(r)));
    for (int i = 0; i + 1 < r; ++i) J[i][i + 1] = 1;
    std::vector<Rational> er(static_cast<std::size_t>(r));
    er[static_cast<std::size_t>(r - 1)] = 1;
    require_identity(multiply(R.T, R.A2) == multiply(J, R.T), "T A2 = J T");
    R.F = J;
    R.g = multiply(R.T, R.B2);
    require_identity(R.g == er, "T B2 = e_r");
    finish_coordinates(R);
  } else {
    R.kind = LtiCase::SkewSymmetric;
    R.frequencies = (h0.degree() / 2) + k;
    // The default frame: the canonical invariant form of the given coordinates (a bug if not > 0).
    if (!set_skew_frame(R, identity_matrix(r), invariant_quadratic_form(R.A2)))
      throw std::logic_error("lti_reduce: the canonical invariant form is not positive definite");
  }
  return R;
}

int invariant_form_dimension(const LtiReduction& R) { return R.kind == LtiCase::SkewSymmetric ? R.frequencies : 0; }

RationalMatrix krylov_invariant_form(const LtiReduction& R, const std::vector<Rational>& theta) {
  if (static_cast<int>(theta.size()) != R.frequencies)
    throw InputError("invariant_form", "needs " + std::to_string(R.frequencies) + " entries (one per frequency of the critical part), got " +
                                           std::to_string(theta.size()));
  const RationalMatrix K = kalman_matrix(R.A2, R.B2);
  const RationalMatrix Aw = multiply(multiply(inverse(K), R.A2), K);  // companion matrix of critical(s)
  const RationalMatrix Aw2 = multiply(Aw, Aw);
  const int r = R.r;
  RationalMatrix f(static_cast<std::size_t>(r), std::vector<Rational>(static_cast<std::size_t>(r)));
  RationalMatrix power = identity_matrix(r);
  for (const Rational& t : theta) {
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < r; ++j) f[i][j] += t * power[i][j];
    power = multiply(power, Aw2);
  }
  return multiply(invariant_quadratic_form(Aw), f);
}

void use_invariant_form(LtiReduction& R, const std::vector<Rational>& theta) {
  if (R.kind != LtiCase::SkewSymmetric)
    throw InputError("invariant_form", "does not apply: every critical eigenvalue of A is zero (Case 1)");
  if (!set_skew_frame(R, kalman_matrix(R.A2, R.B2), krylov_invariant_form(R, theta)))
    throw InputError("invariant_form", "gives a form that is not positive definite (an LDL' pivot is <= 0): every "
                                       "frequency needs theta_0 + theta_1 (-w^2) + theta_2 w^4 + ... > 0");
}

}  // namespace pbound
