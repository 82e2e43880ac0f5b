#pragma once
// Eigen's SimplicialLDLT in an elimination order given from outside (a region's one order,
// param/vertex_order.h): the unknowns renumbered by their rank in the order, so that the
// factorization reorders nothing, and each solve maps the right-hand side there and back.
#include <Eigen/SparseCholesky>
#include <cstddef>
#include <vector>

namespace jz::param {

template <class Scalar>
class OrderedLdlt {
 public:
  using Matrix = Eigen::SparseMatrix<Scalar>;

  /// lower: the lower triangle of a self-adjoint matrix; order[k]: the unknown eliminated k-th
  /// (a permutation of 0 .. lower.rows() - 1).
  OrderedLdlt(const Matrix& lower, const std::vector<int>& order) : rank_(Eigen::Index(order.size())) {
    for (std::size_t k = 0; k < order.size(); ++k) rank_.indices()[order[k]] = int(k);
    Matrix ranked(lower.rows(), lower.cols());
    ranked.template selfadjointView<Eigen::Upper>() = lower.template selfadjointView<Eigen::Lower>().twistedBy(rank_);
    ldlt_.compute(ranked);
  }

  /// False where the factorization failed (not positive definite).
  [[nodiscard]] bool ok() const { return ldlt_.info() == Eigen::Success; }

  template <class Rhs>
  [[nodiscard]] Rhs solve(const Rhs& b) const {
    return rank_.transpose() * ldlt_.solve(rank_ * b);
  }

 private:
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> rank_;  // unknown -> its rank in the order
  Eigen::SimplicialLDLT<Matrix, Eigen::Upper, Eigen::NaturalOrdering<int>> ldlt_;
};

}  // namespace jz::param
