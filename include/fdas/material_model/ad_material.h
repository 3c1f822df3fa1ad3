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
     *   template <typename Number> Number distortional_energy(const
     * Tensor<2,dim,Number> &Fe, material_id) const; template <typename Number>
     * Number volumetric_energy(const Tensor<2,dim,Number> &Fe, material_id)
     * const;
     *
     * The independent variables are the dim^2 entries of Fe = F Fa^-1
     * (formed in doubles), so no AD arithmetic is spent on the product with
     * Fa^-1; the chain rule to the total F is applied by hand afterwards:
     *   P_iJ    = det(Fa) S_iK Fa^-1_JK,
     *   A_iJkL  = det(Fa) C_iKkM Fa^-1_JK Fa^-1_LM,
     * with S = dpsi/dFe and C = d2psi/dFe2 from AD (two O(dim^5) contractions
     * in doubles). This halves the cost of the tangent against differentiating
     * with respect to F (benchmarks/assembly_cost.cc, doc/assembly_cost.md).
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
      energy(const dealii::Tensor<2, dim>    &Fe,
             const dealii::types::material_id id) const override
      {
        const Derived &self = static_cast<const Derived &>(*this);
        return self.template distortional_energy<double>(Fe, id) +
               self.template volumetric_energy<double>(Fe, id);
      }

      void
      evaluate(const dealii::Tensor<2, dim>    &F,
               const dealii::Tensor<2, dim>    &Fa_inverse,
               const double                     det_Fa,
               const dealii::types::material_id id,
               const EnergyPart                 part,
               const bool                       want_tangent,
               Response<dim>                   &response) const override
      {
        evaluate_automatic(
          F, Fa_inverse, det_Fa, id, part, want_tangent, response);
      }

      /// evaluate() by automatic differentiation of the energy: what a
      /// model with a closed-form evaluate() is checked against.
      void
      evaluate_automatic(const dealii::Tensor<2, dim>    &F,
                         const dealii::Tensor<2, dim>    &Fa_inverse,
                         const double                     det_Fa,
                         const dealii::types::material_id id,
                         const EnergyPart                 part,
                         const bool                       want_tangent,
                         Response<dim>                   &response) const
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
      evaluate_ad(const dealii::Tensor<2, dim>    &F,
                  const dealii::Tensor<2, dim>    &Fa_inverse,
                  const double                     det_Fa,
                  const dealii::types::material_id id,
                  const EnergyPart                 part,
                  Response<dim>                   &response) const
      {
        const dealii::Tensor<2, dim>   Fe_value = F * Fa_inverse;
        dealii::Tensor<2, dim, Number> Fe;
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = 0; j < dim; ++j)
            Fe[i][j] = independent<Number>(Fe_value[i][j], i * dim + j);
        const Derived &self = static_cast<const Derived &>(*this);
        const Number   psi  = (part == EnergyPart::distortional) ?
                                self.template distortional_energy<Number>(Fe, id) :
                                self.template volumetric_energy<Number>(Fe, id);

        // S = dpsi/dFe; P = det(Fa) S Fa^-T.
        dealii::Tensor<2, dim> S;
        if constexpr (std::is_same_v<Number, AD1>)
          {
            for (unsigned int a = 0; a < n_independent; ++a)
              S[a / dim][a % dim] = psi.dx(a);
            response.energy = det_Fa * psi.val();
          }
        else
          {
            // T_iKkL = C_iKkM Fa^-1_LM, then A_iJkL = det(Fa) Fa^-1_JK T_iKkL.
            dealii::Tensor<4, dim> T;
            for (unsigned int a = 0; a < n_independent; ++a)
              {
                const AD1 &d_a      = psi.dx(a);
                S[a / dim][a % dim] = d_a.val();
                for (unsigned int k = 0; k < dim; ++k)
                  for (unsigned int L = 0; L < dim; ++L)
                    {
                      double t = 0;
                      for (unsigned int M = 0; M < dim; ++M)
                        t += d_a.dx(k * dim + M) * Fa_inverse[L][M];
                      T[a / dim][a % dim][k][L] = t;
                    }
              }
            for (unsigned int i = 0; i < dim; ++i)
              for (unsigned int J = 0; J < dim; ++J)
                for (unsigned int k = 0; k < dim; ++k)
                  for (unsigned int L = 0; L < dim; ++L)
                    {
                      double t = 0;
                      for (unsigned int K = 0; K < dim; ++K)
                        t += Fa_inverse[J][K] * T[i][K][k][L];
                      response.A[i][J][k][L] = det_Fa * t;
                    }
            response.energy = det_Fa * psi.val().val();
          }
        response.P = det_Fa * (S * dealii::transpose(Fa_inverse));
      }
    };
  } // namespace MaterialModel
} // namespace fdas

#endif
