// Helpers shared by the fluid tests: a solver from parameter text, functions
// from lambdas, and errors against closed-form fields on the staggered points.
#ifndef fdas_tests_fluid_common_h
#define fdas_tests_fluid_common_h

#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <fdas/fluid/navier_stokes_solver.h>

#include <functional>
#include <iomanip>
#include <memory>
#include <sstream>
#include <string>

/// A vector-valued Function from f(point, component, time).
template <int dim>
class LambdaFunction : public dealii::Function<dim>
{
public:
  using F =
    std::function<double(const dealii::Point<dim> &, unsigned int, double)>;
  LambdaFunction(const F           &f,
                 const unsigned int n_components = dim,
                 const double       time         = 0)
    : dealii::Function<dim>(n_components, time)
    , f(f)
  {}
  double
  value(const dealii::Point<dim> &p, const unsigned int c = 0) const override
  {
    return f(p, c, this->get_time());
  }

private:
  F f;
};

/// A number as exact parameter text.
inline std::string
num(const double x)
{
  std::ostringstream s;
  s << std::setprecision(17) << x;
  return s.str();
}

/// A solver set up from parameter-file text (subsection Fluid).
template <int dim>
std::unique_ptr<fdas::Fluid::NavierStokesSolver<dim>>
make_solver(const std::string &text)
{
  dealii::ParameterHandler prm;
  fdas::Fluid::NavierStokesSolver<dim>::declare_parameters(prm);
  prm.parse_input_from_string(text);
  auto s = std::make_unique<fdas::Fluid::NavierStokesSolver<dim>>();
  s->parse_parameters(prm);
  return s;
}

/// Calls f(component, logical index, storage index, position) on every unknown.
template <int dim, typename F>
void
for_each_unknown(const fdas::Fluid::NavierStokesSolver<dim> &s, F &&f)
{
  for (unsigned int c = 0; c < dim; ++c)
    {
      const auto           L = s.lattice(c);
      std::array<int, dim> lo, hi, l;
      for (unsigned int a = 0; a < dim; ++a)
        std::tie(lo[a], hi[a]) = s.unknown_range(c, a);
      l = lo;
      while (true)
        {
          f(c, l, L.index(l), L.position(l));
          unsigned int a = 0;
          for (; a < dim; ++a)
            {
              if (++l[a] < hi[a])
                break;
              l[a] = lo[a];
            }
          if (a == dim)
            break;
        }
    }
}

/// Max-norm error (over all ranks) of the velocity against @p exact at the
/// solver's time.
template <int dim>
double
velocity_error(const fdas::Fluid::NavierStokesSolver<dim> &s,
               dealii::Function<dim>                      &exact)
{
  exact.set_time(s.time());
  double e = 0;
  for_each_unknown(s,
                   [&](unsigned int c,
                       const std::array<int, dim> &,
                       std::size_t               i,
                       const dealii::Point<dim> &x) {
                     e =
                       std::max(e,
                                std::abs(s.velocity(c)[i] - exact.value(x, c)));
                   });
  return dealii::Utilities::MPI::max(e, MPI_COMM_WORLD);
}

#endif
