#include "sundials_kernels.hpp"

#include <algorithm>
#include <cmath>
#include <new>

namespace screwdyn::detail::sun {

namespace {

constexpr int N = kLength;

// Gives a SUNDIALS object made by one of its *NewEmpty functions a fresh Content; on allocation
// failure frees the object with free_empty and returns nullptr.
template <class Content, class Object, class FreeEmpty>
Object attach_content(Object obj, FreeEmpty free_empty) {
  obj->content = new (std::nothrow) Content();
  if (!obj->content) {
    free_empty(obj);
    return nullptr;
  }
  return obj;
}

// ------------------------------------------------------------------ vector

struct VecContent {
  double d[N] = {};
};
inline double* D(N_Vector v) { return static_cast<VecContent*>(v->content)->d; }

N_Vector_ID v_id(N_Vector) { return SUNDIALS_NVEC_CUSTOM; }

N_Vector v_clone_empty(N_Vector w) {
  N_Vector v = N_VNewEmpty(w->sunctx);
  if (!v) return nullptr;
  if (N_VCopyOps(w, v) != 0) {
    N_VFreeEmpty(v);
    return nullptr;
  }
  return v;
}

N_Vector v_clone(N_Vector w) {
  N_Vector v = v_clone_empty(w);
  if (!v) return nullptr;
  return attach_content<VecContent>(v, N_VFreeEmpty);
}

void v_destroy(N_Vector v) {
  if (!v) return;
  delete static_cast<VecContent*>(v->content);
  v->content = nullptr;
  N_VFreeEmpty(v);
}

void v_space(N_Vector, sunindextype* lrw, sunindextype* liw) {
  *lrw = N;
  *liw = 1;
}
realtype* v_data(N_Vector v) { return D(v); }
sunindextype v_length(N_Vector) { return N; }

// z[i] = f(i) for all i, computed into a local array first: z may be one of f's inputs
// (CVODE passes z == x), so without it the compiler guards the vector loop by overlap tests
// at run time (the same arithmetic either way).
template <class F>
inline void assign(N_Vector z, F f) {
  double t[N];
  for (int i = 0; i < N; ++i) t[i] = f(i);
  std::copy(t, t + N, D(z));
}

void v_linearsum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z) {
  const double *xd = D(x), *yd = D(y);
  assign(z, [=](int i) { return a * xd[i] + b * yd[i]; });
}
void v_const(realtype c, N_Vector z) { std::fill(D(z), D(z) + N, c); }
void v_prod(N_Vector x, N_Vector y, N_Vector z) {
  const double *xd = D(x), *yd = D(y);
  assign(z, [=](int i) { return xd[i] * yd[i]; });
}
void v_div(N_Vector x, N_Vector y, N_Vector z) {
  const double *xd = D(x), *yd = D(y);
  assign(z, [=](int i) { return xd[i] / yd[i]; });
}
void v_scale(realtype c, N_Vector x, N_Vector z) {
  const double* xd = D(x);
  assign(z, [=](int i) { return c * xd[i]; });
}
void v_abs(N_Vector x, N_Vector z) {
  for (int i = 0; i < N; ++i) D(z)[i] = std::abs(D(x)[i]);
}
void v_inv(N_Vector x, N_Vector z) {
  for (int i = 0; i < N; ++i) D(z)[i] = 1.0 / D(x)[i];
}
void v_addconst(N_Vector x, realtype b, N_Vector z) {
  for (int i = 0; i < N; ++i) D(z)[i] = D(x)[i] + b;
}
realtype v_dot(N_Vector x, N_Vector y) {
  double s = 0.0;
  for (int i = 0; i < N; ++i) s += D(x)[i] * D(y)[i];
  return s;
}
realtype v_maxnorm(N_Vector x) {
  double m = 0.0;
  for (int i = 0; i < N; ++i) m = std::max(m, std::abs(D(x)[i]));
  return m;
}
realtype v_wsqrsum(N_Vector x, N_Vector w) {
  double s = 0.0;
  for (int i = 0; i < N; ++i) {
    const double p = D(x)[i] * D(w)[i];
    s += p * p;
  }
  return s;
}
realtype v_wsqrsum_mask(N_Vector x, N_Vector w, N_Vector id) {
  double s = 0.0;
  for (int i = 0; i < N; ++i)
    if (D(id)[i] > 0.0) {
      const double p = D(x)[i] * D(w)[i];
      s += p * p;
    }
  return s;
}
realtype v_wrmsnorm(N_Vector x, N_Vector w) { return std::sqrt(v_wsqrsum(x, w) / N); }
realtype v_wrmsnorm_mask(N_Vector x, N_Vector w, N_Vector id) {
  return std::sqrt(v_wsqrsum_mask(x, w, id) / N);
}
realtype v_min(N_Vector x) {
  double m = D(x)[0];
  for (int i = 1; i < N; ++i) m = std::min(m, D(x)[i]);
  return m;
}
realtype v_wl2norm(N_Vector x, N_Vector w) { return std::sqrt(v_wsqrsum(x, w)); }
realtype v_l1norm(N_Vector x) {
  double s = 0.0;
  for (int i = 0; i < N; ++i) s += std::abs(D(x)[i]);
  return s;
}
void v_compare(realtype c, N_Vector x, N_Vector z) {
  for (int i = 0; i < N; ++i) D(z)[i] = std::abs(D(x)[i]) >= c ? 1.0 : 0.0;
}
booleantype v_invtest(N_Vector x, N_Vector z) {
  booleantype ok = SUNTRUE;
  for (int i = 0; i < N; ++i) {
    if (D(x)[i] == 0.0)
      ok = SUNFALSE;
    else
      D(z)[i] = 1.0 / D(x)[i];
  }
  return ok;
}
booleantype v_constrmask(N_Vector c, N_Vector x, N_Vector m) {
  // same semantics as the serial vector: c = +-2 strict, +-1 non-strict sign constraints
  booleantype ok = SUNTRUE;
  for (int i = 0; i < N; ++i) {
    const double ci = D(c)[i], xi = D(x)[i];
    D(m)[i] = 0.0;
    if (ci == 0.0) continue;
    const bool bad = (std::abs(ci) > 1.5 && xi * ci <= 0.0) || (std::abs(ci) > 0.5 && xi * ci < 0.0);
    if (bad) {
      ok = SUNFALSE;
      D(m)[i] = 1.0;
    }
  }
  return ok;
}
realtype v_minquotient(N_Vector num, N_Vector denom) {
  double m = SUN_BIG_REAL;
  for (int i = 0; i < N; ++i)
    if (D(denom)[i] != 0.0) m = std::min(m, D(num)[i] / D(denom)[i]);
  return m;
}

// fused operations: one pass instead of a loop of linear sums
int v_lincomb(int nv, realtype* c, N_Vector* X, N_Vector z) {
  double acc[N];
  for (int i = 0; i < N; ++i) acc[i] = c[0] * D(X[0])[i];
  for (int j = 1; j < nv; ++j) {
    const double* xj = D(X[j]);
    const double cj = c[j];
    for (int i = 0; i < N; ++i) acc[i] += cj * xj[i];
  }
  std::copy(acc, acc + N, D(z));
  return 0;
}
int v_scaleaddmulti(int nv, realtype* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  const double* xd = D(x);
  for (int j = 0; j < nv; ++j) {
    const double* yd = D(Y[j]);
    const double aj = a[j];
    assign(Z[j], [=](int i) { return aj * xd[i] + yd[i]; });
  }
  return 0;
}
int v_dotmulti(int nv, N_Vector x, N_Vector* Y, realtype* d) {
  for (int j = 0; j < nv; ++j) d[j] = v_dot(x, Y[j]);
  return 0;
}
int v_linearsum_array(int nv, realtype a, N_Vector* X, realtype b, N_Vector* Y, N_Vector* Z) {
  for (int j = 0; j < nv; ++j) v_linearsum(a, X[j], b, Y[j], Z[j]);
  return 0;
}
int v_scale_array(int nv, realtype* c, N_Vector* X, N_Vector* Z) {
  for (int j = 0; j < nv; ++j) v_scale(c[j], X[j], Z[j]);
  return 0;
}
int v_const_array(int nv, realtype c, N_Vector* Z) {
  for (int j = 0; j < nv; ++j) v_const(c, Z[j]);
  return 0;
}
int v_wrmsnorm_array(int nv, N_Vector* X, N_Vector* W, realtype* m) {
  for (int j = 0; j < nv; ++j) m[j] = v_wrmsnorm(X[j], W[j]);
  return 0;
}
int v_wrmsnorm_mask_array(int nv, N_Vector* X, N_Vector* W, N_Vector id, realtype* m) {
  for (int j = 0; j < nv; ++j) m[j] = v_wrmsnorm_mask(X[j], W[j], id);
  return 0;
}
int v_scaleaddmulti_array(int nv, int ns, realtype* a, N_Vector* X, N_Vector** Y,
                          N_Vector** Z) {
  for (int i = 0; i < nv; ++i)
    for (int j = 0; j < ns; ++j)
      for (int k = 0; k < N; ++k) D(Z[j][i])[k] = a[j] * D(X[i])[k] + D(Y[j][i])[k];
  return 0;
}
int v_lincomb_array(int nv, int ns, realtype* c, N_Vector** X, N_Vector* Z) {
  for (int i = 0; i < nv; ++i) {
    double acc[N] = {};
    for (int j = 0; j < ns; ++j)
      for (int k = 0; k < N; ++k) acc[k] += c[j] * D(X[j][i])[k];
    std::copy(acc, acc + N, D(Z[i]));
  }
  return 0;
}

// ------------------------------------------------------------------ block matrix

inline BlockMatrix* B(SUNMatrix m) { return static_cast<BlockMatrix*>(m->content); }

SUNMatrix_ID m_id(SUNMatrix) { return SUNMATRIX_CUSTOM; }
void m_destroy(SUNMatrix m) {
  if (!m) return;
  delete B(m);
  m->content = nullptr;
  SUNMatFreeEmpty(m);
}
SUNMatrix m_clone(SUNMatrix m) { return new_block_matrix(m->sunctx); }
int m_zero(SUNMatrix m) {
  *B(m) = BlockMatrix();
  return 0;
}
int m_copy(SUNMatrix from, SUNMatrix to) {
  *B(to) = *B(from);
  return 0;
}
// A = c A + B
int m_scaleadd(realtype c, SUNMatrix a, SUNMatrix b) {
  BlockMatrix& x = *B(a);
  const BlockMatrix& y = *B(b);
  x.a = c * x.a + y.a;
  x.b = c * x.b + y.b;
  x.P = c * x.P + y.P;
  x.Q = c * x.Q + y.Q;
  return 0;
}
// A = c A + I
int m_scaleaddi(realtype c, SUNMatrix a) {
  BlockMatrix& x = *B(a);
  x.a = c * x.a + 1.0;
  x.b = c * x.b;
  x.P *= c;
  x.Q = c * x.Q + Mat5::Identity();
  return 0;
}
int m_matvec(SUNMatrix a, N_Vector x, N_Vector y) {
  const BlockMatrix& m = *B(a);
  const Eigen::Map<const Vec5> x1(D(x)), x2(D(x) + 5);
  Eigen::Map<Vec5> y1(D(y)), y2(D(y) + 5);
  const Vec5 r1 = m.a * x1 + m.b * x2;
  const Vec5 r2 = m.P * x1 + m.Q * x2;
  y1 = r1;
  y2 = r2;
  return 0;
}
int m_space(SUNMatrix, long* lrw, long* liw) {
  *lrw = 52;
  *liw = 0;
  return 0;
}

// ------------------------------------------------------------------ Schur complement solver

// Gauss-Jordan elimination with partial pivoting; false on a zero or non-finite pivot.
bool invert5(Mat5 a, Mat5& inv) {
  inv.setIdentity();
  for (int c = 0; c < 5; ++c) {
    int p = c;
    for (int r = c + 1; r < 5; ++r)
      if (std::abs(a(r, c)) > std::abs(a(p, c))) p = r;
    const double pivot = a(p, c);
    if (!(std::abs(pivot) > 0.0) || !std::isfinite(pivot)) return false;
    if (p != c) {
      a.row(p).swap(a.row(c));
      inv.row(p).swap(inv.row(c));
    }
    const double s = 1.0 / pivot;
    a.row(c) *= s;
    inv.row(c) *= s;
    for (int r = 0; r < 5; ++r) {
      if (r == c) continue;
      const double f = a(r, c);
      if (f == 0.0) continue;
      a.row(r) -= f * a.row(c);
      inv.row(r) -= f * inv.row(c);
    }
  }
  return inv.allFinite();
}

struct SolverContent {
  Mat5 inverse = Mat5::Identity();  // of the Schur complement: a solve is one product
  double a = 1.0, b = 0.0;
  sunindextype last_flag = 0;
};
inline SolverContent* S(SUNLinearSolver s) { return static_cast<SolverContent*>(s->content); }

SUNLinearSolver_Type ls_type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID ls_id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int ls_initialize(SUNLinearSolver s) {
  S(s)->last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}
int ls_setup(SUNLinearSolver s, SUNMatrix A) {
  SolverContent& c = *S(s);
  const BlockMatrix& m = *B(A);
  if (m.a == 0.0 || !std::isfinite(m.a)) {
    c.last_flag = 1;
    return SUNLS_LUFACT_FAIL;
  }
  const Mat5 schur = m.Q - (m.b / m.a) * m.P;
  if (!invert5(schur, c.inverse)) {
    c.last_flag = 2;
    return SUNLS_LUFACT_FAIL;  // a singular Newton matrix: recoverable, as for the dense LU
  }
  c.a = m.a;
  c.b = m.b;
  c.last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}
int ls_solve(SUNLinearSolver s, SUNMatrix A, N_Vector x, N_Vector rhs, realtype) {
  SolverContent& c = *S(s);
  const BlockMatrix& m = *B(A);
  const Eigen::Map<const Vec5> r1(D(rhs)), r2(D(rhs) + 5);
  const Vec5 x2 = c.inverse * (r2 - m.P * (r1 / c.a));
  const Vec5 x1 = (r1 - c.b * x2) / c.a;
  Eigen::Map<Vec5>(D(x)) = x1;
  Eigen::Map<Vec5>(D(x) + 5) = x2;
  c.last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}
sunindextype ls_lastflag(SUNLinearSolver s) { return S(s)->last_flag; }
int ls_space(SUNLinearSolver, long* lrw, long* liw) {
  *lrw = 27;
  *liw = 5;
  return SUNLS_SUCCESS;
}
int ls_free(SUNLinearSolver s) {
  if (!s) return SUNLS_SUCCESS;
  delete S(s);
  s->content = nullptr;
  SUNLinSolFreeEmpty(s);
  return SUNLS_SUCCESS;
}

}  // namespace

N_Vector new_vector(SUNContext ctx) {
  N_Vector v = N_VNewEmpty(ctx);
  if (!v) return nullptr;
  N_Vector_Ops o = v->ops;
  o->nvgetvectorid = v_id;
  o->nvclone = v_clone;
  o->nvcloneempty = v_clone_empty;
  o->nvdestroy = v_destroy;
  o->nvspace = v_space;
  o->nvgetarraypointer = v_data;
  o->nvgetlength = v_length;
  o->nvgetlocallength = v_length;
  o->nvlinearsum = v_linearsum;
  o->nvconst = v_const;
  o->nvprod = v_prod;
  o->nvdiv = v_div;
  o->nvscale = v_scale;
  o->nvabs = v_abs;
  o->nvinv = v_inv;
  o->nvaddconst = v_addconst;
  o->nvdotprod = v_dot;
  o->nvmaxnorm = v_maxnorm;
  o->nvwrmsnorm = v_wrmsnorm;
  o->nvwrmsnormmask = v_wrmsnorm_mask;
  o->nvmin = v_min;
  o->nvwl2norm = v_wl2norm;
  o->nvl1norm = v_l1norm;
  o->nvcompare = v_compare;
  o->nvinvtest = v_invtest;
  o->nvconstrmask = v_constrmask;
  o->nvminquotient = v_minquotient;
  o->nvlinearcombination = v_lincomb;
  o->nvscaleaddmulti = v_scaleaddmulti;
  o->nvdotprodmulti = v_dotmulti;
  o->nvlinearsumvectorarray = v_linearsum_array;
  o->nvscalevectorarray = v_scale_array;
  o->nvconstvectorarray = v_const_array;
  o->nvwrmsnormvectorarray = v_wrmsnorm_array;
  o->nvwrmsnormmaskvectorarray = v_wrmsnorm_mask_array;
  o->nvscaleaddmultivectorarray = v_scaleaddmulti_array;
  o->nvlinearcombinationvectorarray = v_lincomb_array;
  o->nvdotprodlocal = v_dot;
  o->nvmaxnormlocal = v_maxnorm;
  o->nvminlocal = v_min;
  o->nvl1normlocal = v_l1norm;
  o->nvinvtestlocal = v_invtest;
  o->nvconstrmasklocal = v_constrmask;
  o->nvminquotientlocal = v_minquotient;
  o->nvwsqrsumlocal = v_wsqrsum;
  o->nvwsqrsummasklocal = v_wsqrsum_mask;
  return attach_content<VecContent>(v, N_VFreeEmpty);
}

SUNMatrix new_block_matrix(SUNContext ctx) {
  SUNMatrix m = SUNMatNewEmpty(ctx);
  if (!m) return nullptr;
  m->ops->getid = m_id;
  m->ops->clone = m_clone;
  m->ops->destroy = m_destroy;
  m->ops->zero = m_zero;
  m->ops->copy = m_copy;
  m->ops->scaleadd = m_scaleadd;
  m->ops->scaleaddi = m_scaleaddi;
  m->ops->matvec = m_matvec;
  m->ops->space = m_space;
  return attach_content<BlockMatrix>(m, SUNMatFreeEmpty);
}

BlockMatrix& block(SUNMatrix m) { return *B(m); }

SUNLinearSolver new_block_solver(SUNContext ctx) {
  SUNLinearSolver s = SUNLinSolNewEmpty(ctx);
  if (!s) return nullptr;
  s->ops->gettype = ls_type;
  s->ops->getid = ls_id;
  s->ops->initialize = ls_initialize;
  s->ops->setup = ls_setup;
  s->ops->solve = ls_solve;
  s->ops->lastflag = ls_lastflag;
  s->ops->space = ls_space;
  s->ops->free = ls_free;
  return attach_content<SolverContent>(s, SUNLinSolFreeEmpty);
}

}  // namespace screwdyn::detail::sun
