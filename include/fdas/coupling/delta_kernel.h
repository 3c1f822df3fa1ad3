#ifndef fdas_coupling_delta_kernel_h
#define fdas_coupling_delta_kernel_h

#include <deal.II/base/parameter_handler.h>

#include <fdas/core/plugin_registry.h>

namespace fdas
{
  namespace Coupling
  {
    /**
     * A 1D regularized delta function phi(r), r in grid spacings; the
     * d-dimensional kernel is delta_h(x) = h^-d prod_i phi(x_i / h).
     * Every kernel satisfies sum_j phi(r - j) = 1 and sum_j (r - j) phi(r - j)
     * = 0.
     */
    template <int dim>
    class DeltaKernel
    {
    public:
      virtual ~DeltaKernel() = default;

      /// Reads the plugin's subsection (the handler is already inside it).
      virtual void
      parse_parameters(dealii::ParameterHandler &)
      {}

      /// phi(r), zero outside |r| <= support()/2.
      virtual double
      phi(const double r) const = 0;

      /// Number of grid points per axis that a marker touches.
      virtual unsigned int
      support() const = 0;
    };
  } // namespace Coupling
} // namespace fdas

/// Registers a delta kernel class template for dim = 2 and 3.
#define FDAS_REGISTER_DELTA_KERNEL(classname, name, description) \
  FDAS_REGISTER_PLUGIN(::fdas::Coupling::DeltaKernel,            \
                       classname,                                \
                       name,                                     \
                       description)

#endif
