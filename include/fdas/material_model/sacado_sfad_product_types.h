#ifndef fdas_material_model_sacado_sfad_product_types_h
#define fdas_material_model_sacado_sfad_product_types_h

#include <deal.II/base/template_constraints.h>

#include <Sacado.hpp>

// deal.II 9.4 declares tensor product types for Sacado's dynamic DFad only.
// The fixed-size SFad type used per quadrature point needs the same, or
// Tensor<2, dim, SFad> arithmetic would produce Sacado expression types.
DEAL_II_NAMESPACE_OPEN
namespace internal
{
  template <typename T, int N>
  struct ProductTypeImpl<Sacado::Fad::SFad<T, N>, double>
  {
    using type = Sacado::Fad::SFad<T, N>;
  };

  template <typename T, int N>
  struct ProductTypeImpl<double, Sacado::Fad::SFad<T, N>>
  {
    using type = Sacado::Fad::SFad<T, N>;
  };

  template <typename T, int N>
  struct ProductTypeImpl<Sacado::Fad::SFad<T, N>, Sacado::Fad::SFad<T, N>>
  {
    using type = Sacado::Fad::SFad<T, N>;
  };
} // namespace internal

template <typename T, int N>
struct EnableIfScalar<Sacado::Fad::SFad<T, N>>
{
  using type = Sacado::Fad::SFad<T, N>;
};
DEAL_II_NAMESPACE_CLOSE

#endif
