// Assembly cost of the solid's residual + tangent: the fdas material plugin
// (automatic differentiation, MaterialModel::Interface<dim>::evaluate) against
// a hand-written closed-form neo-Hookean stress and tangent, with the same
// quadrature, the same loops and the same distribution into a
// TrilinosWrappers::SparseMatrix as SolidBody::assemble.
//
// Usage: assembly_cost [repetitions]     (default 5; the best is reported)
//
// Prints, per mesh: the relative differences of matrix and residual between
// the two variants, the best-of-N assembly wall times, the ratio AD/hand, and
// the material evaluation cost alone per quadrature point. The "seed AD"
// variant is a verbatim copy of the ADMaterial::evaluate that the project
// started with (independent variables F, Fe = F Fa^-1 formed in AD numbers),
// kept here so that a change of ad_material.h can be measured against it in
// the same run.

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/tensor.h>

#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/vector_tools.h>

#include <fdas/material_model/neo_hookean.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <random>
#include <string>
#include <vector>

DEAL_II_NAMESPACE_OPEN
namespace internal
{
  template <typename T, int N>
  struct ProductTypeImpl<Sacado::ELRCacheFad::SFad<T, N>, double>
  {
    using type = Sacado::ELRCacheFad::SFad<T, N>;
  };
  template <typename T, int N>
  struct ProductTypeImpl<double, Sacado::ELRCacheFad::SFad<T, N>>
  {
    using type = Sacado::ELRCacheFad::SFad<T, N>;
  };
  template <typename T, int N>
  struct ProductTypeImpl<Sacado::ELRCacheFad::SFad<T, N>,
                         Sacado::ELRCacheFad::SFad<T, N>>
  {
    using type = Sacado::ELRCacheFad::SFad<T, N>;
  };
} // namespace internal
template <typename T, int N>
struct EnableIfScalar<Sacado::ELRCacheFad::SFad<T, N>>
{
  using type = Sacado::ELRCacheFad::SFad<T, N>;
};
template <typename S>
struct EnableIfScalar<Sacado::Fad::Exp::GeneralFad<S>>
{
  using type = Sacado::Fad::Exp::GeneralFad<S>;
};
namespace internal
{
  template <typename S>
  struct ProductTypeImpl<Sacado::Fad::Exp::GeneralFad<S>, double>
  {
    using type = Sacado::Fad::Exp::GeneralFad<S>;
  };
  template <typename S>
  struct ProductTypeImpl<double, Sacado::Fad::Exp::GeneralFad<S>>
  {
    using type = Sacado::Fad::Exp::GeneralFad<S>;
  };
  template <typename S>
  struct ProductTypeImpl<Sacado::Fad::Exp::GeneralFad<S>,
                         Sacado::Fad::Exp::GeneralFad<S>>
  {
    using type = Sacado::Fad::Exp::GeneralFad<S>;
  };
} // namespace internal
DEAL_II_NAMESPACE_CLOSE

using namespace dealii;
using fdas::MaterialModel::EnergyPart;
using fdas::MaterialModel::Response;

namespace
{
  const double G       = 1000;
  const double lambda0 = 1e4;

  double
  now()
  {
    return std::chrono::duration<double>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
  }

  template <int dim>
  struct ActiveStrain
  {
    Tensor<2, dim> Fa_inverse;
    double         det_Fa = 1;
  };

  /// Non-uniform active strain: stretch lambda(x) along a direction that
  /// rotates with x; transverse stretch lambda^-0.8 (so det Fa != 1, which
  /// exercises the det(Fa) factor).
  template <int dim>
  ActiveStrain<dim>
  active_strain(const Point<dim> &p)
  {
    const double lambda =
      1 - 0.12 * std::sin(2 * M_PI * p[0]) * (p[1] > 0.015 ? 1 : 0.5);
    const double   lt = std::pow(lambda, -0.8);
    Tensor<1, dim> a;
    const double   theta = 0.3 * std::sin(M_PI * p[0]);
    a[0]                 = std::cos(theta);
    a[1]                 = std::sin(theta);
    Tensor<2, dim> Fa    = lt * unit_symmetric_tensor<dim>();
    Fa += (lambda - lt) * outer_product(a, a);
    ActiveStrain<dim> v;
    v.Fa_inverse = invert(Fa);
    v.det_Fa     = determinant(Fa);
    return v;
  }

  // ---------------------------------------------------------------- seed AD
  /// Verbatim copy of the seed's ADMaterial::evaluate_ad for neo-Hookean.
  template <int dim>
  struct SeedAD
  {
    static constexpr int n_independent = dim * dim;
    using AD1 = Sacado::Fad::SFad<double, n_independent>;
    using AD2 = Sacado::Fad::SFad<AD1, n_independent>;

    template <typename Number>
    static Number
    distortional_energy(const Tensor<2, dim, Number> &Fe)
    {
      const Number Gn    = G;
      const Number ln_Je = std::log(determinant(Fe));
      const Number trC   = scalar_product(Fe, Fe);
      return 0.5 * Gn * (trC - double(dim)) - Gn * ln_Je;
    }
    /// The same energy with the moduli kept as doubles (no AD x AD products).
    template <typename Number>
    static Number
    distortional_energy_dc(const Tensor<2, dim, Number> &Fe)
    {
      const Number ln_Je = std::log(determinant(Fe));
      const Number trC   = scalar_product(Fe, Fe);
      Number       psi   = trC - double(dim);
      psi *= 0.5 * G;
      psi -= G * ln_Je;
      return psi;
    }
    template <typename Number>
    static Number
    volumetric_energy(const Tensor<2, dim, Number> &Fe)
    {
      const Number ln_Je = std::log(determinant(Fe));
      return 0.5 * lambda0 * ln_Je * ln_Je;
    }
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
    static void
    evaluate_ad(const Tensor<2, dim> &F,
                const Tensor<2, dim> &Fa_inverse,
                const double          det_Fa,
                const EnergyPart      part,
                Response<dim>        &response)
    {
      Tensor<2, dim, Number> F_ad, Fa_inv_ad;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          {
            F_ad[i][j]      = independent<Number>(F[i][j], i * dim + j);
            Fa_inv_ad[i][j] = Fa_inverse[i][j];
          }
      const Tensor<2, dim, Number> Fe  = F_ad * Fa_inv_ad;
      Number                       psi = (part == EnergyPart::distortional) ?
                                           distortional_energy<Number>(Fe) :
                                           volumetric_energy<Number>(Fe);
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

    void
    evaluate(const Tensor<2, dim> &F,
             const Tensor<2, dim> &Fa_inverse,
             const double          det_Fa,
             const EnergyPart      part,
             const bool            want_tangent,
             Response<dim>        &response) const
    {
      if (want_tangent)
        evaluate_ad<AD2>(F, Fa_inverse, det_Fa, part, response);
      else
        evaluate_ad<AD1>(F, Fa_inverse, det_Fa, part, response);
    }
  };

  // ------------------------------------------------- AD with respect to Fe
  /// Candidate: independent variables are the entries of Fe (formed in
  /// doubles), so no AD arithmetic is spent on Fe = F Fa^-1; the chain rule to
  /// F is applied by hand: P = det(Fa) S Fa^-T, A_iJkL = det(Fa) C_iKkM
  /// Fa^-1_JK Fa^-1_LM with S = dpsi/dFe, C = d2psi/dFe2.
  template <int dim, typename AD1, typename AD2, bool double_constants = false>
  struct FeAD
  {
    static constexpr int n = dim * dim;
    template <typename Number>
    static void
    evaluate_ad(const Tensor<2, dim> &F,
                const Tensor<2, dim> &Fa_inverse,
                const double          det_Fa,
                const EnergyPart      part,
                Response<dim>        &response)
    {
      const Tensor<2, dim>   Fe_d = F * Fa_inverse;
      Tensor<2, dim, Number> Fe;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          if constexpr (std::is_same_v<Number, AD1>)
            Fe[i][j] = AD1(n, i * dim + j, Fe_d[i][j]);
          else
            Fe[i][j] = AD2(n, i * dim + j, AD1(n, i * dim + j, Fe_d[i][j]));
      const Number psi =
        (part == EnergyPart::distortional) ?
          (double_constants ?
             SeedAD<dim>::template distortional_energy_dc<Number>(Fe) :
             SeedAD<dim>::template distortional_energy<Number>(Fe)) :
          SeedAD<dim>::template volumetric_energy<Number>(Fe);
      Tensor<2, dim> S;
      if constexpr (std::is_same_v<Number, AD1>)
        {
          for (unsigned int k = 0; k < n; ++k)
            S[k / dim][k % dim] = psi.dx(k);
          response.energy = det_Fa * psi.val();
        }
      else
        {
          Tensor<4, dim> T; // T_iKkL = C_iKkM Fa^-1_LM
          for (unsigned int a = 0; a < n; ++a)
            {
              const auto &da      = psi.dx(a);
              S[a / dim][a % dim] = da.val();
              for (unsigned int k = 0; k < dim; ++k)
                for (unsigned int L = 0; L < dim; ++L)
                  {
                    double t = 0;
                    for (unsigned int M = 0; M < dim; ++M)
                      t += da.dx(k * dim + M) * Fa_inverse[L][M];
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
      response.P = det_Fa * (S * transpose(Fa_inverse));
    }

    void
    evaluate(const Tensor<2, dim> &F,
             const Tensor<2, dim> &Fa_inverse,
             const double          det_Fa,
             const EnergyPart      part,
             const bool            want_tangent,
             Response<dim>        &response) const
    {
      if (want_tangent)
        evaluate_ad<AD2>(F, Fa_inverse, det_Fa, part, response);
      else
        evaluate_ad<AD1>(F, Fa_inverse, det_Fa, part, response);
    }
  };

  // ------------------------------------------------------------ closed form
  /// Hand-written neo-Hookean: with Fe = F Fa^-1, Je = det F / det Fa,
  /// P = det(Fa) [G (Fe - Fe^-T) + lambda_0 ln(Je) Fe^-T] Fa^-T
  ///   = det(Fa) [G F Ca^-1 + (lambda_0 ln Je - G) F^-T],  Ca^-1 = Fa^-1 Fa^-T
  /// (since Fe^-T Fa^-T = F^-T), and
  /// A_iJkL = det(Fa) [G d_ik Ca^-1_JL + (G - lambda_0 ln Je) F^-1_Jk F^-1_Li
  ///                   + lambda_0 F^-1_Ji F^-1_Lk],
  /// split into the distortional (G) and volumetric (lambda_0) parts.
  template <int dim>
  struct ClosedForm
  {
    void
    evaluate(const Tensor<2, dim> &F,
             const Tensor<2, dim> &Fa_inverse,
             const double          det_Fa,
             const EnergyPart      part,
             const bool            want_tangent,
             Response<dim>        &r) const
    {
      const double         detF  = determinant(F);
      const Tensor<2, dim> Finv  = invert(F);
      const double         ln_Je = std::log(detF / det_Fa);
      if (part == EnergyPart::distortional)
        {
          const Tensor<2, dim> Ca_inv = Fa_inverse * transpose(Fa_inverse);
          const Tensor<2, dim> FC     = F * Ca_inv;
          // Fe : Fe = F Ca^-1 : F
          r.energy =
            det_Fa * (0.5 * G * (scalar_product(FC, F) - dim) - G * ln_Je);
          const double g = det_Fa * G;
          for (unsigned int i = 0; i < dim; ++i)
            for (unsigned int J = 0; J < dim; ++J)
              r.P[i][J] = g * (FC[i][J] - Finv[J][i]);
          if (want_tangent)
            for (unsigned int i = 0; i < dim; ++i)
              for (unsigned int J = 0; J < dim; ++J)
                for (unsigned int k = 0; k < dim; ++k)
                  for (unsigned int L = 0; L < dim; ++L)
                    r.A[i][J][k][L] = g * ((i == k ? Ca_inv[J][L] : 0.) +
                                           Finv[J][k] * Finv[L][i]);
        }
      else
        {
          const double l = det_Fa * lambda0;
          r.energy       = 0.5 * l * ln_Je * ln_Je;
          for (unsigned int i = 0; i < dim; ++i)
            for (unsigned int J = 0; J < dim; ++J)
              r.P[i][J] = l * ln_Je * Finv[J][i];
          if (want_tangent)
            for (unsigned int i = 0; i < dim; ++i)
              for (unsigned int J = 0; J < dim; ++J)
                for (unsigned int k = 0; k < dim; ++k)
                  for (unsigned int L = 0; L < dim; ++L)
                    r.A[i][J][k][L] = l * (Finv[J][i] * Finv[L][k] -
                                           ln_Je * Finv[J][k] * Finv[L][i]);
        }
    }
  };

  /// The library's AD path (ADMaterial::evaluate_automatic; the plugin's
  /// evaluate() is now the closed form).
  template <int dim>
  struct Plugin
  {
    const fdas::MaterialModel::NeoHookean<dim> *material;
    void
    evaluate(const Tensor<2, dim> &F,
             const Tensor<2, dim> &Fa_inverse,
             const double          det_Fa,
             const EnergyPart      part,
             const bool            want_tangent,
             Response<dim>        &r) const
    {
      material->evaluate_automatic(
        F, Fa_inverse, det_Fa, 0, part, want_tangent, r);
    }
  };

  // ---------------------------------------------------------------- problem
  template <int dim>
  class Problem
  {
  public:
    Problem(const std::vector<unsigned int> &rep, const Point<dim> &extent)
      : triangulation(MPI_COMM_WORLD)
      , fe(FE_Q<dim>(1), dim)
      , dof_handler(triangulation)
      , mapping(1)
    {
      GridGenerator::subdivided_hyper_rectangle(
        triangulation, rep, Point<dim>(), extent, true);
      dof_handler.distribute_dofs(fe);
      locally_owned    = dof_handler.locally_owned_dofs();
      locally_relevant = DoFTools::extract_locally_relevant_dofs(dof_handler);
      constraints.reinit(locally_relevant);
      // clamped at x = 0 (boundary id 0), as the beams of the scenes
      VectorTools::interpolate_boundary_values(mapping,
                                               dof_handler,
                                               0,
                                               Functions::ZeroFunction<dim>(
                                                 dim),
                                               constraints);
      constraints.close();
      DynamicSparsityPattern dsp(locally_relevant);
      DoFTools::make_sparsity_pattern(dof_handler, dsp, constraints, false);
      SparsityTools::distribute_sparsity_pattern(dsp,
                                                 locally_owned,
                                                 MPI_COMM_WORLD,
                                                 locally_relevant);
      matrix.reinit(locally_owned, locally_owned, dsp, MPI_COMM_WORLD);
      residual.reinit(locally_owned, MPI_COMM_WORLD);

      // displacement: smooth bending + stretch + twist + random perturbation
      TrilinosWrappers::MPI::Vector u(locally_owned, MPI_COMM_WORLD);
      {
        const double                           L = extent[0], H = extent[1];
        const double                           h = H / rep[1];
        std::mt19937                           gen(42);
        std::uniform_real_distribution<double> rnd(-1, 1);
        std::vector<double>                    noise(dof_handler.n_dofs());
        for (auto &v : noise)
          v = 0.1 * h * rnd(gen);
        std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
        for (const auto &cell : dof_handler.active_cell_iterators())
          if (cell->is_locally_owned())
            {
              cell->get_dof_indices(dofs);
              for (unsigned i = 0; i < fe.n_dofs_per_cell(); ++i)
                if (locally_owned.is_element(dofs[i]))
                  {
                    const auto        ci  = fe.system_to_component_index(i);
                    const Point<dim> &X   = cell->vertex(ci.second);
                    const double      s   = X[0] / L;
                    double            val = 0;
                    if (ci.first == 0)
                      val = -0.4 * s * s * (X[1] - 0.5 * H) + 0.01 * X[0];
                    else if (ci.first == 1)
                      val = 0.15 * L * s * s;
                    else
                      val = 0.05 * s * s * (X[1] - 0.5 * H);
                    u[dofs[i]] = val + noise[dofs[i]];
                  }
            }
        u.compress(VectorOperation::insert);
        constraints.set_zero(u);
      }
      u_ghosted.reinit(locally_owned, locally_relevant, MPI_COMM_WORLD);
      u_ghosted = u;

      // active strain at the Gauss points and the centres, as SolidBody stores
      // it
      const QGauss<dim> quadrature(2), center(1);
      FEValues<dim>     fv(mapping, fe, quadrature, update_quadrature_points);
      FEValues<dim>     fc(mapping, fe, center, update_quadrature_points);
      const unsigned    n_q = quadrature.size();
      fa_gauss.resize(triangulation.n_active_cells() * n_q);
      fa_center.resize(triangulation.n_active_cells());
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fv.reinit(cell);
            fc.reinit(cell);
            const unsigned index = cell->active_cell_index();
            for (unsigned q = 0; q < n_q; ++q)
              fa_gauss[index * n_q + q] =
                active_strain<dim>(fv.quadrature_point(q));
            fa_center[index] = active_strain<dim>(fc.quadrature_point(0));
          }
    }

    /// Exactly the loops of SolidBody::assemble (without inertia/body force).
    template <class Material>
    double
    assemble(const Material &material, const bool want_tangent)
    {
      const double t0 = now();
      if (want_tangent)
        matrix = 0;
      residual = 0;
      const QGauss<dim>  quadrature(2);
      const QGauss<dim>  center(1);
      FEValues<dim>      fe_values(mapping,
                              fe,
                              quadrature,
                              update_gradients | update_JxW_values);
      FEValues<dim>      fe_center(mapping,
                              fe,
                              center,
                              update_gradients | update_JxW_values);
      const unsigned int dofs_per_cell = fe.n_dofs_per_cell();
      const unsigned int n_q           = quadrature.size();
      FullMatrix<double> cell_matrix(dofs_per_cell, dofs_per_cell);
      Vector<double>     cell_residual(dofs_per_cell), local_u(dofs_per_cell);
      std::vector<types::global_dof_index> dofs(dofs_per_cell);
      std::vector<unsigned int>            component(dofs_per_cell);
      for (unsigned int i = 0; i < dofs_per_cell; ++i)
        component[i] = fe.system_to_component_index(i).first;
      std::vector<Tensor<1, dim>> grad(dofs_per_cell);
      Response<dim>               response;
      bool                        valid  = true;
      double                      energy = 0;

      auto integrate = [&](FEValues<dim>           &fev,
                           const unsigned int       q,
                           const ActiveStrain<dim> &fa,
                           const EnergyPart         part) {
        for (unsigned int i = 0; i < dofs_per_cell; ++i)
          grad[i] = fev.shape_grad(i, q);
        Tensor<2, dim> F = unit_symmetric_tensor<dim>();
        for (unsigned int j = 0; j < dofs_per_cell; ++j)
          for (unsigned int d = 0; d < dim; ++d)
            F[component[j]][d] += local_u(j) * grad[j][d];
        if (!(determinant(F) > 0))
          {
            valid = false;
            return;
          }
        material.evaluate(
          F, fa.Fa_inverse, fa.det_Fa, part, want_tangent, response);
        const double JxW = fev.JxW(q);
        energy += response.energy * JxW;
        for (unsigned int i = 0; i < dofs_per_cell; ++i)
          cell_residual(i) += (response.P[component[i]] * grad[i]) * JxW;
        if (want_tangent)
          for (unsigned int j = 0; j < dofs_per_cell; ++j)
            {
              Tensor<2, dim> AgradNj;
              for (unsigned int a = 0; a < dim; ++a)
                for (unsigned int b = 0; b < dim; ++b)
                  for (unsigned int l = 0; l < dim; ++l)
                    AgradNj[a][b] +=
                      response.A[a][b][component[j]][l] * grad[j][l];
              for (unsigned int i = 0; i < dofs_per_cell; ++i)
                cell_matrix(i, j) += (AgradNj[component[i]] * grad[i]) * JxW;
            }
      };

      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            cell->get_dof_values(u_ghosted, local_u);
            cell_matrix              = 0;
            cell_residual            = 0;
            const unsigned int index = cell->active_cell_index();
            fe_values.reinit(cell);
            for (unsigned int q = 0; q < n_q; ++q)
              integrate(fe_values,
                        q,
                        fa_gauss[index * n_q + q],
                        EnergyPart::distortional);
            fe_center.reinit(cell);
            integrate(fe_center, 0, fa_center[index], EnergyPart::volumetric);
            cell->get_dof_indices(dofs);
            if (want_tangent)
              constraints.distribute_local_to_global(
                cell_matrix, cell_residual, dofs, matrix, residual);
            else
              constraints.distribute_local_to_global(cell_residual,
                                                     dofs,
                                                     residual);
          }
      residual.compress(VectorOperation::add);
      if (want_tangent)
        matrix.compress(VectorOperation::add);
      last_energy = energy;
      AssertThrow(valid, ExcMessage("inverted element"));
      return now() - t0;
    }

    /// F at every distortional and volumetric point, for the pointwise timings.
    void
    collect_points(std::vector<Tensor<2, dim>>    &Fs,
                   std::vector<ActiveStrain<dim>> &fas,
                   std::vector<EnergyPart>        &parts)
    {
      const QGauss<dim> quadrature(2), center(1);
      FEValues<dim>     fv(mapping, fe, quadrature, update_gradients);
      FEValues<dim>     fc(mapping, fe, center, update_gradients);
      const unsigned    dpc = fe.n_dofs_per_cell(), n_q = quadrature.size();
      Vector<double>    local_u(dpc);
      auto              F_at = [&](FEValues<dim> &fev, unsigned q) {
        Tensor<2, dim> F = unit_symmetric_tensor<dim>();
        for (unsigned j = 0; j < dpc; ++j)
          F[fe.system_to_component_index(j).first] +=
            local_u(j) * fev.shape_grad(j, q);
        return F;
      };
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            cell->get_dof_values(u_ghosted, local_u);
            const unsigned index = cell->active_cell_index();
            fv.reinit(cell);
            fc.reinit(cell);
            for (unsigned q = 0; q < n_q; ++q)
              {
                Fs.push_back(F_at(fv, q));
                fas.push_back(fa_gauss[index * n_q + q]);
                parts.push_back(EnergyPart::distortional);
              }
            Fs.push_back(F_at(fc, 0));
            fas.push_back(fa_center[index]);
            parts.push_back(EnergyPart::volumetric);
          }
    }

    parallel::distributed::Triangulation<dim> triangulation;
    FESystem<dim>                             fe;
    DoFHandler<dim>                           dof_handler;
    MappingQ<dim>                             mapping;
    IndexSet                                  locally_owned, locally_relevant;
    AffineConstraints<double>                 constraints;
    TrilinosWrappers::SparseMatrix            matrix;
    TrilinosWrappers::MPI::Vector             residual, u_ghosted;
    std::vector<ActiveStrain<dim>>            fa_gauss, fa_center;
    double                                    last_energy = 0;
  };

  /// Does nothing: the loops and the distribution alone.
  template <int dim>
  struct NoMaterial
  {
    void
    evaluate(const Tensor<2, dim> &,
             const Tensor<2, dim> &,
             const double,
             const EnergyPart,
             const bool,
             Response<dim> &) const
    {}
  };

  template <int dim>
  void
  run(const std::vector<unsigned int> &rep,
      const Point<dim>                &extent,
      const unsigned                   n_rep)
  {
    Problem<dim> problem(rep, extent);
    std::string  mesh;
    for (unsigned d = 0; d < dim; ++d)
      mesh += (d ? "x" : "") + std::to_string(rep[d]);

    ParameterHandler prm;
    fdas::MaterialModel::NeoHookean<dim>::declare_parameters(prm);
    prm.parse_input_from_string(
      "set Shear modulus = 1000\nset Volumetric penalty = 1e4\n");
    fdas::MaterialModel::NeoHookean<dim> nh;
    nh.parse_parameters(prm);
    const Plugin<dim>     plugin{&nh};
    const SeedAD<dim>     seed;
    const ClosedForm<dim> hand;
    const NoMaterial<dim> none;

    // ---- verification: same matrix and residual
    TrilinosWrappers::SparseMatrix A_ad, A_seed;
    TrilinosWrappers::MPI::Vector  r_ad, r_seed;
    problem.assemble(plugin, true);
    A_ad.copy_from(problem.matrix);
    r_ad              = problem.residual;
    const double e_ad = problem.last_energy;
    problem.assemble(seed, true);
    A_seed.copy_from(problem.matrix);
    r_seed = problem.residual;
    problem.assemble(hand, true);
    const double e_hand = problem.last_energy;
    auto         rel    = [&](TrilinosWrappers::SparseMatrix &A,
                   TrilinosWrappers::MPI::Vector  &r,
                   double                         &dA,
                   double                         &dr) {
      TrilinosWrappers::SparseMatrix D;
      D.copy_from(A);
      D.add(-1., problem.matrix);
      dA = D.frobenius_norm() / problem.matrix.frobenius_norm();
      TrilinosWrappers::MPI::Vector dv(r);
      dv -= problem.residual;
      dr = dv.l2_norm() / problem.residual.l2_norm();
    };
    double dA, dr, dA_s, dr_s;
    rel(A_ad, r_ad, dA, dr);
    rel(A_seed, r_seed, dA_s, dr_s);

    std::printf(
      "\n=== %dD mesh %s: %u cells, %u dofs, %u quadrature points (%u + %u)\n",
      dim,
      mesh.c_str(),
      problem.triangulation.n_active_cells(),
      (unsigned)problem.dof_handler.n_dofs(),
      problem.triangulation.n_active_cells() * ((1u << dim) + 1),
      problem.triangulation.n_active_cells() * (1u << dim),
      problem.triangulation.n_active_cells());
    std::printf(
      "check: plugin AD vs closed form: |dA|_F/|A|_F = %.3e  |dr|/|r| = %.3e  "
      "energy rel diff = %.3e\n",
      dA,
      dr,
      std::abs(e_ad - e_hand) / std::abs(e_hand));
    std::printf(
      "check: seed AD   vs closed form: |dA|_F/|A|_F = %.3e  |dr|/|r| = %.3e\n",
      dA_s,
      dr_s);

    // ---- assembly timings, interleaved rounds, best of n_rep
    double t_ad = 1e30, t_seed = 1e30, t_hand = 1e30, t_none = 1e30,
           t_ad_r = 1e30, t_hand_r = 1e30;
    // enough rounds that each variant runs for about a second in total
    const double   t_probe = problem.assemble(hand, true);
    const unsigned rounds =
      std::max<unsigned>(n_rep, std::min(200., 0.25 / t_probe));
    for (unsigned r = 0; r < rounds; ++r)
      {
        t_ad     = std::min(t_ad, problem.assemble(plugin, true));
        t_seed   = std::min(t_seed, problem.assemble(seed, true));
        t_hand   = std::min(t_hand, problem.assemble(hand, true));
        t_none   = std::min(t_none, problem.assemble(none, true));
        t_ad_r   = std::min(t_ad_r, problem.assemble(plugin, false));
        t_hand_r = std::min(t_hand_r, problem.assemble(hand, false));
      }
    std::printf(
      "assembly residual+tangent, best of %u [s]: plugin AD %.4f  seed AD %.4f  "
      "closed form %.4f  loops only (no material) %.4f\n",
      rounds,
      t_ad,
      t_seed,
      t_hand,
      t_none);
    std::printf(
      "assembly residual only,    best of %u [s]: plugin AD %.4f  closed form %.4f\n",
      rounds,
      t_ad_r,
      t_hand_r);
    std::printf(
      "ratio AD/hand (residual+tangent): plugin %.3f  seed %.3f   (residual only: "
      "plugin %.3f)\n",
      t_ad / t_hand,
      t_seed / t_hand,
      t_ad_r / t_hand_r);

    // ---- material evaluation alone, per quadrature point
    std::vector<Tensor<2, dim>>    Fs;
    std::vector<ActiveStrain<dim>> fas;
    std::vector<EnergyPart>        parts;
    problem.collect_points(Fs, fas, parts);
    const std::size_t n_pts       = Fs.size();
    volatile double   sink        = 0;
    auto              time_points = [&](auto &mat, const bool tangent) {
      double best = 1e30;
      for (unsigned r = 0; r < std::max(n_rep, 5u); ++r)
        {
          Response<dim> resp;
          double        acc = 0;
          const double  t0  = now();
          for (std::size_t p = 0; p < n_pts; ++p)
            {
              mat.evaluate(Fs[p],
                           fas[p].Fa_inverse,
                           fas[p].det_Fa,
                           parts[p],
                           tangent,
                           resp);
              acc += resp.P[0][0] + resp.A[0][1][1][0];
            }
          best = std::min(best, now() - t0);
          sink = sink + acc;
        }
      return 1e9 * best / n_pts;
    };
    const double m_ad_t   = time_points(plugin, true);
    const double m_seed_t = time_points(seed, true);
    const double m_hand_t = time_points(hand, true);
    const double m_ad_r   = time_points(plugin, false);
    const double m_seed_r = time_points(seed, false);
    const double m_hand_r = time_points(hand, false);
#ifdef FDAS_BENCH_COPY_OF_LIBRARY_AD
    {
      // benchmark-local copy of the current ad_material.h algorithm (Fe
      // independent, double moduli), compiled with this translation unit's
      // flags
      using S1 = Sacado::Fad::SFad<double, dim * dim>;
      const FeAD<dim, S1, Sacado::Fad::SFad<S1, dim * dim>, true> copy;
      double                                                      t_copy = 1e30;
      for (unsigned r = 0; r < rounds; ++r)
        t_copy = std::min(t_copy, problem.assemble(copy, true));
      std::printf(
        "local copy of library AD, this TU's flags: assembly %.4f s, ratio to closed "
        "form %.3f; per point tangent %.1f ns\n",
        t_copy,
        t_copy / t_hand,
        time_points(copy, true));
    }
#endif
    std::printf(
      "material per point [ns]: tangent: plugin AD %.1f  seed AD %.1f  closed form "
      "%.1f | residual only: plugin AD %.1f  seed AD %.1f  closed form %.1f\n",
      m_ad_t,
      m_seed_t,
      m_hand_t,
      m_ad_r,
      m_seed_r,
      m_hand_r);
    std::printf(
      "table: %dD | %s | %u | %u | %.4f | %.4f | %.4f | %.4f | %.3f | %.3f | %.4f | "
      "%.4f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1e | %.1e\n",
      dim,
      mesh.c_str(),
      problem.triangulation.n_active_cells(),
      (unsigned)problem.dof_handler.n_dofs(),
      t_ad,
      t_seed,
      t_hand,
      t_none,
      t_ad / t_hand,
      t_seed / t_hand,
      t_ad_r,
      t_hand_r,
      m_ad_t,
      m_seed_t,
      m_hand_t,
      m_ad_r,
      m_seed_r,
      m_hand_r,
      dA,
      dr);
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const unsigned                   n_rep = argc > 1 ? std::stoi(argv[1]) : 5;
  const bool large = !(argc > 2 && std::string(argv[2]) == "small");
  run<2>({160, 8}, Point<2>(1, 0.03), n_rep);
  if (large)
    run<2>({640, 32}, Point<2>(1, 0.03), n_rep);
  run<3>({84, 3, 21}, Point<3>(1, 0.03, 0.25), n_rep);
  if (large)
    run<3>({168, 6, 42}, Point<3>(1, 0.03, 0.25), std::max(2u, n_rep / 2));
  return 0;
}
