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
};
int eval(const gsl_vector* x, void* p, gsl_vector* out) {
  auto* c = static_cast<Ctx*>(p);
  std::vector<double> xv(c->n);
  for (std::size_t i = 0; i < c->n; ++i) xv[i] = gsl_vector_get(x, i);
  const std::vector<double> r = (*c->f)(xv);
  ++c->evaluations;
  if (r.size() != c->n) return GSL_EBADLEN;
  for (std::size_t i = 0; i < c->n; ++i) gsl_vector_set(out, i, r[i]);
  return GSL_SUCCESS;
}
}  // namespace

RootResult solve_roots(const std::function<std::vector<double>(const std::vector<double>&)>& f,
                       const std::vector<double>& x0, double tolerance, int max_iterations) {
  const std::size_t n = x0.size();
  if (n == 0) throw std::invalid_argument("solve_roots: no unknowns");
  if (!(tolerance > 0) || max_iterations < 1) throw std::invalid_argument("solve_roots: bad tolerance or iterations");
  Ctx ctx{&f, 0, n};
  gsl_multiroot_function fn{&eval, n, &ctx};
  gsl_vector* x = gsl_vector_alloc(n);
  for (std::size_t i = 0; i < n; ++i) gsl_vector_set(x, i, x0[i]);
  gsl_multiroot_fsolver* s = gsl_multiroot_fsolver_alloc(gsl_multiroot_fsolver_hybrids, n);
  gsl_error_handler_t* old = gsl_set_error_handler_off();
  RootResult res;
  int status = gsl_multiroot_fsolver_set(s, &fn, x);
  if (status == GSL_SUCCESS) status = gsl_multiroot_test_residual(s->f, tolerance);
  while (status == GSL_CONTINUE && res.iterations < max_iterations) {
    ++res.iterations;
    if (gsl_multiroot_fsolver_iterate(s) != GSL_SUCCESS) break;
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
  gsl_multiroot_fsolver_free(s);
  gsl_vector_free(x);
  return res;
}

}  // namespace sedrock::analysis
