// CHOLMOD (SuiteSparse) supernodal Cholesky: the only file of ours that includes cholmod.h.
// The matrix (both triangles stored) is passed without copy as a symmetric matrix whose upper
// triangle is read (stype = 1): with a fill-reducing permutation CHOLMOD's supernodal
// factorisation then forms P A P' with one transpose, where the lower triangle costs two. The
// analysis (AMD ordering) is kept until the pattern changes.
//
// Debian 12's CHOLMOD (SuiteSparse 5.12) opens OpenMP regions in its supernodal factorisation
// with num_threads(4), a constant of its build, whatever the program's thread count: on 2 cores
// those forks cost more than the work (the 1e5-node pressure factorisation took 3.9 s of wall
// clock for 0.8 s of CPU). Its calls therefore run their regions inline on the calling thread
// (InlineOpenMpRegions); the dense kernels go to the BLAS (Debian's libopenblas0-serial, see
// README).
#include <cholmod.h>

#include <stdexcept>

#include "pfem/inline_openmp_regions.hpp"
#include "pfem/linear_solver.hpp"

namespace tf::pfem {
namespace {

class CholmodSolver final : public SpdSolver {
public:
  CholmodSolver() {
    cholmod_start(&common_);
    common_.supernodal = CHOLMOD_SUPERNODAL;  // LL^T always, so an indefinite matrix is detected
    common_.nmethods = 1;                     // AMD only: the ordering is redone every step
    common_.method[0].ordering = CHOLMOD_AMD;
  }
  ~CholmodSolver() override {
    if (factor_) cholmod_free_factor(&factor_, &common_);
    cholmod_finish(&common_);
  }
  CholmodSolver(const CholmodSolver&) = delete;
  CholmodSolver& operator=(const CholmodSolver&) = delete;

  void analyze(const SparseMatrix& A) override {
    const InlineOpenMpRegions inline_regions;
    if (factor_) cholmod_free_factor(&factor_, &common_);
    cholmod_sparse view = view_of(A);
    factor_ = cholmod_analyze(&view, &common_);
    if (!factor_) throw std::runtime_error("CHOLMOD analysis failed");
  }

  void factorize(const SparseMatrix& A) override {
    if (!factor_) analyze(A);
    const InlineOpenMpRegions inline_regions;
    cholmod_sparse view = view_of(A);
    cholmod_factorize(&view, factor_, &common_);
    if (common_.status != CHOLMOD_OK || factor_->minor < factor_->n) throw std::runtime_error("CHOLMOD: matrix not positive definite");
  }

  void solve(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) override {
    const InlineOpenMpRegions inline_regions;
    cholmod_dense b{};
    b.nrow = static_cast<size_t>(B.rows());
    b.ncol = static_cast<size_t>(B.cols());
    b.nzmax = b.nrow * b.ncol;
    b.d = b.nrow;
    b.x = const_cast<double*>(B.data());
    b.xtype = CHOLMOD_REAL;
    b.dtype = CHOLMOD_DOUBLE;
    cholmod_dense* x = cholmod_solve(CHOLMOD_A, factor_, &b, &common_);
    if (!x) throw std::runtime_error("CHOLMOD solve failed");
    X = Eigen::Map<const Eigen::MatrixXd>(static_cast<const double*>(x->x), B.rows(), B.cols());
    cholmod_free_dense(&x, &common_);
  }

private:
  static cholmod_sparse view_of(const SparseMatrix& A) {
    cholmod_sparse s{};
    s.nrow = static_cast<size_t>(A.rows());
    s.ncol = static_cast<size_t>(A.cols());
    s.nzmax = static_cast<size_t>(A.nonZeros());
    s.p = const_cast<int*>(A.outerIndexPtr());
    s.i = const_cast<int*>(A.innerIndexPtr());
    s.x = const_cast<double*>(A.valuePtr());
    s.stype = 1;
    s.itype = CHOLMOD_INT;
    s.xtype = CHOLMOD_REAL;
    s.dtype = CHOLMOD_DOUBLE;
    s.sorted = 1;
    s.packed = 1;
    return s;
  }

  cholmod_common common_{};
  cholmod_factor* factor_ = nullptr;
};

}  // namespace

std::unique_ptr<SpdSolver> make_cholmod_solver() { return std::make_unique<CholmodSolver>(); }

}  // namespace tf::pfem
