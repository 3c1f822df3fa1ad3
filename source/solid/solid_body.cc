#include <deal.II/base/function_parser.h>
#include <deal.II/base/multithread_info.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>
#include <deal.II/base/utilities.h>
#include <deal.II/base/work_stream.h>

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q_eulerian.h>
#include <deal.II/grid/filtered_iterator.h>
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
#include <fdas/core/memory_estimate.h>
#include <fdas/core/parsed_function.h>
#include <fdas/solid/matrix_values.h>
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
    SolidBody<dim>::declare_parameters(ParameterHandler  &prm,
                                       const std::string &section)
    {
      prm.enter_subsection(section);
      {
        prm.declare_entry(
          "Time integrator",
          "implicit",
          Patterns::Selection(TimeIntegrator::pattern()),
          "quasi-static: equilibrium at each time (no inertia); implicit: the "
          "seed paper's scheme (backward difference of the inertia, first "
          "order, numerically damped; the only one of a solid in the fluid, "
          "whose coupled step is this scheme); newmark: average "
          "acceleration (second order, energy conserving, for undamped "
          "dynamics).");
        prm.declare_entry("Density ratio",
                          "1",
                          Patterns::Double(0),
                          "rho_r = rho_s / rho_f (or the solid density in "
                          "solid-only scenes).");
        prm.declare_entry(
          "Maximum energy",
          "1e30",
          Patterns::Double(0),
          "Stop with a diagnosis if the elastic or kinetic energy is not "
          "finite or exceeds this value (a diverging run); checked at every "
          "statistics step, whichever postprocessors run.");
        prm.declare_entry("Clamped boundary ids",
                          "",
                          Patterns::List(Patterns::Integer(0, 255), 0),
                          "Boundary ids whose displacement is held at zero "
                          "(see the geometry's boundary ids).");
        prm.declare_entry(
          "Clamped region",
          "",
          Patterns::Anything(),
          "If not empty: an expression in x, y, z (reference coordinates); "
          "every vertex where it is positive is held at zero displacement, "
          "e.g. '(x-2)^2 + (y-2)^2 < 0.25^2' for the part of a bar inside a "
          "cylinder it is clamped to. It must hold at least one vertex.");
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
          "Initial displacement",
          "0; 0; 0",
          Patterns::Anything(),
          "Displacement u(X, 0): dim expressions in x, y, z (reference "
          "coordinates) separated by ';' (the first dim are used), e.g. a "
          "pre-deformed body that is released. Held (clamped) vertices keep "
          "zero.");
        prm.declare_entry(
          "Initial velocity",
          "0; 0; 0",
          Patterns::Anything(),
          "Velocity v(X, 0): dim expressions in x, y, z separated by ';' "
          "(e.g. a body carried by a stream from the start).");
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
        NewtonSolver::declare_parameters(prm);
        prm.declare_entry(
          "Maximum step halvings",
          "4",
          Patterns::Integer(0, 20),
          "A time step whose Newton iteration fails is retried as "
          "two half steps, recursively up to this depth (0: stop at "
          "the first failure). The statistics column 'substeps' "
          "shows where this happened. Solid-only scenes: a coupled step "
          "is taken in one piece.");
        LinearSolver::declare_parameters(prm);
        prm.declare_entry(
          "Assembly threads",
          "1",
          Patterns::Integer(1, 256),
          "Threads per MPI rank for the assembly of the residual and the "
          "tangent (deal.II's WorkStream). The cells' contributions are "
          "added in one order, so the results are the same for every "
          "count. Follower pressures ('Loads') are assembled on one "
          "thread.");
        prm.leave_subsection();

        Loads<dim>::declare_parameters(prm);
      }
      prm.leave_subsection();
    }

    template <int dim>
    void
    SolidBody<dim>::parse_parameters(ParameterHandler  &prm,
                                     const std::string &section)
    {
      prm.enter_subsection(section);
      {
        scheme     = TimeIntegrator::scheme_of(prm.get("Time integrator"));
        rho_r      = prm.get_double("Density ratio");
        max_energy = prm.get_double("Maximum energy");
        if (scheme != TimeIntegrator::Scheme::quasi_static && !(rho_r > 0))
          throw InputError(
            "Solid/Density ratio",
            "must be positive for a dynamic time integrator; "
            "use 'Time integrator = quasi-static' for a massless "
            "solid");
        for (const int id : Utilities::string_to_int(
               Utilities::split_string_list(prm.get("Clamped boundary ids"))))
          clamped_ids.insert(static_cast<types::boundary_id>(id));
        pin_rigid_modes = prm.get_bool("Pin rigid body modes");
        for (const auto &[name, target] :
             {std::make_pair("Initial displacement", &initial_displacement),
              std::make_pair("Initial velocity", &initial_velocity)})
          {
            auto expressions = Utilities::split_string_list(prm.get(name), ';');
            if (expressions.size() < dim)
              throw InputError(std::string("Solid/") + name,
                               "needs " + std::to_string(dim) +
                                 " expressions separated by ';'");
            expressions.resize(dim);
            bool nonzero = false;
            for (const auto &x : expressions)
              nonzero = nonzero || (x != "0" && x != "0.0" && x != "0.");
            if (!nonzero)
              continue;
            std::string joined;
            for (const auto &x : expressions)
              joined += (joined.empty() ? "" : "; ") + x;
            *target = parse_function<dim>(
              std::string("Solid/") + name,
              joined,
              dim,
              FunctionParser<dim>::default_variable_names());
          }
        clamped_region_text = prm.get("Clamped region");
        if (!clamped_region_text.empty())
          {
            clamped_region = parse_function<dim>(
              "Solid/Clamped region",
              clamped_region_text,
              1,
              FunctionParser<dim>::default_variable_names());
          }
        if (!prm.get("Material id function").empty())
          {
            material_id_function = parse_function<dim>(
              "Solid/Material id function",
              prm.get("Material id function"),
              1,
              FunctionParser<dim>::default_variable_names());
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
            std::string joined;
            for (const auto &x : expressions)
              joined += (joined.empty() ? "" : "; ") + x;
            prescribed_displacement = parse_function<dim>(
              "Solid/Prescribed displacement",
              joined,
              dim,
              FunctionParser<dim>::default_variable_names() + ",t",
              {{"pi", M_PI}},
              true);
            if (pin_rigid_modes)
              throw InputError(
                "Solid/Pin rigid body modes",
                "the body is already held by 'Prescribed boundary "
                "ids'; set one of the two");
          }
        if (pin_rigid_modes && (!clamped_ids.empty() || clamped_region))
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
        newton.parse_parameters(prm);
        linear.parse_parameters(prm);
        max_step_halvings = prm.get_integer("Maximum step halvings");
        assembly_threads  = prm.get_integer("Assembly threads");
        // deal.II's task scheduler runs WorkStream; MPI_InitFinalize
        // limited it to one thread.
        if (assembly_threads > MultithreadInfo::n_threads())
          MultithreadInfo::set_thread_limit(assembly_threads);
        prm.leave_subsection();

        loads.parse_parameters(prm, section);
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
    SolidBody<dim>::description() const
    {
      return "geometry '" + geometry_name + "', material '" + material_name +
             "', " + (active_strain.is_active() ? "active" : "passive") +
             ", time integrator '" + TimeIntegrator::name_of(scheme) +
             "', tangent update '" + newton.tangent_policy() + "'";
    }

    template <int dim>
    double
    SolidBody<dim>::estimated_memory(const std::size_t n) const
    {
      return estimated_memory(n, linear.method());
    }


    template <int dim>
    double
    SolidBody<dim>::estimated_memory(const std::size_t  n,
                                     const std::string &method) const
    {
      // Peak resident memory above fdas' own of one implicit step of a box
      // (benchmarks/memory_estimate.py), per cell of the whole mesh and per
      // cell this rank owns; 'direct' is CHOLMOD on one rank and MUMPS on
      // several.
      const unsigned int ranks =
        Utilities::MPI::n_mpi_processes(mpi_communicator);
      const bool   direct = (method == "direct" || method == "lagged-direct");
      const double whole  = (dim == 2 ? 1.6e3 : 4.8e3);
      double       owned  = 0;
      if (dim == 2)
        owned = direct ? (ranks == 1 ? 5.2e3 : 6.2e3) : 3.3e3;
      else
        {
          owned = direct ? (ranks == 1 ? 36e3 : 54e3) : 15e3;
          // A 3D factor grows like n^(4/3) (nested dissection); plates grew
          // slower up to 1e5 cells, where this starts.
          if (direct)
            owned *= std::max(1.0, std::cbrt(double(n) / 1e5));
        }
      // 'lagged-direct' keeps the values of the factorized tangent (about
      // 2 (2D) / 3 (3D) x 3^dim x 8 bytes per vertex, about one vertex per
      // cell).
      if (method == "lagged-direct")
        owned += (dim == 2 ? 0.3e3 : 2e3);
      return whole * double(n) + owned * double(n) / ranks;
    }


    template <int dim>
    std::size_t
    SolidBody<dim>::expected_n_cells() const
    {
      // (The global count of an empty p4est triangulation is not set.)
      return triangulation.n_levels() > 0 ?
               std::size_t(triangulation.n_global_active_cells()) :
               geometry->predicted_n_cells();
    }


    template <int dim>
    MemoryBudget::Item
    SolidBody<dim>::memory_item(const std::string &section) const
    {
      const std::size_t n          = expected_n_cells();
      const std::string parameters = geometry->resolution_parameters();
      std::string       remedy     = "use fewer cells";
      if (linear.is_direct() && n > 0)
        {
          remedy += ", 'Linear solver = cg-amg' in " + section +
                    "/Solver (about " +
                    memory_string(estimated_memory(n, "cg-amg")) +
                    " per rank for this mesh)";
        }
      remedy += ", or more MPI ranks on more machines";
      return {"solid '" + name() + "'",
              section + "/Geometry/" + geometry_name,
              "the mesh of " + std::to_string(n) + " cells" +
                (parameters.empty() ? std::string() : " (" + parameters + ")"),
              remedy,
              n > 0 ? estimated_memory(n) : 0.};
    }


    template <int dim>
    void
    SolidBody<dim>::setup()
    {
      // A mesh too large for the machine stops here, before it is built (or,
      // for a mesh file, right after reading it).
      const bool predicted = geometry->predicted_n_cells() > 0;
      if (predicted)
        {
          MemoryBudget budget;
          budget.add(memory_item());
          budget.check(mpi_communicator);
        }
      {
        Triangulation<dim> coarse;
        geometry->create_coarse_mesh(coarse);
        if (!predicted)
          {
            MemoryBudget       budget;
            MemoryBudget::Item item = memory_item();
            item.what               = "the mesh of " +
                        std::to_string(coarse.n_active_cells()) + " cells";
            item.bytes = estimated_memory(coarse.n_active_cells());
            budget.add(item);
            budget.check(mpi_communicator);
          }
        // Material ids come only from the scene: the mesh file's, or the
        // expression, never from how a generator colorizes.
        if (!geometry->has_material_ids())
          for (const auto &cell : coarse.active_cell_iterators())
            cell->set_material_id(0);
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
      {
        std::string available;
        for (const auto m : mesh_ids)
          available += (available.empty() ? "" : ", ") + std::to_string(m);
        loads.check_boundary_ids(mesh_ids, available);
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
      mass.reinit(locally_owned, locally_owned, dsp, mpi_communicator);
      {
        std::vector<std::vector<bool>> modes;
        DoFTools::extract_constant_modes(dof_handler, ComponentMask(), modes);
        linear.initialize(modes, mpi_communicator);
      }

      for (auto *v : {&u,
                      &gravity_load,
                      &lumped_mass,
                      &reference_coordinates,
                      &terms.predictor,
                      &terms.load})
        v->reinit(locally_owned, mpi_communicator);
      integrator.initialize(scheme, locally_owned, mpi_communicator);

      if (initial_displacement || initial_velocity)
        {
          // Sampled at the vertices (Q1 interpolation); held dofs stay zero.
          VectorType u0(locally_owned, mpi_communicator),
            v0(locally_owned, mpi_communicator);
          if (initial_displacement)
            VectorTools::interpolate(mapping,
                                     dof_handler,
                                     *initial_displacement,
                                     u0);
          if (initial_velocity)
            VectorTools::interpolate(mapping,
                                     dof_handler,
                                     *initial_velocity,
                                     v0);
          constraints.set_zero(u0);
          constraints.set_zero(v0);
          integrator.set_initial_state(u0, v0);
          u = u0;
        }
      fa_gauss.resize(triangulation.n_active_cells() * n_gauss_points);
      fa_center.resize(triangulation.n_active_cells());
      assemble_mass_and_weight();
      setup_vertices();
      update_active_strain(0.);
      const auto box = GridTools::compute_bounding_box(triangulation);
      body_diameter  = box.get_boundary_points().first.distance(
        box.get_boundary_points().second);
      reference_volume = GridTools::volume(triangulation, mapping);
      double edge      = 0;
      for (const auto &cell : triangulation.active_cell_iterators())
        if (cell->is_locally_owned())
          for (const unsigned int l : cell->line_indices())
            edge = std::max(edge, cell->line(l)->diameter());
      longest_edge = Utilities::MPI::max(edge, mpi_communicator);
    }


    template <int dim>
    void
    SolidBody<dim>::setup_vertices()
    {
      // The vertices this rank owns (each is a vertex of some locally owned
      // cell), their reference positions, and X at every dof (centre of
      // mass).
      vertex_dofs.clear();
      vertex_reference.clear();
      std::vector<bool> seen(dof_handler.n_dofs(), false);
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          for (const unsigned int v : cell->vertex_indices())
            {
              std::array<types::global_dof_index, dim> dofs;
              for (unsigned int c = 0; c < dim; ++c)
                dofs[c] = cell->vertex_dof_index(v, c);
              if (!locally_owned.is_element(dofs[0]) || seen[dofs[0]])
                continue;
              seen[dofs[0]] = true;
              vertex_dofs.push_back(dofs);
              vertex_reference.push_back(cell->vertex(v));
              for (unsigned int c = 0; c < dim; ++c)
                reference_coordinates[dofs[c]] = cell->vertex(v)[c];
            }
      reference_coordinates.compress(VectorOperation::insert);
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
      if (clamped_region)
        {
          // Every vertex where the expression is positive (the ranks that
          // see a vertex all decide alike).
          unsigned int n_held = 0;
          for (const auto &cell : dof_handler.active_cell_iterators())
            if (!cell->is_artificial())
              for (const auto v : cell->vertex_indices())
                if (clamped_region->value(cell->vertex(v)) > 0)
                  for (unsigned int c = 0; c < dim; ++c)
                    {
                      const auto dof = cell->vertex_dof_index(v, c);
                      if (!constraints.is_constrained(dof))
                        {
                          constraints.add_line(dof);
                          if (locally_owned.is_element(dof))
                            ++n_held;
                        }
                    }
          if (Utilities::MPI::sum(n_held, mpi_communicator) == 0)
            throw InputError("Solid/Clamped region",
                             "'" + clamped_region_text +
                               "' is positive at no vertex of the solid's "
                               "mesh: it holds nothing. Check the expression "
                               "against the geometry's coordinates.");
        }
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
    SolidBody<dim>::assemble_mass_and_weight()
    {
      // Unit density: the time integrator's inertia uses rho_r M1; likewise
      // the weight. The lumped mass (trapezoidal rule, the weights of the
      // multiplier's markers) serves the coupled step and the centre of mass.
      mass         = 0;
      gravity_load = 0;
      lumped_mass  = 0;
      const QGauss<dim>      quadrature(2);
      FEValues<dim>          fe_values(mapping,
                              fe,
                              quadrature,
                              update_values | update_JxW_values);
      const QTrapezoid<dim>  trapezoid;
      FEValues<dim>          fe_trapezoid(mapping,
                                 fe,
                                 trapezoid,
                                 update_values | update_JxW_values);
      const unsigned int     dofs_per_cell = fe.n_dofs_per_cell();
      FullMatrix<double>     cell_mass(dofs_per_cell, dofs_per_cell);
      dealii::Vector<double> cell_force(dofs_per_cell),
        cell_lumped(dofs_per_cell);
      std::vector<types::global_dof_index> dofs(dofs_per_cell);
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fe_values.reinit(cell);
            cell_mass   = 0;
            cell_force  = 0;
            cell_lumped = 0;
            for (const unsigned int q : fe_values.quadrature_point_indices())
              for (unsigned int i = 0; i < dofs_per_cell; ++i)
                {
                  const unsigned int ci = fe.system_to_component_index(i).first;
                  const double       Ni = fe_values.shape_value(i, q);
                  cell_force(i) += gravity[ci] * Ni * fe_values.JxW(q);
                  for (unsigned int j = 0; j < dofs_per_cell; ++j)
                    if (fe.system_to_component_index(j).first == ci)
                      cell_mass(i, j) +=
                        Ni * fe_values.shape_value(j, q) * fe_values.JxW(q);
                }
            fe_trapezoid.reinit(cell);
            for (const unsigned int q : fe_trapezoid.quadrature_point_indices())
              for (unsigned int i = 0; i < dofs_per_cell; ++i)
                cell_lumped(i) +=
                  fe_trapezoid.shape_value(i, q) * fe_trapezoid.JxW(q);
            cell->get_dof_indices(dofs);
            constraints.distribute_local_to_global(
              cell_mass, cell_force, dofs, mass, gravity_load);
            // Without constraints: held vertices have mass too.
            lumped_mass.add(dofs, cell_lumped);
          }
      mass.compress(VectorOperation::add);
      gravity_load.compress(VectorOperation::add);
      lumped_mass.compress(VectorOperation::add);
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
      // Reference points and their body coordinates, once.
      if (points_gauss.empty())
        {
          points_gauss.resize(fa_gauss.size());
          points_center.resize(fa_center.size());
          body_gauss.resize(fa_gauss.size());
          body_center.resize(fa_center.size());
          for (const auto &cell : dof_handler.active_cell_iterators())
            if (cell->is_locally_owned())
              {
                fe_values.reinit(cell);
                fe_center.reinit(cell);
                const unsigned int index = cell->active_cell_index();
                for (unsigned int q = 0; q < n_q; ++q)
                  {
                    const auto &X = fe_values.quadrature_point(q);
                    points_gauss[index * n_q + q] = X;
                    body_gauss[index * n_q + q] =
                      active_strain.body_coordinates(X);
                  }
                points_center[index] = fe_center.quadrature_point(0);
                body_center[index] =
                  active_strain.body_coordinates(points_center[index]);
              }
        }
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const unsigned int index = cell->active_cell_index();
            for (unsigned int q = 0; q < n_q; ++q)
              fa_gauss[index * n_q + q] =
                active_strain.value(points_gauss[index * n_q + q],
                                    body_gauss[index * n_q + q],
                                    t);
            fa_center[index] =
              active_strain.value(points_center[index], body_center[index], t);
          }
    }

    template <int dim>
    typename SolidBody<dim>::Evaluation
    SolidBody<dim>::evaluate(const VectorType &u_owned,
                             const bool        want_tangent,
                             VectorType       &residual)
    {
      Timer            timer;
      const VectorType u_ghosted = ghosted(u_owned);
      if (want_tangent)
        tangent = 0;
      residual = 0;

      const unsigned int dofs_per_cell = fe.n_dofs_per_cell();
      const unsigned int n_base        = dofs_per_cell / dim;
      // 2^dim Gauss points and the cell centre.
      const unsigned int        n_q = 1u << dim, n_points = n_q + 1;
      std::vector<unsigned int> component(dofs_per_cell), base(dofs_per_cell);
      for (unsigned int i = 0; i < dofs_per_cell; ++i)
        {
          component[i] = fe.system_to_component_index(i).first;
          base[i]      = fe.system_to_component_index(i).second;
        }
      // The reference configuration does not move: its shape gradients and
      // JxW, once.
      if (reference_JxW.empty())
        {
          const QGauss<dim> quadrature(2);
          const QGauss<dim> center(1);
          FEValues<dim>     fe_values(mapping,
                                  fe,
                                  quadrature,
                                  update_gradients | update_JxW_values);
          FEValues<dim>     fe_center(mapping,
                                  fe,
                                  center,
                                  update_gradients | update_JxW_values);
          const std::size_t n_cells = triangulation.n_active_cells();
          reference_JxW.resize(n_cells * n_points);
          reference_gradients.resize(n_cells * n_points * n_base);
          for (const auto &cell : dof_handler.active_cell_iterators())
            if (cell->is_locally_owned())
              {
                const std::size_t p0 = cell->active_cell_index() * n_points;
                fe_values.reinit(cell);
                fe_center.reinit(cell);
                for (unsigned int q = 0; q < n_points; ++q)
                  {
                    const FEValues<dim> &fev =
                      (q < n_q ? fe_values : fe_center);
                    const unsigned int qq = (q < n_q ? q : 0);
                    reference_JxW[p0 + q] = fev.JxW(qq);
                    for (unsigned int i = 0; i < dofs_per_cell; ++i)
                      if (component[i] == 0)
                        reference_gradients[(p0 + q) * n_base + base[i]] =
                          fev.shape_grad(i, qq);
                  }
              }
        }
      bool   valid  = true;
      double energy = 0;

      // Per thread: the cell's displacements and the material's response.
      struct Scratch
      {
        explicit Scratch(const unsigned int n)
          : local_u(n)
        {}
        Vector<double>               local_u;
        MaterialModel::Response<dim> response;
      };
      // Per cell: what goes into the global tangent and residual.
      struct Copy
      {
        explicit Copy(const unsigned int n)
          : cell_matrix(n, n)
          , cell_residual(n)
          , dofs(n)
        {}
        FullMatrix<double>                   cell_matrix;
        Vector<double>                       cell_residual;
        std::vector<types::global_dof_index> dofs;
        double                               energy = 0;
        bool                                 valid  = true;
      };

      // One point: the distortional part at the Gauss points, the volumetric
      // part at the cell centre.
      auto integrate = [&](Scratch                                 &sc,
                           Copy                                    &cp,
                           const std::size_t                        point,
                           const Actuation::ActiveStrainValue<dim> &fa,
                           const MaterialModel::EnergyPart          part,
                           const types::material_id                 id) {
        const Tensor<1, dim> *grad_base = &reference_gradients[point * n_base];
        Tensor<2, dim>        F         = unit_symmetric_tensor<dim>();
        for (unsigned int j = 0; j < dofs_per_cell; ++j)
          for (unsigned int d = 0; d < dim; ++d)
            F[component[j]][d] += sc.local_u(j) * grad_base[base[j]][d];
        if (!(determinant(F) > 0))
          {
            cp.valid = false;
            return;
          }
        auto &response = sc.response;
        material->evaluate(
          F, fa.Fa_inverse, fa.det_Fa, id, part, want_tangent, response);
        const double JxW = reference_JxW[point];
        cp.energy += response.energy * JxW;
        for (unsigned int i = 0; i < dofs_per_cell; ++i)
          cp.cell_residual(i) +=
            (response.P[component[i]] * grad_base[base[i]]) * JxW;
        if (want_tangent)
          for (unsigned int j = 0; j < dofs_per_cell; ++j)
            {
              const Tensor<1, dim> &grad_j = grad_base[base[j]];
              // A : grad N_j, contracted over the last two indices.
              Tensor<2, dim> AgradNj;
              for (unsigned int a = 0; a < dim; ++a)
                for (unsigned int b = 0; b < dim; ++b)
                  for (unsigned int l = 0; l < dim; ++l)
                    AgradNj[a][b] +=
                      response.A[a][b][component[j]][l] * grad_j[l];
              for (unsigned int i = 0; i < dofs_per_cell; ++i)
                cp.cell_matrix(i, j) +=
                  (AgradNj[component[i]] * grad_base[base[i]]) * JxW;
            }
      };

      auto worker =
        [&](const typename DoFHandler<dim>::active_cell_iterator &cell,
            Scratch                                              &sc,
            Copy                                                 &cp) {
          cp.cell_matrix   = 0;
          cp.cell_residual = 0;
          cp.energy        = 0;
          cp.valid         = true;
          cell->get_dof_values(u_ghosted, sc.local_u);
          const unsigned int index = cell->active_cell_index();
          for (unsigned int q = 0; q < n_q; ++q)
            integrate(sc,
                      cp,
                      index * n_points + q,
                      fa_gauss[index * n_q + q],
                      MaterialModel::EnergyPart::distortional,
                      cell->material_id());
          integrate(sc,
                    cp,
                    index * n_points + n_q,
                    fa_center[index],
                    MaterialModel::EnergyPart::volumetric,
                    cell->material_id());
          loads.add_follower_pressure(cell,
                                      mapping,
                                      sc.local_u,
                                      load_time,
                                      want_tangent,
                                      cp.cell_matrix,
                                      cp.cell_residual);
          cell->get_dof_indices(cp.dofs);
        };
      // In cell order whatever the thread count (WorkStream's copier runs
      // in the order of the cells): the sums, and so the results, do not
      // depend on it.
      auto copier = [&](const Copy &cp) {
        energy += cp.energy;
        valid = valid && cp.valid;
        if (want_tangent)
          constraints.distribute_local_to_global(
            cp.cell_matrix, cp.cell_residual, cp.dofs, tangent, residual);
        else
          constraints.distribute_local_to_global(cp.cell_residual,
                                                 cp.dofs,
                                                 residual);
      };

      using CellFilter =
        FilteredIterator<typename DoFHandler<dim>::active_cell_iterator>;
      const CellFilter begin(IteratorFilters::LocallyOwnedCell(),
                             dof_handler.begin_active()),
        end(IteratorFilters::LocallyOwnedCell(), dof_handler.end());
      Scratch scratch(dofs_per_cell);
      Copy    copy(dofs_per_cell);
      // The follower-pressure faces share one FEFaceValues (Loads): one
      // thread then.
      if (assembly_threads > 1 && !loads.has_follower_pressures())
        WorkStream::run(
          begin, end, worker, copier, scratch, copy, 2 * assembly_threads, 8);
      else
        for (auto cell = begin; cell != end; ++cell)
          {
            worker(cell, scratch, copy);
            copier(copy);
          }
      residual.compress(VectorOperation::add);
      if (want_tangent)
        tangent.compress(VectorOperation::add);

      // Inertia and load: r += c rho_r M1 (u - u_pred) - f_ext; the potential
      // whose gradient r is gets the matching terms (line-search merit).
      // Scale of the terms that make up the residual: it cannot be resolved
      // below round-off of the largest of them.
      Evaluation result;
      result.scale = std::max(residual.l2_norm(), terms.load.l2_norm());
      residual.add(-1., terms.load);
      energy =
        Utilities::MPI::sum(energy, mpi_communicator) - (terms.load * u_owned);
      const double c = terms.inertia_coefficient * rho_r;
      if (c != 0)
        {
          VectorType tmp(u_owned), prod(u_owned);
          tmp -= terms.predictor;
          if (terms.lumped_inertia)
            {
              prod = tmp;
              prod.scale(lumped_mass);
            }
          else
            mass.vmult(prod, tmp);
          residual.add(c, prod);
          result.scale = std::max(result.scale, c * prod.l2_norm());
          energy += 0.5 * c * (tmp * prod);
          if (want_tangent)
            {
              if (terms.lumped_inertia)
                {
                  for (const auto i : locally_owned)
                    tangent.add(i, i, c * lumped_mass[i]);
                  tangent.compress(VectorOperation::add);
                }
              else
                tangent.add(c, mass);
            }
        }
      result.potential = energy;
      result.valid = Utilities::MPI::min(valid ? 1 : 0, mpi_communicator) == 1;
      if (want_tangent)
        linear.set_matrix(tangent);
      assembly_time += timer.wall_time();
      if (want_tangent)
        tangent_assembly_time += timer.wall_time();
      return result;
    }


    template <int dim>
    void
    SolidBody<dim>::save_checkpoint(OutputArchive &ar) const
    {
      const TimeIntegrator::State state = integrator.save();
      save_vector(ar, state.u);
      save_vector(ar, state.v);
      save_vector(ar, state.a);
      save_vector(ar, u);
      ar &state.first_step &newton &linear &outer_t1 &load_time
        &newton_iterations &substeps_last_step;
      if (newton.has_tangent())
        {
          std::vector<double> values = matrix_values(tangent);
          ar                 &values;
        }
      if (linear.method() == "lagged-direct")
        {
          std::vector<double> factored = linear.factored_values();
          ar                 &factored;
        }
    }


    template <int dim>
    void
    SolidBody<dim>::load_checkpoint(InputArchive &ar)
    {
      TimeIntegrator::State state = integrator.save();
      load_vector(ar, state.u);
      load_vector(ar, state.v);
      load_vector(ar, state.a);
      load_vector(ar, u);
      ar &state.first_step &newton &linear &outer_t1 &load_time
        &newton_iterations &substeps_last_step;
      integrator.restore(state);
      update_active_strain(outer_t1);
      if (newton.has_tangent())
        {
          // The sparsity is the scene's: the values go back into it in
          // order.
          std::vector<double> values;
          ar                 &values;
          set_matrix_values(tangent, values, "the solid's tangent");
        }
      // The linear solver's state goes with the tangent (restore() sets it
      // as the next solve of the uninterrupted run finds it).
      std::vector<double> factored;
      if (linear.method() == "lagged-direct")
        ar &factored;
      linear.restore(tangent, factored);
    }


    template <int dim>
    double
    SolidBody<dim>::tangent_error(const VectorType &direction,
                                  const double      epsilon)
    {
      VectorType v(direction);
      constraints.set_zero(v);
      VectorType r0(locally_owned, mpi_communicator), rp(r0), rm(r0), Kv(r0);
      const VectorType u0 = integrator.displacement();
      evaluate(u0, true, r0);
      tangent.vmult(Kv, v);
      VectorType trial(u0);
      trial.add(epsilon, v);
      evaluate(trial, false, rp);
      trial = u0;
      trial.add(-epsilon, v);
      evaluate(trial, false, rm);
      rp -= rm;
      rp /= 2 * epsilon;
      constraints.set_zero(rp);
      constraints.set_zero(Kv);
      rp -= Kv;
      return rp.l2_norm() / Kv.l2_norm();
    }

    template <int dim>
    void
    SolidBody<dim>::solve_linearized(VectorType &du, const VectorType &rhs)
    {
      linear.solve(du, rhs);
      constraints.distribute(du);
    }


    template <int dim>
    typename SolidBody<dim>::VectorType
    SolidBody<dim>::ghosted(const VectorType &v) const
    {
      VectorType g(locally_owned, locally_relevant, mpi_communicator);
      g = v;
      return g;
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
      if (step_hook)
        {
          // A coupled step is taken in one piece: its terms depend on dt.
          advance_single(step, t_new, dt);
          substeps_last_step = 1;
        }
      else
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
      const TimeIntegrator::State saved = integrator.save();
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
              std::ostringstream s;
              s << std::setprecision(3) << std::scientific << dt;
              throw NumericalError(step,
                                   t_new,
                                   std::string("even after ") +
                                     std::to_string(max_step_halvings) +
                                     " halvings of the time step (to " +
                                     s.str() + "): " + e.description());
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
          integrator.restore(saved);
          u = saved.u;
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
      update_active_strain(t_new);
      if (integrator.needs_initial_acceleration())
        {
          // Newmark: M a0 = f - f_int(u0) at the start of the step.
          terms.inertia_coefficient = 0;
          terms.load                = 0;
          if (gravity.norm() > 0)
            terms.load.add(rho_r, gravity_load);
          load_time = t_new - dt;
          if (loads.has_dead_loads())
            loads.add_dead_loads(
              dof_handler, mapping, constraints, load_time, terms.load);
          update_active_strain(t_new - dt);
          VectorType r(locally_owned, mpi_communicator);
          evaluate(integrator.displacement(), false, r);
          r *= -1. / rho_r;
          VectorType                     a0(r);
          SolverControl                  control(1,
                                0,
                                /*log_history=*/false,
                                /*log_result=*/false);
          TrilinosWrappers::SolverDirect solver(control);
          solver.solve(mass, a0, r);
          constraints.distribute(a0);
          integrator.set_initial_acceleration(a0);
          update_active_strain(t_new);
        }
      integrator.predict(dt, terms);
      terms.load = 0;
      if (gravity.norm() > 0)
        terms.load.add(rho_r, gravity_load);
      load_time = t_new;
      if (loads.has_dead_loads())
        loads.add_dead_loads(
          dof_handler, mapping, constraints, load_time, terms.load);
      if (step_hook)
        {
          step_hook->add_step_terms(*this, t_new, dt, terms);
          // Held dofs take no load (their residual rows are the constraints).
          constraints.set_zero(terms.load);
        }
      u = terms.initial_guess.size() > 0 ?
            terms.initial_guess :
            (integrator.scheme() == TimeIntegrator::Scheme::quasi_static ?
               integrator.displacement() :
               terms.predictor);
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
      newton_iterations =
        newton.solve(*this, u, step, t_new, body_diameter, pcout);
      integrator.finish_step(u, dt);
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
    void
    SolidBody<dim>::gauss_point_state(std::vector<Point<dim>>     &x,
                                      std::vector<Tensor<2, dim>> &F,
                                      std::vector<Tensor<1, dim>> *v,
                                      std::vector<double>         *JxW) const
    {
      const VectorType  u_g = ghosted(integrator.displacement());
      const VectorType  v_g = v ? ghosted(integrator.velocity()) : VectorType();
      const QGauss<dim> quadrature(2);
      FEValues<dim>     fe_values(mapping,
                              fe,
                              quadrature,
                              update_values | update_gradients |
                                update_quadrature_points | update_JxW_values);
      const FEValuesExtractors::Vector disp(0);
      std::vector<Tensor<2, dim>>      grads(n_gauss_points);
      std::vector<Tensor<1, dim>>      uq(n_gauss_points), vq(n_gauss_points);
      x.clear();
      F.clear();
      if (v)
        v->clear();
      if (JxW)
        JxW->clear();
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fe_values.reinit(cell);
            fe_values[disp].get_function_values(u_g, uq);
            fe_values[disp].get_function_gradients(u_g, grads);
            if (v)
              fe_values[disp].get_function_values(v_g, vq);
            for (unsigned int q = 0; q < n_gauss_points; ++q)
              {
                x.push_back(fe_values.quadrature_point(q) + uq[q]);
                F.push_back(unit_symmetric_tensor<dim>() + grads[q]);
                if (v)
                  v->push_back(vq[q]);
                if (JxW)
                  JxW->push_back(fe_values.JxW(q));
              }
          }
    }


    template <int dim>
    void
    SolidBody<dim>::add_gauss_point_load(const std::vector<Tensor<1, dim>> &f,
                                         const std::vector<Tensor<2, dim>> &S,
                                         VectorType &load) const
    {
      const QGauss<dim>                    quadrature(2);
      FEValues<dim>                        fe_values(mapping,
                              fe,
                              quadrature,
                              update_values | update_gradients |
                                update_JxW_values);
      const unsigned int                   dofs_per_cell = fe.n_dofs_per_cell();
      dealii::Vector<double>               cell_load(dofs_per_cell);
      std::vector<types::global_dof_index> dofs(dofs_per_cell);
      std::size_t                          k = 0;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fe_values.reinit(cell);
            cell_load = 0;
            for (unsigned int q = 0; q < n_gauss_points; ++q, ++k)
              for (unsigned int i = 0; i < dofs_per_cell; ++i)
                {
                  const unsigned int ci = fe.system_to_component_index(i).first;
                  double             value = 0;
                  if (!f.empty())
                    value += f[k][ci] * fe_values.shape_value(i, q);
                  if (!S.empty())
                    value += S[k][ci] * fe_values.shape_grad(i, q);
                  cell_load(i) += value * fe_values.JxW(q);
                }
            cell->get_dof_indices(dofs);
            constraints.distribute_local_to_global(cell_load, dofs, load);
          }
      load.compress(VectorOperation::add);
    }


    template <int dim>
    void
    SolidBody<dim>::vertex_positions(std::vector<Point<dim>> &x) const
    {
      vertex_positions(integrator.displacement(), x);
    }


    template <int dim>
    void
    SolidBody<dim>::vertex_positions(const VectorType        &displacement,
                                     std::vector<Point<dim>> &x) const
    {
      x = vertex_reference;
      for (std::size_t m = 0; m < x.size(); ++m)
        for (unsigned int c = 0; c < dim; ++c)
          x[m][c] += displacement[vertex_dofs[m][c]];
    }


    template <int dim>
    void
    SolidBody<dim>::vertex_masses(std::vector<double> &m) const
    {
      m.resize(vertex_dofs.size());
      for (std::size_t k = 0; k < m.size(); ++k)
        m[k] = lumped_mass[vertex_dofs[k][0]];
    }


    template <int dim>
    void
    SolidBody<dim>::vertex_velocities(std::vector<Tensor<1, dim>> &v) const
    {
      const VectorType &vel = integrator.velocity();
      v.resize(vertex_dofs.size());
      for (std::size_t m = 0; m < v.size(); ++m)
        for (unsigned int c = 0; c < dim; ++c)
          v[m][c] = vel[vertex_dofs[m][c]];
    }


    template <int dim>
    void
    SolidBody<dim>::vertex_weights(std::vector<double> &w) const
    {
      // det F^n at each vertex of each cell times its reference trapezoidal
      // weight, summed into the vertex's component-0 dof (cells of other
      // ranks contribute through the compress).
      const VectorType                 u_g = ghosted(integrator.displacement());
      const QTrapezoid<dim>            quadrature;
      FEValues<dim>                    fe_values(mapping,
                              fe,
                              quadrature,
                              update_gradients | update_JxW_values |
                                update_quadrature_points);
      const FEValuesExtractors::Vector disp(0);
      std::vector<Tensor<2, dim>>      grads(quadrature.size());
      VectorType                       weights(locally_owned, mpi_communicator);
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fe_values.reinit(cell);
            fe_values[disp].get_function_gradients(u_g, grads);
            for (const unsigned int v : cell->vertex_indices())
              {
                // deal.II numbers the trapezoidal points like the vertices.
                Assert(cell->vertex(v).distance(fe_values.quadrature_point(v)) <
                         1e-10 * cell->diameter(),
                       ExcInternalError());
                weights[cell->vertex_dof_index(v, 0)] +=
                  determinant(unit_symmetric_tensor<dim>() + grads[v]) *
                  fe_values.JxW(v);
              }
          }
      weights.compress(VectorOperation::add);
      w.resize(vertex_dofs.size());
      for (std::size_t m = 0; m < w.size(); ++m)
        w[m] = weights[vertex_dofs[m][0]];
    }


    template <int dim>
    Tensor<1, dim>
    SolidBody<dim>::center_of_mass() const
    {
      // int x dV = int (X + u) dV: the lumped mass M1 1 weights every dof.
      VectorType x(reference_coordinates);
      x += integrator.displacement();
      return component_means(x);
    }


    template <int dim>
    Tensor<1, dim>
    SolidBody<dim>::center_of_mass_velocity() const
    {
      return component_means(integrator.velocity());
    }


    template <int dim>
    Tensor<1, dim>
    SolidBody<dim>::component_means(const VectorType &v) const
    {
      std::vector<double> sums(2 * dim, 0.);
      for (const auto &dofs : vertex_dofs)
        for (unsigned int c = 0; c < dim; ++c)
          {
            sums[c] += lumped_mass[dofs[c]] * v[dofs[c]];
            sums[dim + c] += lumped_mass[dofs[c]];
          }
      Utilities::MPI::sum(sums, mpi_communicator, sums);
      Tensor<1, dim> mean;
      for (unsigned int c = 0; c < dim; ++c)
        mean[c] = sums[c] / sums[dim + c];
      return mean;
    }


    template <int dim>
    std::vector<double>
    SolidBody<dim>::point_displacement(const Point<dim> &X) const
    {
      const VectorType    u_g = ghosted(u);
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
        return {};
      // A point on a face shared by cells of two ranks is counted twice.
      for (unsigned int c = 0; c < dim; ++c)
        value[c] /= value[dim];
      value.resize(dim);
      return value;
    }

    template <int dim>
    void
    SolidBody<dim>::write_output(const std::string &directory,
                                 const std::string &basename,
                                 const unsigned int output_index,
                                 const double       time) const
    {
      const VectorType u_g = ghosted(u);
      Vector<float>    energy_density(triangulation.n_active_cells()),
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
      // zlib's fastest level: deal.II's default (the strongest) took a third
      // of the output time of a cheap coupled run for a few percent of size
      // (doc/output_cost.md).
      flags.compression_level = DataOutBase::VtkFlags::best_speed;
      data_out.set_flags(flags);
      data_out.write_vtu_with_pvtu_record(
        directory + "/", basename, output_index, mpi_communicator, 5, 0);
    }

    template class SolidBody<2>;
    template class SolidBody<3>;
  } // namespace Solid
} // namespace fdas
