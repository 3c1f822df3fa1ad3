#ifndef fdas_material_model_interface_h
#define fdas_material_model_interface_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/tensor.h>
#include <deal.II/base/types.h>

#include <fdas/core/plugin_registry.h>

#include <string>
#include <vector>

namespace fdas
{
  namespace MaterialModel
  {
    /**
     * The two parts of a strain energy: the distortional part is integrated
     * with 2^dim Gauss points, the volumetric (penalty) part with one point
     * per cell (the seed paper's selective integration).
     */
    enum class EnergyPart
    {
      distortional,
      volumetric
    };

    /// Energy, first Piola stress and tangent at one quadrature point.
    template <int dim>
    struct Response
    {
      /// Energy per reference volume, det(Fa) psi(Fe).
      double energy = 0;
      /// P = d energy / dF.
      dealii::Tensor<2, dim> P;
      /// A = dP/dF, A[i][J][k][L] = d P_iJ / d F_kL.
      dealii::Tensor<4, dim> A;
    };

    /**
     * A hyperelastic material: a strain-energy density psi(Fe) per unit
     * volume of the stress-free intermediate configuration. Stress and tangent
     * with respect to the total F = Fe Fa come from automatic differentiation
     * (see MaterialModel::ADMaterial); plugins derive from that.
     */
    template <int dim>
    class Interface
    {
    public:
      virtual ~Interface() = default;

      /// Reads the plugin's subsection (the handler is already inside it).
      virtual void
      parse_parameters(dealii::ParameterHandler &prm) = 0;

      /// Energy only, for diagnostics (both parts).
      virtual double
      energy(const dealii::Tensor<2, dim>    &Fe,
             const dealii::types::material_id id) const = 0;

      /// Energy, P and (if @p want_tangent) A of one part, for total F and
      /// Fa^-1.
      virtual void
      evaluate(const dealii::Tensor<2, dim>    &F,
               const dealii::Tensor<2, dim>    &Fa_inverse,
               const double                     det_Fa,
               const dealii::types::material_id id,
               const EnergyPart                 part,
               const bool                       want_tangent,
               Response<dim>                   &response) const = 0;

      /// The shear modulus for the paper's diagnostic energy (G/2) tr(Fe Fe^T -
      /// I).
      virtual double
      shear_modulus(const dealii::types::material_id id) const = 0;

      /// Rejects material ids the parameters do not cover (InputError).
      virtual void
      check_material_id(const dealii::types::material_id id) const = 0;
    };

    /**
     * A parameter given per material id: "1000" applies to every id,
     * "1000, 500" gives id 0 and id 1. Like ASPECT's per-composition lists.
     */
    class PerMaterialValue
    {
    public:
      /// Declares the entry @p name as a list of doubles with documentation.
      static void
      declare(dealii::ParameterHandler &prm,
              const std::string        &name,
              const std::string        &default_value,
              const std::string        &documentation,
              const bool                positive = true);

      /// Reads the entry; @p path is its full name for error messages.
      void
      parse(dealii::ParameterHandler &prm,
            const std::string        &name,
            const std::string        &path,
            const bool                positive = true);

      /// The value for material id @p id.
      double
      operator()(const dealii::types::material_id id) const
      {
        return values.size() == 1 ? values[0] : values[id];
      }

      /// All values as given.
      const std::vector<double> &
      all() const
      {
        return values;
      }

      /// Throws an InputError if @p id has no value.
      void
      check(const dealii::types::material_id id) const;

    private:
      std::vector<double> values;
      std::string         path;
    };
  } // namespace MaterialModel
} // namespace fdas

/// Registers a material-model class template for dim = 2 and 3.
#define FDAS_REGISTER_MATERIAL_MODEL(classname, name, description) \
  FDAS_REGISTER_PLUGIN(::fdas::MaterialModel::Interface,           \
                       classname,                                  \
                       name,                                       \
                       description)

#endif
