#include "finerl/explore/density.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

namespace finerl {

namespace {
constexpr double kLog2Pi = 1.8378770664093453;  // ln(2 pi)
}

double gaussian_log_density(std::span<const double> x, std::span<const double> mean,
                            std::span<const double> std) {
  double q = 0.0, logdet = 0.0;
  for (size_t i = 0; i < x.size(); ++i) {
    const double z = (x[i] - mean[i]) / std[i];
    q += z * z;
    logdet += std::log(std[i]);
  }
  return -0.5 * q - logdet - 0.5 * static_cast<double>(x.size()) * kLog2Pi;
}

double ar1_sequence_log_density(std::span<const double> xi, int L, double alpha, std::span<const double> std,
                                std::span<const double> prev) {
  const size_t dim = std.size();
  if (xi.size() != static_cast<size_t>(L) * dim)
    throw std::invalid_argument("ar1_sequence_log_density: xi size");
  const double c = std::sqrt(1.0 - alpha * alpha);
  double q = 0.0, logdet = 0.0;
  for (int k = 0; k < L; ++k) {
    for (size_t i = 0; i < dim; ++i) {
      const double x = xi[static_cast<size_t>(k) * dim + i];
      double mean, s;
      if (k == 0 && prev.empty()) {  // episode start: xi_0 ~ N(0, C)
        mean = 0.0;
        s = std[i];
      } else {  // xi_k | xi_{k-1} ~ N(alpha xi_{k-1}, (1 - alpha^2) C)
        mean = alpha * (k == 0 ? prev[i] : xi[static_cast<size_t>(k - 1) * dim + i]);
        s = c * std[i];
      }
      const double z = (x - mean) / s;
      q += z * z;
      logdet += std::log(s);
    }
  }
  return -0.5 * q - logdet - 0.5 * static_cast<double>(xi.size()) * kLog2Pi;
}

double ar1_sequence_log_density_dense(std::span<const double> xi, int L, double alpha,
                                      std::span<const double> std, std::span<const double> prev) {
  const int dim = static_cast<int>(std.size());
  const int N = L * dim;
  if (xi.size() != static_cast<size_t>(N))
    throw std::invalid_argument("ar1_sequence_log_density_dense: xi size");
  const bool cond = !prev.empty();
  // Lambda_0[l,k] = alpha^|l-k|;  Lambda_1[l,k] = alpha^|l-k| - alpha^(l+k+2)  (TNNLS appendix).
  Eigen::MatrixXd lambda(L, L);
  for (int l = 0; l < L; ++l)
    for (int k = 0; k < L; ++k)
      lambda(l, k) = std::pow(alpha, std::abs(l - k)) - (cond ? std::pow(alpha, l + k + 2) : 0.0);
  // Omega = Lambda (x) C with the vector ordered [xi_0; xi_1; ...] (time outer, action dim inner).
  Eigen::MatrixXd omega = Eigen::MatrixXd::Zero(N, N);
  for (int l = 0; l < L; ++l)
    for (int k = 0; k < L; ++k)
      for (int i = 0; i < dim; ++i) omega(l * dim + i, k * dim + i) = lambda(l, k) * std[i] * std[i];
  // Mean B^L prev = [alpha prev; alpha^2 prev; ...] (zero at an episode start).
  Eigen::VectorXd x(N);
  for (int l = 0; l < L; ++l)
    for (int i = 0; i < dim; ++i)
      x(l * dim + i) = xi[static_cast<size_t>(l * dim + i)] - (cond ? std::pow(alpha, l + 1) * prev[i] : 0.0);
  Eigen::LLT<Eigen::MatrixXd> llt(omega);
  if (llt.info() != Eigen::Success) throw std::runtime_error("ar1_sequence_log_density_dense: Omega not SPD");
  const Eigen::VectorXd z = llt.matrixL().solve(x);
  const double logdet = 2.0 * llt.matrixL().toDenseMatrix().diagonal().array().log().sum();
  return -0.5 * z.squaredNorm() - 0.5 * logdet - 0.5 * N * kLog2Pi;
}

}  // namespace finerl
