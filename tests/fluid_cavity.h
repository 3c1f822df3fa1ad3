// Lid-driven cavity at Re = 100 against Ghia, Ghia & Shin (1982): shared by
// the ctest check (tests/fluid_cavity_re100.cc) and the converged benchmark
// (benchmarks/cavity_re100.cc).
#ifndef fdas_tests_fluid_cavity_h
#define fdas_tests_fluid_cavity_h

#include <fdas/coupling/kernel_interpolation.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "fluid_common.h"

struct CavityResult
{
  double max_deviation = 0; // over the interior tabulated points, lid speed 1
  double time          = 0;
  unsigned int steps   = 0;
  double       change_rate = 0; // max |du/dt| at the end
};

/// Ghia's tabulated points: (line, coordinate, velocity) from @p file.
inline std::vector<std::tuple<std::string, double, double>>
read_ghia(const std::string &file)
{
  std::ifstream in(file);
  if (!in)
    throw std::runtime_error("cannot open " + file);
  std::vector<std::tuple<std::string, double, double>> rows;
  std::string                                          line;
  while (std::getline(in, line))
    {
      if (line.empty() || line[0] == '#')
        continue;
      std::stringstream s(line);
      std::string       name, a, b;
      std::getline(s, name, ',');
      std::getline(s, a, ',');
      std::getline(s, b, ',');
      rows.emplace_back(name, std::stod(a), std::stod(b));
    }
  return rows;
}

/// Runs the cavity on n x n cells to a steady state (|du/dt| < tol or t =
/// t_max).
inline CavityResult
run_cavity(const unsigned int n,
           const std::string &ghia_file,
           const double       tol      = 1e-5,
           const double       t_max    = 60,
           const bool         verbose  = false,
           const std::string &planning = "estimate")
{
  using namespace dealii;
  std::string text =
    "subsection Fluid\n set Reynolds number = 100\n set Time step = 0.02\n"
    " set CFL number = 0.5\n set Maximum CFL = 0.6\n set FFTW planning = " +
    planning +
    "\n subsection Grid\n  set Box size = 1, 1\n"
    "  set Cells along x = " +
    std::to_string(n) + "\n end\n";
  for (const std::string f : {"x-", "x+", "y-", "y+"})
    text += " subsection Boundary " + f +
            "\n  set Type = velocity\n  set Velocity = " +
            (f == "y+" ? "1; 0" : "0; 0") + "\n end\n";
  text += "end\n";
  auto              s = make_solver<2>(text);
  LambdaFunction<2> zero(
    [](const Point<2> &, unsigned int, double) { return 0.0; });
  s->set_initial_velocity(zero);

  CavityResult        r;
  std::vector<double> u_prev = s->velocity(0);
  double              t_prev = 0;
  while (s->time() < t_max)
    {
      s->step();
      if (s->step_number() % 200 == 0)
        {
          double m = 0;
          for (std::size_t i = 0; i < u_prev.size(); ++i)
            m = std::max(m, std::abs(s->velocity(0)[i] - u_prev[i]));
          r.change_rate =
            Utilities::MPI::max(m, MPI_COMM_WORLD) / (s->time() - t_prev);
          if (verbose && Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
            std::cout << "t = " << s->time() << " |du/dt| = " << r.change_rate
                      << " CFL = " << s->cfl() << std::endl;
          u_prev = s->velocity(0);
          t_prev = s->time();
          if (r.change_rate < tol)
            break;
        }
    }
  r.time  = s->time();
  r.steps = s->step_number();

  // Interpolate with the linear hat kernel: u on x = 0.5 (a face line), v on y
  // = 0.5.
  const auto rows = read_ghia(ghia_file);
  for (const std::string line : {"u_vertical", "v_horizontal"})
    {
      std::vector<Point<2>> pts;
      std::vector<double>   ref;
      for (const auto &[name, coord, value] : rows)
        if (name == line && coord > 0 &&
            coord < 1) // end points are the boundary data
          {
            pts.push_back(line == "u_vertical" ? Point<2>(0.5, coord) :
                                                 Point<2>(coord, 0.5));
            ref.push_back(value);
          }
      const unsigned int                     c = (line == "u_vertical" ? 0 : 1);
      fdas::Coupling::KernelInterpolation<2> interp;
      interp.select_kernel("linear hat");
      interp.reinit(s->lattice(c),
                    pts,
                    MPI_COMM_WORLD); // same points on every rank
      std::vector<double> val;
      interp.interpolate(s->velocity(c), val);
      for (std::size_t i = 0; i < pts.size(); ++i)
        {
          r.max_deviation =
            std::max(r.max_deviation, std::abs(val[i] - ref[i]));
          if (verbose && Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
            std::cout << line << " " << pts[i] << " fdas " << val[i] << " Ghia "
                      << ref[i] << std::endl;
        }
    }
  return r;
}

#endif
