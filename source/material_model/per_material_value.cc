#include <deal.II/base/utilities.h>

#include <fdas/core/input_error.h>
#include <fdas/material_model/interface.h>

namespace fdas
{
  namespace MaterialModel
  {
    void
    PerMaterialValue::declare(dealii::ParameterHandler &prm,
                              const std::string        &name,
                              const std::string        &default_value,
                              const std::string        &documentation,
                              const bool                positive)
    {
      prm.declare_entry(
        name,
        default_value,
        dealii::Patterns::List(
          dealii::Patterns::Double(
            positive ? 0. : -dealii::Patterns::Double::max_double_value),
          1),
        documentation +
          " One value for all material ids, or a comma-separated list: "
          "the i-th value is for material id i.");
    }

    void
    PerMaterialValue::parse(dealii::ParameterHandler &prm,
                            const std::string        &name,
                            const std::string        &full_path,
                            const bool                positive)
    {
      path   = full_path;
      values = dealii::Utilities::string_to_double(
        dealii::Utilities::split_string_list(prm.get(name)));
      for (const double v : values)
        if (positive && !(v > 0))
          throw InputError(path, "must be positive, got " + short_string(v));
    }

    void
    PerMaterialValue::check(const dealii::types::material_id id) const
    {
      if (values.size() != 1 && id >= values.size())
        throw InputError(path,
                         "the mesh has material id " + std::to_string(id) +
                           " but only " + std::to_string(values.size()) +
                           " values are given; give one value per material id"
                           " (or a single value for all)");
    }
  } // namespace MaterialModel
} // namespace fdas
