// What the fluid step cost benchmark relies on:
// - SeparableSolver::solve with the tridiagonal axis along y or z (swept in
//   blocks of lines) solves a I - b (L_x + L_y [+ L_z]) to round-off on grids
//   wider than one block (x = 150: two full blocks and a partial one), with
//   the operator applied from the stencils (periodic axes) and the axis's own
//   tridiagonal rows; along x the lines are swept in blocks of 8 (19 lines:
//   two full blocks and a partial one); the same on two threads;
// - transforms_only() is forward then backward: the data come back times the
//   product of the transformed axes' normalizations (also through the
//   transposes on several ranks);
// - NavierStokesSolver: the part timers are disjoint parts of the step (sum at
//   most the total, counts right, reset), transforms_only() between steps
//   leaves the velocities bit for bit unchanged, memory_consumption() covers
//   the fields; two threads give the same velocities as one to round-off, in
//   2D and 3D channels (inflow, outflow, walls: both tridiagonal directions).
#include <deal.II/base/mpi.h>
#include <deal.II/base/multithread_info.h>

#include <fdas/fluid/separable_solver.h>

#include <random>
#include <sstream>

#include "../tests/fluid_common.h"
#include "../tests/tests.h"

using namespace fdas::Fluid;

namespace
{
  template <int dim>
  void
  check_blocked_thomas(const std::array<unsigned int, dim> &n,
                       const unsigned int                   t,
                       const std::string                   &name,
                       const unsigned int                   threads = 1)
  {
    const double                        h = 0.1;
    std::array<AxisDiscretization, dim> d;
    std::array<AxisOperator, dim>       ops;
    for (unsigned int a = 0; a < dim; ++a)
      {
        d[a]   = (a == t ? second_difference(n[a],
                                           AxisEnd::dirichlet,
                                           AxisEnd::dirichlet,
                                           false,
                                           true,
                                           true,
                                           h) :
                           second_difference(n[a],
                                           AxisEnd::periodic,
                                           AxisEnd::periodic,
                                           false,
                                           false,
                                           false,
                                           h));
        ops[a] = d[a].op;
      }
    const int   P    = dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
    const int   R    = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
    const int   nl   = n[dim - 1];
    const int   row0 = R * nl / P, rows = (R + 1) * nl / P - row0;
    std::size_t plane = 1, total = 1;
    std::array<std::size_t, dim> stride;
    for (unsigned int a = 0; a < dim; ++a)
      {
        stride[a] = total;
        total *= n[a];
        if (a + 1 < dim)
          plane *= n[a];
      }
    SeparableSolver<dim> s;
    s.set_threads(threads);
    s.reinit(ops, FFTW_ESTIMATE, MPI_COMM_WORLD, row0, rows);

    std::mt19937                           rng(11);
    std::uniform_real_distribution<double> U(-1, 1);
    std::vector<double>                    x(total), r(total);
    for (auto &v : x)
      v = U(rng);
    const double a = 1.0, b = 0.05;
    for (std::size_t q = 0; q < total; ++q)
      {
        std::array<int, dim> l;
        for (unsigned int e = 0; e < dim; ++e)
          l[e] = (q / stride[e]) % n[e];
        double v = a * x[q];
        for (unsigned int e = 0; e < dim; ++e)
          {
            const int m  = n[e];
            auto      at = [&](const int j) {
              return x[q +
                       (std::ptrdiff_t(j) - l[e]) * std::ptrdiff_t(stride[e])];
            };
            double Lx;
            if (e == t)
              {
                const AxisOperator &op = ops[e];
                Lx                     = op.diag[l[e]] * x[q];
                if (l[e] > 0)
                  Lx += op.lower[l[e]] * at(l[e] - 1);
                if (l[e] + 1 < m)
                  Lx += op.upper[l[e]] * at(l[e] + 1);
              }
            else
              Lx = (at((l[e] + m - 1) % m) - 2 * x[q] + at((l[e] + 1) % m)) /
                   (h * h);
            v -= b * Lx;
          }
        r[q] = v;
      }
    std::copy(r.begin() + plane * row0,
              r.begin() + plane * (row0 + rows),
              s.data());
    s.solve(a, b);
    double e = 0;
    for (std::size_t q = 0; q < plane * rows; ++q)
      e = std::max(e, std::abs(s.data()[q] - x[q + plane * row0]));
    e = dealii::Utilities::MPI::max(e, MPI_COMM_WORLD);
    check(e < 1e-11, name + ": solve to round-off", std::to_string(e));

    // transforms_only: the normalization of the transformed axes.
    double norm = 1;
    for (unsigned int a2 = 0; a2 < dim; ++a2)
      if (!ops[a2].tridiagonal)
        norm *= ops[a2].normalization;
    std::copy(x.begin() + plane * row0,
              x.begin() + plane * (row0 + rows),
              s.data());
    s.transforms_only();
    e = 0;
    for (std::size_t q = 0; q < plane * rows; ++q)
      e = std::max(e, std::abs(s.data()[q] / norm - x[q + plane * row0]));
    e = dealii::Utilities::MPI::max(e, MPI_COMM_WORLD);
    check(e < 1e-12,
          name + ": transforms_only = normalization x identity",
          std::to_string(e));
  }


  // A channel, x- inflow, x+ outflow, walls across: the velocity after five
  // steps on one thread and on two.
  template <int dim>
  void
  check_threads_identical(const std::string &name)
  {
    auto text = [](const unsigned int threads) {
      const std::string zero = (dim == 2 ? "0; 0" : "0; 0; 0");
      std::string       t =
        "subsection Fluid\n set Reynolds number = 100\n set Time "
        "step = 2e-3\n set FFTW planning = estimate\n set Threads = " +
        std::to_string(threads) + "\n subsection Grid\n  set Box size = " +
        (dim == 2 ? "2, 1" : "2, 1, 1") +
        "\n  set Cells along x = " + (dim == 2 ? "64" : "24") + "\n end\n";
      t += " subsection Boundary x-\n  set Type = velocity\n  set Velocity = " +
           std::string(dim == 2 ? "4*y*(1-y); 0" : "16*y*(1-y)*z*(1-z); 0; 0") +
           "\n end\n subsection Boundary x+\n  set Type = outflow\n end\n";
      for (const std::string f : {"y-", "y+", "z-", "z+"})
        if (dim == 3 || f[0] == 'y')
          t += " subsection Boundary " + f +
               "\n  set Type = velocity\n  set Velocity = " + zero + "\n end\n";
      return t + "end\n";
    };
    auto s1 = make_solver<dim>(text(1)), s2 = make_solver<dim>(text(2));
    LambdaFunction<dim> u0(
      [](const dealii::Point<dim> &x, unsigned int c, double) {
        return 0.3 * std::sin(2 * M_PI * x[(c + 1) % dim]) * x[1] * (1 - x[1]);
      });
    s1->set_initial_velocity(u0);
    s2->set_initial_velocity(u0);
    for (unsigned int i = 0; i < 5; ++i)
      {
        s1->step();
        s2->step();
      }
    double d = 0, m = 0;
    for (unsigned int c = 0; c < dim; ++c)
      for (std::size_t i = 0; i < s1->velocity(c).size(); ++i)
        {
          d = std::max(d, std::abs(s1->velocity(c)[i] - s2->velocity(c)[i]));
          m = std::max(m, std::abs(s1->velocity(c)[i]));
        }
    d = dealii::Utilities::MPI::max(d, MPI_COMM_WORLD);
    m = dealii::Utilities::MPI::max(m, MPI_COMM_WORLD);
    // The grid passes and tridiagonal solves do the same operations on any
    // number of threads; FFTW's threaded plans may not (another split of the
    // transforms), hence round-off rather than bit for bit.
    std::ostringstream e;
    e << d << " of max |u| " << m;
    check(d <= 1e-13 * m && m > 0.01,
          name + ": two threads give the velocity of one to round-off",
          e.str());
  }


  void
  check_solver_instrumentation()
  {
    std::string walls;
    for (const std::string f : {"x-", "x+", "y-", "y+"})
      walls += " subsection Boundary " + f +
               "\n  set Type = velocity\n  set Velocity = " +
               (f == "y+" ? "1; 0" : "0; 0") + "\n end\n";
    const std::string text =
      "subsection Fluid\n set Reynolds number = 100\n set Time step = 1e-3\n"
      " set FFTW planning = estimate\n subsection Grid\n  set Box size = 2, 1\n"
      "  set Cells along x = 144\n end\n" +
      walls + "end\n";
    auto              s1 = make_solver<2>(text), s2 = make_solver<2>(text);
    LambdaFunction<2> u0([](const dealii::Point<2> &x, unsigned int c, double) {
      return 0.5 * std::sin(2 * M_PI * x[(c + 1) % 2]);
    });
    s1->set_initial_velocity(u0);
    s2->set_initial_velocity(u0);
    for (unsigned int i = 0; i < 3; ++i)
      {
        s1->step();
        s2->step();
        for (unsigned int c = 0; c <= 2; ++c)
          s2->separable_solver(c).transforms_only();
      }
    double d = 0;
    for (unsigned int c = 0; c < 2; ++c)
      for (std::size_t i = 0; i < s1->velocity(c).size(); ++i)
        d = std::max(d, std::abs(s1->velocity(c)[i] - s2->velocity(c)[i]));
    d = dealii::Utilities::MPI::max(d, MPI_COMM_WORLD);
    check(d == 0,
          "transforms_only between steps leaves the velocity unchanged",
          std::to_string(d));

    const auto &T = s1->step_timing();
    check(T.n_steps == 3, "three steps timed", std::to_string(T.n_steps));
    bool ok = true;
    for (const auto get : {&NavierStokesSolver<2>::StepTiming::Part::wall,
                           &NavierStokesSolver<2>::StepTiming::Part::cpu})
      {
        const double parts = T.explicit_terms.*get + T.viscous_solves.*get +
                             T.pressure_solve.*get + T.projection.*get;
        ok = ok && T.explicit_terms.*get >= 0 && T.viscous_solves.*get >= 0 &&
             T.pressure_solve.*get >= 0 && T.projection.*get >= 0 &&
             T.total.*get > 0 && parts <= T.total.*get * (1 + 1e-12);
      }
    check(ok, "part timers are disjoint parts of the step (wall and CPU)");
    s1->reset_step_timing();
    check(s1->step_timing().n_steps == 0 && s1->step_timing().total.wall == 0,
          "reset_step_timing clears the timers");

    std::size_t fields = s1->pressure().size();
    for (unsigned int c = 0; c < 2; ++c)
      fields += s1->velocity(c).size();
    // u, conv, conv_old, force per component, p, phi, div, solver buffers.
    check(s1->memory_consumption() >= 4 * fields * sizeof(double),
          "memory_consumption covers the fields");
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  InitLog                                  log;
  // The task scheduler gets two threads (fdas raises its limit of one to the
  // fluid's `Threads`).
  dealii::MultithreadInfo::set_thread_limit(2);
  check_blocked_thomas<2>({{150, 9}}, 1, "2D 150 x 9, tridiagonal y");
  check_blocked_thomas<3>({{70, 7, 6}}, 1, "3D 70 x 7 x 6, tridiagonal y");
  check_blocked_thomas<3>({{70, 5, 8}}, 2, "3D 70 x 5 x 8, tridiagonal z");
  check_blocked_thomas<3>({{9, 7, 6}}, 0, "3D 9 x 7 x 6, tridiagonal x");
  check_blocked_thomas<2>({{30, 19}}, 0, "2D 30 x 19, tridiagonal x");
  check_blocked_thomas<2>({{150, 9}},
                          1,
                          "2D 150 x 9, tridiagonal y, 2 threads",
                          2);
  check_blocked_thomas<2>({{30, 19}},
                          0,
                          "2D 30 x 19, tridiagonal x, 2 threads",
                          2);
  check_blocked_thomas<3>({{70, 5, 8}},
                          2,
                          "3D 70 x 5 x 8, tridiagonal z, 2 threads",
                          2);
  check_threads_identical<2>("2D channel 128 x 64");
  check_threads_identical<3>("3D channel 48 x 24 x 24");
  check_solver_instrumentation();
  return n_failed_checks() != 0;
}
