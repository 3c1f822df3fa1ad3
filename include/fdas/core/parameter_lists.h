#ifndef fdas_core_parameter_lists_h
#define fdas_core_parameter_lists_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/base/utilities.h>

#include <fdas/core/input_error.h>

#include <string>
#include <vector>

namespace fdas
{
  /**
   * Reads the comma-separated list of doubles @p name from the current
   * subsection and checks that it has exactly @p n_values entries; the
   * InputError names @p parameter_path (the entry's full path).
   * Used for points and vectors whose length depends on dim, because the
   * ParameterHandler pattern cannot know the dimension of the run.
   */
  inline std::vector<double>
  get_double_list(const dealii::ParameterHandler &prm,
                  const std::string              &name,
                  const std::string              &parameter_path,
                  const unsigned int              n_values)
  {
    const std::string   text = prm.get(name);
    std::vector<double> values;
    try
      {
        values = dealii::Utilities::string_to_double(
          dealii::Utilities::split_string_list(text, ','));
      }
    catch (...)
      {
        throw InputError(parameter_path,
                         "cannot read '" + text +
                           "' as a comma-separated list of numbers.");
      }
    if (values.size() != n_values)
      throw InputError(parameter_path,
                       "expected " + std::to_string(n_values) +
                         " comma-separated values (one per space dimension), "
                         "got " +
                         std::to_string(values.size()) + " in '" + text +
                         "'; give exactly " + std::to_string(n_values) +
                         " numbers.");
    return values;
  }

  /// A point of dimension @p dim read with get_double_list().
  template <int dim>
  dealii::Point<dim>
  get_point(const dealii::ParameterHandler &prm,
            const std::string              &name,
            const std::string              &parameter_path)
  {
    const std::vector<double> v =
      get_double_list(prm, name, parameter_path, dim);
    dealii::Point<dim> p;
    for (unsigned int d = 0; d < dim; ++d)
      p[d] = v[d];
    return p;
  }

  /// A default list "0, 0" (dim 2) or "0, 0, 0" (dim 3), for declarations.
  inline std::string
  zero_list(const int dim)
  {
    return dim == 2 ? "0, 0" : "0, 0, 0";
  }
} // namespace fdas

#endif
