#include "odosil/plant/integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace odosil::plant {
namespace {
// CVODE's messages are kept (not printed) and reported with the failure that caused them;
// CVodeGetDky's "illegal k" when probing the current order is expected and ignored.
thread_local std::string g_last_cvode_message;
void error_handler(int /*code*/, const char* module, const char* function, char* msg, void* /*user*/) {
  g_last_cvode_message = std::string(module) + "/" + function + ": " + msg;
}
void check(int flag, const char* what) {
  if (flag < 0)
    throw std::runtime_error(std::string("CVODE: ") + what + " failed (flag " + std::to_string(flag) +
                             "): " + g_last_cvode_message);
}

// A plain column-major n x n matrix for the structured mode: CVODE copies the saved
// Jacobian and forms I - gamma J at every linear-solver setup; contiguous storage makes
// these two passes vectorisable (SUNDIALS' dense matrix indexes through column pointers).
struct FlatMatrix {
  sunindextype n = 0;
  std::vector<double> a;  // a[j * n + i]
};
FlatMatrix* flat(SUNMatrix A) { return static_cast<FlatMatrix*>(A->content); }
SUNMatrix flat_matrix(sunindextype n, SUNContext ctx);
SUNMatrix_ID flat_id(SUNMatrix) { return SUNMATRIX_CUSTOM; }
SUNMatrix flat_clone(SUNMatrix A) { return flat_matrix(flat(A)->n, A->sunctx); }
void flat_destroy(SUNMatrix A) {
  if (A == nullptr) return;
  delete flat(A);
  A->content = nullptr;
  SUNMatFreeEmpty(A);
}
int flat_zero(SUNMatrix A) {
  std::fill(flat(A)->a.begin(), flat(A)->a.end(), 0.0);
  return 0;
}
int flat_copy(SUNMatrix A, SUNMatrix B) {  // B = A
  flat(B)->a = flat(A)->a;
  return 0;
}
int flat_scaleaddi(realtype c, SUNMatrix A) {  // A = c A + I
  FlatMatrix& m = *flat(A);
  for (double& x : m.a) x *= c;
  for (sunindextype j = 0; j < m.n; ++j) m.a[static_cast<std::size_t>(j * m.n + j)] += 1.0;
  return 0;
}
SUNMatrix flat_matrix(sunindextype n, SUNContext ctx) {
  SUNMatrix A = SUNMatNewEmpty(ctx);
  if (A == nullptr) return nullptr;
  A->ops->getid = flat_id;
  A->ops->clone = flat_clone;
  A->ops->destroy = flat_destroy;
  A->ops->zero = flat_zero;
  A->ops->copy = flat_copy;
  A->ops->scaleaddi = flat_scaleaddi;
  auto* m = new FlatMatrix;
  m->n = n;
  m->a.assign(static_cast<std::size_t>(n * n), 0.0);
  A->content = m;
  return A;
}

// Structured direct solver for the Newton matrix A = I - gamma J (Integrator's header).
// Rows with a nonzero diagonal and at most one other nonzero, whose column is not itself
// such a row, are eliminated first (x_i = (b_i - c_i x_j) / d_i); the remaining m x m
// Schur complement S = A_RR - sum_i A_Ri (c_i / d_i) e_j^T is factorised by Gaussian
// elimination with partial pivoting. Exact (no approximation): the same linear system.
struct StructuredLs {
  int n = 0, m = 0;
  std::vector<int> elim;           // eliminated rows, in index order
  std::vector<int> partner;        // per eliminated row: its other column or -1
  std::vector<double> d, c;        // diagonal and off-diagonal of each eliminated row
  std::vector<int> rest;           // remaining rows/columns, in index order
  std::vector<int> pos;            // index -> position in rest, -1 if eliminated
  std::vector<double> S;           // m x m, column-major, LU in place
  std::vector<int> piv;            // row interchanges
  std::vector<double> Are;         // |elim| columns of m: A[rest[r], elim[k]] at k * m + r
  std::vector<double> t, rhs;
  const long* jac_version = nullptr;  // bumped by the Jacobian function at every new J
  long pattern_version = -1;          // J version the elimination pattern was found on
  sunindextype last_flag = 0;
};

StructuredLs* sls(SUNLinearSolver LS) { return static_cast<StructuredLs*>(LS->content); }
SUNLinearSolver_Type sls_type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID sls_id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int sls_init(SUNLinearSolver) { return SUNLS_SUCCESS; }
sunindextype sls_lastflag(SUNLinearSolver LS) { return sls(LS)->last_flag; }

// The elimination pattern from the nonzeros of A (= those of J off the diagonal).
void sls_pattern(StructuredLs& L, const double* a) {
  const int n = L.n;
  auto at = [a, n](int i, int j) { return a[static_cast<std::size_t>(j) * n + i]; };
  std::vector<int> count(static_cast<std::size_t>(n), 0), other(static_cast<std::size_t>(n), -1);
  for (int j = 0; j < n; ++j) {
    const double* col = a + static_cast<std::size_t>(j) * n;
    for (int i = 0; i < n; ++i)
      if (i != j && col[i] != 0.0) {
        ++count[static_cast<std::size_t>(i)];
        other[static_cast<std::size_t>(i)] = j;
      }
  }
  auto cand = [&](int i) { return count[static_cast<std::size_t>(i)] <= 1 && at(i, i) != 0.0; };
  L.elim.clear();
  L.partner.clear();
  L.rest.clear();
  for (int i = 0; i < n; ++i) {
    const int j = count[static_cast<std::size_t>(i)] == 0 ? -1 : other[static_cast<std::size_t>(i)];
    if (cand(i) && (j < 0 || !cand(j))) {
      L.elim.push_back(i);
      L.partner.push_back(j);
    } else {
      L.rest.push_back(i);
    }
  }
  L.m = static_cast<int>(L.rest.size());
  L.pos.assign(static_cast<std::size_t>(n), -1);
  for (int r = 0; r < L.m; ++r) L.pos[static_cast<std::size_t>(L.rest[static_cast<std::size_t>(r)])] = r;
}

int sls_setup(SUNLinearSolver LS, SUNMatrix A) {
  StructuredLs& L = *sls(LS);
  const int n = L.n;
  const double* a = flat(A)->a.data();  // column-major: a[j * n + i]
  auto at = [a, n](int i, int j) { return a[static_cast<std::size_t>(j) * n + i]; };
  bool fresh = L.jac_version == nullptr || *L.jac_version != L.pattern_version;
  for (int pass = 0; pass < 2; ++pass) {
    if (fresh) {
      sls_pattern(L, a);
      L.pattern_version = L.jac_version != nullptr ? *L.jac_version : -1;
    }
    const int ne = static_cast<int>(L.elim.size());
    L.d.resize(static_cast<std::size_t>(ne));
    L.c.resize(static_cast<std::size_t>(ne));
    bool ok = true;
    for (int k = 0; k < ne; ++k) {
      const int i = L.elim[static_cast<std::size_t>(k)], j = L.partner[static_cast<std::size_t>(k)];
      L.d[static_cast<std::size_t>(k)] = at(i, i);
      L.c[static_cast<std::size_t>(k)] = j >= 0 ? at(i, j) : 0.0;
      if (at(i, i) == 0.0) ok = false;
    }
    if (ok) break;
    fresh = true;  // a diagonal became zero: find the pattern again
  }
  const int m = L.m, ne = static_cast<int>(L.elim.size());
  L.S.resize(static_cast<std::size_t>(m) * m);
  L.Are.resize(static_cast<std::size_t>(m) * ne);
  for (int q = 0; q < m; ++q) {
    const double* col = a + static_cast<std::size_t>(L.rest[static_cast<std::size_t>(q)]) * n;
    double* Sq = &L.S[static_cast<std::size_t>(q) * m];
    for (int r = 0; r < m; ++r) Sq[r] = col[L.rest[static_cast<std::size_t>(r)]];
  }
  for (int k = 0; k < ne; ++k) {
    const double* col = a + static_cast<std::size_t>(L.elim[static_cast<std::size_t>(k)]) * n;
    double* Ak = &L.Are[static_cast<std::size_t>(k) * m];
    for (int r = 0; r < m; ++r) Ak[r] = col[L.rest[static_cast<std::size_t>(r)]];
    const int j = L.partner[static_cast<std::size_t>(k)];
    if (j < 0) continue;
    const double f = L.c[static_cast<std::size_t>(k)] / L.d[static_cast<std::size_t>(k)];
    double* Sj = &L.S[static_cast<std::size_t>(L.pos[static_cast<std::size_t>(j)]) * m];
    for (int r = 0; r < m; ++r) Sj[r] -= Ak[r] * f;
  }
  // LU with partial pivoting (column-major, right-looking).
  L.piv.assign(static_cast<std::size_t>(m), 0);
  double* S = L.S.data();
  for (int k = 0; k < m; ++k) {
    double* Sk = S + static_cast<std::size_t>(k) * m;
    int p = k;
    double best = std::fabs(Sk[k]);
    for (int r = k + 1; r < m; ++r)
      if (std::fabs(Sk[r]) > best) { best = std::fabs(Sk[r]); p = r; }
    L.piv[static_cast<std::size_t>(k)] = p;
    if (best == 0.0) { L.last_flag = k + 1; return SUNLS_LUFACT_FAIL; }
    if (p != k)
      for (int q = 0; q < m; ++q) std::swap(S[static_cast<std::size_t>(q) * m + k], S[static_cast<std::size_t>(q) * m + p]);
    const double inv = 1.0 / Sk[k];
    for (int r = k + 1; r < m; ++r) Sk[r] *= inv;
    for (int q = k + 1; q < m; ++q) {
      double* Sq = S + static_cast<std::size_t>(q) * m;
      const double f = Sq[k];
      if (f == 0.0) continue;
      for (int r = k + 1; r < m; ++r) Sq[r] -= Sk[r] * f;
    }
  }
  L.last_flag = 0;
  return SUNLS_SUCCESS;
}

int sls_solve(SUNLinearSolver LS, SUNMatrix /*A*/, N_Vector x, N_Vector b, realtype /*tol*/) {
  StructuredLs& L = *sls(LS);
  const int m = L.m, ne = static_cast<int>(L.elim.size());
  const double* bb = N_VGetArrayPointer(b);
  L.t.resize(static_cast<std::size_t>(ne));
  L.rhs.resize(static_cast<std::size_t>(m));
  double* z = L.rhs.data();
  for (int r = 0; r < m; ++r) z[r] = bb[L.rest[static_cast<std::size_t>(r)]];
  for (int k = 0; k < ne; ++k) {
    const double tk = bb[L.elim[static_cast<std::size_t>(k)]] / L.d[static_cast<std::size_t>(k)];
    L.t[static_cast<std::size_t>(k)] = tk;
    if (tk == 0.0) continue;
    const double* Ak = &L.Are[static_cast<std::size_t>(k) * m];
    for (int r = 0; r < m; ++r) z[r] -= Ak[r] * tk;
  }
  const double* S = L.S.data();
  for (int k = 0; k < m; ++k) {  // z <- P z: all the interchanges first (as LAPACK's getrs)
    const int p = L.piv[static_cast<std::size_t>(k)];
    if (p != k) std::swap(z[k], z[p]);
  }
  for (int k = 0; k < m; ++k) {  // L y = P z (unit lower)
    const double zk = z[k];
    if (zk == 0.0) continue;
    const double* Sk = S + static_cast<std::size_t>(k) * m;
    for (int r = k + 1; r < m; ++r) z[r] -= Sk[r] * zk;
  }
  for (int k = m - 1; k >= 0; --k) {  // U x = y
    const double* Sk = S + static_cast<std::size_t>(k) * m;
    z[k] /= Sk[k];
    const double zk = z[k];
    if (zk == 0.0) continue;
    for (int r = 0; r < k; ++r) z[r] -= Sk[r] * zk;
  }
  double* xx = N_VGetArrayPointer(x);
  for (int r = 0; r < m; ++r) xx[L.rest[static_cast<std::size_t>(r)]] = z[r];
  for (int k = 0; k < ne; ++k) {
    const int j = L.partner[static_cast<std::size_t>(k)];
    double v = L.t[static_cast<std::size_t>(k)];
    if (j >= 0) v -= (L.c[static_cast<std::size_t>(k)] / L.d[static_cast<std::size_t>(k)]) * z[L.pos[static_cast<std::size_t>(j)]];
    xx[L.elim[static_cast<std::size_t>(k)]] = v;
  }
  L.last_flag = 0;
  return SUNLS_SUCCESS;
}

int sls_free(SUNLinearSolver LS) {
  if (LS == nullptr) return SUNLS_SUCCESS;
  delete sls(LS);
  LS->content = nullptr;
  SUNLinSolFreeEmpty(LS);
  return SUNLS_SUCCESS;
}

SUNLinearSolver structured_ls(int n, SUNContext ctx, const long* jac_version) {
  SUNLinearSolver LS = SUNLinSolNewEmpty(ctx);
  if (LS == nullptr) return nullptr;
  LS->ops->gettype = sls_type;
  LS->ops->getid = sls_id;
  LS->ops->initialize = sls_init;
  LS->ops->setup = sls_setup;
  LS->ops->solve = sls_solve;
  LS->ops->lastflag = sls_lastflag;
  LS->ops->free = sls_free;
  auto* L = new StructuredLs;
  L->n = n;
  L->jac_version = jac_version;
  LS->content = L;
  return LS;
}
}  // namespace

struct Integrator::Impl {
  OdeSystem* system = nullptr;
  SUNContext ctx = nullptr;
  void* cvode = nullptr;
  N_Vector y = nullptr;
  N_Vector abstol = nullptr;
  N_Vector tmp = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  int nroots = 0;
  // Structured mode (Integrator's header): own difference-quotient Jacobian, kept over a reset.
  bool structured = false;
  bool reuse_jacobian = false;   // the next Jacobian request may take the cached one
  std::vector<double> jac;        // cached J, column-major n x n (empty: none yet)
  long jac_version = 0;           // bumped at every J handed to CVODE (the solver's pattern key)
  N_Vector ewt = nullptr;
  N_Vector ftmp = nullptr;
};

namespace {
int rhs_trampoline(realtype t, N_Vector y, N_Vector ydot, void* user) {
  static_cast<Integrator::Impl*>(user)->system->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  return 0;
}
int root_trampoline(realtype t, N_Vector y, realtype* g, void* user) {
  static_cast<Integrator::Impl*>(user)->system->roots(t, N_VGetArrayPointer(y), g);
  return 0;
}
// Dense difference-quotient Jacobian with CVODE's own increments (cvLsDenseDQJac); the
// first request after a reset() returns the Jacobian of the previous segment instead (a
// modified Newton iteration only needs an approximate J: if it fails to converge, CVODE
// reduces the step and asks again, and that request is computed afresh).
int jac_trampoline(realtype t, N_Vector y, N_Vector fy, SUNMatrix J, void* user, N_Vector, N_Vector, N_Vector) {
  Integrator::Impl& m = *static_cast<Integrator::Impl*>(user);
  const sunindextype n = flat(J)->n;
  double* out = flat(J)->a.data();
  const std::size_t nn = static_cast<std::size_t>(n) * static_cast<std::size_t>(n);
  ++m.jac_version;
  if (m.reuse_jacobian && m.jac.size() == nn) {
    m.reuse_jacobian = false;
    for (std::size_t k = 0; k < nn; ++k) out[k] = m.jac[k];
    return 0;
  }
  m.reuse_jacobian = false;
  CVodeGetErrWeights(m.cvode, m.ewt);
  realtype h = 0.0;
  CVodeGetCurrentStep(m.cvode, &h);
  const double* ew = N_VGetArrayPointer(m.ewt);
  double* yy = N_VGetArrayPointer(y);
  const double* f0 = N_VGetArrayPointer(fy);
  double* f1 = N_VGetArrayPointer(m.ftmp);
  const double uround = 2.220446049250313e-16;  // DBL_EPSILON, CVODE's uround
  const double srur = std::sqrt(uround);
  const double fnorm = N_VWrmsNorm(fy, m.ewt);
  const double min_inc = fnorm != 0.0 ? 1000.0 * std::fabs(h) * uround * static_cast<double>(n) * fnorm : 1.0;
  for (sunindextype j = 0; j < n; ++j) {
    const double saved = yy[j];
    const double inc = std::max(srur * std::fabs(saved), min_inc / ew[j]);
    yy[j] += inc;
    m.system->rhs(t, yy, f1);
    yy[j] = saved;
    const double inv = 1.0 / inc;
    double* col = out + static_cast<std::size_t>(j) * static_cast<std::size_t>(n);
    for (sunindextype i = 0; i < n; ++i) col[i] = inv * (f1[i] - f0[i]);
  }
  m.jac.assign(out, out + nn);
  return 0;
}
}  // namespace

std::vector<double> structured_solve(int n, const std::vector<double>& a_colmajor, const std::vector<double>& b) {
  SUNContext ctx = nullptr;
  check(SUNContext_Create(nullptr, &ctx), "SUNContext_Create");
  SUNMatrix A = flat_matrix(n, ctx);
  SUNLinearSolver LS = structured_ls(n, ctx, nullptr);
  N_Vector bv = N_VNew_Serial(n, ctx), xv = N_VNew_Serial(n, ctx);
  flat(A)->a = a_colmajor;
  for (int i = 0; i < n; ++i) NV_Ith_S(bv, i) = b[static_cast<std::size_t>(i)];
  std::vector<double> x;
  const int flag = SUNLinSolSetup(LS, A);
  if (flag == SUNLS_SUCCESS && SUNLinSolSolve(LS, A, xv, bv, 0.0) == SUNLS_SUCCESS)
    x.assign(N_VGetArrayPointer(xv), N_VGetArrayPointer(xv) + n);
  N_VDestroy(xv);
  N_VDestroy(bv);
  SUNLinSolFree(LS);
  SUNMatDestroy(A);
  SUNContext_Free(&ctx);
  return x;
}

Integrator::Integrator(OdeSystem& system, int n, double rel_tol, const std::vector<double>& abs_tol,
                       double max_step_s, bool structured)
    : impl_(new Impl), n_(n), coeffs_(static_cast<std::size_t>((kMaxOrder + 1) * n), 0.0) {
  Impl& m = *impl_;
  m.system = &system;
  m.structured = structured;
  check(SUNContext_Create(nullptr, &m.ctx), "SUNContext_Create");
  m.y = N_VNew_Serial(n, m.ctx);
  m.abstol = N_VNew_Serial(n, m.ctx);
  m.tmp = N_VNew_Serial(n, m.ctx);
  if (m.y == nullptr || m.abstol == nullptr || m.tmp == nullptr) throw std::runtime_error("CVODE: N_VNew_Serial failed");
  N_VConst(0.0, m.y);
  for (int i = 0; i < n; ++i) NV_Ith_S(m.abstol, i) = abs_tol[static_cast<std::size_t>(i)];
  m.cvode = CVodeCreate(CV_BDF, m.ctx);
  if (m.cvode == nullptr) throw std::runtime_error("CVODE: CVodeCreate failed");
  check(CVodeInit(m.cvode, rhs_trampoline, 0.0, m.y), "CVodeInit");
  check(CVodeSetErrHandlerFn(m.cvode, error_handler, nullptr), "CVodeSetErrHandlerFn");
  check(CVodeSetUserData(m.cvode, &m), "CVodeSetUserData");
  check(CVodeSVtolerances(m.cvode, rel_tol, m.abstol), "CVodeSVtolerances");
  m.A = structured ? flat_matrix(n, m.ctx) : SUNDenseMatrix(n, n, m.ctx);
  m.LS = structured ? structured_ls(n, m.ctx, &m.jac_version) : SUNLinSol_Dense(m.y, m.A, m.ctx);
  if (m.A == nullptr || m.LS == nullptr) throw std::runtime_error("CVODE: dense linear solver creation failed");
  check(CVodeSetLinearSolver(m.cvode, m.LS, m.A), "CVodeSetLinearSolver");
  if (structured) {
    m.ewt = N_VNew_Serial(n, m.ctx);
    m.ftmp = N_VNew_Serial(n, m.ctx);
    if (m.ewt == nullptr || m.ftmp == nullptr) throw std::runtime_error("CVODE: N_VNew_Serial failed");
    check(CVodeSetJacFn(m.cvode, jac_trampoline), "CVodeSetJacFn");
  }
  check(CVodeSetMaxNumSteps(m.cvode, 1000000), "CVodeSetMaxNumSteps");
  check(CVodeSetMaxStep(m.cvode, max_step_s), "CVodeSetMaxStep");
  check(CVodeSetMaxOrd(m.cvode, kMaxOrder), "CVodeSetMaxOrd");
  m.nroots = system.num_roots();
  check(CVodeRootInit(m.cvode, m.nroots, root_trampoline), "CVodeRootInit");
  check(CVodeSetNoInactiveRootWarn(m.cvode), "CVodeSetNoInactiveRootWarn");
}

Integrator::~Integrator() {
  Impl& m = *impl_;
  CVodeFree(&m.cvode);
  SUNLinSolFree(m.LS);
  SUNMatDestroy(m.A);
  if (m.ewt != nullptr) N_VDestroy(m.ewt);
  if (m.ftmp != nullptr) N_VDestroy(m.ftmp);
  N_VDestroy(m.tmp);
  N_VDestroy(m.abstol);
  N_VDestroy(m.y);
  SUNContext_Free(&m.ctx);
}

void Integrator::reset(double t0_s, const double* y0, const std::vector<int>& root_directions) {
  Impl& m = *impl_;
  double* yp = N_VGetArrayPointer(m.y);
  for (int i = 0; i < n_; ++i) yp[i] = y0[i];
  long steps = 0;
  CVodeGetNumSteps(m.cvode, &steps);
  steps_before_reset_ += steps;
  check(CVodeReInit(m.cvode, t0_s, m.y), "CVodeReInit");
  m.reuse_jacobian = m.structured;
  if (m.nroots > 0) {  // CVODE rejects a direction array when no root function is set
    std::vector<int> dirs(root_directions);
    check(CVodeSetRootDirection(m.cvode, dirs.data()), "CVodeSetRootDirection");
  }
  t_ = tn_ = t0_s;
  hu_ = 0.0;
  degree_ = 0;
  for (int i = 0; i < n_; ++i) coeffs_[static_cast<std::size_t>(i)] = y0[i];
}

void Integrator::set_stop_time(double t_stop_s) {
  check(CVodeSetStopTime(impl_->cvode, t_stop_s), "CVodeSetStopTime");
}

Integrator::Result Integrator::step() {
  Impl& m = *impl_;
  realtype tret = 0.0;
  const int flag = CVode(m.cvode, t_ + 1.0, m.y, &tret, CV_ONE_STEP);
  check(flag, "CVode step");
  t_ = tret;
  refresh_dense();
  if (flag == CV_ROOT_RETURN) return Result::kRoot;
  if (flag == CV_TSTOP_RETURN) return Result::kStop;
  return Result::kStep;
}

void Integrator::refresh_dense() {
  Impl& m = *impl_;
  realtype tcur = 0.0, hlast = 0.0;
  check(CVodeGetCurrentTime(m.cvode, &tcur), "CVodeGetCurrentTime");
  check(CVodeGetLastStep(m.cvode, &hlast), "CVodeGetLastStep");
  tn_ = tcur;
  hu_ = hlast;
  // Taylor coefficients of the interpolant at tn: d^k y / dt^k / k!, k = 0..q.
  degree_ = 0;
  double fact = 1.0;
  for (int k = 0; k <= kMaxOrder; ++k) {
    if (k > 0) fact *= k;
    if (CVodeGetDky(m.cvode, tn_, k, m.tmp) != CV_SUCCESS) break;
    const double* d = N_VGetArrayPointer(m.tmp);
    double* c = &coeffs_[static_cast<std::size_t>(k * n_)];
    for (int i = 0; i < n_; ++i) c[i] = d[i] / fact;
    degree_ = k;
  }
}

const double* Integrator::y() const { return N_VGetArrayPointer(impl_->y); }

void Integrator::dky(double t_s, int k, double* out) const {
  // Evaluates the stored Taylor polynomial (identical to CVODE's interpolant).
  const double dt = t_s - tn_;
  for (int i = 0; i < n_; ++i) {
    double acc = 0.0;
    for (int j = degree_; j >= k; --j) {
      double c = coeffs_[static_cast<std::size_t>(j * n_ + i)];
      for (int q = 0; q < k; ++q) c *= (j - q);
      acc = acc * dt + c;
    }
    out[i] = acc;
  }
}

std::vector<int> Integrator::roots_found() const {
  std::vector<int> r(static_cast<std::size_t>(impl_->nroots), 0);
  if (impl_->nroots > 0) CVodeGetRootInfo(impl_->cvode, r.data());
  return r;
}

long Integrator::num_steps() const {
  long n = 0;
  CVodeGetNumSteps(impl_->cvode, &n);
  return steps_before_reset_ + n;
}

}  // namespace odosil::plant
