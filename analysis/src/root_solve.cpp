// GSL multiroot wrapper.
#include "sedrock/analysis/root_solve.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_multiroots.h>

#include <stdexcept>

namespace sedrock::analysis {

namespace {
struct Ctx {
  const std::function<std::vector<double>(const std::vector<double>&)>* f;
  int evaluations = 0;
  std::size_t n = 0;
  double step = 0.05;
  std::vector<double> last_x, last_f;  // the solver asks for f at the same point twice: answer from memory
};
int eval(const gsl_vector* x, void* p, gsl_vector* out);
// Forward differences with the caller's step: the functions calibrations solve are whole simulations,
// whose fine-scale noise would swamp GSL's default step of sqrt(machine epsilon).
int jacobian(const gsl_vector* x, void* p, gsl_matrix* J) {
  auto* c = static_cast<Ctx*>(p);
  gsl_vector* f0 = gsl_vector_alloc(c->n);
  gsl_vector* f1 = gsl_vector_alloc(c->n);
  gsl_vector* xs = gsl_vector_alloc(c->n);
  int st = eval(x, p, f0);
  for (std::size_t j = 0; j < c->n && st == GSL_SUCCESS; ++j) {
    gsl_vector_memcpy(xs, x);
    gsl_vector_set(xs, j, gsl_vector_get(x, j) + c->step);
    st = eval(xs, p, f1);
    for (std::size_t i = 0; i < c->n; ++i)
      gsl_matrix_set(J, i, j, (gsl_vector_get(f1, i) - gsl_vector_get(f0, i)) / c->step);
  }
  gsl_vector_free(f0);
  gsl_vector_free(f1);
  gsl_vector_free(xs);
  return st;
}
int both(const gsl_vector* x, void* p, gsl_vector* f, gsl_matrix* J) {
  const int a = eval(x, p, f);
  return a != GSL_SUCCESS ? a : jacobian(x, p, J);
}
int eval(const gsl_vector* x, void* p, gsl_vector* out) {
  auto* c = static_cast<Ctx*>(p);
  std::vector<double> xv(c->n);
  for (std::size_t i = 0; i < c->n; ++i) xv[i] = gsl_vector_get(x, i);
  std::vector<double> r;
  if (xv == c->last_x) {
    r = c->last_f;
  } else {
    r = (*c->f)(xv);
    ++c->evaluations;
    c->last_x = xv;
    c->last_f = r;
  }
  if (r.size() != c->n) return GSL_EBADLEN;
  for (std::size_t i = 0; i < c->n; ++i) gsl_vector_set(out, i, r[i]);
  return GSL_SUCCESS;
}
}  // namespace

RootResult solve_roots(const std::function<std::vector<double>(const std::vector<double>&)>& f,
                       const std::vector<double>& x0, double tolerance, int max_iterations, double jacobian_step) {
  const std::size_t n = x0.size();
  if (n == 0) throw std::invalid_argument("solve_roots: no unknowns");
  if (!(tolerance > 0) || max_iterations < 1) throw std::invalid_argument("solve_roots: bad tolerance or iterations");
  if (!(jacobian_step > 0)) throw std::invalid_argument("solve_roots: the Jacobian step must be positive");
  Ctx ctx{&f, 0, n, jacobian_step, {}, {}};
  gsl_multiroot_function_fdf fn{&eval, &jacobian, &both, n, &ctx};
  gsl_vector* x = gsl_vector_alloc(n);
  for (std::size_t i = 0; i < n; ++i) gsl_vector_set(x, i, x0[i]);
  gsl_multiroot_fdfsolver* s = gsl_multiroot_fdfsolver_alloc(gsl_multiroot_fdfsolver_hybridsj, n);
  gsl_error_handler_t* old = gsl_set_error_handler_off();
  RootResult res;
  int status = gsl_multiroot_fdfsolver_set(s, &fn, x);
  if (status == GSL_SUCCESS) status = gsl_multiroot_test_residual(s->f, tolerance);
  while (status == GSL_CONTINUE && res.iterations < max_iterations) {
    ++res.iterations;
    if (gsl_multiroot_fdfsolver_iterate(s) != GSL_SUCCESS) break;
    status = gsl_multiroot_test_residual(s->f, tolerance);
  }
  res.converged = status == GSL_SUCCESS;
  res.x.resize(n);
  res.residual.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    res.x[i] = gsl_vector_get(s->x, i);
    res.residual[i] = gsl_vector_get(s->f, i);
  }
  res.evaluations = ctx.evaluations;
  gsl_set_error_handler(old);
  gsl_multiroot_fdfsolver_free(s);
  gsl_vector_free(x);
  return res;
}

}  // namespace sedrock::analysis
