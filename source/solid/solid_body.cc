#include <deal.II/base/function_parser.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/utilities.h>

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q_eulerian.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/sparse_direct.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/vector_tools.h>

#include <fdas/core/input_error.h>
#include <fdas/solid/solid_body.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace fdas
{
  namespace Solid
  {
    using namespace dealii;

    template <int dim>
    SolidBody<dim>::SolidBody(MPI_Comm comm, const ConditionalOStream &pcout)
      : mpi_communicator(comm)
      , pcout(pcout)
      , triangulation(comm)
      , fe(FE_Q<dim>(1), dim)
      , dof_handler(triangulation)
      , mapping(1)
    {}

    template <int dim>
    void
    SolidBody<dim>::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Solid");
      {
        prm.declare_entry(
          "Time integrator",
          "implicit",
          Patterns::Selection("quasi-static|implicit|newmark"),
          "quasi-static: equilibrium at each time (no inertia); implicit: the "
          "seed paper's scheme (backward difference of the inertia, first "
          "order, numerically damped); newmark: average acceleration "
          "(second order, energy conserving, for undamped dynamics).");
        prm.declare_entry("Density ratio",
                          "1",
                          Patterns::Double(0),
                          "rho_r = rho_s / rho_f (or the solid density in "
                          "solid-only scenes).");
        prm.declare_entry("Clamped boundary ids",
                          "",
                          Patterns::List(Patterns::Integer(0, 255), 0),
                          "Boundary ids whose displacement is held at zero "
                          "(see the geometry's boundary ids).");
        prm.declare_entry(
          "Material id function",
          "",
          Patterns::Anything(),
          "If not empty: an expression in x, y, z (reference "
          "coordinates of each cell's centre) whose value, rounded, "
          "becomes the cell's material id, e.g. 'if(x < 0.1, 1, 0)' "
          "for a passive head of different stiffness. Material "
          "parameters given as lists are indexed by this id. Empty: "
          "the geometry's ids (0, or the mesh file's).");
        prm.declare_entry("Prescribed boundary ids",
                          "",
                          Patterns::List(Patterns::Integer(0, 255), 0),
                          "Boundary ids whose displacement follows 'Prescribed "
                          "displacement'.");
        prm.declare_entry(
          "Prescribed displacement",
          "0; 0; 0",
          Patterns::Anything(),
          "Displacement on the prescribed boundary ids: dim "
          "expressions in x, y, z (reference coordinates) and t, "
          "separated by ';' (deal.II FunctionParser syntax; the "
          "first dim are used).");
        prm.declare_entry(
          "Pin rigid body modes",
          "false",
          Patterns::Bool(),
          "Remove rigid translations and rotations of a free body by "
          "statically determinate point supports (one vertex fixed, rotations "
          "blocked at one or two more vertices), which add no stress. Needed for "
          "quasi-static solves without clamped boundaries.");

        prm.enter_subsection("Geometry");
        prm.declare_entry(
          "Model name",
          "box",
          PluginRegistry<Geometry::Interface<dim>>::selection(),
          PluginRegistry<Geometry::Interface<dim>>::documentation(
            "solid geometry"));
        PluginRegistry<Geometry::Interface<dim>>::declare_parameters(prm);
        prm.leave_subsection();

        prm.enter_subsection("Material model");
        prm.declare_entry(
          "Model name",
          "neo-Hookean",
          PluginRegistry<MaterialModel::Interface<dim>>::selection(),
          PluginRegistry<MaterialModel::Interface<dim>>::documentation(
            "strain-energy law (of the elastic part Fe = F Fa^-1)"));
        PluginRegistry<MaterialModel::Interface<dim>>::declare_parameters(prm);
        prm.leave_subsection();

        prm.enter_subsection("Actuation");
        Actuation::ActiveStrain<dim>::declare_parameters(prm);
        prm.leave_subsection();

        prm.enter_subsection("Solver");
        prm.declare_entry(
          "Newton relative tolerance",
          "1e-10",
          Patterns::Double(0),
          "Newton stops when the residual norm falls below this "
          "fraction of the step's first residual norm.");
        prm.declare_entry("Newton absolute tolerance",
                          "1e-12",
                          Patterns::Double(0),
                          "... or below this absolute value.");
        prm.declare_entry(
          "Newton maximum iterations",
          "25",
          Patterns::Integer(1),
          "A step that needs more stops the run with a diagnosis.");
        prm.declare_entry(
          "Maximum step halvings",
          "4",
          Patterns::Integer(0, 20),
          "A time step whose Newton iteration fails is retried as "
          "two half steps, recursively up to this depth (0: stop at "
          "the first failure). The statistics column 'substeps' "
          "shows where this happened.");
        prm.declare_entry("Line search",
                          "true",
                          Patterns::Bool(),
                          "Backtracking on the residual norm (halving up to 12 "
                          "times); also rejects steps that invert an element.");
        prm.declare_entry(
          "Linear solver",
          "direct",
          Patterns::Selection("direct|cg-amg"),
          "direct: UMFPACK on one rank, Trilinos Amesos (MUMPS) on "
          "several; cg-amg: conjugate "
          "gradients with Trilinos ML algebraic multigrid (for "
          "large meshes; needs a positive definite tangent).");
        prm.leave_subsection();
      }
      prm.leave_subsection();
    }

    template <int dim>
    void
    SolidBody<dim>::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Solid");
      {
        const std::string ti = prm.get("Time integrator");
        integrator    = (ti == "quasi-static" ? TimeIntegrator::quasi_static :
                         ti == "newmark"      ? TimeIntegrator::newmark :
                                                TimeIntegrator::implicit);
        density_ratio = prm.get_double("Density ratio");
        if (integrator != TimeIntegrator::quasi_static && !(density_ratio > 0))
          throw InputError(
            "Solid/Density ratio",
            "must be positive for a dynamic time integrator; "
            "use 'Time integrator = quasi-static' for a massless "
            "solid");
        for (const int id : Utilities::string_to_int(
               Utilities::split_string_list(prm.get("Clamped boundary ids"))))
          clamped_ids.insert(static_cast<types::boundary_id>(id));
        pin_rigid_modes = prm.get_bool("Pin rigid body modes");
        if (!prm.get("Material id function").empty())
          {
            material_id_function = std::make_unique<FunctionParser<dim>>(1);
            try
              {
                material_id_function->initialize(
                  FunctionParser<dim>::default_variable_names(),
                  prm.get("Material id function"),
                  std::map<std::string, double>());
              }
            catch (...)
              {
                throw InputError("Solid/Material id function",
                                 "cannot parse '" +
                                   prm.get("Material id function") +
                                   "'; use an expression in x, y, z");
              }
          }
        for (const int id :
             Utilities::string_to_int(Utilities::split_string_list(
               prm.get("Prescribed boundary ids"))))
          {
            if (clamped_ids.count(id))
              throw InputError("Solid/Prescribed boundary ids",
                               "boundary id " + std::to_string(id) +
                                 " is also clamped; list it in one of the two");
            prescribed_ids.insert(static_cast<types::boundary_id>(id));
          }
        if (!prescribed_ids.empty())
          {
            auto expressions =
              Utilities::split_string_list(prm.get("Prescribed displacement"),
                                           ';');
            if (expressions.size() < dim)
              throw InputError("Solid/Prescribed displacement",
                               "needs " + std::to_string(dim) +
                                 " expressions separated by ';'");
            expressions.resize(dim);
            prescribed_displacement =
              std::make_unique<FunctionParser<dim>>(dim);
            try
              {
                prescribed_displacement->initialize(
                  FunctionParser<dim>::default_variable_names() + ",t",
                  expressions,
                  std::map<std::string, double>(),
                  true);
              }
            catch (...)
              {
                throw InputError("Solid/Prescribed displacement",
                                 "cannot parse '" +
                                   prm.get("Prescribed displacement") +
                                   "'; use expressions in x, y, z and t");
              }
            if (pin_rigid_modes)
              throw InputError(
                "Solid/Pin rigid body modes",
                "the body is already held by 'Prescribed boundary "
                "ids'; set one of the two");
          }
        if (pin_rigid_modes && !clamped_ids.empty())
          throw InputError(
            "Solid/Pin rigid body modes",
            "the body is already held by 'Clamped boundary ids'; "
            "pinning as well over-constrains it: set one of the two");

        prm.enter_subsection("Geometry");
        geometry_name = prm.get("Model name");
        geometry      = PluginRegistry<Geometry::Interface<dim>>::create(
          geometry_name, "Solid/Geometry/Model name");
        prm.enter_subsection(geometry_name);
        geometry->parse_parameters(prm);
        prm.leave_subsection();
        prm.leave_subsection();

        prm.enter_subsection("Material model");
        material_name = prm.get("Model name");
        material      = PluginRegistry<MaterialModel::Interface<dim>>::create(
          material_name, "Solid/Material model/Model name");
        prm.enter_subsection(material_name);
        material->parse_parameters(prm);
        prm.leave_subsection();
        prm.leave_subsection();

        prm.enter_subsection("Actuation");
        active_strain.parse_parameters(prm);
        prm.leave_subsection();
        active_strain.initialize(*geometry);

        prm.enter_subsection("Solver");
        newton_rel_tol        = prm.get_double("Newton relative tolerance");
        newton_abs_tol        = prm.get_double("Newton absolute tolerance");
        newton_max_iterations = prm.get_integer("Newton maximum iterations");
        line_search           = prm.get_bool("Line search");
        max_step_halvings     = prm.get_integer("Maximum step halvings");
        linear_solver         = prm.get("Linear solver");
        prm.leave_subsection();
      }
      prm.leave_subsection();
    }

    template <int dim>
    void
    SolidBody<dim>::set_gravity(const Tensor<1, dim> &g)
    {
      gravity = g;
    }

    template <int dim>
    std::string
    SolidBody<dim>::integrator_name() const
    {
      return integrator == TimeIntegrator::quasi_static ? "quasi-static" :
             integrator == TimeIntegrator::newmark      ? "newmark" :
                                                          "implicit";
    }

    template <int dim>
    std::string
    SolidBody<dim>::description() const
    {
      return "geometry '" + geometry_name + "', material '" + material_name +
             "', " + (active_strain.is_active() ? "active" : "passive") +
             ", time integrator '" + integrator_name() + "'";
    }

    template <int dim>
    void
    SolidBody<dim>::setup()
    {
      {
        Triangulation<dim> coarse;
        geometry->create_coarse_mesh(coarse);
        if (material_id_function)
          for (const auto &cell : coarse.active_cell_iterators())
            {
              const double id =
                std::round(material_id_function->value(cell->center()));
              if (id < 0 || id > 255)
                throw InputError(
                  "Solid/Material id function",
                  "gives " + short_string(id) +
                    " at a cell centre; material ids are 0 ... 255");
              cell->set_material_id(static_cast<types::material_id>(id));
            }
        triangulation.copy_triangulation(coarse);
      }

      // User mistakes that only the mesh reveals, before any work.
      std::set<types::boundary_id> mesh_ids;
      for (const auto &cell : triangulation.active_cell_iterators())
        {
          if (cell->is_locally_owned())
            material->check_material_id(cell->material_id());
          for (const auto f : cell->face_indices())
            if (cell->face(f)->at_boundary())
              mesh_ids.insert(cell->face(f)->boundary_id());
        }
      for (const auto id : prescribed_ids)
        if (mesh_ids.count(id) == 0)
          throw InputError("Solid/Prescribed boundary ids",
                           "boundary id " + std::to_string(id) +
                             " does not exist on this mesh");
      for (const auto id : clamped_ids)
        if (mesh_ids.count(id) == 0)
          {
            std::string available;
            for (const auto m : mesh_ids)
              available += (available.empty() ? "" : ", ") + std::to_string(m);
            {
              std::string ids = geometry->boundary_id_description();
              std::replace(ids.begin(), ids.end(), '\n', ';');
              throw InputError("Solid/Clamped boundary ids",
                               "boundary id " + std::to_string(id) +
                                 " does not exist on this mesh; it has " +
                                 available + " (" + ids + ")");
            }
          }

      dof_handler.distribute_dofs(fe);
      locally_owned = dof_handler.locally_owned_dofs();
      DoFTools::extract_locally_relevant_dofs(dof_handler, locally_relevant);
      setup_constraints();

      DynamicSparsityPattern dsp(locally_relevant);
      DoFTools::make_sparsity_pattern(dof_handler, dsp, constraints, false);
      SparsityTools::distribute_sparsity_pattern(dsp,
                                                 locally_owned,
                                                 mpi_communicator,
                                                 locally_relevant);
      tangent.reinit(locally_owned, locally_owned, dsp, mpi_communicator);
      if (Utilities::MPI::n_mpi_processes(mpi_communicator) == 1)
        {
          use_umfpack = true;
          serial_pattern.copy_from(dsp);
          serial_matrix.reinit(serial_pattern);
        }
      mass.reinit(locally_owned, locally_owned, dsp, mpi_communicator);

      for (auto *v : {&u,
                      &u_old,
                      &u_older,
                      &velocity,
                      &acceleration,
                      &body_force,
                      &residual_vector,
                      &newton_update,
                      &u_predicted})
        v->reinit(locally_owned, mpi_communicator);

      const unsigned int n_q = Utilities::pow(2, dim);
      fa_gauss.resize(triangulation.n_active_cells() * n_q);
      fa_center.resize(triangulation.n_active_cells());
      assemble_mass_and_body_force();
      update_active_strain(0.);
      const auto box = GridTools::compute_bounding_box(triangulation);
      body_diameter  = box.get_boundary_points().first.distance(
        box.get_boundary_points().second);
    }

    template <int dim>
    void
    SolidBody<dim>::setup_constraints()
    {
      constraints.clear();
      constraints.reinit(locally_relevant);
      // Clamped and prescribed dofs: the Newton increments vanish there; the
      // prescribed values are set on the iterate before each solve.
      std::set<types::boundary_id> held = clamped_ids;
      held.insert(prescribed_ids.begin(), prescribed_ids.end());
      for (const auto id : held)
        VectorTools::interpolate_boundary_values(
          dof_handler, id, Functions::ZeroFunction<dim>(dim), constraints);
      if (pin_rigid_modes)
        {
          // Corners of the bounding box: A (min), B (+x), C (+z, 3D).
          const auto bbox = GridTools::compute_bounding_box(triangulation);
          Point<dim> A    = bbox.get_boundary_points().first;
          Point<dim> B = A, C = A;
          B[0] = bbox.get_boundary_points().second[0];
          if (dim == 3)
            C[dim - 1] = bbox.get_boundary_points().second[dim - 1];
          // Components to fix at each: A all; B all but x; C the y component.
          std::vector<std::pair<Point<dim>, std::vector<unsigned int>>> pins;
          std::vector<unsigned int> all(dim), not_x;
          for (unsigned int d = 0; d < dim; ++d)
            all[d] = d;
          for (unsigned int d = 1; d < dim; ++d)
            not_x.push_back(d);
          pins.emplace_back(A, all);
          pins.emplace_back(B, not_x);
          if (dim == 3)
            pins.emplace_back(C, std::vector<unsigned int>{1});
          for (const auto &pin : pins)
            {
              // Nearest vertex over all ranks; the ranks that see it constrain
              // it.
              double best = std::numeric_limits<double>::max();
              for (const auto &cell : dof_handler.active_cell_iterators())
                if (!cell->is_artificial())
                  for (const auto v : cell->vertex_indices())
                    best = std::min(best, cell->vertex(v).distance(pin.first));
              const double global_best =
                Utilities::MPI::min(best, mpi_communicator);
              for (const auto &cell : dof_handler.active_cell_iterators())
                if (!cell->is_artificial())
                  for (const auto v : cell->vertex_indices())
                    if (cell->vertex(v).distance(pin.first) <=
                        global_best * (1 + 1e-12) + 1e-14)
                      for (const unsigned int c : pin.second)
                        {
                          const auto dof = cell->vertex_dof_index(v, c);
                          if (locally_relevant.is_element(dof) &&
                              !constraints.is_constrained(dof))
                            constraints.add_line(dof);
                        }
            }
        }
      constraints.close();
    }

    template <int dim>
    void
    SolidBody<dim>::assemble_mass_and_body_force()
    {
      mass       = 0;
      body_force = 0;
      const QGauss<dim>  quadrature(2);
      FEValues<dim>      fe_values(mapping,
                              fe,
                              quadrature,
                              update_values | update_JxW_values);
      const unsigned int dofs_per_cell = fe.n_dofs_per_cell();
      FullMatrix<double> cell_mass(dofs_per_cell, dofs_per_cell);
      Vector<double>     cell_force(dofs_per_cell);
      std::vector<types::global_dof_index> dofs(dofs_per_cell);
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fe_values.reinit(cell);
            cell_mass  = 0;
            cell_force = 0;
            for (const unsigned int q : fe_values.quadrature_point_indices())
              for (unsigned int i = 0; i < dofs_per_cell; ++i)
                {
                  const unsigned int ci = fe.system_to_component_index(i).first;
                  const double       Ni = fe_values.shape_value(i, q);
                  cell_force(i) +=
                    density_ratio * gravity[ci] * Ni * fe_values.JxW(q);
                  for (unsigned int j = 0; j < dofs_per_cell; ++j)
                    if (fe.system_to_component_index(j).first == ci)
                      cell_mass(i, j) += density_ratio * Ni *
                                         fe_values.shape_value(j, q) *
                                         fe_values.JxW(q);
                }
            cell->get_dof_indices(dofs);
            constraints.distribute_local_to_global(
              cell_mass, cell_force, dofs, mass, body_force);
          }
      mass.compress(VectorOperation::add);
      body_force.compress(VectorOperation::add);
    }

    template <int dim>
    void
    SolidBody<dim>::update_active_strain(const double t)
    {
      if (blend_actuation)
        {
          const double theta = (t - outer_t0) / (outer_t1 - outer_t0);
          auto blend = [theta](const Actuation::ActiveStrainValue<dim> &a,
                               const Actuation::ActiveStrainValue<dim> &b) {
            Actuation::ActiveStrainValue<dim> v;
            v.Fa         = (1 - theta) * a.Fa + theta * b.Fa;
            v.Fa_inverse = invert(v.Fa);
            v.det_Fa     = determinant(v.Fa);
            v.stretch    = (1 - theta) * a.stretch + theta * b.stretch;
            return v;
          };
          for (std::size_t i = 0; i < fa_gauss.size(); ++i)
            fa_gauss[i] = blend(fa_gauss_t0[i], fa_gauss_t1[i]);
          for (std::size_t i = 0; i < fa_center.size(); ++i)
            fa_center[i] = blend(fa_center_t0[i], fa_center_t1[i]);
          return;
        }
      const QGauss<dim> quadrature(2);
      const QGauss<dim> center(1);
      FEValues<dim>     fe_values(mapping,
                              fe,
                              quadrature,
                              update_quadrature_points);
      FEValues<dim> fe_center(mapping, fe, center, update_quadrature_points);
      const unsigned int n_q = quadrature.size();
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fe_values.reinit(cell);
            fe_center.reinit(cell);
            const unsigned int index = cell->active_cell_index();
            for (unsigned int q = 0; q < n_q; ++q)
              fa_gauss[index * n_q + q] =
                active_strain.value(fe_values.quadrature_point(q), t);
            fa_center[index] =
              active_strain.value(fe_center.quadrature_point(0), t);
          }
    }

    template <int dim>
    bool
    SolidBody<dim>::assemble(const TrilinosWrappers::MPI::Vector &u_owned,
                             const bool                           want_tangent,
                             TrilinosWrappers::MPI::Vector       &residual)
    {
      Timer                         timer;
      TrilinosWrappers::MPI::Vector u_ghosted(locally_owned,
                                              locally_relevant,
                                              mpi_communicator);
      u_ghosted = u_owned;
      if (want_tangent)
        tangent = 0;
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
      std::vector<Tensor<1, dim>>  grad(dofs_per_cell);
      MaterialModel::Response<dim> response;
      bool                         valid  = true;
      double                       energy = 0;

      // One quadrature pass: the distortional part at the Gauss points, the
      // volumetric part at the cell centre.
      auto integrate = [&](FEValues<dim>                           &fev,
                           const unsigned int                       q,
                           const Actuation::ActiveStrainValue<dim> &fa,
                           const MaterialModel::EnergyPart          part,
                           const types::material_id                 id) {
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
        material->evaluate(
          F, fa.Fa_inverse, fa.det_Fa, id, part, want_tangent, response);
        const double JxW = fev.JxW(q);
        energy += response.energy * JxW;
        for (unsigned int i = 0; i < dofs_per_cell; ++i)
          cell_residual(i) += (response.P[component[i]] * grad[i]) * JxW;
        if (want_tangent)
          for (unsigned int j = 0; j < dofs_per_cell; ++j)
            {
              // A : grad N_j, contracted over the last two indices.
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
                        MaterialModel::EnergyPart::distortional,
                        cell->material_id());
            fe_center.reinit(cell);
            integrate(fe_center,
                      0,
                      fa_center[index],
                      MaterialModel::EnergyPart::volumetric,
                      cell->material_id());
            cell->get_dof_indices(dofs);
            if (want_tangent)
              constraints.distribute_local_to_global(
                cell_matrix, cell_residual, dofs, tangent, residual);
            else
              constraints.distribute_local_to_global(cell_residual,
                                                     dofs,
                                                     residual);
          }
      residual.compress(VectorOperation::add);
      if (want_tangent)
        tangent.compress(VectorOperation::add);

      // Inertia and body force: r += c M (u - u_pred) - f; the potential
      // whose gradient r is gets the matching terms (line-search merit).
      // Scale of the terms that make up the residual: it cannot be resolved
      // below round-off of the largest of them.
      residual_scale = std::max(residual.l2_norm(), body_force.l2_norm());
      residual.add(-1., body_force);
      energy =
        Utilities::MPI::sum(energy, mpi_communicator) - (body_force * u_owned);
      if (inertia_coefficient != 0)
        {
          TrilinosWrappers::MPI::Vector tmp(u_owned), prod(u_owned);
          tmp -= u_predicted;
          mass.vmult(prod, tmp);
          residual.add(inertia_coefficient, prod);
          residual_scale =
            std::max(residual_scale, inertia_coefficient * prod.l2_norm());
          energy += 0.5 * inertia_coefficient * (tmp * prod);
          if (want_tangent)
            tangent.add(inertia_coefficient, mass);
        }
      potential = energy;
      assembly_time += timer.wall_time();
      return Utilities::MPI::min(valid ? 1 : 0, mpi_communicator) == 1;
    }

    template <int dim>
    double
    SolidBody<dim>::residual_norm(const TrilinosWrappers::MPI::Vector &r) const
    {
      return r.l2_norm();
    }

    template <int dim>
    void
    SolidBody<dim>::solve_linear(TrilinosWrappers::MPI::Vector       &du,
                                 const TrilinosWrappers::MPI::Vector &rhs)
    {
      Timer timer;
      if (linear_solver == "direct" && use_umfpack)
        {
          // One rank: UMFPACK on a copy is several times faster than Amesos
          // (KLU or MUMPS) for these FE matrices, most of all in 3D.
          serial_matrix.copy_from(tangent);
          SparseDirectUMFPACK umfpack;
          umfpack.factorize(serial_matrix);
          Vector<double> b(rhs.size());
          for (const auto i : locally_owned)
            b[i] = rhs[i];
          umfpack.solve(b);
          for (const auto i : locally_owned)
            du[i] = b[i];
          du.compress(VectorOperation::insert);
        }
      else if (linear_solver == "direct")
        {
          SolverControl                  control(1, 0);
          TrilinosWrappers::SolverDirect solver(
            control,
            TrilinosWrappers::SolverDirect::AdditionalData(false,
                                                           "Amesos_Mumps"));
          solver.solve(tangent, du, rhs);
        }
      else
        {
          TrilinosWrappers::PreconditionAMG                 amg;
          TrilinosWrappers::PreconditionAMG::AdditionalData data;
          data.elliptic              = true;
          data.higher_order_elements = false;
          data.smoother_sweeps       = 2;
          data.aggregation_threshold = 0.02;
          std::vector<std::vector<bool>> modes;
          DoFTools::extract_constant_modes(dof_handler, ComponentMask(), modes);
          data.constant_modes = modes;
          amg.initialize(tangent, data);
          SolverControl control(10000, 1e-12 * rhs.l2_norm() + 1e-300);
          SolverCG<TrilinosWrappers::MPI::Vector> cg(control);
          cg.solve(tangent, du, rhs, amg);
        }
      constraints.distribute(du);
      linear_solver_time += timer.wall_time();
    }

    namespace
    {
      std::string
      sci(const double x)
      {
        std::ostringstream s;
        s << std::setprecision(3) << std::scientific << x;
        return s.str();
      }
    } // namespace

    template <int dim>
    void
    SolidBody<dim>::newton_solve(const unsigned int step, const double t)
    {
      auto fail = [&](const std::string &what) {
        throw NumericalError(
          step,
          t,
          what +
            ". Reduce 'Time step', ramp the actuation more gently, or raise "
            "'Solid/Solver/Newton maximum iterations'; for very stiff or "
            "strongly contracted bodies refine the solid mesh.");
      };

      TrilinosWrappers::MPI::Vector trial(locally_owned, mpi_communicator);
      TrilinosWrappers::MPI::Vector trial_residual(locally_owned,
                                                   mpi_communicator);
      double                        first_norm = -1;
      // Positions converged to round-off also end the iteration: a residual
      // of stiff bodies cannot fall below ~1e-16 of its stress scale.
      const double position_tolerance = 1e-12 * body_diameter;
      double       last_update        = std::numeric_limits<double>::max();
      for (newton_iterations = 0;; ++newton_iterations)
        {
          const bool valid = assemble(u, true, residual_vector);
          if (!valid)
            fail("the current iterate inverts an element (det F <= 0)");
          const double norm = residual_norm(residual_vector);
          if (!std::isfinite(norm))
            fail("the residual norm is " + sci(norm));
          if (first_norm < 0)
            first_norm = norm;
          if (norm <= newton_abs_tol || norm <= newton_rel_tol * first_norm ||
              norm <= 1e-13 * residual_scale ||
              last_update <= position_tolerance)
            break;
          if (newton_iterations >= newton_max_iterations)
            fail("Newton did not converge in " +
                 std::to_string(newton_max_iterations) +
                 " iterations (residual " + sci(norm) + ", first residual " +
                 sci(first_norm) + ", last update " + sci(last_update) + ")");

          residual_vector *= -1.;
          newton_update = 0;
          solve_linear(newton_update, residual_vector);
          ++total_newton_iterations;

          // Line search on the potential (the problem is conservative: elastic
          // energy, inertia and loads); a step that lowers the residual norm
          // is taken at once. Requiring the residual norm to decrease would
          // stall bending problems, whose first Newton step raises it.
          const double potential0 = potential;
          const double slope =
            -(residual_vector * newton_update); // dPi/dalpha < 0
          double alpha = 1;
          for (unsigned int ls = 0;; ++ls)
            {
              trial = u;
              trial.add(alpha, newton_update);
              if (!line_search)
                {
                  u = trial;
                  break;
                }
              const bool   ok = assemble(trial, false, trial_residual);
              const double trial_norm =
                ok ? residual_norm(trial_residual) :
                     std::numeric_limits<double>::infinity();
              const double tolerance =
                1e-12 * (std::abs(potential0) + std::abs(slope));
              if (ok &&
                  (trial_norm < norm ||
                   potential <= potential0 + 1e-4 * alpha * slope + tolerance))
                {
                  u = trial;
                  break;
                }
              if (ls == 12)
                fail(
                  "the line search found no decrease of the potential energy "
                  "(residual " +
                  sci(norm) + ")");
              alpha *= 0.5;
            }
          last_update = alpha * newton_update.linfty_norm();
        }
    }

    template <int dim>
    void
    SolidBody<dim>::advance(const unsigned int step,
                            const double       t_new,
                            const double       dt)
    {
      substeps_last_step = 0;
      outer_t0           = t_new - dt;
      outer_t1           = t_new;
      blend_actuation    = false;
      advance_with_halving(step, t_new, dt, 0);
      blend_actuation = false;
    }

    template <int dim>
    void
    SolidBody<dim>::advance_with_halving(const unsigned int step,
                                         const double       t_new,
                                         const double       dt,
                                         const unsigned int depth)
    {
      // A failed step is retried as two half steps (recursively), so a sudden
      // actuation or a stiff transient costs more work instead of a stop.
      const TrilinosWrappers::MPI::Vector saved_u(u_old), saved_v(velocity),
        saved_a(acceleration);
      const bool saved_first = first_step;
      try
        {
          advance_single(step, t_new, dt);
          ++substeps_last_step;
        }
      catch (const NumericalError &e)
        {
          if (depth >= max_step_halvings)
            {
              if (max_step_halvings == 0)
                throw;
              throw NumericalError(step,
                                   t_new,
                                   std::string("even after ") +
                                     std::to_string(max_step_halvings) +
                                     " halvings of the time step (to " +
                                     sci(dt) + "): " + e.description());
            }
          if (!blend_actuation)
            {
              // Sub-steps follow the actuation linearly from its value at the
              // start of the step to its value at the end: a step-like
              // actuation (the paper's Eq. 18) is then applied gradually.
              update_active_strain(outer_t0);
              fa_gauss_t0  = fa_gauss;
              fa_center_t0 = fa_center;
              update_active_strain(outer_t1);
              fa_gauss_t1     = fa_gauss;
              fa_center_t1    = fa_center;
              blend_actuation = true;
            }
          u_old        = saved_u;
          u            = saved_u;
          velocity     = saved_v;
          acceleration = saved_a;
          first_step   = saved_first;
          advance_with_halving(step, t_new - 0.5 * dt, 0.5 * dt, depth + 1);
          advance_with_halving(step, t_new, 0.5 * dt, depth + 1);
        }
    }

    template <int dim>
    void
    SolidBody<dim>::advance_single(const unsigned int step,
                                   const double       t_new,
                                   const double       dt)
    {
      current_dt = dt;
      update_active_strain(t_new);
      switch (integrator)
        {
          case TimeIntegrator::quasi_static:
            inertia_coefficient = 0;
            u_predicted         = u_old;
            break;
          case TimeIntegrator::implicit:
            // u_pred = u^n + dt v^n, v^n = (u^n - u^(n-1))/dt_(n-1): the
            // paper's 2 u^n - u^(n-1) for a constant step, and valid for half
            // steps.
            inertia_coefficient = 1. / (dt * dt);
            u_predicted         = u_old;
            u_predicted.add(dt, velocity);
            break;
          case TimeIntegrator::newmark:
            if (first_step)
              {
                // Initial acceleration from M a0 = f - f_int(u0).
                inertia_coefficient = 0;
                update_active_strain(t_new - dt);
                assemble(u_old, false, residual_vector);
                residual_vector *= -1.;
                SolverControl                  control(1, 0);
                TrilinosWrappers::SolverDirect solver(control);
                solver.solve(mass, acceleration, residual_vector);
                constraints.distribute(acceleration);
                update_active_strain(t_new);
              }
            inertia_coefficient = 4. / (dt * dt);
            u_predicted         = u_old;
            u_predicted.add(dt, velocity, 0.25 * dt * dt, acceleration);
            break;
        }
      u = (integrator == TimeIntegrator::quasi_static) ? u_old : u_predicted;
      if (prescribed_displacement)
        {
          prescribed_displacement->set_time(t_new);
          std::map<types::global_dof_index, double> values;
          for (const auto id : prescribed_ids)
            VectorTools::interpolate_boundary_values(
              mapping, dof_handler, id, *prescribed_displacement, values);
          for (const auto &[dof, value] : values)
            if (locally_owned.is_element(dof))
              u[dof] = value;
          u.compress(VectorOperation::insert);
        }
      newton_solve(step, t_new);

      switch (integrator)
        {
          case TimeIntegrator::quasi_static:
            velocity = u;
            velocity -= u_old;
            velocity /= dt;
            break;
          case TimeIntegrator::implicit:
            velocity = u;
            velocity -= u_old;
            velocity /= dt;
            break;
            case TimeIntegrator::newmark: {
              TrilinosWrappers::MPI::Vector a_new(u);
              a_new -= u_predicted;
              a_new *= 4. / (dt * dt);
              velocity.add(0.5 * dt, acceleration, 0.5 * dt, a_new);
              acceleration = a_new;
              break;
            }
        }
      u_older    = u_old;
      u_old      = u;
      first_step = false;
    }

    template <int dim>
    Tensor<2, dim>
    SolidBody<dim>::first_piola_stress(
      const Tensor<2, dim>                    &F,
      const Actuation::ActiveStrainValue<dim> &fa,
      const types::material_id                 id) const
    {
      // Both parts at the same point: for output and diagnostics, not for
      // the (selectively integrated) residual.
      MaterialModel::Response<dim> distortional, volumetric;
      material->evaluate(F,
                         fa.Fa_inverse,
                         fa.det_Fa,
                         id,
                         MaterialModel::EnergyPart::distortional,
                         false,
                         distortional);
      material->evaluate(F,
                         fa.Fa_inverse,
                         fa.det_Fa,
                         id,
                         MaterialModel::EnergyPart::volumetric,
                         false,
                         volumetric);
      return distortional.P + volumetric.P;
    }

    template <int dim>
    Diagnostics
    SolidBody<dim>::compute_diagnostics(const double t,
                                        const bool   with_stress) const
    {
      (void)t;
      TrilinosWrappers::MPI::Vector u_g(locally_owned,
                                        locally_relevant,
                                        mpi_communicator);
      TrilinosWrappers::MPI::Vector v_g(locally_owned,
                                        locally_relevant,
                                        mpi_communicator);
      u_g = u;
      v_g = velocity;
      const QGauss<dim>                quadrature(2);
      FEValues<dim>                    fe_values(mapping,
                              fe,
                              quadrature,
                              update_values | update_gradients |
                                update_JxW_values | update_quadrature_points);
      const FEValuesExtractors::Vector disp(0);
      std::vector<Tensor<2, dim>>      grads(quadrature.size());
      std::vector<Tensor<1, dim>> uq(quadrature.size()), vq(quadrature.size());
      const unsigned int          n_q = quadrature.size();
      Diagnostics                 d;
      std::vector<double>         com(dim, 0.), vcom(dim, 0.);
      double                      min_J = std::numeric_limits<double>::max();
      std::vector<double>         stress_integral(dim * dim, 0.);
      double                      current_volume = 0;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fe_values.reinit(cell);
            fe_values[disp].get_function_gradients(u_g, grads);
            fe_values[disp].get_function_values(u_g, uq);
            fe_values[disp].get_function_values(v_g, vq);
            const unsigned int index = cell->active_cell_index();
            const double       G = material->shear_modulus(cell->material_id());
            for (unsigned int q = 0; q < n_q; ++q)
              {
                const Tensor<2, dim> F =
                  unit_symmetric_tensor<dim>() + grads[q];
                const auto          &fa  = fa_gauss[index * n_q + q];
                const Tensor<2, dim> Fe  = F * fa.Fa_inverse;
                const double         JxW = fe_values.JxW(q);
                min_J                    = std::min(min_J, determinant(F));
                d.max_elastic_strain     = std::max(
                  d.max_elastic_strain,
                  (transpose(Fe) * Fe - unit_symmetric_tensor<dim>()).norm());
                if (with_stress && determinant(F) > 0)
                  {
                    const Tensor<2, dim> P =
                      first_piola_stress(F, fa, cell->material_id());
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
                    material->energy(Fe, cell->material_id()) * fa.det_Fa * JxW;
                else
                  d.elastic_energy = std::numeric_limits<double>::quiet_NaN();
                d.volume += JxW;
                d.mass += density_ratio * JxW;
                d.kinetic_energy +=
                  0.5 * density_ratio * vq[q].norm_square() * JxW;
                const Point<dim> x = fe_values.quadrature_point(q) + uq[q];
                for (unsigned int c = 0; c < dim; ++c)
                  {
                    com[c] += density_ratio * x[c] * JxW;
                    vcom[c] += density_ratio * vq[q][c] * JxW;
                  }
              }
          }
      d.strain_energy = Utilities::MPI::sum(d.strain_energy, mpi_communicator);
      d.elastic_energy =
        Utilities::MPI::sum(d.elastic_energy, mpi_communicator);
      d.kinetic_energy =
        Utilities::MPI::sum(d.kinetic_energy, mpi_communicator);
      d.volume = Utilities::MPI::sum(d.volume, mpi_communicator);
      d.mass   = Utilities::MPI::sum(d.mass, mpi_communicator);
      d.min_J  = Utilities::MPI::min(min_J, mpi_communicator);
      d.max_elastic_strain =
        Utilities::MPI::max(d.max_elastic_strain, mpi_communicator);
      d.max_stress = Utilities::MPI::max(d.max_stress, mpi_communicator);
      if (with_stress)
        {
          Utilities::MPI::sum(stress_integral,
                              mpi_communicator,
                              stress_integral);
          current_volume =
            Utilities::MPI::sum(current_volume, mpi_communicator);
          for (auto &v : stress_integral)
            v /= current_volume;
          d.mean_stress = stress_integral;
        }
      Utilities::MPI::sum(com, mpi_communicator, com);
      Utilities::MPI::sum(vcom, mpi_communicator, vcom);
      const double m = (d.mass > 0 ? d.mass : d.volume);
      for (unsigned int c = 0; c < dim; ++c)
        {
          d.center_of_mass.push_back(com[c] / m);
          d.com_velocity.push_back(vcom[c] / m);
        }
      return d;
    }

    template <int dim>
    std::vector<double>
    SolidBody<dim>::point_displacement(const Point<dim> &X) const
    {
      TrilinosWrappers::MPI::Vector u_g(locally_owned,
                                        locally_relevant,
                                        mpi_communicator);
      u_g = u;
      std::vector<double> value(dim + 1, 0.);
      // The reference point does not move: locate it once.
      const std::array<double, dim> key = [&] {
        std::array<double, dim> k;
        for (unsigned int d = 0; d < dim; ++d)
          k[d] = X[d];
        return k;
      }();
      auto it = point_cache.find(key);
      if (it == point_cache.end())
        {
          std::pair<typename DoFHandler<dim>::active_cell_iterator, Point<dim>>
            found;
          try
            {
              const auto f =
                GridTools::find_active_cell_around_point(mapping,
                                                         dof_handler,
                                                         X);
              if (f.first.state() == IteratorState::valid &&
                  f.first->is_locally_owned())
                found = {f.first,
                         GeometryInfo<dim>::project_to_unit_cell(f.second)};
            }
          catch (...)
            {
              // Not on this rank's part of the mesh.
            }
          it = point_cache.emplace(key, found).first;
        }
      if (it->second.first.state() == IteratorState::valid)
        {
          const Quadrature<dim> q(it->second.second);
          FEValues<dim>         fev(mapping, fe, q, update_values);
          fev.reinit(it->second.first);
          std::vector<Vector<double>> vals(1, Vector<double>(dim));
          fev.get_function_values(u_g, vals);
          for (unsigned int c = 0; c < dim; ++c)
            value[c] = vals[0][c];
          value[dim] = 1;
        }
      Utilities::MPI::sum(value, mpi_communicator, value);
      if (value[dim] < 0.5)
        throw InputError("Postprocess/point values/Points",
                         "the point (" + short_string(X[0]) + ", " +
                           short_string(X[1]) +
                           (dim == 3 ? ", " + short_string(X[2]) : "") +
                           ") is not inside the solid's reference mesh");
      // A point on a face shared by cells of two ranks is counted twice.
      for (unsigned int c = 0; c < dim; ++c)
        value[c] /= value[dim];
      value.resize(dim);
      return value;
    }

    template <int dim>
    void
    SolidBody<dim>::write_output(const std::string &directory,
                                 const unsigned int output_index,
                                 const double       time) const
    {
      TrilinosWrappers::MPI::Vector u_g(locally_owned,
                                        locally_relevant,
                                        mpi_communicator);
      u_g = u;
      Vector<float> energy_density(triangulation.n_active_cells()),
        stretch(triangulation.n_active_cells()),
        stress_invariant(triangulation.n_active_cells()),
        material_ids(triangulation.n_active_cells()),
        subdomain(triangulation.n_active_cells());
      const QGauss<dim> center(1);
      FEValues<dim>     fe_center(mapping, fe, center, update_gradients);
      const FEValuesExtractors::Vector disp(0);
      std::vector<Tensor<2, dim>>      grads(1);
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fe_center.reinit(cell);
            fe_center[disp].get_function_gradients(u_g, grads);
            const unsigned int   i  = cell->active_cell_index();
            const auto          &fa = fa_center[i];
            const Tensor<2, dim> F  = unit_symmetric_tensor<dim>() + grads[0];
            const Tensor<2, dim> Fe = F * fa.Fa_inverse;
            const double G    = material->shear_modulus(cell->material_id());
            energy_density[i] = 0.5 * G * (scalar_product(Fe, Fe) - dim);
            stretch[i]        = fa.stretch;
            if (determinant(F) > 0)
              {
                const Tensor<2, dim> P =
                  first_piola_stress(F, fa, cell->material_id());
                // First invariant of the Cauchy stress, sigma = P F^T / J.
                stress_invariant[i] = trace(P * transpose(F)) / determinant(F);
              }
            material_ids[i] = cell->material_id();
            subdomain[i]    = triangulation.locally_owned_subdomain();
          }

      DataOut<dim> data_out;
      data_out.attach_dof_handler(dof_handler);
      std::vector<DataComponentInterpretation::DataComponentInterpretation>
        interpretation(
          dim, DataComponentInterpretation::component_is_part_of_vector);
      data_out.add_data_vector(u_g,
                               std::vector<std::string>(dim, "displacement"),
                               DataOut<dim>::type_dof_data,
                               interpretation);
      data_out.add_data_vector(energy_density, "strain_energy_density");
      data_out.add_data_vector(stretch, "active_stretch");
      data_out.add_data_vector(stress_invariant, "stress_trace");
      data_out.add_data_vector(material_ids, "material_id");
      data_out.add_data_vector(subdomain, "subdomain");
      // Written in the current configuration: open directly in ParaView.
      MappingQEulerian<dim, TrilinosWrappers::MPI::Vector> deformed(1,
                                                                    dof_handler,
                                                                    u_g);
      data_out.build_patches(deformed, 1);
      DataOutBase::VtkFlags flags;
      flags.time = time;
      data_out.set_flags(flags);
      data_out.write_vtu_with_pvtu_record(
        directory + "/", "solid", output_index, mpi_communicator, 5, 0);
    }

    template class SolidBody<2>;
    template class SolidBody<3>;
  } // namespace Solid
} // namespace fdas
