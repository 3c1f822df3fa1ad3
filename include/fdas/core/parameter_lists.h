#ifndef fdas_core_parameter_lists_h
#define fdas_core_parameter_lists_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/base/utilities.h>

#include <string>
#include <vector>

namespace fdas
{
  /// The pattern of a point or vector entry: exactly @p n numbers separated
  /// by commas (a plugin's declare_parameters() knows dim, so a wrong count
  /// is refused while the file is read, naming the entry and its line).
  inline dealii::Patterns::List
  list_of_doubles(const unsigned int n)
  {
    return dealii::Patterns::List(dealii::Patterns::Double(), n, n);
  }

  /// The numbers of the entry @p name (declared with list_of_doubles()).
  inline std::vector<double>
  get_double_list(const dealii::ParameterHandler &prm, const std::string &name)
  {
    return dealii::Utilities::string_to_double(
      dealii::Utilities::split_string_list(prm.get(name), ','));
  }

  /// The point of the entry @p name (declared with list_of_doubles(dim)).
  template <int dim>
  dealii::Point<dim>
  get_point(const dealii::ParameterHandler &prm, const std::string &name)
  {
    const std::vector<double> v = get_double_list(prm, name);
    dealii::Point<dim>        p;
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
