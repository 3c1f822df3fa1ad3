#include <deal.II/base/multithread_info.h>
#include <deal.II/base/patterns.h>
#include <deal.II/base/utilities.h>

#include <fdas/core/input_error.h>
#include <fdas/core/memory_estimate.h>
#include <fdas/core/parsed_function.h>
#include <fdas/fluid/index_range.h>
#include <fdas/fluid/navier_stokes_solver.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>
#include <map>
#include <mutex>
#include <sstream>

namespace fdas
{
  namespace Fluid
  {
    namespace
    {
      // Calls f(line, base, l) for every grid line along axis d of the whole
      // stored lattice: base is the storage index of logical l[d] = 0, l holds
      // the logical indices of the other axes.
      template <int dim, typename F>
      inline void
      for_lines(const Lattice<dim> &L, const unsigned int d, F &&f)
      {
        std::array<int, dim> lo, hi;
        for (unsigned int a = 0; a < dim; ++a)
          {
            lo[a] = L.first_index[a] - int(L.n_ghost);
            hi[a] = L.first_index[a] + int(L.n_stored[a]) - int(L.n_ghost);
          }
        lo[d]            = 0;
        hi[d]            = 1;
        std::size_t line = 0;
        for_each_index<dim>(lo, hi, [&](const std::array<int, dim> &l) {
          f(line++, L.index(l), l);
        });
      }

      const char *axis_names = "xyz";

      std::string
      expression_default(const int dim)
      {
        return dim == 2 ? "0; 0" : "0; 0; 0";
      }

      std::string
      variables(const int dim)
      {
        return dim == 2 ? "x,y,t" : "x,y,z,t";
      }

      // Wall and process CPU clocks at construction (the step's part timers).
      struct Stamp
      {
        std::chrono::steady_clock::time_point wall =
          std::chrono::steady_clock::now();
        std::clock_t cpu = std::clock();
      };

      // Adds the time since @p a to @p part.
      template <typename Part>
      inline void
      add_since(const Stamp &a, Part &part)
      {
        const Stamp b;
        part.wall += std::chrono::duration<double>(b.wall - a.wall).count();
        part.cpu += double(b.cpu - a.cpu) / CLOCKS_PER_SEC;
      }

    } // namespace


    template <int dim>
    NavierStokesSolver<dim>::NavierStokesSolver(const MPI_Comm comm)
      : mpi_comm(comm)
    {
      face_type.fill(BoundaryType::periodic);
    }


    template <int dim>
    std::string
    NavierStokesSolver<dim>::face_name(const unsigned int f) const
    {
      return std::string("Boundary ") + axis_names[f / 2] +
             (f % 2 == 0 ? "-" : "+");
    }


    template <int dim>
    void
    NavierStokesSolver<dim>::declare_parameters(dealii::ParameterHandler &prm,
                                                const bool with_time_step)
    {
      using namespace dealii;
      prm.enter_subsection("Fluid");
      {
        prm.declare_entry(
          "Reynolds number",
          "100",
          Patterns::Double(0, Patterns::Double::max_double_value),
          "Re = U_c L_c / nu; the nondimensional viscosity is 1/Re.");
        if (with_time_step)
          prm.declare_entry(
            "Time step",
            "0.001",
            Patterns::Double(0, Patterns::Double::max_double_value),
            "Step size; with 'CFL number' > 0 the largest step allowed.");
        prm.declare_entry(
          "CFL number",
          "0",
          Patterns::Double(0, 2),
          "If > 0, choose dt = min(Time step, CFL number * h / sum_a max|u_a - U_a|) "
          "every step; 0 keeps the step fixed.");
        prm.declare_entry(
          "Maximum CFL",
          "0.6",
          Patterns::Double(0, 2),
          "Stability bound of the explicit (Adams-Bashforth 2) convection: a step "
          "whose CFL number dt * sum_a max|u_a - U_a| / h exceeds it stops the run "
          "with a NumericalError.");
        prm.declare_entry(
          "Frame velocity",
          expression_default(dim),
          Patterns::Anything(),
          "Velocity U(t) of the moving frame (dim expressions in t separated by "
          "';'); the grid origin moves by U dt per step and the convecting "
          "velocity is u - U (u stays the lab-frame velocity, so boundary "
          "velocities are lab values too: 0 for fluid at rest far away). "
          "'Coupling/Frame follows' replaces it by a body's velocity.");
        prm.declare_entry(
          "Body force",
          expression_default(dim),
          Patterns::Anything(),
          "Body force f(x, y, [z,] t) per unit mass (dim expressions separated by "
          "';'), e.g. a pressure-gradient drive; added to the spread multiplier.");
        prm.declare_entry(
          "FFTW planning",
          "measure",
          Patterns::Selection("estimate|measure"),
          "FFTW planner effort for the plans made once at start-up.");
        prm.declare_entry(
          "Threads",
          "1",
          Patterns::Integer(1, 256),
          "Threads per MPI rank for the FFTW transforms, the tridiagonal solves "
          "and the grid passes (on one machine, threads beat MPI ranks: "
          "doc/swimming_performance.md).");
        prm.enter_subsection("Grid");
        Grid<dim>::declare_parameters(prm);
        prm.leave_subsection();
        for (unsigned int f = 0; f < 2 * dim; ++f)
          {
            prm.enter_subsection(std::string("Boundary ") + axis_names[f / 2] +
                                 (f % 2 == 0 ? "-" : "+"));
            prm.declare_entry(
              "Type",
              "periodic",
              Patterns::Selection("periodic|velocity|outflow"),
              "periodic: paired with the opposite face (both must be periodic). "
              "velocity: prescribed velocity 'Velocity' (no-slip wall, moving lid, "
              "inflow). outflow: convective outflow (the normal velocity on the "
              "face is convected by the mean outflow speed U, du/dt + U du/dn = "
              "0 in the convection term), otherwise zero normal derivative of "
              "the velocity, and pressure p = 0 on the face.");
            prm.declare_entry(
              "Velocity",
              expression_default(dim),
              Patterns::Anything(),
              "For Type = velocity: dim expressions in x, y, [z,] t separated by "
              "';' (lab coordinates), e.g. '4*y*(1-y); 0' for a parabolic inflow.");
            prm.leave_subsection();
          }
      }
      prm.leave_subsection();
    }


    template <int dim>
    void
    NavierStokesSolver<dim>::parse_parameters(
      dealii::ParameterHandler   &prm,
      const std::optional<double> time_step,
      MemoryBudget               *budget)
    {
      auto make_function = [&](const std::string &expr,
                               const std::string &path) {
        return parse_function<dim>(
          path, expr, dim, variables(dim), {{"pi", M_PI}}, true);
      };
      auto is_zero = [](const std::string &expr) {
        for (const auto &s : dealii::Utilities::split_string_list(expr, ';'))
          if (s != "0" && s != "0.0" && s != "0.")
            return false;
        return true;
      };

      prm.enter_subsection("Fluid");
      Re         = prm.get_double("Reynolds number");
      dt_max     = time_step ? *time_step : prm.get_double("Time step");
      cfl_target = prm.get_double("CFL number");
      cfl_bound  = prm.get_double("Maximum CFL");
      fftw_flags =
        (prm.get("FFTW planning") == "measure" ? FFTW_MEASURE : FFTW_ESTIMATE);
      n_threads = prm.get_integer("Threads");
      if (cfl_target > cfl_bound)
        throw InputError(
          "Fluid/CFL number",
          "the target CFL number " + std::to_string(cfl_target) +
            " exceeds 'Maximum CFL' = " + std::to_string(cfl_bound) +
            "; choose a CFL number at or below the stability bound.");
      frame_function =
        make_function(prm.get("Frame velocity"), "Fluid/Frame velocity");
      has_frame_function = !is_zero(prm.get("Frame velocity"));
      has_force_function = !is_zero(prm.get("Body force"));
      force_function = make_function(prm.get("Body force"), "Fluid/Body force");
      frame_fixed    = false;
      prm.enter_subsection("Grid");
      the_grid.parse_parameters(prm, "Fluid/Grid", mpi_comm);
      prm.leave_subsection();
      for (unsigned int f = 0; f < 2 * dim; ++f)
        {
          prm.enter_subsection(face_name(f));
          const std::string type = prm.get("Type");
          face_type[f] = (type == "periodic" ? BoundaryType::periodic :
                          type == "velocity" ? BoundaryType::velocity :
                                               BoundaryType::outflow);
          face_velocity[f] =
            make_function(prm.get("Velocity"),
                          "Fluid/" + face_name(f) + "/Velocity");
          prm.leave_subsection();
        }
      prm.leave_subsection();

      // Only pairs the fast solvers diagonalize; say what is supported.
      for (unsigned int d = 0; d < dim; ++d)
        {
          const bool p0 = face_type[2 * d] == BoundaryType::periodic;
          const bool p1 = face_type[2 * d + 1] == BoundaryType::periodic;
          if (p0 != p1)
            throw InputError(
              "Fluid/" + face_name(p0 ? 2 * d + 1 : 2 * d) + "/Type",
              std::string("face ") + axis_names[d] + (p0 ? "-" : "+") +
                " is periodic but the opposite face is not. Supported per axis: "
                "both faces 'periodic', or each face 'velocity' or 'outflow' "
                "(velocity-velocity, velocity-outflow, outflow-velocity, "
                "outflow-outflow). Set both faces of the axis to periodic or neither.");
        }
      if (the_grid.n_ranks() > 1)
        {
          const unsigned int thinnest = dealii::Utilities::MPI::min(
            the_grid.slab_end() - the_grid.slab_begin(), mpi_comm);
          if (thinnest < 3)
            throw InputError(
              "Fluid/Grid/Cells along x",
              "with " + std::to_string(the_grid.n_ranks()) +
                " MPI ranks a slab of the last axis (" +
                std::to_string(the_grid.n_cells(dim - 1)) +
                " cells) has fewer than 3 cells; refine the grid or use at most " +
                std::to_string(the_grid.n_cells(dim - 1) / 3) + " ranks.");
        }
      // Stop before allocating what the machine cannot hold (a bare
      // std::bad_alloc half a minute into the setup otherwise).
      memory_estimate = estimated_memory();
      {
        std::string cells;
        for (unsigned int d = 0; d < dim; ++d)
          cells += (d ? " x " : "") + std::to_string(the_grid.n_cells(d));
        MemoryBudget  own;
        MemoryBudget &b = budget ? *budget : own;
        b.add({"fluid",
               "Fluid/Grid/Cells along x",
               "the grid of " + cells + " cells",
               "use fewer cells, or more machines (memory per rank falls "
               "with the number of ranks)",
               memory_estimate});
        b.check(mpi_comm);
      }
      setup();
    }


    template <int dim>
    double
    NavierStokesSolver<dim>::estimated_memory() const
    {
      // Measured (doc/fluid_performance.md, column mem): 113-127 B per cell
      // in 2D, 164-213 B in 3D (the solver's vectors, transform buffers and
      // plans); the local slab with its ghost layers.
      std::size_t cells = 1;
      for (unsigned int d = 0; d + 1 < dim; ++d)
        cells *= the_grid.n_cells(d) + 2;
      cells *= the_grid.slab_end() - the_grid.slab_begin() + 2;
      return (dim == 2 ? 128.0 : 210.0) * double(cells);
    }


    template <int dim>
    void
    NavierStokesSolver<dim>::setup()
    {
      const double      h             = the_grid.h();
      static const bool threads_ready = (fftw_init_threads() != 0);
      fftw_plan_with_nthreads(threads_ready ? int(n_threads) : 1);
      // deal.II's task scheduler runs the grid passes; MPI_InitFinalize
      // limited it to one thread.
      if (n_threads > dealii::MultithreadInfo::n_threads())
        dealii::MultithreadInfo::set_thread_limit(n_threads);
      std::array<bool, dim> periodic;
      for (unsigned int d = 0; d < dim; ++d)
        periodic[d] = face_type[2 * d] == BoundaryType::periodic;
      auto side = [&](const unsigned int f) {
        return face_type[f] == BoundaryType::periodic ? AxisEnd::periodic :
               face_type[f] == BoundaryType::velocity ? AxisEnd::dirichlet :
                                                        AxisEnd::neumann;
      };

      for (unsigned int c = 0; c < dim; ++c)
        {
          Component &C = comp[c];
          C.lat        = the_grid.lattice(c, periodic);
          // The first tangential axis with a prescribed-velocity face gets the
          // quadratic wall closure (exact for Poiseuille) and the tridiagonal
          // solve.
          int thomas = -1;
          for (unsigned int d = 0; d < dim && thomas < 0; ++d)
            if (d != c && !periodic[d] &&
                (face_type[2 * d] == BoundaryType::velocity ||
                 face_type[2 * d + 1] == BoundaryType::velocity))
              thomas = d;
          std::array<AxisOperator, dim> ops;
          for (unsigned int d = 0; d < dim; ++d)
            {
              const AxisEnd      lo = side(2 * d), hi = side(2 * d + 1);
              const bool         face = (d == c);
              AxisDiscretization s    = second_difference(
                the_grid.n_cells(d), lo, hi, face, int(d) == thomas, true, h);
              ops[d]     = s.op;
              C.begin[d] = s.begin;
              C.end[d]   = s.end;
              if (d == dim - 1)
                {
                  // This rank's slab: cells [k0, k1); the last rank also owns
                  // face n.
                  const int k0 = the_grid.slab_begin(),
                            k1 = the_grid.slab_end();
                  const int o1 =
                    k1 + ((face && k1 == int(the_grid.n_cells(d))) ? 1 : 0);
                  C.global_begin = s.begin;
                  C.begin[d]     = std::max(s.begin, k0);
                  C.end[d]       = std::max(C.begin[d], std::min(s.end, o1));
                }
              for (unsigned int k = 0; k < 2; ++k)
                {
                  const AxisEnd sd = (k == 0 ? lo : hi);
                  Closure      &cl = C.closure[d][k];
                  if (sd == AxisEnd::periodic)
                    cl = Closure::periodic;
                  else if (face)
                    cl = (sd == AxisEnd::dirichlet ? Closure::face_dirichlet :
                                                     Closure::face_neumann);
                  else if (sd == AxisEnd::neumann)
                    cl = Closure::cell_neumann;
                  else
                    cl = (int(d) == thomas ? Closure::cell_quadratic :
                                             Closure::cell_linear);
                }
            }
          C.u.assign(C.lat.size(), 0.0);
          C.conv.assign(C.lat.size(), 0.0);
          C.conv_old.clear();
          C.force.assign(C.lat.size(), 0.0);
          C.solver.set_threads(n_threads);
          C.solver.reinit(ops,
                          fftw_flags,
                          mpi_comm,
                          C.begin[dim - 1] - C.global_begin,
                          C.end[dim - 1] - C.begin[dim - 1]);
          for (auto &w : C.wall)
            w.clear();
        }

      plat = the_grid.lattice(dim, periodic);
      std::array<AxisOperator, dim> pops;
      for (unsigned int d = 0; d < dim; ++d)
        {
          // phi has zero normal derivative where the velocity is given, phi = 0
          // at outflow.
          AxisEnd lo = side(2 * d), hi = side(2 * d + 1);
          auto    flip = [](AxisEnd s) {
            return s == AxisEnd::periodic ?
                        s :
                        (s == AxisEnd::dirichlet ? AxisEnd::neumann :
                                                   AxisEnd::dirichlet);
          };
          lo      = flip(lo);
          hi      = flip(hi);
          pops[d] = second_difference(
                      the_grid.n_cells(d), lo, hi, false, false, false, h)
                      .op;
          for (unsigned int k = 0; k < 2; ++k)
            {
              const AxisEnd sd = (k == 0 ? lo : hi);
              pclosure[d][k]   = (sd == AxisEnd::periodic ? Closure::periodic :
                                  sd == AxisEnd::neumann ? Closure::cell_neumann :
                                                           Closure::cell_linear);
            }
        }
      poisson.set_threads(n_threads);
      poisson.reinit(pops,
                     fftw_flags,
                     mpi_comm,
                     the_grid.slab_begin(),
                     the_grid.slab_end() - the_grid.slab_begin());
      p.assign(plat.size(), 0.0);
      phi.assign(plat.size(), 0.0);
      div.assign(plat.size(), 0.0);
      t       = 0;
      n_steps = 0;
      dt_old  = 0;

      // Without an outflow face the pressure problem is pure Neumann: the
      // prescribed normal velocities must carry no net flux.
      bool any_outflow = false, any_velocity = false;
      for (unsigned int f = 0; f < 2 * dim; ++f)
        {
          any_outflow |= face_type[f] == BoundaryType::outflow;
          any_velocity |= face_type[f] == BoundaryType::velocity;
        }
      for (unsigned int c = 0; c < dim; ++c)
        compute_wall_values(c, 0.0);
      // A boundary expression that is NaN or infinite somewhere (e.g. 1/y on
      // y = 0) is the scene's mistake, not the time step's.
      for (unsigned int f = 0; f < 2 * dim; ++f)
        if (face_type[f] == BoundaryType::velocity)
          {
            bool finite = true;
            for (unsigned int c = 0; c < dim; ++c)
              for (const double w : comp[c].wall[f])
                finite = finite && std::isfinite(w);
            if (dealii::Utilities::MPI::min(finite ? 1 : 0, mpi_comm) == 0)
              throw InputError("Fluid/" + face_name(f) + "/Velocity",
                               "evaluates to NaN or infinity on the face at "
                               "t = 0; change the expression");
          }
      if (any_velocity && !any_outflow)
        {
          double net = 0, total = 0;
          for (unsigned int d = 0; d < dim; ++d)
            for (unsigned int k = 0; k < 2; ++k)
              if (face_type[2 * d + k] == BoundaryType::velocity &&
                  // A face normal to the slab axis belongs to the first or last
                  // slab only.
                  (d + 1 < dim ||
                   (k == 0 ? the_grid.slab_begin() == 0 :
                             the_grid.slab_end() == the_grid.n_cells(d))))
                {
                  const Component &C = comp[d];
                  for_lines<dim>(C.lat,
                                 d,
                                 [&](std::size_t line,
                                     std::size_t,
                                     const std::array<int, dim> &l) {
                                   for (unsigned int a = 0; a < dim; ++a)
                                     if (a != d && (l[a] < C.begin[a] ||
                                                    l[a] >= C.end[a]))
                                       return;
                                   const double w = C.wall[2 * d + k][line];
                                   net += (k == 0 ? -w : w);
                                   total += std::abs(w);
                                 });
                }
          if (the_grid.n_ranks() > 1)
            {
              net   = dealii::Utilities::MPI::sum(net, mpi_comm);
              total = dealii::Utilities::MPI::sum(total, mpi_comm);
            }
          if (std::abs(net) > 1e-10 * total + 1e-300)
            {
              std::ostringstream s;
              s << "the prescribed boundary velocities have a net outflow of "
                << net * std::pow(h, dim - 1)
                << " at t = 0, but no face is 'outflow': the pressure equation (pure Neumann) "
                   "then has no solution. Make the normal velocities balance or set one face "
                   "to outflow.";
              throw InputError("Fluid/Boundary */Velocity", s.str());
            }
        }
    }


    template <int dim>
    void
    NavierStokesSolver<dim>::compute_wall_values(const unsigned int c,
                                                 const double       time)
    {
      Component &C = comp[c];
      for (unsigned int d = 0; d < dim; ++d)
        for (unsigned int k = 0; k < 2; ++k)
          {
            const unsigned int f = 2 * d + k;
            if (face_type[f] != BoundaryType::velocity)
              continue;
            auto &w = C.wall[f];
            w.resize(C.lat.size() / C.lat.n_stored[d]);
            face_velocity[f]->set_time(time);
            const double x_wall =
              the_grid.origin()[d] + (k == 0 ? 0.0 : the_grid.length(d));
            for_lines<dim>(C.lat,
                           d,
                           [&](std::size_t line,
                               std::size_t,
                               const std::array<int, dim> &l) {
                             dealii::Point<dim> x = C.lat.position(l);
                             x[d]                 = x_wall;
                             w[line] = face_velocity[f]->value(x, c);
                           });
          }
    }


    template <int dim>
    void
    NavierStokesSolver<dim>::fill_ghosts(const unsigned int c)
    {
      Component &C = comp[c];
      double    *u = C.u.data();
      const int  g = C.lat.n_ghost;
      for (unsigned int d = 0; d < dim; ++d)
        {
          const int  n    = the_grid.n_cells(d);
          const bool face = (d == c);
          const int  last = (face ? n : n - 1) + g; // last stored logical index
          const std::size_t s  = C.lat.stride[d];
          const auto        cl = C.closure[d];
          const double     *w0 =
            C.wall[2 * d].empty() ? nullptr : C.wall[2 * d].data();
          const double *w1 =
            C.wall[2 * d + 1].empty() ? nullptr : C.wall[2 * d + 1].data();
          // Slabs: neighbours' planes first, then the closures on the end ranks
          // only.
          const bool slabs   = (d == dim - 1 && the_grid.n_ranks() > 1);
          const bool do_low  = !slabs || the_grid.slab_begin() == 0;
          const bool do_high = !slabs || the_grid.slab_end() == unsigned(n);
          if (slabs)
            exchange_slab_ghosts(C.u, C.lat, face, cl[0] == Closure::periodic);
          for_lines<dim>(
            C.lat,
            d,
            [&](std::size_t line,
                std::size_t base,
                const std::array<int, dim> &) {
              auto v = [&](const int l) -> double & {
                return u[base + std::ptrdiff_t(l) * std::ptrdiff_t(s)];
              };
              if (cl[0] == Closure::periodic)
                {
                  if (slabs)
                    return;
                  for (int l = -g; l < 0; ++l)
                    v(l) = v(l + n);
                  for (int l = n; l <= last; ++l)
                    v(l) = v(l - n);
                  return;
                }
              const double a = w0 ? w0[line] : 0.0, b = w1 ? w1[line] : 0.0;
              switch (do_low ? cl[0] : Closure::periodic)
                {
                  case Closure::face_dirichlet:
                    v(0) = a;
                    for (int k = 1; k <= g; ++k)
                      v(-k) = 2 * a - v(k);
                    break;
                  case Closure::face_neumann:
                    for (int k = 1; k <= g; ++k)
                      v(-k) = v(k);
                    break;
                  case Closure::cell_quadratic:
                    v(-1) = (8 * a - 6 * v(0) + v(1)) / 3;
                    for (int k = 1; k < g; ++k)
                      v(-1 - k) = 2 * a - v(k);
                    break;
                  case Closure::cell_linear:
                    for (int k = 0; k < g; ++k)
                      v(-1 - k) = 2 * a - v(k);
                    break;
                  case Closure::cell_neumann:
                    for (int k = 0; k < g; ++k)
                      v(-1 - k) = v(k);
                    break;
                  default:
                    break;
                }
              switch (do_high ? cl[1] : Closure::periodic)
                {
                  case Closure::face_dirichlet:
                    v(n) = b;
                    for (int k = 1; k <= g; ++k)
                      v(n + k) = 2 * b - v(n - k);
                    break;
                  case Closure::face_neumann:
                    for (int k = 1; k <= g; ++k)
                      v(n + k) = v(n - k);
                    break;
                  case Closure::cell_quadratic:
                    v(n) = (8 * b - 6 * v(n - 1) + v(n - 2)) / 3;
                    for (int k = 1; k < g; ++k)
                      v(n + k) = 2 * b - v(n - 1 - k);
                    break;
                  case Closure::cell_linear:
                    for (int k = 0; k < g; ++k)
                      v(n + k) = 2 * b - v(n - 1 - k);
                    break;
                  case Closure::cell_neumann:
                    for (int k = 0; k < g; ++k)
                      v(n + k) = v(n - 1 - k);
                    break;
                  default:
                    break;
                }
            });
        }
    }


    template <int dim>
    void
    NavierStokesSolver<dim>::fill_pressure_ghosts(std::vector<double> &q) const
    {
      const int g = plat.n_ghost;
      for (unsigned int d = 0; d < dim; ++d)
        {
          const int         n      = the_grid.n_cells(d);
          const std::size_t s      = plat.stride[d];
          const auto        cl     = pclosure[d];
          const bool        slabs  = (d == dim - 1 && the_grid.n_ranks() > 1);
          const bool        do_low = !slabs || the_grid.slab_begin() == 0;
          const bool do_high = !slabs || the_grid.slab_end() == unsigned(n);
          if (slabs)
            {
              exchange_slab_ghosts(q, plat, false, cl[0] == Closure::periodic);
              if (cl[0] == Closure::periodic)
                continue;
            }
          for_lines<dim>(
            plat,
            d,
            [&](std::size_t, std::size_t base, const std::array<int, dim> &) {
              auto v = [&](const int l) -> double & {
                return q[base + std::ptrdiff_t(l) * std::ptrdiff_t(s)];
              };
              for (int k = 0; k < g; ++k)
                {
                  if (cl[0] == Closure::periodic)
                    {
                      v(-1 - k) = v(n - 1 - k);
                      v(n + k)  = v(k);
                      continue;
                    }
                  if (do_low)
                    v(-1 - k) = (cl[0] == Closure::cell_neumann ? v(k) : -v(k));
                  if (do_high)
                    v(n + k) = (cl[1] == Closure::cell_neumann ? v(n - 1 - k) :
                                                                 -v(n - 1 - k));
                }
            });
        }
    }


    template <int dim>
    void
    NavierStokesSolver<dim>::exchange_slab_ghosts(std::vector<double> &v,
                                                  const Lattice<dim>  &L,
                                                  const bool           face,
                                                  const bool periodic) const
    {
      // Whole planes of the last axis are contiguous (it is the slowest axis).
      const int         g     = L.n_ghost;
      const std::size_t plane = L.stride[dim - 1];
      const int         P     = the_grid.n_ranks();
      const int         r  = dealii::Utilities::MPI::this_mpi_process(mpi_comm);
      const int         k0 = the_grid.slab_begin(), k1 = the_grid.slab_end();
      const int lower = (r > 0 ? r - 1 : periodic ? P - 1 : MPI_PROC_NULL);
      const int upper = (r + 1 < P ? r + 1 : periodic ? 0 : MPI_PROC_NULL);
      const int g_up =
        g + (face ? 1 : 0); // a face lattice also receives the shared face k1
      auto at = [&](const int k) {
        return v.data() + std::size_t(k - k0 + g) * plane;
      };
      MPI_Sendrecv(at(k0),
                   g_up * plane,
                   MPI_DOUBLE,
                   lower,
                   11,
                   at(k1),
                   g_up * plane,
                   MPI_DOUBLE,
                   upper,
                   11,
                   mpi_comm,
                   MPI_STATUS_IGNORE);
      MPI_Sendrecv(at(k1 - g),
                   g * plane,
                   MPI_DOUBLE,
                   upper,
                   12,
                   at(k0 - g),
                   g * plane,
                   MPI_DOUBLE,
                   lower,
                   12,
                   mpi_comm,
                   MPI_STATUS_IGNORE);
    }


    template <int dim>
    std::array<int, dim>
    NavierStokesSolver<dim>::cells_begin() const
    {
      std::array<int, dim> lo{};
      lo[dim - 1] = the_grid.slab_begin();
      return lo;
    }


    template <int dim>
    std::array<int, dim>
    NavierStokesSolver<dim>::cells_end() const
    {
      std::array<int, dim> hi;
      for (unsigned int d = 0; d < dim; ++d)
        hi[d] = the_grid.n_cells(d);
      hi[dim - 1] = the_grid.slab_end();
      return hi;
    }


    template <int dim>
    const Lattice<dim> &
    NavierStokesSolver<dim>::lattice(const unsigned int c) const
    {
      return c < dim ? comp[c].lat : plat;
    }


    template <int dim>
    void
    NavierStokesSolver<dim>::set_initial_velocity(
      const dealii::Function<dim> &u0)
    {
      for (unsigned int c = 0; c < dim; ++c)
        {
          Component &C = comp[c];
          std::fill(C.u.begin(), C.u.end(), 0.0);
          dealii::Point<dim> bad;
          bool               finite = true;
          for_each_index<dim>(C.begin,
                              C.end,
                              [&](const std::array<int, dim> &l) {
                                const double v = u0.value(C.lat.position(l), c);
                                if (!std::isfinite(v) && finite)
                                  finite = false, bad = C.lat.position(l);
                                C.u[C.lat.index(l)] = v;
                              });
          if (dealii::Utilities::MPI::min(finite ? 1 : 0, mpi_comm) == 0)
            {
              std::ostringstream s;
              s << "evaluates to NaN or infinity";
              if (!finite)
                s << " at (" << bad << ")";
              s << "; change the expression";
              throw InputError("Fluid/Initial velocity", s.str());
            }
          C.conv_old.clear();
        }
      update_ghosts();
    }


    template <int dim>
    void
    NavierStokesSolver<dim>::set_initial_pressure(
      const dealii::Function<dim> &p0)
    {
      const std::array<int, dim> lo = cells_begin(), hi = cells_end();
      bool                       finite = true;
      for_each_index<dim>(lo, hi, [&](const std::array<int, dim> &l) {
        p[plat.index(l)] = p0.value(plat.position(l));
        finite           = finite && std::isfinite(p[plat.index(l)]);
      });
      if (dealii::Utilities::MPI::min(finite ? 1 : 0, mpi_comm) == 0)
        throw InputError("Fluid/Initial pressure",
                         "evaluates to NaN or infinity in the grid; change "
                         "the expression");
      fill_pressure_ghosts(p);
    }


    template <int dim>
    void
    NavierStokesSolver<dim>::update_ghosts()
    {
      for (unsigned int c = 0; c < dim; ++c)
        {
          compute_wall_values(c, t);
          fill_ghosts(c);
        }
    }


    template <int dim>
    void
    NavierStokesSolver<dim>::set_frame_velocity(const dealii::Tensor<1, dim> &U)
    {
      frame_fixed = true;
      frame_value = U;
    }


    template <int dim>
    dealii::Tensor<1, dim>
    NavierStokesSolver<dim>::frame_velocity() const
    {
      if (frame_fixed || !frame_function)
        return frame_value;
      frame_function->set_time(t);
      dealii::Tensor<1, dim> U;
      for (unsigned int c = 0; c < dim; ++c)
        U[c] = frame_function->value(the_grid.origin(), c);
      return U;
    }


    template <int dim>
    void
    NavierStokesSolver<dim>::clear_body_force()
    {
      for (auto &C : comp)
        std::fill(C.force.begin(), C.force.end(), 0.0);
    }


    template <int dim>
    void
    NavierStokesSolver<dim>::save_checkpoint(OutputArchive &ar) const
    {
      for (const Component &C : comp)
        {
          ar &C.u &C.conv &C.conv_old &C.force;
          for (const auto &w : C.wall)
            ar &w;
        }
      ar &p &phi                                       &div;
      ar &t &dt_last &dt_old &cfl_last &speed_at_start &n_steps;
      ar &frame_fixed                                  &frame_value;
      ar                                               &the_grid.origin();
    }


    template <int dim>
    void
    NavierStokesSolver<dim>::load_checkpoint(InputArchive &ar)
    {
      for (Component &C : comp)
        {
          ar &C.u &C.conv &C.conv_old &C.force;
          for (auto &w : C.wall)
            ar &w;
          // The scene check of the resume makes this impossible; a corrupt
          // file must still not run on.
          AssertThrow(C.u.size() == C.lat.size() &&
                        C.force.size() == C.lat.size(),
                      dealii::ExcMessage(
                        "checkpoint: the fluid lattice of "
                        "the checkpoint differs from the scene's"));
        }
      ar &p &phi &div;
      AssertThrow(p.size() == plat.size(),
                  dealii::ExcMessage("checkpoint: the pressure lattice of the "
                                     "checkpoint differs from the scene's"));
      ar &t &dt_last &dt_old &cfl_last &speed_at_start &n_steps;
      ar &frame_fixed                                  &frame_value;
      dealii::Point<dim>                                origin;
      ar                                               &origin;
      the_grid.set_origin(origin);
      // The lattices carry the origin (their first points): rebuild them for
      // the restored one, as each step's move does (a move by zero). Without
      // this a resumed co-moving frame ran its first step on the lattices of
      // the origin at setup.
      move_frame(dealii::Tensor<1, dim>(), 0.);
    }


    template <int dim>
    double
    NavierStokesSolver<dim>::relative_divergence() const
    {
      const double               ih   = 1.0 / the_grid.h();
      double                     dmax = 0, umax = 0;
      const std::array<int, dim> lo = cells_begin(), hi = cells_end();
      for_each_index<dim>(lo, hi, [&](const std::array<int, dim> &l) {
        double s = 0;
        for (unsigned int c = 0; c < dim; ++c)
          {
            const std::size_t a = comp[c].lat.index(l);
            s += (comp[c].u[a + comp[c].lat.stride[c]] - comp[c].u[a]) * ih;
            umax = std::max(umax, std::abs(comp[c].u[a]));
          }
        dmax = std::max(dmax, std::abs(s));
      });
      if (the_grid.n_ranks() > 1)
        {
          dmax = dealii::Utilities::MPI::max(dmax, mpi_comm);
          umax = dealii::Utilities::MPI::max(umax, mpi_comm);
        }
      return umax > 0 ? dmax * the_grid.h() / umax : 0.0;
    }


    template <int dim>
    double
    NavierStokesSolver<dim>::convective_speed() const
    {
      const dealii::Tensor<1, dim> U     = frame_velocity();
      double                       speed = 0;
      for (unsigned int c = 0; c < dim; ++c)
        {
          double           m = 0;
          std::mutex       m_mutex;
          const Component &C = comp[c];
          for_rows_threaded<dim>(
            C.begin,
            C.end,
            n_threads,
            [&](const std::array<int, dim> &l, const int count, std::size_t) {
              const double *ur = C.u.data() + C.lat.index(l);
              double        r  = 0;
              for (int i = 0; i < count; ++i)
                r = std::max(r, std::abs(ur[i] - U[c]));
              std::lock_guard<std::mutex> lock(m_mutex);
              m = std::max(m, r);
            });
          if (the_grid.n_ranks() > 1)
            m = dealii::Utilities::MPI::max(m, mpi_comm);
          speed += m;
        }
      return speed;
    }


    template <int dim>
    void
    NavierStokesSolver<dim>::check_initial_time_step(
      const double       dt,
      const std::string &parameter) const
    {
      if (cfl_target > 0)
        return; // the step adapts to the CFL number
      const double speed = convective_speed();
      const double cfl   = dt * speed / the_grid.h();
      if (std::isfinite(speed) && cfl <= cfl_bound)
        return;
      std::ostringstream s;
      s << "the initial velocity (sum of max |u - U| = " << speed
        << ") with dt = " << dt << " and h = " << the_grid.h()
        << " gives the CFL number " << cfl
        << ", above the stability bound 'Fluid/Maximum CFL' = " << cfl_bound
        << " of the Adams-Bashforth 2 convection; set it below "
        << cfl_bound * the_grid.h() / speed
        << " or set 'Fluid/CFL number' (e.g. 0.4) to adapt the step.";
      throw InputError(parameter, s.str());
    }


    template <int dim>
    double
    NavierStokesSolver<dim>::step()
    {
      const double dt = choose_time_step();
      advance(dt);
      return dt;
    }


    template <int dim>
    double
    NavierStokesSolver<dim>::choose_time_step()
    {
      const Stamp  t0;
      const double h = the_grid.h();
      // Step size and CFL from u^n.
      const double speed = convective_speed();
      if (!std::isfinite(speed))
        throw NumericalError(
          n_steps,
          t,
          "the velocity is not finite (NaN or Inf) at the start of the step. "
          "Reduce 'Time step' or 'CFL number', refine the grid, or check the "
          "initial velocity and the body force.");
      double dt = dt_max;
      if (cfl_target > 0 && speed > 0)
        dt = std::min(dt_max, cfl_target * h / speed);
      const double cfl = dt * speed / h;
      if (!(cfl <= cfl_bound))
        {
          std::ostringstream s;
          s << "CFL number " << cfl << " (dt = " << dt << ", h = " << h
            << ", sum of max |u - U| = " << speed
            << ") exceeds the stability bound 'Maximum CFL' = " << cfl_bound
            << " of the Adams-Bashforth 2 convection. Reduce 'Time step' below "
            << cfl_bound * h / speed
            << " or set 'CFL number' (e.g. 0.4) to adapt it.";
          throw NumericalError(n_steps, t, s.str());
        }
      speed_at_start = speed;
      add_since(t0, timing.explicit_terms);
      add_since(t0, timing.total);
      return dt;
    }


    template <int dim>
    void
    NavierStokesSolver<dim>::advance(const double dt)
    {
      const Stamp                  t0;
      const dealii::Tensor<1, dim> U = frame_velocity();
      cfl_last                       = dt * speed_at_start / the_grid.h();
      assemble_predictor(dt, U);
      move_frame(U, dt);
      solve_viscous(dt);
      const bool finite = project(dt);
      add_since(t0, timing.total);
      ++timing.n_steps;
      t += dt;
      ++n_steps;
      dt_old  = dt;
      dt_last = dt;
      if (!finite)
        throw NumericalError(
          n_steps,
          t,
          "the velocity is not finite (NaN or Inf). Reduce 'Time step' or "
          "'CFL number', refine the grid, or check the body force.");
    }


    template <int dim>
    void
    NavierStokesSolver<dim>::assemble_predictor(const double dt,
                                                const dealii::Tensor<1, dim> &U)
    {
      const Stamp  t0;
      const double ih = 1.0 / the_grid.h(), ih2 = ih * ih, nu = 1.0 / Re;
      // Convective outflow: the outward speed U_out = max(0, mean of
      // (u - U).n) over each outflow face (doc/fluid.md, "Outflow
      // (convective)").
      std::array<double, 2 * dim> u_out{};
      for (unsigned int f = 0; f < 2 * dim; ++f)
        if (face_type[f] == BoundaryType::outflow)
          {
            const unsigned int   d  = f / 2;
            const Component     &C  = comp[d];
            const int            lf = (f % 2 == 0 ? 0 : the_grid.n_cells(d));
            std::array<int, dim> lo = C.begin, hi = C.end;
            lo[d]      = lf;
            hi[d]      = lf + 1;
            double sum = 0, count = 0;
            if (lf >= C.begin[d] && lf < C.end[d])
              for_each_index<dim>(lo, hi, [&](const std::array<int, dim> &l) {
                sum += C.u[C.lat.index(l)] - U[d];
                count += 1;
              });
            if (the_grid.n_ranks() > 1)
              {
                sum   = dealii::Utilities::MPI::sum(sum, mpi_comm);
                count = dealii::Utilities::MPI::sum(count, mpi_comm);
              }
            u_out[f] = std::max(0.0, (f % 2 == 0 ? -sum : sum) / count);
          }

      const double alpha = 0.5 * nu * dt;
      const bool   first = comp[0].conv_old.empty();
      const double r     = first ? 0.0 : dt / dt_old;
      const double b1    = first ? 1.0 : 1.0 + 0.5 * r,
                   b0    = first ? 0.0 : -0.5 * r;
      if (has_force_function)
        force_function->set_time(t + 0.5 * dt);

      // Predictor right-hand sides, one fused pass per component:
      // u^n + dt(-AB2(conv) - grad p + f) + (nu dt/2) lap u^n.
      for (unsigned int c = 0; c < dim; ++c)
        {
          Component          &C = comp[c];
          const Lattice<dim> &L = C.lat;
          const double       *u = C.u.data();
          double             *N = C.conv.data();
          const double       *No =
            first ? N : C.conv_old.data(); // b0 = 0 on the first step
          double           *buf = C.solver.data();
          const std::size_t sc  = L.stride[c];
          const std::size_t ps  = plat.stride[c];
          const double     *F   = C.force.data();
          const double      Uc  = U[c];
          // The other directions d != c: transport velocity u_d, its strides
          // and the stride of u_c along d.
          std::array<const double *, dim - 1> ud;
          std::array<std::size_t, dim - 1>    sdd, sdc, scd;
          std::array<double, dim - 1>         Ud;
          for (unsigned int d = 0, k = 0; d < dim; ++d)
            if (d != c)
              {
                ud[k]  = comp[d].u.data();
                sdd[k] = comp[d].lat.stride[d];
                sdc[k] = comp[d].lat.stride[c];
                scd[k] = L.stride[d];
                Ud[k]  = U[d];
                ++k;
              }
          for_rows_threaded<dim>(
            C.begin,
            C.end,
            n_threads,
            [&](const std::array<int, dim> &l,
                const int                   count,
                const std::size_t           q) {
              const std::size_t                a0  = L.index(l);
              const std::size_t                p0  = plat.index(l);
              double                          *out = buf + q;
              const double                    *ur  = u + a0;
              double                          *Nr  = N + a0;
              const double                    *Nor = No + a0;
              const double                    *Fr  = F + a0;
              const double                    *pr  = p.data() + p0;
              std::array<std::size_t, dim - 1> od;
              for (unsigned int k = 0; k < dim - 1; ++k)
                od[k] = comp[k < c ? k : k + 1].lat.index(l);
              // The Laplacian of u_c at i (the same sums in the same order
              // wherever it is evaluated).
              auto laplacian = [&](const int i) {
                double lap = ur[i + sc] - 2 * ur[i] + ur[i - sc];
                for (unsigned int k = 0; k < dim - 1; ++k)
                  lap += ur[i + scd[k]] - 2 * ur[i] + ur[i - scd[k]];
                return lap;
              };
              // One fused pass: the conservative convection N (d == c: fluxes
              // at the cell centres on either side of the face; d != c: at
              // the edges, u_d averaged along c), the Laplacian, and the
              // right-hand side.
              for (int i = 0; i < count; ++i)
                {
                  const double uc = ur[i], up = ur[i + sc], um = ur[i - sc];
                  const double fr = 0.5 * (uc + up), fl = 0.5 * (uc + um);
                  double       n = ((fr - Uc) * fr - (fl - Uc) * fl) * ih;
                  for (unsigned int k = 0; k < dim - 1; ++k)
                    {
                      const double *udr = ud[k] + od[k];
                      const double  top =
                        (0.5 * (udr[i + sdd[k]] + udr[i + sdd[k] - sdc[k]]) -
                         Ud[k]) *
                        0.5 * (uc + ur[i + scd[k]]);
                      const double bot =
                        (0.5 * (udr[i] + udr[i - sdc[k]]) - Ud[k]) * 0.5 *
                        (uc + ur[i - scd[k]]);
                      n += (top - bot) * ih;
                    }
                  Nr[i]           = n;
                  const double nc = b1 * n + b0 * Nor[i];
                  const double f  = Fr[i] - (pr[i] - pr[i - ps]) * ih;
                  out[i] = uc + dt * (f - nc) + alpha * ih2 * laplacian(i);
                }
              // Convective outflow: on an outflow face the convection of the
              // normal component is U_out du/dn, one-sided from the interior
              // (with the mirror closure alone the conservative fluxes give
              // -U du/dn there: information would enter through the face).
              for (unsigned int k = 0; k < 2; ++k)
                if (face_type[2 * c + k] == BoundaryType::outflow)
                  {
                    const int lf = (k == 0 ? 0 : the_grid.n_cells(c));
                    const std::ptrdiff_t in =
                      (k == 0 ? std::ptrdiff_t(sc) : -std::ptrdiff_t(sc));
                    const int i0 = (c == 0 ? lf - l[0] : 0),
                              i1 = (c == 0 ? i0 + 1 : (l[c] == lf ? count : 0));
                    for (int i = std::max(i0, 0); i < std::min(i1, count); ++i)
                      {
                        Nr[i] = u_out[2 * c + k] * (ur[i] - ur[i + in]) * ih;
                        const double nc = b1 * Nr[i] + b0 * Nor[i];
                        const double f  = Fr[i] - (pr[i] - pr[i - ps]) * ih;
                        out[i] =
                          ur[i] + dt * (f - nc) + alpha * ih2 * laplacian(i);
                      }
                  }
              if (has_force_function)
                {
                  std::array<int, dim> li = l;
                  for (int i = 0; i < count; ++i, ++li[0])
                    out[i] += dt * force_function->value(L.position(li), c);
                }
            });
        }


      add_since(t0, timing.explicit_terms);
    }


    template <int dim>
    void
    NavierStokesSolver<dim>::move_frame(const dealii::Tensor<1, dim> &U,
                                        const double                  dt)
    {
      the_grid.move_origin(U, dt);
      std::array<bool, dim> periodic;
      for (unsigned int d = 0; d < dim; ++d)
        periodic[d] = face_type[2 * d] == BoundaryType::periodic;
      for (unsigned int c = 0; c < dim; ++c)
        comp[c].lat = the_grid.lattice(c, periodic);
      plat = the_grid.lattice(dim, periodic);
    }


    template <int dim>
    void
    NavierStokesSolver<dim>::solve_viscous(const double dt)
    {
      const double ih = 1.0 / the_grid.h(), ih2 = ih * ih;
      const double alpha = 0.5 * dt / Re;
      for (unsigned int c = 0; c < dim; ++c)
        {
          Component &C = comp[c];
          compute_wall_values(c, t + dt);
          // Wall values at t^{n+1} enter the implicit half of the Laplacian.
          std::array<std::size_t, dim> bstride;
          std::size_t                  st = 1;
          for (unsigned int a = 0; a < dim; ++a)
            bstride[a] = st, st *= (C.end[a] - C.begin[a]);
          double *buf = C.solver.data();
          for (unsigned int d = 0; d < dim; ++d)
            for (unsigned int k = 0; k < 2; ++k)
              {
                const Closure cl   = C.closure[d][k];
                double        coef = 0;
                int           ld   = 0;
                const int     n    = the_grid.n_cells(d);
                if (cl == Closure::face_dirichlet)
                  coef = 1, ld = (k == 0 ? 1 : n - 1);
                else if (cl == Closure::cell_quadratic)
                  coef = 8.0 / 3.0, ld = (k == 0 ? 0 : n - 1);
                else if (cl == Closure::cell_linear)
                  coef = 2, ld = (k == 0 ? 0 : n - 1);
                else
                  continue;
                const auto &w = C.wall[2 * d + k];
                for_lines<dim>(C.lat,
                               d,
                               [&](std::size_t line,
                                   std::size_t,
                                   const std::array<int, dim> &l) {
                                 std::size_t qq = 0;
                                 for (unsigned int a = 0; a < dim; ++a)
                                   {
                                     const int la = (a == d ? ld : l[a]);
                                     if (la < C.begin[a] || la >= C.end[a])
                                       return;
                                     qq += (la - C.begin[a]) * bstride[a];
                                   }
                                 buf[qq] += alpha * coef * w[line] * ih2;
                               });
              }
          const Stamp ts;
          C.solver.solve(1.0, alpha);
          add_since(ts, timing.viscous_solves);
          for_rows_threaded<dim>(C.begin,
                                 C.end,
                                 n_threads,
                                 [&](const std::array<int, dim> &l,
                                     const int                   count,
                                     const std::size_t           q) {
                                   std::copy(buf + q,
                                             buf + q + count,
                                             C.u.data() + C.lat.index(l));
                                 });
          fill_ghosts(c);
          std::swap(C.conv, C.conv_old);
          if (C.conv.size() != C.u.size())
            C.conv.assign(C.u.size(), 0.0);
        }
    }


    template <int dim>
    bool
    NavierStokesSolver<dim>::project(const double dt)
    {
      const double ih = 1.0 / the_grid.h(), nu = 1.0 / Re;
      // Projection: div grad phi = div u* / dt, exactly the discrete operators.
      const Stamp tp;
      Stamp       tq;
      {
        const std::array<int, dim> lo = cells_begin(), hi = cells_end();
        double                    *buf = poisson.data();
        for_rows_threaded<dim>(lo,
                               hi,
                               n_threads,
                               [&](const std::array<int, dim> &l,
                                   const int                   count,
                                   const std::size_t           q) {
                                 double *dr = div.data() + plat.index(l);
                                 double *br = buf + q;
                                 for (int i = 0; i < count; ++i)
                                   dr[i] = 0;
                                 for (unsigned int c = 0; c < dim; ++c)
                                   {
                                     const double *ur =
                                       comp[c].u.data() + comp[c].lat.index(l);
                                     const std::size_t sc =
                                       comp[c].lat.stride[c];
                                     for (int i = 0; i < count; ++i)
                                       dr[i] += ur[i + sc] - ur[i];
                                   }
                                 for (int i = 0; i < count; ++i)
                                   {
                                     dr[i] *= ih;
                                     br[i] = dr[i] / dt;
                                   }
                               });
        add_since(tp, timing.projection);
        const Stamp ts;
        poisson.solve(0.0, -1.0);
        add_since(ts, timing.pressure_solve);
        tq = Stamp();
        for_rows_threaded<dim>(lo,
                               hi,
                               n_threads,
                               [&](const std::array<int, dim> &l,
                                   const int                   count,
                                   const std::size_t           q) {
                                 const std::size_t p0 = plat.index(l);
                                 const double     *br = buf + q;
                                 // Rotational incremental pressure: p^{n+1/2} =
                                 // p^{n-1/2} + phi - (nu/2) div u*.
                                 for (int i = 0; i < count; ++i)
                                   {
                                     phi[p0 + i] = br[i];
                                     p[p0 + i] +=
                                       br[i] - 0.5 * nu * div[p0 + i];
                                   }
                               });
        fill_pressure_ghosts(phi);
        fill_pressure_ghosts(p);
      }
      bool finite = true;
      for (unsigned int c = 0; c < dim; ++c)
        {
          Component        &C  = comp[c];
          const std::size_t ps = plat.stride[c];
          std::atomic<bool> row_finite(true);
          for_rows_threaded<dim>(
            C.begin,
            C.end,
            n_threads,
            [&](const std::array<int, dim> &l, const int count, std::size_t) {
              double       *ur = C.u.data() + C.lat.index(l);
              const double *fr = phi.data() + plat.index(l);
              double        m  = 0; // a sum: NaN and Inf survive it
              for (int i = 0; i < count; ++i)
                {
                  ur[i] -= dt * (fr[i] - fr[i - ps]) * ih;
                  m += std::abs(ur[i]);
                }
              if (!std::isfinite(m))
                row_finite = false;
            });
          finite = finite && row_finite;
          fill_ghosts(c);
        }

      if (the_grid.n_ranks() > 1)
        finite = dealii::Utilities::MPI::min(finite ? 1 : 0, mpi_comm) == 1;
      add_since(tq, timing.projection);
      return finite;
    }


    template <int dim>
    std::size_t
    NavierStokesSolver<dim>::memory_consumption() const
    {
      std::size_t n = p.capacity() + phi.capacity() + div.capacity();
      for (const Component &C : comp)
        {
          n += C.u.capacity() + C.conv.capacity() + C.conv_old.capacity() +
               C.force.capacity();
          for (const auto &w : C.wall)
            n += w.capacity();
        }
      std::size_t bytes = n * sizeof(double) + poisson.memory_consumption();
      for (const Component &C : comp)
        bytes += C.solver.memory_consumption();
      return bytes;
    }

    template class NavierStokesSolver<2>;
    template class NavierStokesSolver<3>;
  } // namespace Fluid
} // namespace fdas
