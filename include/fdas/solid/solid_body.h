#ifndef fdas_solid_solid_body_h
#define fdas_solid_solid_body_h

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/function_parser.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>

#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <fdas/actuation/active_strain.h>
#include <fdas/material_model/interface.h>
#include <fdas/solid/geometry/interface.h>

#include <array>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace fdas
{
  namespace Solid
  {
    /// Time integration of the solid.
    enum class TimeIntegrator
    {
      /// Equilibrium at each time: no inertia.
      quasi_static,
      /// The seed paper's implicit scheme (DESIGN.md step 2 without fluid).
      implicit,
      /// Newmark average acceleration: energy conserving for undamped dynamics.
      newmark
    };

    /// Diagnostics of the current state (global, over all ranks).
    struct Diagnostics
    {
      /// The seed paper's E = integral of (G/2) tr(Fe Fe^T - I).
      double strain_energy = 0;
      /// Stored energy: integral of det(Fa) psi(Fe), as integrated by the
      /// solver.
      double elastic_energy = 0;
      /// Integral of (rho_r/2)|v|^2.
      double kinetic_energy = 0;
      /// Reference volume and mass.
      double volume = 0, mass = 0;
      /// Centre of mass and its velocity (up to 3 components).
      std::vector<double> center_of_mass, com_velocity;
      /// Smallest det F over the quadrature points.
      double min_J = 0;
      /// Largest |Fe^T Fe - I| (Frobenius): zero iff F = R Fa everywhere.
      double max_elastic_strain = 0;
      /// Largest |P| (Frobenius) at the Gauss points, if requested.
      double max_stress = 0;
      /// Cauchy stress averaged over the current volume (row major), if
      /// requested.
      std::vector<double> mean_stress;
    };

    /**
     * The hyperelastic solid on its own Lagrangian mesh: Q1 displacement,
     * distributed triangulation, Trilinos linear algebra, Newton with a line
     * search, stress and tangent from the material model's AD.
     */
    template <int dim>
    class SolidBody
    {
    public:
      SolidBody(MPI_Comm comm, const dealii::ConditionalOStream &pcout);

      /// Declares the subsection "Solid" with all plugin subsections.
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      /// Reads "Solid"; checks everything it can without building the mesh.
      void
      parse_parameters(dealii::ParameterHandler &prm);

      /// Sets gravity (acceleration Fr g_hat) for the body force.
      void
      set_gravity(const dealii::Tensor<1, dim> &gravity_acceleration);

      /// Builds mesh, dofs, matrices; checks material ids and clamped ids.
      void
      setup();

      /// Advances from t_n to t_n + dt; throws NumericalError on failure.
      void
      advance(const unsigned int step, const double t_new, const double dt);

      /// Global diagnostics of the current state at time @p t.
      Diagnostics
      compute_diagnostics(const double t, const bool with_stress = false) const;

      /// Displacement at reference point @p X (all ranks get it).
      std::vector<double>
      point_displacement(const dealii::Point<dim> &X) const;

      /// Writes displacement, energy density, stretch, stress invariant.
      void
      write_output(const std::string &directory,
                   const unsigned int output_index,
                   const double       time) const;

      /// Sub-steps the last step needed (1 unless a step was halved).
      unsigned int
      last_substeps() const
      {
        return substeps_last_step;
      }

      /// Newton iterations of the last step.
      unsigned int
      last_newton_iterations() const
      {
        return newton_iterations;
      }

      /// Number of cells and degrees of freedom.
      unsigned int
      n_cells() const
      {
        return triangulation.n_global_active_cells();
      }
      /// Number of degrees of freedom.
      dealii::types::global_dof_index
      n_dofs() const
      {
        return dof_handler.n_dofs();
      }
      /// Name of the time integrator.
      std::string
      integrator_name() const;

      /// Names of the selected plugins, for the header.
      std::string
      description() const;

      /// Sums of assembly and linear-solver wall time.
      double assembly_time = 0, linear_solver_time = 0;
      /// Total Newton iterations and linear solves so far.
      unsigned int total_newton_iterations = 0;

    private:
      /// Assembles residual (and tangent) at the current iterate; returns
      /// false if some det F <= 0.
      bool
      assemble(const dealii::TrilinosWrappers::MPI::Vector &u,
               const bool                                   want_tangent,
               dealii::TrilinosWrappers::MPI::Vector       &residual);

      void
      update_active_strain(const double t);

      /// First Piola stress of both energy parts at one point.
      dealii::Tensor<2, dim>
      first_piola_stress(const dealii::Tensor<2, dim>            &F,
                         const Actuation::ActiveStrainValue<dim> &fa,
                         const dealii::types::material_id         id) const;

      /// One step; on failure retried as two half steps, up to the limit.
      void
      advance_with_halving(const unsigned int step,
                           const double       t_new,
                           const double       dt,
                           const unsigned int depth);

      /// One step of the time integrator from t_new - dt to t_new.
      void
      advance_single(const unsigned int step,
                     const double       t_new,
                     const double       dt);

      void
      solve_linear(dealii::TrilinosWrappers::MPI::Vector       &du,
                   const dealii::TrilinosWrappers::MPI::Vector &rhs);

      double
      residual_norm(const dealii::TrilinosWrappers::MPI::Vector &r) const;

      void
      newton_solve(const unsigned int step, const double t);

      void
      setup_constraints();

      void
      assemble_mass_and_body_force();

      MPI_Comm                          mpi_communicator;
      const dealii::ConditionalOStream &pcout;

      // Parameters.
      std::string                               geometry_name, material_name;
      std::unique_ptr<Geometry::Interface<dim>> geometry;
      std::unique_ptr<MaterialModel::Interface<dim>> material;
      Actuation::ActiveStrain<dim>                   active_strain;
      double                                         density_ratio = 1;
      std::set<dealii::types::boundary_id>         clamped_ids, prescribed_ids;
      std::unique_ptr<dealii::FunctionParser<dim>> prescribed_displacement;
      std::unique_ptr<dealii::FunctionParser<dim>> material_id_function;
      bool                                         pin_rigid_modes = false;
      TimeIntegrator         integrator     = TimeIntegrator::implicit;
      double                 newton_rel_tol = 1e-10, newton_abs_tol = 1e-12;
      unsigned int           newton_max_iterations = 25;
      unsigned int           max_step_halvings     = 4;
      unsigned int           substeps_last_step    = 0;
      bool                   line_search           = true;
      std::string            linear_solver         = "direct";
      dealii::Tensor<1, dim> gravity;

      // Discretization.
      dealii::parallel::distributed::Triangulation<dim> triangulation;
      dealii::FESystem<dim>                             fe;
      dealii::DoFHandler<dim>                           dof_handler;
      dealii::MappingQ<dim>                             mapping;
      dealii::IndexSet                       locally_owned, locally_relevant;
      dealii::AffineConstraints<double>      constraints;
      dealii::TrilinosWrappers::SparseMatrix tangent, mass;
      // Serial copy of the tangent for UMFPACK (one rank only).
      dealii::SparsityPattern               serial_pattern;
      dealii::SparseMatrix<double>          serial_matrix;
      bool                                  use_umfpack = false;
      dealii::TrilinosWrappers::MPI::Vector u, u_old, u_older, velocity,
        acceleration, body_force, residual_vector, newton_update, u_predicted;
      std::vector<Actuation::ActiveStrainValue<dim>> fa_gauss, fa_center;
      // Actuation at both ends of a step that had to be sub-divided.
      std::vector<Actuation::ActiveStrainValue<dim>> fa_gauss_t0, fa_center_t0,
        fa_gauss_t1, fa_center_t1;
      bool         blend_actuation = false;
      double       outer_t0 = 0, outer_t1 = 0;
      double       inertia_coefficient = 0;
      unsigned int newton_iterations   = 0;
      double       current_dt          = 0;
      double       body_diameter       = 1;
      double       potential           = 0;
      double       residual_scale      = 0;
      mutable std::map<
        std::array<double, dim>,
        std::pair<typename dealii::DoFHandler<dim>::active_cell_iterator,
                  dealii::Point<dim>>>
           point_cache;
      bool first_step = true;
    };
  } // namespace Solid
} // namespace fdas

#endif
