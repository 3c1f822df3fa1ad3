#include <deal.II/base/quadrature_lib.h>

#include <deal.II/fe/fe_values.h>

#include <fdas/core/input_error.h>
#include <fdas/solid/diagnostics.h>

#include <cmath>
#include <limits>

namespace fdas
{
  namespace Solid
  {
    using namespace dealii;

    template <int dim>
    Diagnostics
    compute_diagnostics(const SolidBody<dim> &solid, const bool with_stress)
    {
      const MPI_Comm    comm = solid.communicator();
      const double      rho  = solid.density_ratio();
      const auto        u_g  = solid.ghosted(solid.displacement());
      const auto        v_g  = solid.ghosted(solid.velocity());
      const QGauss<dim> quadrature(2);
      FEValues<dim>     fe_values(solid.get_mapping(),
                              solid.get_fe(),
                              quadrature,
                              update_values | update_gradients |
                                update_JxW_values | update_quadrature_points);
      const FEValuesExtractors::Vector disp(0);
      std::vector<Tensor<2, dim>>      grads(quadrature.size());
      std::vector<Tensor<1, dim>> uq(quadrature.size()), vq(quadrature.size());
      const unsigned int          n_q = quadrature.size();
      Diagnostics                 d;
      std::vector<double>         com(dim, 0.), vcom(dim, 0.);
      // Angular momentum and inertia tensor about the origin (shifted to the
      // centre of mass below): 3 + 9 entries.
      std::vector<double> moments(12, 0.);
      double              min_J = std::numeric_limits<double>::max();
      std::vector<double> stress_integral(dim * dim, 0.);
      double              current_volume = 0;
      for (const auto &cell : solid.get_dof_handler().active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fe_values.reinit(cell);
            fe_values[disp].get_function_gradients(u_g, grads);
            fe_values[disp].get_function_values(u_g, uq);
            fe_values[disp].get_function_values(v_g, vq);
            const unsigned int index = cell->active_cell_index();
            const double       G =
              solid.material_model().shear_modulus(cell->material_id());
            for (unsigned int q = 0; q < n_q; ++q)
              {
                const Tensor<2, dim> F =
                  unit_symmetric_tensor<dim>() + grads[q];
                const auto &fa =
                  solid.active_strain_at_gauss_points()[index * n_q + q];
                const Tensor<2, dim> Fe  = F * fa.Fa_inverse;
                const double         JxW = fe_values.JxW(q);
                min_J                    = std::min(min_J, determinant(F));
                d.max_elastic_strain     = std::max(
                  d.max_elastic_strain,
                  (transpose(Fe) * Fe - unit_symmetric_tensor<dim>()).norm());
                if (with_stress && determinant(F) > 0)
                  {
                    const Tensor<2, dim> P =
                      solid.first_piola_stress(F, fa, cell->material_id());
                    d.max_stress = std::max(d.max_stress, P.norm());
                    // Volume average over the current configuration: sigma J =
                    // P F^T.
                    const Tensor<2, dim> tau = P * transpose(F);
                    for (unsigned int i = 0; i < dim; ++i)
                      for (unsigned int j = 0; j < dim; ++j)
                        stress_integral[i * dim + j] += tau[i][j] * JxW;
                    current_volume += determinant(F) * JxW;
                  }
                d.strain_energy +=
                  0.5 * G * (scalar_product(Fe, Fe) - dim) * fa.det_Fa * JxW;
                if (determinant(Fe) > 0)
                  d.elastic_energy +=
                    solid.material_model().energy(Fe, cell->material_id()) *
                    fa.det_Fa * JxW;
                else
                  d.elastic_energy = std::numeric_limits<double>::quiet_NaN();
                d.volume += JxW;
                d.mass += rho * JxW;
                d.kinetic_energy += 0.5 * rho * vq[q].norm_square() * JxW;
                const Point<dim> x = fe_values.quadrature_point(q) + uq[q];
                for (unsigned int c = 0; c < dim; ++c)
                  {
                    com[c] += rho * x[c] * JxW;
                    vcom[c] += rho * vq[q][c] * JxW;
                  }
                Tensor<1, 3> r, w;
                for (unsigned int c = 0; c < dim; ++c)
                  r[c] = x[c], w[c] = vq[q][c];
                const Tensor<1, 3> L = cross_product_3d(r, w);
                for (unsigned int i = 0; i < 3; ++i)
                  {
                    moments[i] += rho * L[i] * JxW;
                    for (unsigned int j = 0; j < 3; ++j)
                      moments[3 + 3 * i + j] +=
                        rho * ((i == j ? r * r : 0.) - r[i] * r[j]) * JxW;
                  }
              }
          }
      d.strain_energy      = Utilities::MPI::sum(d.strain_energy, comm);
      d.elastic_energy     = Utilities::MPI::sum(d.elastic_energy, comm);
      d.kinetic_energy     = Utilities::MPI::sum(d.kinetic_energy, comm);
      d.volume             = Utilities::MPI::sum(d.volume, comm);
      d.mass               = Utilities::MPI::sum(d.mass, comm);
      d.min_J              = Utilities::MPI::min(min_J, comm);
      d.max_elastic_strain = Utilities::MPI::max(d.max_elastic_strain, comm);
      d.max_stress         = Utilities::MPI::max(d.max_stress, comm);
      if (with_stress)
        {
          Utilities::MPI::sum(stress_integral, comm, stress_integral);
          current_volume = Utilities::MPI::sum(current_volume, comm);
          for (auto &v : stress_integral)
            v /= current_volume;
          d.mean_stress = stress_integral;
        }
      Utilities::MPI::sum(com, comm, com);
      Utilities::MPI::sum(vcom, comm, vcom);
      const double m = (d.mass > 0 ? d.mass : d.volume);
      for (unsigned int c = 0; c < dim; ++c)
        {
          d.center_of_mass.push_back(com[c] / m);
          d.com_velocity.push_back(vcom[c] / m);
        }
      // About the centre of mass: L_c = L_0 - M c x V, I_c = I_0 - M (|c|^2 I
      // - c c^T); omega = I_c^-1 L_c (in 2D the z components alone).
      Utilities::MPI::sum(moments, comm, moments);
      Tensor<1, 3> c, V, L;
      Tensor<2, 3> I;
      for (unsigned int k = 0; k < dim; ++k)
        c[k] = d.center_of_mass[k], V[k] = d.com_velocity[k];
      L = cross_product_3d(c, V);
      for (unsigned int i = 0; i < 3; ++i)
        {
          L[i] = moments[i] - m * L[i];
          for (unsigned int j = 0; j < 3; ++j)
            I[i][j] = moments[3 + 3 * i + j] -
                      m * ((i == j ? c * c : 0.) - c[i] * c[j]);
        }
      if (dim == 2)
        d.angular_velocity = {I[2][2] > 0 ? L[2] / I[2][2] : 0.};
      else
        {
          const Tensor<1, 3> omega = invert(I) * L;
          d.angular_velocity       = {omega[0], omega[1], omega[2]};
        }
      return d;
    }

    template <int dim>
    void
    check_energy(const SolidBody<dim> &solid,
                 const Diagnostics    &d,
                 const unsigned int    step,
                 const double          time)
    {
      const double bound = solid.maximum_energy();
      for (const auto &[name, value] :
           {std::make_pair("elastic energy", d.elastic_energy),
            std::make_pair("kinetic energy", d.kinetic_energy)})
        if (!std::isfinite(value) || value > bound)
          throw NumericalError(
            step,
            time,
            std::string("the ") + name + " of solid '" + solid.name() +
              "' is " + std::to_string(value) +
              " (bound 'Maximum energy' = " + std::to_string(bound) +
              "): the run diverges. Reduce 'Time step' or use "
              "'Solid/Time integrator = implicit'.");
    }

    template void
    check_energy(const SolidBody<2> &,
                 const Diagnostics &,
                 const unsigned int,
                 const double);
    template void
    check_energy(const SolidBody<3> &,
                 const Diagnostics &,
                 const unsigned int,
                 const double);
    template Diagnostics
    compute_diagnostics(const SolidBody<2> &, const bool);
    template Diagnostics
    compute_diagnostics(const SolidBody<3> &, const bool);
  } // namespace Solid
} // namespace fdas
