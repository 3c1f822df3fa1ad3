#ifndef fdas_material_model_ad_material_h
#define fdas_material_model_ad_material_h

#include <fdas/material_model/interface.h>
#include <fdas/material_model/sacado_sfad_product_types.h>

namespace fdas
{
  namespace MaterialModel
  {
    /**
     * Turns a strain energy written once, as a template on the number type,
     * into stress and tangent by forward-mode automatic differentiation.
     *
     * @p Derived provides
     *   template <typename Number> Number distortional_energy(const Tensor<2,dim,Number> &Fe, material_id) const;
     *   template <typename Number> Number volumetric_energy(const Tensor<2,dim,Number> &Fe, material_id) const;
     *
     * The independent variables are the dim^2 entries of the total F, so
     * the chain rule through Fe = F Fa^-1 is part of the differentiation.
     * A fixed-size (SFad) number per quadrature point keeps everything on the
     * stack: no allocation, and the compiler sees the loop lengths.
     */
    template <int dim, class Derived>
    class ADMaterial : public Interface<dim>
    {
    public:
      static constexpr int n_independent = dim * dim;
      /// First derivatives only (residual).
      using AD1 = Sacado::Fad::SFad<double, n_independent>;
      /// First and second derivatives (residual and tangent).
      using AD2 = Sacado::Fad::SFad<AD1, n_independent>;

      double
      energy(const dealii::Tensor<2, dim> &Fe,
             const dealii::types::material_id id) const override
      {
        const Derived &self = static_cast<const Derived &>(*this);
        return self.template distortional_energy<double>(Fe, id) +
               self.template volumetric_energy<double>(Fe, id);
      }

      void
      evaluate(const dealii::Tensor<2, dim> &F,
               const dealii::Tensor<2, dim> &Fa_inverse,
               const double                  det_Fa,
               const dealii::types::material_id id,
               const EnergyPart              part,
               const bool                    want_tangent,
               Response<dim>                &response) const override
      {
        if (want_tangent)
          evaluate_ad<AD2>(F, Fa_inverse, det_Fa, id, part, response);
        else
          evaluate_ad<AD1>(F, Fa_inverse, det_Fa, id, part, response);
      }

    private:
      template <typename Number>
      static Number
      independent(const double value, const unsigned int k)
      {
        if constexpr (std::is_same_v<Number, AD1>)
          return AD1(n_independent, k, value);
        else
          return AD2(n_independent, k, AD1(n_independent, k, value));
      }

      template <typename Number>
      void
      evaluate_ad(const dealii::Tensor<2, dim> &F,
                  const dealii::Tensor<2, dim> &Fa_inverse,
                  const double                  det_Fa,
                  const dealii::types::material_id id,
                  const EnergyPart              part,
                  Response<dim>                &response) const
      {
        dealii::Tensor<2, dim, Number> F_ad, Fa_inv_ad;
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = 0; j < dim; ++j)
            {
              F_ad[i][j]      = independent<Number>(F[i][j], i * dim + j);
              Fa_inv_ad[i][j] = Fa_inverse[i][j];
            }
        const dealii::Tensor<2, dim, Number> Fe   = F_ad * Fa_inv_ad;
        const Derived                       &self = static_cast<const Derived &>(*this);
        // Sacado: assign the scalar to a number before scaling (see DESIGN.md).
        Number psi = (part == EnergyPart::distortional) ?
                       self.template distortional_energy<Number>(Fe, id) :
                       self.template volumetric_energy<Number>(Fe, id);
        psi *= det_Fa;

        for (unsigned int k = 0; k < n_independent; ++k)
          {
            if constexpr (std::is_same_v<Number, AD1>)
              response.P[k / dim][k % dim] = psi.dx(k);
            else
              {
                response.P[k / dim][k % dim] = psi.dx(k).val();
                for (unsigned int l = 0; l < n_independent; ++l)
                  response.A[k / dim][k % dim][l / dim][l % dim] =
                    psi.dx(k).dx(l);
              }
          }
        if constexpr (std::is_same_v<Number, AD1>)
          response.energy = psi.val();
        else
          response.energy = psi.val().val();
      }
    };
  } // namespace MaterialModel
} // namespace fdas

#endif
