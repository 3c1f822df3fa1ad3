#ifndef fdas_solid_solid_body_h
#define fdas_solid_solid_body_h

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/function_parser.h>
#include <deal.II/base/parameter_handler.h>

#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <fdas/actuation/active_strain.h>
#include <fdas/core/checkpoint.h>
#include <fdas/core/memory_budget.h>
#include <fdas/material_model/interface.h>
#include <fdas/solid/geometry/interface.h>
#include <fdas/solid/linear_solver.h>
#include <fdas/solid/loads.h>
#include <fdas/solid/newton_solver.h>
#include <fdas/solid/step_hook.h>
#include <fdas/solid/time_integrator.h>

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
    /**
     * The hyperelastic solid on its own Lagrangian mesh: Q1 displacement u on
     * a distributed triangulation, Trilinos linear algebra, stress and tangent
     * from the material model's AD. One step solves
     *   R(u) = c rho_r M1 (u - u_pred) + f_int(u) - f_ext = 0
     * (M1 the mass matrix of unit density) with Newton (NewtonSolver,
     * LinearSolver); the TimeIntegrator gives c and u_pred, the scene's
     * weight rho_r Fr g and a StepHook (the fluid coupling) give f_ext.
     * The accessors below expose what the coupling needs: positions,
     * velocities and weights at the vertices (trapezoidal markers) and Gauss
     * points, assembly of loads given at the Gauss points, the unit-density
     * mass and weight, the centre of mass.
     */
    template <int dim>
    class SolidBody : private NonlinearProblem
    {
    public:
      /// The vector type of displacements and loads.
      using VectorType = dealii::TrilinosWrappers::MPI::Vector;

      SolidBody(MPI_Comm comm, const dealii::ConditionalOStream &pcout);

      /// Declares the subsection @p section ("Solid", or "Solid 2" ... of a
      /// scene with several solids) with all plugin subsections.
      static void
      declare_parameters(dealii::ParameterHandler &prm,
                         const std::string        &section = "Solid");

      /// Reads @p section; checks everything it can without building the
      /// mesh. Errors name 'Solid/...' (the caller renames other sections).
      void
      parse_parameters(dealii::ParameterHandler &prm,
                       const std::string        &section = "Solid");

      /// The label of this solid in statistics columns and output files.
      const std::string &
      name() const
      {
        return the_name;
      }

      /// Sets the label (the scene's 'Immersed body/Name').
      void
      set_name(const std::string &label)
      {
        the_name = label;
      }

      /// Sets gravity (acceleration Fr g_hat) for the body force.
      void
      set_gravity(const dealii::Tensor<1, dim> &gravity_acceleration);

      /// Builds mesh, dofs, matrices; checks material ids and clamped ids.
      void
      setup();

      /**
       * Terms another component adds to every step (the fluid coupling);
       * null for none. With a hook every step is taken in one piece.
       */
      void
      set_step_hook(StepHook<dim> *hook)
      {
        step_hook = hook;
        newton.resolve_automatic(hook != nullptr);
      }

      /// Advances from t_n to t_n + dt; throws NumericalError on failure.
      void
      advance(const unsigned int step, const double t_new, const double dt);

      /// Displacement at reference point @p X (all ranks get it); empty if
      /// @p X is not in the reference mesh.
      std::vector<double>
      point_displacement(const dealii::Point<dim> &X) const;

      /// Writes displacement, energy density, stretch, stress invariant to
      /// @p basename_NNNNN.pvtu (and its pieces).
      void
      write_output(const std::string &directory,
                   const std::string &basename,
                   const unsigned int output_index,
                   const double       time) const;

      /// @name State and discretization
      /// @{

      /// u^n (locally owned entries).
      const VectorType &
      displacement() const
      {
        return integrator.displacement();
      }

      /// v^n.
      const VectorType &
      velocity() const
      {
        return integrator.velocity();
      }

      /// The time integrator (scheme, history).
      const TimeIntegrator &
      time_integrator() const
      {
        return integrator;
      }

      /// rho_r = rho_s / rho_f.
      double
      density_ratio() const
      {
        return rho_r;
      }

      /// The DoF handler (Q1, dim components).
      const dealii::DoFHandler<dim> &
      get_dof_handler() const
      {
        return dof_handler;
      }

      /// The reference mapping.
      const dealii::Mapping<dim> &
      get_mapping() const
      {
        return mapping;
      }

      /// The finite element.
      const dealii::FESystem<dim> &
      get_fe() const
      {
        return fe;
      }

      /// The material model.
      const MaterialModel::Interface<dim> &
      material_model() const
      {
        return *material;
      }

      /// Fa at the Gauss points (index: active cell index * 2^dim + q).
      const std::vector<Actuation::ActiveStrainValue<dim>> &
      active_strain_at_gauss_points() const
      {
        return fa_gauss;
      }

      /// First Piola stress of both energy parts at one point (for output
      /// and diagnostics, not for the selectively integrated residual).
      dealii::Tensor<2, dim>
      first_piola_stress(const dealii::Tensor<2, dim>            &F,
                         const Actuation::ActiveStrainValue<dim> &fa,
                         const dealii::types::material_id         id) const;

      /// A copy of @p v with the ghost entries this rank's cells need.
      VectorType
      ghosted(const VectorType &v) const;

      /// The communicator of the mesh.
      MPI_Comm
      communicator() const
      {
        return mpi_communicator;
      }
      /// @}

      /// @name What the coupling needs
      /// @{

      /// Gauss points per cell (2^dim).
      static constexpr unsigned int n_gauss_points = 1u << dim;

      /**
       * At the Gauss points of the locally owned cells (in the order of
       * active_cell_iterators(), 2^dim per cell): the current positions
       * x = X + u^n, the deformation gradients F^n and, if asked for, the
       * velocities v^n and the reference weights JxW.
       */
      void
      gauss_point_state(
        std::vector<dealii::Point<dim>>     &positions,
        std::vector<dealii::Tensor<2, dim>> &F,
        std::vector<dealii::Tensor<1, dim>> *velocities = nullptr,
        std::vector<double>                 *weights    = nullptr) const;

      /**
       * load += the integrals over the reference body of f . N_i +
       * S : grad_0 N_i, with a force density @p f and a first Piola stress
       * @p S given at the Gauss points (gauss_point_state() order; either may
       * be empty).
       */
      void
      add_gauss_point_load(const std::vector<dealii::Tensor<1, dim>> &f,
                           const std::vector<dealii::Tensor<2, dim>> &S,
                           VectorType &load) const;

      /**
       * The lumped mass of unit density (the trapezoidal rule in the
       * reference configuration) of owned_vertex_dofs(): the inertia of the
       * coupled step, whose multiplier uses the same rule (StepTerms::
       * lumped_inertia).
       */
      void
      vertex_masses(std::vector<double> &m) const;

      /// The gravitational acceleration Fr g_hat (zero without gravity).
      const dealii::Tensor<1, dim> &
      gravity_acceleration() const
      {
        return gravity;
      }

      /// The vertices whose dofs this rank owns: their dim dof indices.
      const std::vector<std::array<dealii::types::global_dof_index, dim>> &
      owned_vertex_dofs() const
      {
        return vertex_dofs;
      }

      /// Current positions X + u^n of owned_vertex_dofs().
      void
      vertex_positions(std::vector<dealii::Point<dim>> &x) const;

      /// Positions X + @p u of owned_vertex_dofs() for a displacement @p u.
      void
      vertex_positions(const VectorType                &u,
                       std::vector<dealii::Point<dim>> &x) const;

      /// Velocities v^n of owned_vertex_dofs().
      void
      vertex_velocities(std::vector<dealii::Tensor<1, dim>> &v) const;

      /**
       * Trapezoidal-rule weights of owned_vertex_dofs() in the current
       * configuration x^n: the sum over the cells around a vertex of det F^n
       * times its reference weight (the lumped current volume).
       */
      void
      vertex_weights(std::vector<double> &w) const;

      /**
       * A check of the tangent: || K(u) v - (R(u + e v) - R(u - e v)) / (2 e)
       * || / || K(u) v || at the current displacement u, with the terms of
       * the last step (loads, inertia, actuation), over the unconstrained
       * rows; @p v is made compatible with the constraints first.
       */
      double
      tangent_error(const VectorType &direction, const double epsilon);

      /// Centre of mass of the current configuration (cheap: one dot product
      /// per component with the lumped mass).
      dealii::Tensor<1, dim>
      center_of_mass() const;

      /// Velocity of the centre of mass.
      dealii::Tensor<1, dim>
      center_of_mass_velocity() const;

      /// Reference volume.
      double
      volume() const
      {
        return reference_volume;
      }

      /// Longest cell edge of the reference mesh.
      double
      maximal_edge_length() const
      {
        return longest_edge;
      }
      /// @}

      /// The bound 'Maximum energy' on the elastic and kinetic energy.
      double
      maximum_energy() const
      {
        return max_energy;
      }

      /// Sub-steps the last step needed (1 unless a step was halved).
      unsigned int
      last_substeps() const
      {
        return substeps_last_step;
      }

      /**
       * Writes what the next step needs for a checkpoint: the integrator's
       * history (u^n, v^n, a^n), the Newton solver's state and, while the
       * next step may reuse it, the tangent matrix (a fresh tangent would
       * change the iterates of a resumed run).
       */
      void
      save_checkpoint(OutputArchive &ar) const;

      /// Reads it back into the body set up by the same scene and ranks.
      void
      load_checkpoint(InputArchive &ar);

      /// Newton iterations of the last step.
      unsigned int
      last_newton_iterations() const
      {
        return newton_iterations;
      }

      /**
       * This rank's memory for a mesh of @p n_cells: the mesh (every rank
       * holds p4est's coarse mesh, which is the whole mesh), and for its
       * share of the cells the dofs, the tangent and mass matrices, the
       * linear solver's factor or preconditioner and the vectors. Fitted to
       * the peak resident memory of solid-only runs (doc/memory_estimate.md).
       */
      double
      estimated_memory(const std::size_t n_cells) const;

      /// The same with the linear solver @p method ('Linear solver').
      double
      estimated_memory(const std::size_t  n_cells,
                       const std::string &method) const;

      /**
       * This body's item of the scene's memory check (MemoryBudget), with
       * parameters named under @p section. Before setup() the cell count is
       * the geometry's prediction; a geometry that cannot predict it (a mesh
       * file) gives 0 bytes, and setup() checks once the mesh is read.
       */
      MemoryBudget::Item
      memory_item(const std::string &section = "Solid") const;

      /// The number of cells: the mesh's after setup(), before it the
      /// geometry's prediction (0 if it cannot tell).
      std::size_t
      expected_n_cells() const;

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
      integrator_name() const
      {
        return integrator.name();
      }

      /// Names of the selected plugins, for the header.
      std::string
      description() const;

      /// The Newton solver (iteration counts).
      const NewtonSolver &
      newton_solver() const
      {
        return newton;
      }

      /// The linear solver (timings, iteration counts).
      const LinearSolver &
      linear_solver() const
      {
        return linear;
      }

      /// Sum of assembly wall time, and of the part spent on assemblies with
      /// a tangent.
      double assembly_time = 0, tangent_assembly_time = 0;

    private:
      // NonlinearProblem: R(u) and its tangent for the current StepTerms.
      Evaluation
      evaluate(const VectorType &u,
               const bool        with_tangent,
               VectorType       &residual) override;
      void
      solve_linearized(VectorType &du, const VectorType &rhs) override;

      void
      update_active_strain(const double t);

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
      setup_constraints();

      /// The lumped-mass mean of each component of @p v (all ranks).
      dealii::Tensor<1, dim>
      component_means(const VectorType &v) const;

      void
      setup_vertices();

      void
      assemble_mass_and_weight();

      MPI_Comm                          mpi_communicator;
      const dealii::ConditionalOStream &pcout;

      // Parameters.
      std::string                               the_name = "solid";
      std::string                               geometry_name, material_name;
      std::unique_ptr<Geometry::Interface<dim>> geometry;
      std::unique_ptr<MaterialModel::Interface<dim>> material;
      Actuation::ActiveStrain<dim>                   active_strain;
      double                                         rho_r      = 1;
      double                                         max_energy = 1e30;
      std::set<dealii::types::boundary_id>         clamped_ids, prescribed_ids;
      std::unique_ptr<dealii::FunctionParser<dim>> clamped_region;
      std::string                                  clamped_region_text;
      std::unique_ptr<dealii::FunctionParser<dim>> prescribed_displacement;
      std::unique_ptr<dealii::FunctionParser<dim>> material_id_function;
      std::unique_ptr<dealii::FunctionParser<dim>> initial_displacement,
        initial_velocity;
      bool                   pin_rigid_modes = false;
      TimeIntegrator::Scheme scheme          = TimeIntegrator::Scheme::implicit;
      unsigned int           max_step_halvings = 4;
      /// 'Solver/Assembly threads'.
      unsigned int           assembly_threads   = 1;
      unsigned int           substeps_last_step = 0;
      dealii::Tensor<1, dim> gravity;
      NewtonSolver           newton;
      StepHook<dim>         *step_hook = nullptr;
      /// Body force, dead tractions, follower pressures ('Solid/Loads'), at
      /// the time of the step being solved.
      Loads<dim> loads;
      double     load_time = 0;

      // Discretization.
      dealii::parallel::distributed::Triangulation<dim> triangulation;
      dealii::FESystem<dim>                             fe;
      dealii::DoFHandler<dim>                           dof_handler;
      dealii::MappingQ<dim>                             mapping;
      dealii::IndexSet                       locally_owned, locally_relevant;
      dealii::AffineConstraints<double>      constraints;
      dealii::TrilinosWrappers::SparseMatrix tangent, mass;
      // After the tangent: a direct solver refers to its matrix until it is
      // destroyed.
      LinearSolver linear;
      // The current iterate (u^(n+1) during a step, u^n after it) and the
      // terms of the step.
      VectorType     u, gravity_load, lumped_mass, reference_coordinates;
      StepTerms      terms;
      TimeIntegrator integrator;
      std::vector<Actuation::ActiveStrainValue<dim>> fa_gauss, fa_center;
      /// Per locally owned cell, at its 2^dim Gauss points and its centre:
      /// JxW and the gradients of the scalar shape functions in the reference
      /// configuration (made at the first assembly).
      std::vector<double>                 reference_JxW;
      std::vector<dealii::Tensor<1, dim>> reference_gradients;
      // The Gauss points and cell centres with their body coordinates
      // (computed at the first actuation update).
      std::vector<dealii::Point<dim>>             points_gauss, points_center;
      std::vector<Geometry::BodyCoordinates<dim>> body_gauss, body_center;
      // Actuation at both ends of a step that had to be sub-divided.
      std::vector<Actuation::ActiveStrainValue<dim>> fa_gauss_t0, fa_center_t0,
        fa_gauss_t1, fa_center_t1;
      bool         blend_actuation = false;
      double       outer_t0 = 0, outer_t1 = 0;
      unsigned int newton_iterations = 0;
      double       body_diameter     = 1;
      double       reference_volume  = 0;
      double       longest_edge      = 0;
      std::vector<std::array<dealii::types::global_dof_index, dim>> vertex_dofs;
      std::vector<dealii::Point<dim>> vertex_reference;
      mutable std::map<
        std::array<double, dim>,
        std::pair<typename dealii::DoFHandler<dim>::active_cell_iterator,
                  dealii::Point<dim>>>
        point_cache;
    };
  } // namespace Solid
} // namespace fdas

#endif
